//! Near-optimal set cover with a certificate (beyond the paper): Lagrangian relaxation for a
//! lower bound and for covers, then local search, on each independent part of the set system.
//!
//! **Lower bound.** For multipliers `λ_e ≥ 0` on the elements, the Lagrangian relaxation of
//! `min Σ x_s s.t. Σ_{s∋e} x_s ≥ 1, x ∈ {0,1}` is
//! `L(λ) = Σ_e λ_e + Σ_s min(0, 1 − Σ_{e∈s} λ_e)`: every cover `x` has
//! `Σ_s x_s ≥ Σ_s x_s (1 − Σ_{e∈s} λ_e) + Σ_e λ_e ≥ L(λ)`, since each element is covered at
//! least once. So `⌈L(λ)⌉` (less a 10⁻⁶ guard against rounding) bounds every cover from below,
//! whatever `λ`; subgradient optimisation (Held, Wolfe and Crowder 1974; the step rule of
//! Beasley 1990) pushes `λ` up towards the LP bound.
//!
//! **Covers.** Every few subgradient steps the reduced costs `1 − Σ_{e∈s} λ_e` propose a cover
//! (the sets of negative reduced cost, completed for each element still open by its holder of
//! the least reduced cost, redundant sets dropped), beside the plain greedy one. The best cover
//! then goes through local search: every pair of chosen sets whose own elements (those no
//! other chosen set covers) one unchosen set holds is replaced by that set, until no pair is.
//!

use super::local_search::row_weighting;
use super::system::System;
use super::{greedy, CandidateSet, Effort};
use crate::order;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Guard subtracted from the Lagrangian value before rounding it up to a bound.
const BOUND_GUARD: f64 = 1e-6;

/// A part's solution: its chosen sets (local indices), its lower bound, whether proven, and
/// the multipliers of the best Lagrangian value found (one per element of the part).
pub(super) struct Solved {
    pub(super) chosen: Vec<usize>,
    pub(super) bound: usize,
    pub(super) optimal: bool,
    pub(super) lambda: Vec<f64>,
}

/// The Lagrangian value `L(λ)`, and into `reduced` each set's reduced cost `1 − Σ_{e∈s} λ_e`.
pub(super) fn lagrangian(sys: &System, lambda: &[f64], reduced: &mut [f64]) -> f64 {
    let mut value: f64 = lambda.iter().sum();
    for (s, r) in reduced.iter_mut().enumerate() {
        *r = 1.0 - sys.of(s).iter().map(|&e| lambda[e as usize]).sum::<f64>();
        if *r < 0.0 {
            value += *r;
        }
    }
    value
}

/// The bound a Lagrangian value gives: `⌈value⌉`, less [`BOUND_GUARD`], at least 1.
pub(super) fn bound_of(value: f64) -> usize {
    (value - BOUND_GUARD).ceil().max(1.0) as usize
}

/// One subgradient step from `lambda` (whose value is `value` and reduced costs `reduced`)
/// towards the multipliers of an upper bound `upper`, scaled by `step`; `false` when the
/// subgradient is zero (λ is optimal).
pub(super) fn subgradient_step(
    sys: &System,
    lambda: &mut [f64],
    reduced: &[f64],
    value: f64,
    upper: usize,
    step: f64,
) -> bool {
    // The subgradient: 1 less how often each element is covered by the negative sets.
    let mut count = vec![0i64; lambda.len()];
    for (s, &r) in reduced.iter().enumerate() {
        if r < 0.0 {
            for &e in sys.of(s) {
                count[e as usize] += 1;
            }
        }
    }
    let g: Vec<f64> = count
        .iter()
        .zip(lambda.iter())
        .map(|(&c, &l)| {
            let g = 1.0 - c as f64;
            // A multiplier at zero that would go negative stays put (Beasley 1990).
            if l <= 0.0 && g < 0.0 {
                0.0
            } else {
                g
            }
        })
        .collect();
    let norm: f64 = g.iter().map(|g| g * g).sum();
    if norm == 0.0 {
        // The negative sets cover every element exactly once.
        return false;
    }
    let t = step * (1.05 * upper as f64 - value).max(1e-3) / norm;
    for (l, g) in lambda.iter_mut().zip(&g) {
        *l = (*l + t * g).max(0.0);
    }
    true
}

/// Solve one part (`elements` ascending, the sets' elements among them).
pub(super) fn solve_part(sets: &[CandidateSet<'_>], elements: &[u32], effort: Effort) -> Solved {
    let sys = System::new(sets, elements);
    let m = sys.len();
    let local: Vec<CandidateSet<'_>> = (0..sys.sets())
        .map(|s| CandidateSet {
            elements: sys.of(s),
            cost: sys.cost(s),
        })
        .collect();
    let mut best = improve(&sys, greedy(m, &local));
    // λ starts at the least 1/|s| over each element's holders (Beasley 1990).
    let mut lambda: Vec<f64> = (0..m)
        .map(|e| {
            sys.holding(e)
                .iter()
                .map(|&s| 1.0 / sys.of(s as usize).len() as f64)
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let mut best_lambda = lambda.clone();
    let mut bound = 1usize;
    if best.len() <= bound {
        return Solved {
            chosen: best,
            bound,
            optimal: true,
            lambda: best_lambda,
        };
    }
    let mut reduced = vec![0.0; sys.sets()];
    let mut step = 2.0;
    let mut best_value = f64::NEG_INFINITY;
    let mut since_better = 0;
    // The multipliers' covers cost a heap pass over the part each (about ten element visits
    // per element held): [`Effort::covers`] of them, fewer where a tenth of the work does not
    // pay for that many, three at least.
    let nnz = sys.nnz().max(1);
    let steps = (effort.work / nnz).clamp(effort.min_steps, effort.steps);
    let covers = (effort.work / (10 * nnz)).clamp(3, effort.covers.max(3));
    let every = steps.div_ceil(covers).max(1);
    for k in 0..steps {
        let value = lagrangian(&sys, &lambda, &mut reduced);
        if value > best_value + 1e-9 {
            best_value = value;
            since_better = 0;
            bound = bound.max(bound_of(value));
            best_lambda.copy_from_slice(&lambda);
        } else {
            since_better += 1;
            if since_better >= 20 {
                step /= 2.0;
                since_better = 0;
            }
        }
        if k % every == 0 {
            let proposed = improve(&sys, from_multipliers(&sys, &lambda));
            if better(&sys, &proposed, &best) {
                best = proposed;
            }
        }
        if best.len() <= bound || step < 1e-4 {
            break;
        }
        if !subgradient_step(&sys, &mut lambda, &reduced, value, best.len(), step) {
            break;
        }
    }
    if best.len() > bound {
        best = improve(
            &sys,
            row_weighting(
                &sys,
                best,
                bound,
                effort.search_steps + effort.search_per_element * m,
            ),
        );
    }
    Solved {
        optimal: best.len() <= bound,
        chosen: best,
        bound,
        lambda: best_lambda,
    }
}

/// Whether cover `a` beats cover `b`: fewer sets, then less total cost.
fn better(sys: &System, a: &[usize], b: &[usize]) -> bool {
    let cost = |c: &[usize]| c.iter().map(|&s| sys.cost(s)).sum::<f64>();
    a.len() < b.len() || (a.len() == b.len() && cost(a) < cost(b))
}

/// The cover the multipliers propose (the greedy of Caprara, Fischetti and Toth 1999): while
/// an element is open, take the set of the least score, where a set's reduced cost over the
/// open elements it holds, `γ = 1 − Σ λ_e`, and their number `μ` give the score `γ / μ` if
/// `γ > 0`, else `γ · μ` (then the cost, then the index).
fn from_multipliers(sys: &System, lambda: &[f64]) -> Vec<usize> {
    let mut open = vec![true; sys.len()];
    let mut left = sys.len();
    let mut mu: Vec<u32> = (0..sys.sets()).map(|s| sys.of(s).len() as u32).collect();
    let mut gamma: Vec<f64> = (0..sys.sets())
        .map(|s| 1.0 - sys.of(s).iter().map(|&e| lambda[e as usize]).sum::<f64>())
        .collect();
    let score = |g: f64, m: u32| {
        if g > 0.0 {
            g / m as f64
        } else {
            g * m as f64
        }
    };
    // Covering elements only raises a set's score (γ grows, μ shrinks), so a lazy heap
    // serves: an entry whose score is stale is scored anew and pushed back.
    let key =
        |s: usize, g: f64, m: u32| Reverse((order::key(score(g, m)), order::key(sys.cost(s)), s));
    let mut heap: BinaryHeap<_> = (0..sys.sets()).map(|s| key(s, gamma[s], mu[s])).collect();
    let mut chosen = Vec::new();
    while left > 0 {
        let Reverse((stored, _, s)) = heap.pop().expect("an open element has a holder");
        if mu[s] == 0 {
            continue;
        }
        if order::key(score(gamma[s], mu[s])) != stored {
            heap.push(key(s, gamma[s], mu[s]));
            continue;
        }
        chosen.push(s);
        for &e in sys.of(s) {
            let e = e as usize;
            if std::mem::replace(&mut open[e], false) {
                left -= 1;
                for &h in sys.holding(e) {
                    mu[h as usize] -= 1;
                    gamma[h as usize] += lambda[e];
                }
            }
        }
    }
    chosen
}

/// Local search on a cover: drop redundant sets (the costliest first), then replace two or
/// more chosen sets by one unchosen set holding every element only they cover, in passes over
/// every such move (the largest first, each checked anew against the cover as it is then),
/// until a pass finds none.
pub(super) fn improve(sys: &System, mut chosen: Vec<usize>) -> Vec<usize> {
    let mut count = vec![0u32; sys.len()];
    for &s in &chosen {
        for &e in sys.of(s) {
            count[e as usize] += 1;
        }
    }
    drop_redundant(sys, &mut chosen, &mut count);
    let mut in_cover = vec![false; sys.sets()];
    for &s in &chosen {
        in_cover[s] = true;
    }
    let mut scratch = vec![0u32; sys.len()];
    loop {
        let mut moved = false;
        for (h, group) in moves(sys, &chosen, &count, &in_cover) {
            if in_cover[h] {
                continue;
            }
            let mut gone: Vec<usize> = group.into_iter().filter(|&g| in_cover[g]).collect();
            // Shed sets until h holds every element that only the rest cover.
            while gone.len() >= 2 && !replaces(sys, &gone, h, &count, &mut scratch) {
                gone.pop();
            }
            if gone.len() < 2 {
                continue;
            }
            for &g in &gone {
                in_cover[g] = false;
                for &e in sys.of(g) {
                    count[e as usize] -= 1;
                }
            }
            in_cover[h] = true;
            for &e in sys.of(h) {
                count[e as usize] += 1;
            }
            moved = true;
        }
        if !moved {
            break;
        }
        chosen = (0..sys.sets()).filter(|&s| in_cover[s]).collect();
        drop_redundant(sys, &mut chosen, &mut count);
        in_cover.iter_mut().for_each(|x| *x = false);
        for &s in &chosen {
            in_cover[s] = true;
        }
    }
    chosen.sort_unstable();
    chosen
}

/// Drop chosen sets all of whose elements other chosen sets cover, costliest first.
fn drop_redundant(sys: &System, chosen: &mut Vec<usize>, count: &mut [u32]) {
    let mut order = chosen.clone();
    order.sort_by(|&a, &b| sys.cost(b).total_cmp(&sys.cost(a)).then(b.cmp(&a)));
    let mut dropped = Vec::new();
    for s in order {
        if sys.of(s).iter().all(|&e| count[e as usize] > 1) {
            for &e in sys.of(s) {
                count[e as usize] -= 1;
            }
            dropped.push(s);
        }
    }
    chosen.retain(|c| !dropped.contains(c));
}

/// Every unchosen set that holds the own elements (those no other chosen set covers) of two or
/// more chosen sets, with those sets: the most sets first, then the cheapest, then the first.
fn moves(
    sys: &System,
    chosen: &[usize],
    count: &[u32],
    in_cover: &[bool],
) -> Vec<(usize, Vec<usize>)> {
    // (h, s): unchosen h holds every element that chosen s alone covers.
    let mut holds_own: Vec<(u32, u32)> = Vec::new();
    for &s in chosen {
        let own: Vec<u32> = sys
            .of(s)
            .iter()
            .copied()
            .filter(|&e| count[e as usize] == 1)
            .collect();
        let Some(&first) = own.first() else { continue };
        for &h in sys.holding(first as usize) {
            if !in_cover[h as usize]
                && own
                    .iter()
                    .all(|e| sys.of(h as usize).binary_search(e).is_ok())
            {
                holds_own.push((h, s as u32));
            }
        }
    }
    holds_own.sort_unstable();
    let mut moves: Vec<(usize, Vec<usize>)> = holds_own
        .chunk_by(|a, b| a.0 == b.0)
        .filter(|group| group.len() >= 2)
        .map(|group| {
            let h = group[0].0 as usize;
            (h, group.iter().map(|&(_, s)| s as usize).collect())
        })
        .collect();
    moves.sort_by(|a, b| {
        b.1.len()
            .cmp(&a.1.len())
            .then(sys.cost(a.0).total_cmp(&sys.cost(b.0)))
            .then(a.0.cmp(&b.0))
    });
    moves
}

/// Whether set `h` holds every element that only the chosen sets `gone` cover.
fn replaces(sys: &System, gone: &[usize], h: usize, count: &[u32], scratch: &mut [u32]) -> bool {
    for &g in gone {
        for &e in sys.of(g) {
            scratch[e as usize] += 1;
        }
    }
    let ok = gone.iter().all(|&g| {
        sys.of(g).iter().all(|&e| {
            count[e as usize] > scratch[e as usize] || sys.of(h).binary_search(&e).is_ok()
        })
    });
    for &g in gone {
        for &e in sys.of(g) {
            scratch[e as usize] = 0;
        }
    }
    ok
}
