//! The assignment problem: give each of `n` agents a distinct one of `m` tasks so that the
//! total cost is least — the Hungarian (Kuhn–Munkres) algorithm, O(max(n, m)³), from the
//! `pathfinding` crate. The fleet uses it for handover: when the plan changes, drones are
//! matched to the new configurations with the least total travel.

/// Costs are rounded to this fraction of a unit before matching (the algorithm needs exact
/// arithmetic): two assignments whose totals differ by less are equally good.
pub const COST_RESOLUTION: f64 = 1e-6;

/// Why costs cannot be matched.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssignError {
    /// A cost is negative, not finite, or too large to round to [`COST_RESOLUTION`].
    #[error("cost [{row}][{column}] is {value}: expected a finite value in [0, 1e9]")]
    BadCost {
        /// Row (agent).
        row: usize,
        /// Column (task).
        column: usize,
        /// The cost.
        value: f64,
    },
    /// Rows of different lengths.
    #[error("row {row} has {len} costs, row 0 has {expected}")]
    Ragged {
        /// The row.
        row: usize,
        /// Its length.
        len: usize,
        /// Row 0's length.
        expected: usize,
    },
}

/// For `costs[agent][task]`, the task of each agent, all distinct, with the least total cost.
/// With more agents than tasks, the agents left without one get `None`. Ties go the same way
/// every time.
///
/// ```
/// // Two drones, three configurations: each drone takes the one nearest it.
/// let costs = vec![vec![4.0, 1.0, 9.0], vec![1.5, 2.0, 8.0]];
/// assert_eq!(argus_mtsp::assign(&costs).unwrap(), vec![Some(1), Some(0)]);
/// // Three drones, one configuration: the cheapest drone takes it.
/// let costs = vec![vec![3.0], vec![1.0], vec![2.0]];
/// assert_eq!(argus_mtsp::assign(&costs).unwrap(), vec![None, Some(0), None]);
/// ```
pub fn assign(costs: &[Vec<f64>]) -> Result<Vec<Option<usize>>, AssignError> {
    let rows = costs.len();
    let columns = costs.first().map_or(0, Vec::len);
    let mut scaled = Vec::with_capacity(rows * columns);
    for (row, r) in costs.iter().enumerate() {
        if r.len() != columns {
            return Err(AssignError::Ragged {
                row,
                len: r.len(),
                expected: columns,
            });
        }
        for (column, &value) in r.iter().enumerate() {
            if !(0.0..=1e9).contains(&value) {
                return Err(AssignError::BadCost { row, column, value });
            }
            scaled.push((value / COST_RESOLUTION).round() as i64);
        }
    }
    if rows == 0 || columns == 0 {
        return Ok(vec![None; rows]);
    }
    let matrix = pathfinding::matrix::Matrix::from_vec(rows, columns, scaled)
        .expect("rows × columns values");
    if rows <= columns {
        let (_, to) = pathfinding::kuhn_munkres::kuhn_munkres_min(&matrix);
        Ok(to.into_iter().map(Some).collect())
    } else {
        let (_, to) = pathfinding::kuhn_munkres::kuhn_munkres_min(&matrix.transposed());
        let mut of = vec![None; rows];
        for (task, agent) in to.into_iter().enumerate() {
            of[agent] = Some(task);
        }
        Ok(of)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The least total over every injective assignment, by brute force.
    fn brute(costs: &[Vec<f64>]) -> f64 {
        fn go(costs: &[Vec<f64>], row: usize, used: &mut Vec<bool>, free: usize) -> f64 {
            if row == costs.len() {
                return 0.0;
            }
            let columns = used.len();
            let mut best = f64::INFINITY;
            // A row may go without only when there are more rows left than free columns.
            if costs.len() - row > free {
                best = go(costs, row + 1, used, free);
            }
            for c in 0..columns {
                if !used[c] {
                    used[c] = true;
                    best = best.min(costs[row][c] + go(costs, row + 1, used, free - 1));
                    used[c] = false;
                }
            }
            best
        }
        let columns = costs[0].len();
        go(costs, 0, &mut vec![false; columns], columns)
    }

    #[test]
    fn matches_brute_force_on_random_rectangles() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for _ in 0..300 {
            let (n, m) = (rng.random_range(1..7), rng.random_range(1..7));
            let costs: Vec<Vec<f64>> = (0..n)
                .map(|_| (0..m).map(|_| rng.random_range(0.0..100.0)).collect())
                .collect();
            let of = assign(&costs).unwrap();
            let mut seen = vec![false; m];
            let mut total = 0.0;
            for (r, c) in of.iter().enumerate() {
                if let Some(c) = *c {
                    assert!(!std::mem::replace(&mut seen[c], true), "task {c} twice");
                    total += costs[r][c];
                }
            }
            assert_eq!(of.iter().flatten().count(), n.min(m));
            assert!((total - brute(&costs)).abs() < 1e-4, "{costs:?}");
        }
    }

    #[test]
    fn bad_costs_are_refused() {
        assert!(matches!(
            assign(&[vec![1.0, f64::NAN]]),
            Err(AssignError::BadCost { column: 1, .. })
        ));
        assert!(matches!(
            assign(&[vec![1.0], vec![1.0, 2.0]]),
            Err(AssignError::Ragged { row: 1, .. })
        ));
        assert_eq!(assign(&[]).unwrap(), Vec::<Option<usize>>::new());
    }
}
