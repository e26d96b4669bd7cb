//! The exact set cover on paper-large (80 targets): the solver compiled in, its time, and the
//! count against greedy's over the same configurations.
//!
//! `cargo run --release -p argus-core --example exact [--features highs]`

use argus_core::set_cover::SOLVER;
use argus_core::{file, plan, Method, PlanOptions};
use std::path::Path;
use std::time::Instant;

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets/paper-large.json");
    let scenario = file::read_scenario(&path).expect("paper-large");
    for method in [Method::Approx, Method::Exact] {
        let started = Instant::now();
        let p = plan(
            &scenario,
            &PlanOptions {
                method,
                ..Default::default()
            },
        )
        .expect("plan");
        println!(
            "{method} ({SOLVER}): {} drones, lower bound {:?}, optimal {:?}, {:.2} s",
            p.cameras.len(),
            p.stats.lower_bound,
            p.stats.optimal,
            started.elapsed().as_secs_f64()
        );
    }
}
