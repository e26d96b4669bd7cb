//! The comprehensive discretisation (`approx`) and the exact optimum over it (`exact`), and the
//! grid baseline: every plan passes the coverage predicate on 100 random scenarios per method,
//! and greedy over the comprehensive set stays close to the optimum (paper §6.1.1, Theorem 2).

use argus_core::file::validate_scenario;
use argus_core::generate::{generate, GenerateOptions};
use argus_core::{plan, verify, Method, PlanOptions, Scenario};
use rand::{Rng, SeedableRng};

/// A random scenario of the paper's study (100 × 100 m, 1 m targets), `n` targets, walls in
/// every other case, and in two cases of three a positive r_min or a φ below 90°.
fn random(rng: &mut impl Rng, case: u64, n: usize) -> Scenario {
    let f = generate(&GenerateOptions {
        targets: n,
        seed: case,
        aov_deg: rng.random_range(40..=140) as f64,
        r_max: rng.random_range(10..=50) as f64,
        obstacles: if case.is_multiple_of(2) {
            0
        } else {
            rng.random_range(1..=8)
        },
        ..Default::default()
    })
    .unwrap();
    let mut s = validate_scenario(&f, "random").unwrap();
    // The generator's camera has r_min 0 and φ 90°: vary both, so the r_min capsule and the
    // narrower facing wedge bound the fields too.
    match case % 3 {
        1 => s.camera.r_min = rng.random_range(0.5..3.0),
        2 => s.camera.max_view_angle = (rng.random_range(40..=85) as f64).to_radians(),
        _ => {}
    }
    s
}

fn planned(s: &Scenario, method: Method) -> argus_core::Plan {
    let p = plan(
        s,
        &PlanOptions {
            method,
            ..Default::default()
        },
    )
    .unwrap();
    let v = verify(s, &p);
    assert!(
        v.passed(),
        "{method} plan of {} fails verify: {v:?}",
        s.name
    );
    p
}

#[test]
fn approx_and_exact_plans_of_random_scenarios_pass_verify() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let (mut approx, mut exact, mut proven) = (0, 0, 0);
    for case in 0..100 {
        let n = rng.random_range(5..=30);
        let s = random(&mut rng, case, n);
        let a = planned(&s, Method::Approx);
        let e = planned(&s, Method::Exact);
        assert!(
            e.cameras.len() <= a.cameras.len(),
            "case {case}: exact {} > approx {}",
            e.cameras.len(),
            a.cameras.len()
        );
        assert_eq!(a.uncoverable.len(), e.uncoverable.len());
        let lb = e.stats.lower_bound.unwrap();
        assert!(lb <= e.cameras.len());
        proven += e.stats.optimal.unwrap() as usize;
        approx += a.cameras.len();
        exact += e.cameras.len();
    }
    assert_eq!(proven, 100, "without a time limit every optimum is proven");
    eprintln!("approx {approx} drones, exact {exact} over 100 scenarios");
}

/// The acceptance figure: on 20 random scenarios with n ≤ 30, greedy over the comprehensive
/// candidates uses on average at most 1.1 × the optimum's drones, and never fewer.
#[test]
fn approx_is_within_ten_percent_of_the_optimum() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20);
    let mut ratio = 0.0;
    for case in 0..20 {
        let n = rng.random_range(10..=30);
        let s = random(&mut rng, 1000 + case, n);
        let a = planned(&s, Method::Approx).cameras.len();
        let e = planned(&s, Method::Exact).cameras.len();
        assert!(a >= e, "case {case}: approx {a} < exact {e}");
        ratio += a as f64 / e.max(1) as f64;
    }
    let mean = ratio / 20.0;
    eprintln!("approx / exact, mean over 20 scenarios: {mean:.3}");
    assert!(mean <= 1.1, "{mean}");
}

#[test]
fn grid_plans_of_random_scenarios_pass_verify() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for case in 0..100 {
        let n = rng.random_range(5..=140);
        let s = random(&mut rng, 500 + case, n);
        let p = plan(
            &s,
            &PlanOptions {
                method: Method::Grid,
                grid_eps: [10.0, 5.0, 2.0][case as usize % 3],
                ..Default::default()
            },
        )
        .unwrap();
        assert!(verify(&s, &p).passed(), "grid, case {case}");
    }
}

/// A target walled in on every side is reported uncoverable by every method, with the wall
/// named, even by the grid (whose candidates belong to no target).
#[test]
fn a_walled_in_target_is_explained_by_every_method() {
    use argus_core::{Camera, Obstacle, Target};
    use glam::DVec2;
    let s = Scenario {
        targets: vec![
            Target::facing_left("inside", DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5)),
            Target::facing_left("outside", DVec2::new(5.0, 0.0), DVec2::new(6.0, 0.0)),
        ],
        obstacles: vec![Obstacle {
            id: "box".into(),
            points: vec![
                DVec2::new(-1.0, -1.0),
                DVec2::new(2.0, -1.0),
                DVec2::new(2.0, 2.0),
                DVec2::new(-1.0, 2.0),
            ],
            closed: true,
            height: None,
        }],
        ..Scenario::new("walled", Camera::new_deg(90.0, 10.0))
    };
    for method in [Method::Bcpf, Method::Grid, Method::Approx, Method::Exact] {
        let p = planned(&s, method);
        assert_eq!(p.cameras.len(), 1, "{method}");
        assert_eq!(p.uncoverable.len(), 1, "{method}");
        let reason = &p.uncoverable[0].reason;
        assert!(reason.contains("box"), "{method}: {reason}");
    }
}
