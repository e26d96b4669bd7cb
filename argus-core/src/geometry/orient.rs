//! The exact orientation predicate.

use glam::DVec2;

/// Which side of a directed line a point lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Counter-clockwise: to the left of the directed line.
    Left,
    /// Exactly on the line.
    On,
    /// Clockwise: to the right of the directed line.
    Right,
}

impl Side {
    /// The side seen from the other direction of the line.
    pub fn reversed(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::On => Side::On,
            Side::Right => Side::Left,
        }
    }

    /// +1 for left, 0 on the line, −1 for right.
    pub fn signum(self) -> i32 {
        match self {
            Side::Left => 1,
            Side::On => 0,
            Side::Right => -1,
        }
    }
}

/// Side of `c` relative to the directed line `a → b`, decided exactly
/// (Shewchuk's adaptive predicate from the `robust` crate).
///
/// ```
/// use argus_core::geometry::{orient, Side};
/// use glam::DVec2;
/// let (a, b) = (DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0));
/// assert_eq!(orient(a, b, DVec2::new(0.5, 1.0)), Side::Left);
/// assert_eq!(orient(a, b, DVec2::new(0.1, 0.0)), Side::On);
/// ```
pub fn orient(a: DVec2, b: DVec2, c: DVec2) -> Side {
    // The `robust` crate's own floating-point filter, computed the same way, with one branch
    // where it has two (`det ≥ e || −det ≥ e`, which branches on the sign: which side a point
    // is on is what callers cannot predict). Only when it fails is the adaptive predicate run,
    // so the answer is robust's in every case (a test compares them).
    let detleft = (a.x - c.x) * (b.y - c.y);
    let detright = (a.y - c.y) * (b.x - c.x);
    let det = detleft - detright;
    let errbound = ROBUST_THETA * (detleft + detright).abs();
    let d = if det.abs() >= errbound {
        det
    } else {
        robust::orient2d(
            robust::Coord { x: a.x, y: a.y },
            robust::Coord { x: b.x, y: b.y },
            robust::Coord { x: c.x, y: c.y },
        )
    };
    // By table, not by branches.
    [Side::On, Side::Left, Side::Right, Side::On][usize::from(d > 0.0) | usize::from(d < 0.0) << 1]
}

/// The relative error bound of `robust::orient2d`'s first stage (Ozaki et al.), as that crate
/// states it.
const ROBUST_THETA: f64 = 3.3306690621773722e-16;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orient_agrees_with_the_robust_crate() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut near_line = 0;
        for case in 0..500_000 {
            let point = |rng: &mut rand_chacha::ChaCha8Rng| match case % 3 {
                // Small integers: collinear triples abound.
                0 => DVec2::new(
                    rng.random_range(-3..=3) as f64,
                    rng.random_range(-3..=3) as f64,
                ),
                1 => DVec2::new(rng.random_range(-1e3..1e3), rng.random_range(-1e3..1e3)),
                _ => DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)) * 1e-200,
            };
            let (a, b) = (point(&mut rng), point(&mut rng));
            // Half the time c is a point of the line through a and b, rounded.
            let c = if rng.random_bool(0.5) {
                a + (b - a) * rng.random_range(-2.0..2.0)
            } else {
                point(&mut rng)
            };
            let exact = robust::orient2d(
                robust::Coord { x: a.x, y: a.y },
                robust::Coord { x: b.x, y: b.y },
                robust::Coord { x: c.x, y: c.y },
            );
            let want = if exact > 0.0 {
                Side::Left
            } else if exact < 0.0 {
                Side::Right
            } else {
                Side::On
            };
            assert_eq!(orient(a, b, c), want, "{a} {b} {c}");
            let det = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
            near_line += usize::from(det.abs() < 1e-12 * (a - c).length() * (b - c).length());
        }
        // The adaptive stage was reached often enough to count.
        assert!(near_line > 10_000, "{near_line}");
    }
}
