//! What each drone does: take off from its pad, fly to each of its cameras along a path that
//! climbs over every obstacle on the way, turn to the planned heading, hold for the dwell time
//! and capture, then fly back and land.

use argus_core::file::{Plan, Route};
use argus_core::geometry::{point_segment_distance, segments_intersect, Segment};
use argus_core::Scenario;
use glam::{DVec2, DVec3};

/// Horizontal clearance kept from obstacles and targets, and vertical clearance above them, m.
pub const CLEARANCE_M: f64 = 1.0;

/// Vertical spacing of the drones' cruise layers, m: of `n` drones, drone k cruises only at
/// altitudes `(k + j·n) · LAYER_M`, the lowest such one that clears its leg, so that the
/// transits of two drones never share an altitude.
pub const LAYER_M: f64 = 1.0;

/// Least spacing of the take-off pads, m: with a perfect estimate drone k starts
/// `k · PAD_SPACING_M` east of the depot ([`Pads`]).
pub const PAD_SPACING_M: f64 = 1.5;

/// One thing a drone does.
#[derive(Debug, Clone, PartialEq)]
pub enum Task {
    /// Fly through these points at cruise speed, then stop at the last one.
    Fly(Vec<DVec3>),
    /// Turn to `yaw` (radians) where it is, tilt the gimbal to `tilt`, hold `dwell_s`, then
    /// capture for plan camera `camera`.
    Capture {
        /// Index into `plan.cameras`.
        camera: usize,
        /// Heading, radians.
        yaw: f64,
        /// Gimbal tilt, radians.
        tilt: f64,
        /// Hold time before the shot, s.
        dwell_s: f64,
    },
    /// Hold a configuration and keep its targets in view as they move, until re-tasked
    /// ([`crate::surveil`](mod@crate::surveil)).
    Track(Box<crate::surveil::Watch>),
    /// Descend to the pad and switch the motors off.
    Land,
}

/// Why a mission cannot be flown.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MissionError {
    /// A leg crosses an obstacle without a height, which cannot be climbed over.
    #[error("no path from {from:?} to {to:?}: obstacle {obstacle} has no height to climb over")]
    Unbounded {
        /// Start of the leg.
        from: [f64; 3],
        /// End of the leg.
        to: [f64; 3],
        /// The obstacle's id.
        obstacle: String,
    },
    /// The plan has no routes.
    #[error("the plan has no routes: plan with a fleet (--drones K) first")]
    NoRoutes,
    /// A take-off pad lies too close to an obstacle or a target for the drones' clearance.
    #[error(
        "fleet.depot: d{drone}'s pad at ({:.1}, {:.1}) is {distance:.2} m from {what}; the drones \
         keep {clearance:.2} m from everything (1 m and four standard deviations of the GNSS \
         error): move the depot (pads are \
         {spacing:.2} m apart, eastwards)",
        pad[0],
        pad[1]
    )]
    Pad {
        /// The drone, from 1.
        drone: usize,
        /// Where its pad is.
        pad: [f64; 2],
        /// What is too close: `obstacle ID` or `target ID`.
        what: String,
        /// How far it is, m.
        distance: f64,
        /// The clearance the drones keep, m.
        clearance: f64,
        /// The pads' spacing, m.
        spacing: f64,
    },
    /// A replan failed.
    #[error("replanning at {t:.1} s: {message}")]
    Replan {
        /// Simulated time, s.
        t: f64,
        /// The planner's error.
        message: String,
    },
}

/// Where the drones take off and land: drone k's pad is `k · spacing_m` east of the depot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pads {
    /// The first drone's pad, m.
    pub depot: DVec3,
    /// How far apart neighbouring pads are, m.
    pub spacing_m: f64,
}

impl Pads {
    /// Pads [`PAD_SPACING_M`] apart from `depot` on.
    pub fn new(depot: DVec3) -> Self {
        Pads {
            depot,
            spacing_m: PAD_SPACING_M,
        }
    }

    /// The pad of drone `k`.
    pub fn of(&self, k: usize) -> DVec3 {
        self.depot + DVec3::X * (self.spacing_m * k as f64)
    }

    /// Check that the pads of `drones` drones keep `clearance` metres from every obstacle and
    /// target: a drone taking off or landing drifts as far as its navigation error, beside
    /// whatever stands next to its pad.
    ///
    /// ```
    /// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
    /// use glam::DVec3;
    /// use argus_sim::mission::{MissionError, Pads};
    /// assert!(Pads::new(DVec3::ZERO).check(&s, 3, 3.0).is_ok());
    /// // Beside building5's south-west wall, 1.6 m away.
    /// let e = Pads::new(DVec3::new(50.0, 50.0, 0.0)).check(&s, 3, 3.0).unwrap_err();
    /// assert!(matches!(e, MissionError::Pad { drone: 1, .. }), "{e}");
    /// ```
    pub fn check(
        &self,
        scenario: &Scenario,
        drones: usize,
        clearance: f64,
    ) -> Result<(), MissionError> {
        for k in 0..drones {
            let p = self.of(k).truncate();
            let obstacles = scenario.obstacles.iter().flat_map(|o| {
                let within = o.closed && inside(&o.points, p);
                o.edges().map(move |e| {
                    let d = if within {
                        0.0
                    } else {
                        point_segment_distance(p, &e)
                    };
                    (d, format!("obstacle {}", o.id))
                })
            });
            let targets = scenario.targets.iter().map(|t| {
                (
                    point_segment_distance(p, &t.segment()),
                    format!("target {}", t.id),
                )
            });
            if let Some((distance, what)) = obstacles
                .chain(targets)
                .filter(|(d, _)| *d < clearance)
                .min_by(|a, b| a.0.total_cmp(&b.0))
            {
                return Err(MissionError::Pad {
                    drone: k + 1,
                    pad: p.to_array(),
                    what,
                    distance,
                    clearance,
                    spacing: self.spacing_m,
                });
            }
        }
        Ok(())
    }
}

/// The tasks of every drone of `plan.routes`, in order. Cameras of 2D plans fly at `altitude`.
pub fn missions(
    scenario: &Scenario,
    plan: &Plan,
    pads: Pads,
    altitude: f64,
    dwell_s: f64,
    clearance_m: f64,
) -> Result<Vec<Vec<Task>>, MissionError> {
    if plan.routes.is_empty() {
        return Err(MissionError::NoRoutes);
    }
    let index = |id: &str| plan.cameras.iter().position(|c| c.id == id);
    let layers = layers(&plan.routes);
    plan.routes
        .iter()
        .enumerate()
        .map(|(k, route)| {
            let cameras: Vec<usize> = route.cameras.iter().filter_map(|id| index(id)).collect();
            let leg = Leg {
                scenario,
                plan,
                drone: layers[k],
                home: pads.of(k),
                altitude,
                dwell_s,
                clearance_m,
            };
            leg.tasks(pads.of(k), &cameras)
        })
        .collect()
}

/// Each drone's cruise layers for a fleet's `routes`, as `(rank, of)` for [`path`]: the drones
/// that fly are ranked in order and share the layers among themselves only, so that drones
/// left on their pads do not spread the flying ones' layers apart. A drone that did not fly
/// at first and takes over later shares its rank's layers with a flying one (the separation
/// of [`crate::setpoint`] keeps them apart if they meet).
///
/// ```
/// use argus_core::file::Route;
/// let route = |cameras: &[&str]| Route { drone: String::new(),
///     cameras: cameras.iter().map(|c| c.to_string()).collect(), arrivals_s: vec![],
///     length_m: 0.0, time_s: 0.0, energy_j: 0.0 };
/// let routes = [route(&["c1"]), route(&[]), route(&["c2"])];
/// assert_eq!(argus_sim::mission::layers(&routes), vec![(0, 2), (1, 2), (1, 2)]);
/// ```
pub fn layers(routes: &[Route]) -> Vec<(usize, usize)> {
    let flying = routes
        .iter()
        .filter(|r| !r.cameras.is_empty())
        .count()
        .max(1);
    let mut rank = 0;
    routes
        .iter()
        .enumerate()
        .map(|(k, r)| {
            if r.cameras.is_empty() {
                (k % flying, flying)
            } else {
                rank += 1;
                (rank - 1, flying)
            }
        })
        .collect()
}

/// What a drone's task list is made from.
#[derive(Debug, Clone, Copy)]
pub struct Leg<'a> {
    /// The scenario flown in.
    pub scenario: &'a Scenario,
    /// The plan whose cameras are visited.
    pub plan: &'a Plan,
    /// Drone index and fleet size (for the cruise layers).
    pub drone: (usize, usize),
    /// The drone's pad.
    pub home: DVec3,
    /// Altitude of 2D plans' cameras.
    pub altitude: f64,
    /// Hold time before each shot.
    pub dwell_s: f64,
    /// Clearance of the transits from everything, m ([`CLEARANCE_M`] unless the navigation
    /// error needs more).
    pub clearance_m: f64,
}

impl Leg<'_> {
    /// Where camera `c` is flown to.
    pub fn position(&self, c: usize) -> DVec3 {
        self.plan.cameras[c].position.with_altitude(self.altitude)
    }

    /// From `from`, visit `cameras` in order (fly, capture), fly back above the pad and land.
    pub fn tasks(&self, from: DVec3, cameras: &[usize]) -> Result<Vec<Task>, MissionError> {
        let mut tasks = Vec::new();
        let mut at = from;
        for &c in cameras {
            let cam = &self.plan.cameras[c];
            let p = self.position(c);
            tasks.push(Task::Fly(path_within(
                self.scenario,
                at,
                p,
                self.drone,
                self.clearance_m,
            )?));
            tasks.push(Task::Capture {
                camera: c,
                yaw: cam.heading_deg.to_radians(),
                tilt: cam.tilt_deg.unwrap_or(0.0).to_radians(),
                dwell_s: self.dwell_s,
            });
            at = p;
        }
        if !cameras.is_empty() || at.distance(from) > 0.0 {
            tasks.extend(homeward(
                self.scenario,
                at,
                self.home,
                self.altitude,
                self.drone,
                self.clearance_m,
            )?);
        } else {
            tasks.push(Task::Land);
        }
        Ok(tasks)
    }
}

/// Fly from `from` to above `home` (at `altitude`, at least 1 m) and land there.
pub fn homeward(
    scenario: &Scenario,
    from: DVec3,
    home: DVec3,
    altitude: f64,
    layer: (usize, usize),
    clearance_m: f64,
) -> Result<Vec<Task>, MissionError> {
    let above = home + DVec3::Z * altitude.max(1.0);
    Ok(vec![
        Task::Fly(path_within(scenario, from, above, layer, clearance_m)?),
        Task::Land,
    ])
}

/// The cameras still to visit among `tasks`.
pub fn cameras_in(tasks: &[Task]) -> Vec<usize> {
    tasks
        .iter()
        .filter_map(|t| match t {
            Task::Capture { camera, .. } => Some(*camera),
            _ => None,
        })
        .collect()
}

/// The lowest altitude at which a drone can fly straight from `a` to `b` (horizontally): the
/// top of everything within [`CLEARANCE_M`] of the way (or across it, or enclosing an end or
/// its middle) plus [`CLEARANCE_M`]; 0 over open ground. An obstacle without a height near the
/// way cannot be flown over: its id is the error.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// use glam::DVec2;
/// // Across building1 (24.212 m tall), and outside the plaza over open ground.
/// let over = argus_sim::mission::ceiling(&s, DVec2::new(50.0, 27.0), DVec2::new(65.0, 27.0));
/// assert!((over.unwrap() - 25.212).abs() < 1e-9);
/// let open = argus_sim::mission::ceiling(&s, DVec2::new(-20.0, -5.0), DVec2::new(-5.0, -5.0));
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
    let way = Segment::new(a, b);
    let near = |s: &Segment| {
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
        let encloses = o.closed && [a, b, way.midpoint()].iter().any(|&p| inside(&o.points, p));
        if encloses || o.edges().any(|e| near(&e)) {
            match o.height {
                Some(h) => top = top.max(h + clearance),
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
            top = top.max(t.top() + clearance);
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
    let (k, n) = (layer.0 as f64, layer.1.max(1) as f64);
    let j = ((top / LAYER_M - k) / n).ceil().max(0.0);
    Ok(up_across_down(a, b, (k + j * n) * LAYER_M))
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
/// assert!((argus_sim::mission::flight_length(&s, a, b) - (22.0 + 15.0 + 22.0)).abs() < 1e-9);
/// ```
pub fn flight_length(scenario: &Scenario, a: DVec3, b: DVec3) -> f64 {
    path(scenario, a, b, (0, 1)).map_or(a.distance(b), |points| polyline_length(a, &points))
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

fn inside(poly: &[DVec2], p: DVec2) -> bool {
    argus_core::geometry::winding_number(poly, p) != 0
}
