//! The 3D full-coverage predicate: the single source of truth in 3D, used by `argus verify`,
//! the slice planner and the tests.
//!
//! A camera at `P` with pan `α` and tilt `β` (a pinhole of angles `θ_h × θ_v`) fully covers
//! target `T`, more precisely its feature rectangle `R` (the feature width over the target's
//! whole height), iff
//!
//! 1. **solid**: `P` is not inside a closed obstacle below its roof;
//! 2. **gimbal**: `tilt_min ≤ β ≤ tilt_max`;
//! 3. **range**: `r_min ≤ |P − q| ≤ r_max` for every `q` in `R` (3D distances);
//! 4. **facing**: `P` is strictly on the side of `T`'s footprint its pose points to, and the
//!    horizontal angle between the pose and `P − M` is at most φ;
//! 5. **elevation**: seen from `R`'s centre, `P` is at most `max_elevation` above (or below)
//!    the horizontal;
//! 6. **frame**: all four corners of `R` are inside the frustum (so all of `R` is, both being
//!    convex);
//! 7. **occlusion**: the pyramid `conv(P, R)` meets no other target's whole rectangle and no
//!    obstacle wall. This is decided with parry3d's GJK intersection test between the pyramid
//!    (a support map) and the two triangles of each wall, not by sampling.
//!
//! # With a pose tolerance
//!
//! When the camera has a [`PoseTolerance`] (δ horizontally, δ_v vertically, γ of pan, τ of
//! tilt), the predicate decides cover from *every* pose of the set: positions in the vertical
//! cylinder of radius δ and half-height δ_v around `P`, pans within γ, tilts within τ. The test
//! is sound (never accepts a pose some member of the set fails):
//!
//! 1. **clearance**: no wall comes within δ horizontally of `P` over the cylinder's height, and
//!    its lowest point is not inside a closed obstacle (so none of it is);
//! 2. **gimbal**: the tilt at least τ inside both limits;
//! 3. **range**: for each corner, `√((d_h + δ)² + (|d_z| + δ_v)²) ≤ r_max` (the cylinder's
//!    farthest point from it, exactly), and the nearest point of the feature at least
//!    `r_min + √(δ² + δ_v²)` away;
//! 4. **facing**: the disk in front of the footprint and inside the φ-cone, as in 2D;
//! 5. **elevation**: `atan2(|d_z| + δ_v, d_h − δ)` from the feature's centre, the largest over
//!    the cylinder;
//! 6. **frame**: a corner at distance `r` is seen from any point of the cylinder within
//!    `asin(√(δ² + δ_v²) / r)` of its direction from `P`, and any pan and tilt of the set turns
//!    the camera frame by at most `γ + τ`; so each corner's direction must be at least that
//!    angle inside each of the frustum's four side planes (its angular distance to a plane
//!    through the centre is `asin(u · n)`);
//! 7. **occlusion**: the union of the pyramids from the cylinder is the convex hull of the
//!    cylinder and the feature, decided against every wall by GJK with that hull as the support
//!    map.
//!
//! Tolerances: ranges and angles as in 2D ([`argus_core::tolerance`]); the pyramid's base is
//! moved [`CONTACT_REL`] × scene scale towards `P`, so a wall that touches `R` itself — a
//! neighbour sharing an edge, the facade a poster hangs on — does not count as blocking, as in
//! 2D, where only points of `T`'s own segment are excused. The solid of a closed obstacle is
//! represented by its walls: a sightline between two points outside the solid that enters it
//! must cross a wall (a line crosses the roof's plane at most once), so its roof never decides.
//!
//! ```
//! use argus_3d::{Coverage3, Pose3};
//! use argus_core::{Camera, Scenario, Target};
//! use glam::{DVec2, DVec3};
//! let s = Scenario {
//!     targets: vec![Target::facing_left("p1", DVec2::ZERO, DVec2::X * 0.5).standing(0.0, 1.8)],
//!     ..Scenario::new("one", Camera::new_deg(90.0, 25.0))
//! };
//! let coverage = Coverage3::new(&s);
//! // 8 m in front, 4 m up, looking back and down at the person's centre.
//! let p = DVec3::new(0.25, 8.0, 4.0);
//! let pose = Pose3::looking_at(p, DVec3::new(0.25, 0.0, 0.9));
//! assert!(coverage.check(&pose, 0).is_ok());
//! // Tilted 30° up instead, the person is below the frame.
//! assert!(coverage.check(&Pose3 { tilt: 30f64.to_radians(), ..pose }, 0).is_err());
//! ```

use crate::scene::{Rect, Scene};
use argus_core::coverage::{cone_normals, disk_faces};
use argus_core::geometry::{angle_between, orient, Side};
use argus_core::model::PoseTolerance;
use argus_core::spatial::SegmentGrid;
use argus_core::{Failure, Occluder, Scenario, Tolerance};
use glam::{DVec2, DVec3};
use parry3d_f64::math::Pose;
use parry3d_f64::query::details::intersection_test_support_map_support_map;
use parry3d_f64::shape::{SupportMap, Triangle};

/// How far the pyramid's base is moved towards the camera, relative to the scene scale.
pub const CONTACT_REL: f64 = 1e-7;

/// Where a camera is and where it looks, in 3D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose3 {
    /// Position, metres (ENU).
    pub position: DVec3,
    /// Pan α: heading of the optical axis, radians counter-clockwise from +x.
    pub pan: f64,
    /// Tilt β: elevation of the optical axis, radians; negative looks down.
    pub tilt: f64,
}

impl Pose3 {
    /// A pose from angles in degrees, converted exactly as `argus verify` converts a plan's
    /// `heading_deg` and `tilt_deg`.
    pub fn from_degrees(position: DVec3, pan_deg: f64, tilt_deg: f64) -> Self {
        Pose3 {
            position,
            pan: pan_deg.to_radians(),
            tilt: tilt_deg.to_radians(),
        }
    }

    /// The pose at `position` whose optical axis points at `target`.
    pub fn looking_at(position: DVec3, target: DVec3) -> Self {
        let d = target - position;
        Pose3 {
            position,
            pan: d.y.atan2(d.x),
            tilt: d.z.atan2(d.truncate().length()),
        }
    }

    /// Unit vectors `(forward, right, up)` of the camera frame.
    pub fn frame(&self) -> (DVec3, DVec3, DVec3) {
        let (sa, ca) = self.pan.sin_cos();
        let (sb, cb) = self.tilt.sin_cos();
        let forward = DVec3::new(cb * ca, cb * sa, sb);
        let right = DVec3::new(sa, -ca, 0.0);
        let up = DVec3::new(-sb * ca, -sb * sa, cb);
        (forward, right, up)
    }
}

/// The 3D predicate over one scenario, with its shapes and a grid over the walls.
#[derive(Debug, Clone)]
pub struct Coverage3<'s> {
    scene: Scene<'s>,
    grid: SegmentGrid,
    tol: Tolerance,
    contact: f64,
    /// The camera's pose tolerance (zero: poses exactly as given).
    pose_tolerance: PoseTolerance,
}

impl<'s> Coverage3<'s> {
    /// Prepare the predicate for `scenario`.
    pub fn new(scenario: &'s Scenario) -> Self {
        let scene = Scene::new(scenario);
        let segments: Vec<_> = scene.walls.iter().map(|w| w.rect.footprint()).collect();
        let grid = SegmentGrid::new(&segments, (scenario.camera.r_max * 0.5).max(1e-6));
        let tol = scenario.tolerance();
        let contact = CONTACT_REL * (tol.length / argus_core::tolerance::LENGTH_REL);
        Coverage3 {
            scene,
            grid,
            tol,
            contact,
            pose_tolerance: scenario.camera.tolerance,
        }
    }

    /// The pose tolerance every check allows for (the scenario camera's).
    pub fn pose_tolerance(&self) -> PoseTolerance {
        self.pose_tolerance
    }

    /// How far a point of the tolerance cylinder can be from its centre: `√(δ² + δ_v²)`.
    pub fn reach(&self) -> f64 {
        self.pose_tolerance
            .horizontal
            .hypot(self.pose_tolerance.vertical)
    }

    /// With a pose tolerance: the nearest wall within δ horizontally of `p` over the
    /// cylinder's height, and its horizontal distance.
    fn crowded(&self, p: DVec3) -> Option<(Occluder, f64)> {
        let PoseTolerance {
            horizontal: delta,
            vertical,
            ..
        } = self.pose_tolerance;
        if delta == 0.0 && vertical == 0.0 {
            return None;
        }
        let rho = delta + 4.0 * self.tol.length;
        let mut near = Vec::new();
        self.grid.near(p.truncate(), rho, &mut near);
        near.into_iter()
            .filter_map(|w| {
                let wall = &self.scene.walls[w as usize];
                let r = &wall.rect;
                let beside = r.z0 <= p.z + vertical && r.z1 >= p.z - vertical;
                let d = argus_core::geometry::point_segment_distance(p.truncate(), &r.footprint());
                (beside && d <= rho).then_some((wall.by, d))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// The shapes.
    pub fn scene(&self) -> &Scene<'s> {
        &self.scene
    }

    /// The scenario.
    pub fn scenario(&self) -> &'s Scenario {
        self.scene.scenario
    }

    /// The tolerances in force.
    pub fn tolerance(&self) -> Tolerance {
        self.tol
    }

    /// Whether the camera at `pose` fully covers target `t`; the first failing condition
    /// otherwise, in the order of the module documentation.
    pub fn check(&self, pose: &Pose3, t: usize) -> Result<(), Failure> {
        let lowest = pose.position - DVec3::Z * self.pose_tolerance.vertical;
        if let Some(obstacle) = self.scene.inside_obstacle(lowest) {
            return Err(Failure::InsideObstacle { obstacle });
        }
        if let Some((by, distance)) = self.crowded(pose.position) {
            return Err(Failure::Clearance { by, distance });
        }
        self.gimbal(pose.tilt)?;
        self.placement(pose.position, t)?;
        self.in_frame(pose, t)?;
        match self.occluder(pose.position, t) {
            Some(by) => Err(Failure::Occluded { by }),
            None => Ok(()),
        }
    }

    /// Indices of all targets the camera at `pose` fully covers, ascending.
    pub fn covered_targets(&self, pose: &Pose3) -> Vec<usize> {
        (0..self.scene.targets.len())
            .filter(|&t| self.check(pose, t).is_ok())
            .collect()
    }

    /// Condition 2: the tilt within the gimbal's limits.
    pub fn gimbal(&self, tilt: f64) -> Result<(), Failure> {
        let cam = &self.scenario().camera;
        let slack = self.tol.angle - self.pose_tolerance.tilt;
        if tilt < cam.tilt_min - slack || tilt > cam.tilt_max + slack {
            return Err(Failure::Tilt { tilt });
        }
        Ok(())
    }

    /// Conditions 3–5, which depend on the position alone: range, facing, elevation.
    pub fn placement(&self, p: DVec3, t: usize) -> Result<(), Failure> {
        let cam = &self.scenario().camera;
        let target = &self.scenario().targets[t];
        let r = &self.scene.features[t];
        let PoseTolerance {
            horizontal: delta,
            vertical,
            ..
        } = self.pose_tolerance;
        // The farthest point of the cylinder from a corner: δ farther horizontally and δ_v
        // vertically.
        let far = r
            .corners()
            .iter()
            .map(|c| {
                let d = *c - p;
                (d.truncate().length() + delta).hypot(d.z.abs() + vertical)
            })
            .fold(0.0, f64::max);
        if far > cam.r_max + self.tol.length {
            return Err(Failure::TooFar { distance: far });
        }
        let near = r.nearest(p).distance(p) - self.reach();
        if near < cam.r_min - self.tol.length {
            return Err(Failure::TooClose { distance: near });
        }
        let flat = p.truncate() - target.midpoint();
        let angle = angle_between(target.pose, flat);
        let facing = if delta > 0.0 {
            // The disk in front of the footprint's line and inside the φ-cone (as in 2D).
            let cone = cone_normals(target.pose, cam.max_view_angle);
            disk_faces(
                p.truncate(),
                target.a,
                target.pose,
                flat,
                cone,
                delta + self.tol.length,
            )
        } else {
            let front = if target.faces_left() {
                Side::Left
            } else {
                Side::Right
            };
            orient(target.a, target.b, p.truncate()) == front
                && angle <= cam.max_view_angle + self.tol.angle
        };
        if !facing {
            return Err(Failure::Facing { angle });
        }
        let c = r.centre();
        let dz = p.z - c.z;
        let elevation = (dz.abs() + vertical).atan2(flat.length() - delta);
        if elevation > cam.max_elevation + self.tol.angle {
            return Err(Failure::Elevation {
                angle: elevation.copysign(dz),
            });
        }
        Ok(())
    }

    /// Condition 6: every corner of the feature inside the frustum.
    pub fn in_frame(&self, pose: &Pose3, t: usize) -> Result<(), Failure> {
        let excess = self.frame_excess(pose, &self.scene.features[t]);
        if excess > self.tol.angle {
            return Err(Failure::OutsideView { excess });
        }
        Ok(())
    }

    /// How far (radians) the rectangle sticks out of the frustum: the largest of
    /// `atan(|y|/x) − θ_h/2` and `atan(|z|/x) − θ_v/2` over its corners in camera coordinates
    /// (`π` for a corner behind the camera); zero or negative when it is inside.
    ///
    /// With a pose tolerance, the excess is over the margin every corner needs: how far inside
    /// each side plane it must be less how far it is (`asin(u · n)` for the plane's inward
    /// normal `n`), the margin `asin(√(δ² + δ_v²) / r) + γ + τ` for a corner at distance `r`.
    pub fn frame_excess(&self, pose: &Pose3, r: &Rect) -> f64 {
        let cam = &self.scenario().camera;
        let (f, rt, up) = pose.frame();
        let tol = self.pose_tolerance;
        let tolerant = !tol.is_zero();
        let (sh, ch) = (cam.aov * 0.5).sin_cos();
        let (sv, cv) = (cam.vertical_aov * 0.5).sin_cos();
        r.corners()
            .iter()
            .map(|c| {
                let d = *c - pose.position;
                let x = d.dot(f);
                if x <= 0.0 {
                    return std::f64::consts::PI;
                }
                if tolerant {
                    let len = d.length();
                    let (x, y, z) = (x / len, d.dot(rt).abs() / len, d.dot(up).abs() / len);
                    let inside = (x * sh - y * ch).min(x * sv - z * cv);
                    let margin = (self.reach() / len).min(1.0).asin()
                        + tol.heading
                        + tol.tilt
                        + 2.0 * self.tol.angle;
                    return margin - inside.clamp(-1.0, 1.0).asin();
                }
                let h = d.dot(rt).abs().atan2(x) - cam.aov * 0.5;
                let v = d.dot(up).abs().atan2(x) - cam.vertical_aov * 0.5;
                h.max(v)
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Condition 7: the first wall (targets by index, then obstacles) that meets the pyramid
    /// from `p` to target `t`'s feature, decided exactly by GJK.
    pub fn occluder(&self, p: DVec3, t: usize) -> Option<Occluder> {
        let corners = self.scene.features[t].corners().map(|c| {
            let d = p - c;
            let len = d.length();
            if len > self.contact {
                c + d * (self.contact / len)
            } else {
                c
            }
        });
        let PoseTolerance {
            horizontal: delta,
            vertical,
            ..
        } = self.pose_tolerance;
        // With a pose tolerance the apex is the tolerance cylinder, a little wider so that
        // rounding never narrows it.
        let slack = 4.0 * self.tol.length;
        let cylinder = (delta > 0.0 || vertical > 0.0).then_some((delta + slack, vertical + slack));
        let pyramid = Pyramid {
            apex: p,
            cylinder,
            base: corners,
        };
        let (radius, half) = cylinder.unwrap_or((0.0, 0.0));
        let spread = DVec3::new(radius, radius, half);
        let (lo, hi) = corners
            .iter()
            .fold((p - spread, p + spread), |(lo, hi), c| {
                (lo.min(*c), hi.max(*c))
            });
        let reach = corners.iter().map(|c| c.distance(p)).fold(0.0, f64::max) + radius;
        let mut near = Vec::new();
        self.grid
            .near(p.truncate(), reach + self.tol.length, &mut near);
        near.into_iter().find_map(|w| {
            let wall = &self.scene.walls[w as usize];
            if wall.by == Occluder::Target(t) {
                return None;
            }
            let r = &wall.rect;
            let top = r.z1.min(hi.z + 1.0);
            let (wlo, whi) = (r.a.min(r.b), r.a.max(r.b));
            let apart = wlo.x > hi.x || whi.x < lo.x || wlo.y > hi.y || whi.y < lo.y;
            if apart || r.z0 > hi.z || top < lo.z {
                return None;
            }
            let capped = Rect { z1: top, ..*r };
            let [c0, c1, c2, c3] = capped.corners();
            let tris = [Triangle::new(c0, c1, c2), Triangle::new(c0, c2, c3)];
            let hit = tris.iter().any(|tri| {
                intersection_test_support_map_support_map(&Pose::IDENTITY, &pyramid, tri)
            });
            hit.then_some(wall.by)
        })
    }

    /// Wall indices whose footprint comes within `r` of `p` (a superset), ascending.
    pub fn walls_near(&self, p: DVec2, r: f64, out: &mut Vec<u32>) {
        self.grid.near(p, r, out);
    }

    /// Total deviation f1 of `pose` over `targets`: the angles between the optical axis and
    /// the directions to their feature centres, radians.
    pub fn deviation(&self, pose: &Pose3, targets: &[u32]) -> f64 {
        let (f, _, _) = pose.frame();
        targets
            .iter()
            .map(|&t| {
                let d = self.scene.features[t as usize].centre() - pose.position;
                f.angle_between(d)
            })
            .sum()
    }
}

/// The convex hull of an apex — a point, or with a pose tolerance the vertical cylinder of
/// `(radius, half-height)` around it — and a base, as a support map for GJK.
struct Pyramid {
    apex: DVec3,
    cylinder: Option<(f64, f64)>,
    base: [DVec3; 4],
}

impl SupportMap for Pyramid {
    fn local_support_point(&self, dir: DVec3) -> DVec3 {
        let mut best = match self.cylinder {
            None => self.apex,
            Some((radius, half)) => {
                let flat = dir.truncate().normalize_or_zero() * radius;
                self.apex + DVec3::new(flat.x, flat.y, half.copysign(dir.z))
            }
        };
        let mut best_dot = best.dot(dir);
        for &q in &self.base {
            let d = q.dot(dir);
            if d > best_dot {
                best = q;
                best_dot = d;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests;
