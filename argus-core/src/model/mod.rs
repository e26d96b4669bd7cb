//! The 2D model of paper §3.1: targets, obstacles, the camera, the scenario.
//!
//! These are plain data, already validated, in SI units and radians. They carry no algorithms:
//! coverage lives in [`crate::coverage`], planning in [`crate::planner`], and reading and
//! checking files in [`crate::file`].

mod camera;
mod obstacle;
mod scenario;
mod target;

pub use camera::Camera;
pub use obstacle::Obstacle;
pub use scenario::{Altitudes, Fleet, Scenario};
pub use target::Target;
