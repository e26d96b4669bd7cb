//! Row-weighting local search for unicost set cover (Gao, Weise and Li 2015, "An efficient
//! local search heuristic with row weighting for the unicost set covering problem"): from a
//! cover, drop a set whenever the cover is complete, and otherwise swap one set out and one in,
//! raising the weight of every element left open so that the search is pushed to cover it.
//!
//! A set's score is what adding it gains (the weight of the open elements it holds) or what
//! dropping it loses (the weight of the elements only it covers, negated). Each step drops the
//! chosen set of the highest score (never the one just added; the oldest on ties) and adds,
//! for a random open element, its holder of the highest score among those configuration
//! checking allows (a set may come back only after one of its neighbours changed; the oldest
//! on ties). The random draws come from a ChaCha8 stream of a fixed seed: the same system and
//! step count give the same cover.

use super::system::System;
use rand::{Rng, SeedableRng};

/// The smallest cover found in `steps` steps from the cover `start`; stops at once at a cover
/// of `bound` sets. `start` must cover every element of `sys`.
pub(super) fn row_weighting(
    sys: &System,
    start: Vec<usize>,
    bound: usize,
    steps: usize,
) -> Vec<usize> {
    let mut search = Search::new(sys, &start);
    let mut best = start;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(SEED);
    let mut last_added = usize::MAX;
    for step in 0..steps {
        while search.open.is_empty() {
            if search.chosen.len() < best.len() {
                best = search.chosen.clone();
                if best.len() <= bound {
                    best.sort_unstable();
                    return best;
                }
            }
            let s = search.to_drop(usize::MAX);
            search.drop(s, step);
        }
        let s = search.to_drop(last_added);
        search.drop(s, step);
        let e = search.open[rng.random_range(0..search.open.len())];
        // When no holder of `e` may come back yet, its best one all the same.
        let h = search.to_add(e).unwrap_or_else(|| search.best_holder(e));
        search.add(h, step);
        last_added = h;
        search.weigh_open();
    }
    if search.open.is_empty() && search.chosen.len() < best.len() {
        best = search.chosen.clone();
    }
    best.sort_unstable();
    best
}

/// The seed of the search's random draws.
const SEED: u64 = 0x5e7_c0be7;

struct Search<'s> {
    sys: &'s System,
    /// The chosen sets, in no order.
    chosen: Vec<usize>,
    in_cover: Vec<bool>,
    /// How many chosen sets hold each element.
    count: Vec<u32>,
    weight: Vec<u64>,
    /// Gain of adding (unchosen) or, negated, loss of dropping (chosen).
    score: Vec<i64>,
    /// Step of each set's last change.
    stamp: Vec<usize>,
    /// Configuration checking: whether a set may be added.
    may_add: Vec<bool>,
    /// The open elements, and each element's place among them.
    open: Vec<usize>,
    place: Vec<usize>,
}

impl<'s> Search<'s> {
    fn new(sys: &'s System, start: &[usize]) -> Self {
        let mut count = vec![0u32; sys.len()];
        let mut in_cover = vec![false; sys.sets()];
        for &s in start {
            in_cover[s] = true;
            for &e in sys.of(s) {
                count[e as usize] += 1;
            }
        }
        let score = (0..sys.sets())
            .map(|s| {
                if in_cover[s] {
                    -(sys
                        .of(s)
                        .iter()
                        .filter(|&&e| count[e as usize] == 1)
                        .count() as i64)
                } else {
                    sys.of(s)
                        .iter()
                        .filter(|&&e| count[e as usize] == 0)
                        .count() as i64
                }
            })
            .collect();
        Search {
            sys,
            chosen: start.to_vec(),
            in_cover,
            count,
            weight: vec![1; sys.len()],
            score,
            stamp: vec![0; sys.sets()],
            may_add: vec![true; sys.sets()],
            open: Vec::new(),
            place: vec![usize::MAX; sys.len()],
        }
    }

    /// The chosen set of the highest score other than `keep`, the oldest on ties.
    fn to_drop(&self, keep: usize) -> usize {
        let pick = self
            .chosen
            .iter()
            .copied()
            .filter(|&s| s != keep)
            .max_by(|&a, &b| {
                self.score[a]
                    .cmp(&self.score[b])
                    .then(self.stamp[b].cmp(&self.stamp[a]))
                    .then(b.cmp(&a))
            });
        pick.unwrap_or(self.chosen[0])
    }

    /// The holder of `e` of the highest score that may be added, the oldest on ties.
    fn to_add(&self, e: usize) -> Option<usize> {
        self.sys
            .holding(e)
            .iter()
            .map(|&h| h as usize)
            .filter(|&h| self.may_add[h])
            .max_by(|&a, &b| self.rank(a, b))
    }

    /// The holder of `e` of the highest score, the oldest on ties.
    fn best_holder(&self, e: usize) -> usize {
        self.sys
            .holding(e)
            .iter()
            .map(|&h| h as usize)
            .max_by(|&a, &b| self.rank(a, b))
            .expect("every element has a holder")
    }

    fn rank(&self, a: usize, b: usize) -> std::cmp::Ordering {
        self.score[a]
            .cmp(&self.score[b])
            .then(self.stamp[b].cmp(&self.stamp[a]))
            .then(b.cmp(&a))
    }

    fn add(&mut self, s: usize, step: usize) {
        let sys = self.sys;
        for &e in sys.of(s) {
            let e = e as usize;
            let w = self.weight[e] as i64;
            match self.count[e] {
                0 => {
                    for &h in sys.holding(e) {
                        if h as usize != s {
                            self.score[h as usize] -= w;
                        }
                    }
                    self.close(e);
                }
                1 => {
                    let only = self.sole_holder(e);
                    self.score[only] += w;
                }
                _ => {}
            }
            self.count[e] += 1;
        }
        self.score[s] = -self.score[s];
        self.in_cover[s] = true;
        self.chosen.push(s);
        self.stamp[s] = step;
        self.neighbours_may_change(s);
    }

    fn drop(&mut self, s: usize, step: usize) {
        let sys = self.sys;
        self.in_cover[s] = false;
        self.chosen.retain(|&c| c != s);
        for &e in sys.of(s) {
            let e = e as usize;
            self.count[e] -= 1;
            let w = self.weight[e] as i64;
            match self.count[e] {
                0 => {
                    for &h in sys.holding(e) {
                        if h as usize != s {
                            self.score[h as usize] += w;
                        }
                    }
                    self.reopen(e);
                }
                1 => {
                    let only = self.sole_holder(e);
                    self.score[only] -= w;
                }
                _ => {}
            }
        }
        self.score[s] = -self.score[s];
        self.stamp[s] = step;
        self.neighbours_may_change(s);
        self.may_add[s] = false;
    }

    /// The one chosen set holding `e` (which exactly one does).
    fn sole_holder(&self, e: usize) -> usize {
        self.sys
            .holding(e)
            .iter()
            .map(|&h| h as usize)
            .find(|&h| self.in_cover[h])
            .expect("a covered element has a chosen holder")
    }

    fn neighbours_may_change(&mut self, s: usize) {
        for &e in self.sys.of(s) {
            for &h in self.sys.holding(e as usize) {
                self.may_add[h as usize] = true;
            }
        }
    }

    /// Raise the weight of every open element by one.
    fn weigh_open(&mut self) {
        for &e in &self.open {
            self.weight[e] += 1;
            for &h in self.sys.holding(e) {
                self.score[h as usize] += 1;
            }
        }
    }

    fn close(&mut self, e: usize) {
        let at = self.place[e];
        let last = *self.open.last().expect("e is open");
        self.open.swap_remove(at);
        if last != e {
            self.place[last] = at;
        }
        self.place[e] = usize::MAX;
    }

    fn reopen(&mut self, e: usize) {
        self.place[e] = self.open.len();
        self.open.push(e);
    }
}
