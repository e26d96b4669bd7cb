//! Ways around what stands taller than an altitude, at that altitude: the shortest path in
//! a visibility graph whose nodes stand off every corner of the tall obstacles, so that a
//! watching drone's transit goes round a building at the watch altitude instead of climbing
//! over it ([`crate::path::path`]).

use crate::path::{clear_beside, CLEARANCE_M};
use argus_core::Scenario;
use glam::DVec2;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// The visibility graph of one altitude and clearance.
#[derive(Debug, Clone)]
pub struct Detours {
    /// The altitude, m.
    pub z: f64,
    /// How far every leg keeps from everything that reaches the altitude, m.
    pub clearance_m: f64,
    nodes: Vec<DVec2>,
    /// Shortest distances between nodes (row-major), and the node after `i` on the way to `j`.
    dist: Vec<f64>,
    next: Vec<usize>,
}

/// How far beyond the clearance a node stands off its corner, m: so that a leg from corner to
/// corner along a side is not judged to graze it.
const STAND_OFF_M: f64 = 0.25;

impl Detours {
    /// The graph at altitude `z` of `now`'s obstacles that reach within [`CLEARANCE_M`] of
    /// it (targets are left to each leg's check: they move).
    ///
    /// ```
    /// // A 10 m tall square block between (0, 0) and (10, 10); at 4 m a drone goes round it.
    /// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
    ///     "camera": {"aov_deg": 60, "r_max": 10},
    ///     "targets": [{"id": "t", "a": [30, 0], "b": [30, 1], "height": 1.8}],
    ///     "obstacles": [{"id": "b", "points": [[0, 0], [10, 0], [10, 10], [0, 10]],
    ///                    "closed": true, "height": 10}]}"#, "s.json", "s").unwrap();
    /// use glam::DVec2;
    /// let d = argus_sim::detour::Detours::new(&s, 4.0, 2.0);
    /// let way = d.between(&s, DVec2::new(-5.0, 5.0), DVec2::new(15.0, 5.0)).unwrap();
    /// assert_eq!(*way.last().unwrap(), DVec2::new(15.0, 5.0));
    /// assert_eq!(way.len(), 3); // two corners and the end
    /// // Over it, no detour is needed.
    /// let over = argus_sim::detour::Detours::new(&s, 12.0, 2.0);
    /// let straight = over.between(&s, DVec2::new(-5.0, 5.0), DVec2::new(15.0, 5.0));
    /// assert_eq!(straight.unwrap().len(), 1);
    /// ```
    pub fn new(now: &Scenario, z: f64, clearance_m: f64) -> Detours {
        let off = clearance_m + STAND_OFF_M;
        let mut nodes = Vec::new();
        for o in &now.obstacles {
            if o.height.is_some_and(|h| h + CLEARANCE_M <= z) {
                continue;
            }
            let n = o.points.len();
            for i in 0..n {
                let v = o.points[i];
                let prev = (i > 0 || o.closed).then(|| o.points[(i + n - 1) % n]);
                let next = (i + 1 < n || o.closed).then(|| o.points[(i + 1) % n]);
                match (prev, next) {
                    (Some(p), Some(q)) => {
                        let (e1, e2) = ((v - p).normalize_or_zero(), (q - v).normalize_or_zero());
                        let bisector = (e1 - e2).normalize_or_zero();
                        // Off the corner by the clearance from both sides: c / sin(α/2) for
                        // the angle α between them, at most three clearances.
                        let half = (-e1).angle_to(e2).abs() * 0.5;
                        let d = (off / half.sin().max(1.0 / 3.0)).min(3.0 * off);
                        nodes.push(v + bisector * d);
                        nodes.push(v - bisector * d);
                    }
                    (Some(p), None) | (None, Some(p)) => {
                        // The end of an open wall: beyond it, on both sides.
                        let e = (v - p).normalize_or_zero();
                        nodes.push(v + (e + e.perp()) * off);
                        nodes.push(v + (e - e.perp()) * off);
                    }
                    (None, None) => {}
                }
            }
        }
        let clear = |a: DVec2, b: DVec2| clear_beside(now, a.extend(z), b.extend(z), clearance_m);
        nodes.retain(|&p| clear(p, p));
        // All shortest ways between nodes (Floyd–Warshall: a few dozen nodes).
        let n = nodes.len();
        let mut dist = vec![f64::INFINITY; n * n];
        let mut next = vec![usize::MAX; n * n];
        for i in 0..n {
            dist[i * n + i] = 0.0;
            next[i * n + i] = i;
            for j in i + 1..n {
                if clear(nodes[i], nodes[j]) {
                    let l = nodes[i].distance(nodes[j]);
                    (dist[i * n + j], dist[j * n + i]) = (l, l);
                    (next[i * n + j], next[j * n + i]) = (j, i);
                }
            }
        }
        for k in 0..n {
            for i in 0..n {
                let ik = dist[i * n + k];
                if !ik.is_finite() {
                    continue;
                }
                for j in 0..n {
                    let via = ik + dist[k * n + j];
                    if via < dist[i * n + j] {
                        dist[i * n + j] = via;
                        next[i * n + j] = next[i * n + k];
                    }
                }
            }
        }
        Detours {
            z,
            clearance_m,
            nodes,
            dist,
            next,
        }
    }

    /// Whether the straight leg from `a` to `b` keeps the clearance from everything that
    /// reaches the altitude ([`clear_beside`]).
    pub fn sees(&self, now: &Scenario, a: DVec2, b: DVec2) -> bool {
        clear_beside(now, a.extend(self.z), b.extend(self.z), self.clearance_m)
    }

    /// The nodes a drone at `p` sees, and how far they are.
    pub fn seen_from(&self, now: &Scenario, p: DVec2) -> Vec<(usize, f64)> {
        self.nodes
            .iter()
            .enumerate()
            .filter(|&(_, &q)| self.sees(now, p, q))
            .map(|(i, &q)| (i, p.distance(q)))
            .collect()
    }

    /// The shortest way from `a` to `b` at the altitude, as the points after `a` (the last is
    /// `b`); `None` when the graph has none (an end too near something tall, or walled in).
    pub fn between(&self, now: &Scenario, a: DVec2, b: DVec2) -> Option<Vec<DVec2>> {
        if self.sees(now, a, b) {
            return Some(vec![b]);
        }
        self.via(&self.seen_from(now, a), &self.seen_from(now, b), b)
    }

    /// The shortest way on to `b` through the nodes, from an end that sees `from` and to one
    /// that `to` sees (each node with its distance), when the straight way is not clear.
    fn via(&self, from: &[(usize, f64)], to: &[(usize, f64)], b: DVec2) -> Option<Vec<DVec2>> {
        let n = self.nodes.len();
        let mut best: Option<(f64, usize, usize)> = None;
        for &(i, li) in from {
            for &(j, lj) in to {
                let l = li + self.dist[i * n + j] + lj;
                if l.is_finite() && best.is_none_or(|b| l < b.0) {
                    best = Some((l, i, j));
                }
            }
        }
        let (_, mut i, j) = best?;
        let mut way = vec![self.nodes[i]];
        while i != j {
            i = self.next[i * n + j];
            way.push(self.nodes[i]);
        }
        way.push(b);
        Some(way)
    }
}

/// The nodes a place sees, and how far each is.
type Seen = Rc<Vec<(usize, f64)>>;

/// The graphs of one scene at the altitudes asked for, built once each (the drones' cruise
/// layers differ), and what each place a way starts or ends at sees of them, found once each
/// (the drones and configurations are paired many to many).
#[derive(Debug)]
pub struct DetourCache<'s> {
    now: &'s Scenario,
    clearance_m: f64,
    graphs: RefCell<Vec<(f64, Rc<Detours>)>>,
    seen: RefCell<HashMap<[u64; 3], Seen>>,
}

impl<'s> DetourCache<'s> {
    /// How far the ways round keep from everything, m.
    pub fn clearance_m(&self) -> f64 {
        self.clearance_m
    }

    /// No graph yet, of `now` and `clearance_m`.
    pub fn new(now: &'s Scenario, clearance_m: f64) -> Self {
        DetourCache {
            now,
            clearance_m,
            graphs: RefCell::new(Vec::new()),
            seen: RefCell::new(HashMap::new()),
        }
    }

    /// The graph at altitude `z`.
    pub fn at(&self, z: f64) -> Rc<Detours> {
        if let Some((_, d)) = self.graphs.borrow().iter().find(|(h, _)| *h == z) {
            return d.clone();
        }
        let d = Rc::new(Detours::new(self.now, z, self.clearance_m));
        self.graphs.borrow_mut().push((z, d.clone()));
        d
    }

    /// [`Detours::between`] at altitude `z`, the ends' views of the graph remembered.
    ///
    /// ```
    /// let s = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
    /// use glam::DVec2;
    /// let cache = argus_sim::detour::DetourCache::new(&s, 2.0);
    /// // Round building3, at 4 m, as the graph itself finds it.
    /// let (a, b) = (DVec2::new(10.0, 40.0), DVec2::new(45.0, 40.0));
    /// let way = cache.between(4.0, a, b).unwrap();
    /// assert_eq!(Some(way), cache.at(4.0).between(&s, a, b));
    /// ```
    pub fn between(&self, z: f64, a: DVec2, b: DVec2) -> Option<Vec<DVec2>> {
        let d = self.at(z);
        if d.sees(self.now, a, b) {
            return Some(vec![b]);
        }
        let seen = |p: DVec2| {
            let key = [z.to_bits(), p.x.to_bits(), p.y.to_bits()];
            if let Some(v) = self.seen.borrow().get(&key) {
                return v.clone();
            }
            let v = Rc::new(d.seen_from(self.now, p));
            self.seen.borrow_mut().insert(key, v.clone());
            v
        };
        d.via(&seen(a), &seen(b), b)
    }
}
