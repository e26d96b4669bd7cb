//! The near-optimal selector (beyond the paper), [`near_optimal`]: the set system split into
//! its independent parts, each part's dominated sets dropped, each part solved by the
//! Lagrangian search ([`super::lagrangian`]) or, when large, window by window
//! ([`super::windows`]).
//!
//! **Parts.** Sets that share no element, directly or through others, are independent: each
//! connected part is solved on its own (in parallel), and the bounds add up.
//!
//! **Determinism.** The effort is counted in subgradient steps, never in seconds, and each part
//! is solved by one thread in a fixed order: the same sets give the same cover on any machine,
//! whatever the thread count.

use super::dominance::undominated;
use super::lagrangian::solve_part;
use super::windows::solve_in_windows;
use super::{greedy, CandidateSet, Cover, Effort};
use rayon::prelude::*;

/// A cover of every coverable element of `0..universe` with as few sets as `effort` finds,
/// and a lower bound on the fewest; costs break ties.
///
/// ```
/// use argus_core::set_cover::{greedy, near_optimal, CandidateSet, Effort};
/// // Greedy takes the 8-element set first and then needs two more; two sets suffice.
/// let sets = [
///     CandidateSet { elements: &[0, 1, 2, 3, 4, 5], cost: 0.0 },
///     CandidateSet { elements: &[6, 7, 8, 9, 10, 11], cost: 0.0 },
///     CandidateSet { elements: &[0, 1, 2, 3, 6, 7, 8, 9], cost: 0.0 },
///     CandidateSet { elements: &[4, 5, 10], cost: 0.0 },
/// ];
/// assert_eq!(greedy(12, &sets).len(), 3);
/// let best = near_optimal(12, &sets, Effort::default());
/// assert_eq!(best.chosen.len(), 2);
/// assert!(best.optimal && best.lower_bound == 2);
/// ```
pub fn near_optimal(universe: usize, sets: &[CandidateSet<'_>], effort: Effort) -> Cover {
    near_optimal_in_windows(universe, sets, effort, &[])
}

/// [`near_optimal`], a part of more than [`SPLIT`](super::SPLIT) elements solved window by window
/// (the `windows` module): `window[e]` names the window of element `e` (elements of a window
/// should lie near one another), for every element, or `window` is empty and no part is
/// split.
///
/// ```
/// use argus_core::set_cover::{near_optimal_in_windows, CandidateSet, Effort, SPLIT};
/// // A long row of elements, each set covering three neighbours: ten windows along it.
/// let n = 3 * SPLIT;
/// let owned: Vec<Vec<u32>> = (0..n as u32 - 2).map(|e| vec![e, e + 1, e + 2]).collect();
/// let sets: Vec<_> = owned.iter().map(|e| CandidateSet { elements: e, cost: 0.0 }).collect();
/// let window: Vec<u32> = (0..n).map(|e| (10 * e / n) as u32).collect();
/// let cover = near_optimal_in_windows(n, &sets, Effort::default(), &window);
/// assert!(cover.lower_bound <= n / 3 && n / 3 <= cover.chosen.len());
/// assert!(cover.chosen.len() <= n / 3 + 10, "{} sets", cover.chosen.len());
/// ```
pub fn near_optimal_in_windows(
    universe: usize,
    sets: &[CandidateSet<'_>],
    effort: Effort,
    window: &[u32],
) -> Cover {
    let parts = parts(universe, sets);
    let solved: Vec<(Vec<usize>, usize, bool)> = parts
        .par_iter()
        .map(|part| {
            // A set inside another is never needed: the part keeps the others.
            let kept = undominated(sets, &part.sets, universe);
            let local: Vec<CandidateSet<'_>> = kept.iter().map(|&s| sets[s]).collect();
            let solved = (!window.is_empty())
                .then(|| solve_in_windows(&local, &part.elements, window, effort))
                .flatten()
                .unwrap_or_else(|| solve_part(&local, &part.elements, effort));
            let chosen = solved.chosen.into_iter().map(|k| kept[k]).collect();
            (chosen, solved.bound, solved.optimal)
        })
        .collect();
    let lower_bound = solved.iter().map(|s| s.1).sum();
    let optimal = solved.iter().all(|s| s.2);
    let chosen: Vec<usize> = solved.into_iter().flat_map(|s| s.0).collect();
    // Greedy order among the chosen: the set covering the most first, as greedy lists them.
    let subset: Vec<CandidateSet<'_>> = chosen.iter().map(|&k| sets[k]).collect();
    let chosen = greedy(universe, &subset)
        .into_iter()
        .map(|g| chosen[g])
        .collect();
    Cover {
        chosen,
        lower_bound,
        optimal,
    }
}

/// One connected part of a set system: its sets (ascending) and its elements (ascending).
struct Part {
    sets: Vec<usize>,
    elements: Vec<u32>,
}

/// The connected parts of the set system (sets joined through shared elements), in the order
/// of their first set; empty sets belong to none.
fn parts(universe: usize, sets: &[CandidateSet<'_>]) -> Vec<Part> {
    // Union-find over the sets; each element joins its holders through its first holder.
    let mut parent: Vec<usize> = (0..sets.len()).collect();
    fn find(parent: &mut [usize], mut x: usize) -> usize {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    }
    let mut first = vec![usize::MAX; universe];
    for (s, set) in sets.iter().enumerate() {
        for &e in set.elements {
            let f = &mut first[e as usize];
            if *f == usize::MAX {
                *f = s;
            } else {
                let (a, b) = (find(&mut parent, *f), find(&mut parent, s));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    let mut index = vec![usize::MAX; sets.len()];
    let mut parts: Vec<Part> = Vec::new();
    for (s, set) in sets.iter().enumerate() {
        if set.elements.is_empty() {
            continue;
        }
        let root = find(&mut parent, s);
        if index[root] == usize::MAX {
            index[root] = parts.len();
            parts.push(Part {
                sets: Vec::new(),
                elements: Vec::new(),
            });
        }
        parts[index[root]].sets.push(s);
    }
    for (e, &f) in first.iter().enumerate() {
        if f != usize::MAX {
            let root = find(&mut parent, f);
            parts[index[root]].elements.push(e as u32);
        }
    }
    parts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::set_cover::exact;
    use crate::set_cover::testing::{candidate_sets, covered_and_coverable, random_sets};
    use rand::{Rng, SeedableRng};

    /// Random set systems: the bound never exceeds the optimum, which never exceeds the cover;
    /// the cover covers every coverable element; "optimal" only when the cover meets the bound.
    #[test]
    fn the_bound_is_valid_and_the_cover_complete_on_random_systems() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        let mut below_greedy = 0;
        for _ in 0..200 {
            let universe = rng.random_range(1..30);
            let owned = random_sets(&mut rng, universe, 1..40, 1..7, &[0.0, 1.0, 2.0]);
            let sets = candidate_sets(&owned);
            let cover = near_optimal(universe, &sets, Effort::default());
            let optimum = exact(universe, &sets, None).unwrap().chosen.len();
            assert!(cover.lower_bound <= optimum, "{owned:?}");
            assert!(optimum <= cover.chosen.len(), "{owned:?}");
            assert_eq!(cover.optimal, cover.chosen.len() == cover.lower_bound);
            let (covered, all) = covered_and_coverable(&owned, &cover.chosen);
            assert_eq!(covered, all, "{owned:?}");
            if cover.chosen.len() < greedy(universe, &sets).len() {
                below_greedy += 1;
            }
        }
        assert!(
            below_greedy > 0,
            "never better than greedy: the test is too easy"
        );
    }

    #[test]
    fn independent_parts_add_their_bounds() {
        // Two copies of the greedy trap, on elements 0..12 and 12..24.
        let a: Vec<Vec<u32>> = vec![
            vec![0, 1, 2, 3, 4, 5],
            vec![6, 7, 8, 9, 10, 11],
            vec![0, 1, 2, 3, 6, 7, 8, 9],
            vec![4, 5, 10],
        ];
        let owned: Vec<Vec<u32>> = a
            .iter()
            .cloned()
            .chain(a.iter().map(|s| s.iter().map(|e| e + 12).collect()))
            .collect();
        let sets: Vec<_> = owned
            .iter()
            .map(|e| CandidateSet {
                elements: e,
                cost: 0.0,
            })
            .collect();
        let cover = near_optimal(24, &sets, Effort::default());
        assert_eq!(cover.chosen.len(), 4);
        assert_eq!(cover.lower_bound, 4);
        assert!(cover.optimal);
    }
}
