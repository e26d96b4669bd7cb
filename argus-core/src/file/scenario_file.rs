//! The scenario file, `argus-scenario/1`, as it is on disk (degrees, arrays). Validation turns
//! it into a [`crate::Scenario`].

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The `format` value of scenario files.
pub const SCENARIO_FORMAT: &str = "argus-scenario/1";

/// A scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(title = "Argus scenario (argus-scenario/1)")]
pub struct ScenarioFile {
    /// Always `"argus-scenario/1"`.
    pub format: String,
    /// Name copied into plans; defaults to the file's stem.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The camera every drone carries.
    pub camera: CameraSpec,
    /// Oriented line segment targets to cover.
    #[serde(default)]
    pub targets: Vec<TargetSpec>,
    /// Polylines that block sightlines.
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
    /// A fixed fleet to route over the planned cameras (`argus plan --drones` also sets one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fleet: Option<FleetSpec>,
    /// 3D: the flying altitudes to consider (default 2 m to 20 m every 2 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitudes: Option<AltitudesSpec>,
    /// Where the local frame is on Earth: the WGS84 position of (0, 0, 0) (x east, y north, z
    /// up). Needed to export missions and GeoJSON; plans copy it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub origin: Option<crate::geo::Geodetic>,
    /// Moving targets (`argus simulate` replans as they move); at most one track per target,
    /// the others stand still. Planning, verifying and recording use the poses at t = 0.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tracks: Vec<TrackSpec>,
}

/// How one target moves: give exactly one of `waypoints` and `random_walk`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TrackSpec {
    /// Id of the target that moves.
    pub target: String,
    /// Poses at strictly increasing times after 0 (at 0 the target is where `targets` puts
    /// it); the midpoint moves straight from one to the next at constant speed, and the target
    /// stands still after the last.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub waypoints: Option<Vec<WaypointSpec>>,
    /// A seeded random walk.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub random_walk: Option<RandomWalkSpec>,
}

/// One pose of a moving target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WaypointSpec {
    /// Time, seconds (> 0, greater than the previous waypoint's).
    pub t: f64,
    /// Where the target's midpoint is then, `[x, y]` metres.
    pub at: [f64; 2],
    /// Direction the target faces then, degrees counter-clockwise from +x (it turns the short
    /// way round). Default: the previous pose's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_deg: Option<f64>,
}

/// A seeded random walk: every `step_s` the target turns by up to `turn_deg` either way and
/// walks on at `speed_mps`, inside `within` and at least 0.5 m from every obstacle (a step
/// that would not be tries other headings, and else stands still). Walkers pass through each
/// other.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RandomWalkSpec {
    /// Walking speed, m/s (> 0).
    pub speed_mps: f64,
    /// Seed of the walk.
    #[serde(default)]
    pub seed: u64,
    /// Largest turn per step, degrees in [0, 180] (default 30).
    #[serde(default = "default_turn")]
    pub turn_deg: f64,
    /// Time between turns, seconds (> 0, default 1).
    #[serde(default = "default_step")]
    pub step_s: f64,
    /// How long it walks, seconds (> 0, at most 100 000 steps; default 600); it stands still
    /// after.
    #[serde(default = "default_walk_duration")]
    pub duration_s: f64,
    /// The box `[[x_min, y_min], [x_max, y_max]]` the midpoint stays in (default: the
    /// bounding box of the scenario's targets and obstacles).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub within: Option<[[f64; 2]; 2]>,
    /// Whether the target turns to face where it walks, as a person does (default false:
    /// it keeps its pose).
    #[serde(default)]
    pub face_motion: bool,
}

fn default_turn() -> f64 {
    30.0
}
fn default_step() -> f64 {
    1.0
}
fn default_walk_duration() -> f64 {
    600.0
}

/// The flying altitudes of a 3D scenario: `min, min + step, …` up to `max`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AltitudesSpec {
    /// Lowest altitude, metres (≥ 0).
    pub min: f64,
    /// Highest altitude, metres (≥ min).
    pub max: f64,
    /// Spacing, metres (> 0; at most 1000 altitudes).
    pub step: f64,
    /// Among configurations covering the same targets, keep the one nearest this altitude
    /// (default: the lowest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preferred_altitude: Option<f64>,
}

/// The routing names of [`FleetSpec::objective`].
pub const FLEET_OBJECTIVES: [&str; 3] = ["min-max", "min-sum", "energy"];

/// A fixed fleet of drones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FleetSpec {
    /// Number of drones, at least 1.
    pub drones: usize,
    /// Take-off and landing point `[x, y, z]`, metres (default the origin).
    #[serde(default = "default_depot")]
    pub depot: [f64; 3],
    /// Flying altitude of the cameras of 2D plans, metres (default: the depot's z).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_m: Option<f64>,
    /// Cruise speed, m/s (default 1, about the paper's AR.Drone 2.0).
    #[serde(default = "default_speed")]
    pub speed_mps: f64,
    /// Yaw rate, degrees per second (default 90).
    #[serde(default = "default_yaw_rate")]
    pub yaw_rate_deg_s: f64,
    /// Time spent at each camera position taking the shot, seconds (default 0).
    #[serde(default)]
    pub dwell_s: f64,
    /// What routing minimises: `min-max` (longest route's time, the default), `min-sum`
    /// (total length) or `energy` (total energy, paper Table 2).
    #[serde(default = "default_objective")]
    pub objective: String,
    /// Energy of one battery, joules (default unlimited). When the work needs more, it is
    /// flown in sorties from the depot, a fresh battery for each.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub battery_j: Option<f64>,
    /// Share of each battery kept in reserve, never planned to be spent, in [0, 1) (default
    /// 0: the whole of `battery_j` may be spent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reserve_fraction: Option<f64>,
    /// Time on the ground between two sorties of a drone, swapping the battery, seconds
    /// (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub swap_s: Option<f64>,
    /// The simulated quadrotor, field by field over AR.Drone-2.0-like defaults
    /// (`argus simulate`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<VehicleSpec>,
    /// Navigation error and wind for `argus simulate`, over consumer-grade defaults (GNSS σ
    /// 0.5 m); without this section the simulation has a perfect estimate in still air.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub environment: Option<EnvironmentSpec>,
}

/// The simulated flight's disturbances (`fleet.environment`); every field optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSpec {
    /// GNSS error, standard deviation per horizontal axis, metres (≥ 0; default 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnss_sigma_m: Option<f64>,
    /// GNSS error, vertical standard deviation, metres (≥ 0; default half the horizontal).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnss_vertical_sigma_m: Option<f64>,
    /// Correlation time of the GNSS error, seconds (> 0; default 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnss_tau_s: Option<f64>,
    /// The share of the GNSS error's σ that is each drone's own, the rest common to the fleet
    /// (in [0, 1]; default 0.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gnss_own_share: Option<f64>,
    /// Heading estimate error, standard deviation, degrees (≥ 0; default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_sigma_deg: Option<f64>,
    /// Mean wind `[east, north]`, m/s (default none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_mps: Option<[f64; 2]>,
    /// Gusts: standard deviation per horizontal axis, m/s (≥ 0; default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gust_sigma_mps: Option<f64>,
    /// Correlation time of the gusts, seconds (> 0; default 3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gust_tau_s: Option<f64>,
    /// Seed of the errors and gusts (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

/// Quadrotor parameters for the simulation; every field optional, each positive.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Take-off mass, kg (default 0.42).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Centre-to-rotor distance, m (default 0.18).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm_m: Option<f64>,
    /// Largest thrust of one rotor, N (default 3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_thrust_n: Option<f64>,
    /// Motor time constant, s (default 0.03).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motor_tau_s: Option<f64>,
    /// Linear drag coefficient, N·s/m (default 0.15).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_ns_per_m: Option<f64>,
    /// Rotor radius, m (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_radius_m: Option<f64>,
    /// Collision radius of the airframe, m (default 0.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Largest commanded tilt, degrees (default 30).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_tilt_deg: Option<f64>,
}

impl FleetSpec {
    /// A fleet section with `drones` drones and every other field at its default.
    pub fn with_drones(drones: usize) -> Self {
        FleetSpec {
            drones,
            depot: default_depot(),
            altitude_m: None,
            speed_mps: default_speed(),
            yaw_rate_deg_s: default_yaw_rate(),
            dwell_s: 0.0,
            objective: default_objective(),
            battery_j: None,
            reserve_fraction: None,
            swap_s: None,
            vehicle: None,
            environment: None,
        }
    }
}

fn default_depot() -> [f64; 3] {
    [0.0; 3]
}
fn default_speed() -> f64 {
    1.0
}
fn default_yaw_rate() -> f64 {
    90.0
}
fn default_objective() -> String {
    "min-max".into()
}

/// The camera model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Angle of view θ, degrees, in (0, 360].
    pub aov_deg: f64,
    /// Nearest acceptable distance to any point of a target, metres (default 0).
    #[serde(default)]
    pub r_min: f64,
    /// Farthest acceptable distance to any point of a target, metres.
    pub r_max: f64,
    /// φ: the largest angle between a target's pose and the direction from its midpoint to
    /// the camera, degrees, in (0, 90] (default 90).
    #[serde(default = "default_max_view_angle")]
    pub max_view_angle_deg: f64,
    /// 3D: vertical angle of view θ_v, degrees, in (0, 180) (default: a 4:3 sensor's,
    /// 2·atan(¾·tan(aov/2))).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertical_aov_deg: Option<f64>,
    /// 3D: lowest gimbal tilt, degrees in [−90, 90]; 0 is horizontal, negative looks down
    /// (default −90).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_min_deg: Option<f64>,
    /// 3D: highest gimbal tilt, degrees in [tilt_min_deg, 90] (default 30).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_max_deg: Option<f64>,
    /// 3D: the largest elevation of the camera above (or below) a target's centre, seen from
    /// that centre, at which its front still counts as seen; degrees in (0, 90] (default 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_elevation_deg: Option<f64>,
    /// δ: how far from its planned position a drone may be, horizontally, metres (≥ 0, default
    /// 0). Plans then cover every target from every position within δ (`argus plan
    /// --tolerance` overrides it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position_tolerance_m: Option<f64>,
    /// 3D: how far above or below its planned altitude a drone may be, metres (≥ 0, default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertical_tolerance_m: Option<f64>,
    /// γ: how far the heading may be off either way, degrees in [0, 90) (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_tolerance_deg: Option<f64>,
    /// 3D: how far the gimbal's tilt may be off either way, degrees in [0, 90) (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_tolerance_deg: Option<f64>,
}

impl CameraSpec {
    /// A camera section with the given angle of view and range, everything else default.
    pub fn new(aov_deg: f64, r_max: f64) -> Self {
        CameraSpec {
            aov_deg,
            r_min: 0.0,
            r_max,
            max_view_angle_deg: default_max_view_angle(),
            vertical_aov_deg: None,
            tilt_min_deg: None,
            tilt_max_deg: None,
            max_elevation_deg: None,
            position_tolerance_m: None,
            vertical_tolerance_m: None,
            heading_tolerance_deg: None,
            tilt_tolerance_deg: None,
        }
    }
}

fn default_max_view_angle() -> f64 {
    90.0
}

/// A target: the segment `a → b`, seen from the side `facing` points to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    /// Unique among targets and obstacles.
    pub id: String,
    /// Start point `[x, y]`, metres.
    pub a: [f64; 2],
    /// End point `[x, y]`, metres.
    pub b: [f64; 2],
    /// Any vector on the side the target faces; its pose is the unit normal of `a → b` on that
    /// side. Default: the left normal of `a → b`. Must not be parallel to the segment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub facing: Option<[f64; 2]>,
    /// Width of the centred part that must be covered (≤ the segment's width); the whole
    /// segment still occludes other targets. Default: the whole segment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feature_width: Option<f64>,
    /// 3D: the target is the vertical rectangle over `a → b` of this height, metres (> 0).
    /// In a 3D scenario every target needs one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// 3D: height of the rectangle's lower edge above the ground, metres (≥ 0, default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<f64>,
}

/// An obstacle polyline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// Unique among targets and obstacles.
    pub id: String,
    /// Vertices `[x, y]`, metres; at least 2 (3 when closed).
    pub points: Vec<[f64; 2]>,
    /// Whether the last vertex joins the first, enclosing a solid region (default false).
    #[serde(default)]
    pub closed: bool,
    /// 3D: height of the walls above the ground, metres (> 0); a closed obstacle is then a
    /// solid prism with a roof. Default: unbounded, blocking at every altitude.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
}

/// The JSON Schema of scenario files, as committed in `docs/scenario.schema.json`.
pub fn scenario_schema() -> String {
    super::to_json(&schemars::schema_for!(ScenarioFile))
}
