//! Routing a fixed fleet over a plan's cameras (paper §8.2): the cameras become the stops of a
//! multiple travelling salesmen problem solved by `argus-mtsp`, each leg priced as the simulated
//! drones fly it, climbing over what is in the way as clear of it as their environment has
//! them climb ([`crate::path::flight_length_within`]).
//!
//! ```
//! use argus_core::model::Fleet;
//! use argus_core::{plan, Camera, PlanOptions, Scenario, Target};
//! use glam::DVec2;
//!
//! let scenario = Scenario {
//!     targets: vec![
//!         Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)),
//!         Target::facing_left("t2", DVec2::new(40.0, 0.0), DVec2::new(41.0, 0.0)),
//!     ],
//!     ..Scenario::new("two", Camera::new_deg(60.0, 10.0))
//! };
//! let mut plan = plan(&scenario, &PlanOptions::default()).unwrap();
//! let routing = argus_sim::route(&scenario, &plan, &Fleet::with_drones(2), 1).unwrap();
//! plan.routes = routing.routes.clone();
//! assert_eq!(routing.flying(), 2);
//! assert!(routing.makespan_s() > 0.0);
//! ```

use crate::pace::{BRAKE_MPS2, LANDING_MPS};
use crate::Environment;
use argus_core::file::{Plan, Route};
use argus_core::model::Fleet;
use argus_core::Scenario;
use argus_mtsp::{
    solve, solve_sorties, EnergyModel, Matrix, Objective, Problem, SolveError, SolveOptions, Stop,
};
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
    /// One route per sortie, drone by drone (`d1`, `d2`, …), some perhaps empty: what the
    /// plan file's `routes` holds. A drone flies more than one sortie only when one battery
    /// cannot hold its work.
    pub routes: Vec<Route>,
    /// The objective the routes minimise.
    pub objective: Objective,
    /// Where the drones take off and land.
    pub depot: DVec3,
    /// When the routes fly in more sorties than drones: the makespan the same fleet would
    /// have with unlimited batteries, seconds, to set the cost of the swaps against.
    pub unlimited_makespan_s: Option<f64>,
}

impl Routing {
    /// When the last drone lands for the last time, seconds after take-off.
    pub fn makespan_s(&self) -> f64 {
        self.routes.iter().map(Route::end_s).fold(0.0, f64::max)
    }

    /// The number of sorties that visit a camera: the batteries used.
    pub fn sorties(&self) -> usize {
        self.routes.iter().filter(|r| !r.cameras.is_empty()).count()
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
        argus_core::file::by_drone(&self.routes)
            .iter()
            .filter(|d| d.iter().any(|r| !r.cameras.is_empty()))
            .count()
    }
}

/// The one-line summary `argus plan` prints.
impl fmt::Display for Routing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "fleet: {} drones ({} flying), {}: makespan {:.1} s, {:.1} m in all, {:.0} J; depot ({}, {}, {})",
            argus_core::file::by_drone(&self.routes).len(),
            self.flying(),
            self.objective.name(),
            self.makespan_s(),
            self.length_m(),
            self.energy_j(),
            self.depot.x,
            self.depot.y,
            self.depot.z
        )?;
        if let Some(unlimited) = self.unlimited_makespan_s {
            writeln!(
                f,
                "sorties: {} on one battery each; makespan {:.1} s against {:.1} s with unlimited batteries ({:+.1} %)",
                self.sorties(),
                self.makespan_s(),
                unlimited,
                100.0 * (self.makespan_s() / unlimited.max(1e-9) - 1.0)
            )?;
        }
        Ok(())
    }
}

/// How long a simulated drone takes to settle at a camera once its setpoint has stopped
/// there (within 5 cm, slower than 0.1 m/s, turned to within 1°), s. Measured: 1.4 to 1.6 s
/// at 1 to 4 m/s; `argus-sim/tests/sorties.rs` checks the routes' times against the flights.
pub const SETTLE_S: f64 = 1.5;

/// What a stop costs a simulated drone beyond its leg at cruise speed and its turn, s:
/// braking to a stop at [`BRAKE_MPS2`] loses `speed / (2 · BRAKE_MPS2)`, then it settles
/// ([`SETTLE_S`]).
///
/// ```
/// assert_eq!(argus_sim::route::stop_overhead_s(2.0), 0.5 + argus_sim::route::SETTLE_S);
/// ```
pub fn stop_overhead_s(speed_mps: f64) -> f64 {
    speed_mps / (2.0 * BRAKE_MPS2) + SETTLE_S
}

/// What taking off and landing cost a simulated drone beyond the legs at cruise speed, s: the
/// climb stops above the pad before the first leg (braking), and the last `altitude` metres
/// down are flown at [`LANDING_MPS`].
///
/// ```
/// // 4 m/s, 3 m: 1 s braking, 6 s descending instead of 0.75 s.
/// assert_eq!(argus_sim::route::sortie_overhead_s(4.0, 3.0), 1.0 + 6.0 - 0.75);
/// ```
pub fn sortie_overhead_s(speed_mps: f64, altitude: f64) -> f64 {
    let altitude = altitude.max(1.0);
    speed_mps / (2.0 * BRAKE_MPS2) + (altitude / LANDING_MPS - altitude / speed_mps).max(0.0)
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
/// [`routing_options`]`(seed)`. Times and energies are what the simulated drones spend: Table 2's
/// figures at the fleet's speed ([`EnergyModel::cruising`]), and each stop's braking and
/// settling ([`stop_overhead_s`]) and each sortie's take-off and landing
/// ([`sortie_overhead_s`]) as hovering. When one battery per drone (less the reserve) cannot hold the
/// work, the drones fly sorties, each within a battery, `fleet.swap_s` apart
/// ([`argus_mtsp::solve_sorties`]). The legs are priced as flown in the fleet's own
/// environment ([`Environment::of`]; [`route_in`] for another).
pub fn route(
    scenario: &Scenario,
    plan: &Plan,
    fleet: &Fleet,
    seed: u64,
) -> Result<Routing, RouteError> {
    route_in(scenario, plan, fleet, &Environment::of(fleet), seed)
}

/// [`route`] for a fleet flying in `environment`: each leg priced as flown there, its climbs
/// over the obstacles [`Environment::clearance_m`] clear of them (wider on a GNSS estimate,
/// as the simulation and the exported missions fly them), so that the times, the energies
/// and the sorties they are split into are what the drones spend.
///
/// ```
/// use argus_sim::{route, route_in, Environment};
/// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// let plan = argus_3d::plan(&s, &Default::default()).unwrap();
/// let fleet = argus_core::model::Fleet::with_drones(3);
/// let calm = route(&s, &plan, &fleet, 1).unwrap();
/// let gnss = route_in(&s, &plan, &fleet, &Environment::gnss(1.0), 1).unwrap();
/// // Climbing 5 m clear of the roofs instead of 1 m takes longer.
/// assert!(gnss.makespan_s() > calm.makespan_s());
/// ```
pub fn route_in(
    scenario: &Scenario,
    plan: &Plan,
    fleet: &Fleet,
    environment: &Environment,
    seed: u64,
) -> Result<Routing, RouteError> {
    let clearance_m = environment.clearance_m();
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
            dwell_s: fleet.dwell_s + stop_overhead_s(fleet.speed_mps),
            heading: Some(c.heading_deg.to_radians()),
        })
        .collect();
    let problem = Problem {
        stops,
        fleet: argus_mtsp::Fleet {
            drones: fleet.drones,
            speed_mps: fleet.speed_mps,
            yaw_rate: fleet.yaw_rate,
            battery_j: fleet.usable_battery_j(),
            sortie_s: sortie_overhead_s(fleet.speed_mps, fleet.altitude),
        },
        objective,
        bounds: Default::default(),
        energy: EnergyModel::cruising(fleet.speed_mps),
        cost: Box::new(Matrix::from_fn(points.len(), |a, b| {
            crate::path::flight_length_within(scenario, points[a], points[b], clearance_m)
        })),
    };
    let options = routing_options(seed);
    let solution = solve_sorties(&problem, fleet.swap_s, &options)?;
    let routes: Vec<Route> = solution
        .sorties
        .iter()
        .map(|s| Route {
            drone: format!("d{}", s.drone + 1),
            sortie: s.index + 1,
            start_s: s.start_s,
            cameras: s
                .route
                .stops
                .iter()
                .map(|&c| plan.cameras[c].id.clone())
                .collect(),
            arrivals_s: s.route.arrivals_s.clone(),
            length_m: s.route.length_m,
            time_s: s.route.time_s,
            energy_j: s.route.energy_j,
        })
        .collect();
    let unlimited_makespan_s = if routes.len() > fleet.drones {
        let unlimited = Problem {
            fleet: argus_mtsp::Fleet {
                battery_j: None,
                ..problem.fleet
            },
            objective: Objective::MinMax,
            ..problem
        };
        Some(solve(&unlimited, &options)?.value)
    } else {
        None
    };
    Ok(Routing {
        routes,
        objective,
        depot: fleet.depot,
        unlimited_makespan_s,
    })
}
