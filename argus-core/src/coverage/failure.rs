//! Why a camera does not fully cover a target: the first condition of the predicate that
//! fails, and how to say it.

use super::Occluder;
use crate::model::Scenario;
use std::fmt;

/// The first condition of full coverage that fails, in the order the predicate checks them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Failure {
    /// The camera is inside a closed obstacle.
    InsideObstacle {
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// Some point of the feature is farther than `r_max`.
    TooFar {
        /// The largest distance to the feature, metres.
        distance: f64,
    },
    /// Some point of the feature is nearer than `r_min`.
    TooClose {
        /// The smallest distance to the feature, metres.
        distance: f64,
    },
    /// The camera is on the target's line or behind it, or sees it at more than φ.
    Facing {
        /// Angle between the pose and the line of sight from the midpoint, radians.
        angle: f64,
    },
    /// The feature spans more than θ as seen from the camera.
    TooWide {
        /// Angle the feature subtends, radians.
        span: f64,
    },
    /// The feature is not entirely inside the camera's sector.
    OutsideView {
        /// How far (radians) the feature sticks out of the sector.
        excess: f64,
    },
    /// 3D: the camera is higher (or lower) than the largest elevation allowed, seen from the
    /// target's centre.
    Elevation {
        /// Elevation of the camera seen from the centre, radians (negative below).
        angle: f64,
    },
    /// 3D: the tilt is outside the gimbal's limits.
    Tilt {
        /// The pose's tilt, radians.
        tilt: f64,
    },
    /// With a pose tolerance: an occluder is within the horizontal tolerance δ of the camera,
    /// so some pose of the tolerance disk is on it.
    Clearance {
        /// The nearest occluder.
        by: Occluder,
        /// Its distance from the camera, metres.
        distance: f64,
    },
    /// A sightline is blocked.
    Occluded {
        /// The first occluder found (lowest index, targets before obstacles).
        by: Occluder,
    },
}

impl Failure {
    /// A one-line explanation naming ids from `scenario`.
    pub fn describe(&self, scenario: &Scenario) -> String {
        DescribedFailure(self, scenario).to_string()
    }

    /// Short name of the condition: `inside obstacle`, `range`, `facing`, `angle of view`,
    /// `elevation`, `gimbal`, `occluded`, `clearance`.
    pub fn condition(&self) -> &'static str {
        match self {
            Failure::InsideObstacle { .. } => "inside obstacle",
            Failure::TooFar { .. } | Failure::TooClose { .. } => "range",
            Failure::Facing { .. } => "facing",
            Failure::TooWide { .. } | Failure::OutsideView { .. } => "angle of view",
            Failure::Elevation { .. } => "elevation",
            Failure::Tilt { .. } => "gimbal",
            Failure::Occluded { .. } => "occluded",
            Failure::Clearance { .. } => "clearance",
        }
    }
}

struct DescribedFailure<'a>(&'a Failure, &'a Scenario);

impl fmt::Display for DescribedFailure<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = self.1;
        let cam = &s.camera;
        let name = |by: Occluder| match by {
            Occluder::Target(i) => format!("target {}", s.targets[i].id),
            Occluder::Obstacle(i) => format!("obstacle {}", s.obstacles[i].id),
        };
        // Something in the way says it all; a limit, with a tolerance, had to hold from every
        // pose of it, which the sentence then says.
        match *self.0 {
            Failure::InsideObstacle { obstacle } => {
                return write!(f, "inside obstacle {}", s.obstacles[obstacle].id)
            }
            Failure::Clearance { by, distance } => {
                return write!(
                    f,
                    "clearance: {} is {distance:.3} m away, within the position tolerance ({} m)",
                    name(by),
                    cam.tolerance.horizontal
                )
            }
            Failure::Occluded { by } => return write!(f, "occluded by {}", name(by)),
            Failure::TooFar { distance } => {
                write!(f, "range: {distance:.3} m away, r_max = {} m", cam.r_max)
            }
            Failure::TooClose { distance } => {
                write!(f, "range: {distance:.3} m away, r_min = {} m", cam.r_min)
            }
            Failure::Facing { angle } => write!(
                f,
                "facing: seen at {:.1}° from its pose, φ = {}°",
                angle.to_degrees(),
                cam.max_view_angle.to_degrees()
            ),
            Failure::TooWide { span } => write!(
                f,
                "angle of view: spans {:.1}°, θ = {}°",
                span.to_degrees(),
                cam.aov.to_degrees()
            ),
            Failure::OutsideView { excess } => write!(
                f,
                "angle of view: {:.2}° outside the camera's view",
                excess.to_degrees()
            ),
            Failure::Elevation { angle } => write!(
                f,
                "elevation: seen {:.1}° {} its centre, at most {}°",
                angle.abs().to_degrees(),
                if angle >= 0.0 { "above" } else { "below" },
                cam.max_elevation.to_degrees()
            ),
            Failure::Tilt { tilt } => write!(
                f,
                "gimbal: tilt {:.1}° outside [{}°, {}°]",
                tilt.to_degrees(),
                cam.tilt_min.to_degrees(),
                cam.tilt_max.to_degrees()
            ),
        }?;
        let tol = &cam.tolerance;
        if !tol.is_zero() {
            write!(f, " (from every pose within {tol})")?;
        }
        Ok(())
    }
}
