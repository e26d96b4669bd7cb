//! The pose tolerance test is sound: every configuration it accepts covers its targets from
//! every pose of the tolerance set, by the exact predicate. Random scenarios with walls,
//! r_min > 0 and φ < 90°; the configurations of tolerant plans and of tolerant sweeps at random
//! positions, each probed at poses inside the disk and the heading interval, a quarter of them on
//! the boundary circle and at the extreme headings.

use argus_core::file::validate_scenario;
use argus_core::generate::{generate, GenerateOptions};
use argus_core::model::PoseTolerance;
use argus_core::sweep::sweep;
use argus_core::{plan, verify, CameraPose, Coverage, Method, PlanOptions, Scenario};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// Poses probed per accepted (configuration, target) pair.
const PROBES: usize = 1000;

/// A random scenario of the paper's study, with a random camera and tolerance.
fn scenario(case: u64, rng: &mut ChaCha8Rng) -> Scenario {
    let f = generate(&GenerateOptions {
        targets: rng.random_range(4..=25),
        seed: case,
        width: 40.0,
        height: 40.0,
        aov_deg: rng.random_range(40.0..150.0),
        r_max: rng.random_range(8.0..25.0),
        obstacles: rng.random_range(0..=6),
        ..GenerateOptions::default()
    })
    .unwrap();
    let mut s = validate_scenario(&f, "random").unwrap();
    if rng.random_bool(0.5) {
        s.camera.r_min = rng.random_range(0.5..3.0);
    }
    if rng.random_bool(0.5) {
        s.camera.max_view_angle = rng.random_range(30f64..89.0).to_radians();
    }
    s.camera.tolerance = PoseTolerance::planar(
        rng.random_range(0.02..2.0),
        rng.random_range(0.0..5f64).to_radians(),
    );
    s
}

/// A pose of the tolerance set of `pose`: in the disk (on its circle a quarter of the time) and
/// within the heading interval (at an end a quarter of the time).
fn perturbed(pose: &CameraPose, tol: PoseTolerance, rng: &mut ChaCha8Rng) -> CameraPose {
    let r = if rng.random_bool(0.25) {
        tol.horizontal
    } else {
        tol.horizontal * rng.random::<f64>().sqrt()
    };
    let turn = if rng.random_bool(0.25) {
        if rng.random_bool(0.5) {
            tol.heading
        } else {
            -tol.heading
        }
    } else {
        rng.random_range(-1.0..=1.0) * tol.heading
    };
    CameraPose {
        position: pose.position + DVec2::from_angle(rng.random_range(0.0..TAU)) * r,
        heading: pose.heading + turn,
    }
}

/// Probes `probes` poses of every accepted (pose, target) pair; returns (pairs, failures).
fn probe(
    s: &Scenario,
    pairs: &[(CameraPose, usize)],
    probes: usize,
    rng: &mut ChaCha8Rng,
) -> (usize, Vec<String>) {
    let exact_scenario = s.with_tolerance(PoseTolerance::default());
    let exact = Coverage::new(&exact_scenario);
    let mut failures = Vec::new();
    for (pose, t) in pairs {
        for _ in 0..probes {
            let p = perturbed(pose, s.camera.tolerance, rng);
            if let Err(f) = exact.check(&p, *t) {
                failures.push(format!(
                    "{}: {pose:?} accepted for {}, but {p:?} fails: {}",
                    s.name,
                    s.targets[*t].id,
                    f.describe(s)
                ));
            }
        }
    }
    (pairs.len(), failures)
}

#[test]
fn every_accepted_configuration_covers_from_every_pose_of_its_tolerance() {
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    let (mut pairs, mut failures) = (0, Vec::new());
    for case in 0..24 {
        let s = scenario(case, &mut rng);
        let coverage = Coverage::new(&s);
        // The planner's cameras, which must pass verify at the plan's tolerance.
        let p = plan(&s, &PlanOptions::default()).unwrap();
        assert!(
            verify(&s, &p).passed(),
            "case {case}: the tolerant plan fails"
        );
        let mut accepted: Vec<(CameraPose, usize)> = Vec::new();
        for c in &p.cameras {
            let pose = argus_core::verify::pose_of(c);
            accepted.extend(
                c.covers
                    .iter()
                    .map(|id| (pose, s.target_index(id).unwrap())),
            );
        }
        // And the sweep's configurations at random positions near the targets.
        for _ in 0..40 {
            let t = &s.targets[rng.random_range(0..s.targets.len())];
            let at = t.midpoint()
                + DVec2::from_angle(rng.random_range(0.0..TAU))
                    * rng.random_range(0.0..s.camera.r_max);
            for c in sweep(&coverage, at) {
                let pose = CameraPose::from_degrees(c.position, c.heading_deg);
                for &t in &c.covers {
                    assert_eq!(coverage.check(&pose, t as usize), Ok(()));
                    accepted.push((pose, t as usize));
                }
            }
        }
        let (n, f) = probe(&s, &accepted, PROBES, &mut rng);
        pairs += n;
        failures.extend(f);
    }
    assert!(pairs > 500, "only {pairs} accepted pairs were probed");
    assert!(
        failures.is_empty(),
        "{} of {} probes failed, e.g.\n{}",
        failures.len(),
        pairs * PROBES,
        failures[..failures.len().min(5)].join("\n")
    );
}

#[test]
fn a_tolerance_is_what_the_plan_claims_and_verify_checks() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut s = scenario(7, &mut rng);
    s.camera.tolerance = PoseTolerance::planar(1.0, 2f64.to_radians());
    let p = plan(&s, &PlanOptions::default()).unwrap();
    let recorded = p.tolerance.expect("a tolerant plan records its tolerance");
    assert_eq!((recorded.position_m, recorded.heading_deg), (1.0, 2.0));
    // Verify reads the plan's tolerance, not the scenario's.
    let exact = s.with_tolerance(PoseTolerance::default());
    assert!(verify(&exact, &p).passed());
    // The exact plan's cameras sit on field boundaries: at 1 m most of them lose a target.
    let mut nominal = plan(&exact, &PlanOptions::default()).unwrap();
    assert!(nominal.tolerance.is_none());
    assert!(verify(&exact, &nominal).passed());
    nominal.tolerance = p.tolerance;
    assert!(!verify(&exact, &nominal).passed());
}

#[test]
fn a_tolerance_no_camera_can_hold_leaves_every_target_uncoverable_with_its_reason() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut s = scenario(2, &mut rng);
    // Wider than the range: no disk of radius r_max fits any field.
    s.camera.tolerance = PoseTolerance::planar(s.camera.r_max, 0.0);
    for method in [Method::Bcpf, Method::Grid] {
        let p = plan(
            &s,
            &PlanOptions {
                method,
                ..PlanOptions::default()
            },
        )
        .unwrap();
        assert!(p.cameras.is_empty(), "{method}");
        assert_eq!(p.uncoverable.len(), s.targets.len(), "{method}");
        assert!(p
            .uncoverable
            .iter()
            .all(|u| u.reason.contains("pose tolerance")));
        assert!(verify(&s, &p).passed());
    }
}
