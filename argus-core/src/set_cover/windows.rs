//! Large parts solved window by window (beyond the paper): what keeps [`super::near_optimal`]
//! linear in the number of elements when one connected part holds thousands of them.
//!
//! The caller names a window for every element (the planners: a square tile of the plane,
//! [`crate::planner::windows`]). A part with more than [`SPLIT`] elements is solved as one
//! small problem per window, in parallel: the window's elements, covered by the part's sets cut
//! down to them. The windows' covers together cover the part; the cover then goes through the
//! same local search as a whole part's, over the whole part's sets, which mends the seams.
//!
//! **Bound.** Each window's multipliers are its own elements' multipliers in one vector over
//! the part; its Lagrangian value over the *whole* part's sets (a set across a seam sums the
//! multipliers of both sides) bounds every cover of the part from below, whatever the vector
//! (see [`super::lagrangian`]); a few subgradient steps over the whole part then raise it.
//!
//! **Determinism.** The windows are solved in the order of their names, each by one thread
//! with a fixed effort, and joined in that order.

use super::dominance::undominated;
use super::lagrangian::{bound_of, improve, lagrangian, solve_part, subgradient_step, Solved};
use super::system::System;
use super::{CandidateSet, Effort};
use rayon::prelude::*;
use std::collections::BTreeMap;

/// Parts with more elements than this are split into windows.
pub const SPLIT: usize = 2000;

/// Subgradient steps over the whole part after the windows' multipliers are joined.
const JOINED_STEPS: usize = 30;

/// Each window gets this fraction of a part's [`Effort`] (work and search steps).
const WINDOW_SHARE: usize = 8;

/// Solve a part (its sets `local` over its ascending `elements`) window by window, `window[e]`
/// naming the window of element `e` (a global element index). `None` when the part is small
/// or lies in one window: then solve it whole.
pub(super) fn solve_in_windows(
    local: &[CandidateSet<'_>],
    elements: &[u32],
    window: &[u32],
    effort: Effort,
) -> Option<Solved> {
    if elements.len() <= SPLIT {
        return None;
    }
    // The part's local element indices of each window, ascending.
    let mut by_window: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for (k, &e) in elements.iter().enumerate() {
        by_window
            .entry(window[e as usize])
            .or_default()
            .push(k as u32);
    }
    if by_window.len() < 2 {
        return None;
    }
    let sys = System::new(local, elements);
    let m = sys.len();
    let mut home = vec![0u32; m];
    let windows: Vec<Vec<u32>> = by_window.into_values().collect();
    for (w, members) in windows.iter().enumerate() {
        for &e in members {
            home[e as usize] = w as u32;
        }
    }
    let share = Effort {
        work: effort.work / WINDOW_SHARE,
        search_steps: effort.search_steps / WINDOW_SHARE,
        ..effort
    };
    let solved: Vec<(Vec<usize>, Vec<f64>)> = windows
        .par_iter()
        .enumerate()
        .map(|(w, members)| {
            // The part's sets that meet the window, cut down to it.
            let mut meeting: Vec<u32> = members
                .iter()
                .flat_map(|&e| sys.holding(e as usize).iter().copied())
                .collect();
            meeting.sort_unstable();
            meeting.dedup();
            let cut: Vec<Vec<u32>> = meeting
                .iter()
                .map(|&s| {
                    sys.of(s as usize)
                        .iter()
                        .copied()
                        .filter(|&e| home[e as usize] == w as u32)
                        .collect()
                })
                .collect();
            let cut_sets: Vec<CandidateSet<'_>> = cut
                .iter()
                .zip(&meeting)
                .map(|(e, &s)| CandidateSet {
                    elements: e,
                    cost: sys.cost(s as usize),
                })
                .collect();
            let all: Vec<usize> = (0..cut_sets.len()).collect();
            let kept = undominated(&cut_sets, &all, m);
            let kept_sets: Vec<CandidateSet<'_>> = kept.iter().map(|&k| cut_sets[k]).collect();
            let part = solve_part(&kept_sets, members, share);
            let chosen = part
                .chosen
                .iter()
                .map(|&k| meeting[kept[k]] as usize)
                .collect();
            (chosen, part.lambda)
        })
        .collect();
    let mut lambda = vec![0.0; m];
    let mut chosen: Vec<usize> = Vec::new();
    for (members, (cover, multipliers)) in windows.iter().zip(solved) {
        for (&e, l) in members.iter().zip(multipliers) {
            lambda[e as usize] = l;
        }
        chosen.extend(cover);
    }
    chosen.sort_unstable();
    chosen.dedup();
    let chosen = improve(&sys, chosen);
    // The joined multipliers' bound over the whole part, raised by a few steps from there.
    let mut reduced = vec![0.0; sys.sets()];
    let mut best_value = f64::NEG_INFINITY;
    let mut best_lambda = lambda.clone();
    let mut step = 0.1;
    for _ in 0..JOINED_STEPS {
        let value = lagrangian(&sys, &lambda, &mut reduced);
        if value > best_value {
            best_value = value;
            best_lambda.copy_from_slice(&lambda);
        } else {
            step /= 2.0;
        }
        if bound_of(best_value) >= chosen.len()
            || !subgradient_step(&sys, &mut lambda, &reduced, value, chosen.len(), step)
        {
            break;
        }
    }
    let bound = bound_of(best_value);
    Some(Solved {
        optimal: chosen.len() <= bound,
        chosen,
        bound,
        lambda: best_lambda,
    })
}

#[cfg(test)]
mod tests {
    use super::SPLIT;
    use crate::set_cover::testing::covered_and_coverable;
    use crate::set_cover::{near_optimal_in_windows, CandidateSet, Effort};

    /// A chain of greedy traps (each needs two sets; greedy takes three), linked into one part
    /// by sets across neighbours that cannot save a set: the optimum is two per trap, so the
    /// windowed bound must stay at or below it and the cover at or above it, covering all.
    #[test]
    fn windows_keep_the_bound_valid_and_the_cover_complete() {
        let traps = SPLIT / 12 + 60;
        let mut owned: Vec<(Vec<u32>, f64)> = Vec::new();
        for k in 0..traps as u32 {
            let e = |i: u32| 12 * k + i;
            owned.push(((0..6).map(e).collect(), 0.0));
            owned.push(((6..12).map(e).collect(), 0.0));
            owned.push(([0, 1, 2, 3, 6, 7, 8, 9].map(e).to_vec(), 0.0));
            owned.push(([4, 5, 10].map(e).to_vec(), 0.0));
            if k + 1 < traps as u32 {
                owned.push((vec![e(11), e(12)], 0.0));
            }
        }
        let sets: Vec<CandidateSet<'_>> = owned
            .iter()
            .map(|(e, c)| CandidateSet {
                elements: e,
                cost: *c,
            })
            .collect();
        let universe = 12 * traps;
        // Windows of 25 traps along the chain.
        let window: Vec<u32> = (0..universe).map(|e| (e / 300) as u32).collect();
        let cover = near_optimal_in_windows(universe, &sets, Effort::default(), &window);
        let optimum = 2 * traps;
        assert!(cover.lower_bound <= optimum, "bound {}", cover.lower_bound);
        assert!(cover.chosen.len() >= optimum);
        assert!(
            cover.chosen.len() <= optimum + optimum / 20,
            "{}",
            cover.chosen.len()
        );
        let (covered, all) = covered_and_coverable(&owned, &cover.chosen);
        assert_eq!(covered, all);
    }
}
