//! The grid baseline (paper §7.2): candidates on a uniform ε × ε grid over the targets'
//! bounding box grown by `r_max`.

use super::{Candidate, CandidateGenerator};
use crate::model::Scenario;
use glam::DVec2;

/// Grid sampling with spacing `eps` metres (the paper uses 10, 5 and 2 m).
///
/// ```
/// use argus_core::candidates::{CandidateGenerator, GridSampling};
/// use argus_core::{Camera, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
///     ..Scenario::new("one", Camera::new_deg(90.0, 10.0))
/// };
/// // The box [-10, 11] × [-10, 10] at 5 m: 5 × 5 points.
/// assert_eq!(GridSampling { eps: 5.0 }.candidates(&s).len(), 25);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridSampling {
    /// Grid spacing, metres.
    pub eps: f64,
}

impl CandidateGenerator for GridSampling {
    fn candidates(&self, scenario: &Scenario) -> Vec<Candidate> {
        let Some((lo, hi)) = scenario.target_bbox() else {
            return Vec::new();
        };
        let grow = DVec2::splat(scenario.camera.r_max);
        let (lo, hi) = (lo - grow, hi + grow);
        let nx = ((hi.x - lo.x) / self.eps).floor() as usize + 1;
        let ny = ((hi.y - lo.y) / self.eps).floor() as usize + 1;
        let mut out = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                out.push(Candidate {
                    position: lo + DVec2::new(i as f64, j as f64) * self.eps,
                    source: None,
                });
            }
        }
        out
    }
}
