//! Watching moving targets (paper §5 and §8.4). Every `replan_s` the planner runs on where
//! the targets are now and offers its configurations (its set system); beside them stand the
//! configurations the drones hold or fly to, carried along with their targets. Drones and
//! configurations are paired greedily for the coverage they deliver over the next
//! [`HORIZON_S`] ([`assign_views`]): a configuration counts the targets it adds for the part of
//! the horizon left once the drone is there, so that transit counts as lost coverage, and a
//! move costs [`SWITCH_S`] more, so that a drone is not pulled away for a marginal gain. A
//! target whose drone changes is handed over. Between replans each drone keeps its pose
//! relative to the group it watches ([`Watch::follow`]): the group's rigid motion carries the
//! configuration along, and the group's velocity is fed forward.

use crate::error::MissionError;
use crate::mission::Task;
use crate::path::{ceiling_beside, clear, path, polyline_length, up_across_down, CLEARANCE_M};
use crate::watch::{Offer, Watch, TRACK_RADIUS_M};
use argus_core::file::SetSystem;
use argus_core::{PlanError, Scenario};
use glam::DVec3;

/// How much more the configuration a drone holds or flies to is worth than a new one covering
/// as many targets not yet covered: a new one must cover `1 + HOLD_BONUS` times as many.
pub const HOLD_BONUS: f64 = 1.0;

/// The planner run at each replan: a scenario in, the configurations to choose from out (its
/// set system), each of which covers what it says by the coverage predicate.
pub type Planner = dyn Fn(&Scenario) -> Result<SetSystem, PlanError> + Sync;

/// The default planner's configurations: those of BCPF sampling and the angular sweep in 2D,
/// on a camera narrowed by [`argus_3d::Margin`]'s default (so that a drone a few centimetres
/// off still covers what it was sent for; the claims hold for the real camera too), and those
/// of the slice planner, which has that margin already, in 3D.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/testbed-3.json".as_ref()).unwrap();
/// let sets = argus_sim::surveil::default_planner(&s).unwrap();
/// let coverage = argus_core::Coverage::new(&s);
/// for c in &sets.configurations {
///     let pose = argus_core::CameraPose {
///         position: glam::DVec2::from(c.position.xy),
///         heading: c.heading_deg.to_radians(),
///     };
///     for id in &c.covers {
///         assert!(coverage.check(&pose, s.target_index(id).unwrap()).is_ok());
///     }
/// }
/// ```
pub fn default_planner(s: &Scenario) -> Result<SetSystem, PlanError> {
    if s.is_3d() {
        argus_3d::plan_with_set_system(s, &argus_3d::Options::default()).map(|(_, sets)| sets)
    } else {
        let narrowed = Scenario {
            camera: argus_3d::Margin::default().narrow(&s.camera),
            ..s.clone()
        };
        let (_, trace) = argus_core::plan_traced(&narrowed, &argus_core::PlanOptions::default())?;
        Ok(SetSystem::planar(s, &trace.set_system))
    }
}

/// How to watch moving targets.
#[derive(Clone, Copy)]
pub struct Surveillance<'a> {
    /// Time between replans, s (> 0).
    pub replan_s: f64,
    /// How long the fleet watches, s; then every drone flies home and lands.
    pub until_s: f64,
    /// The planner run at each replan.
    pub planner: &'a Planner,
}

impl std::fmt::Debug for Surveillance<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Surveillance")
            .field("replan_s", &self.replan_s)
            .field("until_s", &self.until_s)
            .finish_non_exhaustive()
    }
}

/// The configurations of `sets`, 2D ones at `altitude`, leaving out those a drone cannot
/// hold: within [`CLEARANCE_M`] of something as tall
/// ([`clear`]); the planner's poses are points, a drone is not.
pub fn offers(sets: &SetSystem, now: &Scenario, altitude: f64) -> Vec<Offer> {
    let index: std::collections::HashMap<&str, usize> = now
        .targets
        .iter()
        .enumerate()
        .map(|(i, t)| (t.id.as_str(), i))
        .collect();
    sets.configurations
        .iter()
        .filter(|cam| {
            let p = cam.position.with_altitude(altitude);
            clear(now, p.truncate(), p.truncate(), p.z)
        })
        .map(|cam| {
            let mut covers: Vec<usize> = cam
                .covers
                .iter()
                .filter_map(|id| index.get(id.as_str()).copied())
                .collect();
            covers.sort_unstable();
            Offer {
                holder: None,
                position: cam.position.with_altitude(altitude),
                yaw: cam.heading_deg.to_radians(),
                tilt: cam.tilt_deg.unwrap_or(0.0).to_radians(),
                covers,
            }
        })
        .collect()
}

/// Two chosen configurations are at least this far apart, m: drones hold them side by side.
pub const SPACING_M: f64 = 2.5;

/// Up to `k` of `offers`, chosen greedily to cover the most targets, a held view's gain
/// counting [`HOLD_BONUS`] more, none within [`SPACING_M`] of one chosen before; ties go to
/// the earlier offer. Indices, ascending.
pub fn choose(offers: &[Offer], targets: usize, k: usize) -> Vec<usize> {
    let mut covered = vec![false; targets];
    let mut chosen: Vec<usize> = Vec::new();
    while chosen.len() < k {
        let value = |o: &Offer| {
            let gain = o.covers.iter().filter(|&&t| !covered[t]).count() as f64;
            if o.holder.is_some() {
                gain * (1.0 + HOLD_BONUS)
            } else {
                gain
            }
        };
        let spaced = |c: usize| {
            chosen
                .iter()
                .all(|&d| offers[d].position.distance(offers[c].position) >= SPACING_M)
        };
        let best = (0..offers.len())
            .filter(|&c| !chosen.contains(&c) && spaced(c))
            .map(|c| (c, value(&offers[c])))
            .filter(|&(_, v)| v > 0.0)
            .fold(None, |best: Option<(usize, f64)>, (c, v)| match best {
                Some((_, bv)) if bv >= v => best,
                _ => Some((c, v)),
            });
        let Some((best, _)) = best else { break };
        for &t in &offers[best].covers {
            covered[t] = true;
        }
        chosen.push(best);
    }
    chosen.sort_unstable();
    chosen
}

/// How far ahead a replan values coverage, s: a configuration is worth the targets it adds
/// times the part of the horizon left once the drone is there.
pub const HORIZON_S: f64 = 15.0;

/// How far ahead a replan plans, s: for where the targets will be, as their observed motion
/// predicts ([`crate::predict`]), once a drone sent now has settled there.
pub const LEAD_S: f64 = 1.0;

/// What a drone's move to another configuration costs beyond its flight, s of coverage: it
/// settles there, and the hysteresis that keeps a drone from being pulled away for a marginal
/// gain.
pub const SWITCH_S: f64 = 3.0;

/// Configurations for the drones, each drone at most one, chosen greedily to deliver the most
/// coverage over the next [`HORIZON_S`]: a pair (drone `k`, offer `c`) is worth the targets `c`
/// adds to those chosen before, each for the horizon less the time `eta(k, c)` it takes `k`
/// to be there (0 for the offer it holds, its flight plus [`SWITCH_S`] for any other). An
/// offer held by one drone is for that drone only; none is within [`SPACING_M`] of one chosen
/// before. Returns, per drone (`drones` of them), the offer chosen for it; drones whose every
/// move adds nothing get none.
pub fn assign_views(
    offers: &[Offer],
    targets: usize,
    drones: &[usize],
    eta: impl Fn(usize, usize) -> f64,
) -> Vec<Option<usize>> {
    let mut covered = vec![false; targets];
    let mut out: Vec<Option<usize>> = vec![None; drones.len()];
    let mut open = vec![true; offers.len()];
    // The time each pair's view would start.
    let start: Vec<Vec<f64>> = drones
        .iter()
        .map(|&k| {
            (0..offers.len())
                .map(|c| match offers[c].holder {
                    Some(h) if h == k => 0.0,
                    Some(_) => f64::INFINITY,
                    None => eta(k, c) + SWITCH_S,
                })
                .collect()
        })
        .collect();
    loop {
        let mut best: Option<(usize, usize, f64)> = None;
        for (i, row) in start.iter().enumerate() {
            if out[i].is_some() {
                continue;
            }
            for (c, &t0) in row.iter().enumerate() {
                let left = HORIZON_S - t0;
                if left <= 0.0 || !open[c] {
                    continue;
                }
                let gain = offers[c].covers.iter().filter(|&&t| !covered[t]).count() as f64 * left;
                if gain > best.map_or(0.0, |b| b.2) {
                    best = Some((i, c, gain));
                }
            }
        }
        let Some((i, c, _)) = best else { break };
        open[c] = false;
        let crowded = out
            .iter()
            .flatten()
            .any(|&d| offers[d].position.distance(offers[c].position) < SPACING_M);
        if crowded {
            continue;
        }
        for &t in &offers[c].covers {
            covered[t] = true;
        }
        out[i] = Some(c);
    }
    out
}

/// How far a watch takes its drone straight across at the watch's altitude, m; farther moves
/// are flown in the drone's cruise layer ([`tasks_to`]).
pub const DIRECT_M: f64 = 12.0;

/// The tasks that take a drone from `from` to `w` and hold it there: straight across when
/// the way is clear ([`way`]), a climb-over path otherwise.
pub fn tasks_to(
    now: &Scenario,
    from: DVec3,
    w: Watch,
    layer: (usize, usize),
) -> Result<Vec<Task>, MissionError> {
    // Near, where the straight way is clear even at the lower end, the watch itself takes the
    // drone there, to where its targets are by then rather than where they were; farther, the
    // drone flies in its own cruise layer, which keeps the transits of two drones apart.
    let low = from.z.min(w.position.z);
    if from.distance(w.position) <= DIRECT_M
        && ceiling_beside(
            now,
            from.truncate(),
            w.position.truncate(),
            w.clearance_m,
            CLEARANCE_M,
        )
        .is_ok_and(|top| top <= low)
    {
        return Ok(vec![Task::Track(Box::new(w))]);
    }
    let points = way(now, from, w.position, layer)?;
    let mut tasks = Vec::new();
    if points.len() > 1
        || points
            .first()
            .is_some_and(|p| p.distance(from) > TRACK_RADIUS_M)
    {
        tasks.push(Task::Fly(points));
    }
    tasks.push(Task::Track(Box::new(w)));
    Ok(tasks)
}

/// The way from `a` to `b`: straight across when they are within [`DIRECT_M`] and the way is
/// [`clear`] at the higher of their altitudes (rising or sinking at the lower end), else the
/// climb-over [`path`] in the drone's cruise layer. Ends at `b`.
pub fn way(
    now: &Scenario,
    a: DVec3,
    b: DVec3,
    layer: (usize, usize),
) -> Result<Vec<DVec3>, MissionError> {
    let z = a.z.max(b.z);
    if a.distance(b) > DIRECT_M || !clear(now, a.truncate(), b.truncate(), z) {
        return path(now, a, b, layer);
    }
    Ok(up_across_down(a, b, z))
}

/// The length of [`way`], m.
pub fn travel(
    now: &Scenario,
    from: DVec3,
    to: DVec3,
    layer: (usize, usize),
) -> Result<f64, MissionError> {
    Ok(polyline_length(from, &way(now, from, to, layer)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use argus_core::file::read_scenario;
    use glam::DVec2;

    fn offer(covers: &[usize], holder: Option<usize>) -> Offer {
        Offer {
            holder,
            position: DVec3::ZERO,
            yaw: 0.0,
            tilt: 0.0,
            covers: covers.to_vec(),
        }
    }

    #[test]
    fn choose_covers_most_and_keeps_held_views_unless_clearly_beaten() {
        let s = read_scenario("../datasets/paper-small.json".as_ref()).unwrap();
        let sets = default_planner(&s).unwrap();
        let all = offers(&sets, &s, 2.0);
        // Enough drones: a cover of everything any configuration covers, no more than greedy
        // set cover needs.
        let union = |cs: &mut dyn Iterator<Item = &Offer>| {
            cs.flat_map(|o| o.covers.iter().copied())
                .collect::<std::collections::BTreeSet<usize>>()
        };
        let enough = choose(&all, s.targets.len(), usize::MAX);
        assert_eq!(
            union(&mut enough.iter().map(|&c| &all[c])),
            union(&mut all.iter())
        );
        let plan = argus_core::plan(&s, &Default::default()).unwrap();
        assert!(enough.len() <= plan.cameras.len() + 1, "{}", enough.len());
        // Greedy: the first pick covers the most.
        let one = choose(&all, s.targets.len(), 1);
        let most = all.iter().map(|o| o.covers.len()).max().unwrap();
        assert_eq!(all[one[0]].covers.len(), most);
        // A held view of 2 is worth a new one of 4 (the tie goes to the earlier offer), not
        // one of 5.
        assert_eq!(HOLD_BONUS, 1.0);
        let held = offer(&[0, 1], Some(0));
        assert_eq!(
            choose(&[held.clone(), offer(&[2, 3, 4, 5], None)], 7, 1),
            vec![0]
        );
        assert_eq!(
            choose(&[held, offer(&[2, 3, 4, 5, 6], None)], 7, 1),
            vec![1]
        );
        // Two drones cannot hold one spot: of two offers at one place, one is taken.
        assert_eq!(
            choose(&[offer(&[0], None), offer(&[1], None)], 2, 2),
            vec![0]
        );
        let apart = Offer {
            position: DVec3::X * SPACING_M,
            ..offer(&[1], None)
        };
        assert_eq!(choose(&[offer(&[0], None), apart], 2, 2), vec![0, 1]);
        // Nothing left to gain: fewer than k.
        assert_eq!(
            choose(&[offer(&[0], None), offer(&[0], None)], 1, 2),
            vec![0]
        );
    }

    #[test]
    fn a_watch_follows_its_targets_and_keeps_out_of_walls() {
        let mut s = read_scenario("../datasets/testbed-3.json".as_ref()).unwrap();
        let sets = default_planner(&s).unwrap();
        let w = offers(&sets, &s, 2.0)[0].watch(&s, 0.0, 1.0);
        assert_eq!(w.follow(&s, w.position), (w.position, w.yaw));
        // Move every target 1 m east: the watch moves with them and looks the same way.
        let east = DVec2::X;
        for t in &mut s.targets {
            t.a += east;
            t.b += east;
        }
        s.obstacles.clear();
        let (at, yaw) = w.follow(&s, w.position);
        assert!((at - w.position - east.extend(0.0)).length() < 1e-9);
        assert!((yaw - w.yaw).abs() < 1e-9);
        // A wall across the way: it stays and only turns.
        let wall = argus_core::Obstacle {
            id: "w".into(),
            points: vec![
                w.position.truncate() + DVec2::new(0.5, -5.0),
                w.position.truncate() + DVec2::new(0.5, 5.0),
            ],
            closed: false,
            height: None,
        };
        s.obstacles.push(wall);
        let (at, _) = w.follow(&s, w.position);
        assert_eq!(at, w.position);
    }
}
