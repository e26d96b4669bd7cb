//! Battery-sized sorties: when one battery per drone cannot hold the work, split it into
//! sorties that each leave from the depot and come back to it, with a battery swap between a
//! drone's sorties.
//!
//! The sorties are routed as `k·S` virtual vehicles, each with one battery, for the least
//! number of sorties per drone `S` that the search can fit; then the sorties are given to the
//! `k` drones longest first, each to the drone that would finish it soonest (LPT scheduling),
//! a drone's sorties flown one after the other with `swap_s` between them. For min-max the
//! routing of the virtual vehicles is tried both balanced (min-max) and shortest in all
//! (min-sum), with `S` and `S + 1`, and the schedule with the shortest makespan is kept.

use crate::cost::Matrix;
use crate::problem::{Objective, Problem, StopBounds};
use crate::solution::{RouteReport, Solution, SolveError};
use crate::solve::{solve, SolveOptions};
use std::time::{Duration, Instant};

/// One sortie: a drone's flight from the depot and back on one battery.
#[derive(Debug, Clone, PartialEq)]
pub struct Sortie {
    /// The drone that flies it, `0..drones`.
    pub drone: usize,
    /// Its place among the drone's sorties, from 0.
    pub index: usize,
    /// When it takes off, seconds after the drone's first take-off (the sorties before it
    /// and a battery swap after each).
    pub start_s: f64,
    /// The route: stops, arrivals (from this sortie's take-off), length, time, energy.
    pub route: RouteReport,
}

/// A routing of the fleet in sorties.
#[derive(Debug, Clone, PartialEq)]
pub struct Sorties {
    /// Every drone's sorties in flying order, drone by drone; a drone with nothing to do has
    /// one empty sortie.
    pub sorties: Vec<Sortie>,
    /// The objective's value: the latest landing (min-max: every sortie and swap of a drone
    /// in turn), the total length (min-sum) or the total energy (energy).
    pub value: f64,
    /// Time spent solving.
    pub elapsed: Duration,
}

impl Sorties {
    /// When each drone lands for the last time, seconds after its first take-off.
    pub fn finish_s(&self, drones: usize) -> Vec<f64> {
        let mut end = vec![0.0f64; drones];
        for s in &self.sorties {
            end[s.drone] = end[s.drone].max(s.start_s + s.route.time_s);
        }
        end
    }

    /// Sorties that visit at least one stop: the batteries used.
    pub fn flown(&self) -> usize {
        self.sorties
            .iter()
            .filter(|s| !s.route.stops.is_empty())
            .count()
    }
}

/// Route `problem`'s fleet in sorties, each within `problem.fleet.battery_j`, with `swap_s`
/// seconds on the ground between a drone's sorties. Without a battery, or when one battery
/// per drone is enough, every drone flies one sortie: the routing of [`solve`].
///
/// ```
/// use argus_mtsp::{solve_sorties, Euclidean, Fleet, Objective, Problem, SolveOptions, Stop};
/// use glam::DVec3;
/// // Stops 100 m east and 100 m west; one drone whose battery holds one of them at a time.
/// let pts = vec![DVec3::ZERO, DVec3::new(100.0, 0.0, 0.0), DVec3::new(-100.0, 0.0, 0.0)];
/// let mut fleet = Fleet::new(1);
/// fleet.battery_j = Some(15_000.0); // a round trip is 200 m × 65.63 J/m = 13 126 J
/// let problem = Problem {
///     stops: vec![Stop::default(); 2],
///     fleet,
///     objective: Objective::MinMax,
///     bounds: Default::default(),
///     energy: Default::default(),
///     cost: Box::new(Euclidean::new(pts)),
/// };
/// let s = solve_sorties(&problem, 60.0, &SolveOptions::default()).unwrap();
/// assert_eq!(s.flown(), 2);
/// assert!(s.sorties.iter().all(|x| x.route.energy_j <= 15_000.0));
/// // 200 s out and back, a 60 s swap, 200 s out and back.
/// assert!((s.value - 460.0).abs() < 1e-9);
/// assert_eq!(s.sorties[1].start_s, 260.0);
/// ```
pub fn solve_sorties(
    problem: &Problem,
    swap_s: f64,
    options: &SolveOptions,
) -> Result<Sorties, SolveError> {
    if !(swap_s.is_finite() && swap_s >= 0.0) {
        return Err(SolveError::Invalid(format!(
            "swap time: is {swap_s} s, must be finite and ≥ 0"
        )));
    }
    let started = Instant::now();
    let single = match solve(problem, options) {
        Ok(s) => return Ok(one_each(s, started)),
        Err(e) => e,
    };
    let Some(battery) = problem.fleet.battery_j else {
        return Err(single);
    };
    if problem.bounds != StopBounds::default() || matches!(single, SolveError::Invalid(_)) {
        return Err(single);
    }
    // A stop whose round trip alone exceeds the battery fits no sortie.
    for v in 1..=problem.stops.len() {
        let alone = crate::solution::round_trip_j(problem, v);
        if alone > battery {
            return Err(crate::solution::no_room(problem, v, alone));
        }
    }
    let k = problem.fleet.drones;
    let n = problem.stops.len();
    let cost = Matrix::from_fn(n + 1, |a, b| problem.cost.distance(a, b));
    let virtual_problem = |vehicles: usize, objective: Objective| Problem {
        stops: problem.stops.clone(),
        fleet: crate::problem::Fleet {
            drones: vehicles,
            ..problem.fleet
        },
        objective,
        bounds: StopBounds::default(),
        energy: problem.energy,
        cost: Box::new(cost.clone()),
    };
    // The least sorties per drone that the search fits; k·S ≥ n always fits.
    let mut per_drone = 2;
    let first = loop {
        match solve(&virtual_problem(k * per_drone, problem.objective), options) {
            Ok(s) => break s,
            Err(e) if k * per_drone >= n => return Err(e),
            Err(_) => per_drone += 1,
        }
    };
    let mut best = schedule(problem, &first, swap_s);
    if problem.objective == Objective::MinMax {
        let others = [
            (k * per_drone, Objective::MinSum),
            (k * (per_drone + 1), Objective::MinMax),
        ];
        for (vehicles, objective) in others {
            if let Ok(s) = solve(&virtual_problem(vehicles, objective), options) {
                let candidate = schedule(problem, &s, swap_s);
                if candidate.value < best.value * (1.0 - 1e-9) {
                    best = candidate;
                }
            }
        }
    }
    best.elapsed = started.elapsed();
    Ok(best)
}

/// One sortie per drone: [`solve`]'s routes as they are.
fn one_each(s: Solution, started: Instant) -> Sorties {
    Sorties {
        sorties: s
            .reports
            .into_iter()
            .enumerate()
            .map(|(drone, route)| Sortie {
                drone,
                index: 0,
                start_s: 0.0,
                route,
            })
            .collect(),
        value: s.value,
        elapsed: started.elapsed(),
    }
}

/// Give the flown routes of `s` to the drones, longest first, each to the drone that would
/// finish it soonest (a swap before every sortie but a drone's first).
fn schedule(problem: &Problem, s: &Solution, swap_s: f64) -> Sorties {
    let k = problem.fleet.drones;
    let mut routes: Vec<&RouteReport> = s.reports.iter().filter(|r| !r.stops.is_empty()).collect();
    // Longest first; equal times keep the routing's order (a stable sort).
    routes.sort_by(|a, b| b.time_s.total_cmp(&a.time_s));
    let mut end = vec![0.0f64; k];
    let mut mine: Vec<Vec<&RouteReport>> = vec![Vec::new(); k];
    for r in routes {
        let finish = |d: usize| {
            let swap = if mine[d].is_empty() { 0.0 } else { swap_s };
            end[d] + swap + r.time_s
        };
        let d = (0..k)
            .min_by(|&a, &b| finish(a).total_cmp(&finish(b)))
            .expect("at least one drone");
        end[d] = finish(d);
        mine[d].push(r);
    }
    let mut sorties = Vec::new();
    for (drone, routes) in mine.into_iter().enumerate() {
        if routes.is_empty() {
            let empty = Solution::from_routes(problem, vec![Vec::new()], Duration::ZERO);
            sorties.push(Sortie {
                drone,
                index: 0,
                start_s: 0.0,
                route: empty.reports[0].clone(),
            });
        }
        let mut start = 0.0;
        for (index, r) in routes.into_iter().enumerate() {
            sorties.push(Sortie {
                drone,
                index,
                start_s: start,
                route: r.clone(),
            });
            start += r.time_s + swap_s;
        }
    }
    let value = match problem.objective {
        Objective::MinMax => end.iter().copied().fold(0.0, f64::max),
        Objective::MinSum => sorties.iter().map(|s| s.route.length_m).sum(),
        Objective::Energy => sorties.iter().map(|s| s.route.energy_j).sum(),
    };
    Sorties {
        sorties,
        value,
        elapsed: s.elapsed,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Euclidean, Fleet, Stop};
    use glam::DVec3;

    /// `n` stops on a ring of radius `r` around the depot, `k` drones with `battery` J.
    fn ring(n: usize, r: f64, k: usize, battery: Option<f64>, objective: Objective) -> Problem {
        let pts = std::iter::once(DVec3::ZERO)
            .chain((0..n).map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
                DVec3::new(r * a.cos(), r * a.sin(), 0.0)
            }))
            .collect();
        let mut fleet = Fleet::new(k);
        fleet.battery_j = battery;
        problem(pts, fleet, objective, 5.0)
    }

    /// A stop at each of `pts` but the first (the depot), each held `dwell_s`.
    fn problem(pts: Vec<DVec3>, fleet: Fleet, objective: Objective, dwell_s: f64) -> Problem {
        let stop = Stop {
            dwell_s,
            heading: None,
        };
        Problem {
            stops: vec![stop; pts.len() - 1],
            fleet,
            objective,
            bounds: Default::default(),
            energy: Default::default(),
            cost: Box::new(Euclidean::new(pts)),
        }
    }

    /// Every stop the sorties visit, ascending (a stop visited twice appears twice).
    fn visited(s: &Sorties) -> Vec<usize> {
        let mut seen: Vec<usize> = s
            .sorties
            .iter()
            .flat_map(|x| x.route.stops.iter().copied())
            .collect();
        seen.sort_unstable();
        seen
    }

    fn options() -> SolveOptions {
        SolveOptions {
            iterations: 500,
            patience: 200,
            time_limit: None,
            ..Default::default()
        }
    }

    #[test]
    fn every_stop_once_every_sortie_within_the_battery() {
        for objective in [Objective::MinMax, Objective::MinSum, Objective::Energy] {
            // 24 stops 50 m out: one route over all of them is about 2·50 + 24·13 m ≈
            // 27 000 J; a battery of 10 000 J needs three or more sorties.
            let p = ring(24, 50.0, 2, Some(10_000.0), objective);
            let s = solve_sorties(&p, 30.0, &options()).unwrap();
            let seen = visited(&s);
            assert_eq!(seen, (0..24).collect::<Vec<_>>(), "{objective:?}");
            assert!(s.flown() >= 3, "{objective:?}: {} sorties", s.flown());
            for x in &s.sorties {
                assert!(x.route.energy_j <= 10_000.0 + 1e-6, "{objective:?}: {x:?}");
            }
            // Sorties of a drone follow each other with the swap between.
            for d in 0..2 {
                let mine: Vec<&Sortie> = s.sorties.iter().filter(|x| x.drone == d).collect();
                for w in mine.windows(2) {
                    assert!(
                        (w[1].start_s - (w[0].start_s + w[0].route.time_s + 30.0)).abs() < 1e-9
                    );
                    assert_eq!(w[1].index, w[0].index + 1);
                }
            }
            if objective == Objective::MinMax {
                let end = s.finish_s(2);
                assert_eq!(s.value, end[0].max(end[1]));
            }
        }
    }

    #[test]
    fn random_fleets_visit_every_stop_once_within_every_battery() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for case in 0..30 {
            let n = rng.random_range(1..16);
            let k = rng.random_range(1..4);
            let pts = std::iter::once(DVec3::ZERO)
                .chain((0..n).map(|_| {
                    DVec3::new(
                        rng.random_range(-60.0..60.0),
                        rng.random_range(-60.0..60.0),
                        0.0,
                    )
                }))
                .collect::<Vec<_>>();
            let farthest = pts.iter().map(|p| p.length()).fold(0.0, f64::max);
            let mut fleet = Fleet::new(k);
            fleet.sortie_s = rng.random_range(0.0..10.0);
            // Enough for the farthest stop's round trip, and up to three times that.
            let least = 65.63 * 2.0 * farthest + 61.125 * (2.0 + fleet.sortie_s);
            let battery = least * rng.random_range(1.0..3.0);
            fleet.battery_j = Some(battery);
            let objective = [Objective::MinMax, Objective::MinSum, Objective::Energy][case % 3];
            let p = problem(pts, fleet, objective, 2.0);
            let s = solve_sorties(&p, 20.0, &options()).unwrap();
            let seen = visited(&s);
            assert_eq!(seen, (0..n).collect::<Vec<_>>(), "case {case}");
            for x in &s.sorties {
                assert!(
                    x.route.energy_j <= battery * (1.0 + 1e-9),
                    "case {case}: {x:?}"
                );
                assert!(x.drone < k);
            }
            let drones: std::collections::BTreeSet<usize> =
                s.sorties.iter().map(|x| x.drone).collect();
            assert_eq!(drones.len(), k, "case {case}: every drone listed");
        }
    }

    #[test]
    fn one_battery_enough_is_one_sortie_each() {
        let p = ring(10, 20.0, 3, Some(1e9), Objective::MinMax);
        let s = solve_sorties(&p, 30.0, &options()).unwrap();
        let plain = solve(&p, &options()).unwrap();
        assert_eq!(s.sorties.len(), 3);
        assert!(s.sorties.iter().all(|x| x.index == 0 && x.start_s == 0.0));
        assert_eq!(s.value, plain.value);
    }

    #[test]
    fn a_stop_beyond_a_round_trip_is_refused() {
        // 200 m out and back is 13 126 J, and 5 s of hovering 306 J.
        let p = ring(3, 100.0, 1, Some(10_000.0), Objective::MinMax);
        let e = solve_sorties(&p, 0.0, &options()).unwrap_err();
        assert!(e.to_string().contains("alone needs 13431.6 J"), "{e}");
    }

    #[test]
    fn a_bad_swap_time_is_refused() {
        let p = ring(3, 10.0, 1, None, Objective::MinMax);
        let e = solve_sorties(&p, -1.0, &options()).unwrap_err();
        assert!(matches!(e, SolveError::Invalid(_)), "{e}");
    }

    #[test]
    fn deterministic() {
        let p = ring(24, 50.0, 2, Some(10_000.0), Objective::MinMax);
        let a = solve_sorties(&p, 30.0, &options()).unwrap();
        let b = solve_sorties(&p, 30.0, &options()).unwrap();
        assert_eq!(a.sorties, b.sorties);
    }
}
