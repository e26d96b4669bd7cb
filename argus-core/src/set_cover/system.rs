//! A part of a set system as compressed rows over its own element indices, with the
//! element → holders index: what the Lagrangian search, the local search and the windows
//! work on.

use super::{CandidateSet, Holders};

/// The sets of one part as compressed rows over local element indices.
pub(crate) struct System {
    /// Set `s` holds `elements[start[s]..start[s + 1]]`.
    start: Vec<usize>,
    elements: Vec<u32>,
    /// Element → the sets holding it.
    holders: Holders,
    cost: Vec<f64>,
}

impl System {
    pub(crate) fn new(sets: &[CandidateSet<'_>], elements: &[u32]) -> System {
        let local = |e: u32| elements.binary_search(&e).expect("an element of the part") as u32;
        let mut start = vec![0];
        let mut flat = Vec::new();
        for s in sets {
            let from = flat.len();
            flat.extend(s.elements.iter().map(|&e| local(e)));
            // Sorted, for membership by binary search.
            flat[from..].sort_unstable();
            start.push(flat.len());
        }
        let rows = (0..sets.len()).map(|s| &flat[start[s]..start[s + 1]]);
        let holders = Holders::new(elements.len(), rows);
        System {
            start,
            elements: flat,
            holders,
            cost: sets.iter().map(|s| s.cost).collect(),
        }
    }

    pub(crate) fn sets(&self) -> usize {
        self.start.len() - 1
    }

    pub(crate) fn len(&self) -> usize {
        self.holders.start.len() - 1
    }

    pub(crate) fn of(&self, s: usize) -> &[u32] {
        &self.elements[self.start[s]..self.start[s + 1]]
    }

    pub(crate) fn holding(&self, e: usize) -> &[u32] {
        self.holders.of(e)
    }

    /// Elements held over all sets.
    pub(crate) fn nnz(&self) -> usize {
        self.elements.len()
    }

    pub(crate) fn cost(&self, s: usize) -> f64 {
        self.cost[s]
    }
}
