//! Floats as integers that sort the same: packed sort keys compare in one instruction.

/// The unsigned image of [`f64::total_cmp`]'s order: `key(a) < key(b)` exactly when
/// `a.total_cmp(&b)` is `Less` (flip the sign bit of positives, every bit of negatives).
pub(crate) fn key(x: f64) -> u64 {
    let bits = x.to_bits();
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | 1 << 63
    }
}

/// The float whose [`key`] is `k`.
pub(crate) fn from_key(k: u64) -> f64 {
    f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_sort_as_total_cmp_and_invert() {
        let xs = [
            f64::NEG_INFINITY,
            -2.5,
            -1e-300,
            -0.0,
            0.0,
            1e-300,
            0.7,
            3.0,
            f64::INFINITY,
        ];
        for a in xs {
            assert_eq!(from_key(key(a)).to_bits(), a.to_bits());
            for b in xs {
                assert_eq!(key(a).cmp(&key(b)), a.total_cmp(&b), "{a} {b}");
            }
        }
    }
}
