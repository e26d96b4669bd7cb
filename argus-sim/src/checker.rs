//! The coverage predicate of the scenario's kind (2D or 3D), put to every shot from the pose
//! the drone actually had.

use argus_3d::{Coverage3, Pose3};
use argus_core::geometry::point_segment_distance;
use argus_core::{CameraPose, Coverage, Scenario};
use glam::DVec3;

/// The coverage predicate of the scenario's kind: the 2D one ([`Coverage`]) for a flat
/// scenario, the 3D one ([`Coverage3`]) for one with heights.
///
/// ```
/// use argus_sim::checker::Checker;
/// use glam::DVec3;
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 60, "r_max": 10},
///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
///     "s.json", "s").unwrap();
/// let checker = Checker::new(&s);
/// // 4 m in front of the target, looking back at it; and looking away.
/// let at = DVec3::new(4.0, 0.0, 0.0);
/// assert!(checker.covers(at, std::f64::consts::PI, 0.0, 0));
/// assert_eq!(checker.covered(at, 0.0, 0.0), Vec::<usize>::new());
/// ```
pub enum Checker<'s> {
    /// A flat scenario's.
    Flat(Coverage<'s>),
    /// A scenario with heights'.
    Solid(Coverage3<'s>),
}

impl Checker<'_> {
    /// The predicate of `s`'s kind.
    pub fn new(s: &Scenario) -> Checker<'_> {
        if s.is_3d() {
            Checker::Solid(Coverage3::new(s))
        } else {
            Checker::Flat(Coverage::new(s))
        }
    }

    /// The scenario it checks against.
    pub fn scenario(&self) -> &Scenario {
        match self {
            Checker::Flat(c) => c.scenario(),
            Checker::Solid(c) => c.scenario(),
        }
    }

    /// The targets a camera at `position` with pan `yaw` and tilt `tilt` fully covers; only
    /// those within range of it are put to the predicate.
    pub fn covered(&self, position: DVec3, yaw: f64, tilt: f64) -> Vec<usize> {
        let s = self.scenario();
        let reach = s.camera.r_max;
        (0..s.targets.len())
            .filter(|&t| {
                let target = &s.targets[t];
                point_segment_distance(position.truncate(), &target.segment()) <= reach
                    && self.covers(position, yaw, tilt, t)
            })
            .collect()
    }

    /// Whether a camera at `position` with pan `yaw` and tilt `tilt` (radians) fully covers
    /// target `t`.
    pub fn covers(&self, position: DVec3, yaw: f64, tilt: f64, t: usize) -> bool {
        match self {
            Checker::Flat(c) => c
                .check(
                    &CameraPose {
                        position: position.truncate(),
                        heading: yaw,
                    },
                    t,
                )
                .is_ok(),
            Checker::Solid(c) => c
                .check(
                    &Pose3 {
                        position,
                        pan: yaw,
                        tilt,
                    },
                    t,
                )
                .is_ok(),
        }
    }
}
