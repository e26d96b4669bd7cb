//! The comprehensive discretisation (paper §6.1.1, Theorem 2): candidates at every vertex of
//! the arrangement of coverage constraints, behind the O(log n) approximation.
//!
//! `P` is the union of
//!
//! 1. the critical points of every target's [CPF](crate::cpf),
//! 2. the crossings of the boundaries of every two CPFs whose bounding boxes meet, and
//! 3. the crossings of CPF boundaries with the *AOV arcs* of every pair of targets: for each of
//!    the four diagonals `(q_a, q_b)` joining an end point of one feature to one of the other
//!    (the Appendix's lemma: these four suffice), the two arcs from which `q_a q_b` is seen at
//!    exactly θ, on circles of radius `|q_a q_b| / (2 sin θ)`. A crossing counts only where it
//!    can matter: within both targets' BCPFs (grown by [`Comprehensive::nudge`]).
//!
//! Every region of positions that covers one subset of targets is bounded by these curves, so
//! it has a vertex in `P` (Theorem 2). A vertex lies *on* constraint boundaries, where rounding
//! decides, and where a camera would lose its targets to the smallest error (paper §8.4); so
//! each vertex is replaced by one point [`Comprehensive::nudge`]` · r_max` away inside each of
//! the (up to) four sectors the two crossing curves make around it ([`Vertex::probes`]). One of
//! those lies in the region itself unless the region is thinner than the nudge: regions of no
//! area (a single point, a curve) are given up, as no real camera could hold them. The angular sweep then finds the maximal configurations at each, and the
//! coverage predicate checks them, as for every generator.
//!
//! With θ ≥ 180° no pair of points constrains the view (any two directions fit), so no AOV arcs
//! are added. `|P|` grows as O(N⁴) (paper §6.1.1): this is for small scenarios, as in the paper.

use super::{Candidate, CandidateGenerator};
use crate::bcpf::Bcpf;
use crate::coverage::Coverage;
use crate::cpf::{Cpf, Vertex};
use crate::geometry::{polar, Curve};
use crate::model::Scenario;
use glam::DVec2;
use rayon::prelude::*;
use rustc_hash::FxHashSet;
use std::f64::consts::{PI, TAU};

/// Candidates at every vertex of the arrangement of CPFs and AOV arcs, each with its probes
/// into the neighbouring regions.
///
/// ```
/// use argus_core::candidates::{CandidateGenerator, Comprehensive};
/// use argus_core::{Camera, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![
///         Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)),
///         Target::facing_left("t2", DVec2::new(3.0, 0.0), DVec2::new(4.0, 0.0)),
///     ],
///     ..Scenario::new("two", Camera::new_deg(60.0, 10.0))
/// };
/// let c = Comprehensive::default().candidates(&s);
/// assert!(c.len() > 50);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comprehensive {
    /// How far each vertex is nudged into its neighbouring regions, relative to `r_max`.
    pub nudge: f64,
}

impl Default for Comprehensive {
    fn default() -> Self {
        Comprehensive { nudge: 1e-5 }
    }
}

impl Comprehensive {
    /// The vertices of `P`, each with the target whose CPF it is a critical point of (if it
    /// is one), in a deterministic order.
    pub fn vertices(&self, scenario: &Scenario) -> Vec<(Vertex, Option<usize>)> {
        let coverage = Coverage::new(scenario);
        let n = scenario.targets.len();
        let cpfs: Vec<Cpf> = (0..n)
            .into_par_iter()
            .map(|t| Cpf::new(&coverage, t))
            .collect();
        let cam = &scenario.camera;
        let grow = self.nudge * cam.r_max;
        let fields: Vec<Bcpf> = scenario
            .targets
            .iter()
            .map(|t| Bcpf::new(t, cam).shrunk(-grow, -self.nudge))
            .collect();
        let mut out: Vec<(Vertex, Option<usize>)> = cpfs
            .iter()
            .flat_map(|c| c.corners().iter().map(move |v| (*v, Some(c.target()))))
            .collect();
        // Pairs whose fields can meet, with the box their intersection area lies in.
        let pairs: Vec<(usize, usize, (DVec2, DVec2))> = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter_map(|(i, j)| Some((i, j, overlap(cpfs[i].bbox(), cpfs[j].bbox())?)))
            .collect();
        let per_pair: Vec<Vec<Vertex>> = pairs
            .par_iter()
            .map(|&(i, j, ia)| {
                let mut found = Vec::new();
                crossings(cpfs[i].boundary(), cpfs[j].boundary(), &mut found);
                let arcs = aov_arcs(scenario, i, j);
                for c in &cpfs {
                    if overlap(c.bbox(), Some(ia)).is_none() {
                        continue;
                    }
                    let mut here = Vec::new();
                    crossings(&arcs, c.boundary(), &mut here);
                    found
                        .extend(here.into_iter().filter(|v| {
                            fields[i].contains(v.point) && fields[j].contains(v.point)
                        }));
                }
                found
            })
            .collect();
        out.extend(per_pair.into_iter().flatten().map(|v| (v, None)));
        out
    }
}

impl CandidateGenerator for Comprehensive {
    fn candidates(&self, scenario: &Scenario) -> Vec<Candidate> {
        let delta = self.nudge * scenario.camera.r_max;
        // Points closer than a thousandth of the nudge are one candidate.
        let cell = delta * 1e-3;
        let mut seen = FxHashSet::default();
        let mut out = Vec::new();
        for (v, source) in self.vertices(scenario) {
            for position in v.probes(delta).into_iter().skip(1) {
                let key = (
                    (position.x / cell).round() as i64,
                    (position.y / cell).round() as i64,
                );
                if seen.insert(key) {
                    out.push(Candidate { position, source });
                }
            }
        }
        out
    }
}

/// The intersection of two bounding boxes, if they meet.
fn overlap(a: Option<(DVec2, DVec2)>, b: Option<(DVec2, DVec2)>) -> Option<(DVec2, DVec2)> {
    let ((a0, a1), (b0, b1)) = (a?, b?);
    let (lo, hi) = (a0.max(b0), a1.min(b1));
    (lo.x <= hi.x && lo.y <= hi.y).then_some((lo, hi))
}

/// Every crossing of a curve of `xs` with a curve of `ys`, with both tangents, into `out`.
fn crossings(xs: &[Curve], ys: &[Curve], out: &mut Vec<Vertex>) {
    let ybox: Vec<_> = ys.iter().map(Curve::bbox).collect();
    for x in xs {
        let xb = x.bbox();
        for (y, &yb) in ys.iter().zip(&ybox) {
            if overlap(Some(xb), Some(yb)).is_none() {
                continue;
            }
            for c in x.crossings(y) {
                out.push(Vertex {
                    point: c.point,
                    tangents: [x.tangent(c.s), y.tangent(c.u)],
                });
            }
        }
    }
}

/// The AOV arcs of targets `i` and `j`: for each diagonal `(p, q)` between their features'
/// end points, the two arcs from which `pq` subtends exactly θ (none when θ ≥ π).
pub fn aov_arcs(scenario: &Scenario, i: usize, j: usize) -> Vec<Curve> {
    let theta = scenario.camera.aov;
    if theta >= PI {
        return Vec::new();
    }
    let (fi, fj) = (scenario.targets[i].feature(), scenario.targets[j].feature());
    let mut arcs = Vec::with_capacity(8);
    for p in [fi.a, fi.b] {
        for q in [fj.a, fj.b] {
            arcs.extend(
                [chord_arc(p, q, theta), chord_arc(q, p, theta)]
                    .into_iter()
                    .flatten(),
            );
        }
    }
    arcs
}

/// The arc left of `p → q` from which the chord `pq` is seen at angle `theta ∈ (0, π)`.
fn chord_arc(p: DVec2, q: DVec2, theta: f64) -> Option<Curve> {
    let d = q - p;
    let len = d.length();
    if len == 0.0 {
        return None;
    }
    let left = d.perp() / len;
    let centre = (p + q) * 0.5 + left * (len / (2.0 * theta.tan()));
    Some(Curve::Arc {
        centre,
        radius: len / (2.0 * theta.sin()),
        start: polar(q - centre),
        sweep: TAU - 2.0 * theta,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::angle_between;

    #[test]
    fn aov_arcs_see_their_chord_at_theta() {
        for deg in [30.0f64, 60.0, 90.0, 120.0, 170.0] {
            let theta = deg.to_radians();
            let (p, q) = (DVec2::new(0.3, -0.2), DVec2::new(2.0, 1.1));
            for arc in [chord_arc(p, q, theta), chord_arc(q, p, theta)] {
                let arc = arc.unwrap();
                for s in [0.1, 0.3, 0.5, 0.7, 0.9] {
                    let x = arc.at(s);
                    let seen = angle_between(p - x, q - x);
                    assert!((seen - theta).abs() < 1e-9, "{deg}° at {s}: {seen}");
                }
                assert!(arc.at(0.0).distance(q) < 1e-9 || arc.at(0.0).distance(p) < 1e-9);
            }
        }
    }
}
