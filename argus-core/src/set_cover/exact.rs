//! The optimum set cover, as an integer program (beyond the paper).
//!
//! Minimise `Σ x_s` over binary `x_s`, one per set, subject to `Σ_{s ∋ e} x_s ≥ 1` for every
//! element some set covers. Before solving, sets contained in another set are removed (an
//! optimum never needs them). The greedy cover is the solver's starting incumbent, and the LP
//! relaxation (every `x_s ∈ [0, 1]`), rounded up, is a lower bound that proves the greedy
//! optimal outright when the two meet. The solver is microlp through `good_lp` (pure Rust,
//! branch and bound on the dual simplex): no C++ toolchain needed.
//!
//! Determinism: the model is built in a fixed order, so a solve that finishes within its time
//! limit gives the same cover every run; one cut short by the limit depends on the machine's
//! speed (and says so: `optimal: false`).

use super::dominance::undominated;
use super::{greedy, CandidateSet};
#[cfg(feature = "highs")]
use good_lp::highs as solver;
#[cfg(not(feature = "highs"))]
use good_lp::microlp as solver;
use good_lp::{
    constraint, variable, variables, Expression, ResolutionError, Solution, SolutionStatus,
    SolverModel, Variable, WithInitialSolution, WithTimeLimit,
};

/// The integer programming solver compiled in: `"microlp"`, or `"HiGHS"` with the cargo
/// feature `highs`.
pub const SOLVER: &str = if cfg!(feature = "highs") {
    "HiGHS"
} else {
    "microlp"
};

/// The result of [`exact`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExactCover {
    /// Indices of the chosen sets, in greedy order among themselves.
    pub chosen: Vec<usize>,
    /// A proven lower bound on the number of sets of any cover (the LP relaxation, rounded
    /// up).
    pub lower_bound: usize,
    /// Whether `chosen` is proven optimal.
    pub optimal: bool,
}

/// Why the integer program could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("set cover solver: {0}")]
pub struct ExactError(String);

/// The fewest sets covering every coverable element of `0..universe` (elements no set covers
/// stay uncovered), within `time_limit` seconds if given; costs are ignored except to order
/// the result.
///
/// ```
/// use argus_core::set_cover::{exact, greedy, CandidateSet};
/// // Greedy takes the 8-element set first and then needs two more; two sets suffice.
/// let sets = [
///     CandidateSet { elements: &[0, 1, 2, 3, 4, 5], cost: 0.0 },
///     CandidateSet { elements: &[6, 7, 8, 9, 10, 11], cost: 0.0 },
///     CandidateSet { elements: &[0, 1, 2, 3, 6, 7, 8, 9], cost: 0.0 },
///     CandidateSet { elements: &[4, 5, 10], cost: 0.0 },
/// ];
/// assert_eq!(greedy(12, &sets).len(), 3);
/// let best = exact(12, &sets, None).unwrap();
/// assert_eq!(best.chosen.len(), 2);
/// assert!(best.optimal && best.lower_bound == 2);
/// ```
pub fn exact(
    universe: usize,
    sets: &[CandidateSet<'_>],
    time_limit: Option<f64>,
) -> Result<ExactCover, ExactError> {
    let nonempty: Vec<usize> = (0..sets.len())
        .filter(|&i| !sets[i].elements.is_empty())
        .collect();
    let kept = undominated(sets, &nonempty, universe);
    let kept_sets: Vec<CandidateSet<'_>> = kept.iter().map(|&i| sets[i]).collect();
    let incumbent = greedy(universe, &kept_sets);
    let mut rows: Vec<Vec<usize>> = vec![Vec::new(); universe];
    for (k, s) in kept_sets.iter().enumerate() {
        for &e in s.elements {
            rows[e as usize].push(k);
        }
    }
    rows.retain(|r| !r.is_empty());
    let finish = |chosen: Vec<usize>, lower_bound: usize, optimal: bool| {
        let subset: Vec<CandidateSet<'_>> = chosen.iter().map(|&k| kept_sets[k]).collect();
        let chosen = greedy(universe, &subset)
            .into_iter()
            .map(|g| kept[chosen[g]])
            .collect();
        ExactCover {
            chosen,
            lower_bound,
            optimal,
        }
    };
    if rows.is_empty() {
        return Ok(finish(Vec::new(), 0, true));
    }

    let lp = solve(kept.len(), &rows, false, None, None)?;
    let lower_bound = (lp.0.iter().sum::<f64>() - 1e-6).ceil().max(1.0) as usize;
    if incumbent.len() <= lower_bound {
        return Ok(finish(incumbent, lower_bound, true));
    }
    let (values, optimal) = match solve(kept.len(), &rows, true, Some(&incumbent), time_limit) {
        Ok(solved) => solved,
        // Out of time before the solver had a cover of its own: the greedy one stands.
        Err(_) if time_limit.is_some() => {
            let optimal = incumbent.len() <= lower_bound;
            return Ok(finish(incumbent, lower_bound, optimal));
        }
        Err(e) => return Err(e),
    };
    let chosen: Vec<usize> = (0..kept.len()).filter(|&k| values[k] > 0.5).collect();
    // A solver stopped early may return a worse cover than the greedy one it started from.
    let chosen = if chosen.len() <= incumbent.len() {
        chosen
    } else {
        incumbent
    };
    let optimal = optimal || chosen.len() <= lower_bound;
    Ok(finish(chosen, lower_bound, optimal))
}

/// Solve the covering program over `columns` variables; binary when `integer`, else in
/// `[0, 1]`. Returns the values and whether optimality was proven.
fn solve(
    columns: usize,
    rows: &[Vec<usize>],
    integer: bool,
    start: Option<&[usize]>,
    time_limit: Option<f64>,
) -> Result<(Vec<f64>, bool), ExactError> {
    let mut vars = variables!();
    let x: Vec<Variable> = (0..columns)
        .map(|_| {
            if integer {
                vars.add(variable().binary())
            } else {
                vars.add(variable().min(0.0).max(1.0))
            }
        })
        .collect();
    let objective: Expression = x.iter().sum();
    let mut model = vars.minimise(objective).using(solver);
    for row in rows {
        let lhs: Expression = row.iter().map(|&k| x[k]).sum();
        model = model.with(constraint!(lhs >= 1));
    }
    if let Some(start) = start {
        let mut on = vec![0.0; columns];
        for &k in start {
            on[k] = 1.0;
        }
        model = model.with_initial_solution(x.iter().copied().zip(on));
    }
    if let Some(limit) = time_limit {
        model = model.with_time_limit(limit);
    }
    let solution = model
        .solve()
        .map_err(|e: ResolutionError| ExactError(e.to_string()))?;
    let optimal = matches!(solution.status(), SolutionStatus::Optimal);
    Ok((x.iter().map(|&v| solution.value(v)).collect(), optimal))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::set_cover::testing::{candidate_sets, covered_and_coverable, random_sets};
    use rand::{Rng, SeedableRng};

    /// The optimum by trying every subset, smallest first.
    fn brute_force(universe: usize, sets: &[Vec<u32>]) -> usize {
        let coverable: u64 = sets.iter().flatten().fold(0, |m, &e| m | 1 << e);
        let masks: Vec<u64> = sets
            .iter()
            .map(|s| s.iter().fold(0, |m, &e| m | 1 << e))
            .collect();
        assert!(universe <= 64 && sets.len() <= 16);
        (0u32..1 << sets.len())
            .filter(|pick| {
                (0..sets.len())
                    .filter(|k| pick & (1 << k) != 0)
                    .fold(0, |m, k| m | masks[k])
                    == coverable
            })
            .map(|pick| pick.count_ones() as usize)
            .min()
            .unwrap()
    }

    /// With no time at all, the greedy cover comes back, not an error, and is not called
    /// optimal unless the bound proves it.
    #[test]
    fn a_zero_time_limit_returns_the_greedy_cover() {
        let sets = [
            CandidateSet {
                elements: &[0, 1, 2, 3, 4, 5],
                cost: 0.0,
            },
            CandidateSet {
                elements: &[6, 7, 8, 9, 10, 11],
                cost: 0.0,
            },
            CandidateSet {
                elements: &[0, 1, 2, 3, 6, 7, 8, 9],
                cost: 0.0,
            },
            CandidateSet {
                elements: &[4, 5, 10],
                cost: 0.0,
            },
        ];
        let best = exact(12, &sets, Some(0.0)).unwrap();
        assert!(best.chosen.len() == 3 || best.chosen.len() == 2);
        assert_eq!(best.optimal, best.chosen.len() == best.lower_bound);
    }

    #[test]
    fn matches_brute_force_on_small_systems() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut beaten = 0;
        for _ in 0..150 {
            let universe = rng.random_range(1..20);
            let system = random_sets(&mut rng, universe, 1..14, 1..6, &[0.0]);
            let sets = candidate_sets(&system);
            let owned: Vec<Vec<u32>> = system.iter().map(|s| s.0.clone()).collect();
            let best = exact(universe, &sets, None).unwrap();
            let want = brute_force(universe, &owned);
            assert_eq!(best.chosen.len(), want, "{owned:?}");
            assert!(best.optimal && best.lower_bound <= want);
            let (covered, all) = covered_and_coverable(&system, &best.chosen);
            assert_eq!(covered, all);
            if greedy(universe, &sets).len() > want {
                beaten += 1;
            }
        }
        assert!(
            beaten > 0,
            "no instance where greedy is suboptimal: the test is too easy"
        );
    }
}
