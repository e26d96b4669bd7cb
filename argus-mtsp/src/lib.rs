//! # argus-mtsp
//!
//! Fixed-fleet routing (paper §8.2): once the planner has chosen the camera configurations,
//! route `k` drones from a depot so that together they visit every configuration and take the
//! shots — a multiple travelling salesmen problem. This crate knows stops and costs, not
//! coverage geometry.
//!
//! * [`Problem`]: stops (dwell time, heading), the [`Fleet`], an [`Objective`] (`min-max`
//!   makespan, `min-sum` length, `energy` with the paper's Table 2 figures), [`StopBounds`],
//!   and a [`Cost`] (3D [`Euclidean`] by default; a trait, so obstacle-aware path lengths can
//!   be plugged in).
//! * [`solve`]: farthest-first best insertion, then local search (2-opt, Or-opt, relocate,
//!   swap, 2-opt*) over neighbour lists inside ruin-and-recreate large neighbourhood search;
//!   deterministic for a seed.
//! * [`solve_sorties`]: the same when one battery per drone is not enough — sorties from
//!   the depot and back, each within the battery, with a battery swap between a drone's.
//! * [`solve_exact`]: dynamic programming for at most 12 stops, to check the heuristic.
//! * [`Tsplib`]: TSPLIB `.tsp` instances for benchmarks.
//! * [`assign`]: the assignment problem (Hungarian algorithm), for handing configurations
//!   over to drones when the plan changes.
//!
//! ```
//! use argus_mtsp::{solve, Distance, Objective, Problem, SolveOptions, Stop, Fleet, Tsplib};
//! let t = Tsplib::parse(include_str!("../tests/data/eil51.tsp")).unwrap();
//! let problem = Problem {
//!     stops: vec![Stop::default(); t.coords.len() - 1],
//!     fleet: Fleet::new(3),
//!     objective: Objective::MinMax,
//!     bounds: Default::default(),
//!     energy: Default::default(),
//!     cost: Box::new(t.matrix(0, Distance::Real)),
//! };
//! let options = SolveOptions { iterations: 200, ..Default::default() };
//! let s = solve(&problem, &options).unwrap();
//! assert_eq!(s.routes.iter().map(Vec::len).sum::<usize>(), 50);
//! assert!(s.value < 200.0); // the best known is about 159.6
//! ```

mod assign;
mod cost;
mod exact;
mod instance;
mod problem;
mod route;
mod search;
mod solution;
mod solve;
mod sorties;
mod tsplib;

pub use assign::{assign, AssignError, COST_RESOLUTION};
pub use cost::{Cost, Euclidean, Matrix};
pub use exact::{solve_exact, MAX_EXACT_STOPS};
pub use instance::Score;
pub use problem::{EnergyModel, Fleet, Objective, Problem, Stop, StopBounds, UnknownObjective};
pub use solution::{RouteReport, Solution, SolveError};
pub use solve::{solve, SolveOptions};
pub use sorties::{solve_sorties, Sortie, Sorties};
pub use tsplib::{Distance, EdgeWeight, Tsplib, TsplibError};
