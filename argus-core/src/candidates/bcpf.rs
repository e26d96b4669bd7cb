//! BCPF sampling (paper §6.1.2): candidates along the boundary of every target's BCPF.

use super::{Candidate, CandidateGenerator};
use crate::bcpf::Bcpf;
use crate::model::{Camera, Scenario, Target};
use glam::DVec2;
use rayon::prelude::*;

/// Candidates on the boundary of each target's BCPF, and inward on range arcs every `eps_r`.
///
/// * Every boundary curve (range arcs, AOV arc, facing rays, `r_min` capsule) is sampled at
///   arc-length spacing `eps_a · r_max`, which is an angular step of `eps_a` on the range
///   arcs; both ends of each curve are included.
/// * Inward layers: the range arcs again at `r_max − k·eps_r` for `k = 1, 2, …` while they
///   still meet the field (none with the default `eps_r = r_max`).
/// * The axis point: on the target's pose at the middle of the distances the field allows,
///   the most forgiving place to see the target from.
///
/// Samples are taken on the BCPF with every limit tightened by [`BcpfSampling::INSET`] (relative
/// to `r_max`, and the same number in radians for angles), so they lie strictly inside the real
/// field instead of on the limit where rounding decides.
///
/// ```
/// use argus_core::candidates::{BcpfSampling, CandidateGenerator};
/// use argus_core::{Camera, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
///     ..Scenario::new("one", Camera::new_deg(100.0, 30.0))
/// };
/// let c = BcpfSampling::default().candidates(&s);
/// assert!(c.len() > 30);
/// assert!(c.iter().all(|c| c.position.y > 0.0)); // all in front
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BcpfSampling {
    /// Angular step on the range arcs, radians (paper: 0.1 or 0.01).
    pub eps_a: f64,
    /// Radial step between inward layers, metres; `None` means `r_max` (no inner layer).
    pub eps_r: Option<f64>,
}

impl Default for BcpfSampling {
    fn default() -> Self {
        BcpfSampling {
            eps_a: 0.1,
            eps_r: None,
        }
    }
}

impl BcpfSampling {
    /// How far inside the field samples are taken, relative to `r_max` (and in radians).
    pub const INSET: f64 = 1e-6;

    /// Candidates for one target, in a fixed order.
    pub fn for_target(&self, scenario: &Scenario, t: usize) -> Vec<DVec2> {
        self.sample(&scenario.targets[t], &scenario.camera)
    }

    /// Candidates on the BCPF of `target` seen with `cam`, in a fixed order. The 3D planner
    /// calls this with the ranges of one altitude.
    pub fn sample(&self, target: &Target, cam: &Camera) -> Vec<DVec2> {
        let field = Bcpf::new(target, cam);
        let Ok((lo, hi)) = field.axis_interval() else {
            return Vec::new();
        };
        let inset = Self::INSET * cam.r_max;
        let tight = field.shrunk(inset, Self::INSET);
        let step = (self.eps_a * cam.r_max).max(1e-9);
        let mut out = Vec::new();
        for curve in tight.boundary_curves() {
            out.extend(curve.sample(step).filter(|p| tight.contains(*p)));
        }
        let eps_r = self.eps_r.unwrap_or(cam.r_max);
        if eps_r > 0.0 {
            // Inner range arcs nearer than the axis interval's start miss the field entirely.
            let mut r = tight.r_max() - eps_r;
            while r >= lo.max(eps_r * 1e-3) {
                for arc in tight.range_arcs(r) {
                    out.extend(arc.sample(step).filter(|p| tight.contains(*p)));
                }
                r -= eps_r;
            }
        }
        let axis = tight.midpoint() + tight.pose() * ((lo + hi) * 0.5);
        if tight.contains(axis) {
            out.push(axis);
        }
        out
    }
}

impl CandidateGenerator for BcpfSampling {
    fn candidates(&self, scenario: &Scenario) -> Vec<Candidate> {
        let per_target: Vec<Vec<DVec2>> = (0..scenario.targets.len())
            .into_par_iter()
            .map(|t| self.for_target(scenario, t))
            .collect();
        per_target
            .into_iter()
            .enumerate()
            .flat_map(|(t, ps)| {
                ps.into_iter().map(move |position| Candidate {
                    position,
                    source: Some(t),
                })
            })
            .collect()
    }
}
