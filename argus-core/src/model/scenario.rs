use super::{Camera, Obstacle, PoseTolerance, Target};
use crate::tolerance::Tolerance;
use glam::DVec2;

/// A coverage problem: one camera model, the targets to cover, the obstacles in the way.
///
/// Build it from a file with [`crate::file::read_scenario`] (which validates), or by hand and
/// then call [`crate::file::validate_scenario`] before planning.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name, copied into plans.
    pub name: String,
    /// The camera model shared by all drones.
    pub camera: Camera,
    /// Targets, in file order; their index is used throughout the planner.
    pub targets: Vec<Target>,
    /// Obstacles, in file order.
    pub obstacles: Vec<Obstacle>,
    /// The fixed fleet that flies the plan, when the scenario has one.
    pub fleet: Option<Fleet>,
    /// 3D only: the flying altitudes to consider.
    pub altitudes: Altitudes,
    /// How targets move, at most one track per target; empty when they all stand still.
    pub tracks: Vec<super::Track>,
    /// Where the frame is on Earth (WGS84 position of (0, 0, 0)), when geo-referenced.
    pub origin: Option<crate::geo::Geodetic>,
}

/// The flying altitudes a 3D planner considers: `min, min + step, …` up to `max`.
///
/// ```
/// let a = argus_core::model::Altitudes::default();
/// assert_eq!(a.levels(), vec![2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Altitudes {
    /// Lowest altitude, metres.
    pub min: f64,
    /// Highest altitude, metres.
    pub max: f64,
    /// Spacing, metres.
    pub step: f64,
    /// Among configurations that cover the same targets, keep the one nearest this altitude
    /// (`None`: the lowest).
    pub preferred: Option<f64>,
}

impl Default for Altitudes {
    /// 2 m to 20 m every 2 m, no preference.
    fn default() -> Self {
        Altitudes {
            min: 2.0,
            max: 20.0,
            step: 2.0,
            preferred: None,
        }
    }
}

impl Altitudes {
    /// The altitudes, lowest first; `max` is included when the steps land on it (within a
    /// millionth of a step).
    pub fn levels(&self) -> Vec<f64> {
        let n = ((self.max - self.min) / self.step + 1e-6).floor().max(0.0) as usize;
        (0..=n).map(|k| self.min + k as f64 * self.step).collect()
    }
}

/// A fixed fleet of drones for routing (paper §8.2): the plan's cameras become the stops of
/// a multiple travelling salesmen problem.
///
/// ```
/// let f = argus_core::model::Fleet::with_drones(3);
/// assert_eq!((f.drones, f.speed_mps, f.objective.as_str()), (3, 1.0, "min-max"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Fleet {
    /// Number of drones.
    pub drones: usize,
    /// Where every drone takes off and lands, `[x, y, z]` metres.
    pub depot: glam::DVec3,
    /// Flying altitude of 2D plans' cameras, metres.
    pub altitude: f64,
    /// Cruise speed, m/s.
    pub speed_mps: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Time spent at each camera position, seconds.
    pub dwell_s: f64,
    /// `min-max`, `min-sum` or `energy`.
    pub objective: String,
    /// Energy of one battery, joules; `None`: unlimited.
    pub battery_j: Option<f64>,
    /// Share of each battery kept in reserve, in [0, 1).
    pub reserve_fraction: f64,
    /// Time on the ground between two sorties of a drone (the battery swap), seconds.
    pub swap_s: f64,
    /// Overrides of the simulated quadrotor's parameters, validated (all positive).
    pub vehicle: crate::file::VehicleSpec,
    /// The simulated flight's navigation error and wind, validated; `None`: a perfect estimate
    /// in still air.
    pub environment: Option<crate::file::EnvironmentSpec>,
}

impl Fleet {
    /// `drones` drones with the defaults of a scenario's `fleet` section: depot at the origin,
    /// 1 m/s, 90°/s, no dwell, min-max, no battery limit.
    pub fn with_drones(drones: usize) -> Self {
        let spec = crate::file::FleetSpec::with_drones(drones);
        Fleet {
            drones,
            depot: glam::DVec3::from(spec.depot),
            altitude: spec.depot[2],
            speed_mps: spec.speed_mps,
            yaw_rate: spec.yaw_rate_deg_s.to_radians(),
            dwell_s: spec.dwell_s,
            objective: spec.objective,
            battery_j: spec.battery_j,
            reserve_fraction: 0.0,
            swap_s: 0.0,
            vehicle: crate::file::VehicleSpec::default(),
            environment: None,
        }
    }

    /// The energy a sortie may plan to spend: one battery less its reserve; `None`:
    /// unlimited.
    ///
    /// ```
    /// let mut fleet = argus_core::model::Fleet::with_drones(2);
    /// assert_eq!(fleet.usable_battery_j(), None);
    /// fleet.battery_j = Some(20_000.0);
    /// fleet.reserve_fraction = 0.25;
    /// assert_eq!(fleet.usable_battery_j(), Some(15_000.0));
    /// ```
    pub fn usable_battery_j(&self) -> Option<f64> {
        self.battery_j.map(|b| b * (1.0 - self.reserve_fraction))
    }
}

impl Scenario {
    /// An empty scene named `name`, seen by `camera`: no targets, obstacles, fleet, tracks or
    /// origin; fill in what a problem has with struct update syntax.
    ///
    /// ```
    /// use argus_core::{Camera, Obstacle, Scenario};
    /// use glam::DVec2;
    /// let wall = Obstacle {
    ///     id: "wall".into(),
    ///     points: vec![DVec2::ZERO, DVec2::X],
    ///     closed: false,
    ///     height: None,
    /// };
    /// let s = Scenario {
    ///     obstacles: vec![wall],
    ///     ..Scenario::new("walled", Camera::new_deg(90.0, 10.0))
    /// };
    /// assert!(s.targets.is_empty() && s.fleet.is_none() && s.obstacles.len() == 1);
    /// ```
    pub fn new(name: impl Into<String>, camera: Camera) -> Scenario {
        Scenario {
            name: name.into(),
            camera,
            targets: Vec::new(),
            obstacles: Vec::new(),
            fleet: None,
            altitudes: Altitudes::default(),
            tracks: Vec::new(),
            origin: None,
        }
    }

    /// Bounding box `(min, max)` of all target and obstacle points; `None` when empty.
    pub fn bbox(&self) -> Option<(DVec2, DVec2)> {
        bounds(
            self.target_points()
                .chain(self.obstacles.iter().flat_map(|o| o.points.iter().copied())),
        )
    }

    /// Bounding box `(min, max)` of the targets' end points alone; `None` without targets.
    pub fn target_bbox(&self) -> Option<(DVec2, DVec2)> {
        bounds(self.target_points())
    }

    fn target_points(&self) -> impl Iterator<Item = DVec2> + '_ {
        self.targets.iter().flat_map(|t| [t.a, t.b])
    }

    /// The same scenario with the camera's pose tolerance set to `tolerance`.
    ///
    /// ```
    /// use argus_core::model::PoseTolerance;
    /// use argus_core::{Camera, Scenario};
    /// let s = Scenario::new("empty", Camera::new_deg(90.0, 10.0));
    /// let gnss = s.with_tolerance(PoseTolerance::planar(1.5, 0.0));
    /// assert_eq!(gnss.camera.tolerance.horizontal, 1.5);
    /// ```
    pub fn with_tolerance(&self, tolerance: PoseTolerance) -> Scenario {
        let mut s = self.clone();
        s.camera.tolerance = tolerance;
        s
    }

    /// The tolerances for this scenario (see [`crate::tolerance`]).
    pub fn tolerance(&self) -> Tolerance {
        let extent = self
            .bbox()
            .map(|(lo, hi)| (hi - lo).max_element())
            .unwrap_or(0.0);
        Tolerance::for_scale(self.camera.r_max.max(extent))
    }

    /// Whether any target or obstacle has a height: the scenario is then planned and checked
    /// in 3D.
    pub fn is_3d(&self) -> bool {
        self.targets.iter().any(|t| t.height.is_some())
            || self.obstacles.iter().any(|o| o.height.is_some())
    }

    /// Index of the target with this id.
    pub fn target_index(&self, id: &str) -> Option<usize> {
        self.targets.iter().position(|t| t.id == id)
    }
}

pub(crate) fn bounds(points: impl Iterator<Item = DVec2>) -> Option<(DVec2, DVec2)> {
    points.fold(None, |acc, p| match acc {
        None => Some((p, p)),
        Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
    })
}
