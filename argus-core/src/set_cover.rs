//! Set cover (paper §6.3, the *configuration selector*): greedy, and the exact optimum
//! ([`exact()`]).
//!
//! Each round takes the set that covers the most still-uncovered elements; among equal gains
//! the one with the least cost (the configurations' total deviation f1), then the lowest index,
//! so the result is deterministic. Gains only shrink as elements get covered, so a lazy
//! priority queue re-evaluates just the sets that reach the top: the selection is identical to
//! the plain greedy's. Greedy over a comprehensive set system is within `H(n) ≤ 1 + ln n` of
//! the optimum (Chvátal 1979). A final reverse-delete pass drops any chosen set that the later
//! choices made redundant (which only lowers the count, so the bound still holds).

mod exact;

pub use exact::{exact, ExactCover, ExactError, SOLVER};

use std::collections::BinaryHeap;

/// A set to choose from: the elements it covers and its tie-breaking cost.
#[derive(Debug, Clone, Copy)]
pub struct CandidateSet<'a> {
    /// Covered elements, each `< universe`.
    pub elements: &'a [u32],
    /// Smaller wins among equal gains.
    pub cost: f64,
}

/// A heap entry packed into one integer that orders as the selection does: more gain first,
/// then less cost (in the order of [`f64::total_cmp`]), then the lower index. One integer
/// comparison per heap step, 16 bytes per entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Entry(u128);

impl Entry {
    /// Gains and indices are below 2³² (an index is a position in a slice of sets, each at
    /// least 16 bytes; a gain is at most the universe).
    fn new(gain: usize, cost: f64, index: usize) -> Self {
        let cost = crate::order::key(cost);
        Entry((gain as u128) << 96 | u128::from(!cost) << 32 | u128::from(!(index as u32)))
    }

    #[cfg(test)]
    fn gain(self) -> usize {
        (self.0 >> 96) as usize
    }

    fn index(self) -> usize {
        !(self.0 as u32) as usize
    }

    fn with_gain(self, gain: usize) -> Self {
        Entry((gain as u128) << 96 | (self.0 & ((1u128 << 96) - 1)))
    }
}

/// Indices of the chosen sets, in the order chosen. Elements no set covers stay uncovered.
///
/// ```
/// use argus_core::set_cover::{greedy, CandidateSet};
/// let sets = [
///     CandidateSet { elements: &[0, 1], cost: 0.0 },
///     CandidateSet { elements: &[1, 2, 3], cost: 1.0 },
///     CandidateSet { elements: &[0, 4], cost: 0.5 },
///     CandidateSet { elements: &[0, 4], cost: 0.2 },
/// ];
/// assert_eq!(greedy(5, &sets), vec![1, 3]);
/// ```
pub fn greedy(universe: usize, sets: &[CandidateSet<'_>]) -> Vec<usize> {
    let mut covered = vec![false; universe];
    let mut heap: BinaryHeap<Entry> = sets
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.elements.is_empty())
        .map(|(index, s)| Entry::new(s.elements.len(), s.cost, index))
        .collect();
    // Elements some set covers: once they are all covered the remaining sets gain nothing, and
    // the heap is not drained to find that out.
    let mut coverable = vec![false; universe];
    for s in sets {
        for &e in s.elements {
            coverable[e as usize] = true;
        }
    }
    let mut uncovered = coverable.iter().filter(|&&c| c).count();
    let mut chosen = Vec::new();
    while uncovered > 0 {
        let Some(top) = heap.pop() else { break };
        let gain = sets[top.index()]
            .elements
            .iter()
            .filter(|&&e| !covered[e as usize])
            .count();
        if gain == 0 {
            continue;
        }
        let fresh = top.with_gain(gain);
        if heap.peek().is_some_and(|&next| next > fresh) {
            heap.push(fresh);
            continue;
        }
        let index = fresh.index();
        for &e in sets[index].elements {
            if !std::mem::replace(&mut covered[e as usize], true) {
                uncovered -= 1;
            }
        }
        chosen.push(index);
    }
    drop_redundant(universe, sets, chosen)
}

/// Reverse delete: going from the last chosen set to the first, drop every set whose elements
/// are all covered by the other sets still kept. Greedy's early picks can be made redundant by
/// later ones; dropping them never uncovers anything.
fn drop_redundant(universe: usize, sets: &[CandidateSet<'_>], chosen: Vec<usize>) -> Vec<usize> {
    let mut count = vec![0u32; universe];
    for &i in &chosen {
        for &e in sets[i].elements {
            count[e as usize] += 1;
        }
    }
    let mut keep = vec![true; chosen.len()];
    for k in (0..chosen.len()).rev() {
        let elements = sets[chosen[k]].elements;
        if elements.iter().all(|&e| count[e as usize] > 1) {
            keep[k] = false;
            for &e in elements {
                count[e as usize] -= 1;
            }
        }
    }
    chosen
        .into_iter()
        .zip(keep)
        .filter_map(|(i, k)| k.then_some(i))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Plain greedy, recomputing every gain each round.
    fn plain(universe: usize, sets: &[CandidateSet<'_>]) -> Vec<usize> {
        let mut covered = vec![false; universe];
        let mut chosen = Vec::new();
        loop {
            let best = sets
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let g = s.elements.iter().filter(|&&e| !covered[e as usize]).count();
                    Entry::new(g, s.cost, i)
                })
                .filter(|e| e.gain() > 0)
                .max();
            let Some(best) = best else { break };
            for &e in sets[best.index()].elements {
                covered[e as usize] = true;
            }
            chosen.push(best.index());
        }
        chosen
    }

    #[test]
    fn lazy_greedy_equals_plain_greedy() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..300 {
            let universe = rng.random_range(1..40);
            let owned: Vec<(Vec<u32>, f64)> = (0..rng.random_range(1..60))
                .map(|_| {
                    let mut v: Vec<u32> = (0..rng.random_range(0..8))
                        .map(|_| rng.random_range(0..universe as u32))
                        .collect();
                    v.sort_unstable();
                    v.dedup();
                    // Few distinct costs, so ties are common.
                    (v, rng.random_range(0..3) as f64)
                })
                .collect();
            let sets: Vec<_> = owned
                .iter()
                .map(|(e, c)| CandidateSet {
                    elements: e,
                    cost: *c,
                })
                .collect();
            let plain = drop_redundant(universe, &sets, plain(universe, &sets));
            assert_eq!(greedy(universe, &sets), plain);
        }
    }

    #[test]
    fn packed_entries_order_by_gain_then_least_cost_then_lowest_index() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let costs = [
            f64::NEG_INFINITY,
            -2.5,
            -0.0,
            0.0,
            1e-300,
            0.7,
            3.0,
            f64::INFINITY,
        ];
        let pick = |rng: &mut rand_chacha::ChaCha8Rng| {
            (
                rng.random_range(0..4usize),
                costs[rng.random_range(0..costs.len())],
                rng.random_range(0..5usize),
            )
        };
        for _ in 0..2000 {
            let (x, y) = (pick(&mut rng), pick(&mut rng));
            let expected =
                x.0.cmp(&y.0)
                    .then_with(|| y.1.total_cmp(&x.1))
                    .then_with(|| y.2.cmp(&x.2));
            let (ex, ey) = (Entry::new(x.0, x.1, x.2), Entry::new(y.0, y.1, y.2));
            assert_eq!(ex.cmp(&ey), expected, "{x:?} vs {y:?}");
            assert_eq!((ex.gain(), ex.index()), (x.0, x.2));
            assert_eq!(ex.with_gain(y.0), Entry::new(y.0, x.1, x.2));
        }
    }

    #[test]
    fn a_set_made_redundant_by_later_choices_is_dropped() {
        let sets = [
            CandidateSet {
                elements: &[0, 1, 2, 3],
                cost: 0.0,
            },
            CandidateSet {
                elements: &[0, 1, 4],
                cost: 0.0,
            },
            CandidateSet {
                elements: &[2, 3, 5],
                cost: 0.0,
            },
        ];
        // Greedy takes the first (4 new), then the other two (1 new each); the first is then
        // covered twice over.
        assert_eq!(greedy(6, &sets), vec![1, 2]);
    }

    #[test]
    fn uncoverable_elements_do_not_stop_the_cover() {
        let sets = [CandidateSet {
            elements: &[0],
            cost: 0.0,
        }];
        assert_eq!(greedy(3, &sets), vec![0]);
    }
}
