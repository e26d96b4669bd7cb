//! Boundary curves of placement fields: circular arcs and straight segments, kept exact, and
//! the intersections between them.
//!
//! Arcs stay arcs: a field's boundary is never replaced by a polyline, and intersections are
//! solved in closed form (line–line, line–circle, circle–circle). A point is on a curve when its
//! parameter is within [`PARAM_TOL`] of the curve's range; parameters are clamped to `[0, 1]`.

use super::angle::{normalize_pos, polar};
use glam::DVec2;
use std::f64::consts::TAU;

/// Slack on a curve's parameter range when deciding whether an intersection of the supporting
/// circles or lines lies on the curves themselves (relative: the parameter is in `[0, 1]`).
pub const PARAM_TOL: f64 = 1e-9;

/// A circular arc or a straight segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Curve {
    /// Points `centre + radius·(cos t, sin t)` for `t` from `start` over `sweep` (signed,
    /// radians; negative is clockwise).
    Arc {
        /// Centre.
        centre: DVec2,
        /// Radius.
        radius: f64,
        /// Angle of the first point.
        start: f64,
        /// Signed angular extent.
        sweep: f64,
    },
    /// The segment from `a` to `b`.
    Line {
        /// First point.
        a: DVec2,
        /// Last point.
        b: DVec2,
    },
}

/// Where two curves meet: the point and its parameter on each curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The common point.
    pub point: DVec2,
    /// Parameter on the first curve, `[0, 1]`.
    pub s: f64,
    /// Parameter on the second curve, `[0, 1]`.
    pub u: f64,
}

impl Curve {
    /// Arc length.
    pub fn length(&self) -> f64 {
        match *self {
            Curve::Arc { radius, sweep, .. } => radius * sweep.abs(),
            Curve::Line { a, b } => a.distance(b),
        }
    }

    /// Point at parameter `s ∈ [0, 1]`.
    pub fn at(&self, s: f64) -> DVec2 {
        match *self {
            Curve::Arc {
                centre,
                radius,
                start,
                sweep,
            } => {
                let t = start + sweep * s;
                centre + DVec2::new(t.cos(), t.sin()) * radius
            }
            Curve::Line { a, b } => a + (b - a) * s,
        }
    }

    /// Unit tangent at parameter `s`, in the direction of increasing `s` (zero for a curve of
    /// zero length).
    pub fn tangent(&self, s: f64) -> DVec2 {
        match *self {
            Curve::Arc { start, sweep, .. } => {
                let t = start + sweep * s;
                DVec2::new(-t.sin(), t.cos()) * sweep.signum()
            }
            Curve::Line { a, b } => (b - a).normalize_or_zero(),
        }
    }

    /// The part of the curve between parameters `s0 ≤ s1`.
    pub fn piece(&self, s0: f64, s1: f64) -> Curve {
        match *self {
            Curve::Arc {
                centre,
                radius,
                start,
                sweep,
            } => Curve::Arc {
                centre,
                radius,
                start: start + sweep * s0,
                sweep: sweep * (s1 - s0),
            },
            Curve::Line { .. } => Curve::Line {
                a: self.at(s0),
                b: self.at(s1),
            },
        }
    }

    /// Axis-aligned bounding box `(min, max)` (for an arc, of its end points and of the
    /// extreme points of the circle it passes).
    pub fn bbox(&self) -> (DVec2, DVec2) {
        match *self {
            Curve::Line { a, b } => (a.min(b), a.max(b)),
            Curve::Arc { centre, radius, .. } => {
                let (p, q) = (self.at(0.0), self.at(1.0));
                let (mut lo, mut hi) = (p.min(q), p.max(q));
                for k in 0..4 {
                    let t = k as f64 * TAU / 4.0;
                    if self.param_of_angle(t).is_some() {
                        let e = centre + DVec2::new(t.cos(), t.sin()) * radius;
                        lo = lo.min(e);
                        hi = hi.max(e);
                    }
                }
                (lo, hi)
            }
        }
    }

    /// Points along the curve at arc-length spacing at most `step`, both ends included.
    ///
    /// ```
    /// use argus_core::geometry::Curve;
    /// use glam::DVec2;
    /// let quarter = Curve::Arc { centre: DVec2::ZERO, radius: 2.0, start: 0.0, sweep: std::f64::consts::FRAC_PI_2 };
    /// let pts: Vec<_> = quarter.sample(0.5).collect();
    /// assert_eq!(pts.len(), 8); // length π ≈ 3.14 → 7 steps
    /// assert!((pts[7] - DVec2::new(0.0, 2.0)).length() < 1e-12);
    /// ```
    pub fn sample(&self, step: f64) -> impl Iterator<Item = DVec2> + '_ {
        let k = (self.length() / step).ceil().clamp(1.0, 1e6) as usize;
        (0..=k).map(move |i| self.at(i as f64 / k as f64))
    }

    /// The parameter of the arc point at angle `t`, if it is on the arc (within
    /// [`PARAM_TOL`]); `None` for a line.
    fn param_of_angle(&self, t: f64) -> Option<f64> {
        let Curve::Arc { start, sweep, .. } = *self else {
            return None;
        };
        if sweep == 0.0 {
            return None;
        }
        let d = if sweep > 0.0 {
            normalize_pos(t - start)
        } else {
            normalize_pos(start - t)
        };
        let len = sweep.abs();
        // Just before the start wraps to nearly 2π.
        let d = if d > len && d > TAU - PARAM_TOL * len.max(1.0) {
            d - TAU
        } else {
            d
        };
        let s = d / len;
        (-PARAM_TOL..=1.0 + PARAM_TOL)
            .contains(&s)
            .then(|| s.clamp(0.0, 1.0))
    }

    /// The parameter of `p`, assumed on the supporting line or circle, if it is on the curve.
    fn param_of(&self, p: DVec2) -> Option<f64> {
        match *self {
            Curve::Line { a, b } => {
                let d = b - a;
                let len2 = d.length_squared();
                if len2 == 0.0 {
                    return None;
                }
                let s = (p - a).dot(d) / len2;
                (-PARAM_TOL..=1.0 + PARAM_TOL)
                    .contains(&s)
                    .then(|| s.clamp(0.0, 1.0))
            }
            Curve::Arc { centre, .. } => self.param_of_angle(polar(p - centre)),
        }
    }

    /// The points where this curve meets `other` (at most two; none for overlapping collinear
    /// segments or coincident circles, whose overlaps end where other curves meet them).
    ///
    /// ```
    /// use argus_core::geometry::Curve;
    /// use glam::DVec2;
    /// let circle = Curve::Arc { centre: DVec2::ZERO, radius: 1.0, start: 0.0, sweep: std::f64::consts::TAU };
    /// let line = Curve::Line { a: DVec2::new(-2.0, 0.5), b: DVec2::new(2.0, 0.5) };
    /// let x = circle.crossings(&line);
    /// assert_eq!(x.len(), 2);
    /// assert!(x.iter().all(|c| (c.point.length() - 1.0).abs() < 1e-12 && (c.point.y - 0.5).abs() < 1e-12));
    /// ```
    pub fn crossings(&self, other: &Curve) -> Vec<Crossing> {
        let mut out = Vec::new();
        for p in support_crossings(self, other) {
            if let (Some(s), Some(u)) = (self.param_of(p), other.param_of(p)) {
                out.push(Crossing { point: p, s, u });
            }
        }
        out
    }
}

/// Common points of the supporting line or circle of `c` and of `d`.
fn support_crossings(c: &Curve, d: &Curve) -> Vec<DVec2> {
    match (*c, *d) {
        (Curve::Line { a: p, b: q }, Curve::Line { a: r, b: s }) => {
            let (u, v) = (q - p, s - r);
            let den = u.perp_dot(v);
            if den.abs() <= 1e-14 * u.length() * v.length() {
                return Vec::new();
            }
            let t = (r - p).perp_dot(v) / den;
            vec![p + u * t]
        }
        (Curve::Line { a, b }, Curve::Arc { centre, radius, .. })
        | (Curve::Arc { centre, radius, .. }, Curve::Line { a, b }) => {
            line_circle(a, b, centre, radius)
        }
        (
            Curve::Arc {
                centre: c0,
                radius: r0,
                ..
            },
            Curve::Arc {
                centre: c1,
                radius: r1,
                ..
            },
        ) => circle_circle(c0, r0, c1, r1),
    }
}

fn line_circle(a: DVec2, b: DVec2, c: DVec2, r: f64) -> Vec<DVec2> {
    let d = b - a;
    let len = d.length();
    if len == 0.0 {
        return Vec::new();
    }
    let u = d / len;
    // Foot of the perpendicular from the centre.
    let foot = a + u * (c - a).dot(u);
    let h2 = r * r - foot.distance_squared(c);
    let tol = 1e-12 * r * r;
    if h2 < -tol {
        Vec::new()
    } else if h2 <= tol {
        vec![foot]
    } else {
        let h = h2.sqrt();
        vec![foot - u * h, foot + u * h]
    }
}

fn circle_circle(c0: DVec2, r0: f64, c1: DVec2, r1: f64) -> Vec<DVec2> {
    let d = c1 - c0;
    let dist = d.length();
    let scale = r0.max(r1);
    if dist <= 1e-12 * scale {
        return Vec::new(); // concentric (or coincident): no isolated crossing
    }
    if dist > r0 + r1 + 1e-12 * scale || dist < (r0 - r1).abs() - 1e-12 * scale {
        return Vec::new();
    }
    let x = (dist * dist + r0 * r0 - r1 * r1) / (2.0 * dist);
    let h2 = r0 * r0 - x * x;
    let u = d / dist;
    let base = c0 + u * x;
    if h2 <= 1e-12 * scale * scale {
        return vec![base];
    }
    let h = h2.sqrt();
    let n = u.perp();
    vec![base + n * h, base - n * h]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn arc(cx: f64, cy: f64, r: f64, start: f64, sweep: f64) -> Curve {
        Curve::Arc {
            centre: DVec2::new(cx, cy),
            radius: r,
            start,
            sweep,
        }
    }

    #[test]
    fn crossings_lie_on_both_curves_at_their_parameters() {
        let curves = [
            arc(0.0, 0.0, 2.0, -0.3, 2.5),
            arc(1.0, 0.5, 1.5, PI, -3.0),
            Curve::Line {
                a: DVec2::new(-3.0, 1.0),
                b: DVec2::new(3.0, -0.2),
            },
            Curve::Line {
                a: DVec2::new(0.5, -3.0),
                b: DVec2::new(0.7, 3.0),
            },
        ];
        let mut found = 0;
        for (i, c) in curves.iter().enumerate() {
            for d in &curves[i + 1..] {
                for x in c.crossings(d) {
                    found += 1;
                    assert!(c.at(x.s).distance(x.point) < 1e-9, "{c:?} {x:?}");
                    assert!(d.at(x.u).distance(x.point) < 1e-9, "{d:?} {x:?}");
                }
            }
        }
        assert!(found >= 5, "{found}");
    }

    #[test]
    fn an_arc_only_meets_what_crosses_its_extent() {
        // Upper half of the unit circle; the line y = -0.5 meets only the lower half.
        let upper = arc(0.0, 0.0, 1.0, 0.0, PI);
        let low = Curve::Line {
            a: DVec2::new(-2.0, -0.5),
            b: DVec2::new(2.0, -0.5),
        };
        assert!(upper.crossings(&low).is_empty());
        // Clockwise arc from 90° down to -90° through 0°: meets x = 0.5 twice.
        let right = arc(0.0, 0.0, 1.0, FRAC_PI_2, -PI);
        let vertical = Curve::Line {
            a: DVec2::new(0.5, -2.0),
            b: DVec2::new(0.5, 2.0),
        };
        assert_eq!(right.crossings(&vertical).len(), 2);
    }

    #[test]
    fn tangent_circles_touch_once() {
        let a = arc(0.0, 0.0, 1.0, 0.0, TAU);
        let b = arc(2.0, 0.0, 1.0, 0.0, TAU);
        let x = a.crossings(&b);
        assert_eq!(x.len(), 1);
        assert!(x[0].point.distance(DVec2::new(1.0, 0.0)) < 1e-9);
    }

    #[test]
    fn pieces_and_tangents() {
        let c = arc(0.0, 0.0, 1.0, 0.0, -FRAC_PI_2);
        let p = c.piece(0.5, 1.0);
        assert!(p.at(0.0).distance(c.at(0.5)) < 1e-12);
        assert!(p.at(1.0).distance(DVec2::new(0.0, -1.0)) < 1e-12);
        // Clockwise from (1, 0): moving towards -y.
        assert!(c.tangent(0.0).distance(DVec2::new(0.0, -1.0)) < 1e-12);
        let (lo, hi) = arc(0.0, 0.0, 1.0, -0.1, 0.2 + PI).bbox();
        assert!((hi.y - 1.0).abs() < 1e-12 && (lo.x + 1.0).abs() < 1e-12 && lo.y < 0.0);
    }
}
