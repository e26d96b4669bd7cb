//! How a plan fares when the drones are not exactly where it sends them: every camera moved and
//! turned by a random error within given bounds, every target checked by the exact predicate,
//! over many trials (the figures of docs/results.md, "Positioning tolerance").
//!
//! Each trial moves every camera independently, uniformly within the horizontal disk of the
//! error's radius (and uniformly within its vertical half-height), and turns its heading (and
//! tilt) uniformly within the error's angle either way. Trial `k` draws from its own ChaCha8
//! stream of the seed, so the result does not depend on the thread count.

use crate::file::{Plan, PlannedCamera};
use crate::model::{PoseTolerance, Scenario};
use crate::verify::pose_of;
use crate::Coverage;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::f64::consts::TAU;

/// What the trials found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Perturbed {
    /// Trials run.
    pub trials: usize,
    /// Targets counted in each trial: those the plan does not list as uncoverable.
    pub targets: usize,
    /// Mean fraction of those covered, over the trials.
    pub mean: f64,
    /// Smallest fraction covered in any trial.
    pub worst: f64,
    /// Trials in which every counted target was covered.
    pub complete: usize,
}

/// `camera` moved by one random draw within `error`.
pub fn perturb(
    camera: &PlannedCamera,
    error: PoseTolerance,
    rng: &mut ChaCha8Rng,
) -> PlannedCamera {
    let r = error.horizontal * rng.random::<f64>().sqrt();
    let offset = glam::DVec2::from_angle(rng.random_range(0.0..TAU)) * r;
    let mut moved = camera.clone();
    moved.position.xy = (camera.position.xy() + offset).to_array();
    if let Some(z) = &mut moved.position.z {
        *z += error.vertical * rng.random_range(-1.0..=1.0);
    }
    moved.heading_deg += error.heading.to_degrees() * rng.random_range(-1.0..=1.0);
    if let Some(tilt) = &mut moved.tilt_deg {
        *tilt += error.tilt.to_degrees() * rng.random_range(-1.0..=1.0);
    }
    moved
}

/// Run `trials` trials of `plan` under `error`, `covers(camera, target)` deciding coverage from
/// a moved camera (the 2D or 3D exact predicate).
pub fn perturbed_with(
    scenario: &Scenario,
    plan: &Plan,
    error: PoseTolerance,
    trials: usize,
    seed: u64,
    covers: impl Fn(&PlannedCamera, usize) -> bool + Sync,
) -> Perturbed {
    let counted: Vec<usize> = (0..scenario.targets.len())
        .filter(|&t| {
            let id = &scenario.targets[t].id;
            !plan.uncoverable.iter().any(|u| &u.target == id)
        })
        .collect();
    let fractions: Vec<f64> = (0..trials)
        .into_par_iter()
        .map(|k| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(k as u64);
            let moved: Vec<PlannedCamera> = plan
                .cameras
                .iter()
                .map(|c| perturb(c, error, &mut rng))
                .collect();
            let covered = counted
                .iter()
                .filter(|&&t| moved.iter().any(|c| covers(c, t)))
                .count();
            if counted.is_empty() {
                1.0
            } else {
                covered as f64 / counted.len() as f64
            }
        })
        .collect();
    Perturbed {
        trials,
        targets: counted.len(),
        mean: fractions.iter().sum::<f64>() / trials.max(1) as f64,
        worst: fractions.iter().copied().fold(1.0, f64::min),
        complete: fractions.iter().filter(|&&f| f == 1.0).count(),
    }
}

/// [`perturbed_with`] for a 2D plan and the 2D exact predicate (the poses as perturbed, no
/// tolerance).
///
/// ```
/// use argus_core::model::PoseTolerance;
/// use argus_core::perturb::perturbed;
/// use argus_core::{plan, Camera, PlanOptions, Scenario, Target};
/// use glam::DVec2;
/// let mut s = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
///     ..Scenario::new("one", Camera::new_deg(90.0, 10.0))
/// };
/// let error = PoseTolerance::planar(0.5, 2f64.to_radians());
/// s.camera.tolerance = error;
/// let p = plan(&s, &PlanOptions::default()).unwrap();
/// let r = perturbed(&s, &p, error, 200, 1);
/// assert_eq!((r.complete, r.worst), (200, 1.0)); // planned for that error: always covered
/// ```
pub fn perturbed(
    scenario: &Scenario,
    plan: &Plan,
    error: PoseTolerance,
    trials: usize,
    seed: u64,
) -> Perturbed {
    let exact = scenario.with_tolerance(PoseTolerance::default());
    let coverage = Coverage::new(&exact);
    perturbed_with(scenario, plan, error, trials, seed, |c, t| {
        coverage.check(&pose_of(c), t).is_ok()
    })
}
