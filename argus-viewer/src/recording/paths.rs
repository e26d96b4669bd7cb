//! Entity paths, chosen once: the tree a user navigates in the viewer.
//!
//! ```text
//! world/targets/<id>            target segment (+ facing arrow, label), coloured by status
//! world/obstacles/<id>          obstacle polyline
//! world/cameras/<id>            camera position
//! world/cameras/<id>/fov        field-of-view wedge
//! world/cameras/<id>/sightlines lines to the targets it covers
//! world/routes/<drone>          fleet route, depot to depot
//! world/depot                   the fleet's depot
//! planner/bcpf/<target>         BCPF outline of each target
//! planner/aov/<target>          AOV circle of each target (--debug-geometry)
//! planner/cpf/<target>          exact CPF boundary (approx, exact; others with --debug-geometry)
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
//! coverage                      fraction of the targets covered now (sim_time)
//! drones/<d>/thrust/r0…r3       rotor thrusts, N
//! drones/<d>/energy_j           energy spent, J
//! drones/<d>/tracking_error_m   distance from the setpoint, m
//! events                        mission events: takeoff, arrive, capture, land, collision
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
/// The configurations of the latest replan.
pub const WATCH_CAMERAS: &str = "world/watch/cameras";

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

/// `world/routes/<drone>`.
pub fn route(drone: &str) -> String {
    format!("world/routes/{drone}")
}

/// `planner/bcpf/<target>`.
pub fn bcpf(id: &str) -> String {
    format!("planner/bcpf/{id}")
}

/// `planner/cpf/<target>`.
pub fn cpf(id: &str) -> String {
    format!("planner/cpf/{id}")
}

/// `planner/aov/<target>`.
pub fn aov(id: &str) -> String {
    format!("planner/aov/{id}")
}
