//! Routing a plan's cameras with a fixed fleet (paper §8.2): the cameras become the stops of
//! a multiple travelling salesmen problem solved by `argus-mtsp`, and the routes go into the
//! plan file.

use crate::CliError;
use argus_core::file::{Plan, Route};
use argus_core::model::Fleet;
use argus_core::Scenario;
use argus_mtsp::{solve, Matrix, Objective, Problem, SolveOptions, Stop};
use glam::DVec3;

/// Search budget for plan routing: an iteration budget and no time limit, so that the same
/// scenario and seed always give the same plan file.
pub fn plan_routing_options(seed: u64) -> SolveOptions {
    SolveOptions {
        seed,
        iterations: 4_000,
        patience: 1_500,
        time_limit: None,
        target: None,
    }
}

/// Route `fleet` over `plan`'s cameras and store the routes in the plan; legs are priced as
/// the simulated drones fly them, climbing over what is in the way
/// ([`argus_sim::mission::flight_length`]). Returns a one-line summary.
pub fn route_plan(
    scenario: &Scenario,
    plan: &mut Plan,
    fleet: &Fleet,
    seed: u64,
) -> Result<String, CliError> {
    let objective: Objective = fleet.objective.parse().map_err(CliError::input)?;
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
            argus_sim::mission::flight_length(scenario, points[a], points[b])
        })),
    };
    let solution = solve(&problem, &plan_routing_options(seed))
        .map_err(|e| CliError::input(format!("fleet: {e}")))?;
    plan.routes = solution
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
    let makespan = solution
        .reports
        .iter()
        .map(|r| r.time_s)
        .fold(0.0, f64::max);
    let length: f64 = solution.reports.iter().map(|r| r.length_m).sum();
    let energy: f64 = solution.reports.iter().map(|r| r.energy_j).sum();
    let used = solution.routes.iter().filter(|r| !r.is_empty()).count();
    Ok(format!(
        "fleet: {} drones ({} flying), {}: makespan {:.1} s, {:.1} m in all, {:.0} J; depot ({}, {}, {})\n",
        fleet.drones,
        used,
        objective.name(),
        makespan,
        length,
        energy,
        fleet.depot.x,
        fleet.depot.y,
        fleet.depot.z
    ))
}
