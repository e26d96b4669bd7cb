//! Configurations kept in bulk: their cover sets in one buffer instead of a vector each, so that
//! a planner sweeping thousands of locations allocates per batch, not per configuration.

use super::Configuration;
use glam::DVec2;

/// Configurations in the order they were found, cover sets stored back to back.
///
/// ```
/// use argus_core::sweep::{Found, HeadingRule, SweepScratch};
/// use argus_core::{Camera, Coverage, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
///     ..Scenario::new("one", Camera::new_deg(90.0, 5.0))
/// };
/// let coverage = Coverage::new(&s);
/// let mut found = Found::default();
/// let mut scratch = SweepScratch::default();
/// for x in [0.0, 0.5, 1.0] {
///     found.sweep(&coverage, DVec2::new(x, 2.0), HeadingRule::F1, &mut scratch);
/// }
/// assert_eq!(found.len(), 3);
/// assert_eq!(found.covers(1), [0]);
/// assert_eq!(found.configuration(1).position, DVec2::new(0.5, 2.0));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Found {
    pub(super) heads: Vec<Head>,
    pub(super) covers: Vec<u32>,
}

/// One configuration but its cover set, which is `covers[start..start + len]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Head {
    pub(super) position: DVec2,
    pub(super) heading_deg: f64,
    pub(super) deviation: f64,
    pub(super) start: u32,
    pub(super) len: u32,
}

impl Found {
    /// How many configurations.
    pub fn len(&self) -> usize {
        self.heads.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.heads.is_empty()
    }

    /// The targets configuration `k` covers, ascending.
    pub fn covers(&self, k: usize) -> &[u32] {
        let h = &self.heads[k];
        &self.covers[h.start as usize..(h.start + h.len) as usize]
    }

    /// Configuration `k`'s total deviation f1, radians.
    pub fn deviation(&self, k: usize) -> f64 {
        self.heads[k].deviation
    }

    /// Configuration `k`'s location.
    pub fn position(&self, k: usize) -> DVec2 {
        self.heads[k].position
    }

    /// Configuration `k`'s heading in degrees, as written to plan files.
    pub fn heading_deg(&self, k: usize) -> f64 {
        self.heads[k].heading_deg
    }

    /// Configuration `k` on its own.
    pub fn configuration(&self, k: usize) -> Configuration {
        let h = &self.heads[k];
        Configuration {
            position: h.position,
            heading_deg: h.heading_deg,
            covers: self.covers(k).to_vec(),
            deviation: h.deviation,
        }
    }

    /// Forget every configuration from the `k`-th on, and their cover sets.
    pub(super) fn truncate(&mut self, k: usize) {
        if let Some(h) = self.heads.get(k) {
            self.covers.truncate(h.start as usize);
        }
        self.heads.truncate(k);
    }
}
