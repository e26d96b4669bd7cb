//! Set cover (paper §6.3, the *configuration selector*): greedy, the near-optimal search with
//! a lower bound ([`near_optimal()`], the planners' default), and the exact optimum
//! ([`exact()`]).
//!
//! Greedy: each round takes the set that covers the most still-uncovered elements; among equal
//! gains the one with the least cost (the configurations' total deviation f1), then the lowest
//! index, so the result is deterministic. Gains are kept exact: an inverted index (element →
//! the sets holding it) lowers the gain of every set holding an element as it gets covered, and
//! a bucket queue (gains only fall, one at a time) finds each round's best, so the selection is
//! the plain greedy's in O(nnz + n log n) in all. Greedy over a comprehensive set system is
//! within `H(n) ≤ 1 + ln n` of the optimum (Chvátal 1979). A final reverse-delete pass drops any
//! chosen set that the later choices made redundant (which only lowers the count, so the bound
//! still holds).

mod dominance;
mod exact;
mod lagrangian;
mod local_search;
mod near_optimal;
mod system;
mod windows;

pub use exact::{exact, ExactCover, ExactError, SOLVER};
pub use near_optimal::{near_optimal, near_optimal_in_windows};
pub use windows::SPLIT;

use crate::order;

/// How much work [`near_optimal`] may do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Effort {
    /// Subgradient steps per part, at most.
    pub steps: usize,
    /// Work per part for the subgradient steps, in element visits: a part whose sets hold
    /// `nnz` elements in all takes at most `work / nnz` steps (and at least
    /// [`Effort::min_steps`]), so that large parts cost time in proportion to their size.
    pub work: usize,
    /// Subgradient steps per part, at least (below [`Effort::steps`]).
    pub min_steps: usize,
    /// Covers proposed by the multipliers per part, at most (spread over the steps).
    pub covers: usize,
    /// Steps of the row-weighting local search per part: this many, and
    /// [`Effort::search_per_element`] more per element of the part.
    pub search_steps: usize,
    /// Row-weighting steps per element of a part, beside [`Effort::search_steps`].
    pub search_per_element: usize,
}

impl Default for Effort {
    fn default() -> Self {
        Effort {
            steps: 1500,
            work: 150_000_000,
            min_steps: 100,
            covers: 30,
            search_steps: 20_000,
            search_per_element: 10,
        }
    }
}

/// A cover with its certificate.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Cover {
    /// Indices of the chosen sets, in greedy order among themselves.
    pub chosen: Vec<usize>,
    /// A valid lower bound on the number of sets of any cover of the coverable elements.
    pub lower_bound: usize,
    /// Whether `chosen` meets the bound, and so is proven optimal.
    pub optimal: bool,
}

/// A set to choose from: the elements it covers and its tie-breaking cost.
#[derive(Debug, Clone, Copy)]
pub struct CandidateSet<'a> {
    /// Covered elements, each `< universe`.
    pub elements: &'a [u32],
    /// Smaller wins among equal gains.
    pub cost: f64,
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
    let holders = Holders::new(universe, sets.iter().map(|s| s.elements));
    let mut gain: Vec<u32> = sets.iter().map(|s| s.elements.len() as u32).collect();
    // Each set's rank among all by (cost, index): among equal gains the least rank wins.
    let mut by_rank: Vec<(u64, u32)> = sets
        .iter()
        .enumerate()
        .map(|(i, s)| (order::key(s.cost), i as u32))
        .collect();
    by_rank.sort_unstable();
    let mut rank = vec![0u32; sets.len()];
    for (r, &(_, i)) in by_rank.iter().enumerate() {
        rank[i as usize] = r as u32;
    }
    let mut covered = vec![false; universe];
    // Elements some set covers: once they are all covered the rest gain nothing.
    let mut uncovered = (0..universe).filter(|&e| !holders.of(e).is_empty()).count();
    // A bucket queue: `buckets[g]` holds the ranks of the sets whose gain was g when it was
    // filled. Gains only fall, one at a time, so while the best gain is g no set gains more,
    // each set enters a bucket once per gain it passes through, and `buckets[g]`, sorted when
    // the search reaches it, lists the sets of gain g by rank (those that fell below g since
    // are skipped).
    let top = gain.iter().copied().max().unwrap_or(0) as usize;
    let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); top + 1];
    for &(_, i) in &by_rank {
        let g = gain[i as usize] as usize;
        if g > 0 {
            buckets[g].push(rank[i as usize]);
        }
    }
    let mut chosen = Vec::new();
    let mut level = top;
    while uncovered > 0 && level > 0 {
        let mut bucket = std::mem::take(&mut buckets[level]);
        bucket.sort_unstable();
        for r in bucket {
            let best = by_rank[r as usize].1 as usize;
            if gain[best] as usize != level {
                continue;
            }
            for &e in sets[best].elements {
                if !std::mem::replace(&mut covered[e as usize], true) {
                    uncovered -= 1;
                    for &h in holders.of(e as usize) {
                        let g = &mut gain[h as usize];
                        *g -= 1;
                        if *g > 0 && h as usize != best {
                            buckets[*g as usize].push(rank[h as usize]);
                        }
                    }
                }
            }
            chosen.push(best);
            if uncovered == 0 {
                break;
            }
        }
        level -= 1;
    }
    drop_redundant(universe, sets, chosen)
}

/// Element → the sets holding it, in compressed rows: set `holders.sets[holders.start[e]..
/// holders.start[e + 1]]` hold element `e`, ascending.
pub(crate) struct Holders {
    pub(crate) start: Vec<usize>,
    pub(crate) sets: Vec<u32>,
}

impl Holders {
    /// The index of `rows`, each set's elements (all below `universe`) in set order.
    pub(crate) fn new<'a>(universe: usize, rows: impl Iterator<Item = &'a [u32]> + Clone) -> Self {
        let mut start = vec![0usize; universe + 1];
        for &e in rows.clone().flatten() {
            start[e as usize + 1] += 1;
        }
        for e in 0..universe {
            start[e + 1] += start[e];
        }
        let mut sets = vec![0u32; start[universe]];
        let mut next = start.clone();
        for (s, row) in rows.enumerate() {
            for &e in row {
                sets[next[e as usize]] = s as u32;
                next[e as usize] += 1;
            }
        }
        Holders { start, sets }
    }

    /// The sets holding element `e`, ascending.
    pub(crate) fn of(&self, e: usize) -> &[u32] {
        &self.sets[self.start[e]..self.start[e + 1]]
    }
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

/// Random set systems for the selectors' tests.
#[cfg(test)]
pub(crate) mod testing {
    use super::CandidateSet;
    use rand::Rng;
    use std::ops::Range;

    /// `count` sets (a number drawn from the range) of `size` random elements of
    /// `0..universe` each (duplicates merged), sorted, each with a cost drawn from `costs`.
    pub(crate) fn random_sets(
        rng: &mut impl Rng,
        universe: usize,
        count: Range<usize>,
        size: Range<usize>,
        costs: &[f64],
    ) -> Vec<(Vec<u32>, f64)> {
        (0..rng.random_range(count))
            .map(|_| {
                let mut v: Vec<u32> = (0..rng.random_range(size.clone()))
                    .map(|_| rng.random_range(0..universe as u32))
                    .collect();
                v.sort_unstable();
                v.dedup();
                (v, costs[rng.random_range(0..costs.len())])
            })
            .collect()
    }

    /// The sets of [`random_sets`] as the selectors take them.
    pub(crate) fn candidate_sets(owned: &[(Vec<u32>, f64)]) -> Vec<CandidateSet<'_>> {
        owned
            .iter()
            .map(|(e, c)| CandidateSet {
                elements: e,
                cost: *c,
            })
            .collect()
    }

    /// The elements the sets `chosen` of `owned` cover, and those any set covers, each sorted.
    pub(crate) fn covered_and_coverable(
        owned: &[(Vec<u32>, f64)],
        chosen: &[usize],
    ) -> (Vec<u32>, Vec<u32>) {
        let union = |sets: &mut dyn Iterator<Item = &Vec<u32>>| {
            let mut all: Vec<u32> = sets.flatten().copied().collect();
            all.sort_unstable();
            all.dedup();
            all
        };
        (
            union(&mut chosen.iter().map(|&k| &owned[k].0)),
            union(&mut owned.iter().map(|o| &o.0)),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{candidate_sets, random_sets};
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Plain greedy, recomputing every gain each round: the most new elements, then the least
    /// cost (`total_cmp`), then the lowest index.
    fn plain(universe: usize, sets: &[CandidateSet<'_>]) -> Vec<usize> {
        let mut covered = vec![false; universe];
        let mut chosen = Vec::new();
        loop {
            let best = sets
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let g = s.elements.iter().filter(|&&e| !covered[e as usize]).count();
                    (g, s.cost, i)
                })
                .filter(|&(g, _, _)| g > 0)
                .max_by(|x, y| {
                    x.0.cmp(&y.0)
                        .then_with(|| y.1.total_cmp(&x.1))
                        .then_with(|| y.2.cmp(&x.2))
                });
            let Some((_, _, best)) = best else { break };
            for &e in sets[best].elements {
                covered[e as usize] = true;
            }
            chosen.push(best);
        }
        chosen
    }

    #[test]
    fn greedy_equals_plain_greedy() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..300 {
            let universe = rng.random_range(1..40);
            // Few distinct costs, so ties are common (−0 before +0, as total_cmp).
            let owned = random_sets(&mut rng, universe, 1..60, 0..8, &[-0.0, 0.0, 1.0]);
            let sets = candidate_sets(&owned);
            let plain = drop_redundant(universe, &sets, plain(universe, &sets));
            assert_eq!(greedy(universe, &sets), plain);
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
