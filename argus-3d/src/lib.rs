//! Argus in three dimensions (paper §8.1): targets are vertical rectangles, obstacles are walls
//! and solid prisms with heights, and drones fly at chosen altitudes with a pan-tilt gimbal.
//!
//! - [`any`]: any scenario, the right planner ([`plan_any`]) and predicate ([`verify_any`]);
//! - [`scene`]: the 3D shapes of a scenario (target rectangles, walls);
//! - [`coverage`]: the exact 3D full-coverage predicate ([`Coverage3::check`]), built on
//!   parry3d's GJK, the single source of truth in 3D;
//! - [`slice`](mod@slice): one altitude's 2D problem: horizontal ranges and shadow-prism cuts;
//! - [`sweep`]: the pan-tilt sweep at one location;
//! - [`planner`]: the slice planner, [`plan`];
//! - [`generate`]: random 3D plazas;
//! - [`verify`](mod@verify): [`verify()`] for 3D plans.
//!
//! A scenario is 3D when any target or obstacle has a height ([`argus_core::Scenario::is_3d`]);
//! it is read, validated and written with `argus_core::file` like any other.
//!
//! Plan the shipped plaza over its flying altitudes and check the plan with the 3D predicate:
//!
//! ```
//! let plaza = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
//! let plan = argus_3d::plan(&plaza, &argus_3d::Options::default()).unwrap();
//! assert_eq!(plan.cameras.len(), 11);
//! assert_eq!(plan.stats.lower_bound, Some(11)); // the fewest over these configurations
//! let verification = argus_3d::verify(&plaza, &plan);
//! assert!(verification.passed());
//! ```

pub mod any;
pub mod coverage;
pub mod generate;
pub mod planner;
pub mod scene;
pub mod slice;
pub mod sweep;
pub mod verify;

pub use any::{plan_any, slice_options, verify_any, Planned, Planner};
pub use coverage::{Coverage3, Pose3};
pub use planner::{plan, plan_with_set_system, Margin, Options, METHOD, METHOD_EXACT};
pub use sweep::Configuration3;
pub use verify::verify;
