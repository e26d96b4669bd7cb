//! Replanning latency of a watch: what one replan computes for 50 moving targets — the
//! planner's configurations on the predicted scene, the offers a drone can hold, and the
//! pairing of 10 drones with them ([`assign_views_bounded`], each move priced as flown:
//! [`approach_s`], straight or round the buildings at the watch altitude) — in 2D (50 random
//! targets, BCPF and the sweep) and in 3D (a walking plaza of 50 people at the 3 altitudes
//! `argus generate --plaza --walk` writes, the slice planner). The pairing alone is measured
//! beside each, in the same run, and so is one local search of the 10 drones' watches
//! ([`refine_all`], what each tracking drone does every second between replans), and the
//! replan with the BCPF boundaries sampled as finely as a static plan's (the baseline of
//! [`WATCH_EPS_A`]), and what the offers' poses cover by [`Checker::covered`] against every
//! target put to the predicate in turn (its baseline).
//!
//! `cargo bench -p argus-sim --bench replan`

use argus_3d::generate::{plaza, PlazaOptions};
use argus_core::generate::{generate, GenerateOptions};
use argus_core::{file, PlanOptions, Scenario};
use argus_sim::approach::{approach_bound_s, approach_s, DETOUR_CLEARANCE_M};
use argus_sim::checker::Checker;
use argus_sim::detour::DetourCache;
use argus_sim::path::CLEARANCE_M;
use argus_sim::refine::{refine_all, REFINE_MARGIN};
use argus_sim::surveil::{
    assign_views_bounded, choose, default_planner, offers, sampled_planner, WATCH_EPS_A,
};
use argus_sim::watch::Watch;
use criterion::{criterion_group, criterion_main, Criterion};
use glam::DVec3;

fn flat() -> Scenario {
    let f = generate(&GenerateOptions {
        targets: 50,
        seed: 3,
        width: 60.0,
        height: 60.0,
        ..Default::default()
    })
    .expect("generate");
    file::validate_scenario(&f, "flat-50").expect("valid")
}

fn solid() -> Scenario {
    let f = plaza(&PlazaOptions {
        seed: 3,
        people: 50,
        walk_mps: Some(0.8),
        ..Default::default()
    })
    .expect("plaza");
    file::validate_scenario(&f, "plaza-50").expect("valid")
}

fn replan(s: &Scenario, altitude: f64, eps_a: f64) -> Vec<Option<usize>> {
    let sets = sampled_planner(s, eps_a).expect("plan");
    let all = offers(&sets, s, altitude, CLEARANCE_M);
    pair(s, &all)
}

fn pair(s: &Scenario, all: &[argus_sim::watch::Offer]) -> Vec<Option<usize>> {
    let drones: Vec<usize> = (0..10).collect();
    let at = |k: usize| DVec3::new(5.0 * k as f64, -5.0, 4.0);
    let detours = DetourCache::new(s, DETOUR_CLEARANCE_M);
    assign_views_bounded(
        all,
        s.targets.len(),
        &drones,
        |k, c| approach_bound_s(at(k), all[c].position, 4.0),
        |k, c| {
            let clearance = Watch::clearance_for(4.0);
            approach_s(s, at(k), all[c].position, 4.0, clearance, (k, 10), &detours)
                .unwrap_or(f64::INFINITY)
        },
    )
}

fn bench_replan(c: &mut Criterion) {
    let mut group = c.benchmark_group("replan, 50 moving targets, 10 drones");
    group.sample_size(20);
    for (name, s, altitude) in [("2D", flat(), 2.0), ("3D", solid(), 4.0)] {
        group.bench_function(format!("{name}: plan, offers and pairing"), |b| {
            b.iter(|| replan(&s, altitude, WATCH_EPS_A))
        });
        group.bench_function(
            format!("{name}: the same, BCPF sampled as a static plan is (baseline)"),
            |b| b.iter(|| replan(&s, altitude, PlanOptions::default().eps_a)),
        );
        let all = offers(&default_planner(&s).unwrap(), &s, altitude, CLEARANCE_M);
        group.bench_function(format!("{name}: pairing alone"), |b| {
            b.iter(|| pair(&s, &all))
        });
        let watches: Vec<Watch> = choose(&all, s.targets.len(), 10)
            .into_iter()
            .map(|c| all[c].watch(&s, 0.0, Watch::clearance_for(4.0)))
            .collect();
        let narrowed = argus_core::Scenario {
            camera: REFINE_MARGIN.narrow(&s.camera),
            ..s.clone()
        };
        group.bench_function(format!("{name}: local search of 10 watches"), |b| {
            b.iter(|| {
                let mut moved = watches.clone();
                let mut held: Vec<&mut Watch> = moved.iter_mut().collect();
                refine_all(&Checker::new(&narrowed), &mut held, &[], 4.0, 1.0);
                moved
            })
        });
        let checker = Checker::new(&s);
        group.bench_function(format!("{name}: what the offers' poses cover"), |b| {
            b.iter(|| {
                all.iter()
                    .map(|o| checker.covered(o.position, o.yaw, o.tilt).len())
                    .sum::<usize>()
            })
        });
        group.bench_function(
            format!("{name}: the same, every target put to the predicate (baseline)"),
            |b| {
                b.iter(|| {
                    all.iter()
                        .map(|o| {
                            (0..s.targets.len())
                                .filter(|&t| checker.covers(o.position, o.yaw, o.tilt, t))
                                .count()
                        })
                        .sum::<usize>()
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, bench_replan);
criterion_main!(benches);
