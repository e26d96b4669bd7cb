//! Dominance (beyond the paper): a set inside another is never needed in a cover with as few
//! sets, so the near-optimal search and the exact cover drop such sets first.

use super::{CandidateSet, Holders};
use crate::order;
use rayon::prelude::*;

/// Of `among` (ascending, none empty), the sets not inside another one (of equal sets the
/// cheapest, then the first), ascending.
///
/// Rank the sets by size (largest first), then cost, then index: a set can only lie inside
/// one ranked before it, and it is dropped exactly when some set ranked before it holds all its
/// elements (inclusion is transitive, so that set need not be kept itself). Each element lists
/// its holders by rank; a set is compared only with the holders ranked before it of its
/// *pivot*, whichever of its elements has the fewest such, first by a 64-bit signature of their
/// elements, then element by element. Each set's question is its own, so the sets are asked in
/// parallel, grouped by pivot: the sets that scan one holder list are asked one after another,
/// while that list and its sets are in cache.
pub(super) fn undominated(
    sets: &[CandidateSet<'_>],
    among: &[usize],
    universe: usize,
) -> Vec<usize> {
    // The index breaks every tie, so an unstable sort gives the one order.
    let mut keys: Vec<(u32, u64, u32)> = among
        .iter()
        .map(|&s| {
            let set = &sets[s];
            (!(set.elements.len() as u32), order::key(set.cost), s as u32)
        })
        .collect();
    keys.sort_unstable();
    let order: Vec<usize> = keys.into_iter().map(|(_, _, s)| s as usize).collect();
    // The ranked sets' elements, ascending, in compressed rows.
    let mut start = Vec::with_capacity(order.len() + 1);
    start.push(0usize);
    let mut elements: Vec<u32> = Vec::new();
    for &s in &order {
        let from = elements.len();
        elements.extend_from_slice(sets[s].elements);
        elements[from..].sort_unstable();
        start.push(elements.len());
    }
    let of = |r: usize| &elements[start[r]..start[r + 1]];
    let signature = |e: &[u32]| {
        e.iter().fold(0u64, |sig, &x| {
            sig | 1 << ((x as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 58)
        })
    };
    let signatures: Vec<u64> = (0..order.len()).map(|r| signature(of(r))).collect();
    // Per element, its holders' ranks, ascending.
    let holders = Holders::new(universe, (0..order.len()).map(of));
    // Each set's pivot and how many of the pivot's holders rank before the set (the sets are
    // visited in rank order, so that is how many were seen before it).
    let mut seen = vec![0u32; universe];
    let pivots: Vec<(u32, u32)> = (0..order.len())
        .map(|r| {
            let mut best = (u32::MAX, u32::MAX);
            for &e in of(r) {
                let b = seen[e as usize];
                seen[e as usize] += 1;
                if b < best.1 {
                    best = (e, b);
                }
            }
            best
        })
        .collect();
    // The holders' signatures beside them, so that a scan reads two arrays in order.
    let held_signatures: Vec<u64> = holders
        .sets
        .iter()
        .map(|&h| signatures[h as usize])
        .collect();
    let dominated = |r: usize| -> bool {
        let (pivot, fewest) = pivots[r];
        let lo = holders.start[pivot as usize];
        let hi = lo + fewest as usize;
        let (sig, mine) = (signatures[r], of(r));
        holders.sets[lo..hi]
            .iter()
            .zip(&held_signatures[lo..hi])
            .any(|(&h, &theirs)| sig & !theirs == 0 && contains(of(h as usize), mine))
    };
    // The ranks grouped by pivot: a counting sort.
    let by_pivot = Holders::new(universe, pivots.iter().map(|p| std::slice::from_ref(&p.0)));
    let mut kept: Vec<usize> = by_pivot
        .sets
        .par_iter()
        .with_min_len(1024)
        .filter(|&&r| !dominated(r as usize))
        .map(|&r| order[r as usize])
        .collect();
    kept.sort_unstable();
    kept
}

/// Whether ascending `big` holds every element of ascending `small`.
fn contains(big: &[u32], small: &[u32]) -> bool {
    let mut rest = big;
    small.iter().all(|e| match rest.binary_search(e) {
        Ok(k) => {
            rest = &rest[k + 1..];
            true
        }
        Err(_) => false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::set_cover::testing::{candidate_sets, random_sets};
    use rand::{Rng, SeedableRng};

    /// The kept sets are exactly those no other set contains (of equal sets, the cheapest and
    /// then the first), by comparing every pair.
    #[test]
    fn undominated_keeps_exactly_the_sets_no_other_contains() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
        for _ in 0..300 {
            let universe = rng.random_range(1..12);
            let owned = random_sets(&mut rng, universe, 1..40, 1..5, &[0.0, 1.0]);
            let sets = candidate_sets(&owned);
            let among: Vec<usize> = (0..sets.len())
                .filter(|&s| !owned[s].0.is_empty())
                .collect();
            let inside = |a: usize, b: usize| owned[a].0.iter().all(|e| owned[b].0.contains(e));
            let beats = |b: usize, a: usize| {
                let (x, y) = (&owned[b], &owned[a]);
                x.0.len() > y.0.len() || (x.0.len() == y.0.len() && (x.1, b) < (y.1, a))
            };
            let expected: Vec<usize> = among
                .iter()
                .copied()
                .filter(|&a| !among.iter().any(|&b| b != a && inside(a, b) && beats(b, a)))
                .collect();
            assert_eq!(undominated(&sets, &among, universe), expected, "{owned:?}");
        }
    }
}
