//! A problem prepared for search: cost matrices in objective units, neighbour lists, scores.

use crate::problem::{Objective, Problem};

/// Arc and stop costs in one unit (objective or energy).
#[derive(Debug, Clone)]
pub(crate) struct Layer {
    n: usize,
    w: Vec<f64>,
    /// Cost of visiting each node (dwell), 0 for the depot.
    pub stop: Vec<f64>,
}

impl Layer {
    #[inline]
    pub fn arc(&self, a: u32, b: u32) -> f64 {
        self.w[a as usize * self.n + b as usize]
    }
}

/// The search's view of a problem. Layer 0 is the objective; layer 1, present when drones
/// have a battery, is energy.
#[derive(Debug, Clone)]
pub(crate) struct Instance {
    /// Nodes, depot included.
    pub n: usize,
    pub drones: usize,
    pub objective: Objective,
    pub min_stops: usize,
    pub max_stops: usize,
    pub battery: Option<f64>,
    pub layers: Vec<Layer>,
    /// Per node, the nearest other stops by objective arc cost.
    pub neighbours: Vec<Vec<u32>>,
}

/// Physical quantities of a route, for reports and the energy layer.
pub(crate) struct Physics {
    pub dist: Vec<f64>,
    pub yaw_s: Vec<f64>,
    pub dwell_s: Vec<f64>,
    pub n: usize,
}

impl Physics {
    pub fn new(p: &Problem) -> Self {
        let n = p.stops.len() + 1;
        let mut dist = vec![0.0; n * n];
        let mut yaw_s = vec![0.0; n * n];
        let heading = |i: usize| if i == 0 { None } else { p.stops[i - 1].heading };
        for a in 0..n {
            for b in a + 1..n {
                let d = p.cost.distance(a, b);
                dist[a * n + b] = d;
                dist[b * n + a] = d;
                if let (Some(ha), Some(hb)) = (heading(a), heading(b)) {
                    let turn = (hb - ha + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                    let t = turn.abs() / p.fleet.yaw_rate;
                    yaw_s[a * n + b] = t;
                    yaw_s[b * n + a] = t;
                }
            }
        }
        let dwell_s = std::iter::once(0.0)
            .chain(p.stops.iter().map(|s| s.dwell_s))
            .collect();
        Physics {
            dist,
            yaw_s,
            dwell_s,
            n,
        }
    }

    pub fn layer(&self, arc: impl Fn(f64, f64) -> f64, stop: impl Fn(f64) -> f64) -> Layer {
        Layer {
            n: self.n,
            w: self
                .dist
                .iter()
                .zip(&self.yaw_s)
                .map(|(&d, &y)| arc(d, y))
                .collect(),
            stop: self.dwell_s.iter().map(|&s| stop(s)).collect(),
        }
    }

    pub fn energy_layer(&self, p: &Problem) -> Layer {
        let e = p.energy;
        self.layer(|d, y| e.j_per_m * d + e.rotate_w * y, |s| e.hover_w * s)
    }
}

/// How many nearest neighbours each node keeps.
const NEIGHBOURS: usize = 24;

impl Instance {
    pub fn new(p: &Problem) -> Self {
        let phys = Physics::new(p);
        let speed = p.fleet.speed_mps;
        let objective_layer = match p.objective {
            Objective::MinSum => phys.layer(|d, _| d, |_| 0.0),
            Objective::MinMax => phys.layer(|d, y| d / speed + y, |s| s),
            Objective::Energy => phys.energy_layer(p),
        };
        let mut layers = vec![objective_layer];
        if p.fleet.battery_j.is_some() {
            layers.push(phys.energy_layer(p));
        }
        let n = phys.n;
        let neighbours = (0..n)
            .map(|a| {
                let mut others: Vec<u32> = (1..n as u32).filter(|&b| b as usize != a).collect();
                let key = |b: &u32| layers[0].arc(a as u32, *b);
                let k = NEIGHBOURS.min(others.len());
                if k < others.len() {
                    others
                        .select_nth_unstable_by(k, |x, y| key(x).total_cmp(&key(y)).then(x.cmp(y)));
                    others.truncate(k);
                }
                others.sort_by(|x, y| key(x).total_cmp(&key(y)).then(x.cmp(y)));
                others
            })
            .collect();
        Instance {
            n,
            drones: p.fleet.drones,
            objective: p.objective,
            min_stops: p.bounds.min_stops,
            max_stops: p.bounds.max_stops,
            // Every route that flies spends the take-off and landing too.
            battery: p
                .fleet
                .battery_j
                .map(|b| b - p.energy.hover_w * p.fleet.sortie_s),
            layers,
            neighbours,
        }
    }

    /// Score of a set of route costs (objective layer).
    pub fn score(&self, costs: impl Iterator<Item = f64>) -> Score {
        let (mut sum, mut max) = (0.0, 0.0f64);
        for c in costs {
            sum += c;
            max = max.max(c);
        }
        match self.objective {
            Objective::MinMax => Score {
                primary: max,
                secondary: sum,
            },
            Objective::MinSum | Objective::Energy => Score {
                primary: sum,
                secondary: max,
            },
        }
    }
}

/// A solution's quality, compared lexicographically (smaller is better).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Score {
    /// The objective's value.
    pub primary: f64,
    /// The tie-breaker (the total for min-max, the longest route otherwise).
    pub secondary: f64,
}

impl Score {
    /// Strictly better than `other`, beyond a relative 1e-9.
    pub fn better_than(&self, other: &Score) -> bool {
        let eps = |v: f64| 1e-9 * v.abs().max(1.0);
        if self.primary < other.primary - eps(other.primary) {
            return true;
        }
        self.primary <= other.primary + eps(other.primary)
            && self.secondary < other.secondary - eps(other.secondary)
    }
}
