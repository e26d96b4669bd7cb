//! Keeping flying drones apart: the separation layer that adjusts the setpoints the drones'
//! tasks set ([`crate::pace`] moves them on) before the controllers track them.

use crate::controller::Setpoint;
use crate::pace::BRAKE_MPS2;
use crate::path::CLEARANCE_M;
use argus_core::geometry::{point_segment_distance, Segment};
use argus_core::Scenario;
use glam::DVec3;

/// Setpoints of two flying drones closer than this, horizontally and vertically, are in
/// conflict, m.
pub const SEPARATION_M: f64 = 1.2;

/// How far ahead drones' positions are extrapolated to find conflicts, s.
pub const LOOKAHEAD_S: f64 = 0.5;

/// A drone giving way to one that stands in its way goes round it, heading for the point
/// this far on around it at each step, degrees.
pub const AROUND_DEG: f64 = 45.0;

/// Of two drones in conflict, the one keeping its way brakes while it closes on the other
/// faster than this, m/s.
pub const CLOSING_MPS: f64 = 0.5;

/// Keep flying drones apart. A drone closing on another at its altitude faster than
/// [`CLOSING_MPS`] that could not stop [`SEPARATION_M`] short of it (a quarter second, then
/// [`BRAKE_MPS2`], for it and for the other if that closes on it too) brakes: it holds the
/// point where it began to (`held`, kept between calls) while it closes so fast, and does not
/// step aside until it has slowed. So does a drone climbing or coming down onto one that is,
/// or in [`LOOKAHEAD_S`] will be, within [`SEPARATION_M`] of it horizontally, unless the two
/// are level (within [`LEVEL_M`]): one landing waits above one crossing under it. Where two
/// drones conflict — their positions extrapolated
/// [`LOOKAHEAD_S`] ahead, or their setpoints, closer than [`SEPARATION_M`] horizontally and
/// vertically — the drone of the higher index is sent aside horizontally to [`SEPARATION_M`]
/// from one it conflicts with, away from it or along a turn of that (round it, [`AROUND_DEG`]
/// on and out, where its way to its task's setpoint leads past it; that one then brakes
/// while it closes on it at all as it goes round): to the first such place
/// whose way is [`crate::path::clear`], as is the way from there back to the setpoint its
/// task set (where it goes once released, however far it has been pushed), whose way passes
/// no flying drone nearer than [`SEPARATION_M`] or than it is now (it does not cross the one
/// it gives way to), and that conflicts with no other (a drone squeezed between two is not
/// pushed from one into the other); else upwards, unless one it conflicts with is above it
/// at all (rising, it would fly into one coming down onto it, or into one a little above
/// it): then downwards where that is clear of the scene and [`CLEARANCE_M`] above the
/// tallest target that moves (a walker walks in under a drone that sank where the ground was
/// clear), else it holds the
/// point where it began to (`held`, as a braking drone does: a setpoint at wherever its
/// estimate says it is follows the fleet's common error as that wanders while the others'
/// stay put). It is held there, while each drone of the lower index it conflicts with brakes
/// if it closes on it faster than [`CLOSING_MPS`], and when it holds, whatever it does —
/// but one above it and near it (its position, not only its setpoint) with no other flying
/// drone over it (within [`SEPARATION_M`] across and twice that up) rises [`SEPARATION_M`]
/// instead, straight up and away from it, so that the two cannot hold each other for good —
/// unless it is stepping aside from a third itself; their tasks move the setpoints on once
/// the conflict is over. The routes' cruise layers keep their transits apart already; this
/// catches what they do not:
/// watching drones, which move at the watch altitude, slides and tracking at a shared
/// altitude, descents past a drone that holds, two drones sent to one place, and drones that
/// lag their setpoints after a sharp turn.
///
/// No drone is lifted above `ceiling_m`: one that would be holds the point where it began to
/// instead, so that no chain of lifts carries a drone away (the run passes the top of its
/// airspace less [`crate::airspace::FENCE_MARGIN_M`]).
///
/// `margin` widens [`SEPARATION_M`] and [`LEVEL_M`] by how far the drones' position estimates
/// may be off from each other horizontally and vertically (0 with a perfect estimate): two
/// drones whose altitude estimates differ by less than the vertical error are level as far as
/// they can tell (at σ 0.5 m that is 0.32 m).
pub(crate) fn separate(
    setpoints: &mut [Setpoint],
    motion: &[Option<(DVec3, DVec3)>],
    flying: &[bool],
    now: &Scenario,
    margin: Margin,
    ceiling_m: f64,
    held: &mut [Option<DVec3>],
) {
    let separation = SEPARATION_M + margin.horizontal_m;
    let level = LEVEL_M + margin.vertical_m;
    // A braking drone holds the point where it began to brake, not wherever it has got to:
    // in wind, a setpoint that follows the drone lets the gusts push it on into the other.
    let mut braked = vec![false; setpoints.len()];
    let mut brake = |sp: &mut Setpoint, k: usize, at: DVec3, braked: &mut [bool]| {
        sp.position = *held[k].get_or_insert(at);
        sp.velocity = DVec3::ZERO;
        braked[k] = true;
    };
    let mut aside = vec![false; setpoints.len()];
    // Where each drone will be in LOOKAHEAD_S at its present velocity.
    let positions: Vec<Option<DVec3>> = motion
        .iter()
        .map(|m| m.map(|(p, v)| p + v * LOOKAHEAD_S))
        .collect();
    let close = |a: DVec3, b: DVec3| {
        a.truncate().distance(b.truncate()) < separation && (a.z - b.z).abs() < separation
    };
    // A drone closing on another at its altitude faster than CLOSING_MPS brakes where it is
    // once it could not stop short of SEPARATION_M from it otherwise: stepping aside comes
    // too late for a drone that arrives at cruise speed.
    for k in (0..setpoints.len()).filter(|&k| flying[k]) {
        let Some((pk, vk)) = motion[k] else {
            continue;
        };
        // Closing at `closing` on one `gap` away that comes at it at `coming`, it could not
        // stop SEPARATION_M short: both ways to a stop count, the other braking as late.
        let cannot_stop = |closing: f64, coming: f64, gap: f64| {
            closing > CLOSING_MPS && gap - stopping_m(closing) - stopping_m(coming) < separation
        };
        let too_close = |(pj, vj): (DVec3, DVec3)| {
            let to = (pj - pk).truncate();
            let closing = vk.truncate().dot(to.normalize_or_zero());
            let coming = vj.truncate().dot(-to.normalize_or_zero()).max(0.0);
            (pj.z - pk.z).abs() < separation && cannot_stop(closing, coming, to.length())
        };
        // Vertically the same, for one that is or will be (in LOOKAHEAD_S) beside it and not
        // level with it (moving up or down does not close on one level with it): a drone
        // coming down onto its pad through the layer another crosses waits above it.
        let beside = |j: usize, pj: DVec3| {
            let near = |a: DVec3, b: DVec3| a.truncate().distance(b.truncate()) < separation;
            near(pk, pj)
                || positions[k]
                    .zip(positions[j])
                    .is_some_and(|(a, b)| near(a, b))
        };
        let above_below = |(pj, vj): (DVec3, DVec3)| {
            let dz = pj.z - pk.z;
            let closing = vk.z * dz.signum();
            let coming = (-vj.z * dz.signum()).max(0.0);
            dz.abs() > level && cannot_stop(closing, coming, dz.abs())
        };
        let brakes = (0..setpoints.len())
            .filter(|&j| j != k && flying[j])
            .filter_map(|j| motion[j].map(|m| (j, m)))
            .any(|(j, m)| too_close(m) || (beside(j, m.0) && above_below(m)));
        if brakes {
            brake(&mut setpoints[k], k, pk, &mut braked);
        }
    }
    // Whether no other flying drone is above `j` at `at`, within SEPARATION_M across and
    // twice that in altitude: j may rise there (the obstacles stand on the ground, so a
    // straight climb from a clear place stays clear of them).
    let count = setpoints.len();
    let column_free = |j: usize, at: DVec3| {
        (0..count)
            .filter(|&i| i != j && flying[i])
            .filter_map(|i| positions[i].zip(motion[i]).map(|(p, m)| [p, m.0]))
            .flatten()
            .all(|p| {
                at.truncate().distance(p.truncate()) >= separation
                    || p.z <= at.z
                    || p.z > at.z + 2.0 * separation
            })
    };
    for k in 0..setpoints.len() {
        let Some(here) = positions[k].filter(|_| flying[k]) else {
            continue;
        };
        if braked[k] {
            // Too fast to step aside: it stops first.
            continue;
        }
        let others = |j: usize| positions[j].filter(|_| j != k && flying[j]);
        let conflicts: Vec<usize> = (0..k)
            .filter(|&j| {
                others(j).is_some_and(|there| {
                    close(here, there) || close(setpoints[j].position, setpoints[k].position)
                })
            })
            .collect();
        if conflicts.is_empty() {
            continue;
        }
        // A place is free when its way is clear of the scene, and so is its way back to the
        // setpoint its task set (a drone pushed along by another for many seconds drifts
        // metres from its way, and goes straight back once released), and the way passes no
        // flying drone at its altitude nearer than SEPARATION_M or than that drone is now (it
        // does not cross the one it gives way to), and it conflicts with none but the one it
        // steps aside from.
        let task = setpoints[k].position.truncate();
        let free = |p: DVec3, from: usize| {
            let way = Segment::new(here.truncate(), p.truncate());
            crate::path::clear(now, here.truncate(), p.truncate(), here.z)
                && crate::path::clear(now, p.truncate(), task, here.z)
                && (0..setpoints.len()).filter_map(others).all(|there| {
                    let gap = point_segment_distance(there.truncate(), &way);
                    let now_m = here.truncate().distance(there.truncate());
                    (there.z - here.z).abs() >= separation || gap >= separation.min(now_m) - 1e-9
                })
                && (0..setpoints.len())
                    .filter(|&i| i != from)
                    .filter_map(others)
                    .all(|there| !close(p, there))
        };
        let place = conflicts.iter().find_map(|&j| {
            let there = positions[j].expect("a conflict is with a flying drone");
            let away = here.truncate() - there.truncate();
            let dir = away.try_normalize().unwrap_or(glam::DVec2::X);
            let at = |deg: f64, radius: f64| {
                (there.truncate() + glam::DVec2::from_angle(deg.to_radians()).rotate(dir) * radius)
                    .extend(here.z)
            };
            let back = [0.0, 90.0, -90.0, 180.0].map(|deg| at(deg, separation));
            // Where its way to its task's setpoint leads past the other, and that setpoint is
            // clear of it, it goes round it instead of backing away (backing away from one that
            // followed its walkers towards it, d26 was pushed 10.5 m off its leg on the seed-48
            // plaza): it heads for the point AROUND_DEG on around the other, on its way's side
            // first, and SEPARATION_M out along the line from it (so that its way there moves
            // away from the other, passing it no nearer than it is now); the other brakes while
            // it closes on it (below).
            let way = Segment::new(here.truncate(), task);
            let past = (task - here.truncate()).dot(-away) > 0.0
                && point_segment_distance(there.truncate(), &way) < separation
                && task.distance(there.truncate()) >= separation;
            let side = if dir.perp_dot(task - there.truncate()) < 0.0 {
                -1.0
            } else {
                1.0
            };
            let radius = separation / AROUND_DEG.to_radians().cos();
            let around = [side * AROUND_DEG, -side * AROUND_DEG].map(|deg| at(deg, radius));
            let around = around.into_iter().filter(|_| past).map(|p| (p, Some(j)));
            around
                .chain(back.into_iter().map(|p| (p, None)))
                .find(|&(p, _)| free(p, j))
        });
        let (place, round) = (place.map(|(p, _)| p), place.and_then(|(_, j)| j));
        // With no place beside it free, it rises; but not into one it gives way to that is
        // above it at all (which may be coming down onto it; one within the estimates'
        // vertical error above it and 0.9 m away across, d17 rose into d7 at 43.1 s on the
        // seed-7 plaza, 20 drones at σ 1 m in wind): then it sinks, where that is clear of
        // the scene and above the walkers' heads, or else holds the point where it began to.
        let is_above = |j: usize| positions[j].is_some_and(|there| there.z > here.z);
        let above = conflicts.iter().any(|&j| is_above(j));
        let sink = here - DVec3::Z * separation;
        let rise = here + DVec3::Z * separation;
        let holds = place.is_none()
            && if above {
                sink.z < walkers_heads(now)
                    || !crate::path::clear(now, here.truncate(), here.truncate(), sink.z)
            } else {
                rise.z > ceiling_m
            };
        match (place, motion[k]) {
            // Holding, it keeps the point where it began to, as the others it stops do: a
            // setpoint at wherever its estimate says it is now follows the fleet's common
            // error as that wanders, while theirs stay put, and carries it into them (d17
            // into d7 at 426.1 s on the seed-7 plaza, 20 drones at σ 1 m in a 5 m/s wind).
            (None, Some((now_at, _))) if holds => brake(&mut setpoints[k], k, now_at, &mut braked),
            (place, _) => {
                setpoints[k].position = match place {
                    Some(p) => p,
                    None if above => sink,
                    None => rise,
                };
                // Hold there: no feed-forward carrying it on into the others.
                setpoints[k].velocity = DVec3::ZERO;
            }
        }
        aside[k] = true;
        // The others keep their way but do not press on into the one giving way: each brakes
        // where it is while it closes on it faster than CLOSING_MPS (a drone tracking its
        // targets at 4 m/s otherwise runs into it before it is aside), and while it holds
        // (braking only while they close, one crept on into it). Of those above a holding
        // drone, each whose column is free and whose position, not only its setpoint, is near
        // it rises clear instead: stopped, they could hold each other for good, and one
        // lifted for a setpoint its transit puts back beside the holder each step would climb
        // on and on. One already stepping aside from a third keeps going there: its way
        // passes none nearer than they are. The one it goes round brakes while it closes on
        // it at all (closing slower than CLOSING_MPS, it came within 0.72 m in the test
        // below); moving off, it goes on (braked then too, the seed-25 plaza's 30 drones
        // spent 41 % of their time in transit, against 29 %).
        let closing_limit = |j: usize| if round == Some(j) { 0.0 } else { CLOSING_MPS };
        let others: Vec<usize> = conflicts.iter().copied().filter(|&j| !aside[j]).collect();
        for j in others {
            if let (Some((pj, vj)), Some((pk, _))) = (motion[j], motion[k]) {
                let near = positions[j].is_some_and(|there| close(here, there));
                let lifted = pj + DVec3::Z * separation;
                if holds && near && is_above(j) && column_free(j, pj) && lifted.z <= ceiling_m {
                    setpoints[j].position = lifted;
                    setpoints[j].velocity = DVec3::ZERO;
                    aside[j] = true;
                } else if holds || vj.dot((pk - pj).normalize_or_zero()) > closing_limit(j) {
                    brake(&mut setpoints[j], j, pj, &mut braked);
                }
            }
        }
    }
    for (k, held) in held.iter_mut().enumerate() {
        if !braked[k] {
            *held = None;
        }
    }
    // A drone on the ground cannot give way: a flying one keeps KEEP_OUT_M (widened as the
    // separation is) from where the grounded one's estimate says it is. Both estimates share
    // the fleet's common error, so the comparison holds however far that has drifted since the
    // grounded one landed.
    let keep_out = KEEP_OUT_M + margin.horizontal_m;
    let near = |a: DVec3, b: DVec3| {
        a.truncate().distance(b.truncate()) < keep_out && (a.z - b.z).abs() < keep_out
    };
    for k in 0..setpoints.len() {
        let Some(here) = positions[k].filter(|_| flying[k]) else {
            continue;
        };
        for j in (0..setpoints.len()).filter(|&j| j != k && !flying[j]) {
            let Some((there, _)) = motion[j] else {
                continue;
            };
            if !near(here, there) && !near(setpoints[k].position, there) {
                continue;
            }
            let away = here.truncate() - there.truncate();
            let dir = away.try_normalize().unwrap_or(glam::DVec2::X);
            setpoints[k].position =
                (there.truncate() + dir * keep_out).extend(here.z.max(there.z + keep_out));
            setpoints[k].velocity = DVec3::ZERO;
        }
    }
}

/// How low a drone giving way may sink in `now`, m: [`CLEARANCE_M`] above the tallest target
/// that moves (the scene below it is clear when it sinks, but the walkers walk in under it);
/// 0 where nothing moves.
fn walkers_heads(now: &Scenario) -> f64 {
    now.tracks
        .iter()
        .map(|track| now.targets[track.target].top() + CLEARANCE_M)
        .fold(0.0, f64::max)
}

/// How far two drones' position estimates may be off from each other, m: what
/// [`separate`] widens its distances by.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Margin {
    /// Horizontally: widens [`SEPARATION_M`] (and [`KEEP_OUT_M`]).
    pub horizontal_m: f64,
    /// Vertically: widens [`LEVEL_M`].
    pub vertical_m: f64,
}

/// Two drones less than this apart in altitude are level, m: a drone climbing or coming down
/// brakes only for one more than this above or below it (moving up or down does not close on
/// one level with it).
pub const LEVEL_M: f64 = 0.3;

/// How far a drone closing at `closing_mps` goes before it stops, m: a quarter second to
/// react, then braking at [`BRAKE_MPS2`].
fn stopping_m(closing_mps: f64) -> f64 {
    closing_mps * 0.25 + closing_mps * closing_mps / (2.0 * BRAKE_MPS2)
}

/// How close a flying drone may come to one on the ground, horizontally and vertically, m:
/// two vehicle radii (0.3 m) and a margin.
pub const KEEP_OUT_M: f64 = 0.9;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pace::approach;
    use crate::Environment;
    use argus_core::{Camera, Scenario};

    /// A walker 2 m tall who strolls from 4 m east of the origin to it over 10 s.
    fn walker() -> Scenario {
        argus_core::file::parse_scenario(
            r#"{"format": "argus-scenario/1", "camera": {"aov_deg": 90, "r_max": 10},
                "targets": [{"id": "p", "a": [4, -0.25], "b": [4, 0.25], "facing": [-1, 0],
                             "height": 2.0}],
                "tracks": [{"target": "p", "waypoints": [{"t": 10, "at": [0, 0]}]}]}"#,
            "walker.json",
            "walker",
        )
        .unwrap()
    }

    fn open_ground() -> Scenario {
        Scenario::new("open", Camera::new_deg(90.0, 10.0))
    }

    /// Open ground with a kiosk under [`D1`], as high as it.
    fn kiosk() -> Scenario {
        let mut kiosk = open_ground();
        kiosk.obstacles.push(argus_core::Obstacle {
            id: "kiosk".into(),
            points: vec![glam::DVec2::new(-0.5, -0.5), glam::DVec2::new(0.5, 0.5)],
            closed: false,
            height: Some(4.0),
        });
        kiosk
    }

    fn at(x: f64, v: f64) -> Setpoint {
        Setpoint {
            position: DVec3::new(x, 0.0, 4.0),
            velocity: DVec3::new(v, 0.0, 0.0),
            yaw: 0.0,
        }
    }

    /// [`separate`] for flying drones on open ground with perfect estimates, none braking yet.
    fn apart<const N: usize>(setpoints: &mut [Setpoint; N], motion: &[Option<(DVec3, DVec3)>; N]) {
        apart_holding(setpoints, motion, &mut [None; N]);
    }

    /// [`apart`], with where the braking drones began to brake.
    fn apart_holding<const N: usize>(
        setpoints: &mut [Setpoint; N],
        motion: &[Option<(DVec3, DVec3)>; N],
        held: &mut [Option<DVec3>; N],
    ) {
        separate(
            setpoints,
            motion,
            &[true; N],
            &open_ground(),
            Margin::default(),
            f64::INFINITY,
            held,
        );
    }

    /// [`apart`] in `scene` instead of on open ground.
    fn apart_in<const N: usize>(
        scene: &Scenario,
        setpoints: &mut [Setpoint; N],
        motion: &[Option<(DVec3, DVec3)>; N],
    ) {
        separate(
            setpoints,
            motion,
            &[true; N],
            scene,
            Margin::default(),
            f64::INFINITY,
            &mut [None; N],
        );
    }

    #[test]
    fn of_two_drones_closing_one_steps_aside_and_the_other_brakes() {
        // d0 flies at 4 m/s towards d1, which hovers 2.5 m ahead; both setpoints lie ahead.
        let mut setpoints = [at(10.0, 4.0), at(2.5, 0.0)];
        let motion = [
            Some((DVec3::new(0.0, 0.0, 4.0), DVec3::new(4.0, 0.0, 0.0))),
            Some((DVec3::new(2.5, 0.0, 4.0), DVec3::ZERO)),
        ];
        apart(&mut setpoints, &motion);
        // d1 (the higher index) gives way: SEPARATION_M from d0's position 0.5 s ahead.
        let aside = setpoints[1].position - DVec3::new(2.0, 0.0, 4.0);
        assert!((aside.length() - SEPARATION_M).abs() < 1e-9, "{aside}");
        assert_eq!(setpoints[1].velocity, DVec3::ZERO);
        // d0 keeps its way but brakes where it is instead of pressing on into d1.
        assert_eq!(setpoints[0].position, DVec3::new(0.0, 0.0, 4.0));
        assert_eq!(setpoints[0].velocity, DVec3::ZERO);

        // Moving away (or slower than CLOSING_MPS), d0 is left alone.
        let mut setpoints = [at(-10.0, -4.0), at(0.5, 0.0)];
        let motion = [
            Some((DVec3::new(0.0, 0.0, 4.0), DVec3::new(-0.2, 0.0, 0.0))),
            Some((DVec3::new(0.5, 0.0, 4.0), DVec3::ZERO)),
        ];
        apart(&mut setpoints, &motion);
        assert_eq!(setpoints[0].position, DVec3::new(-10.0, 0.0, 4.0));
    }

    #[test]
    fn a_drone_closing_at_cruise_speed_brakes_before_it_is_too_late_to() {
        // d1 flies at 4 m/s straight at d0, which hovers 5 m ahead at its altitude: it cannot
        // stop within 3.8 m (a quarter second and 4 m at 2 m/s²), so it brakes now, though the
        // look-ahead positions are still 3 m apart. d0 is left alone.
        let mut setpoints = [at(0.0, 0.0), at(-4.0, 4.0)];
        let motion = [
            Some((DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO)),
            Some((DVec3::new(-5.0, 0.0, 4.0), DVec3::new(4.0, 0.0, 0.0))),
        ];
        apart(&mut setpoints, &motion);
        assert_eq!(setpoints[1].position, DVec3::new(-5.0, 0.0, 4.0));
        assert_eq!(setpoints[1].velocity, DVec3::ZERO);
        assert_eq!(setpoints[0].position, DVec3::new(0.0, 0.0, 4.0));
        // 10 m away, or 3 m below it, it flies on.
        for from in [DVec3::new(-10.0, 0.0, 4.0), DVec3::new(-5.0, 0.0, 1.0)] {
            let mut setpoints = [at(0.0, 0.0), at(10.0, 4.0)];
            let motion = [
                Some((DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO)),
                Some((from, DVec3::new(4.0, 0.0, 0.0))),
            ];
            apart(&mut setpoints, &motion);
            assert_eq!(
                setpoints[1].position,
                DVec3::new(10.0, 0.0, 4.0),
                "from {from}"
            );
        }
    }

    #[test]
    fn a_drone_coming_down_waits_above_one_passing_under_it() {
        // The seed-20 walking plaza, ten drones replanning every 5 s in a 6 m/s wind with
        // 2 m/s gusts on an estimate off by σ = 0.5 m: at the watch's end d1 came down onto
        // its pad at 3 m/s from its 10 m layer as d9 crossed the pad row at 8 m on its way
        // home, and they touched at 612.7 s. Coming down 1.8 m above one that will be under it
        // in half a second, d0 brakes where it is (and d1, the higher index, steps aside).
        let mut setpoints = [at(0.0, 0.0), at(6.0, 4.0)];
        setpoints[0].position.z = 2.0;
        let motion = [
            Some((DVec3::new(0.0, 0.0, 9.6), DVec3::new(0.0, 0.0, -3.0))),
            Some((DVec3::new(-1.5, 0.0, 7.8), DVec3::new(3.5, 0.0, 0.0))),
        ];
        apart(&mut setpoints, &motion);
        assert_eq!(setpoints[0].position, DVec3::new(0.0, 0.0, 9.6));
        assert_eq!(setpoints[0].velocity, DVec3::ZERO);
        // With the other 5 m aside and staying there, it comes down.
        let mut setpoints = [at(0.0, 0.0), at(0.0, 5.0)];
        setpoints[0].position.z = 2.0;
        let motion = [
            Some((DVec3::new(0.0, 0.0, 9.6), DVec3::new(0.0, 0.0, -3.0))),
            Some((DVec3::new(0.0, 5.0, 7.8), DVec3::ZERO)),
        ];
        apart(&mut setpoints, &motion);
        assert_eq!(setpoints[0].position.z, 2.0);
    }

    #[test]
    fn a_braking_drone_holds_where_it_began_to_brake() {
        // d1 flies at 4 m/s at d0, which hovers 5 m ahead: it brakes. A step later its task
        // has moved its setpoint on and a gust has pushed it 0.1 m nearer: it still holds the
        // point where it began to brake, so the controller pulls it back against the gust.
        let mut held = [None; 2];
        let start = DVec3::new(-5.0, 0.0, 4.0);
        let mut setpoints = [at(0.0, 0.0), at(-4.0, 4.0)];
        let mut motion = [
            Some((DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO)),
            Some((start, DVec3::new(4.0, 0.0, 0.0))),
        ];
        apart_holding(&mut setpoints, &motion, &mut held);
        assert_eq!((setpoints[1].position, held[1]), (start, Some(start)));
        motion[1] = Some((DVec3::new(-4.9, 0.0, 4.0), DVec3::new(3.5, 0.0, 0.0)));
        setpoints[1] = at(-3.0, 4.0);
        apart_holding(&mut setpoints, &motion, &mut held);
        assert_eq!(setpoints[1].position, start);
        // Stopped, and no longer in conflict, it is let go.
        motion[1] = Some((DVec3::new(-4.9, 0.0, 4.0), DVec3::ZERO));
        setpoints[1] = at(-4.9, 0.0);
        apart_holding(&mut setpoints, &motion, &mut held);
        assert_eq!(held, [None, None]);
        assert_eq!(setpoints[1].position, DVec3::new(-4.9, 0.0, 4.0));
    }

    #[test]
    fn two_drones_closing_head_on_both_brake_in_time() {
        // d0 and d1 fly at 3 m/s at each other. Each stops within 3 m (a quarter second, then
        // 2 m/s²), so 7 m apart both must brake, though either alone could wait until 4.2 m.
        for gap in [7.0, 4.0] {
            let mut setpoints = [at(10.0, 3.0), at(-10.0, -3.0)];
            let motion = [
                Some((DVec3::new(0.0, 0.0, 4.0), DVec3::new(3.0, 0.0, 0.0))),
                Some((DVec3::new(gap, 0.0, 4.0), DVec3::new(-3.0, 0.0, 0.0))),
            ];
            apart(&mut setpoints, &motion);
            // 4 m apart their look-ahead positions conflict too; d1, too fast to step aside,
            // stops first.
            assert_eq!(setpoints[0].position, DVec3::new(0.0, 0.0, 4.0), "{gap} m");
            assert_eq!(setpoints[1].position, DVec3::new(gap, 0.0, 4.0), "{gap} m");
        }
    }

    #[test]
    fn a_drone_between_two_steps_aside_from_both() {
        // d2 hovers between d0 and d1, 1 m from each, at their altitude: stepping away from
        // either alone puts it 0.8 m from the other. It goes where it is clear of both.
        let mut setpoints = [at(0.0, 0.0), at(2.0, 0.0), at(1.0, 0.0)];
        let motion = [0.0, 2.0, 1.0].map(|x| Some((DVec3::new(x, 0.0, 4.0), DVec3::ZERO)));
        apart(&mut setpoints, &motion);
        for (j, m) in motion.iter().take(2).enumerate() {
            let apart = setpoints[2].position - m.unwrap().0;
            assert!(
                apart.truncate().length() >= SEPARATION_M - 1e-9 || apart.z >= SEPARATION_M,
                "{} from d{j}",
                apart.length()
            );
        }
    }

    #[test]
    fn a_drone_giving_way_does_not_cross_the_one_it_gives_way_to() {
        // d1 hovers 1 m from d0 and 1.1 m from d2, in a row at one altitude: stepping away
        // from d0 runs into d2, and across to d0's far side passes through d0. It neither
        // crosses nor passes d0 nearer than it is now.
        let mut setpoints = [at(0.0, 0.0), at(1.0, 0.0), at(2.1, 0.0)];
        let motion = [0.0, 1.0, 2.1].map(|x| Some((DVec3::new(x, 0.0, 4.0), DVec3::ZERO)));
        apart(&mut setpoints, &motion);
        let (from, to) = (DVec3::new(1.0, 0.0, 4.0), setpoints[1].position);
        let way = Segment::new(from.truncate(), to.truncate());
        let gap = point_segment_distance(glam::DVec2::ZERO, &way);
        assert!(
            gap >= 1.0 - 1e-9 || to.z >= 4.0 + SEPARATION_M,
            "{to}: {gap} m from d0"
        );
    }

    #[test]
    fn a_drone_giving_way_does_not_step_where_a_wall_stands_between_it_and_its_way() {
        // d1 hovers 1 m east of d0; its task's setpoint lies north-east beyond the top end of
        // a wall. Stepping east, away from d0, is clear, but the way back from there passes
        // the wall's end nearer than CLEARANCE_M; the other places cross d0. It rises instead.
        let mut wall = open_ground();
        wall.obstacles.push(argus_core::Obstacle {
            id: "wall".into(),
            points: vec![glam::DVec2::new(2.5, -2.0), glam::DVec2::new(2.5, 1.0)],
            closed: false,
            height: Some(10.0),
        });
        let d1 = DVec3::new(1.0, 0.0, 4.0);
        let task = Setpoint {
            position: DVec3::new(4.0, 3.0, 4.0),
            ..at(0.0, 0.0)
        };
        let motion = [
            Some((DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO)),
            Some((d1, DVec3::ZERO)),
        ];
        let mut setpoints = [at(0.0, 0.0), task];
        apart_in(&wall, &mut setpoints, &motion);
        assert_eq!(setpoints[1].position, d1 + DVec3::Z * SEPARATION_M);
        // Without the wall it steps east.
        let mut setpoints = [at(0.0, 0.0), task];
        apart_in(&open_ground(), &mut setpoints, &motion);
        assert_eq!(setpoints[1].position, DVec3::new(SEPARATION_M, 0.0, 4.0));
    }

    #[test]
    fn a_drone_whose_way_leads_past_the_one_it_gives_way_to_goes_round_it() {
        // The seed-48 plaza (30 drones every 5 s at σ 0.5 m in wind, 75 m across): d19 follows
        // its walkers east at 0.45 m/s, slower than CLOSING_MPS, onto d26, whose leg runs west
        // past it. Backing away, d26 was pushed east 10.5 m off its leg. Flown here step by
        // step (each drone tracks its setpoint at up to 2 m/s and 4 m/s²), d1 goes round d0
        // while d0 waits, never nearer it than 0.85 m (the two drones' bodies are 0.6 m
        // across; backing away, it came to 0.97 m) nor farther from its way's end than
        // SEPARATION_M more than it starts, and is there when d0 has passed.
        let end = DVec3::new(-3.0, 0.0, 4.0);
        let mut motion = [
            Some((DVec3::new(0.0, 0.0, 4.0), DVec3::new(0.45, 0.0, 0.0))),
            Some((DVec3::new(1.5, 0.0, 4.0), DVec3::ZERO)),
        ];
        let (dt, mut nearest, mut farthest) = (0.05, f64::INFINITY, 0.0_f64);
        for step in 0..400 {
            let t = f64::from(step) * dt;
            let mut setpoints = [at(0.45 * t, 0.45), at(end.x, 0.0)];
            apart(&mut setpoints, &motion);
            for (m, sp) in motion.iter_mut().zip(&setpoints) {
                let (p, v) = m.expect("flying");
                let a = (4.0 * (sp.position - p) + 4.0 * (sp.velocity - v)).clamp_length_max(4.0);
                let v = (v + a * dt).clamp_length_max(2.0);
                *m = Some((p + v * dt, v));
            }
            let (p0, p1) = (motion[0].unwrap().0, motion[1].unwrap().0);
            nearest = nearest.min(p0.distance(p1));
            farthest = farthest.max(p1.distance(end));
        }
        assert!(nearest >= 0.85, "{nearest} m from d0");
        assert!(
            farthest <= 4.5 + SEPARATION_M,
            "{farthest} m from its way's end"
        );
        let p1 = motion[1].unwrap().0;
        assert!(p1.distance(end) < 1e-6, "d1 at {p1}");
    }

    #[test]
    fn the_one_gone_round_brakes_while_it_closes_and_moves_on_where_it_moves_off() {
        // d1's way west leads past d0, 1 m west of it: d1 goes round. d0, coming east at
        // 0.3 m/s (slower than CLOSING_MPS), brakes where it is; going north at the same
        // speed, it keeps its setpoint.
        let d0 = DVec3::new(0.0, 0.0, 4.0);
        for (velocity, brakes) in [(DVec3::X * 0.3, true), (DVec3::Y * 0.3, false)] {
            let task = Setpoint {
                position: d0 + velocity,
                velocity,
                yaw: 0.0,
            };
            let mut setpoints = [task, at(-3.0, 0.0)];
            let motion = [
                Some((d0, velocity)),
                Some((DVec3::new(1.0, 0.0, 4.0), DVec3::ZERO)),
            ];
            apart(&mut setpoints, &motion);
            let round = setpoints[1].position;
            assert!(round.y.abs() > 0.5, "d1 sent to {round}, not round d0");
            let kept = setpoints[0].position == task.position;
            assert_eq!(
                kept, !brakes,
                "d0 moving at {velocity}: setpoint {}",
                setpoints[0].position
            );
        }
    }

    /// Where [`cornered`] has d0 and d1.
    const D0: DVec3 = DVec3::new(0.3, 0.0, 5.0);
    const D1: DVec3 = DVec3::new(0.0, 0.0, 4.0);

    /// d1 hovers at 4 m ([`D1`]); d0 comes down at 0.4 m/s onto it from 1 m above, 0.3 m to
    /// the east ([`D0`]); d2–d5 hover where d1 would step aside to. The setpoints and the
    /// motion.
    fn cornered() -> ([Setpoint; 6], [Option<(DVec3, DVec3)>; 6]) {
        let (d0, d1) = (D0, D1);
        let blockers = [(-0.9, 0.0), (0.3, -1.2), (0.3, 1.2), (1.5, 0.0)];
        let mut setpoints = [
            at(0.3, 0.0),
            at(0.0, 0.0),
            at(-0.9, 0.0),
            at(0.3, 0.0),
            at(0.3, 0.0),
            at(1.5, 0.0),
        ];
        setpoints[0].position = DVec3::new(0.3, 0.0, 3.0);
        setpoints[3].position = DVec3::new(0.3, -1.2, 4.0);
        setpoints[4].position = DVec3::new(0.3, 1.2, 4.0);
        let mut motion = [None; 6];
        motion[0] = Some((d0, DVec3::new(0.0, 0.0, -0.4)));
        motion[1] = Some((d1, DVec3::ZERO));
        for (i, (x, y)) in blockers.into_iter().enumerate() {
            motion[i + 2] = Some((DVec3::new(x, y, 4.0), DVec3::ZERO));
        }
        (setpoints, motion)
    }

    /// [`cornered`] with a seventh drone hovering at `at`.
    fn cornered_and(at: DVec3) -> ([Setpoint; 7], [Option<(DVec3, DVec3)>; 7]) {
        let (six, motion6) = cornered();
        let mut setpoints = [six[0]; 7];
        setpoints[..6].copy_from_slice(&six);
        setpoints[6].position = at;
        let mut motion = [Some((at, DVec3::ZERO)); 7];
        motion[..6].copy_from_slice(&motion6);
        (setpoints, motion)
    }

    #[test]
    fn a_drone_with_nowhere_to_step_aside_does_not_rise_into_one_coming_down_onto_it() {
        // Cornered, rising, d1 would fly into d0 (on the seed-17 plaza, 20 drones in a 6 m/s
        // wind, one did at 33.6 s). On open ground it sinks out of d0's way.
        let ((mut setpoints, motion), d0, d1) = (cornered(), D0, D1);
        let mut sinking = setpoints;
        apart(&mut sinking, &motion);
        assert_eq!(sinking[1].position, d1 - DVec3::Z * SEPARATION_M);
        assert_eq!(sinking[1].velocity, DVec3::ZERO);
        // With a kiosk below, as high as d1, it holds where it is, and d0, above it, rises
        // clear of it.
        let kiosk = kiosk();
        apart_in(&kiosk, &mut setpoints, &motion);
        assert_eq!(setpoints[1].position, d1);
        assert_eq!(setpoints[0].position, d0 + DVec3::Z * SEPARATION_M);
    }

    #[test]
    fn a_drone_with_nowhere_to_step_aside_rises_but_not_through_the_ceiling() {
        // d0 hovers level with d1, 0.3 m east of it, and d2–d5 stand where d1 would step
        // aside to: d1 rises SEPARATION_M, unless that takes it above the ceiling; then it
        // holds where it began to.
        let (mut setpoints, mut motion) = cornered();
        let level = D1 + DVec3::new(0.3, 0.0, 0.0);
        setpoints[0].position = level;
        motion[0] = Some((level, DVec3::ZERO));
        let mut risen = setpoints;
        apart(&mut risen, &motion);
        assert_eq!(risen[1].position, D1 + DVec3::Z * SEPARATION_M);
        let mut held = [None; 6];
        separate(
            &mut setpoints,
            &motion,
            &[true; 6],
            &open_ground(),
            Margin::default(),
            D1.z + SEPARATION_M - 0.1,
            &mut held,
        );
        assert_eq!(
            (setpoints[1].position, setpoints[1].velocity),
            (D1, DVec3::ZERO)
        );
        assert_eq!(held[1], Some(D1));
    }

    #[test]
    fn one_that_holds_lifts_a_drone_above_it_unless_another_is_over_that() {
        // d1 holds, cornered over a kiosk with d0 hovering above it: d0 rises clear of it,
        // straight up (d6, 1 m above d0, not there yet). With d6 there, d0 stops where it is
        // instead.
        let (d0, d1) = (D0, D1);
        let ((mut s6, mut m6), kiosk) = (cornered_and(d0 + DVec3::Z), kiosk());
        m6[0] = Some((d0, DVec3::ZERO));
        let over = m6[6].take();
        let mut not_there = [true; 7];
        not_there[6] = false;
        let mut lifted = s6;
        separate(
            &mut lifted,
            &m6,
            &not_there,
            &kiosk,
            Margin::default(),
            f64::INFINITY,
            &mut [None; 7],
        );
        assert_eq!(
            (lifted[0].position, lifted[1].position),
            (d0 + DVec3::Z * SEPARATION_M, d1)
        );
        // High above d1 with its setpoint put back beside d1 (as a transit does, onto its
        // way), d0 is not lifted on and on: it stops where it is.
        let high = d0 + DVec3::Z * 5.0;
        let mut back = lifted;
        back[0].position = d0;
        let mut m_high = m6;
        m_high[0] = Some((high, DVec3::ZERO));
        separate(
            &mut back,
            &m_high,
            &not_there,
            &kiosk,
            Margin::default(),
            f64::INFINITY,
            &mut [None; 7],
        );
        assert_eq!((back[0].position, back[1].position), (high, d1));
        m6[6] = over;
        separate(
            &mut s6,
            &m6,
            &[true; 7],
            &kiosk,
            Margin::default(),
            f64::INFINITY,
            &mut [None; 7],
        );
        assert_eq!((s6[0].position, s6[1].position), (d0, d1));
    }

    #[test]
    fn a_drone_giving_way_does_not_sink_onto_the_walkers_heads() {
        // Cornered, d1 would sink. A walker 2 m tall strolls 4 m away, nowhere below d1, so
        // the ground under d1 is clear: but sunk to 2.8 m it would be within CLEARANCE_M of
        // the walker's head, and the walker could walk in under it (on the seed-30 plaza, 20
        // drones replanning every 5 s in a 6 m/s wind, σ 0.5 m, d14 sank to 1.6 m and a walker
        // walked into it at 211.0 s). It holds.
        let ((mut setpoints, motion), d0, d1) = (cornered(), D0, D1);
        let walker = walker();
        let standing = Scenario {
            tracks: vec![],
            ..walker.clone()
        };
        // Standing, the walker is scenery that does not come: d1 sinks as on open ground.
        let mut sinking = setpoints;
        apart_in(&standing, &mut sinking, &motion);
        assert_eq!(sinking[1].position, d1 - DVec3::Z * SEPARATION_M);
        // Walking, it may come: d1 holds, and d0 rises clear of it.
        apart_in(&walker, &mut setpoints, &motion);
        assert_eq!(setpoints[1].position, d1);
        assert_eq!(setpoints[0].position, d0 + DVec3::Z * SEPARATION_M);
    }

    #[test]
    fn a_drone_held_under_one_a_little_above_it_does_not_rise_into_it_the_other_rises() {
        // Cornered above the walkers, d1 has d0 hovering 0.35 m above it by their altitude
        // estimates, which may be off from each other by 0.32 m (σ 0.5 m). Rising, d1 could
        // fly into d0 (taking two so near for level, d17 rose into d7 at 43.1 s on the seed-7
        // plaza, 20 drones at σ 1 m in wind); holding, with d0 stopped for it, the two could
        // wait for good (three drones on the seed-30 plaza, 10 drones at σ 0.5 m in a 6 m/s
        // wind, held each other so from before 100 s to the end of the run). d1 holds and
        // d0 rises clear of it, whatever the estimates' error.
        let ((setpoints, mut motion), d1) = (cornered(), D1);
        let d0 = d1 + DVec3::new(0.3, 0.0, 0.35);
        motion[0] = Some((d0, DVec3::ZERO));
        let walker = walker();
        for vertical_m in [0.0, Environment::gnss(0.5).vertical_relative_error_m()] {
            let mut s = setpoints;
            s[0].position = d0;
            let margin = Margin {
                horizontal_m: 0.0,
                vertical_m,
            };
            separate(
                &mut s,
                &motion,
                &[true; 6],
                &walker,
                margin,
                f64::INFINITY,
                &mut [None; 6],
            );
            assert_eq!(s[1].position, d1);
            assert_eq!(s[0].position, d0 + DVec3::Z * SEPARATION_M);
        }
    }

    #[test]
    fn a_drone_that_holds_keeps_the_point_where_it_began_to() {
        // Cornered above the walkers, d1 holds and d0 stops for it (d6 hovers over d0, so
        // that it cannot rise clear). Then the fleet's common GNSS error wanders 0.6 m: every
        // estimate moves by it while no drone moves. Each keeps the point where it began to
        // hold, so all stay as far apart as they are; d1 holding at its estimate instead
        // followed the error while d0 stayed, 0.6 m nearer to it.
        let (d0, d1) = (D0, D1);
        let (setpoints, mut motion) = cornered_and(d0 + DVec3::Z);
        let walker = walker();
        let mut held = [None; 7];
        let mut first = setpoints;
        separate(
            &mut first,
            &motion,
            &[true; 7],
            &walker,
            Margin::default(),
            f64::INFINITY,
            &mut held,
        );
        assert_eq!((first[0].position, first[1].position), (d0, d1));
        let drift = DVec3::new(-0.6, 0.0, 0.0);
        for m in motion.iter_mut().flatten() {
            m.0 += drift;
        }
        let mut later = setpoints;
        separate(
            &mut later,
            &motion,
            &[true; 7],
            &walker,
            Margin::default(),
            f64::INFINITY,
            &mut held,
        );
        assert_eq!((later[0].position, later[1].position), (d0, d1));
        assert_eq!((held[0], held[1]), (Some(d0), Some(d1)));
    }

    #[test]
    fn drones_cornered_under_one_that_climbs_away_climb_after_it() {
        // The end of a 300 s watch on the seed-47 plaza (30 drones at σ 1 m in a 5 m/s wind,
        // the pairing's switch cost at 8 s in a trial): each drone climbs straight up to its
        // own cruise layer on the way home, d0 from 1.2 m above the other two. d1 and d2, 2 m
        // apart beside and below d0, conflict with it (2.47 m at σ 1 m) and cannot step aside,
        // rise into d0 or sink onto the walkers' heads, so they hold; holding, they stopped d0
        // too, whose climb takes it away from them, and all three hovered there until the
        // run's time ran out. Flown here step by step on their estimates, each reaches its
        // layer, no two ever nearer than SEPARATION_M both across and in altitude.
        let walker = walker();
        let margin = Margin {
            horizontal_m: Environment::gnss(1.0).relative_error_m(),
            vertical_m: Environment::gnss(1.0).vertical_relative_error_m(),
        };
        let start = [
            DVec3::new(23.64, 5.95, 6.24),
            DVec3::new(25.55, 5.17, 5.0),
            DVec3::new(25.31, 7.18, 5.0),
        ];
        let goals = [16.0, 13.0, 10.0];
        let mut setpoints = start.map(|p| Setpoint {
            position: p,
            velocity: DVec3::ZERO,
            yaw: 0.0,
        });
        let mut motion = start.map(|p| Some((p, DVec3::ZERO)));
        let mut held = [None; 3];
        let dt = 0.05;
        for _ in 0..2000 {
            for (k, sp) in setpoints.iter_mut().enumerate() {
                let goal = start[k].truncate().extend(goals[k]);
                approach(sp, goal, 1.0, dt);
            }
            separate(
                &mut setpoints,
                &motion,
                &[true; 3],
                &walker,
                margin,
                f64::INFINITY,
                &mut held,
            );
            for (m, sp) in motion.iter_mut().zip(&setpoints) {
                let was = m.expect("flying").0;
                *m = Some((sp.position, (sp.position - was) / dt));
            }
            for (a, b) in [(0, 1), (0, 2), (1, 2)] {
                let (pa, pb) = (motion[a].unwrap().0, motion[b].unwrap().0);
                let apart = pa.truncate().distance(pb.truncate()) >= SEPARATION_M
                    || (pa.z - pb.z).abs() >= SEPARATION_M;
                assert!(apart, "d{a} at {pa}, d{b} at {pb}");
            }
        }
        for k in 0..3 {
            let at = motion[k].unwrap().0;
            assert!((at.z - goals[k]).abs() < 1e-6, "d{k} at {at}");
        }
    }
}
