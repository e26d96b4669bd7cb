//! One drone's mission, step by step: what it does now ([`Phase`]), where its setpoint goes,
//! when it has arrived, and the shot it takes.

use crate::checker::Checker;
use crate::controller::{Setpoint, State};
use crate::mission::Task;
use crate::options::SimOptions;
use crate::pace::{approach, paced, LANDING_MPS};
use crate::report::{Capture, Event, EventKind, SimReport, SortieFlown};
use crate::setpoint::KEEP_OUT_M;
use crate::watch::TRACK_RADIUS_M;
use argus_core::file::Plan;
use argus_core::geometry::normalize_signed;
use argus_core::Scenario;
use glam::DVec3;

/// A drone has arrived at a point when it is this close to it, m (and slower than
/// [`STILL_MPS`]); on a GNSS estimate, farther ([`arrival`]).
const ARRIVED_M: f64 = 0.05;

/// A drone is still when slower than this, m/s; on a GNSS estimate, faster ([`arrival`]).
const STILL_MPS: f64 = 0.1;

/// How long a drone on a GNSS estimate takes to come to a point, s: its arrival is told no
/// finer than its estimate wanders in this long ([`arrival`]).
const SETTLE_S: f64 = 1.0;

/// Within what distance, m, and below what speed, m/s, a drone flying on `o`'s estimate has
/// come to a point: [`ARRIVED_M`] and [`STILL_MPS`], each widened by how far the estimate
/// wanders in [`SETTLE_S`] ([`crate::Environment::wander_m`]). The controller holds the
/// estimate on the setpoint, so the drone moves with the estimate's wander: at σ 1 m it is
/// about 0.27 m in a second, and a drone held to 5 cm and 0.1 m/s waits for a lull in it
/// (5.4 s a viewpoint on open ground, `tests/fly.rs`).
fn arrival(o: &SimOptions) -> (f64, f64) {
    let wander = o.environment.wander_m(SETTLE_S);
    (ARRIVED_M + wander, STILL_MPS + wander / SETTLE_S)
}

/// A drone is turned to a camera's heading when within this of it, degrees.
const ALIGNED_DEG: f64 = 1.0;

/// A watching drone has arrived at its configuration when this close to where the watch
/// wants it, m (widened on a GNSS estimate as [`arrival`] is), and turned to within
/// [`WATCH_ALIGNED_DEG`].
const WATCH_ARRIVED_M: f64 = 0.25;

/// See [`WATCH_ARRIVED_M`], degrees.
const WATCH_ALIGNED_DEG: f64 = 2.0;

/// A landing drone is down when this close to the ground, m (and vertically slower than
/// [`STILL_MPS`]).
const TOUCHDOWN_M: f64 = 0.05;

/// What a drone is doing now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Phase {
    /// On the pad, before take-off.
    Ready,
    /// Working on task `i`; `since` is when it started, `leg` the path point aimed at.
    Task { i: usize, since: f64, leg: usize },
    /// Landed, motors off.
    Done,
    /// Removed from the run.
    Failed,
}

/// Where a drone really is, beside the [`State`] it flies on.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Truth {
    pub position: DVec3,
    pub velocity: DVec3,
    /// The yaw estimate's error: the camera pans by `setpoint yaw − heading_error`.
    pub heading_error: f64,
}

/// How far a drone flying in wind may lag its setpoint along a path before the setpoint waits
/// for it, m.
const MAX_LAG_M: f64 = 1.0;

/// A landing drone whose setpoint is farther than this from over the place it comes down
/// goes back over it before it descends, m.
const OVER_M: f64 = 0.25;

/// It goes back over its place ([`OVER_M`]) this far above the keep-out of the drones
/// standing about it, m.
const OVER_STANDING_M: f64 = 0.3;

/// How far off its path a setpoint may be before a flight task puts it back on, m.
const ON_PATH_M: f64 = 1e-3;

/// The point of the segment `a`–`b` nearest to `p`.
fn closest_on_segment(a: DVec3, b: DVec3, p: DVec3) -> DVec3 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + ab * t
}

/// One physics step of one drone, and what every drone's step reads.
#[derive(Clone, Copy)]
pub(crate) struct Moment<'a> {
    /// Simulated time, s.
    pub t: f64,
    /// The physics step, s.
    pub dt: f64,
    /// The drone.
    pub k: usize,
    /// What it knows of itself (the estimate).
    pub state: &'a State,
    /// Where it really is.
    pub actual: &'a Truth,
    /// Its estimated yaw, radians.
    pub yaw_now: f64,
    /// The run's options.
    pub o: &'a SimOptions,
    /// The plan flown (empty when watching).
    pub plan: &'a Plan,
    /// The scene now: targets where they are at `t`.
    pub now: &'a Scenario,
    /// The energy the drone has spent so far, J.
    pub energy_j: f64,
    /// Where it comes down when it lands: its pad, or beside it where another drone stands
    /// too near the pad ([`crate::mission::Pads::touchdown`]).
    pub touchdown: DVec3,
}

/// Whether a drone in `phase` with these `tasks` has its motors running: working on a task
/// other than a battery swap.
pub(crate) fn motors_on(phase: &Phase, tasks: &[Task]) -> bool {
    match phase {
        Phase::Task { i, .. } => !matches!(tasks.get(*i), Some(Task::Swap { .. })),
        _ => false,
    }
}

/// Whether a drone in `phase` with these `tasks` is landing ([`Task::Land`]).
pub(crate) fn landing(phase: &Phase, tasks: &[Task]) -> bool {
    match phase {
        Phase::Task { i, .. } => matches!(tasks.get(*i), Some(Task::Land)),
        _ => false,
    }
}

/// Whether a drone in `phase` with these `tasks` is on a transit ([`Task::Fly`]).
pub(crate) fn in_transit(phase: &Phase, tasks: &[Task]) -> bool {
    match phase {
        Phase::Task { i, .. } => matches!(tasks.get(*i), Some(Task::Fly { .. })),
        _ => false,
    }
}

/// Whether a drone in `phase` with these `tasks`, its setpoint at `at`, is on its way to a
/// configuration in the scene `now`: on a transit, or flown there by its watch
/// ([`Task::Track`]) from farther than [`TRACK_RADIUS_M`] (nearer, it keeps its targets in
/// view on the way).
pub(crate) fn en_route(phase: &Phase, tasks: &[Task], at: DVec3, now: &Scenario) -> bool {
    match phase {
        Phase::Task { i, .. } => match tasks.get(*i) {
            Some(Task::Fly { .. }) => true,
            Some(Task::Track(w)) => w.follow(now, at).0.distance(at) > TRACK_RADIUS_M,
            _ => false,
        },
        _ => false,
    }
}

/// Move drone `m.k`'s mission on by one step: pick the setpoint, detect arrival, capture.
pub(crate) fn advance(
    tasks: &mut [Task],
    phase: &mut Phase,
    sp: &mut Setpoint,
    tilt: &mut f64,
    m: &Moment<'_>,
    report: &mut SimReport,
) {
    let Moment {
        t,
        dt,
        k,
        state,
        actual,
        yaw_now,
        o,
        plan,
        now,
        energy_j,
        touchdown,
    } = *m;
    let event = |report: &mut SimReport, kind: EventKind, text: String| {
        report.events.push(Event {
            t,
            drone: Some(k),
            kind,
            text,
        })
    };
    let take_off = |report: &mut SimReport, text: String| {
        event(report, EventKind::Takeoff, text);
        report.sorties.push(SortieFlown {
            drone: k,
            takeoff_s: t,
            takeoff_energy_j: energy_j,
            landed: None,
        });
    };
    loop {
        match *phase {
            Phase::Done | Phase::Failed => return,
            Phase::Ready => {
                if tasks.iter().all(|x| *x == Task::Land) {
                    *phase = Phase::Done;
                    return;
                }
                take_off(report, format!("d{} takes off", k + 1));
                *phase = Phase::Task {
                    i: 0,
                    since: t,
                    leg: 0,
                };
            }
            Phase::Task { i, since, leg } => {
                let Some(task) = tasks.get(i) else {
                    *phase = Phase::Done;
                    return;
                };
                let next = Phase::Task {
                    i: i + 1,
                    since: t,
                    leg: 0,
                };
                match task {
                    Task::Fly { from, points } => {
                        let goal = points[leg];
                        // Back onto the leg, which is what was checked clear: keeping flying
                        // drones apart may have set the setpoint aside for a step, and the way
                        // on from there is not.
                        let start = if leg == 0 { *from } else { points[leg - 1] };
                        let on_path = closest_on_segment(start, goal, sp.position);
                        if on_path.distance(sp.position) > ON_PATH_M {
                            sp.position = on_path;
                        }
                        // In wind, the setpoint waits for a drone that lags it (a headwind
                        // beyond what the tilt can hold), so that it never cuts a corner of
                        // its path. It waits without feed-forward, which would otherwise hold
                        // the drone where it is, short of the setpoint.
                        if o.environment.windy() && state.position.distance(sp.position) > MAX_LAG_M
                        {
                            sp.velocity = DVec3::ZERO;
                            return;
                        }
                        let speed = paced(o.speed_mps, sp, state.position, state.velocity);
                        if !approach(sp, goal, speed, dt) {
                            return;
                        }
                        if leg + 1 < points.len() {
                            *phase = Phase::Task {
                                i,
                                since,
                                leg: leg + 1,
                            };
                            return;
                        }
                        let (near, still) = arrival(o);
                        let settled =
                            state.position.distance(goal) < near && state.velocity.length() < still;
                        if !settled {
                            return;
                        }
                        *phase = next;
                    }
                    Task::Capture {
                        camera,
                        yaw,
                        tilt: want,
                        dwell_s,
                    } => {
                        // Turn the setpoint at the yaw rate, the gimbal at once.
                        let turn = normalize_signed(yaw - sp.yaw);
                        sp.yaw += turn.clamp(-o.yaw_rate * dt, o.yaw_rate * dt);
                        *tilt = *want;
                        let (near, still) = arrival(o);
                        let aligned = normalize_signed(yaw_now - yaw).abs()
                            < ALIGNED_DEG.to_radians()
                            && state.position.distance(sp.position) < near
                            && state.velocity.length() < still;
                        if leg == 0 {
                            if !aligned {
                                return;
                            }
                            event(
                                report,
                                EventKind::Arrive,
                                format!("d{} at {}", k + 1, plan.cameras[*camera].id),
                            );
                            *phase = Phase::Task {
                                i,
                                since: t,
                                leg: 1,
                            };
                            return;
                        }
                        if t - since < *dwell_s {
                            return;
                        }
                        let cam = &plan.cameras[*camera];
                        let planned_position = cam.position.with_altitude(o.altitude);
                        let scenario = now;
                        let checker = Checker::new(now);
                        let planned: Vec<usize> = cam
                            .covers
                            .iter()
                            .filter_map(|id| scenario.target_index(id))
                            .collect();
                        // The stabilised gimbal holds the planned pan and tilt; the body's yaw only
                        // has to bring it within the gimbal's pan range.
                        let covered =
                            checker.covered(actual.position, *yaw - actual.heading_error, *tilt);
                        let kept = planned.iter().filter(|x| covered.contains(x)).count();
                        event(
                            report,
                            EventKind::Capture,
                            format!(
                                "d{} captures at {}: {kept} of its {} targets, {} in all",
                                k + 1,
                                cam.id,
                                planned.len(),
                                covered.len()
                            ),
                        );
                        report.captures.push(Capture {
                            drone: k,
                            camera: *camera,
                            t,
                            position_error_m: actual.position.distance(planned_position),
                            covered,
                            planned,
                        });
                        *phase = next;
                    }
                    Task::Track(w) => {
                        // Slide the setpoint towards where the watch wants it at cruise
                        // speed; turn at the yaw rate; the gimbal at once.
                        let (want, yaw) = w.follow(now, sp.position);
                        // Once with the group, move with it: its velocity is fed forward.
                        let speed = paced(o.speed_mps, sp, state.position, state.velocity);
                        if approach(sp, want, speed, dt) {
                            sp.velocity = w.velocity(now, t).extend(0.0);
                        }
                        let turn = normalize_signed(yaw - sp.yaw);
                        sp.yaw += turn.clamp(-o.yaw_rate * dt, o.yaw_rate * dt);
                        *tilt = w.tilt;
                        if leg == 0
                            && normalize_signed(yaw_now - yaw).abs()
                                < WATCH_ALIGNED_DEG.to_radians()
                            && state.position.distance(want)
                                < WATCH_ARRIVED_M + o.environment.wander_m(SETTLE_S)
                        {
                            event(
                                report,
                                EventKind::Arrive,
                                format!("d{} at its configuration", k + 1),
                            );
                            *phase = Phase::Task { i, since, leg: 1 };
                        }
                        return;
                    }
                    Task::Swap { s } => {
                        // On the pad, motors off; then on with a fresh battery, from where the
                        // drone stands.
                        if t - since < *s {
                            return;
                        }
                        sp.position = state.position;
                        sp.velocity = DVec3::ZERO;
                        // The transit after it starts there too, not on the pad's centre.
                        if let Some(Task::Fly { from, .. }) = tasks.get_mut(i + 1) {
                            *from = sp.position;
                        }
                        take_off(report, format!("d{} takes off on a fresh battery", k + 1));
                        *phase = next;
                    }
                    Task::Land => {
                        let ground = touchdown + DVec3::Z * o.vehicle.radius_m;
                        if leg == 0 {
                            sp.position = state.position.truncate().extend(sp.position.z);
                            *phase = Phase::Task { i, since, leg: 1 };
                            return;
                        }
                        // Touch-down is sensed (the ground stops the descent), not estimated:
                        // the motors stop however far the estimate has drifted, and however the
                        // wind slides the drone along the ground.
                        if actual.position.z < ground.z + TOUCHDOWN_M
                            && actual.velocity.z.abs() < STILL_MPS
                        {
                            event(report, EventKind::Land, format!("d{} lands", k + 1));
                            if let Some(s) = report.sorties.iter_mut().rev().find(|s| s.drone == k)
                            {
                                s.landed = Some((t, energy_j));
                            }
                            *phase = if i + 1 < tasks.len() {
                                next
                            } else {
                                Phase::Done
                            };
                            return;
                        }
                        // Down onto its place. A setpoint more than OVER_M off it (set aside
                        // from a drone standing near, which the drone drifted towards in a
                        // gust, or the place moved beside the pad) goes back over it first,
                        // high enough to pass over the drones standing about it: sliding down
                        // the slope from there to the place passes over them low, and the
                        // keep-out pushes it off again.
                        if sp.position.truncate().distance(ground.truncate()) > OVER_M {
                            let over = ground.z
                                + KEEP_OUT_M
                                + o.environment.relative_error_m()
                                + OVER_STANDING_M;
                            let to = if sp.position.z < over {
                                sp.position.truncate().extend(over)
                            } else {
                                ground.truncate().extend(sp.position.z)
                            };
                            approach(sp, to, LANDING_MPS, dt);
                            *phase = Phase::Task { i, since, leg: 1 };
                            return;
                        }
                        if leg == 1 {
                            if approach(sp, ground, LANDING_MPS, dt) {
                                *phase = Phase::Task { i, since, leg: 2 };
                            }
                            return;
                        }
                        // At the estimated ground and not down yet, the estimate reads high:
                        // descend on until the ground is felt, as a land detector does.
                        sp.velocity = DVec3::NEG_Z * LANDING_MPS;
                        sp.position += sp.velocity * dt;
                        return;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use argus_core::Camera;
    use glam::DMat3;

    /// One step of a drone on `tasks` with its setpoint at `at`, estimate and truth there too.
    fn step(tasks: &mut [Task], leg: usize, at: DVec3) -> Setpoint {
        let scene = Scenario::new("open", Camera::new_deg(90.0, 10.0));
        let plan = Plan::new(&scene, "");
        let state = State {
            position: at,
            velocity: DVec3::ZERO,
            attitude: DMat3::IDENTITY,
            rate: DVec3::ZERO,
        };
        let actual = Truth {
            position: at,
            velocity: DVec3::ZERO,
            heading_error: 0.0,
        };
        let o = SimOptions::default();
        let m = Moment {
            t: 1.0,
            dt: 0.01,
            k: 0,
            state: &state,
            actual: &actual,
            yaw_now: 0.0,
            o: &o,
            plan: &plan,
            now: &scene,
            energy_j: 0.0,
            touchdown: DVec3::ZERO,
        };
        let mut sp = Setpoint {
            position: at,
            velocity: DVec3::ZERO,
            yaw: 0.0,
        };
        let mut phase = Phase::Task {
            i: 0,
            since: 0.0,
            leg,
        };
        advance(
            tasks,
            &mut phase,
            &mut sp,
            &mut 0.0,
            &m,
            &mut SimReport::default(),
        );
        sp
    }

    fn fly() -> Vec<Task> {
        vec![Task::Fly {
            from: DVec3::new(0.0, 0.0, 5.0),
            points: vec![DVec3::new(10.0, 0.0, 5.0), DVec3::new(10.0, 10.0, 5.0)],
        }]
    }

    #[test]
    fn a_setpoint_set_aside_on_the_first_leg_goes_back_onto_it() {
        // Set 2 m aside from the leg from `from` to the first point (y = 0).
        let sp = step(&mut fly(), 0, DVec3::new(3.0, 2.0, 5.0));
        assert!(sp.position.y.abs() < 1e-9, "{}", sp.position);
        assert!(
            sp.position.x > 3.0 && sp.position.x < 3.1,
            "{}",
            sp.position
        );
    }

    #[test]
    fn a_setpoint_set_aside_on_a_later_leg_goes_back_onto_it() {
        // Set 2 m aside from the second leg (x = 10).
        let sp = step(&mut fly(), 1, DVec3::new(12.0, 4.0, 5.0));
        assert!((sp.position.x - 10.0).abs() < 1e-9, "{}", sp.position);
        assert!(
            sp.position.y > 4.0 && sp.position.y < 4.1,
            "{}",
            sp.position
        );
    }

    #[test]
    fn after_a_battery_swap_the_transit_starts_where_the_drone_stands() {
        let pad = DVec3::new(0.0, 0.0, 0.2);
        let stands = DVec3::new(0.6, -0.4, 0.2);
        let mut tasks = vec![
            Task::Swap { s: 0.5 },
            Task::Fly {
                from: pad,
                points: vec![DVec3::new(0.0, 0.0, 5.0)],
            },
        ];
        let sp = step(&mut tasks, 0, stands);
        assert_eq!(
            tasks[1],
            Task::Fly {
                from: stands,
                points: vec![DVec3::new(0.0, 0.0, 5.0)]
            }
        );
        // It climbs from where it stands, not from the pad's centre it was set onto.
        assert!(sp.position.truncate().distance(stands.truncate()) < 0.05);
    }

    #[test]
    fn a_landing_drone_set_aside_goes_back_over_its_place_before_it_descends() {
        // Its place is the origin. Set aside 1 m east and low, among the drones standing about
        // it, it climbs first; high enough, it goes across; over its place, it descends.
        let mut land = [Task::Land];
        let low = step(&mut land, 1, DVec3::new(1.0, 0.0, 1.0));
        assert_eq!(low.position.truncate(), glam::DVec2::new(1.0, 0.0));
        assert!(low.position.z > 1.0, "{}", low.position);
        let high = step(&mut land, 1, DVec3::new(1.0, 0.0, 2.0));
        assert!(
            high.position.x < 1.0 && high.position.z == 2.0,
            "{}",
            high.position
        );
        let over = step(&mut land, 1, DVec3::new(0.1, 0.0, 2.0));
        assert!(over.position.z < 2.0, "{}", over.position);
    }
}
