//! Checking a plan against its scenario with the coverage predicate (what `argus verify`
//! prints).

use crate::coverage::{CameraPose, Coverage, Failure};
use crate::file::Plan;
use crate::model::Scenario;
use std::fmt::Write as _;

/// What the plan does for one target.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetStatus {
    /// Fully covered by this camera (index into `plan.cameras`; the first that covers it).
    Covered {
        /// Camera index.
        camera: usize,
    },
    /// Listed as uncoverable by the plan, and no camera covers it.
    ListedUncoverable {
        /// The plan's reason.
        reason: String,
    },
    /// Not covered: the failure for the camera that claims it, or else the nearest camera.
    NotCovered {
        /// The camera whose failure is shown; `None` when the plan has no camera.
        camera: Option<usize>,
        /// The condition that fails for that camera.
        failure: Option<Failure>,
    },
}

/// A camera's `covers` entry that is false.
#[derive(Debug, Clone, PartialEq)]
pub struct FalseClaim {
    /// Camera index.
    pub camera: usize,
    /// Target index.
    pub target: usize,
    /// Why it does not cover it.
    pub failure: Failure,
}

/// The verdict on a plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Verification {
    /// One status per target, in scenario order.
    pub targets: Vec<TargetStatus>,
    /// `covers` entries that the predicate rejects.
    pub false_claims: Vec<FalseClaim>,
    /// Cameras no drone's route visits (only when the plan has routes).
    pub unrouted: Vec<usize>,
}

impl Verification {
    /// Every target not listed as uncoverable is covered, and every `covers` entry is true.
    pub fn passed(&self) -> bool {
        self.false_claims.is_empty()
            && self.unrouted.is_empty()
            && self
                .targets
                .iter()
                .all(|s| !matches!(s, TargetStatus::NotCovered { .. }))
    }

    /// Number of targets covered.
    pub fn covered(&self) -> usize {
        self.targets
            .iter()
            .filter(|s| matches!(s, TargetStatus::Covered { .. }))
            .count()
    }

    /// A human-readable report: one line per target, then false claims, then a summary.
    pub fn report(&self, scenario: &Scenario, plan: &Plan) -> String {
        let mut out = String::new();
        let width = scenario
            .targets
            .iter()
            .map(|t| t.id.len())
            .max()
            .unwrap_or(0);
        for (t, status) in self.targets.iter().enumerate() {
            let id = &scenario.targets[t].id;
            let line = match status {
                TargetStatus::Covered { camera } => {
                    format!("covered by {}", plan.cameras[*camera].id)
                }
                TargetStatus::ListedUncoverable { reason } => format!("uncoverable: {reason}"),
                TargetStatus::NotCovered { camera, failure } => match (camera, failure) {
                    (Some(c), Some(f)) => format!(
                        "NOT COVERED: {}: {}",
                        plan.cameras[*c].id,
                        f.describe(scenario)
                    ),
                    _ => "NOT COVERED: the plan has no camera".to_string(),
                },
            };
            let _ = writeln!(out, "{id:<width$}  {line}");
        }
        for c in &self.false_claims {
            let _ = writeln!(
                out,
                "{} claims {} but: {}",
                plan.cameras[c.camera].id,
                scenario.targets[c.target].id,
                c.failure.describe(scenario)
            );
        }
        for &c in &self.unrouted {
            let _ = writeln!(out, "{} is in no drone's route", plan.cameras[c].id);
        }
        if !plan.routes.is_empty() {
            let drones = crate::file::by_drone(&plan.routes);
            let flying = drones
                .iter()
                .filter(|d| d.iter().any(|r| !r.cameras.is_empty()))
                .count();
            let makespan = plan.routes.iter().map(|r| r.end_s()).fold(0.0, f64::max);
            let sorties = plan.routes.iter().filter(|r| !r.cameras.is_empty()).count();
            let _ = writeln!(
                out,
                "routes: {} drones ({} flying{}), makespan {:.1} s",
                drones.len(),
                flying,
                if sorties > flying {
                    format!(", {sorties} sorties")
                } else {
                    String::new()
                },
                makespan
            );
        }
        let listed = self
            .targets
            .iter()
            .filter(|s| matches!(s, TargetStatus::ListedUncoverable { .. }))
            .count();
        let _ = writeln!(
            out,
            "{}: {} of {} targets covered by {} cameras, {} listed uncoverable, {} false claims",
            if self.passed() { "PASS" } else { "FAIL" },
            self.covered(),
            scenario.targets.len(),
            plan.cameras.len(),
            listed,
            self.false_claims.len()
        );
        out
    }
}

/// The pose of a planned camera, exactly as every checker reads it.
pub fn pose_of(camera: &crate::file::PlannedCamera) -> CameraPose {
    CameraPose::from_degrees(camera.position.xy(), camera.heading_deg)
}

/// Check `plan` against `scenario`, with the pose tolerance the plan records (none: the poses
/// exactly as written), whatever the scenario's camera says. Ids in the plan must exist in the
/// scenario ([`crate::file::check_plan`]). To check at another tolerance, set the plan's.
///
/// ```
/// use argus_core::{plan, verify, Camera, PlanOptions, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::new(0.4, 0.0))],
///     ..Scenario::new("one", Camera::new_deg(75.0, 2.0))
/// };
/// let mut p = plan(&s, &PlanOptions::default()).unwrap();
/// assert!(verify(&s, &p).passed());
/// p.cameras[0].heading_deg += 180.0; // look away
/// assert!(!verify(&s, &p).passed());
/// ```
pub fn verify(scenario: &Scenario, plan: &Plan) -> Verification {
    let claimed = scenario.with_tolerance(plan.pose_tolerance());
    let coverage = Coverage::new(&claimed);
    let poses: Vec<CameraPose> = plan.cameras.iter().map(pose_of).collect();
    verify_with(scenario, plan, |c, t| coverage.check(&poses[c], t))
}

/// Check `plan` against `scenario` with any predicate: `check(camera, target)` (indices into
/// `plan.cameras` and `scenario.targets`). The 3D checker uses it with its own predicate.
pub fn verify_with(
    scenario: &Scenario,
    plan: &Plan,
    check: impl Fn(usize, usize) -> Result<(), Failure>,
) -> Verification {
    let mut false_claims = Vec::new();
    for (c, cam) in plan.cameras.iter().enumerate() {
        for id in &cam.covers {
            if let Some(t) = scenario.target_index(id) {
                if let Err(failure) = check(c, t) {
                    false_claims.push(FalseClaim {
                        camera: c,
                        target: t,
                        failure,
                    });
                }
            }
        }
    }
    let targets = (0..scenario.targets.len())
        .map(|t| {
            let results: Vec<Result<(), Failure>> =
                (0..plan.cameras.len()).map(|c| check(c, t)).collect();
            if let Some(camera) = results.iter().position(|r| r.is_ok()) {
                return TargetStatus::Covered { camera };
            }
            let id = &scenario.targets[t].id;
            if let Some(u) = plan.uncoverable.iter().find(|u| &u.target == id) {
                return TargetStatus::ListedUncoverable {
                    reason: u.reason.clone(),
                };
            }
            let claimant = plan.cameras.iter().position(|c| c.covers.contains(id));
            let m = scenario.targets[t].midpoint();
            let nearest = plan
                .cameras
                .iter()
                .enumerate()
                .min_by(|a, b| {
                    a.1.position
                        .xy()
                        .distance(m)
                        .total_cmp(&b.1.position.xy().distance(m))
                })
                .map(|(i, _)| i);
            let camera = claimant.or(nearest);
            TargetStatus::NotCovered {
                camera,
                failure: camera.and_then(|c| results[c].err()),
            }
        })
        .collect();
    let unrouted = if plan.routes.is_empty() {
        Vec::new()
    } else {
        (0..plan.cameras.len())
            .filter(|&c| {
                !plan
                    .routes
                    .iter()
                    .any(|r| r.cameras.contains(&plan.cameras[c].id))
            })
            .collect()
    };
    Verification {
        targets,
        false_claims,
        unrouted,
    }
}
