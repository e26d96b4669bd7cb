//! The plan file, `argus-plan/1`: where each drone goes, where it looks, what it covers.

use crate::model::PoseTolerance;
use serde::{Deserialize, Serialize};

/// The `format` value of plan files.
pub const PLAN_FORMAT: &str = "argus-plan/1";

/// A plan: the output of every planner and the input of `argus verify`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// Always `"argus-plan/1"`.
    pub format: String,
    /// Name of the scenario planned.
    pub scenario: String,
    /// Planner that made it (`bcpf`, …).
    pub method: String,
    /// One entry per drone.
    pub cameras: Vec<PlannedCamera>,
    /// Targets no camera can cover, with the reason.
    #[serde(default)]
    pub uncoverable: Vec<Uncoverable>,
    /// Figures about the run.
    pub stats: Stats,
    /// Per drone of the fleet, the cameras it visits in order (present when a fleet was
    /// routed).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub routes: Vec<Route>,
    /// The pose tolerance every camera covers its targets with (absent: none, the poses
    /// exactly as written). `argus verify` checks with it unless told otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<PlanTolerance>,
    /// The scenario's `origin`, copied: where the plan's frame is on Earth.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub origin: Option<crate::geo::Geodetic>,
}

impl Plan {
    /// A plan of `scenario` by `method` with no cameras yet (no routes, stats or tolerance;
    /// its origin copied): fill in what the planner found with struct update syntax.
    ///
    /// ```
    /// use argus_core::file::{Plan, PLAN_FORMAT};
    /// use argus_core::{Camera, Scenario};
    /// let s = Scenario::new("open", Camera::new_deg(90.0, 10.0));
    /// let plan = Plan::new(&s, "none");
    /// assert_eq!((plan.format.as_str(), plan.scenario.as_str()), (PLAN_FORMAT, "open"));
    /// assert!(plan.cameras.is_empty() && plan.routes.is_empty());
    /// ```
    pub fn new(scenario: &crate::Scenario, method: &str) -> Plan {
        Plan {
            format: PLAN_FORMAT.to_string(),
            scenario: scenario.name.clone(),
            method: method.to_string(),
            cameras: Vec::new(),
            uncoverable: Vec::new(),
            stats: Stats::default(),
            routes: Vec::new(),
            tolerance: None,
            origin: scenario.origin,
        }
    }

    /// The pose tolerance the plan claims its covers with (zero when it records none).
    pub fn pose_tolerance(&self) -> PoseTolerance {
        self.tolerance.map(PoseTolerance::from).unwrap_or_default()
    }
}

/// A plan's pose tolerance on disk, as the scenario's camera section spells it.
///
/// ```
/// use argus_core::file::PlanTolerance;
/// use argus_core::model::PoseTolerance;
/// let tol = PoseTolerance::planar(1.5, 3f64.to_radians());
/// let on_disk = PlanTolerance::of(tol).unwrap();
/// assert_eq!((on_disk.position_m, on_disk.heading_deg), (1.5, 3.0));
/// assert!(PlanTolerance::of(PoseTolerance::default()).is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanTolerance {
    /// δ, metres.
    pub position_m: f64,
    /// γ, degrees.
    pub heading_deg: f64,
    /// 3D: δ_v, metres.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub vertical_m: f64,
    /// 3D: tilt tolerance, degrees.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub tilt_deg: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl PlanTolerance {
    /// What a plan made with `tol` records: nothing for a zero tolerance.
    pub fn of(tol: PoseTolerance) -> Option<Self> {
        (!tol.is_zero()).then(|| PlanTolerance {
            position_m: tol.horizontal,
            heading_deg: degrees(tol.heading),
            vertical_m: tol.vertical,
            tilt_deg: degrees(tol.tilt),
        })
    }
}

/// `rad` in degrees, as a file spells them: rounded to 1e-9° when that reads back as no less
/// than `rad` (3° comes back as 3, not 3.0000000000000004), else unrounded.
fn degrees(rad: f64) -> f64 {
    let deg = rad.to_degrees();
    let rounded = (deg * 1e9).round() / 1e9;
    if rounded.to_radians() >= rad {
        rounded
    } else {
        deg
    }
}

impl From<PlanTolerance> for PoseTolerance {
    fn from(t: PlanTolerance) -> Self {
        PoseTolerance {
            horizontal: t.position_m,
            vertical: t.vertical_m,
            heading: t.heading_deg.to_radians(),
            tilt: t.tilt_deg.to_radians(),
        }
    }
}

/// One sortie of a drone over the plan's cameras: from the depot and back on one battery.
/// A drone with one sortie has one route; a drone whose work needs several batteries has one
/// route per sortie, numbered from 1, flown in that order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Route {
    /// `d1`, `d2`, …
    pub drone: String,
    /// Which of the drone's sorties, from 1 (written only from 2 on).
    #[serde(default = "first_sortie", skip_serializing_if = "is_first_sortie")]
    pub sortie: usize,
    /// When the sortie takes off, seconds after the drone's first take-off: its earlier
    /// sorties and a battery swap after each (written only when not 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub start_s: f64,
    /// Camera ids in visiting order; empty for a drone that stays at the depot.
    pub cameras: Vec<String>,
    /// Arrival time at each camera, seconds after the sortie's take-off.
    pub arrivals_s: Vec<f64>,
    /// Distance flown, depot to depot, metres.
    pub length_m: f64,
    /// Duration, depot to depot (travel, turning, dwell), seconds.
    pub time_s: f64,
    /// Energy by the paper's Table 2 figures, joules.
    pub energy_j: f64,
}

fn first_sortie() -> usize {
    1
}

fn is_first_sortie(s: &usize) -> bool {
    *s == 1
}

impl Route {
    /// When the sortie lands, seconds after the drone's first take-off.
    pub fn end_s(&self) -> f64 {
        self.start_s + self.time_s
    }

    /// The route's name when its drone flies `sorties` sorties: the drone's (`d1`) for one,
    /// else the drone's and the sortie's (`d1-s2`). The mission files and the recording's
    /// entities are named so.
    pub fn name(&self, sorties: usize) -> String {
        if sorties > 1 {
            format!("{}-s{}", self.drone, self.sortie)
        } else {
            self.drone.clone()
        }
    }
}

/// The routes of each drone, in the order the drones first appear in `routes`, each drone's
/// sorties in flying order.
///
/// ```
/// use argus_core::file::{by_drone, Route};
/// let route = |drone: &str, sortie| Route { drone: drone.into(), sortie, start_s: 0.0,
///     cameras: vec![], arrivals_s: vec![], length_m: 0.0, time_s: 0.0, energy_j: 0.0 };
/// let routes = [route("d1", 1), route("d2", 1), route("d1", 2)];
/// let drones = by_drone(&routes);
/// assert_eq!(drones.len(), 2);
/// assert_eq!(drones[0].iter().map(|r| r.sortie).collect::<Vec<_>>(), [1, 2]);
/// ```
pub fn by_drone(routes: &[Route]) -> Vec<Vec<&Route>> {
    let mut names: Vec<&str> = Vec::new();
    let mut out: Vec<Vec<&Route>> = Vec::new();
    for r in routes {
        match names.iter().position(|n| *n == r.drone) {
            Some(k) => out[k].push(r),
            None => {
                names.push(&r.drone);
                out.push(vec![r]);
            }
        }
    }
    for d in &mut out {
        d.sort_by_key(|r| r.sortie);
    }
    out
}

/// The name of each route ([`Route::name`]).
///
/// ```
/// use argus_core::file::{route_names, Route};
/// let route = |drone: &str, sortie| Route { drone: drone.into(), sortie, start_s: 0.0,
///     cameras: vec![], arrivals_s: vec![], length_m: 0.0, time_s: 0.0, energy_j: 0.0 };
/// let routes = [route("d1", 1), route("d2", 1), route("d2", 2)];
/// assert_eq!(route_names(&routes), ["d1", "d2-s1", "d2-s2"]);
/// ```
pub fn route_names(routes: &[Route]) -> Vec<String> {
    routes
        .iter()
        .map(|r| r.name(routes.iter().filter(|o| o.drone == r.drone).count()))
        .collect()
}

/// One drone's configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannedCamera {
    /// `c1`, `c2`, … in the order the greedy selection chose them.
    pub id: String,
    /// `[x, y]` in 2D plans, `[x, y, z]` in 3D plans, metres.
    pub position: Position,
    /// Viewing direction (pan), degrees counter-clockwise from +x, in (−180, 180].
    pub heading_deg: f64,
    /// 3D plans: gimbal tilt, degrees; 0 is horizontal, negative looks down.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_deg: Option<f64>,
    /// Ids of the targets this camera fully covers.
    pub covers: Vec<String>,
}

/// A target left out, and why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uncoverable {
    /// Target id.
    pub target: String,
    /// Why no camera covers it.
    pub reason: String,
}

/// Figures about the planning run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stats {
    /// Candidate locations evaluated.
    pub candidates: usize,
    /// Configurations the sweep produced (before selection).
    pub configurations: usize,
    /// Wall-clock planning time; written only on request (`--timings`), so that plan files
    /// are reproducible byte for byte.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    /// A proven lower bound on the number of cameras of any cover from the same configurations:
    /// the Lagrangian bound of the near-optimal selection, or the LP relaxation for `exact`,
    /// rounded up; `None` with greedy selection.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower_bound: Option<usize>,
    /// Whether the cameras are proven the fewest among these configurations (they meet the
    /// bound, or the integer program finished; false when `exact`'s time limit cut it short);
    /// `None` with greedy selection.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimal: Option<bool>,
}

/// A camera position: `[x, y]` (2D) or `[x, y, z]` (3D) on disk.
///
/// ```
/// use argus_core::file::Position;
/// let p: Position = serde_json::from_str("[1.0, 2.0, 3.5]").unwrap();
/// assert_eq!((p.xy, p.z), ([1.0, 2.0], Some(3.5)));
/// assert_eq!(serde_json::to_string(&Position::from([1.0, 2.0])).unwrap(), "[1.0,2.0]");
/// assert!(serde_json::from_str::<Position>("[1.0]").is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position {
    /// East and north, metres.
    pub xy: [f64; 2],
    /// Altitude, metres; `None` in 2D plans.
    pub z: Option<f64>,
}

impl Position {
    /// The horizontal position.
    pub fn xy(&self) -> glam::DVec2 {
        glam::DVec2::from(self.xy)
    }

    /// The position in 3D, `z` defaulting to `altitude`.
    pub fn with_altitude(&self, altitude: f64) -> glam::DVec3 {
        glam::DVec3::new(self.xy[0], self.xy[1], self.z.unwrap_or(altitude))
    }

    /// Every coordinate, 2 or 3 of them.
    pub fn coordinates(&self) -> impl Iterator<Item = f64> {
        self.xy.into_iter().chain(self.z)
    }
}

impl From<[f64; 2]> for Position {
    fn from(xy: [f64; 2]) -> Self {
        Position { xy, z: None }
    }
}

impl From<[f64; 3]> for Position {
    fn from(p: [f64; 3]) -> Self {
        Position {
            xy: [p[0], p[1]],
            z: Some(p[2]),
        }
    }
}

impl Serialize for Position {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.coordinates())
    }
}

impl<'de> Deserialize<'de> for Position {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        match v[..] {
            [x, y] => Ok(Position::from([x, y])),
            [x, y, z] => Ok(Position::from([x, y, z])),
            _ => Err(serde::de::Error::invalid_length(
                v.len(),
                &"[x, y] or [x, y, z]",
            )),
        }
    }
}
