//! A route under search: depot, stops, depot, with prefix sums per cost layer, so that the
//! cost of any part of it is read in O(1).

use crate::instance::Instance;

/// One route: depot, stops, depot; with prefix sums per cost layer.
#[derive(Debug, Clone)]
pub(crate) struct Route {
    pub nodes: Vec<u32>,
    /// `arc[l][i]`: arc costs of layer `l` from position 0 to `i`.
    arc: Vec<Vec<f64>>,
    /// `stop[l][i]`: stop costs of layer `l` of positions `0..=i`.
    stop: Vec<Vec<f64>>,
}

impl Route {
    pub(crate) fn new(inst: &Instance, nodes: Vec<u32>) -> Route {
        let mut r = Route {
            nodes,
            arc: Vec::new(),
            stop: Vec::new(),
        };
        r.refresh(inst);
        r
    }

    pub(crate) fn refresh(&mut self, inst: &Instance) {
        self.arc.clear();
        self.stop.clear();
        for layer in &inst.layers {
            let mut arc = Vec::with_capacity(self.nodes.len());
            let mut stop = Vec::with_capacity(self.nodes.len());
            let (mut a, mut s) = (0.0, 0.0);
            for (i, &v) in self.nodes.iter().enumerate() {
                if i > 0 {
                    a += layer.arc(self.nodes[i - 1], v);
                }
                s += layer.stop[v as usize];
                arc.push(a);
                stop.push(s);
            }
            self.arc.push(arc);
            self.stop.push(stop);
        }
    }

    /// Number of stops.
    pub fn stops(&self) -> usize {
        self.nodes.len() - 2
    }

    /// Cost in layer `l`.
    pub fn cost(&self, l: usize) -> f64 {
        let end = self.nodes.len() - 1;
        self.arc[l][end] + self.stop[l][end]
    }

    /// Arc costs between positions `i ≤ j` (layer `l`).
    pub(crate) fn arcs(&self, l: usize, i: usize, j: usize) -> f64 {
        self.arc[l][j] - self.arc[l][i]
    }

    /// Stop costs of positions `i..=j` (layer `l`), 0 when `j < i`.
    pub(crate) fn stops_cost(&self, l: usize, i: usize, j: usize) -> f64 {
        if j < i {
            return 0.0;
        }
        self.stop[l][j] - if i == 0 { 0.0 } else { self.stop[l][i - 1] }
    }
}
