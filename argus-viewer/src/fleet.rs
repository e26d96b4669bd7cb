//! Routing a plan's cameras with a fixed fleet (paper §8.2, [`argus_sim::route()`]), the
//! routes stored in the plan file.

use crate::CliError;
use argus_core::file::Plan;
use argus_core::model::Fleet;
use argus_core::Scenario;

/// Route `fleet` over `plan`'s cameras ([`argus_sim::route()`]) and store the routes in the
/// plan. Returns the one-line summary.
pub fn route_plan(
    scenario: &Scenario,
    plan: &mut Plan,
    fleet: &Fleet,
    seed: u64,
) -> Result<String, CliError> {
    let routing = argus_sim::route(scenario, plan, fleet, seed).map_err(CliError::input)?;
    plan.routes = routing.routes.clone();
    Ok(routing.to_string())
}
