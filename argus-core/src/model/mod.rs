//! The 2D model of paper §3.1: targets, obstacles, the camera, the scenario, and how targets
//! move (§8.4).
//!
//! These are plain data, already validated, in SI units and radians. They carry no algorithms:
//! coverage lives in [`crate::coverage`], planning in [`crate::planner`], and reading and
//! checking files in [`crate::file`].

mod camera;
mod obstacle;
mod scenario;
mod target;
mod track;

pub use camera::{Camera, ParseToleranceError, PoseTolerance};
pub use obstacle::Obstacle;
pub(crate) use scenario::bounds;
pub use scenario::{Altitudes, Fleet, Scenario};
pub use target::Target;
pub use track::{Key, RandomWalk, Track, WALK_CLEARANCE_M, WALK_TRIES};
