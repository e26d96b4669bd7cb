//! Dominance (beyond the paper): a set inside another is never needed in a cover with as few
//! sets, so the near-optimal search and the exact cover drop such sets first.

use super::{CandidateSet, Holders};
use rayon::prelude::*;

/// Of `among` (ascending, none empty), the sets not inside another one (of equal sets the
/// cheapest, then the first), ascending.
///
/// Rank the sets by size (largest first), then cost, then index: a set can only lie inside
/// one ranked before it, and it is dropped exactly when some set ranked before it holds all its
/// elements (inclusion is transitive, so that set need not be kept itself). Each element lists
/// its holders by rank; a set is compared only with the holders ranked before it of whichever
/// of its elements has the fewest such, first by a 64-bit signature of their elements, then
/// element by element. Each set's question is its own, so the sets are asked in parallel.
pub(super) fn undominated(
    sets: &[CandidateSet<'_>],
    among: &[usize],
    universe: usize,
) -> Vec<usize> {
    let mut order = among.to_vec();
    // The index breaks every tie, so an unstable sort gives the one order.
    order.sort_unstable_by(|&a, &b| {
        sets[b]
            .elements
            .len()
            .cmp(&sets[a].elements.len())
            .then(sets[a].cost.total_cmp(&sets[b].cost))
            .then(a.cmp(&b))
    });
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
    // Beside each element of each set, how many holders of that element rank before the set
    // (the sets are visited in rank order, so that is how many were seen before it).
    let mut seen = vec![0u32; universe];
    let before: Vec<u32> = elements
        .iter()
        .map(|&e| {
            let b = seen[e as usize];
            seen[e as usize] += 1;
            b
        })
        .collect();
    // The holders' signatures beside them, so that a scan reads two arrays in order.
    let held_signatures: Vec<u64> = holders
        .sets
        .iter()
        .map(|&h| signatures[h as usize])
        .collect();
    let dominated = |r: usize| -> bool {
        let mine = of(r);
        // The element with the fewest holders ranked before this set.
        let Some((k, &fewest)) = before[start[r]..start[r + 1]]
            .iter()
            .enumerate()
            .min_by_key(|&(_, &b)| b)
        else {
            return false;
        };
        let lo = holders.start[mine[k] as usize];
        let hi = lo + fewest as usize;
        let sig = signatures[r];
        holders.sets[lo..hi]
            .iter()
            .zip(&held_signatures[lo..hi])
            .any(|(&h, &theirs)| sig & !theirs == 0 && contains(of(h as usize), mine))
    };
    let mut kept: Vec<usize> = (0..order.len())
        .into_par_iter()
        .filter(|&r| !dominated(r))
        .map(|r| order[r])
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
