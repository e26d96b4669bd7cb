//! # argus-core
//!
//! The 2D half of Argus (Abdelkader et al., *Argus*): targets are oriented line segments,
//! obstacles are polylines, and a camera with angle of view θ and range `[r_min, r_max]` sees a
//! target only from its front. This crate decides where the fewest cameras must stand, and
//! where they must look, to cover every target fully.
//!
//! * [`model`] — the data: [`Target`], [`Obstacle`], [`Camera`], [`Scenario`].
//! * [`coverage`] — the full-coverage predicate, the single source of truth ([`Coverage`]).
//! * [`bcpf`] — the Basic Camera Placement Field of a target (arcs kept as arcs).
//! * [`candidates`] — spatial discretisers: BCPF sampling, the comprehensive discretisation
//!   (the O(log n) approximation), the grid baseline.
//! * [`sweep`] — the angular sweep: maximal target subsets per location.
//! * [`cpf`] — the exact Camera Placement Field (occlusion areas cut out, arcs kept as arcs).
//! * [`set_cover`] — greedy selection with the deviation tie-break, and the exact optimum.
//! * [`point`] — the point-model baseline ("blips on the radar").
//! * [`perturb`] — how a plan fares under random positioning error (Monte Carlo).
//! * [`planner`] — [`plan`], tying it together; [`verify()`] checks a plan.
//! * [`file`](mod@file) — scenario and plan files; [`generate`] — random scenarios (paper §7.2).
//!
//! ```
//! use argus_core::{file, plan, verify, PlanOptions};
//! let json = r#"{"format": "argus-scenario/1", "name": "pair",
//!   "camera": {"aov_deg": 75, "r_max": 2},
//!   "targets": [{"id": "t1", "a": [0, 0], "b": [0.4, 0]},
//!               {"id": "t2", "a": [1.4, 0], "b": [1.0, 0], "facing": [0, 1]}]}"#;
//! let scenario = file::parse_scenario(json, "pair.json", "pair").unwrap();
//! let p = plan(&scenario, &PlanOptions::default()).unwrap();
//! assert_eq!(p.cameras.len(), 1); // t2 runs right to left, but faces +y like t1
//! assert!(verify(&scenario, &p).passed());
//! ```

pub mod bcpf;
pub mod candidates;
pub mod coverage;
pub mod cpf;
pub mod file;
pub mod generate;
pub mod geo;
pub mod geometry;
pub mod model;
pub mod names;
mod order;
pub mod perturb;
pub mod planner;
pub mod point;
pub mod set_cover;
pub mod spatial;
pub mod study;
pub mod sweep;
pub mod tolerance;
pub mod verify;

pub use coverage::{CameraPose, Coverage, Failure, Occluder};
pub use file::Plan;
pub use model::{Camera, Obstacle, Scenario, Target};
pub use planner::{
    plan, plan_traced, plan_with, GreedyStep, Method, PlanError, PlanOptions, Trace,
};
pub use tolerance::Tolerance;
pub use verify::{verify, verify_with, Verification};
