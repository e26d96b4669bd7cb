//! The Basic Camera Placement Field (paper §5.1, Fig. 3): where a camera may stand to cover one
//! target if nothing else were in the way.
//!
//! For a target with feature `a'b'` (width `w`, midpoint `M`, pose `n`) the BCPF is the set of
//! points `x` with
//!
//! * `|x − a'| ≤ r_max` and `|x − b'| ≤ r_max` (the *range lens*),
//! * distance from `x` to `a'b'` at least `r_min`,
//! * `x` strictly in front, at most φ from the pose as seen from `M` (the *facing wedge*),
//! * `∠a'xb' ≤ θ` (outside the *AOV arc*, the circle arc over `a'b'` with inscribed angle θ).
//!
//! Its boundary is made of circular arcs and straight segments, kept exact as [`Curve`]s; the
//! candidate generator samples them.
//!
//! With a pose tolerance (δ metres, γ radians, [`crate::model::PoseTolerance`]) the field is the
//! set of positions whose whole δ-disk covers the target with every heading within γ, as
//! [`crate::Coverage`] decides it: ranges narrowed by δ at both ends, the facing wedge moved δ
//! inwards (its apex `δ / sin φ` ahead of `M`), and the angle-of-view condition
//! `∠a'xb' + asin(δ/|x − a'|) + asin(δ/|x − b'|) ≤ θ − 2γ`, whose boundary the AOV arc of
//! θ − 2γ moved `δ / sin((θ − 2γ)/2)` along the pose meets on the axis and follows closely.
//!
//! The full CPF (occlusion areas removed) is not needed for BCPF sampling: the coverage
//! predicate rejects occluded candidates.

pub use crate::geometry::Curve;
use crate::geometry::{angle_between, point_segment_distance, polar, Segment};
use crate::model::{Camera, Target};
use glam::DVec2;
use std::f64::consts::{FRAC_PI_2, PI};

/// The BCPF of one target under one camera model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bcpf {
    a: DVec2,
    b: DVec2,
    m: DVec2,
    n: DVec2,
    u: DVec2,
    w: f64,
    r_min: f64,
    r_max: f64,
    aov: f64,
    phi: f64,
    /// δ: the position tolerance, metres (0: the paper's field).
    delta: f64,
}

/// Why a BCPF is empty.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Empty {
    /// The feature is wider than `2·r_max`.
    WiderThanRange,
    /// Seen from anywhere within `r_max`, the feature spans more than θ.
    WiderThanView,
    /// Every point within `r_max` of both ends is nearer than `r_min`.
    RangeTooNarrow,
}

impl Empty {
    /// A sentence for the plan's `uncoverable` list.
    pub fn reason(&self) -> &'static str {
        match self {
            Empty::WiderThanRange => "wider than 2·r_max: no point is within r_max of both ends",
            Empty::WiderThanView => "wider than the angle of view allows within r_max",
            Empty::RangeTooNarrow => {
                "r_min leaves no room: every point within r_max of both ends is nearer than r_min"
            }
        }
    }
}

impl Bcpf {
    /// The BCPF of `target`'s feature for `camera`, with the camera's pose tolerance.
    pub fn new(target: &Target, camera: &Camera) -> Self {
        let f = target.feature();
        let u = (f.b - f.a).normalize();
        let tol = camera.tolerance;
        let delta = tol.horizontal;
        Bcpf {
            a: f.a,
            b: f.b,
            m: f.midpoint(),
            n: target.pose,
            u,
            w: f.length(),
            r_min: if camera.r_min > 0.0 {
                camera.r_min + delta
            } else {
                0.0
            },
            r_max: camera.r_max - delta,
            aov: camera.aov - 2.0 * tol.heading,
            phi: camera.max_view_angle.min(FRAC_PI_2),
            delta,
        }
    }

    /// Where the facing wedge's rays start: `M`, or with a position tolerance δ the apex of
    /// the wedge moved δ inwards, `δ / sin φ` ahead of `M`.
    fn wedge_apex(&self) -> DVec2 {
        self.m + self.n * (self.delta / self.phi.sin())
    }

    /// How far beyond the AOV arc the field starts along the pose: `δ / sin(θ/2)`, the distance
    /// at which the δ-disk's tangents from the axis point meet at the arc.
    fn aov_setback(&self) -> f64 {
        if self.delta > 0.0 {
            self.delta / (self.aov * 0.5).sin()
        } else {
            0.0
        }
    }

    /// The same field with every limit tightened: ranges by `len`, angles by `ang`. Its
    /// boundary lies strictly inside this one's.
    pub fn shrunk(&self, len: f64, ang: f64) -> Self {
        Bcpf {
            r_min: if self.r_min > 0.0 {
                self.r_min + len
            } else {
                0.0
            },
            r_max: self.r_max - len,
            aov: self.aov - ang,
            phi: self.phi - ang,
            ..*self
        }
    }

    /// Distances `[lo, hi]` from `M` along the pose at which the axis point is in the field,
    /// or why there are none. The axis is the best place to look from: nearest to both ends
    /// for a given angle, at zero deviation from the pose.
    pub fn axis_interval(&self) -> Result<(f64, f64), Empty> {
        let half = self.w * 0.5;
        if half > self.r_max {
            return Err(Empty::WiderThanRange);
        }
        let hi = (self.r_max * self.r_max - half * half).sqrt();
        if self.aov <= 0.0 {
            return Err(Empty::WiderThanView);
        }
        let lo_view = if self.aov < PI {
            half / (self.aov * 0.5).tan() + self.aov_setback()
        } else {
            0.0
        };
        if lo_view > hi {
            return Err(Empty::WiderThanView);
        }
        if self.r_min > hi {
            return Err(Empty::RangeTooNarrow);
        }
        let lo_facing = self.delta / self.phi.sin();
        if lo_facing >= hi {
            return Err(Empty::RangeTooNarrow);
        }
        Ok((lo_view.max(self.r_min).max(lo_facing), hi))
    }

    /// Whether `x` is in the field, with a relative slack of 1e-9 on each limit so that points
    /// computed on a boundary curve count as on it.
    pub fn contains(&self, x: DVec2) -> bool {
        let slack = 1e-9 * self.r_max.max(1.0);
        let ang_slack = 1e-9;
        if x.distance(self.a) > self.r_max + slack || x.distance(self.b) > self.r_max + slack {
            return false;
        }
        if self.r_min > 0.0
            && point_segment_distance(x, &Segment::new(self.a, self.b)) < self.r_min - slack
        {
            return false;
        }
        let d = x - self.wedge_apex();
        if d.dot(self.n) <= 0.0 || angle_between(self.n, d) > self.phi + ang_slack {
            return false;
        }
        let widen = |q: DVec2| (self.delta / x.distance(q)).min(1.0).asin();
        angle_between(self.a - x, self.b - x) + widen(self.a) + widen(self.b)
            <= self.aov + ang_slack
    }

    /// The curves that bound the field (and possibly more of each circle than the boundary:
    /// filter samples with [`Bcpf::contains`]).
    pub fn boundary_curves(&self) -> Vec<Curve> {
        let mut curves = Vec::with_capacity(7);
        if self.w * 0.5 < self.r_max {
            curves.extend(self.range_arcs(self.r_max));
        }
        // AOV arc: the circle over a'b' with inscribed angle θ, front side.
        if self.aov > 0.0 && self.aov < PI {
            let radius = self.w / (2.0 * self.aov.sin());
            let centre = self.m + self.n * (self.w / (2.0 * self.aov.tan()) + self.aov_setback());
            let top = centre + self.n * radius;
            let sweep_abs = 2.0 * (PI - self.aov);
            let a = self.a + self.n * self.aov_setback();
            let sign = (a - centre).perp_dot(top - centre).signum();
            curves.push(Curve::Arc {
                centre,
                radius,
                start: polar(a - centre),
                sweep: sign * sweep_abs,
            });
        }
        // Facing wedge: the two rays from its apex at ±φ from the pose.
        let reach = self.r_max + self.w * 0.5;
        let apex = self.wedge_apex();
        for s in [1.0, -1.0] {
            let dir = DVec2::from_angle(s * self.phi).rotate(self.n);
            curves.push(Curve::Line {
                a: apex,
                b: apex + dir * reach,
            });
        }
        // r_min capsule, front half.
        if self.r_min > 0.0 {
            let r = self.r_min;
            curves.push(arc_towards(self.a, r, -self.u, self.n, FRAC_PI_2));
            curves.push(arc_towards(self.b, r, self.u, self.n, FRAC_PI_2));
            curves.push(Curve::Line {
                a: self.a + self.n * r,
                b: self.b + self.n * r,
            });
        }
        curves
    }

    /// The two arcs of the range lens for range `r`, front half.
    pub fn range_arcs(&self, r: f64) -> [Curve; 2] {
        let half_angle = (self.w / (2.0 * r)).clamp(-1.0, 1.0).acos();
        [
            arc_towards(self.a, r, self.u, self.n, half_angle),
            arc_towards(self.b, r, -self.u, self.n, half_angle),
        ]
    }

    /// The feature's midpoint `M`.
    pub fn midpoint(&self) -> DVec2 {
        self.m
    }

    /// The pose `n`.
    pub fn pose(&self) -> DVec2 {
        self.n
    }

    /// `r_max` of this field.
    pub fn r_max(&self) -> f64 {
        self.r_max
    }
}

/// The arc of the circle (`centre`, `r`) from direction `from` turning towards `towards` by
/// `angle` radians.
fn arc_towards(centre: DVec2, r: f64, from: DVec2, towards: DVec2, angle: f64) -> Curve {
    let sign = if from.perp_dot(towards) >= 0.0 {
        1.0
    } else {
        -1.0
    };
    Curve::Arc {
        centre,
        radius: r,
        start: polar(from),
        sweep: sign * angle,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn target() -> Target {
        Target::facing_left("t", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0))
    }

    #[test]
    fn axis_interval_matches_closed_form() {
        let cam = Camera::new_deg(90.0, 10.0);
        let (lo, hi) = Bcpf::new(&target(), &cam).axis_interval().unwrap();
        assert!((lo - 0.5).abs() < 1e-12); // half-width / tan(45°)
        assert!((hi - (100.0f64 - 0.25).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn too_wide_for_the_view_is_reported() {
        let cam = Camera::new_deg(10.0, 2.0);
        let t = Target::facing_left("t", DVec2::ZERO, DVec2::new(1.0, 0.0));
        assert_eq!(
            Bcpf::new(&t, &cam).axis_interval(),
            Err(Empty::WiderThanView)
        );
    }

    #[test]
    fn boundary_samples_lie_on_the_field() {
        let cam = Camera {
            r_min: 0.7,
            max_view_angle: 60f64.to_radians(),
            ..Camera::new_deg(70.0, 5.0)
        };
        let f = Bcpf::new(&target(), &cam);
        let mut kept = 0;
        for c in f.boundary_curves() {
            for p in c.sample(0.05) {
                if f.contains(p) {
                    kept += 1;
                    // A boundary point has points outside the field arbitrarily close by.
                    let outside = (0..16).any(|k| {
                        let d = DVec2::from_angle(k as f64 * PI / 8.0) * 1e-6;
                        !f.contains(p + d)
                    });
                    assert!(outside, "{p} is interior");
                }
            }
        }
        assert!(kept > 50, "only {kept} samples kept");
    }

    #[test]
    fn behind_the_target_is_outside() {
        let f = Bcpf::new(&target(), &Camera::new_deg(90.0, 10.0));
        assert!(!f.contains(DVec2::new(0.5, -2.0)));
        assert!(f.contains(DVec2::new(0.5, 2.0)));
        assert!(!f.contains(DVec2::new(3.0, 0.0)), "on the target's line");
    }
}
