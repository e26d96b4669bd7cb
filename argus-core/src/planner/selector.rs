//! How the cameras are chosen from the configurations ([`Selector`]): greedy, the
//! near-optimal search (large set systems in windows of the plane, [`windows`]) or the exact
//! optimum.

use super::PlanError;
use crate::set_cover::{exact, near_optimal_in_windows, CandidateSet, Effort};
use glam::DVec2;
use std::str::FromStr;

/// How the configurations are chosen from.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Selector {
    /// Greedy set cover with the deviation tie-break (paper §6.3).
    Greedy,
    /// The default: Lagrangian relaxation and local search from greedy
    /// ([`crate::set_cover::near_optimal`]), with a lower bound; never more sets than greedy.
    /// Its effort is counted in steps, so the plan is the same on any machine.
    #[default]
    NearOptimal,
    /// The optimum cover ([`crate::set_cover::exact`]), within a time limit in seconds.
    Exact {
        /// Seconds; `None` waits for the proof.
        time_limit: Option<f64>,
    },
}

impl FromStr for Selector {
    type Err = crate::names::UnknownName;

    /// `near-optimal`, `greedy` or `exact` (without a time limit: the planner sets it, see
    /// [`Selector::resolve`]).
    ///
    /// ```
    /// use argus_core::planner::Selector;
    /// assert_eq!("greedy".parse(), Ok(Selector::Greedy));
    /// assert_eq!("exact".parse(), Ok(Selector::Exact { time_limit: None }));
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "near-optimal" => Ok(Selector::NearOptimal),
            "greedy" => Ok(Selector::Greedy),
            "exact" => Ok(Selector::Exact { time_limit: None }),
            other => Err(crate::names::UnknownName::new(
                "selection",
                other,
                "one of: near-optimal, greedy, exact",
            )),
        }
    }
}

/// The sets a [`Selector`] chose, and for the optimum the LP bound and whether it is proven (the
/// plan's `stats.lower_bound` and `stats.optimal`).
pub type Selection = (Vec<usize>, Option<usize>, Option<bool>);

impl Selector {
    /// The selector a planner runs: the integer program within `time_limit` when this one or
    /// the method (`exact`: `--method exact`, `slice-exact`) asks for the optimum, else this
    /// one.
    ///
    /// ```
    /// use argus_core::planner::Selector;
    /// let exact = Selector::Exact { time_limit: Some(5.0) };
    /// assert_eq!(Selector::Greedy.resolve(true, Some(5.0)), exact);
    /// assert_eq!(Selector::Exact { time_limit: None }.resolve(false, Some(5.0)), exact);
    /// assert_eq!(Selector::NearOptimal.resolve(false, Some(5.0)), Selector::NearOptimal);
    /// ```
    pub fn resolve(self, exact: bool, time_limit: Option<f64>) -> Selector {
        match (exact, self) {
            (true, _) | (_, Selector::Exact { .. }) => Selector::Exact { time_limit },
            (_, selector) => selector,
        }
    }

    /// Choose from `sets` over `universe` elements: `greedy()` for [`Selector::Greedy`] (each
    /// planner has its own), the Lagrangian search for [`Selector::NearOptimal`] (or `greedy()`'s
    /// cover where that has fewer sets; large parts solved in the elements' `window`s, see
    /// [`windows`]), the integer program for [`Selector::Exact`].
    ///
    /// ```
    /// use argus_core::planner::Selector;
    /// use argus_core::set_cover::{greedy, CandidateSet};
    /// let sets = [&[0, 1][..], &[1, 2], &[0], &[2]].map(|e| CandidateSet { elements: e, cost: 0.0 });
    /// let exact = Selector::Exact { time_limit: None };
    /// let (chosen, bound, optimal) = exact.choose(3, &sets, &[], || greedy(3, &sets)).unwrap();
    /// assert_eq!((chosen.len(), bound, optimal), (2, Some(2), Some(true)));
    /// let (chosen, bound, _) = Selector::Greedy.choose(3, &sets, &[], || greedy(3, &sets)).unwrap();
    /// assert_eq!((chosen.len(), bound), (2, None));
    /// let near = Selector::NearOptimal.choose(3, &sets, &[], || greedy(3, &sets)).unwrap();
    /// assert_eq!((near.0.len(), near.1, near.2), (2, Some(2), Some(true)));
    /// ```
    pub fn choose(
        self,
        universe: usize,
        sets: &[CandidateSet<'_>],
        window: &[u32],
        greedy: impl FnOnce() -> Vec<usize> + Send,
    ) -> Result<Selection, PlanError> {
        match self {
            Selector::Greedy => Ok((greedy(), None, None)),
            Selector::NearOptimal => {
                // Greedy, one thread, beside the search.
                let (near, plain) = rayon::join(
                    || near_optimal_in_windows(universe, sets, Effort::default(), window),
                    greedy,
                );
                let chosen = if plain.len() < near.chosen.len() {
                    plain
                } else {
                    near.chosen
                };
                let optimal = chosen.len() <= near.lower_bound;
                Ok((chosen, Some(near.lower_bound), Some(optimal)))
            }
            Selector::Exact { time_limit } => {
                let best = exact(universe, sets, time_limit)
                    .map_err(|e| PlanError::Solver(e.to_string()))?;
                Ok((best.chosen, Some(best.lower_bound), Some(best.optimal)))
            }
        }
    }
}

/// Targets per window, on average, when a large set system is solved window by window.
pub const WINDOW_TARGETS: usize = 400;

/// The window of each point for [`crate::set_cover::near_optimal_in_windows`]: square tiles of
/// the points' bounding box, sized to hold [`WINDOW_TARGETS`] points on average, numbered row
/// by row.
///
/// ```
/// use argus_core::planner::windows;
/// use glam::DVec2;
/// let points: Vec<DVec2> = (0..1600).map(|k| DVec2::new((k % 40) as f64, (k / 40) as f64)).collect();
/// let w = windows(&points);
/// assert_eq!(w.iter().max(), Some(&3)); // four tiles of 20 × 20 points
/// assert_eq!((w[0], w[39], w[1599]), (0, 1, 3));
/// ```
pub fn windows(points: &[DVec2]) -> Vec<u32> {
    let (lo, hi) = points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    let extent = (hi - lo).max(DVec2::splat(1e-9));
    let tiles = (points.len() as f64 / WINDOW_TARGETS as f64).max(1.0);
    let side = (extent.x * extent.y / tiles).sqrt().max(1e-9);
    let columns = (extent.x / side).ceil().max(1.0) as u32;
    let rows = (extent.y / side).ceil().max(1.0) as u32;
    points
        .iter()
        .map(|&p| {
            let cell = ((p - lo) / side).floor();
            let (c, r) = (cell.x as u32, cell.y as u32);
            r.min(rows - 1) * columns + c.min(columns - 1)
        })
        .collect()
}
