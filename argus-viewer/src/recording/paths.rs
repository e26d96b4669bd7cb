//! Entity paths, chosen once: the tree a user navigates in the viewer.
//!
//! ```text
//! world/targets/<id>            target segment, label and facing arrow, coloured by status
//! world/obstacles/<id>          obstacle polyline (and its solid, when it has a height)
//! world/cameras/<id>            2D: camera position, field-of-view wedge and a sightline to
//!                               each target it covers; 3D: position
//! world/cameras/<id>/view       3D: the camera's frame and pinhole (the viewer draws the frustum)
//! world/cameras/<id>/sightlines 3D: lines to the targets it covers
//! world/routes/<drone>          fleet route, depot to depot
//! world/depot                   the fleet's depot
//! planner/bcpf                  BCPF outlines, each strip labelled with its target
//! planner/aov                   AOV circles (--debug-geometry)
//! planner/cpf                   exact CPF boundaries (approx, exact; others with --debug-geometry)
//! planner/candidates            candidate locations, labelled with the targets they cover
//! planner/greedy/pick           the configuration chosen at each greedy_step
//! planner/greedy/newly_covered  the targets it newly covers
//! planner/uncovered             targets still uncovered (scalar, per greedy_step)
//! stats                         run statistics (markdown)
//! world/drones/<d>              simulated drone pose (sim_time), body box
//! world/drones/<d>/camera       its camera: gimbal orientation and pinhole
//! world/drones/<d>/velocity     velocity arrow
//! world/drones/<d>/setpoint     the controller's commanded position
//! world/targets/<id>/captured   marker from the first shot that covered it (sim_time)
//! world/targets/<id>            moving targets: their motion, a Transform3D (sim_time)
//! world/targets/<id>/now        marker: covered by some drone now or not (sim_time colour)
//! world/watch/cameras           moving targets: the configurations of the latest replan,
//!                               labelled with the drone sent (sim_time)
//! world/watch/predicted         moving targets: each target's predicted path over the
//!                               replan's horizon (sim_time)
//! coverage                      fraction of the targets covered now (sim_time)
//! coverage/bound                moving targets: the teleport bound's fraction (sim_time)
//! coverage/reach                moving targets: that bound within reach of the depot (sim_time)
//! drones/<d>/thrust/r0…r3       rotor thrusts, N
//! drones/<d>/energy_j           energy spent, J
//! drones/<d>/tracking_error_m   distance from the setpoint, m
//! events                        mission events: takeoff, arrive, capture, land, collision, fence
//! ```

/// Everything spatial.
pub const WORLD: &str = "world";
/// Planner internals, hideable as one.
pub const PLANNER: &str = "planner";
/// The statistics document.
pub const STATS: &str = "stats";
/// The greedy selection's timeline.
pub const GREEDY_STEP: &str = "greedy_step";
/// Candidate locations.
pub const CANDIDATES: &str = "planner/candidates";
/// The greedy pick of the current step.
pub const GREEDY_PICK: &str = "planner/greedy/pick";
/// Targets newly covered at the current step.
pub const GREEDY_NEW: &str = "planner/greedy/newly_covered";
/// Targets still uncovered.
pub const UNCOVERED: &str = "planner/uncovered";
/// The depot.
pub const DEPOT: &str = "world/depot";
/// Mission events of a simulation.
pub const EVENTS: &str = "events";
/// Fraction of the targets covered now.
pub const COVERAGE: &str = "coverage";
/// The teleport bound of a watch, as a fraction of the targets (sim_time).
pub const COVERAGE_BOUND: &str = "coverage/bound";
/// The teleport bound within reach of the depot (`argus_sim::bound::bounds`).
pub const COVERAGE_REACH: &str = "coverage/reach";
/// The configurations of the latest replan.
pub const WATCH_CAMERAS: &str = "world/watch/cameras";
/// Moving targets: each target's path over the replan's horizon, as the fleet predicted it.
pub const WATCH_PREDICTED: &str = "world/watch/predicted";

/// `world/drones/<drone>`.
pub fn drone(id: &str) -> String {
    format!("world/drones/{id}")
}

/// `world/drones/<drone>/<part>`.
pub fn drone_part(id: &str, part: &str) -> String {
    format!("world/drones/{id}/{part}")
}

/// `drones/<drone>`: a drone's time series.
pub fn series(id: &str) -> String {
    format!("drones/{id}")
}

/// `world/targets/<id>`.
pub fn target(id: &str) -> String {
    format!("world/targets/{id}")
}

/// `world/obstacles/<id>`.
pub fn obstacle(id: &str) -> String {
    format!("world/obstacles/{id}")
}

/// `world/cameras/<id>`.
pub fn camera(id: &str) -> String {
    format!("world/cameras/{id}")
}

/// `world/routes/<route>`: the drone's name, or the drone's and the sortie's (`d1-s2`) when
/// it flies several ([`argus_core::file::Route::name`]).
pub fn route(name: &str) -> String {
    format!("world/routes/{name}")
}

/// BCPF outlines of all targets, a strip labelled with its target per piece.
pub const BCPF: &str = "planner/bcpf";
/// Exact CPF boundaries of all targets (approx, exact; others with `--debug-geometry`).
pub const CPF: &str = "planner/cpf";
/// AOV circles of all targets (`--debug-geometry`).
pub const AOV: &str = "planner/aov";
