//! The planner's configurations after the sweep: the runs its rayon jobs filled, addressed in
//! candidate order, and the deduplication of their cover sets.

use crate::sweep::{Configuration, Found};
use rayon::prelude::*;
use rustc_hash::FxHasher;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hash, Hasher};

/// Indices of the configurations kept for selection, ascending: of those with identical cover
/// sets, the one with the least deviation (the earliest on ties).
///
/// Identical sets have identical hashes, so the configurations are split by a few bits of their
/// hash into parts deduplicated apart, in parallel; which are kept does not depend on the split.
pub(super) fn distinct_cover_sets(configurations: &Swept) -> Vec<usize> {
    /// How many parts, and where in the hash the part is read: bits the hash table uses
    /// neither for its buckets (the lowest) nor for its tags (the highest seven).
    const PARTS: usize = 16;
    const PART_SHIFT: u32 = 40;
    let n = configurations.len();
    let entries: Vec<(CoverKey<'_>, f64)> = configurations
        .runs
        .par_iter()
        .flat_map_iter(|run| {
            (0..run.len()).map(|k| {
                let covers = run.covers(k);
                let mut h = FxHasher::default();
                covers.hash(&mut h);
                let hash = h.finish();
                (CoverKey { hash, covers }, run.deviation(k))
            })
        })
        .collect();
    // The configurations of each part, ascending, one part after the other (a counting sort).
    let part_of = |key: &CoverKey<'_>| (key.hash >> PART_SHIFT) as usize & (PARTS - 1);
    let mut bounds = [0usize; PARTS + 1];
    for (key, _) in &entries {
        bounds[part_of(key) + 1] += 1;
    }
    for p in 0..PARTS {
        bounds[p + 1] += bounds[p];
    }
    let mut by_part = vec![0u32; n];
    let mut next = bounds;
    for (k, (key, _)) in entries.iter().enumerate() {
        let p = part_of(key);
        by_part[next[p]] = k as u32;
        next[p] += 1;
    }
    let kept: Vec<Vec<usize>> = (0..PARTS)
        .into_par_iter()
        .map(|part| {
            let mine = &by_part[bounds[part]..bounds[part + 1]];
            // Per cover set of this part, the least deviation found and where.
            let mut best: HashMap<&CoverKey<'_>, (f64, usize), BuildHasherDefault<Prehashed>> =
                HashMap::with_capacity_and_hasher(mine.len(), Default::default());
            for &k in mine {
                let (key, deviation) = &entries[k as usize];
                best.entry(key)
                    .and_modify(|kept| {
                        if *deviation < kept.0 {
                            *kept = (*deviation, k as usize);
                        }
                    })
                    .or_insert((*deviation, k as usize));
            }
            best.into_values().map(|(_, k)| k).collect()
        })
        .collect();
    // Ascending without a sort: mark, then read the marks in order.
    let mut marks = vec![false; n];
    for &k in kept.iter().flatten() {
        marks[k] = true;
    }
    (0..n).filter(|&k| marks[k]).collect()
}

/// The configurations of every candidate, in candidate order: the runs the sweep's rayon jobs
/// filled, one after the other, addressed by a single index.
pub(super) struct Swept {
    runs: Vec<Found>,
    /// Index of each run's first configuration.
    starts: Vec<usize>,
    len: usize,
}

impl Swept {
    pub(super) fn new(runs: impl Iterator<Item = Found>) -> Self {
        let runs: Vec<Found> = runs.filter(|r| !r.is_empty()).collect();
        let mut starts = Vec::with_capacity(runs.len());
        let mut len = 0;
        for r in &runs {
            starts.push(len);
            len += r.len();
        }
        Swept { runs, starts, len }
    }

    pub(super) fn len(&self) -> usize {
        self.len
    }

    /// The run holding configuration `i`, and its place there.
    pub(super) fn locate(&self, i: usize) -> (&Found, usize) {
        let r = self.starts.partition_point(|&s| s <= i) - 1;
        (&self.runs[r], i - self.starts[r])
    }

    pub(super) fn covers(&self, i: usize) -> &[u32] {
        let (run, k) = self.locate(i);
        run.covers(k)
    }

    pub(super) fn deviation(&self, i: usize) -> f64 {
        let (run, k) = self.locate(i);
        run.deviation(k)
    }

    pub(super) fn configuration(&self, i: usize) -> Configuration {
        let (run, k) = self.locate(i);
        run.configuration(k)
    }
}

/// A cover set with its hash, computed beforehand.
#[derive(PartialEq, Eq)]
struct CoverKey<'a> {
    hash: u64,
    covers: &'a [u32],
}

impl Hash for CoverKey<'_> {
    fn hash<H: Hasher>(&self, state: &mut H) {
        state.write_u64(self.hash);
    }
}

/// The hasher of [`CoverKey`]s: passes their precomputed hash through.
#[derive(Default)]
struct Prehashed(u64);

impl Hasher for Prehashed {
    fn write(&mut self, bytes: &[u8]) {
        // Only `write_u64` is used by `CoverKey`; anything else is folded in, never lost.
        for &b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(b);
        }
    }

    fn write_u64(&mut self, n: u64) {
        self.0 = n;
    }

    fn finish(&self) -> u64 {
        self.0
    }
}
