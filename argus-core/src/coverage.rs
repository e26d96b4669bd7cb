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
//! ```
//! use argus_core::{Camera, CameraPose, Coverage, Scenario, Target};
//! use glam::DVec2;
//! let scenario = Scenario {
//!     name: "one".into(),
//!     camera: Camera::new_deg(75.0, 2.0),
//!     targets: vec![Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(0.4, 0.0))],
//!     obstacles: vec![],
//!     fleet: None,
//!     altitudes: Default::default(),
//!     tracks: Vec::new(),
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
use crate::model::Scenario;
use crate::spatial::SegmentGrid;
use crate::tolerance::Tolerance;
use glam::DVec2;
use std::f64::consts::TAU;
use std::fmt;

mod sectors;
mod view;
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
    /// `elevation`, `gimbal`, `occluded`.
    pub fn condition(&self) -> &'static str {
        match self {
            Failure::InsideObstacle { .. } => "inside obstacle",
            Failure::TooFar { .. } | Failure::TooClose { .. } => "range",
            Failure::Facing { .. } => "facing",
            Failure::TooWide { .. } | Failure::OutsideView { .. } => "angle of view",
            Failure::Elevation { .. } => "elevation",
            Failure::Tilt { .. } => "gimbal",
            Failure::Occluded { .. } => "occluded",
        }
    }
}

struct DescribedFailure<'a>(&'a Failure, &'a Scenario);

impl fmt::Display for DescribedFailure<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = self.1;
        let cam = &s.camera;
        match *self.0 {
            Failure::InsideObstacle { obstacle } => {
                write!(f, "inside obstacle {}", s.obstacles[obstacle].id)
            }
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
            Failure::Occluded { by } => match by {
                Occluder::Target(i) => write!(f, "occluded by target {}", s.targets[i].id),
                Occluder::Obstacle(i) => write!(f, "occluded by obstacle {}", s.obstacles[i].id),
            },
        }
    }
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
                }
            })
            .collect();
        Coverage {
            scenario,
            tol: scenario.tolerance(),
            occluders,
            boxes,
            grid,
            closed,
            prepared,
        }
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
    ///     name: "one".into(),
    ///     camera: Camera::new_deg(90.0, 5.0),
    ///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
    ///     obstacles: vec![],
    ///     fleet: None,
    ///     altitudes: Default::default(),
    ///     tracks: Vec::new(),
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

        let far = p.distance(fa).max(p.distance(fb));
        if far > cam.r_max + self.tol.length {
            return Err(Failure::TooFar { distance: far });
        }
        if cam.r_min > 0.0 {
            let near_d = point_segment_distance(p, &Segment::new(fa, fb));
            if near_d < cam.r_min - self.tol.length {
                return Err(Failure::TooClose { distance: near_d });
            }
        }

        let sight = p - target.midpoint;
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

        // The width needs an arctangent: when only the verdict matters (the sweep), it is
        // measured after the occlusion test, which rejects more often.
        let width = || {
            let width = angle_between(fa - p, fb - p);
            if width > cam.aov + self.tol.angle {
                Err(Failure::TooWide { span: width })
            } else {
                Ok(width)
            }
        };
        let explained_width = if explain { Some(width()?) } else { None };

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
        if let Some(by) = by {
            return Err(Failure::Occluded { by });
        }
        let width = match explained_width {
            Some(w) => w,
            None => width()?,
        };
        Ok(Span {
            start: polar(qa - p),
            width,
        })
    }

    /// Whether a feature seen over `span` lies in the sector of a camera with heading `heading`:
    /// the span's centre must be within `(θ − width) / 2` of the heading.
    pub fn in_view(&self, span: Span, heading: f64) -> Result<(), Failure> {
        let aov = self.scenario.camera.aov;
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

/// Whether segment `s` has a point in the closed triangle `(p, qa, qb)` (counter-clockwise)
/// other than points of the base `qa qb`, which lies on the target's line `base`.
fn blocks(p: DVec2, qa: DVec2, qb: DVec2, base: (DVec2, DVec2), s: &Segment) -> bool {
    meets_region(p, qa, qb, s)
        // An occluder along the target's own line can touch the triangle only on its base
        // (asked last: it is rarely the answer).
        && !(orient(base.0, base.1, s.a) == Side::On && orient(base.0, base.1, s.b) == Side::On)
}

/// Whether segment `s` has a point in the closed triangle `(p, qa, qb)` (counter-clockwise)
/// outside the base `qa qb`; [`blocks`] sets aside segments along the base's own line.
fn meets_region(p: DVec2, qa: DVec2, qb: DVec2, s: &Segment) -> bool {
    // Sides of both end points against the three edges p→qa, qa→qb, qb→p; most segments that
    // reach this test lie wholly outside one side edge of a thin triangle, so those are asked
    // first and the base edge only when they do not decide.
    let side0 = (orient(p, qa, s.a), orient(p, qa, s.b));
    if side0 == (Side::Right, Side::Right) {
        return false;
    }
    let side2 = (orient(qb, p, s.a), orient(qb, p, s.b));
    if side2 == (Side::Right, Side::Right) {
        return false;
    }
    let side1 = (orient(qa, qb, s.a), orient(qa, qb, s.b));
    if side1 == (Side::Right, Side::Right) {
        return false;
    }
    // The region: the closed triangle without its base (the middle edge strictly).
    let in_region =
        |o0: Side, o1: Side, o2: Side| o0 != Side::Right && o1 == Side::Left && o2 != Side::Right;
    if in_region(side0.0, side1.0, side2.0) || in_region(side0.1, side1.1, side2.1) {
        return true;
    }
    // With both end points outside, the segment can enter the region only across a side edge
    // (p–qa or p–qb) at a point other than the base corner: a line meets the base line once.
    // The sides of s's end points against p→qb are those against qb→p, reversed.
    meets_side(s, p, qa, side0) || meets_side(s, p, qb, (side2.0.reversed(), side2.1.reversed()))
}

/// Whether `s` meets the closed segment `p v` at a point other than `v`; `sides` are the
/// sides of `s.a` and `s.b` against `p → v`.
fn meets_side(s: &Segment, p: DVec2, v: DVec2, sides: (Side, Side)) -> bool {
    let (o3, o4) = sides;
    if o3.signum() * o4.signum() > 0 {
        return false;
    }
    let o1 = orient(s.a, s.b, p);
    let o2 = orient(s.a, s.b, v);
    if o1 == Side::On && o2 == Side::On {
        // Collinear: compare extents along the side's dominant axis, where distinct points of
        // the line have distinct coordinates.
        let d = (v - p).abs();
        let x_axis = d.x >= d.y;
        let key_v = if x_axis { v.x } else { v.y };
        return match collinear_overlap_on_axis(s, &Segment::new(p, v), x_axis) {
            Some((lo, hi)) => !(lo == hi && lo == key_v),
            None => false,
        };
    }
    // Lines not identical meet once; when v is on s's line that point is v itself.
    o1.signum() * o2.signum() <= 0 && o2 != Side::On
}

fn collinear_overlap_on_axis(s: &Segment, t: &Segment, x_axis: bool) -> Option<(f64, f64)> {
    let key = |p: DVec2| if x_axis { p.x } else { p.y };
    let (s0, s1) = (key(s.a).min(key(s.b)), key(s.a).max(key(s.b)));
    let (t0, t1) = (key(t.a).min(key(t.b)), key(t.a).max(key(t.b)));
    let (lo, hi) = (s0.max(t0), s1.min(t1));
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests;
