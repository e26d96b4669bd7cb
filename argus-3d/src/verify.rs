//! Checking a 3D plan with the 3D predicate (what `argus verify` does for 3D scenarios).

use crate::coverage::{Coverage3, Pose3};
use argus_core::file::{Plan, PlannedCamera};
use argus_core::model::PoseTolerance;
use argus_core::perturb::{perturbed_with, Perturbed};
use argus_core::{verify_with, Scenario, Verification};

/// The pose of a planned camera, exactly as every 3D checker reads it: a 2D position flies at
/// altitude 0 and a missing tilt is horizontal.
pub fn pose_of(camera: &PlannedCamera) -> Pose3 {
    Pose3::from_degrees(
        camera.position.with_altitude(0.0),
        camera.heading_deg,
        camera.tilt_deg.unwrap_or(0.0),
    )
}

/// Check `plan` against the 3D `scenario` with [`Coverage3::check`], at the pose tolerance the
/// plan records (as [`argus_core::verify()`] does). Ids in the plan must
/// exist in the scenario ([`argus_core::file::check_plan`]).
///
/// ```
/// use argus_3d::{plan, verify, Options};
/// use argus_core::{Camera, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![Target::facing_left("p1", DVec2::ZERO, DVec2::X * 0.5).standing(0.0, 1.8)],
///     ..Scenario::new("one", Camera::new_deg(90.0, 25.0))
/// };
/// let mut p = plan(&s, &Options::default()).unwrap();
/// assert!(verify(&s, &p).passed());
/// p.cameras[0].tilt_deg = Some(80.0); // look at the sky
/// assert!(!verify(&s, &p).passed());
/// ```
pub fn verify(scenario: &Scenario, plan: &Plan) -> Verification {
    let claimed = scenario.with_tolerance(plan.pose_tolerance());
    let coverage = Coverage3::new(&claimed);
    let poses: Vec<Pose3> = plan.cameras.iter().map(pose_of).collect();
    verify_with(scenario, plan, |c, t| coverage.check(&poses[c], t))
}

/// [`argus_core::perturb::perturbed_with`] for a 3D plan and [`Coverage3::check`]: how much
/// of the scenario the plan still covers when every camera is off its pose by a random error
/// within `error`.
pub fn perturbed(
    scenario: &Scenario,
    plan: &Plan,
    error: PoseTolerance,
    trials: usize,
    seed: u64,
) -> Perturbed {
    let exact = scenario.with_tolerance(PoseTolerance::default());
    let coverage = Coverage3::new(&exact);
    perturbed_with(scenario, plan, error, trials, seed, |c, t| {
        coverage.check(&pose_of(c), t).is_ok()
    })
}
