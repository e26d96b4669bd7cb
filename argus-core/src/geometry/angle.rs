//! Angles in radians, counter-clockwise from +x.

use glam::DVec2;
use std::f64::consts::{PI, TAU};

/// `a` reduced to `[0, 2π)`.
///
/// ```
/// use argus_core::geometry::normalize_pos;
/// assert!((normalize_pos(-std::f64::consts::FRAC_PI_2) - 1.5 * std::f64::consts::PI).abs() < 1e-12);
/// ```
pub fn normalize_pos(a: f64) -> f64 {
    // Angles handled here are almost always within one turn of the range: no division, and
    // which turn is chosen by selections, not branches (it depends on the angle's sign).
    if (-TAU..2.0 * TAU).contains(&a) {
        let shifted = a + select(a < 0.0, TAU, -TAU);
        let r = select((0.0..TAU).contains(&a), a, shifted);
        // Only a tiny negative `a` rounds up to a whole turn.
        return select(r >= TAU, 0.0, r);
    }
    let r = a.rem_euclid(TAU);
    // rem_euclid can return TAU itself for tiny negative inputs.
    if r >= TAU {
        0.0
    } else {
        r
    }
}

/// `if c { a } else { b }`, computed without a branch.
fn select(c: bool, a: f64, b: f64) -> f64 {
    let m = u64::from(c).wrapping_neg();
    f64::from_bits(a.to_bits() & m | b.to_bits() & !m)
}

/// `a` reduced to `(-π, π]`; `a` itself, exactly, when it is in that range already.
///
/// ```
/// use argus_core::geometry::normalize_signed;
/// assert_eq!(normalize_signed(-0.1), -0.1);
/// assert!((normalize_signed(1.5 * std::f64::consts::PI) + 0.5 * std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn normalize_signed(a: f64) -> f64 {
    // Most angles handled here are differences of two directions, each within a turn of the
    // range: returned as they are when in range (through `normalize_pos`, a negative one would
    // come back rounded), otherwise shifted by a turn, chosen without a branch.
    if (a > -3.0 * PI) & (a <= 3.0 * PI) {
        return select((a > -PI) & (a <= PI), a, a - TAU.copysign(a));
    }
    let r = normalize_pos(a);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// Direction of `v` in radians, `[-π, π]` ([`atan2`] of its coordinates).
pub fn polar(v: DVec2) -> f64 {
    atan2(v.y, v.x)
}

/// Unsigned angle between two non-zero vectors, in `[0, π]`.
///
/// Computed from `atan2(|u × v|, u · v)`, which stays accurate for nearly parallel vectors
/// where `acos` of the normalised dot product does not.
pub fn angle_between(u: DVec2, v: DVec2) -> f64 {
    atan2(u.perp_dot(v).abs(), u.dot(v))
}

/// The four-quadrant arctangent of `y / x`, in `[-π, π]`, within 2 ulp of [`f64::atan2`] (a
/// test compares them on millions of arguments).
///
/// The planner takes three per target it sees from every candidate location, so it is computed
/// here without branches on the quadrant and without the rounding-mode save and restore of
/// glibc's correctly rounded version (27 against 41 ns a call in a loop of independent calls
/// on the project's machine). The same arithmetic (no fused operations) on every machine, so
/// results do not depend on the platform's `libm`. Zero, infinite, NaN and huge arguments are
/// passed to [`f64::atan2`].
///
/// Method (as FreeBSD's `s_atan.c`): with `lo ≤ hi` the absolute values, `atan(lo / hi)` is
/// reduced to `|u| ≤ tan(π/8)` by `u = (lo − hi) / (lo + hi)` and an offset of π/4 when
/// `lo > tan(π/8)·hi`, then evaluated with FreeBSD's minimax polynomial; the octant is restored
/// by reflections about π/4 and π/2 and the sign of `y`.
///
/// ```
/// use argus_core::geometry::atan2;
/// assert_eq!(atan2(0.0, 1.0), 0.0);
/// assert_eq!(atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
/// assert!((atan2(-1.0, -1.0) + 0.75 * std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn atan2(y: f64, x: f64) -> f64 {
    // FreeBSD s_atan.c: atan(u) = u − u·(AT[0]·u² + AT[1]·u⁴ + …) for |u| ≤ 7/16.
    // As bit patterns, exactly as FreeBSD gives them.
    const AT: [f64; 11] = [
        f64::from_bits(0x3FD55555_5555550D),
        f64::from_bits(0xBFC99999_9998EBC4),
        f64::from_bits(0x3FC24924_920083FF),
        f64::from_bits(0xBFBC71C6_FE231671),
        f64::from_bits(0x3FB745CD_C54C206E),
        f64::from_bits(0xBFB3B0F2_AF749A6D),
        f64::from_bits(0x3FB10D66_A0D03D51),
        f64::from_bits(0xBFADDE2D_52DEFD9A),
        f64::from_bits(0x3FA97B4B_24760DEB),
        f64::from_bits(0xBFA2B444_2C6A6C2F),
        f64::from_bits(0x3F90AD3A_E322DA11),
    ];
    /// π/4 as the sum of two doubles, `hi + lo`.
    const QUARTER_HI: f64 = f64::from_bits(0x3FE921FB_54442D18);
    const QUARTER_LO: f64 = f64::from_bits(0x3C81A626_33145C07);
    /// tan(π/8), rounded: any threshold near it keeps `|u| ≤ 7/16`.
    const TAN_EIGHTH: f64 = 0.414_213_562_373_095;
    let (ax, ay) = (x.abs(), y.abs());
    let (lo, hi) = (ax.min(ay), ax.max(ay));
    // False for NaN too.
    if !(ax < 1e300 && ay < 1e300 && hi > 0.0) {
        return y.atan2(x);
    }
    // 1 when reduced, else 0, so that the reduction is chosen without a branch (which one
    // applies is unpredictable) and exactly: `lo − 0·hi` is `lo`.
    let k = f64::from(u8::from(lo > TAN_EIGHTH * hi));
    let u = (lo - k * hi) / (hi + k * lo);
    let z = u * u;
    let w = z * z;
    // Odd and even coefficients apart, as FreeBSD does: two shorter dependency chains.
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    let (off_hi, off_lo) = (k * QUARTER_HI, k * QUARTER_LO);
    // atan(lo / hi) in [0, π/4].
    let r = off_hi - ((u * (s1 + s2) - off_lo) - u);
    // Octant: reflect about π/4 when |y| > |x|, about π/2 when x < 0.
    let r = select(ay > ax, (2.0 * QUARTER_HI - r) + 2.0 * QUARTER_LO, r);
    let r = select(x < 0.0, (4.0 * QUARTER_HI - r) + 4.0 * QUARTER_LO, r);
    r.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_pos_stays_in_range_for_tiny_negatives() {
        let r = normalize_pos(-1e-300);
        assert!((0.0..TAU).contains(&r));
    }

    #[test]
    fn normalized_angles_are_in_range_and_a_whole_number_of_turns_away() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let specials = [
            0.0,
            -0.0,
            PI,
            -PI,
            TAU,
            -TAU,
            2.0 * TAU,
            -1e-300,
            1e-300,
            3.0 * PI,
        ];
        let randoms = (0..200_000).map(|_| rng.random_range(-4.0 * TAU..4.0 * TAU));
        for a in specials.into_iter().chain(randoms) {
            let (p, s) = (normalize_pos(a), normalize_signed(a));
            assert!((0.0..TAU).contains(&p), "{a}: {p}");
            assert!(s > -PI && s <= PI, "{a}: {s}");
            for r in [p, s] {
                let turns = (a - r) / TAU;
                assert!((turns - turns.round()).abs() < 1e-14, "{a}: {r}");
            }
            if (0.0..TAU).contains(&a) {
                assert_eq!(p.to_bits(), a.to_bits());
            }
            if a > -PI && a <= PI {
                assert_eq!(s.to_bits(), a.to_bits());
            }
        }
    }

    #[test]
    fn normalize_signed_maps_pi_to_pi() {
        assert_eq!(normalize_signed(PI), PI);
        assert!((normalize_signed(-PI) - PI).abs() < 1e-15);
    }

    /// Distance in units in the last place between two finite doubles of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn atan2_is_within_two_ulp_of_the_c_library() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let check = |y: f64, x: f64| {
            let (got, want) = (atan2(y, x), y.atan2(x));
            // Near zero the result's ulp is tiny: compare absolutely there.
            assert!(
                ulps(got, want) <= 2 || (got - want).abs() <= 2e-16 * want.abs().max(1e-300),
                "atan2({y:e}, {x:e}) = {got:e}, C library {want:e}"
            );
        };
        for _ in 0..2_000_000 {
            check(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            // Ratios over many orders of magnitude, and scales.
            let scale = 10f64.powi(rng.random_range(-200..200));
            let ratio = 10f64.powi(rng.random_range(-20..20));
            let (sx, sy) = (rng.random_bool(0.5), rng.random_bool(0.5));
            let x = if sx { -scale } else { scale };
            let y = scale * ratio * rng.random_range(0.5..2.0);
            check(if sy { -y } else { y }, x);
        }
        // The reduction's boundary, the diagonals and axes, signed zeros, and beyond the range
        // computed here.
        let t8 = (std::f64::consts::PI / 8.0).tan();
        for y in [
            t8,
            t8 * (1.0 + 1e-16),
            t8 * (1.0 - 1e-16),
            1.0,
            -1.0,
            0.0,
            -0.0,
            1e-310,
        ] {
            for x in [
                1.0,
                -1.0,
                0.0,
                -0.0,
                1e-310,
                f64::INFINITY,
                -f64::INFINITY,
                1e305,
            ] {
                let (got, want) = (atan2(y, x), y.atan2(x));
                assert!(
                    got.to_bits() == want.to_bits() || ulps(got, want) <= 2,
                    "atan2({y:e}, {x:e}) = {got:e}, C library {want:e}"
                );
            }
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }

    #[test]
    fn angle_between_is_symmetric_and_bounded() {
        let u = DVec2::new(1.0, 0.0);
        let v = DVec2::new(-1.0, 1e-20);
        let a = angle_between(u, v);
        assert!((a - PI).abs() < 1e-15);
        assert_eq!(a, angle_between(v, u));
    }
}
