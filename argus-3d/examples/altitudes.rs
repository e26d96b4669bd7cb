//! Drones needed with the whole altitude band, with each single altitude, at 1.8 m (eye level)
//! and in the 2D model (heights dropped), for plazas generated like `datasets/plaza-3d.json`
//! (seed 1 is that file).
//!
//! ```text
//! cargo run --release -p argus-3d --example altitudes [SEEDS] [uniform] [exact]
//! ```
//!
//! With `uniform`, people are spread over the plaza instead of standing in groups. With `exact`,
//! the band and every single altitude are also solved to optimality over the same candidates
//! (the integer program of `argus_core::set_cover::exact`): what the band could save with a
//! perfect selection, not only with greedy.

use argus_3d::generate::{plaza, PlazaOptions};
use argus_3d::{plan, plan_with_set_system, Options};
use argus_core::file::validate_scenario;
use argus_core::model::Altitudes;
use argus_core::set_cover::{exact, CandidateSet};
use argus_core::Scenario;

/// The optimum cover of `s` flown in `altitudes`, over the slice planner's configurations:
/// (drones, proven optimal).
fn optimum(s: &Scenario, altitudes: Altitudes) -> (usize, bool) {
    let s = Scenario {
        altitudes,
        ..s.clone()
    };
    let (_, system) = plan_with_set_system(&s, &Options::default()).expect("valid options");
    let covers: Vec<Vec<u32>> = system
        .configurations
        .iter()
        .map(|c| {
            c.covers
                .iter()
                .map(|id| s.target_index(id).expect("a target of the scenario") as u32)
                .collect()
        })
        .collect();
    let sets: Vec<CandidateSet<'_>> = covers
        .iter()
        .map(|e| CandidateSet {
            elements: e,
            cost: 0.0,
        })
        .collect();
    let best = exact(s.targets.len(), &sets, Some(120.0)).expect("the solver runs");
    (best.chosen.len(), best.optimal)
}

fn drones(s: &Scenario, altitudes: Altitudes) -> (usize, usize) {
    let s = Scenario {
        altitudes,
        ..s.clone()
    };
    let p = plan(&s, &Options::default()).expect("valid options");
    (p.cameras.len(), p.uncoverable.len())
}

/// The plaza of `seed`, people in `groups` groups (0: spread out).
fn generated(seed: u64, groups: usize) -> Scenario {
    let file = plaza(&PlazaOptions {
        seed,
        groups,
        ..Default::default()
    })
    .expect("the default plaza fits");
    validate_scenario(&file, "plaza").expect("generated plazas are valid")
}

/// One flying altitude.
fn single(h: f64) -> Altitudes {
    Altitudes {
        min: h,
        max: h,
        step: 1.0,
        preferred: None,
    }
}

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .filter(|a| a.parse::<u64>().is_ok())
        .map(|a| a.parse().expect("SEEDS is a number"))
        .unwrap_or(10);
    let args: Vec<String> = std::env::args().collect();
    let groups = if args.iter().any(|a| a == "uniform") {
        0
    } else {
        PlazaOptions::default().groups
    };
    let solve = args.iter().any(|a| a == "exact");
    println!("| seed | band 2–20 m | best single altitude | fixed 10 m | 3D at 1.8 m | 2D model |");
    println!("|---|---|---|---|---|---|");
    let mut totals = [0usize; 5];
    for seed in 1..=seeds {
        let s = generated(seed, groups);
        let band = drones(&s, s.altitudes);
        let (best_h, best) = s
            .altitudes
            .levels()
            .into_iter()
            .map(|h| (h, drones(&s, single(h))))
            .min_by_key(|&(_, (n, u))| (u, n))
            .expect("at least one altitude");
        let fixed = drones(&s, single(10.0));
        let eye = drones(&s, single(1.8));
        let mut flat = s.clone();
        flat.targets.iter_mut().for_each(|t| t.height = None);
        flat.obstacles.iter_mut().for_each(|o| o.height = None);
        let p2 = argus_core::plan(&flat, &Default::default()).expect("default options");
        let two_d = (p2.cameras.len(), p2.uncoverable.len());
        let cell = |(n, u): (usize, usize)| {
            if u == 0 {
                n.to_string()
            } else {
                format!("{n} ({u} uncoverable)")
            }
        };
        println!(
            "| {seed} | {} | {} at {best_h} m | {} | {} | {} |",
            cell(band),
            cell(best),
            cell(fixed),
            cell(eye),
            cell(two_d)
        );
        for (t, v) in totals.iter_mut().zip([band, best, fixed, eye, two_d]) {
            *t += v.0;
        }
    }
    println!(
        "| total | {} | {} | {} | {} | {} |",
        totals[0], totals[1], totals[2], totals[3], totals[4]
    );
    println!(
        "\nband vs best single altitude: {:+.1} %; vs fixed 10 m: {:+.1} %",
        100.0 * (totals[0] as f64 / totals[1] as f64 - 1.0),
        100.0 * (totals[0] as f64 / totals[2] as f64 - 1.0)
    );
    if solve {
        println!("\n| seed | band, optimum | best single altitude, optimum |");
        println!("|---|---|---|");
        let (mut band_total, mut single_total) = (0, 0);
        for seed in 1..=seeds {
            let s = generated(seed, groups);
            let proven = |(n, p): (usize, bool)| if p { n.to_string() } else { format!("≤ {n}") };
            let band = optimum(&s, s.altitudes);
            let (h, single) = s
                .altitudes
                .levels()
                .into_iter()
                .map(|h| (h, optimum(&s, single(h))))
                .min_by_key(|&(_, (n, _))| n)
                .expect("at least one altitude");
            println!(
                "| {seed} | {} | {} at {h} m |",
                proven(band),
                proven(single)
            );
            band_total += band.0;
            single_total += single.0;
        }
        println!(
            "| total | {band_total} | {single_total} |\n\noptimum with the band vs the best single altitude: {:+.1} %",
            100.0 * (band_total as f64 / single_total as f64 - 1.0)
        );
    }
}
