//! Which directions an occluder is seen in from a camera position, as a bit set over
//! [`SECTORS`] equal sectors of the circle: a conservative filter that hands the exact occlusion
//! test of a target only the occluders that can reach its triangle of sightlines.
//!
//! Directions are compared as *pseudo-angles* ([`pseudo_angle`]), a monotone image of the
//! angle in `[0, 4)` computed with one division instead of an arctangent. An arc of directions
//! is widened by [`MARGIN`] at both ends and marks every sector it touches; an occluder through
//! the camera position is seen in every direction. An occluder whose sectors miss those of a
//! target's triangle cannot meet it.
//!
//! Why nothing is lost: a point `x ≠ p` of an occluder inside the closed triangle `(p, a', b')`
//! is seen in a direction inside the triangle's arc and inside the occluder's arc, so the sector
//! of `x`'s pseudo-angle is marked in both. The pseudo-angles of the end points are computed from
//! rounded differences with an absolute error below 1e-14, far inside the margin. The filter
//! only drops occluders; the exact test decides the rest.

use crate::geometry::Segment;
use glam::DVec2;

/// Sectors around the circle: one bit each of a `u64`.
pub const SECTORS: usize = 64;

/// How far every arc is widened, in pseudo-angle units (a quarter turn is 1).
pub const MARGIN: f64 = 1e-9;

/// A monotone image of the direction of `v ≠ 0` in `[0, 4)`: 0 along +x, 1 along +y, 2 along
/// −x, 3 along −y, linear in `y / (|x| + |y|)` between them.
///
/// ```
/// use argus_core::coverage::pseudo_angle;
/// use glam::DVec2;
/// assert_eq!(pseudo_angle(DVec2::new(1.0, 0.0)), 0.0);
/// assert_eq!(pseudo_angle(DVec2::new(0.0, 2.0)), 1.0);
/// assert_eq!(pseudo_angle(DVec2::new(-3.0, 0.0)), 2.0);
/// assert_eq!(pseudo_angle(DVec2::new(1.0, -1.0)), 3.5);
/// ```
pub fn pseudo_angle(v: DVec2) -> f64 {
    let r = v.y / (v.x.abs() + v.y.abs());
    // x < 0: 2 − r; else y < 0: 4 + r; else r. Chosen by table and sign bit, not by branches:
    // the signs of directions around a camera are unpredictable.
    let (west, south) = (v.x < 0.0, v.y < 0.0);
    let base = [0.0, 4.0, 2.0, 2.0][usize::from(west) << 1 | usize::from(south)];
    base + f64::from_bits(r.to_bits() ^ u64::from(west) << 63)
}

/// The sector of a pseudo-angle, any number in `[-4, 8)`: sector `k` holds the pseudo-angles
/// that round to `k / 16` (modulo 4), so the sectors partition the circle and `sector` is monotone
/// along it (rounding is). Adding 1.5 · 2⁵² rounds to an integer in the low bits of the sum,
/// negative ones in two's complement, so the modulo is a mask.
fn sector(x: f64) -> usize {
    const ROUND: f64 = 6_755_399_441_055_744.0;
    const PER_UNIT: f64 = SECTORS as f64 / 4.0;
    ((x * PER_UNIT + ROUND).to_bits() as usize) & (SECTORS - 1)
}

/// A run of sectors `first..=last`, wrapping past the last sector when `last < first`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sectors {
    /// The first sector met counter-clockwise.
    pub first: usize,
    /// The last.
    pub last: usize,
}

impl Sectors {
    /// Every sector.
    pub const ALL: Sectors = Sectors {
        first: 0,
        last: SECTORS - 1,
    };

    /// The sectors touched by the arc from pseudo-angle `from` counter-clockwise to `to`,
    /// widened by [`MARGIN`].
    fn of_arc(from: f64, to: f64) -> Sectors {
        Sectors {
            first: sector(from - MARGIN),
            last: sector(to + MARGIN),
        }
    }

    /// As bits, sector `k` bit `k`.
    pub fn mask(self) -> u64 {
        let up_to_last = u64::MAX >> (SECTORS - 1 - self.last);
        let from_first = u64::MAX << self.first;
        if self.first <= self.last {
            up_to_last & from_first
        } else {
            up_to_last | from_first
        }
    }
}

/// The sectors of the directions in which the triangle `(p, qa, qb)` (counter-clockwise) is
/// seen from its corner `p`, as bits.
pub fn triangle_mask(p: DVec2, qa: DVec2, qb: DVec2) -> u64 {
    Sectors::of_arc(pseudo_angle(qa - p), pseudo_angle(qb - p)).mask()
}

/// The sectors of the directions in which segment `s` is seen from `p`: every sector when `s`
/// passes through `p`, or nearly so.
///
/// Seen from a point off its line, a segment spans less than a half-turn, from one end point's
/// direction counter-clockwise to the other's; pseudo-angles keep half-turns (`x + 2` is the
/// opposite of `x`), so the end point to start from is the one the other follows by less than 2.
/// Within twice the margin of 2, `p` is on the segment or too near it to tell: every sector.
pub fn segment_sectors(p: DVec2, s: &Segment) -> Sectors {
    let (pa, pb) = (pseudo_angle(s.a - p), pseudo_angle(s.b - p));
    let d = pb - pa;
    let d = d + 4.0 * f64::from(u8::from(d < 0.0));
    // Selections rather than branches, as for the pseudo-angles.
    let forward = d < 2.0;
    let (from, to) = if forward { (pa, pb) } else { (pb, pa) };
    let arc = Sectors::of_arc(from, to);
    // Near 2: through p or too near it to tell; NaN: an end point at p itself.
    let clear = (d - 2.0).abs() > 2.0 * MARGIN;
    if clear {
        arc
    } else {
        Sectors::ALL
    }
}

/// [`segment_sectors`] as bits.
pub fn segment_mask(p: DVec2, s: &Segment) -> u64 {
    segment_sectors(p, s).mask()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn pseudo_angle_is_monotone_in_the_angle() {
        let mut last = -1.0;
        for i in 0..100_000 {
            let a = i as f64 * TAU / 100_000.0;
            let x = pseudo_angle(DVec2::new(a.cos(), a.sin()));
            assert!((0.0..4.0).contains(&x), "{a}: {x}");
            assert!(x >= last, "{a}: {x} after {last}");
            last = x;
        }
    }

    #[test]
    fn arcs_mark_their_sectors_wrapping_past_the_last() {
        // Sector k is centred on k / 16.
        assert_eq!(sector(0.1), 2);
        assert_eq!(sector(3.99), 0);
        assert_eq!(sector(-0.1), SECTORS - 2);
        assert_eq!(sector(4.1), 2);
        assert_eq!(
            Sectors::of_arc(3.9, 0.01).mask(),
            1 | 1 << (SECTORS - 2) | 1 << (SECTORS - 1)
        );
        assert_eq!(Sectors::of_arc(0.1, 0.1).mask(), 1 << 2);
        assert_eq!(Sectors::of_arc(0.0, 1.99).mask(), u64::MAX >> 31);
        assert_eq!(Sectors::of_arc(3.5, 1.49).mask(), !(u64::MAX >> 33 << 25));
    }

    #[test]
    fn a_segment_through_the_position_is_seen_everywhere() {
        let p = DVec2::new(1.0, 1.0);
        let through = Segment::new(DVec2::new(0.0, 0.0), DVec2::new(2.0, 2.0));
        assert_eq!(segment_mask(p, &through), u64::MAX);
        let beyond = Segment::new(DVec2::new(2.0, 2.0), DVec2::new(3.0, 3.0));
        assert_eq!(segment_mask(p, &beyond).count_ones(), 1);
        let from_p = Segment::new(p, DVec2::new(3.0, 3.0));
        assert_eq!(segment_mask(p, &from_p), u64::MAX);
        // Seen from below, a segment along y = 2 spans directions from pseudo-angle 1/11
        // (sector 1) to 2 − 1/11 (sector 31), whichever end point is given first.
        let (a, b) = (DVec2::new(-9.0, 2.0), DVec2::new(11.0, 2.0));
        for s in [Segment::new(a, b), Segment::new(b, a)] {
            let mask = segment_mask(DVec2::new(1.0, 1.0), &s);
            assert_eq!(mask, u64::MAX >> 33 << 1, "{mask:064b}");
        }
    }

    /// Whether segment `s` has a point in the closed triangle `(p, qa, qb)` (counter-clockwise),
    /// decided exactly.
    fn meets_triangle(p: DVec2, qa: DVec2, qb: DVec2, s: &Segment) -> bool {
        use crate::geometry::{orient, segments_intersect, Side};
        let inside = |x: DVec2| {
            orient(p, qa, x) != Side::Right
                && orient(qa, qb, x) != Side::Right
                && orient(qb, p, x) != Side::Right
        };
        inside(s.a)
            || inside(s.b)
            || [(p, qa), (qa, qb), (qb, p)]
                .iter()
                .any(|&(u, w)| segments_intersect(s, &Segment::new(u, w)))
    }

    #[test]
    fn no_segment_meeting_a_triangle_is_filtered_out() {
        use crate::geometry::{orient, Side};
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(64);
        let (mut met, mut filtered) = (0, 0);
        for case in 0..200_000 {
            // Small integers half the time (touching, collinear and through-p cases abound),
            // otherwise reals; sometimes a tiny or a huge scene.
            let scale = [1.0, 1e-6, 1e6][case % 3];
            let mut point = || {
                let q = if case % 2 == 0 {
                    DVec2::new(
                        rng.random_range(-4..=4) as f64,
                        rng.random_range(-4..=4) as f64,
                    )
                } else {
                    DVec2::new(rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0))
                };
                q * scale
            };
            let (p, qa, qb) = (point(), point(), point());
            let s = Segment::new(point(), point());
            let (qa, qb) = match orient(p, qa, qb) {
                Side::Left => (qa, qb),
                Side::Right => (qb, qa),
                Side::On => continue,
            };
            if meets_triangle(p, qa, qb, &s) {
                met += 1;
                let (m, t) = (segment_mask(p, &s), triangle_mask(p, qa, qb));
                assert!(
                    m & t != 0,
                    "p {p} triangle {qa} {qb} segment {s:?}: {m:064b} {t:064b}"
                );
            } else if segment_mask(p, &s) & triangle_mask(p, qa, qb) == 0 {
                filtered += 1;
            }
        }
        // The filter is not vacuous: it drops most segments that miss.
        assert!(
            met > 20_000 && filtered > 20_000,
            "{met} met, {filtered} filtered"
        );
    }
}
