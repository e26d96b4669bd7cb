//! The full-coverage predicate (paper §3.1, Definition 2): the single source of truth for
//! `argus verify`, every planner and the tests.
//!
//! A camera at `P` with heading `α` fully covers target `T` — more precisely its feature
//! segment `a'b'` — iff
//!
//! 1. **range**: `r_min ≤ |P − q| ≤ r_max` for every `q` on `a'b'`;
//! 2. **facing**: `P` is strictly on the side of `T`'s line that the pose points to, and the
//!    angle between the pose and `P − M` is at most φ (`M` the midpoint);
//! 3. **angle of view**: every `q` on `a'b'` lies in the closed sector `[α − θ/2, α + θ/2]`;
//! 4. **occlusion**: no other target (its whole segment) and no obstacle edge has a point in the
//!    closed triangle `(P, a', b')` other than points on `T`'s own segment; and `P` is not
//!    inside a closed obstacle.
//!
//! Range and angle comparisons use the tolerances of [`crate::tolerance`]; every side-of-line
//! decision (facing, occlusion, inside an obstacle) is exact.
//!
//! # With a pose tolerance (paper §8.4)
//!
//! When the scenario's camera has a [`PoseTolerance`] of δ metres and γ radians, a
//! configuration `(P, α)` covers `T` *with tolerance* iff every pose `(P', α')` with
//! `|P' − P| ≤ δ` and `|α' − α| ≤ γ` covers it by the conditions above. [`Coverage`] then decides
//! that instead, by the following test, which is **sound** (it never accepts a configuration
//! that some pose of the set fails) and, but for the occlusion test's ulps-wide margin, exact:
//!
//! 1. **clearance**: no occluder comes within δ of `P` (else some `P'` is on it, and a camera
//!    on an occluder sees nothing); `P` outside every closed obstacle (the disk does not meet
//!    their edges, so all of it is outside);
//! 2. **range**: `r_min + δ ≤ |P − q| ≤ r_max − δ` for every `q` of the feature: by the triangle
//!    inequality the disk's farthest and nearest points are exactly δ farther and nearer;
//! 3. **facing**: `P` at least δ in front of the target's line and at least δ inside both edges
//!    of the φ-cone at `M`: a disk lies in a half-plane iff its centre is δ inside it;
//! 4. **angle of view**: each end `q` of the feature, at distance `r` from `P`, is seen from
//!    `P'` within `asin(δ / r)` of its direction from `P`, so the feature's span from any `P'`
//!    lies in its span from `P` widened by `asin(δ / r)` at each end; that widened span must fit
//!    in the sector `α ± (θ/2 − γ)`, which every `α'` holds. For θ − 2γ ≤ π this is exact: the
//!    intersection of the sectors seen from every `P'` is the sector with its edges moved δ
//!    inwards, and a point at angle β from an edge is δ from it iff `r·sin β ≥ δ`;
//! 5. **occlusion**: the union of the sightline triangles `(P', a', b')` over the disk is the
//!    convex hull of the disk and the feature: the quadrilateral `(a', b', t_b, t_a)` of the two
//!    outer tangents (tangent points `t`) plus the disk itself, which clearance keeps free. No
//!    occluder may meet the quadrilateral (but for `T`'s own line, as above); the tangents are
//!    taken to a disk a few ulps-widths wider than δ, so that their rounding never narrows it.
//!
//! With δ = γ = 0 the test is the exact predicate above, computed as before.
//!
//! ```
//! use argus_core::{Camera, CameraPose, Coverage, Scenario, Target};
//! use glam::DVec2;
//! let scenario = Scenario {
//!     targets: vec![Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(0.4, 0.0))],
//!     ..Scenario::new("one", Camera::new_deg(75.0, 2.0))
//! };
//! let coverage = Coverage::new(&scenario);
//! // 1.5 m in front, looking back at it (heading −90°).
//! let pose = CameraPose::from_degrees(DVec2::new(0.2, 1.5), -90.0);
//! assert!(coverage.check(&pose, 0).is_ok());
//! // Behind it.
//! let behind = CameraPose::from_degrees(DVec2::new(0.2, -1.5), 90.0);
//! assert!(coverage.check(&behind, 0).is_err());
//! ```

use crate::geometry::{
    angle_between, normalize_signed, orient, point_segment_distance, polar, winding_number,
    Segment, Side,
};
use crate::model::{PoseTolerance, Scenario};
use crate::spatial::SegmentGrid;
use crate::tolerance::Tolerance;
use glam::DVec2;
use std::f64::consts::TAU;

mod failure;
mod region;
mod sectors;
mod view;
pub use failure::Failure;
use region::{along, blocks, meets_quad};
pub use sectors::{pseudo_angle, segment_mask, segment_sectors, triangle_mask, Sectors, SECTORS};
pub use view::View;

/// Where a camera is and where it looks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraPose {
    /// Position in the plane, metres.
    pub position: DVec2,
    /// Viewing direction α, radians counter-clockwise from +x.
    pub heading: f64,
}

impl CameraPose {
    /// A pose from a heading in degrees, converted exactly as `argus verify` converts a plan's
    /// `heading_deg`.
    pub fn from_degrees(position: DVec2, heading_deg: f64) -> Self {
        CameraPose {
            position,
            heading: heading_deg.to_radians(),
        }
    }
}

/// What blocks a sightline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Occluder {
    /// Another target (index into `Scenario::targets`).
    Target(usize),
    /// An obstacle (index into `Scenario::obstacles`).
    Obstacle(usize),
}

/// The directions in which a target's feature is seen: from `start` counter-clockwise over
/// `width` radians (`0 < width < π`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// Direction of the first end point met counter-clockwise, radians.
    pub start: f64,
    /// Angle subtended, radians.
    pub width: f64,
}

/// A scenario prepared for coverage queries: occluder segments and a spatial index over them.
#[derive(Debug, Clone)]
pub struct Coverage<'s> {
    scenario: &'s Scenario,
    tol: Tolerance,
    /// Every target's segment (occluder `t` is target `t`), then every obstacle edge.
    occluders: Vec<(Segment, Occluder)>,
    /// Bounding boxes of `occluders` as `[min x, min y, max x, max y]`, computed once; each
    /// [`View`] copies those of its occluders so the occlusion filter scans them in a row.
    boxes: Vec<[f64; 4]>,
    grid: SegmentGrid,
    closed: Vec<usize>,
    /// Per target, what every check of it reads, computed once.
    prepared: Vec<Prepared>,
    /// The camera's pose tolerance (zero: the exact predicate alone).
    pose_tolerance: PoseTolerance,
    /// The angle of view every heading of the tolerance holds: θ − 2γ.
    aov: f64,
}

/// A target's quantities the predicate reads, computed once per scenario.
#[derive(Debug, Clone, Copy)]
struct Prepared {
    /// The whole segment.
    a: DVec2,
    b: DVec2,
    /// The feature segment `a'b'`.
    fa: DVec2,
    fb: DVec2,
    midpoint: DVec2,
    pose: DVec2,
    /// The side of `a → b` the target faces.
    front: Side,
    /// The φ-cone at the midpoint ([`cone_normals`]), for the pose tolerance.
    cone: Option<[DVec2; 2]>,
}

impl<'s> Coverage<'s> {
    /// Prepare `scenario` for queries.
    pub fn new(scenario: &'s Scenario) -> Self {
        let mut occluders: Vec<(Segment, Occluder)> = scenario
            .targets
            .iter()
            .enumerate()
            .map(|(i, t)| (t.segment(), Occluder::Target(i)))
            .collect();
        for (k, o) in scenario.obstacles.iter().enumerate() {
            occluders.extend(o.edges().map(|e| (e, Occluder::Obstacle(k))));
        }
        let segs: Vec<Segment> = occluders.iter().map(|o| o.0).collect();
        let boxes = segs
            .iter()
            .map(|s| {
                let (lo, hi) = s.bbox();
                [lo.x, lo.y, hi.x, hi.y]
            })
            .collect();
        let grid = SegmentGrid::new(&segs, (scenario.camera.r_max * 0.5).max(1e-6));
        let closed = scenario
            .obstacles
            .iter()
            .enumerate()
            .filter(|(_, o)| o.closed && o.points.len() >= 3)
            .map(|(k, _)| k)
            .collect();
        let phi = scenario.camera.max_view_angle;
        let prepared = scenario
            .targets
            .iter()
            .map(|t| {
                let feature = t.feature();
                Prepared {
                    a: t.a,
                    b: t.b,
                    fa: feature.a,
                    fb: feature.b,
                    midpoint: t.midpoint(),
                    pose: t.pose,
                    front: if t.faces_left() {
                        Side::Left
                    } else {
                        Side::Right
                    },
                    cone: cone_normals(t.pose, phi),
                }
            })
            .collect();
        let pose_tolerance = scenario.camera.tolerance;
        Coverage {
            scenario,
            tol: scenario.tolerance(),
            occluders,
            boxes,
            grid,
            closed,
            prepared,
            pose_tolerance,
            aov: scenario.camera.aov - 2.0 * pose_tolerance.heading,
        }
    }

    /// The pose tolerance every check allows for (the scenario camera's).
    pub fn pose_tolerance(&self) -> PoseTolerance {
        self.pose_tolerance
    }

    /// The angle of view a configuration may fill: θ less twice the heading tolerance γ.
    pub fn aov(&self) -> f64 {
        self.aov
    }

    /// The radius the occlusion and clearance tests use for the tolerance disk: δ widened by a
    /// few length tolerances, so that rounding in the tangent points never narrows it.
    fn disk_radius(&self) -> f64 {
        let delta = self.pose_tolerance.horizontal;
        delta + 4.0 * self.tol.length
    }

    /// The scenario queried.
    pub fn scenario(&self) -> &'s Scenario {
        self.scenario
    }

    /// The tolerances in force.
    pub fn tolerance(&self) -> Tolerance {
        self.tol
    }

    /// Whether the camera at `pose` fully covers target `t`; else the first condition that
    /// fails.
    pub fn check(&self, pose: &CameraPose, t: usize) -> Result<(), Failure> {
        let p = pose.position;
        if let Some(obstacle) = self.inside_obstacle(p) {
            return Err(Failure::InsideObstacle { obstacle });
        }
        let span = self.placement(&self.view(p), t)?;
        self.in_view(span, pose.heading)
    }

    /// Indices of all targets the camera at `pose` fully covers, ascending.
    pub fn covered_targets(&self, pose: &CameraPose) -> Vec<usize> {
        (0..self.scenario.targets.len())
            .filter(|&t| self.check(pose, t).is_ok())
            .collect()
    }

    /// The closed obstacle that strictly contains `p`, if any (lowest index).
    pub fn inside_obstacle(&self, p: DVec2) -> Option<usize> {
        self.closed
            .iter()
            .copied()
            .find(|&k| winding_number(&self.scenario.obstacles[k].points, p) != 0)
    }

    /// The occluders that may block any sightline from `p` to a target in range (a superset
    /// of those within `r_max`), prepared for [`Coverage::placement`].
    pub fn view(&self, p: DVec2) -> View {
        let mut view = View::default();
        self.move_view(&mut view, p);
        view
    }

    /// [`Coverage::view`] into an existing view, reusing its buffers: for callers that check
    /// from many positions in turn.
    ///
    /// ```
    /// use argus_core::{Camera, Coverage, Scenario, Target};
    /// use glam::DVec2;
    /// let s = Scenario {
    ///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
    ///     ..Scenario::new("one", Camera::new_deg(90.0, 5.0))
    /// };
    /// let coverage = Coverage::new(&s);
    /// let mut view = coverage.view(DVec2::new(0.5, 2.0));
    /// assert!(coverage.visible(&view, 0).is_some());
    /// coverage.move_view(&mut view, DVec2::new(0.5, -2.0)); // behind it now
    /// assert!(coverage.visible(&view, 0).is_none());
    /// ```
    pub fn move_view(&self, view: &mut View, p: DVec2) {
        view.position = p;
        self.grid.near(
            p,
            self.scenario.camera.r_max + self.tol.length,
            &mut view.near,
        );
        view.boxes.clear();
        view.boxes
            .extend(view.near.iter().map(|&i| self.boxes[i as usize]));
        view.index_sectors(|i| sectors::segment_sectors(p, &self.occluders[i as usize].0));
        view.crowded = None;
        if self.pose_tolerance.horizontal > 0.0 {
            let rho = self.disk_radius();
            for &i in &view.near {
                let (seg, owner) = self.occluders[i as usize];
                let d = point_segment_distance(p, &seg);
                if d <= rho && view.crowded.is_none_or(|(_, best)| d < best) {
                    view.crowded = Some((owner, d));
                }
            }
        }
    }

    /// The occluder segments whose bounding box comes within `r` of `p`, ascending by index
    /// (targets first, then obstacle edges): what the CPF construction cuts fields with.
    pub fn occluders_near(&self, p: DVec2, r: f64) -> Vec<(Segment, Occluder)> {
        let mut near = Vec::new();
        self.grid.near(p, r, &mut near);
        near.iter().map(|&i| self.occluders[i as usize]).collect()
    }

    /// Every condition but the heading, for the camera at the view's position: range, facing,
    /// occlusion. On success, the directions in which the feature is seen. (Whether the
    /// position is inside a closed obstacle is [`Coverage::inside_obstacle`]'s question.)
    pub fn placement(&self, view: &View, t: usize) -> Result<Span, Failure> {
        self.placement_impl(view, t, true)
    }

    /// [`Coverage::placement`] without the figures of a failure (`None` on failure): what the
    /// sweep needs, minus the trigonometry of explaining.
    pub fn visible(&self, view: &View, t: usize) -> Option<Span> {
        self.placement_impl(view, t, false).ok()
    }

    fn placement_impl(&self, view: &View, t: usize, explain: bool) -> Result<Span, Failure> {
        let p = view.position;
        let cam = &self.scenario.camera;
        let target = &self.prepared[t];
        let (fa, fb) = (target.fa, target.fb);
        // δ: the disk every condition must hold on (0: the exact predicate alone).
        let delta = self.pose_tolerance.horizontal;
        if let Some((by, distance)) = view.crowded {
            return Err(Failure::Clearance { by, distance });
        }

        let far = p.distance(fa).max(p.distance(fb));
        if far > cam.r_max - delta + self.tol.length {
            return Err(Failure::TooFar { distance: far });
        }
        if cam.r_min > 0.0 {
            let near_d = point_segment_distance(p, &Segment::new(fa, fb));
            if near_d < cam.r_min + delta - self.tol.length {
                return Err(Failure::TooClose { distance: near_d });
            }
        }

        let sight = p - target.midpoint;
        if delta > 0.0 {
            // The disk in the open half-plane in front, and inside the φ-cone.
            let clear = delta + self.tol.length;
            if !disk_faces(p, target.a, target.pose, sight, target.cone, clear) {
                return Err(Failure::Facing {
                    angle: angle_between(target.pose, sight),
                });
            }
        } else {
            if orient(target.a, target.b, p) != target.front {
                let angle = if explain {
                    angle_between(target.pose, sight)
                } else {
                    f64::NAN
                };
                return Err(Failure::Facing { angle });
            }
            if cam.max_view_angle < std::f64::consts::FRAC_PI_2 {
                let angle = angle_between(target.pose, sight);
                if angle > cam.max_view_angle + self.tol.angle {
                    return Err(Failure::Facing { angle });
                }
            }
        }

        // Order the triangle counter-clockwise: (p, qa, qb).
        let (qa, qb) = match orient(p, fa, fb) {
            Side::Left => (fa, fb),
            Side::Right => (fb, fa),
            // p on the feature's line but not on the target's: only rounding of a' b' can do
            // this, within ulps of the line; refuse rather than guess.
            Side::On => {
                return Err(Failure::Facing {
                    angle: std::f64::consts::FRAC_PI_2,
                })
            }
        };
        // The span's widening at each end: the direction of an end point at distance r moves by
        // at most asin(δ / r) over the disk (and by two angle tolerances more, so that the
        // permissive comparison of `in_view` cannot undo it).
        let widen = |q: DVec2| {
            if delta > 0.0 {
                (delta / p.distance(q)).min(1.0).asin() + 2.0 * self.tol.angle
            } else {
                0.0
            }
        };
        // The width needs an arctangent: when only the verdict matters (the sweep), it is
        // measured after the occlusion test, which rejects more often.
        let width = || {
            let width = angle_between(fa - p, fb - p) + widen(qa) + widen(qb);
            if width > self.aov + self.tol.angle || (delta > 0.0 && width >= std::f64::consts::PI) {
                Err(Failure::TooWide { span: width })
            } else {
                Ok(width)
            }
        };
        let explained_width = if explain { Some(width()?) } else { None };

        let blocked = if delta > 0.0 {
            self.occluded_from_disk(view, t, qa, qb)
        } else {
            self.occluded(view, t, qa, qb)
        };
        if let Some(by) = blocked {
            return Err(Failure::Occluded { by });
        }
        let width = match explained_width {
            Some(w) => w,
            None => width()?,
        };
        Ok(Span {
            start: polar(qa - p) - widen(qa),
            width,
        })
    }

    /// The first occluder (in the view's order) with a point in the closed triangle
    /// `(p, qa, qb)` (counter-clockwise) other than on target `t`'s line.
    fn occluded(&self, view: &View, t: usize, qa: DVec2, qb: DVec2) -> Option<Occluder> {
        let p = view.position;
        let target = &self.prepared[t];
        // Two filters that never drop an occluder touching the closed triangle: the sectors
        // of the directions it is seen in, and bounding boxes, compared exactly (min/max of input
        // coordinates).
        let (lo, hi) = (p.min(qa).min(qb), p.max(qa).max(qb));
        let mut by = None;
        view.any_seen_in(sectors::triangle_mask(p, qa, qb), |j| {
            let (i, b) = (view.near[j] as usize, &view.boxes[j]);
            // One branch per occluder, not five: which of them fail is unpredictable. Target
            // `t`'s own segment, occluder `t` (targets come first), may be among them.
            let apart = (b[0] > hi.x) | (b[1] > hi.y) | (b[2] < lo.x) | (b[3] < lo.y);
            if apart | (i == t) {
                return false;
            }
            let (seg, owner) = self.occluders[i];
            let blocked = blocks(p, qa, qb, (target.a, target.b), &seg);
            by = blocked.then_some(owner);
            blocked
        });
        by
    }

    /// [`Coverage::occluded`] from every point of the tolerance disk around the view's position: the first occluder meeting the quadrilateral `(qa, qb, t_b, t_a)` of the outer
    /// tangents from the feature's ends (the disk itself is the clearance test's).
    fn occluded_from_disk(&self, view: &View, t: usize, qa: DVec2, qb: DVec2) -> Option<Occluder> {
        let p = view.position;
        let target = &self.prepared[t];
        let rho = self.disk_radius();
        // The tangent point from q on the disk, on the side `turn` (−1 clockwise of q's
        // direction, +1 counter-clockwise): at angle acos(ρ / d) from that direction.
        let tangent = |q: DVec2, turn: f64| {
            let d = q - p;
            let len = d.length();
            let u = d / len;
            let c = (rho / len).min(1.0);
            let s = (1.0 - c * c).sqrt();
            p + (u * c + u.perp() * (turn * s)) * rho
        };
        let (ta, tb) = (tangent(qa, -1.0), tangent(qb, 1.0));
        let quad = [qa, qb, tb, ta];
        let lo = quad.iter().fold(DVec2::INFINITY, |m, &q| m.min(q));
        let hi = quad.iter().fold(DVec2::NEG_INFINITY, |m, &q| m.max(q));
        // Seen from p, the quadrilateral spans the directions from t_a to t_b when p is outside
        // it (behind the chord t_b → t_a), and every direction otherwise.
        let mask = if orient(tb, ta, p) == Side::Right {
            sectors::triangle_mask(p, ta, tb)
        } else {
            Sectors::ALL.mask()
        };
        let mut by = None;
        view.any_seen_in(mask, |j| {
            let (i, b) = (view.near[j] as usize, &view.boxes[j]);
            let apart = (b[0] > hi.x) | (b[1] > hi.y) | (b[2] < lo.x) | (b[3] < lo.y);
            if apart | (i == t) {
                return false;
            }
            let (seg, owner) = self.occluders[i];
            let blocked = meets_quad(&quad, &seg) && !along(target.a, target.b, &seg);
            by = blocked.then_some(owner);
            blocked
        });
        by
    }

    /// Whether a feature seen over `span` lies in the sector of a camera with heading `heading`:
    /// the span's centre must be within `(θ − width) / 2` of the heading.
    pub fn in_view(&self, span: Span, heading: f64) -> Result<(), Failure> {
        let aov = self.aov;
        if aov >= TAU - self.tol.angle {
            return Ok(());
        }
        let centre = span.start + span.width * 0.5;
        let offset = normalize_signed(centre - heading).abs();
        let excess = offset - (aov - span.width) * 0.5;
        if excess <= self.tol.angle {
            Ok(())
        } else {
            Err(Failure::OutsideView { excess })
        }
    }
}

/// The φ-cone at a target's midpoint as the inward unit normals of its two edges (the pose
/// turned by ±φ; the cone lies clockwise of the one turned counter-clockwise, and the other way
/// round); `None` for φ ≥ 90°, where the front half-plane alone decides.
///
/// ```
/// use argus_core::coverage::cone_normals;
/// use glam::DVec2;
/// let [a, b] = cone_normals(DVec2::Y, 45f64.to_radians()).unwrap();
/// let inside = DVec2::new(0.1, 1.0); // 6° off the pose
/// assert!(inside.dot(a) > 0.0 && inside.dot(b) > 0.0);
/// assert!(DVec2::new(1.0, 0.5).dot(a).min(DVec2::new(1.0, 0.5).dot(b)) < 0.0); // 63° off
/// assert!(cone_normals(DVec2::Y, std::f64::consts::FRAC_PI_2).is_none());
/// ```
pub fn cone_normals(pose: DVec2, phi: f64) -> Option<[DVec2; 2]> {
    if phi >= std::f64::consts::FRAC_PI_2 {
        return None;
    }
    let (ccw, cw) = (
        DVec2::from_angle(phi).rotate(pose),
        DVec2::from_angle(-phi).rotate(pose),
    );
    Some([-ccw.perp(), cw.perp()])
}

/// Whether the disk of radius `clear` around `p` lies in front of a target — more than `clear`
/// beyond the line through `a` along the unit `pose`, and, `sight` being `p` less the midpoint,
/// at least `clear` inside both edges of its φ-cone ([`cone_normals`]): the facing condition
/// from every point of the disk (a disk lies in a half-plane iff its centre is its radius inside).
pub fn disk_faces(
    p: DVec2,
    a: DVec2,
    pose: DVec2,
    sight: DVec2,
    cone: Option<[DVec2; 2]>,
    clear: f64,
) -> bool {
    (p - a).dot(pose) > clear && cone.is_none_or(|c| c.iter().all(|n| sight.dot(*n) >= clear))
}

#[cfg(test)]
mod tests;
