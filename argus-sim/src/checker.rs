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

    /// The targets a camera at `position` with pan `yaw` and tilt `tilt` fully covers: those
    /// for which [`Checker::covers`] holds, found with less work. Only the targets within range
    /// are put to the predicate; in 2D the walls near the camera are gathered once for all of
    /// them, in 3D a target whose feature's centre lies outside the cone about the optical
    /// axis that holds the frustum (whose half-angle is the frustum's half-diagonal) is left
    /// out first: a feature whose corners are all in the frustum has its centre in it too.
    pub fn covered(&self, position: DVec3, yaw: f64, tilt: f64) -> Vec<usize> {
        let s = self.scenario();
        let reach = s.camera.r_max;
        let near = |t: usize| {
            point_segment_distance(position.truncate(), &s.targets[t].segment()) <= reach
        };
        match self {
            Checker::Flat(c) => {
                let p = position.truncate();
                if c.inside_obstacle(p).is_some() {
                    return Vec::new();
                }
                let view = c.view(p);
                (0..s.targets.len())
                    .filter(|&t| {
                        near(t)
                            && c.visible(&view, t)
                                .is_some_and(|span| c.in_view(span, yaw).is_ok())
                    })
                    .collect()
            }
            Checker::Solid(c) => {
                let pose = Pose3 {
                    position,
                    pan: yaw,
                    tilt,
                };
                let cone = frustum_cone_cos(&s.camera);
                let forward = pose.frame().0;
                let features = &c.scene().features;
                (0..s.targets.len())
                    .filter(|&t| {
                        let in_cone = || {
                            let corners = features[t].corners();
                            let centre = corners.iter().sum::<DVec3>() / corners.len() as f64;
                            let d = centre - position;
                            d.dot(forward) >= cone * d.length()
                        };
                        near(t) && in_cone() && c.check(&pose, t).is_ok()
                    })
                    .collect()
            }
        }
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

/// The cosine of the half-angle of the cone about the optical axis that holds `camera`'s
/// frustum, widened by [`FRUSTUM_CONE_SLACK`] (−1, no cone, for a frustum as wide as a
/// half-space).
fn frustum_cone_cos(camera: &argus_core::Camera) -> f64 {
    let (h, v) = (camera.aov * 0.5, camera.vertical_aov * 0.5);
    if h >= std::f64::consts::FRAC_PI_2 || v >= std::f64::consts::FRAC_PI_2 {
        return -1.0;
    }
    let half = h.tan().hypot(v.tan()).atan() + FRUSTUM_CONE_SLACK;
    half.min(std::f64::consts::PI).cos()
}

/// How much wider than the frustum's half-diagonal the cone [`Checker::covered`] first tests
/// is, radians: far more than the predicate's angular slack (`argus_core::Tolerance::angle`,
/// 10⁻⁹), so that rounding never leaves out a target the predicate covers.
pub const FRUSTUM_CONE_SLACK: f64 = 1e-6;

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// `covered` finds just what `covers` holds for, on a walking plaza in 3D (at 0 s and
    /// 60 s on) and on flat scenarios with walls and without, from random poses.
    #[test]
    fn covered_is_covers_for_every_target() {
        let walk = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
        let read = |f: &str| argus_core::file::read_scenario(f.as_ref()).unwrap();
        let walls = read("../datasets/courtyard.json");
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut seen = 0;
        for s in [
            walk.clone(),
            walk.at(60.0),
            walls,
            read("../datasets/paper-large.json"),
        ] {
            let checker = Checker::new(&s);
            let (lo, hi) = s.targets.iter().fold(
                (glam::DVec2::splat(f64::MAX), glam::DVec2::splat(f64::MIN)),
                |(lo, hi), t| (lo.min(t.a).min(t.b), hi.max(t.a).max(t.b)),
            );
            for _ in 0..1500 {
                let p = DVec3::new(
                    rng.random_range(lo.x - 5.0..hi.x + 5.0),
                    rng.random_range(lo.y - 5.0..hi.y + 5.0),
                    rng.random_range(2.0..14.0),
                );
                let (yaw, tilt) = (rng.random_range(-3.2..3.2), rng.random_range(-1.4f64..0.3));
                let each: Vec<usize> = (0..s.targets.len())
                    .filter(|&t| checker.covers(p, yaw, tilt, t))
                    .collect();
                assert_eq!(
                    checker.covered(p, yaw, tilt),
                    each,
                    "{} at {p} {yaw} {tilt}",
                    s.name
                );
                seen += each.len();
            }
        }
        assert!(seen > 500, "the poses cover {seen} targets in all");
    }
}
