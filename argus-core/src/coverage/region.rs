//! Whether a segment meets the region a sightline sweeps (a triangle or quadrilateral over a
//! target's feature, without its base), decided by robust orientation signs alone.

use crate::geometry::{orient, Segment, Side};
use glam::DVec2;

/// Whether segment `s` has a point in the closed triangle `(p, qa, qb)` (counter-clockwise)
/// other than points of the base `qa qb`, which lies on the target's line `base`.
pub(super) fn blocks(p: DVec2, qa: DVec2, qb: DVec2, base: (DVec2, DVec2), s: &Segment) -> bool {
    meets_region(p, qa, qb, s)
        // An occluder along the target's own line can touch the triangle only on its base
        // (asked last: it is rarely the answer).
        && !along(base.0, base.1, s)
}

/// Whether segment `s` lies on the line through `a` and `b`.
pub(super) fn along(a: DVec2, b: DVec2, s: &Segment) -> bool {
    orient(a, b, s.a) == Side::On && orient(a, b, s.b) == Side::On
}

/// Whether segment `s` has a point in the closed convex quadrilateral `q` (counter-clockwise)
/// outside its base `q[0] q[1]`: [`meets_region`] for four corners.
pub(super) fn meets_quad(q: &[DVec2; 4], s: &Segment) -> bool {
    let sides: [(Side, Side); 4] = std::array::from_fn(|i| {
        (
            orient(q[i], q[(i + 1) % 4], s.a),
            orient(q[i], q[(i + 1) % 4], s.b),
        )
    });
    if sides.contains(&(Side::Right, Side::Right)) {
        return false;
    }
    // An end point strictly beyond the base's line and inside the other three edges.
    let inside = |end: fn(&(Side, Side)) -> Side| {
        end(&sides[0]) == Side::Left && sides[1..].iter().all(|o| end(o) != Side::Right)
    };
    if inside(|o| o.0) || inside(|o| o.1) {
        return true;
    }
    // Else across an edge other than the base, at a point off the base's line: the two edges
    // at the base without their base corner, and the far edge without the corner the edge
    // after it holds.
    let reversed = |o: (Side, Side)| (o.0.reversed(), o.1.reversed());
    meets_side(s, q[2], q[1], reversed(sides[1]))
        || meets_side(s, q[3], q[0], sides[3])
        || meets_side(s, q[2], q[3], sides[2])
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
