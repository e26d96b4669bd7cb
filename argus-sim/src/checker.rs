//! The coverage predicate of the scenario's kind (2D or 3D), put to every shot from the pose
//! the drone actually had.

use argus_3d::{Coverage3, Pose3};
use argus_core::geometry::point_segment_distance;
use argus_core::{CameraPose, Coverage, Scenario};
use glam::DVec3;

/// The coverage predicate of the scenario's kind.
pub(crate) enum Checker<'s> {
    Flat(Coverage<'s>),
    Solid(Coverage3<'s>),
}

impl Checker<'_> {
    pub(crate) fn new(s: &Scenario) -> Checker<'_> {
        if s.is_3d() {
            Checker::Solid(Coverage3::new(s))
        } else {
            Checker::Flat(Coverage::new(s))
        }
    }

    fn scenario(&self) -> &Scenario {
        match self {
            Checker::Flat(c) => c.scenario(),
            Checker::Solid(c) => c.scenario(),
        }
    }

    /// The targets a camera at `position` with pan `yaw` and tilt `tilt` fully covers; only
    /// those within range of it are put to the predicate.
    pub(crate) fn covered(&self, position: DVec3, yaw: f64, tilt: f64) -> Vec<usize> {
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

    fn covers(&self, position: DVec3, yaw: f64, tilt: f64, t: usize) -> bool {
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
