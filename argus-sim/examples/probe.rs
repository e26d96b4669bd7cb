use argus_core::generate::{generate, GenerateOptions};
fn main() {
    let f = generate(&GenerateOptions {
        targets: 50,
        seed: 3,
        width: 60.0,
        height: 60.0,
        ..Default::default()
    })
    .unwrap();
    let s = argus_core::file::validate_scenario(&f, "flat-50").unwrap();
    let narrowed = argus_core::Scenario {
        camera: argus_3d::Margin::default().narrow(&s.camera),
        ..s.clone()
    };
    for eps in [0.1, 0.15, 0.2, 0.3] {
        let o = argus_core::PlanOptions {
            selector: argus_core::planner::Selector::Greedy,
            eps_a: eps,
            ..Default::default()
        };
        let n = 50;
        let t = std::time::Instant::now();
        let mut c = (0, 0);
        for _ in 0..n {
            let (p, tr) = argus_core::plan_traced(&narrowed, &o).unwrap();
            c = (p.stats.candidates, tr.set_system.len());
        }
        println!(
            "eps_a {eps}: {:.2} ms, {} candidates, {} distinct configurations",
            t.elapsed().as_secs_f64() * 1e3 / n as f64,
            c.0,
            c.1
        );
    }
}
