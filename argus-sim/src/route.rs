//! Routing a fixed fleet over a plan's cameras (paper §8.2): the cameras become the stops of a
//! multiple travelling salesmen problem solved by `argus-mtsp`, each leg priced as the simulated
//! drones fly it, climbing over what is in the way ([`crate::path::flight_length`]).
//!
//! ```
//! use argus_core::model::Fleet;
//! use argus_core::{plan, Camera, PlanOptions, Scenario, Target};
//! use glam::DVec2;
//!
//! let scenario = Scenario {
//!     name: "two".into(),
//!     camera: Camera::new_deg(60.0, 10.0),
//!     targets: vec![
//!         Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)),
//!         Target::facing_left("t2", DVec2::new(40.0, 0.0), DVec2::new(41.0, 0.0)),
//!     ],
//!     obstacles: vec![],
//!     fleet: None,
//!     altitudes: Default::default(),
//!     tracks: Vec::new(),
//!     origin: None,
//! };
//! let mut plan = plan(&scenario, &PlanOptions::default()).unwrap();
//! let routing = argus_sim::route(&scenario, &plan, &Fleet::with_drones(2), 1).unwrap();
//! plan.routes = routing.routes.clone();
//! assert_eq!(routing.flying(), 2);
//! assert!(routing.makespan_s() > 0.0);
//! ```

use argus_core::file::{Plan, Route};
use argus_core::model::Fleet;
use argus_core::Scenario;
use argus_mtsp::{solve, Matrix, Objective, Problem, SolveError, SolveOptions, Stop};
use glam::DVec3;
use std::fmt;

/// Why a fleet could not be routed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RouteError {
    /// `fleet.objective` names no objective.
    #[error("{0}")]
    Objective(#[from] argus_mtsp::UnknownObjective),
    /// The routing problem is invalid or infeasible (e.g. over the battery).
    #[error("fleet: {0}")]
    Solve(#[from] SolveError),
}

/// A fleet's routes over a plan's cameras, with what they cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Routing {
    /// One route per drone (`d1`, `d2`, …), some perhaps empty: what the plan file's `routes`
    /// holds.
    pub routes: Vec<Route>,
    /// The objective the routes minimise.
    pub objective: Objective,
    /// Where the drones take off and land.
    pub depot: DVec3,
}

impl Routing {
    /// The longest route's time, seconds.
    pub fn makespan_s(&self) -> f64 {
        self.routes.iter().map(|r| r.time_s).fold(0.0, f64::max)
    }

    /// The routes' total length, metres.
    pub fn length_m(&self) -> f64 {
        self.routes.iter().map(|r| r.length_m).sum()
    }

    /// The routes' total energy (the paper's Table 2 model), joules.
    pub fn energy_j(&self) -> f64 {
        self.routes.iter().map(|r| r.energy_j).sum()
    }

    /// How many drones have a camera to visit.
    pub fn flying(&self) -> usize {
        self.routes.iter().filter(|r| !r.cameras.is_empty()).count()
    }
}

/// The one-line summary `argus plan` prints.
impl fmt::Display for Routing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "fleet: {} drones ({} flying), {}: makespan {:.1} s, {:.1} m in all, {:.0} J; depot ({}, {}, {})",
            self.routes.len(),
            self.flying(),
            self.objective.name(),
            self.makespan_s(),
            self.length_m(),
            self.energy_j(),
            self.depot.x,
            self.depot.y,
            self.depot.z
        )
    }
}

/// The search budget of [`route`]: iterations and no time limit, so that the same plan, fleet
/// and seed always give the same routes.
pub fn routing_options(seed: u64) -> SolveOptions {
    SolveOptions {
        seed,
        iterations: 4_000,
        patience: 1_500,
        time_limit: None,
        target: None,
    }
}

/// Route `fleet` over `plan`'s cameras (each visited once, by one drone, at the fleet's
/// altitude, holding `dwell_s` and turning to the camera's heading), with the search budget of
/// [`routing_options`]`(seed)`.
pub fn route(
    scenario: &Scenario,
    plan: &Plan,
    fleet: &Fleet,
    seed: u64,
) -> Result<Routing, RouteError> {
    let objective: Objective = fleet.objective.parse()?;
    let points: Vec<DVec3> = std::iter::once(fleet.depot)
        .chain(
            plan.cameras
                .iter()
                .map(|c| c.position.with_altitude(fleet.altitude)),
        )
        .collect();
    let stops = plan
        .cameras
        .iter()
        .map(|c| Stop {
            dwell_s: fleet.dwell_s,
            heading: Some(c.heading_deg.to_radians()),
        })
        .collect();
    let problem = Problem {
        stops,
        fleet: argus_mtsp::Fleet {
            drones: fleet.drones,
            speed_mps: fleet.speed_mps,
            yaw_rate: fleet.yaw_rate,
            battery_j: fleet.battery_j,
        },
        objective,
        bounds: Default::default(),
        energy: Default::default(),
        cost: Box::new(Matrix::from_fn(points.len(), |a, b| {
            crate::path::flight_length(scenario, points[a], points[b])
        })),
    };
    let solution = solve(&problem, &routing_options(seed))?;
    let routes = solution
        .reports
        .iter()
        .enumerate()
        .map(|(k, r)| Route {
            drone: format!("d{}", k + 1),
            cameras: r
                .stops
                .iter()
                .map(|&s| plan.cameras[s].id.clone())
                .collect(),
            arrivals_s: r.arrivals_s.clone(),
            length_m: r.length_m,
            time_s: r.time_s,
            energy_j: r.energy_j,
        })
        .collect();
    Ok(Routing {
        routes,
        objective,
        depot: fleet.depot,
    })
}
