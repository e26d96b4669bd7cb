//! One flying altitude's 2D problem (paper §8.1, Fig. 17): the horizontal ranges that keep the
//! 3D range for a whole target rectangle, and the cut of each occluder's 3D shadow prism by the
//! plane `z = h`.
//!
//! The shadow of wall `W` for target `T` is the set of camera positions from which some
//! sightline to `T`'s rectangle hits `W`; [`shadowed`] decides whether `p` at altitude `h` is
//! in it. In plan view, the sightlines that cross `W`'s footprint end on the part
//! `s ∈ [s₀, s₁]` of `T`'s footprint hidden behind `W` from `p` (the footprint clipped by the
//! 2D shadow wedge). The sightline to `q(s)` at height `z` crosses `W`'s footprint line at the
//! fraction `t(s) = c / (linear in s)` of its length — monotone in `s` — at height
//! `h + t(s)·(z − h)`. Over the connected set `(s, z) ∈ [s₀, s₁] × [z₀, z₁]` these heights fill
//! exactly the interval spanned by the four corner values (a continuous, bilinear-in-`(t, z)`
//! image), so `p` is in the shadow exactly when that interval meets `W`'s height band. Every
//! comparison is widened by `eps` the conservative way, so a position called free is free:
//! the crate's tests check it against ray casting and the exact predicate, and measure how
//! many positions the widening calls shadowed needlessly.

use crate::scene::Rect;
use argus_core::Camera;
use glam::DVec2;

/// Horizontal distance bounds `(lo, hi)` at altitude `h` for rectangle `r`: a camera at
/// altitude `h` whose plan-view distance to every point of `r`'s footprint lies in `[lo, hi]`
/// keeps every point of `r` within `[r_min, r_max]` in 3D, and its elevation seen from `r`'s
/// centre within `max_elevation` (the bound is put on the nearest footprint point, which is
/// nearer than the centre). `None` when no horizontal distance works at this altitude.
///
/// ```
/// use argus_3d::{scene::Rect, slice::ranges};
/// use argus_core::Camera;
/// use glam::DVec2;
/// let person = Rect { a: DVec2::ZERO, b: DVec2::X * 0.5, z0: 0.0, z1: 1.8 };
/// let (lo, hi) = ranges(&Camera::new_deg(90.0, 25.0), &person, 10.0).unwrap();
/// assert!((hi - (625.0f64 - 100.0).sqrt()).abs() < 1e-12); // the feet are 10 m down
/// assert!((lo - 9.1 / 60f64.to_radians().tan()).abs() < 1e-12); // at most 60° above
/// assert!(ranges(&Camera::new_deg(90.0, 25.0), &person, 30.0).is_none());
/// ```
pub fn ranges(camera: &Camera, r: &Rect, h: f64) -> Option<(f64, f64)> {
    let dz_far = (r.z0 - h).abs().max((r.z1 - h).abs());
    let dz_near = if h >= r.z0 && h <= r.z1 {
        0.0
    } else {
        (r.z0 - h).abs().min((r.z1 - h).abs())
    };
    let hi2 = camera.r_max * camera.r_max - dz_far * dz_far;
    if hi2 <= 0.0 {
        return None;
    }
    let hi = hi2.sqrt();
    let lo_range = (camera.r_min * camera.r_min - dz_near * dz_near)
        .max(0.0)
        .sqrt();
    let centre = (r.z0 + r.z1) * 0.5;
    let lo_elevation = (h - centre).abs() / camera.max_elevation.tan();
    let lo = lo_range.max(lo_elevation);
    (lo < hi).then_some((lo, hi))
}

/// Whether `p` at altitude `h` may be in the shadow of `wall` for target rectangle `target`
/// (see the module documentation); `eps` (metres) widens every comparison the conservative
/// way. `false` means that no sightline from `(p, h)` to `target` meets `wall`.
///
/// ```
/// use argus_3d::{scene::Rect, slice::shadowed};
/// use glam::DVec2;
/// let person = Rect { a: DVec2::new(-0.25, 0.0), b: DVec2::new(0.25, 0.0), z0: 0.0, z1: 1.8 };
/// let kiosk = Rect { a: DVec2::new(-2.0, 3.0), b: DVec2::new(2.0, 3.0), z0: 0.0, z1: 2.5 };
/// let p = DVec2::new(0.0, 6.0);
/// assert!(shadowed(p, 2.0, &person, &kiosk, 1e-9)); // behind the kiosk at 2 m
/// assert!(!shadowed(p, 8.0, &person, &kiosk, 1e-9)); // over it at 8 m
/// ```
pub fn shadowed(p: DVec2, h: f64, target: &Rect, wall: &Rect, eps: f64) -> bool {
    let band = |lo: f64, hi: f64| lo <= wall.z1 + eps && hi >= wall.z0 - eps;
    let (o1, o2) = (wall.a, wall.b);
    let dw = o2 - o1;
    // A camera on the wall's footprint: inside the wall unless above or below it.
    if argus_core::geometry::point_segment_distance(p, &wall.footprint()) <= eps {
        return band(h, h);
    }
    let (qa, dq) = (target.a, target.b - target.a);
    let (u1, u2) = (o1 - p, o2 - p);
    let mut n1 = u1.perp().normalize();
    if n1.dot(u2) < 0.0 {
        n1 = -n1;
    }
    let mut n2 = u2.perp().normalize();
    if n2.dot(u1) < 0.0 {
        n2 = -n2;
    }
    let degenerate = u1.perp_dot(u2).abs() <= eps * (u1.length() + u2.length());
    if degenerate {
        // p in line with the wall: the wedge is a ray; keep a band about the line.
        n2 = -n1;
    }
    // Half-planes g0 + g1·s ≥ −eps on the target's footprint q(s) = qa + s·dq.
    let mut planes = vec![(n1.dot(qa - p), n1.dot(dq)), (n2.dot(qa - p), n2.dot(dq))];
    if !degenerate {
        let mut m = dw.perp().normalize();
        if m.dot(p - o1) > 0.0 {
            m = -m;
        }
        planes.push((m.dot(qa - o1), m.dot(dq)));
    }
    let (mut s0, mut s1) = (0.0f64, 1.0f64);
    for (g0, g1) in planes {
        let g0 = g0 + eps;
        if g1.abs() <= f64::EPSILON * (g0.abs() + 1.0) {
            if g0 < 0.0 {
                return false;
            }
        } else if g1 > 0.0 {
            s0 = s0.max(-g0 / g1);
        } else {
            s1 = s1.min(-g0 / g1);
        }
    }
    if s0 > s1 {
        return false;
    }
    // Fraction along p → q(s) at which the wall's footprint line is crossed.
    let num = u1.perp_dot(dw);
    let den = |s: f64| (qa + dq * s - p).perp_dot(dw);
    let (d0, d1) = (den(s0), den(s1));
    let tiny = eps * dw.length();
    let (t0, t1) = if d0.abs() <= tiny || d1.abs() <= tiny || d0.signum() != d1.signum() {
        (0.0, 1.0)
    } else {
        let (a, b) = ((num / d0).clamp(0.0, 1.0), (num / d1).clamp(0.0, 1.0));
        (a.min(b), a.max(b))
    };
    let heights = [t0, t1].map(|t| [target.z0, target.z1].map(|z| h + t * (z - h)));
    let lo = heights
        .iter()
        .flatten()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let hi = heights
        .iter()
        .flatten()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    band(lo, hi)
}
