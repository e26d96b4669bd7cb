//! Argus in flight: a rapier3d quadrotor fleet that flies a plan's routes, from take-off to
//! landing, and checks every shot with the coverage predicate from the pose it actually had.
//!
//! - [`vehicle`]: the quadrotor's parameters (AR.Drone-2.0-like defaults), rotor mixing, motor
//!   lag, and a momentum-theory power model calibrated to the paper's 61.125 W hover;
//! - [`controller`]: a geometric SE(3) tracking controller (Lee et al.) with speed and tilt
//!   saturation; in wind it cancels what a [`disturbance`] observer estimates of the wind's
//!   force;
//! - [`mission`]: each drone's tasks: transits, captures, landing, battery swaps between
//!   sorties;
//! - [`export`]: the same missions for PX4 and ArduPilot (QGroundControl `.plan`, QGC WPL);
//! - [`path`]: the climb-over paths through the scene and their lengths;
//! - [`route()`]: a fixed fleet's routes over a plan's cameras (`argus-mtsp`, legs priced as
//!   the drones fly them), in battery-sized sorties when one battery is not enough;
//! - [`pace`]: how a setpoint moves on, braking into corners and goals and waiting for a
//!   drone that lags it; [`setpoint`]: separation between flying drones;
//! - [`simulate()`]: the physics loop at 240 Hz in a rapier3d world, collisions, captures,
//!   energy, what the fleet covers over time ([`SimReport`], its [`Event`]s by [`EventKind`]);
//! - [`surveil()`] and [`surveil`](mod@surveil): moving targets — replanning on the scene
//!   [`predict`]ed from what the fleet has seen, pairing drones with configurations for the
//!   coverage they deliver over a horizon, handover, and tracking between replans
//!   ([`watch`], [`refine`]: a local search for the pose that keeps the targets in view);
//!   [`bound`]: the teleporting fleet a watch is set against.
//!
//! The crate knows nothing of rerun: `argus simulate` records what [`SimReport`] holds.
//!
//! Plan, route a fixed fleet and fly it:
//!
//! ```
//! use argus_core::model::Fleet;
//! use argus_core::{plan, Camera, PlanOptions, Scenario, Target};
//! use argus_sim::{route, simulate, Environment, SimOptions};
//! use glam::DVec2;
//! # let scenario = Scenario {
//! #     name: "one".into(),
//! #     camera: Camera::new_deg(60.0, 10.0),
//! #     targets: vec![Target::facing_left("t1", DVec2::new(6.0, 4.0), DVec2::new(7.0, 4.0))],
//! #     obstacles: vec![],
//! #     fleet: None,
//! #     altitudes: Default::default(),
//! #     tracks: Vec::new(),
//! #     origin: None,
//! # };
//! let fleet = Fleet { altitude: 2.0, dwell_s: 1.0, ..Fleet::with_drones(1) };
//! let mut plan = plan(&scenario, &PlanOptions::default()).unwrap();
//! plan.routes = route(&scenario, &plan, &fleet, 1).unwrap().routes;
//! let options = SimOptions::for_fleet(&fleet, Environment::of(&fleet));
//! let report = simulate(&scenario, &plan, &options).unwrap();
//! assert!(report.completed && report.safe());
//! assert_eq!(report.captures.len(), 1); // the shot, checked from the pose the drone had
//! ```

pub mod airspace;
pub mod approach;
pub mod bound;
pub mod checker;
pub mod controller;
pub mod detour;
pub mod disturbance;
mod drone;
pub mod environment;
mod error;
pub mod export;
mod fleet;
pub mod mission;
mod options;
pub mod pace;
pub mod path;
pub mod predict;
pub mod refine;
mod report;
pub mod route;
pub mod setpoint;
pub mod simulate;
pub mod surveil;
pub mod vehicle;
pub mod watch;
mod world;

pub use controller::Gains;
pub use environment::Environment;
pub use error::MissionError;
pub use options::SimOptions;
pub use report::{
    Capture, CoverageSample, Event, EventKind, Progress, Replan, Sample, SimReport, SortieFlown,
};
pub use route::{route, route_in, RouteError, Routing};
pub use simulate::{simulate, simulate_with_progress, surveil};
pub use surveil::Surveillance;
pub use vehicle::Vehicle;

/// The README's "Library use" examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeExamples;
