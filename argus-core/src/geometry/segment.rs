//! Closed line segments and the exact tests on them.

use super::orient::{orient, Side};
use glam::DVec2;

/// A closed segment from `a` to `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start point.
    pub a: DVec2,
    /// End point.
    pub b: DVec2,
}

impl Segment {
    /// The segment `a → b`.
    pub fn new(a: DVec2, b: DVec2) -> Self {
        Segment { a, b }
    }

    /// Length of the segment.
    pub fn length(&self) -> f64 {
        self.a.distance(self.b)
    }

    /// Midpoint.
    pub fn midpoint(&self) -> DVec2 {
        (self.a + self.b) * 0.5
    }

    /// Axis-aligned bounding box as `(min, max)`.
    pub fn bbox(&self) -> (DVec2, DVec2) {
        (self.a.min(self.b), self.a.max(self.b))
    }
}

/// Whether two closed segments share at least one point, decided exactly.
///
/// ```
/// use argus_core::geometry::{segments_intersect, Segment};
/// use glam::DVec2;
/// let s = Segment::new(DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0));
/// let touching = Segment::new(DVec2::new(1.0, 0.0), DVec2::new(1.0, 3.0));
/// let apart = Segment::new(DVec2::new(3.0, 0.0), DVec2::new(4.0, 0.0));
/// assert!(segments_intersect(&s, &touching));
/// assert!(!segments_intersect(&s, &apart));
/// ```
pub fn segments_intersect(s: &Segment, t: &Segment) -> bool {
    let o1 = orient(s.a, s.b, t.a);
    let o2 = orient(s.a, s.b, t.b);
    let o3 = orient(t.a, t.b, s.a);
    let o4 = orient(t.a, t.b, s.b);
    // All on one line: compare extents. (Against a zero-length segment every orientation is
    // `On`, so both pairs must be: a point off `t`'s line does not meet it, wherever it is along
    // it.)
    if [o1, o2, o3, o4].iter().all(|&o| o == Side::On) {
        return collinear_overlap(s, t).is_some();
    }
    opposite_or_on(o1, o2) && opposite_or_on(o3, o4)
}

fn opposite_or_on(x: Side, y: Side) -> bool {
    x.signum() * y.signum() <= 0
}

/// For two collinear segments, the overlap as an interval of the dominant coordinate of the
/// common line, if any (two points: the coordinate where they coincide). Exact.
pub fn collinear_overlap(s: &Segment, t: &Segment) -> Option<(f64, f64)> {
    let d = (s.b - s.a).abs().max((t.b - t.a).abs());
    if d == DVec2::ZERO {
        return (s.a == t.a).then_some((s.a.x, s.a.x));
    }
    let key = |p: DVec2| if d.x >= d.y { p.x } else { p.y };
    let (s0, s1) = minmax(key(s.a), key(s.b));
    let (t0, t1) = minmax(key(t.a), key(t.b));
    let lo = s0.max(t0);
    let hi = s1.min(t1);
    (lo <= hi).then_some((lo, hi))
}

fn minmax(a: f64, b: f64) -> (f64, f64) {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

/// Whether two segments cross or touch anywhere other than at an end point they share.
///
/// Two targets may meet only at a common end point (paper §3.1); this is the test behind that
/// validation rule. Exact.
pub fn segments_meet_other_than_shared_end(s: &Segment, t: &Segment) -> bool {
    if !segments_intersect(s, t) {
        return false;
    }
    let shares_end = [s.a, s.b].iter().any(|p| *p == t.a || *p == t.b);
    if !shares_end {
        return true;
    }
    // Two distinct straight segments with a common end point meet elsewhere only when they
    // are collinear and overlap along their common line.
    let collinear = orient(s.a, s.b, t.a) == Side::On && orient(s.a, s.b, t.b) == Side::On;
    collinear && collinear_overlap(s, t).is_some_and(|(lo, hi)| lo < hi)
}

/// Euclidean distance from `p` to the closed segment `s`.
pub fn point_segment_distance(p: DVec2, s: &Segment) -> f64 {
    let d = s.b - s.a;
    let len2 = d.length_squared();
    if len2 == 0.0 {
        return p.distance(s.a);
    }
    let t = ((p - s.a).dot(d) / len2).clamp(0.0, 1.0);
    p.distance(s.a + d * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(ax: f64, ay: f64, bx: f64, by: f64) -> Segment {
        Segment::new(DVec2::new(ax, ay), DVec2::new(bx, by))
    }

    #[test]
    fn crossing_segments_intersect() {
        assert!(segments_intersect(
            &seg(0., 0., 2., 2.),
            &seg(0., 2., 2., 0.)
        ));
    }

    #[test]
    fn collinear_disjoint_segments_do_not_intersect() {
        assert!(!segments_intersect(
            &seg(0., 0., 1., 1.),
            &seg(2., 2., 3., 3.)
        ));
    }

    #[test]
    fn collinear_touching_segments_intersect() {
        assert!(segments_intersect(
            &seg(0., 0., 1., 1.),
            &seg(1., 1., 3., 3.)
        ));
    }

    /// An independent exact answer for integer coordinates: parameters of the crossing by
    /// Cramer's rule, and point-on-segment tests for the parallel and degenerate cases.
    fn reference(s: [i64; 4], t: [i64; 4]) -> bool {
        let cross = |a: (i64, i64), b: (i64, i64)| a.0 * b.1 - a.1 * b.0;
        let on = |p: (i64, i64), a: (i64, i64), b: (i64, i64)| {
            cross((b.0 - a.0, b.1 - a.1), (p.0 - a.0, p.1 - a.1)) == 0
                && a.0.min(b.0) <= p.0
                && p.0 <= a.0.max(b.0)
                && a.1.min(b.1) <= p.1
                && p.1 <= a.1.max(b.1)
        };
        let (sa, sb, ta, tb) = ((s[0], s[1]), (s[2], s[3]), (t[0], t[1]), (t[2], t[3]));
        match (sa == sb, ta == tb) {
            (true, true) => return sa == ta,
            (true, false) => return on(sa, ta, tb),
            (false, true) => return on(ta, sa, sb),
            _ => {}
        }
        let ds = (sb.0 - sa.0, sb.1 - sa.1);
        let dt = (tb.0 - ta.0, tb.1 - ta.1);
        let w = (ta.0 - sa.0, ta.1 - sa.1);
        let denom = cross(ds, dt);
        if denom == 0 {
            return cross(w, ds) == 0
                && (on(ta, sa, sb) || on(tb, sa, sb) || on(sa, ta, tb) || on(sb, ta, tb));
        }
        // s(u) = t(v) with u = cross(w, dt) / denom, v = cross(w, ds) / denom, both in [0, 1].
        let within = |num: i64| {
            if denom > 0 {
                (0..=denom).contains(&num)
            } else {
                (denom..=0).contains(&num)
            }
        };
        within(cross(w, dt)) && within(cross(w, ds))
    }

    #[test]
    fn agrees_with_an_exact_reference_on_small_integer_segments_degenerate_ones_included() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut degenerate = 0;
        for _ in 0..20_000 {
            let mut c = || -> [i64; 4] { std::array::from_fn(|_| rng.random_range(-3..=3)) };
            let (mut s, t) = (c(), c());
            if rng.random_range(0..4) == 0 {
                // A point: the case that once compared only one coordinate.
                s[2] = s[0];
                s[3] = s[1];
                degenerate += 1;
            }
            let f = |v: [i64; 4]| seg(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64);
            let want = reference(s, t);
            assert_eq!(segments_intersect(&f(s), &f(t)), want, "{s:?} {t:?}");
            assert_eq!(segments_intersect(&f(t), &f(s)), want, "{t:?} {s:?}");
        }
        assert!(degenerate > 4000);
    }

    #[test]
    fn a_point_meets_a_segment_only_on_it() {
        let wall = seg(0., 0., 10., 0.);
        assert!(!segments_intersect(&seg(5., 3., 5., 3.), &wall));
        assert!(segments_intersect(&seg(5., 0., 5., 0.), &wall));
        assert!(!segments_intersect(
            &seg(1., 1., 1., 1.),
            &seg(1., 2., 1., 2.)
        ));
    }

    #[test]
    fn shared_end_point_is_allowed_between_targets() {
        assert!(!segments_meet_other_than_shared_end(
            &seg(0., 0., 1., 0.),
            &seg(1., 0., 1., 1.)
        ));
        assert!(!segments_meet_other_than_shared_end(
            &seg(0., 0., 1., 0.),
            &seg(1., 0., 2., 0.)
        ));
    }

    #[test]
    fn t_junction_and_overlap_are_not_allowed_between_targets() {
        assert!(segments_meet_other_than_shared_end(
            &seg(0., 0., 2., 0.),
            &seg(1., 0., 1., 1.)
        ));
        assert!(segments_meet_other_than_shared_end(
            &seg(0., 0., 2., 0.),
            &seg(0., 0., 1., 0.)
        ));
    }

    #[test]
    fn distance_to_segment_uses_the_nearest_point() {
        let s = seg(0., 0., 2., 0.);
        assert_eq!(point_segment_distance(DVec2::new(1., 3.), &s), 3.0);
        assert_eq!(point_segment_distance(DVec2::new(5., 4.), &s), 5.0);
    }
}
