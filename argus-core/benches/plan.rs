//! BCPF planning on the paper's scenarios (§7.2): paper-large (80 targets, r_max 30) and 140
//! random targets at the nominal values (100 × 100 m, θ = 100°, r_max = 30, ε_a = 0.1).
//!
//! The same 140 targets with a pose tolerance of 1.5 m and 3°, beside them in the same run.
//!
//! The comprehensive discretisation (`approx`) and the exact optimum on 25 random targets
//! (r_max 20, θ 100°: the paper's MATLAB needed over a minute), with BCPF sampling on the same
//! scenario as the baseline in the same run.
//!
//! `cargo bench -p argus-core --bench plan`

use argus_core::generate::{generate, GenerateOptions};
use argus_core::model::PoseTolerance;
use argus_core::{file, plan, Method, PlanOptions, Scenario};
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;

fn random(targets: usize, seed: u64) -> Scenario {
    random_with(targets, seed, GenerateOptions::default())
}

fn random_with(targets: usize, seed: u64, o: GenerateOptions) -> Scenario {
    let f = generate(&GenerateOptions { targets, seed, ..o }).expect("generate");
    file::validate_scenario(&f, "random").expect("valid")
}

fn bench_plan(c: &mut Criterion) {
    let dataset = Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets/paper-large.json");
    let large = file::read_scenario(&dataset).expect("paper-large");
    let r140 = random(140, 7);
    let options = PlanOptions::default();
    let mut group = c.benchmark_group("bcpf");
    group.sample_size(30);
    group.bench_function("paper-large (80 targets)", |b| {
        b.iter(|| plan(&large, &options).unwrap())
    });
    group.bench_function("random 140 targets", |b| {
        b.iter(|| plan(&r140, &options).unwrap())
    });
    // Baseline in the same run: the paper's greedy selection instead of the near-optimal one.
    let greedy = PlanOptions {
        selector: argus_core::planner::Selector::Greedy,
        ..PlanOptions::default()
    };
    group.bench_function("random 140 targets, greedy", |b| {
        b.iter(|| plan(&r140, &greedy).unwrap())
    });
    // Baseline in the same run: the middle of each feasible arc instead of the f1 heading.
    let middle = PlanOptions {
        heading: argus_core::sweep::HeadingRule::Middle,
        ..PlanOptions::default()
    };
    group.bench_function("random 140 targets, heading mid", |b| {
        b.iter(|| plan(&r140, &middle).unwrap())
    });
    // The same targets planned for a pose tolerance of 1.5 m and 3° (every configuration
    // covering from every pose within it), against the plain 140 above in the same run.
    let robust = r140.with_tolerance(PoseTolerance::planar(1.5, 3f64.to_radians()));
    group.bench_function("random 140 targets, tolerance 1.5 m 3°", |b| {
        b.iter(|| plan(&robust, &options).unwrap())
    });
    group.finish();
}

fn bench_approx(c: &mut Criterion) {
    let small = random_with(
        25,
        1,
        GenerateOptions {
            r_max: 20.0,
            aov_deg: 100.0,
            ..GenerateOptions::default()
        },
    );
    let mut group = c.benchmark_group("comprehensive, 25 targets (r_max 20, θ 100°)");
    group.sample_size(20);
    for method in [Method::Bcpf, Method::Approx, Method::Exact] {
        let options = PlanOptions {
            method,
            ..PlanOptions::default()
        };
        group.bench_function(method.name(), |b| {
            b.iter(|| plan(&small, &options).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_plan, bench_approx);
criterion_main!(benches);
