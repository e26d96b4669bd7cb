//! Routes under search and the local-search moves on them: 2-opt and Or-opt inside a route;
//! relocate (of segments up to three stops, either way round), swap and 2-opt* between
//! routes. Candidate moves come from neighbour lists, so a pass costs O(n · neighbours).
//! Every move is evaluated in O(1) (O(drones) for the score) from per-route prefix sums.

use crate::instance::{Instance, Score};
use crate::route::Route;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

/// A candidate move.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Move {
    /// Move positions `i..i+len` of route `a` after position `j` of route `b`.
    Relocate {
        a: usize,
        i: usize,
        len: usize,
        b: usize,
        j: usize,
        reversed: bool,
    },
    /// Exchange the stop at `a[i]` with the one at `b[j]` (different routes).
    Swap {
        a: usize,
        i: usize,
        b: usize,
        j: usize,
    },
    /// Reverse positions `i..=j` of route `a`.
    TwoOpt { a: usize, i: usize, j: usize },
    /// Exchange the tails of routes `a` (after `i`) and `b` (after `j`); `crossed` joins
    /// `a[..=i]` to `b[..=j]` reversed instead.
    TwoOptStar {
        a: usize,
        i: usize,
        b: usize,
        j: usize,
        crossed: bool,
    },
}

/// Routes, and where each stop is.
#[derive(Debug, Clone)]
pub(crate) struct State<'a> {
    pub inst: &'a Instance,
    pub routes: Vec<Route>,
    /// `pos[v] = (route, position)`; unused for the depot and for unrouted stops.
    pos: Vec<(u32, u32)>,
}

/// New costs (per layer) and stop count of one changed route.
type Change = (usize, [f64; 2], usize);

impl<'a> State<'a> {
    /// A state from stop sequences (one per drone, no depots).
    pub fn new(inst: &'a Instance, seqs: Vec<Vec<u32>>) -> Self {
        let routes = seqs
            .into_iter()
            .map(|s| {
                let mut nodes = Vec::with_capacity(s.len() + 2);
                nodes.push(0);
                nodes.extend(s);
                nodes.push(0);
                Route::new(inst, nodes)
            })
            .collect();
        let mut st = State {
            inst,
            routes,
            pos: vec![(u32::MAX, 0); inst.n],
        };
        for r in 0..st.routes.len() {
            st.reindex(r);
        }
        st
    }

    fn reindex(&mut self, r: usize) {
        for (i, &v) in self.routes[r].nodes.iter().enumerate() {
            if v != 0 {
                self.pos[v as usize] = (r as u32, i as u32);
            }
        }
    }

    /// The stop sequences (no depots).
    pub fn sequences(&self) -> Vec<Vec<u32>> {
        self.routes
            .iter()
            .map(|r| r.nodes[1..r.nodes.len() - 1].to_vec())
            .collect()
    }

    /// The stops of the costliest route, if any route has stops.
    pub fn longest_route(&self) -> Option<Vec<u32>> {
        self.routes
            .iter()
            .filter(|r| r.stops() > 0)
            .max_by(|a, b| a.cost(0).total_cmp(&b.cost(0)))
            .map(|r| r.nodes[1..r.nodes.len() - 1].to_vec())
    }

    pub fn score(&self) -> Score {
        self.inst.score(self.routes.iter().map(|r| r.cost(0)))
    }

    fn layers(&self) -> usize {
        self.inst.layers.len()
    }

    /// Whether a changed route respects the stop bounds and the battery.
    fn feasible(&self, c: &Change) -> bool {
        let (_, cost, stops) = *c;
        if stops < self.inst.min_stops || stops > self.inst.max_stops {
            return false;
        }
        match self.inst.battery {
            Some(b) => cost[self.layers() - 1] <= b * (1.0 + 1e-12),
            None => true,
        }
    }

    /// The score after `changes`, if feasible.
    fn score_with(&self, changes: &[Option<Change>; 2]) -> Option<Score> {
        if !changes.iter().flatten().all(|c| self.feasible(c)) {
            return None;
        }
        let costs = self.routes.iter().enumerate().map(|(r, route)| {
            changes
                .iter()
                .flatten()
                .find(|c| c.0 == r)
                .map_or(route.cost(0), |c| c.1[0])
        });
        Some(self.inst.score(costs))
    }

    fn node(&self, r: usize, i: usize) -> u32 {
        self.routes[r].nodes[i]
    }

    /// Costs of route `r` after `f(layer)` is added to each layer's cost.
    fn changed(&self, r: usize, stops: usize, f: impl Fn(usize) -> f64) -> Change {
        let mut c = [0.0; 2];
        for (l, v) in c.iter_mut().enumerate().take(self.layers()) {
            *v = self.routes[r].cost(l) + f(l);
        }
        (r, c, stops)
    }

    fn eval(&self, mv: Move) -> Option<(Score, [Option<Change>; 2])> {
        let inst = self.inst;
        let arc = |l: usize, x: u32, y: u32| inst.layers[l].arc(x, y);
        let changes: [Option<Change>; 2] = match mv {
            Move::Relocate {
                a,
                i,
                len,
                b,
                j,
                reversed,
            } => {
                let ra = &self.routes[a];
                let (first, last) = (ra.nodes[i], ra.nodes[i + len - 1]);
                let (before, after) = (ra.nodes[i - 1], ra.nodes[i + len]);
                let (bj, bj1) = (self.node(b, j), self.node(b, j + 1));
                let (ins0, ins1) = if reversed {
                    (last, first)
                } else {
                    (first, last)
                };
                let removal =
                    |l: usize| arc(l, before, after) - arc(l, before, first) - arc(l, last, after);
                let insertion = |l: usize| arc(l, bj, ins0) + arc(l, ins1, bj1) - arc(l, bj, bj1);
                if a == b {
                    let ca = self.changed(a, ra.stops(), |l| removal(l) + insertion(l));
                    [Some(ca), None]
                } else {
                    let seg =
                        |l: usize| ra.arcs(l, i, i + len - 1) + ra.stops_cost(l, i, i + len - 1);
                    let ca = self.changed(a, ra.stops() - len, |l| removal(l) - seg(l));
                    let cb =
                        self.changed(b, self.routes[b].stops() + len, |l| insertion(l) + seg(l));
                    [Some(ca), Some(cb)]
                }
            }
            Move::Swap { a, i, b, j } => {
                let (u, v) = (self.node(a, i), self.node(b, j));
                let (ap, an) = (self.node(a, i - 1), self.node(a, i + 1));
                let (bp, bn) = (self.node(b, j - 1), self.node(b, j + 1));
                let stop = |l: usize, x: u32| inst.layers[l].stop[x as usize];
                let ca = self.changed(a, self.routes[a].stops(), |l| {
                    arc(l, ap, v) + arc(l, v, an) - arc(l, ap, u) - arc(l, u, an) + stop(l, v)
                        - stop(l, u)
                });
                let cb = self.changed(b, self.routes[b].stops(), |l| {
                    arc(l, bp, u) + arc(l, u, bn) - arc(l, bp, v) - arc(l, v, bn) + stop(l, u)
                        - stop(l, v)
                });
                [Some(ca), Some(cb)]
            }
            Move::TwoOpt { a, i, j } => {
                let r = &self.routes[a];
                let (p, x, y, q) = (r.nodes[i - 1], r.nodes[i], r.nodes[j], r.nodes[j + 1]);
                let ca = self.changed(a, r.stops(), |l| {
                    arc(l, p, y) + arc(l, x, q) - arc(l, p, x) - arc(l, y, q)
                });
                [Some(ca), None]
            }
            Move::TwoOptStar {
                a,
                i,
                b,
                j,
                crossed,
            } => {
                let (ra, rb) = (&self.routes[a], &self.routes[b]);
                let (ea, eb) = (ra.nodes.len() - 1, rb.nodes.len() - 1);
                let (ai, ai1, bj, bj1) =
                    (ra.nodes[i], ra.nodes[i + 1], rb.nodes[j], rb.nodes[j + 1]);
                let head_a = |l: usize| ra.arcs(l, 0, i) + ra.stops_cost(l, 0, i);
                let head_b = |l: usize| rb.arcs(l, 0, j) + rb.stops_cost(l, 0, j);
                let tail_a = |l: usize| ra.arcs(l, i + 1, ea) + ra.stops_cost(l, i + 1, ea);
                let tail_b = |l: usize| rb.arcs(l, j + 1, eb) + rb.stops_cost(l, j + 1, eb);
                let (sa, sb) = (ra.stops(), rb.stops());
                let mut ca = [0.0; 2];
                let mut cb = [0.0; 2];
                for l in 0..self.layers() {
                    if crossed {
                        ca[l] = head_a(l) + arc(l, ai, bj) + head_b(l);
                        cb[l] = tail_a(l) + arc(l, ai1, bj1) + tail_b(l);
                    } else {
                        ca[l] = head_a(l) + arc(l, ai, bj1) + tail_b(l);
                        cb[l] = head_b(l) + arc(l, bj, ai1) + tail_a(l);
                    }
                }
                let (na, nb) = if crossed {
                    (i + j, (sa - i) + (sb - j))
                } else {
                    (i + (sb - j), j + (sa - i))
                };
                [Some((a, ca, na)), Some((b, cb, nb))]
            }
        };
        self.score_with(&changes).map(|s| (s, changes))
    }

    fn apply(&mut self, mv: Move) {
        let mut touched = vec![];
        match mv {
            Move::Relocate {
                a,
                i,
                len,
                b,
                j,
                reversed,
            } => {
                let mut seg: Vec<u32> = self.routes[a].nodes.drain(i..i + len).collect();
                if reversed {
                    seg.reverse();
                }
                let j = if a == b && j >= i + len { j - len } else { j };
                let nodes = &mut self.routes[b].nodes;
                nodes.splice(j + 1..j + 1, seg);
                touched.push(a);
                touched.push(b);
            }
            Move::Swap { a, i, b, j } => {
                let u = self.routes[a].nodes[i];
                self.routes[a].nodes[i] = self.routes[b].nodes[j];
                self.routes[b].nodes[j] = u;
                touched.extend([a, b]);
            }
            Move::TwoOpt { a, i, j } => {
                self.routes[a].nodes[i..=j].reverse();
                touched.push(a);
            }
            Move::TwoOptStar {
                a,
                i,
                b,
                j,
                crossed,
            } => {
                let na = self.routes[a].nodes.clone();
                let nb = self.routes[b].nodes.clone();
                let (new_a, new_b): (Vec<u32>, Vec<u32>) = if crossed {
                    let mut x = na[..=i].to_vec();
                    x.extend(nb[..=j].iter().rev());
                    let mut y: Vec<u32> = na[i + 1..].iter().rev().copied().collect();
                    y.extend(&nb[j + 1..]);
                    (x, y)
                } else {
                    let mut x = na[..=i].to_vec();
                    x.extend(&nb[j + 1..]);
                    let mut y = nb[..=j].to_vec();
                    y.extend(&na[i + 1..]);
                    (x, y)
                };
                self.routes[a].nodes = new_a;
                self.routes[b].nodes = new_b;
                touched.extend([a, b]);
            }
        }
        touched.sort_unstable();
        touched.dedup();
        for r in touched {
            self.routes[r].refresh(self.inst);
            self.reindex(r);
        }
    }

    /// The best improving move involving stop `u`, if any.
    fn best_move_for(&self, u: u32, current: &Score) -> Option<(Score, Move)> {
        let (ra, ia) = self.pos[u as usize];
        let (a, i) = (ra as usize, ia as usize);
        let mut best: Option<(Score, Move)> = None;
        let mut consider = |mv: Move, this: &Self| {
            if let Some((s, _)) = this.eval(mv) {
                let bar = best.as_ref().map_or(current, |b| &b.0);
                if s.better_than(bar) {
                    best = Some((s, mv));
                }
            }
        };
        let la = self.routes[a].stops();
        // Insertion points: next to neighbours, and next to the depot of every route.
        let mut spots: Vec<(usize, usize)> = Vec::with_capacity(64);
        for &v in &self.inst.neighbours[u as usize] {
            let (rb, jb) = self.pos[v as usize];
            if rb == u32::MAX {
                continue;
            }
            spots.push((rb as usize, jb as usize));
            spots.push((rb as usize, jb as usize - 1));
        }
        for (b, r) in self.routes.iter().enumerate() {
            spots.push((b, 0));
            spots.push((b, r.stops()));
        }
        // Relocate segments starting or ending at u.
        for len in 1..=3usize {
            for start in [i, (i + 1).saturating_sub(len)] {
                if start < 1 || start + len - 1 > la {
                    continue;
                }
                for &(b, j) in &spots {
                    if a == b && j + 1 >= start && j < start + len {
                        continue;
                    }
                    for reversed in [false, true] {
                        if len == 1 && reversed {
                            continue;
                        }
                        consider(
                            Move::Relocate {
                                a,
                                i: start,
                                len,
                                b,
                                j,
                                reversed,
                            },
                            self,
                        );
                    }
                }
                if len == 1 {
                    break;
                }
            }
        }
        for &v in &self.inst.neighbours[u as usize] {
            let (rb, jb) = self.pos[v as usize];
            if rb == u32::MAX {
                continue;
            }
            let (b, j) = (rb as usize, jb as usize);
            if a == b {
                // 2-opt: make u and v adjacent.
                if j > i + 1 {
                    consider(Move::TwoOpt { a, i: i + 1, j }, self);
                } else if j + 1 < i {
                    consider(
                        Move::TwoOpt {
                            a,
                            i: j + 1,
                            j: i - 1,
                        },
                        self,
                    );
                    consider(Move::TwoOpt { a, i: j, j: i - 1 }, self);
                }
                if j > i {
                    consider(Move::TwoOpt { a, i, j: j - 1 }, self);
                }
            } else {
                let lb = self.routes[b].stops();
                for jj in [j - 1, j + 1] {
                    if (1..=lb).contains(&jj) {
                        consider(Move::Swap { a, i, b, j: jj }, self);
                    }
                }
                consider(
                    Move::TwoOptStar {
                        a,
                        i,
                        b,
                        j,
                        crossed: true,
                    },
                    self,
                );
                consider(
                    Move::TwoOptStar {
                        a,
                        i,
                        b,
                        j: j - 1,
                        crossed: false,
                    },
                    self,
                );
                consider(
                    Move::TwoOptStar {
                        a,
                        i: i - 1,
                        b,
                        j,
                        crossed: false,
                    },
                    self,
                );
                consider(
                    Move::TwoOptStar {
                        a,
                        i: i - 1,
                        b,
                        j: j - 1,
                        crossed: true,
                    },
                    self,
                );
            }
        }
        best
    }

    /// Apply improving moves until none is left (or `budget` moves were made).
    pub fn local_search(&mut self, rng: &mut ChaCha8Rng, budget: usize) {
        let mut order: Vec<u32> = (1..self.inst.n as u32).collect();
        let mut score = self.score();
        let mut moves = 0;
        loop {
            order.shuffle(rng);
            let mut improved = false;
            for &u in &order {
                if self.pos[u as usize].0 == u32::MAX {
                    continue;
                }
                if let Some((s, mv)) = self.best_move_for(u, &score) {
                    self.apply(mv);
                    debug_assert!(
                        (self.score().primary - s.primary).abs() <= 1e-6 * s.primary.abs().max(1.0),
                        "{mv:?}: predicted {s:?}, got {:?}",
                        self.score()
                    );
                    score = self.score();
                    improved = true;
                    moves += 1;
                    if moves >= budget {
                        return;
                    }
                }
            }
            if !improved {
                return;
            }
        }
    }

    /// Remove `stops` from their routes (they become unrouted).
    pub fn remove(&mut self, stops: &[u32]) {
        let mut touched = vec![];
        for &v in stops {
            let (r, _) = self.pos[v as usize];
            if r == u32::MAX {
                continue;
            }
            let r = r as usize;
            self.routes[r].nodes.retain(|&x| x != v);
            self.pos[v as usize] = (u32::MAX, 0);
            touched.push(r);
        }
        touched.sort_unstable();
        touched.dedup();
        for r in touched {
            self.routes[r].refresh(self.inst);
            self.reindex(r);
        }
    }

    /// Insert stop `v` where the score ends best; `false` when no feasible place exists.
    pub fn insert_best(&mut self, v: u32) -> bool {
        let inst = self.inst;
        let mut best: Option<(Score, usize, usize)> = None;
        for (b, r) in self.routes.iter().enumerate() {
            let stops = r.stops() + 1;
            for j in 0..r.nodes.len() - 1 {
                let (x, y) = (r.nodes[j], r.nodes[j + 1]);
                let ch = self.changed(b, stops, |l| {
                    let layer = &inst.layers[l];
                    layer.arc(x, v) + layer.arc(v, y) - layer.arc(x, y) + layer.stop[v as usize]
                });
                // Lower bounds are restored by repair after insertion; only upper ones apply.
                let ok = ch.2 <= inst.max_stops
                    && inst
                        .battery
                        .is_none_or(|bat| ch.1[inst.layers.len() - 1] <= bat * (1.0 + 1e-12));
                if !ok {
                    continue;
                }
                let costs =
                    self.routes
                        .iter()
                        .enumerate()
                        .map(|(q, rq)| if q == b { ch.1[0] } else { rq.cost(0) });
                let s = inst.score(costs);
                if best.as_ref().is_none_or(|bb| s.better_than(&bb.0)) {
                    best = Some((s, b, j));
                }
            }
        }
        match best {
            Some((_, b, j)) => {
                self.routes[b].nodes.insert(j + 1, v);
                self.routes[b].refresh(inst);
                self.reindex(b);
                true
            }
            None => false,
        }
    }

    /// The least energy any route would have with `v` inserted (last layer).
    pub fn cheapest_energy_with(&self, v: u32) -> f64 {
        let l = self.inst.layers.len() - 1;
        let layer = &self.inst.layers[l];
        let mut best = f64::INFINITY;
        for r in &self.routes {
            for w in r.nodes.windows(2) {
                let add = layer.arc(w[0], v) + layer.arc(v, w[1]) - layer.arc(w[0], w[1])
                    + layer.stop[v as usize];
                best = best.min(r.cost(l) + add);
            }
        }
        best
    }

    /// Move stops into routes below `min_stops`, from routes above it, the stop nearest the
    /// depot first (local search tidies the result). `false` if that cannot be done.
    pub fn repair_minimum(&mut self) -> bool {
        let min = self.inst.min_stops;
        for _ in 0..self.inst.n * 2 {
            let Some(short) = (0..self.routes.len()).find(|&r| self.routes[r].stops() < min) else {
                return true;
            };
            let mut best: Option<(f64, u32)> = None;
            for (r, route) in self.routes.iter().enumerate() {
                if r == short || route.stops() <= min {
                    continue;
                }
                for &v in &route.nodes[1..route.nodes.len() - 1] {
                    let d = self.inst.layers[0].arc(v, 0);
                    if best.is_none_or(|b| d < b.0) {
                        best = Some((d, v));
                    }
                }
            }
            let Some((_, v)) = best else { return false };
            self.remove(&[v]);
            let r = &mut self.routes[short];
            r.nodes.insert(1, v);
            r.refresh(self.inst);
            self.reindex(short);
        }
        (0..self.routes.len()).all(|r| self.routes[r].stops() >= min)
    }
}
