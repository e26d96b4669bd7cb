//! How a watching drone gets to a configuration, and what the move costs it
//! ([`crate::surveil`](mod@crate::surveil)): straight across at the watch altitude where that
//! is clear, else round the buildings at that altitude ([`crate::detour`]), else over them in
//! its own cruise layer.

use crate::detour::DetourCache;
use crate::error::MissionError;
use crate::mission::Task;
use crate::path::{
    ceiling_within, clear_beside, path_within, polyline_length, up_across_down, CLEARANCE_M,
};
use crate::route::{stop_overhead_s, SETTLE_S};
use crate::surveil::SWITCH_S;
use crate::watch::{Watch, TRACK_RADIUS_M};
use argus_core::Scenario;
use glam::DVec3;

/// How far the climb-over way ([`way`]) goes straight across at the higher altitude of its
/// ends, m; farther it climbs to the drone's cruise layer ([`crate::path::path`]).
pub const DIRECT_M: f64 = 12.0;

/// How far a transit round tall obstacles keeps from everything, m
/// ([`crate::detour`]): the path clearance and as much again for tracking error and the
/// drones' giving way to each other.
pub const DETOUR_CLEARANCE_M: f64 = 2.0 * CLEARANCE_M;

/// How a drone gets from `from` to a watch at `to`: `None` when the watch itself takes it
/// there, straight across at the lower of the two altitudes, however far, where that way is
/// clear by `clearance_m` (the braking distance: a drone re-tasked on the way stops short of
/// anything; other drones at that altitude it gives way to, [`crate::setpoint`]); a drone
/// below the targets' heads (on its pad) climbs straight up to `to`'s altitude first, and
/// goes straight across from there, where that is clear; else the transit's points, ending
/// at `to`: round what stands taller ([`DetourCache`]) at the lower end's altitude (never
/// within [`CLEARANCE_M`] of the tallest target), rising or sinking at either end; where
/// that finds no way, the climb-over [`way`] in the drone's own cruise layer.
///
/// ```
/// use argus_sim::{approach::approach_to, detour::DetourCache};
/// use glam::DVec3;
/// let s = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
/// let round = DetourCache::new(&s, 2.0);
/// // Near and in the open, the watch flies there itself.
/// let (a, b) = (DVec3::new(5.0, 5.0, 4.0), DVec3::new(15.0, 5.0, 4.0));
/// assert_eq!(approach_to(&s, a, b, 5.0, (0, 3), &round).unwrap(), None);
/// // Far, beside the plaza, too; from the ground, after a climb.
/// let (a, b) = (DVec3::new(-10.0, 0.0, 4.0), DVec3::new(-10.0, 90.0, 4.0));
/// assert_eq!(approach_to(&s, a, b, 5.0, (0, 3), &round).unwrap(), None);
/// let pad = DVec3::new(-10.0, 0.0, 0.3);
/// let up = DVec3::new(-10.0, 0.0, 4.0);
/// assert_eq!(approach_to(&s, pad, b, 5.0, (0, 3), &round).unwrap(), Some(vec![up, b]));
/// // building3 stands between (10, 40) and (45, 40): the drone goes round it at 4 m, not
/// // over its roof at 18 m.
/// let (a, b) = (DVec3::new(10.0, 40.0, 4.0), DVec3::new(45.0, 40.0, 4.0));
/// let points = approach_to(&s, a, b, 5.0, (2, 3), &round).unwrap().unwrap();
/// assert!(points.len() >= 3);
/// assert!(points.iter().all(|p| p.z == 4.0));
/// assert_eq!(*points.last().unwrap(), b);
/// ```
pub fn approach_to(
    now: &Scenario,
    from: DVec3,
    to: DVec3,
    clearance_m: f64,
    layer: (usize, usize),
    detours: &DetourCache<'_>,
) -> Result<Option<Vec<DVec3>>, MissionError> {
    // Never lower than CLEARANCE_M above the tallest target: they walk into the way after it
    // was found clear.
    let heads = now
        .targets
        .iter()
        .map(|t| t.top() + CLEARANCE_M)
        .fold(0.0, f64::max);
    // Where the straight way is clear at the lower end, the watch itself takes the drone
    // there, to where its targets are by then rather than where they were; from below the
    // heads, after a climb straight up.
    if from.z >= heads.min(to.z) {
        if clear_beside(now, from, to, clearance_m) {
            return Ok(None);
        }
    } else {
        let up = from.truncate().extend(to.z);
        if clear_beside(now, up, to, clearance_m) {
            return Ok(Some(vec![up, to]));
        }
    }
    let z = heads.max(from.z.min(to.z));
    let (a, b) = (from.truncate(), to.truncate());
    let d = detours.at(z);
    let round = if d.sees(now, a, a) && d.sees(now, b, b) {
        detours.between(z, a, b)
    } else {
        None
    };
    let mut points = match round {
        Some(round) => {
            let mut points: Vec<DVec3> = std::iter::once(a.extend(z))
                .chain(round.iter().map(|p| p.extend(z)))
                .chain(std::iter::once(to))
                .collect();
            points.dedup_by(|p, q| p.distance(*q) < 1e-9);
            if points[0].distance(from) < 1e-9 {
                points.remove(0);
            }
            points
        }
        // Over them, as far from them as the way round (less its allowance for giving way).
        None => way(
            now,
            from,
            to,
            layer,
            CLEARANCE_M + detours.clearance_m() - DETOUR_CLEARANCE_M,
        )?,
    };
    // One short straight leg is the watch's own to fly.
    if points.len() == 1 && points[0].distance(from) <= TRACK_RADIUS_M {
        points.clear();
    }
    Ok(Some(points))
}

/// What moving a drone flying at `speed_mps` from `from` to a watch at `to` costs
/// ([`approach_to`], its straight ways `clearance_m` clear of everything:
/// [`Watch::clearance_m`]), s of its coverage: each straight leg at cruise speed and the
/// braking to a stop at its end ([`stop_overhead_s`]), and [`SWITCH_S`] more unless the watch
/// itself takes it less than [`TRACK_RADIUS_M`] (it keeps its targets in view on the way).
pub fn approach_s(
    now: &Scenario,
    from: DVec3,
    to: DVec3,
    speed_mps: f64,
    clearance_m: f64,
    layer: (usize, usize),
    detours: &DetourCache<'_>,
) -> Result<f64, MissionError> {
    Ok(
        match approach_to(now, from, to, clearance_m, layer, detours)? {
            None => approach_bound_s(from, to, speed_mps),
            Some(points) => {
                let brake = stop_overhead_s(speed_mps) - SETTLE_S;
                polyline_length(from, &points) / speed_mps
                    + (points.len() as f64 + 1.0) * brake
                    + SWITCH_S
            }
        },
    )
}

/// A lower bound of [`approach_s`] that needs no look at the scene: the straight way at
/// `speed_mps`, braking once at its end, and [`SWITCH_S`] for a move of more than
/// [`TRACK_RADIUS_M`].
///
/// ```
/// use argus_sim::{detour::DetourCache, approach::{approach_bound_s, approach_s}};
/// use glam::DVec3;
/// let s = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
/// let round = DetourCache::new(&s, 2.0);
/// let (a, b) = (DVec3::new(10.0, 40.0, 4.0), DVec3::new(45.0, 40.0, 4.0));
/// let flown = approach_s(&s, a, b, 4.0, 5.0, (0, 3), &round).unwrap();
/// assert!(approach_bound_s(a, b, 4.0) <= flown);
/// ```
pub fn approach_bound_s(from: DVec3, to: DVec3, speed_mps: f64) -> f64 {
    // A few metres' move keeps the targets in view on the way: no switch.
    let d = from.distance(to);
    let switch = if d > TRACK_RADIUS_M { SWITCH_S } else { 0.0 };
    d / speed_mps + stop_overhead_s(speed_mps) - SETTLE_S + switch
}

/// The tasks that take a drone from `from` to `w` and hold it there ([`approach_to`]): the
/// watch alone, or a transit before it.
pub fn tasks_to(
    now: &Scenario,
    from: DVec3,
    w: Watch,
    layer: (usize, usize),
    detours: &DetourCache<'_>,
) -> Result<Vec<Task>, MissionError> {
    let mut tasks = Vec::new();
    if let Some(points) = approach_to(now, from, w.position, w.clearance_m, layer, detours)? {
        if !points.is_empty() {
            tasks.push(Task::Fly { from, points });
        }
    }
    tasks.push(Task::Track(Box::new(w)));
    Ok(tasks)
}

/// The way from `a` to `b`, `clearance_m` clear of everything ([`ceiling_within`]): straight
/// across when they are within [`DIRECT_M`] and the way is clear at the higher of their
/// altitudes (rising or sinking at the lower end), else the climb-over [`path_within`] in the
/// drone's cruise layer. Ends at `b`.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// use glam::DVec3;
/// // Over building1 (24.212 m): 1 m clear, up to 26 m; 3 m clear (a GNSS error bound), 28 m.
/// let (a, b) = (DVec3::new(50.0, 27.0, 4.0), DVec3::new(65.0, 27.0, 4.0));
/// let top = |m| argus_sim::approach::way(&s, a, b, (0, 1), m).unwrap()[0].z;
/// assert_eq!((top(1.0), top(3.0)), (26.0, 28.0));
/// ```
pub fn way(
    now: &Scenario,
    a: DVec3,
    b: DVec3,
    layer: (usize, usize),
    clearance_m: f64,
) -> Result<Vec<DVec3>, MissionError> {
    let z = a.z.max(b.z);
    let clear =
        ceiling_within(now, a.truncate(), b.truncate(), clearance_m).is_ok_and(|top| top <= z);
    if a.distance(b) > DIRECT_M || !clear {
        return path_within(now, a, b, layer, clearance_m);
    }
    Ok(up_across_down(a, b, z))
}
