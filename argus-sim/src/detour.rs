//! Ways around what stands taller than an altitude, at that altitude: the shortest path in
//! a visibility graph whose nodes stand off every corner of the tall obstacles, so that a
//! watching drone's transit goes round a building in its cruise layer instead of climbing
//! over it ([`crate::path::path`]).

use crate::path::{ceiling_beside, CLEARANCE_M};
use argus_core::Scenario;
use glam::DVec2;
use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::rc::Rc;

/// The visibility graph of one altitude and clearance.
#[derive(Debug, Clone)]
pub struct Detours {
    /// The altitude, m.
    pub z: f64,
    /// How far every leg keeps from everything that reaches the altitude, m.
    pub clearance_m: f64,
    nodes: Vec<DVec2>,
    /// Per node, the nodes it sees and how far they are.
    edges: Vec<Vec<(usize, f64)>>,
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
    /// assert_eq!(over.between(&s, DVec2::new(-5.0, 5.0), DVec2::new(15.0, 5.0)).unwrap().len(), 1);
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
        let standing = |p: DVec2| {
            ceiling_beside(now, p, p, clearance_m, CLEARANCE_M).is_ok_and(|top| top <= z)
        };
        nodes.retain(|&p| standing(p));
        let mut d = Detours {
            z,
            clearance_m,
            edges: vec![Vec::new(); nodes.len()],
            nodes,
        };
        for i in 0..d.nodes.len() {
            for j in i + 1..d.nodes.len() {
                if d.sees(now, d.nodes[i], d.nodes[j]) {
                    let l = d.nodes[i].distance(d.nodes[j]);
                    d.edges[i].push((j, l));
                    d.edges[j].push((i, l));
                }
            }
        }
        d
    }

    /// Whether the straight leg from `a` to `b` keeps the clearance from everything that
    /// reaches the altitude.
    pub fn sees(&self, now: &Scenario, a: DVec2, b: DVec2) -> bool {
        ceiling_beside(now, a, b, self.clearance_m, CLEARANCE_M).is_ok_and(|top| top <= self.z)
    }

    /// The shortest way from `a` to `b` at the altitude, as the points after `a` (the last is
    /// `b`); `None` when the graph has none (an end too near something tall, or walled in).
    pub fn between(&self, now: &Scenario, a: DVec2, b: DVec2) -> Option<Vec<DVec2>> {
        if self.sees(now, a, b) {
            return Some(vec![b]);
        }
        // Dijkstra from a over the nodes, b the last node.
        let n = self.nodes.len();
        let to_b: Vec<Option<f64>> = self
            .nodes
            .iter()
            .map(|&p| self.sees(now, p, b).then(|| p.distance(b)))
            .collect();
        if to_b.iter().all(Option::is_none) {
            return None;
        }
        let mut dist = vec![f64::INFINITY; n + 1];
        let mut prev = vec![usize::MAX; n + 1];
        let mut heap = BinaryHeap::new();
        for (i, &p) in self.nodes.iter().enumerate() {
            if self.sees(now, a, p) {
                dist[i] = a.distance(p);
                heap.push(Entry(dist[i], i));
            }
        }
        while let Some(Entry(d, i)) = heap.pop() {
            if i == n {
                break;
            }
            if d > dist[i] {
                continue;
            }
            let onward = self.edges[i].iter().copied().chain(to_b[i].map(|l| (n, l)));
            for (j, l) in onward {
                if d + l < dist[j] {
                    dist[j] = d + l;
                    prev[j] = i;
                    heap.push(Entry(dist[j], j));
                }
            }
        }
        if !dist[n].is_finite() {
            return None;
        }
        let mut way = vec![b];
        let mut at = prev[n];
        while at != usize::MAX {
            way.push(self.nodes[at]);
            at = prev[at];
        }
        way.reverse();
        Some(way)
    }
}

/// The graphs of one scene at the altitudes asked for, built once each: the drones' cruise
/// layers differ.
#[derive(Debug)]
pub struct DetourCache<'s> {
    now: &'s Scenario,
    clearance_m: f64,
    graphs: RefCell<Vec<(f64, Rc<Detours>)>>,
}

impl<'s> DetourCache<'s> {
    /// No graph yet, of `now` and `clearance_m`.
    pub fn new(now: &'s Scenario, clearance_m: f64) -> Self {
        DetourCache {
            now,
            clearance_m,
            graphs: RefCell::new(Vec::new()),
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
}

/// A heap entry: distance and node, the nearest first (ties to the lower node).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry(f64, usize);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
