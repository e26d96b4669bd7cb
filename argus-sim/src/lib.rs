//! Argus in flight: a rapier3d quadrotor fleet that flies a plan's routes, from take-off to
//! landing, and checks every shot with the coverage predicate from the pose it actually had.
//!
//! - [`vehicle`]: the quadrotor's parameters (AR.Drone-2.0-like defaults), rotor mixing, motor
//!   lag, and a momentum-theory power model calibrated to the paper's 61.125 W hover;
//! - [`controller`]: a geometric SE(3) tracking controller (Lee et al.) with speed and tilt
//!   saturation;
//! - [`mission`]: each drone's tasks: climb-over paths, captures, landing;
//! - [`setpoint`]: braking into corners and goals, separation between flying drones;
//! - [`simulate()`]: the physics loop at 240 Hz, collisions, captures, energy, what the
//!   fleet covers over time;
//! - [`surveil()`] and [`surveil`](mod@surveil): moving targets — replanning, Hungarian
//!   handover, local tracking.
//!
//! The crate knows nothing of rerun: `argus simulate` records what [`SimReport`] holds.

pub mod controller;
pub mod environment;
mod fleet;
pub mod mission;
pub mod setpoint;
pub mod simulate;
pub mod surveil;
pub mod vehicle;

pub use controller::Gains;
pub use environment::Environment;
pub use simulate::{
    simulate, simulate_with_progress, surveil, Capture, CoverageSample, Event, Progress, Replan,
    Sample, SimOptions, SimReport,
};
pub use surveil::Surveillance;
pub use vehicle::Vehicle;
