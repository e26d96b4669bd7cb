//! Ways through the scene: the lowest altitude that clears a leg ([`ceiling`]), the climb-over
//! paths the drones fly in their cruise layers ([`path`]), and what they cost ([`flight_length`]).

use crate::error::MissionError;
use argus_core::geometry::{point_segment_distance, segments_intersect, Segment};
use argus_core::Scenario;
use glam::{DVec2, DVec3};

/// Horizontal clearance kept from obstacles and targets, and vertical clearance above them, m.
pub const CLEARANCE_M: f64 = 1.0;

/// Vertical spacing of the drones' cruise layers, m: of `n` drones, drone k cruises only at
/// altitudes `(k + j·n) · LAYER_M`, the lowest such one that clears its leg, so that the
/// transits of two drones never share an altitude.
pub const LAYER_M: f64 = 1.0;

/// The lowest altitude at which a drone can fly straight from `a` to `b` (horizontally): the
/// top of everything within [`CLEARANCE_M`] of the way (or across it, or enclosing an end or
/// its middle) plus [`CLEARANCE_M`]; 0 over open ground. An obstacle without a height near the
/// way cannot be flown over: its id is the error.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// use glam::DVec2;
/// // Across building1 (24.212 m tall), and outside the plaza over open ground.
/// let over = argus_sim::path::ceiling(&s, DVec2::new(50.0, 27.0), DVec2::new(65.0, 27.0));
/// assert!((over.unwrap() - 25.212).abs() < 1e-9);
/// let open = argus_sim::path::ceiling(&s, DVec2::new(-20.0, -5.0), DVec2::new(-5.0, -5.0));
/// assert_eq!(open, Ok(0.0));
/// ```
pub fn ceiling(scenario: &Scenario, a: DVec2, b: DVec2) -> Result<f64, Unclimbable> {
    ceiling_within(scenario, a, b, CLEARANCE_M)
}

/// A way that passes an obstacle without a height: nothing tells how high to climb.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("obstacle {obstacle} has no height to climb over")]
pub struct Unclimbable {
    /// The obstacle's id.
    pub obstacle: String,
}

/// [`ceiling`] keeping `clearance` metres (instead of [`CLEARANCE_M`]) from everything, for
/// drones whose navigation error needs more room.
pub fn ceiling_within(
    scenario: &Scenario,
    a: DVec2,
    b: DVec2,
    clearance: f64,
) -> Result<f64, Unclimbable> {
    ceiling_beside(scenario, a, b, clearance, clearance)
}

/// [`ceiling`] over what comes within `horizontal` metres of the way, `vertical` metres above
/// its top: for a drone that may slide `horizontal` metres aside (braking from speed) but
/// holds its altitude.
///
/// ```
/// // A wall 10 m tall, 3 m east of a way north: clear of it within 1 m, not within 5 m.
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 60, "r_max": 10},
///     "targets": [{"id": "t", "a": [20, 0], "b": [20, 1], "height": 1.8}],
///     "obstacles": [{"id": "w", "points": [[3, 0], [3, 10]], "height": 10}]}"#,
///     "s.json", "s").unwrap();
/// use glam::DVec2;
/// let (a, b) = (DVec2::new(0.0, 0.0), DVec2::new(0.0, 10.0));
/// assert_eq!(argus_sim::path::ceiling_beside(&s, a, b, 1.0, 1.0).unwrap(), 0.0);
/// assert_eq!(argus_sim::path::ceiling_beside(&s, a, b, 5.0, 1.0).unwrap(), 11.0);
/// ```
pub fn ceiling_beside(
    scenario: &Scenario,
    a: DVec2,
    b: DVec2,
    horizontal: f64,
    vertical: f64,
) -> Result<f64, Unclimbable> {
    let clearance = horizontal;
    let way = Segment::new(a, b);
    // What lies beyond the way's box widened by the clearance is neither near nor across.
    let (lo, hi) = (a.min(b) - clearance, a.max(b) + clearance);
    let beyond = |(l, h): (DVec2, DVec2)| l.x > hi.x || l.y > hi.y || h.x < lo.x || h.y < lo.y;
    let near = |s: &Segment| {
        if beyond((s.a.min(s.b), s.a.max(s.b))) {
            return false;
        }
        segments_intersect(&way, s)
            || [
                point_segment_distance(s.a, &way),
                point_segment_distance(s.b, &way),
                point_segment_distance(way.a, s),
                point_segment_distance(way.b, s),
            ]
            .iter()
            .any(|&d| d < clearance)
    };
    let mut top: f64 = 0.0;
    for o in &scenario.obstacles {
        // An obstacle wholly beyond the widened box neither encloses the way nor comes near.
        let bounds = o
            .points
            .iter()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(l, h), &p| {
                (l.min(p), h.max(p))
            });
        if beyond(bounds) {
            continue;
        }
        let encloses = o.closed && [a, b, way.midpoint()].iter().any(|&p| inside(&o.points, p));
        if encloses || o.edges().any(|e| near(&e)) {
            match o.height {
                Some(h) => top = top.max(h + vertical),
                None => {
                    return Err(Unclimbable {
                        obstacle: o.id.clone(),
                    })
                }
            }
        }
    }
    for t in &scenario.targets {
        if near(&t.segment()) {
            top = top.max(t.top() + vertical);
        }
    }
    Ok(top)
}

/// A path from `a` to `b` for drone `layer.0` of `layer.1`: up to the lowest of its cruise
/// layers ([`LAYER_M`]) above both ends and the [`ceiling`] of the leg, across, and down.
pub fn path(
    scenario: &Scenario,
    a: DVec3,
    b: DVec3,
    layer: (usize, usize),
) -> Result<Vec<DVec3>, MissionError> {
    path_within(scenario, a, b, layer, CLEARANCE_M)
}

/// [`path`] over the [`ceiling_within`] `clearance` metres.
pub fn path_within(
    scenario: &Scenario,
    a: DVec3,
    b: DVec3,
    layer: (usize, usize),
    clearance: f64,
) -> Result<Vec<DVec3>, MissionError> {
    let top = ceiling_within(scenario, a.truncate(), b.truncate(), clearance)
        .map_err(|e| MissionError::Unbounded {
            from: a.to_array(),
            to: b.to_array(),
            obstacle: e.obstacle,
        })?
        .max(a.z.max(b.z));
    Ok(up_across_down(a, b, layer_altitude(layer, top)))
}

/// The lowest cruise layer of drone `layer.0` of `layer.1` ([`LAYER_M`]) not below `floor`.
///
/// ```
/// // Drone 2 of 3 cruises at 2, 5, 8, … m.
/// assert_eq!(argus_sim::path::layer_altitude((2, 3), 4.0), 5.0);
/// assert_eq!(argus_sim::path::layer_altitude((2, 3), 5.0), 5.0);
/// assert_eq!(argus_sim::path::layer_altitude((2, 3), 0.0), 2.0);
/// ```
pub fn layer_altitude(layer: (usize, usize), floor: f64) -> f64 {
    let (k, n) = (layer.0 as f64, layer.1.max(1) as f64);
    let j = ((floor / LAYER_M - k) / n).ceil().max(0.0);
    (k + j * n) * LAYER_M
}

/// How far a drone flies from `a` to `b`: the length of the climb-over [`path`] of a fleet of
/// one (up to the lowest whole metre above the leg's [`ceiling`], across, down); the straight
/// distance where the leg passes an obstacle without a height, which no path crosses. The
/// same both ways: a routing cost ([`argus_mtsp::Cost`]) that prices the legs as flown.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// use glam::DVec3;
/// // Over building1 (24.212 m): up to 26 m, 15 m across, down again.
/// let (a, b) = (DVec3::new(50.0, 27.0, 4.0), DVec3::new(65.0, 27.0, 4.0));
/// assert!((argus_sim::path::flight_length(&s, a, b) - (22.0 + 15.0 + 22.0)).abs() < 1e-9);
/// ```
pub fn flight_length(scenario: &Scenario, a: DVec3, b: DVec3) -> f64 {
    flight_length_within(scenario, a, b, CLEARANCE_M)
}

/// [`flight_length`] with its climbs `clearance_m` clear of the obstacles ([`path_within`]):
/// the legs as a fleet flying on a GNSS estimate flies them
/// ([`crate::Environment::clearance_m`]).
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// use glam::DVec3;
/// // Over building1 (24.212 m) 3 m clear: up to 28 m, 15 m across, down again.
/// let (a, b) = (DVec3::new(50.0, 27.0, 4.0), DVec3::new(65.0, 27.0, 4.0));
/// let length = argus_sim::path::flight_length_within(&s, a, b, 3.0);
/// assert!((length - (24.0 + 15.0 + 24.0)).abs() < 1e-9);
/// ```
pub fn flight_length_within(scenario: &Scenario, a: DVec3, b: DVec3, clearance_m: f64) -> f64 {
    path_within(scenario, a, b, (0, 1), clearance_m)
        .map_or(a.distance(b), |points| polyline_length(a, &points))
}

/// The length of the polyline from `from` through `points`, m.
pub fn polyline_length(from: DVec3, points: &[DVec3]) -> f64 {
    let mut at = from;
    points
        .iter()
        .map(|&p| {
            let d = at.distance(p);
            at = p;
            d
        })
        .sum()
}

/// Up from `a` to altitude `z`, across to above `b`, down to `b` (points after `a`, repeats
/// left out).
pub fn up_across_down(a: DVec3, b: DVec3, z: f64) -> Vec<DVec3> {
    let mut pts = vec![a.truncate().extend(z), b.truncate().extend(z), b];
    pts.dedup_by(|x, y| x.distance(*y) < 1e-9);
    if pts[0].distance(a) < 1e-9 {
        pts.remove(0);
    }
    pts
}

pub(crate) fn inside(poly: &[DVec2], p: DVec2) -> bool {
    argus_core::geometry::winding_number(poly, p) != 0
}

/// Whether a drone holding its altitude can move straight from `a` to `b` (3D), starting at
/// the lower of the two: nothing within `horizontal` metres of the way
/// ([`ceiling_beside`]) reaches within [`CLEARANCE_M`] of that altitude.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
/// use glam::DVec3;
/// // Across building3 at 4 m: no; beside the plaza, over open ground: yes.
/// let (a, b) = (DVec3::new(10.0, 40.0, 4.0), DVec3::new(45.0, 40.0, 8.0));
/// assert!(!argus_sim::path::clear_beside(&s, a, b, 5.0));
/// let (a, b) = (DVec3::new(-10.0, 40.0, 4.0), DVec3::new(-10.0, 60.0, 8.0));
/// assert!(argus_sim::path::clear_beside(&s, a, b, 5.0));
/// ```
pub fn clear_beside(s: &Scenario, a: DVec3, b: DVec3, horizontal: f64) -> bool {
    let low = a.z.min(b.z);
    ceiling_beside(s, a.truncate(), b.truncate(), horizontal, CLEARANCE_M)
        .is_ok_and(|top| top <= low)
}

/// Whether a drone can move straight from `a` to `b` at altitude `z`: the way's
/// [`ceiling`] is not above it.
pub fn clear(s: &Scenario, a: DVec2, b: DVec2, z: f64) -> bool {
    ceiling(s, a, b).is_ok_and(|top| top <= z)
}
