//! Routes as returned to the caller, with per-route figures, and the errors of routing.

use crate::instance::Physics;
use crate::problem::{Objective, Problem};
use crate::search::State;
use std::time::Duration;

/// One drone's route.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteReport {
    /// Stops in visiting order (indices into `Problem::stops`).
    pub stops: Vec<usize>,
    /// Arrival time at each stop, seconds after leaving the depot.
    pub arrivals_s: Vec<f64>,
    /// Distance flown, depot to depot, metres.
    pub length_m: f64,
    /// Duration: travel, turning and dwell, seconds.
    pub time_s: f64,
    /// Energy by the problem's [`crate::EnergyModel`], joules.
    pub energy_j: f64,
}

/// A routing of the fleet.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Per drone, the stops in visiting order (indices into `Problem::stops`); empty for a drone
    /// that stays at the depot.
    pub routes: Vec<Vec<usize>>,
    /// The objective's value: the longest route's time (min-max), the total length (min-sum)
    /// or the total energy (energy).
    pub value: f64,
    /// Figures per route.
    pub reports: Vec<RouteReport>,
    /// Time spent solving.
    pub elapsed: Duration,
    /// When, within `elapsed`, the returned routing was found.
    pub found_after: Duration,
}

impl Solution {
    pub(crate) fn from_state(
        problem: &Problem,
        state: &State<'_>,
        elapsed: Duration,
        found_after: Duration,
    ) -> Self {
        let routes: Vec<Vec<usize>> = state
            .sequences()
            .into_iter()
            .map(|s| s.into_iter().map(|v| v as usize - 1).collect())
            .collect();
        Solution {
            found_after,
            ..Self::from_routes(problem, routes, elapsed)
        }
    }

    /// Figures for given routes (stop indices), e.g. to evaluate a routing made elsewhere.
    pub fn from_routes(problem: &Problem, routes: Vec<Vec<usize>>, elapsed: Duration) -> Self {
        let phys = Physics::new(problem);
        let e = problem.energy;
        let reports: Vec<RouteReport> = routes
            .iter()
            .map(|r| {
                let nodes: Vec<usize> = std::iter::once(0)
                    .chain(r.iter().map(|s| s + 1))
                    .chain(std::iter::once(0))
                    .collect();
                let (mut t, mut len, mut yaw, mut dwell) = (0.0, 0.0, 0.0, 0.0);
                let mut arrivals = Vec::with_capacity(r.len());
                for w in nodes.windows(2) {
                    let (a, b) = (w[0], w[1]);
                    let d = phys.dist[a * phys.n + b];
                    let y = phys.yaw_s[a * phys.n + b];
                    len += d;
                    yaw += y;
                    t += d / problem.fleet.speed_mps + y;
                    if b != 0 {
                        arrivals.push(t);
                        t += phys.dwell_s[b];
                        dwell += phys.dwell_s[b];
                    }
                }
                if !r.is_empty() {
                    t += problem.fleet.sortie_s;
                    dwell += problem.fleet.sortie_s;
                }
                RouteReport {
                    stops: r.clone(),
                    arrivals_s: arrivals,
                    length_m: len,
                    time_s: t,
                    energy_j: e.j_per_m * len + e.rotate_w * yaw + e.hover_w * dwell,
                }
            })
            .collect();
        let value = match problem.objective {
            Objective::MinMax => reports.iter().map(|r| r.time_s).fold(0.0, f64::max),
            Objective::MinSum => reports.iter().map(|r| r.length_m).sum(),
            Objective::Energy => reports.iter().map(|r| r.energy_j).sum(),
        };
        Solution {
            routes,
            value,
            reports,
            elapsed,
            found_after: elapsed,
        }
    }
}

/// Why no routing was produced.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// A parameter is out of range.
    #[error("{0}")]
    Invalid(String),
    /// The constraints cannot all be met.
    #[error("{0}")]
    Infeasible(String),
}

/// Check a problem's parameters and the obvious infeasibilities.
pub(crate) fn check(p: &Problem) -> Result<(), SolveError> {
    let bad = |m: String| Err(SolveError::Invalid(m));
    let f = &p.fleet;
    if f.drones == 0 {
        return bad("drones: must be at least 1".into());
    }
    if !(f.speed_mps.is_finite() && f.speed_mps > 0.0) {
        return bad(format!("speed: is {}, must be positive", f.speed_mps));
    }
    if !(f.yaw_rate.is_finite() && f.yaw_rate > 0.0) {
        return bad(format!("yaw rate: is {}, must be positive", f.yaw_rate));
    }
    if let Some(b) = f.battery_j {
        if !(b.is_finite() && b > 0.0) {
            return bad(format!("battery: is {b} J, must be positive"));
        }
    }
    if !(f.sortie_s.is_finite() && f.sortie_s >= 0.0) {
        return bad(format!(
            "sortie time: is {} s, must be finite and ≥ 0",
            f.sortie_s
        ));
    }
    if p.cost.nodes() != p.stops.len() + 1 {
        return bad(format!(
            "the cost knows {} nodes, expected {} (depot and {} stops)",
            p.cost.nodes(),
            p.stops.len() + 1,
            p.stops.len()
        ));
    }
    for (i, s) in p.stops.iter().enumerate() {
        if !(s.dwell_s.is_finite() && s.dwell_s >= 0.0) {
            return bad(format!(
                "stop {i}: dwell {} s must be finite and ≥ 0",
                s.dwell_s
            ));
        }
    }
    let (n, k, b) = (p.stops.len(), f.drones, &p.bounds);
    if b.min_stops > b.max_stops {
        return bad(format!(
            "min stops ({}) exceeds max stops ({})",
            b.min_stops, b.max_stops
        ));
    }
    if k.saturating_mul(b.max_stops) < n {
        return Err(SolveError::Infeasible(format!(
            "{k} drones with at most {} stops each cannot visit {n} stops",
            b.max_stops
        )));
    }
    if k.saturating_mul(b.min_stops) > n {
        return Err(SolveError::Infeasible(format!(
            "{k} drones with at least {} stops each need {} stops, there are {n}",
            b.min_stops,
            k * b.min_stops
        )));
    }
    Ok(())
}

/// The energy of a route to stop node `v` alone and back: the least any route with it needs.
pub(crate) fn round_trip_j(p: &Problem, v: usize) -> f64 {
    let e = p.energy;
    e.j_per_m * 2.0 * p.cost.distance(0, v)
        + e.hover_w * (p.stops[v - 1].dwell_s + p.fleet.sortie_s)
}

/// The error when stop node `v` fits in no drone's battery; `cheapest` is the least energy a
/// route would have with it inserted.
pub(crate) fn no_room(p: &Problem, v: usize, cheapest: f64) -> SolveError {
    let battery = p.fleet.battery_j.unwrap_or(f64::INFINITY);
    let round_trip = round_trip_j(p, v);
    if round_trip > battery {
        SolveError::Infeasible(format!(
            "battery budget of {battery} J falls short: stop {} alone needs {round_trip:.1} J \
             (depot and back), {:.1} J more",
            v - 1,
            round_trip - battery
        ))
    } else {
        SolveError::Infeasible(format!(
            "battery budget of {battery} J per drone falls short: with the stops placed so far, \
             the cheapest route that could take stop {} would need {cheapest:.1} J, {:.1} J more \
             (more drones or a larger battery would do)",
            v - 1,
            cheapest - battery
        ))
    }
}
