//! Drones needed with the whole altitude band, with each single altitude, at 1.8 m (eye level)
//! and in the 2D model (heights dropped), for plazas generated like `datasets/plaza-3d.json`
//! (seed 1 is that file).
//!
//! ```text
//! cargo run --release -p argus-3d --example altitudes [SEEDS] [uniform]
//! ```
//!
//! With `uniform`, people are spread over the plaza instead of standing in groups.

use argus_3d::generate::{plaza, PlazaOptions};
use argus_3d::{plan, Options};
use argus_core::file::validate_scenario;
use argus_core::model::Altitudes;
use argus_core::Scenario;

fn drones(s: &Scenario, altitudes: Altitudes) -> (usize, usize) {
    let s = Scenario {
        altitudes,
        ..s.clone()
    };
    let p = plan(&s, &Options::default()).expect("valid options");
    (p.cameras.len(), p.uncoverable.len())
}

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("SEEDS is a number"))
        .unwrap_or(10);
    let groups = match std::env::args().nth(2).as_deref() {
        Some("uniform") => 0,
        _ => PlazaOptions::default().groups,
    };
    println!("| seed | band 2–20 m | best single altitude | fixed 10 m | 3D at 1.8 m | 2D model |");
    println!("|---|---|---|---|---|---|");
    let mut totals = [0usize; 5];
    for seed in 1..=seeds {
        let file = plaza(&PlazaOptions {
            seed,
            groups,
            ..Default::default()
        })
        .expect("the default plaza fits");
        let s = validate_scenario(&file, "plaza").expect("generated plazas are valid");
        let single = |h: f64| Altitudes {
            min: h,
            max: h,
            step: 1.0,
            preferred: None,
        };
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
}
