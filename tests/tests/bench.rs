//! `argus bench --quick`: the study's CSV and plots, every plan verified.

mod common;
use common::{argus, parts};

#[test]
fn quick_bench_writes_csv_and_plots_of_verified_plans() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    let (code, stdout, err) = parts(&argus([
        "bench".as_ref(),
        "--quick".as_ref(),
        "--seeds".as_ref(),
        "2".as_ref(),
        "--out".as_ref(),
        out.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("0 failed verification"), "{err}");
    let csv = std::fs::read_to_string(out.join("bench.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("parameter,value,seed,method,drones,seconds,verified")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // 3 sweeps × 2 values × 2 seeds × 5 methods (all scenarios small enough for approx).
    assert_eq!(rows.len(), 60);
    for r in &rows {
        assert_eq!(r.len(), 7, "{r:?}");
        assert_eq!(r[6], "true", "{r:?}");
        assert!(r[4].parse::<usize>().unwrap() > 0);
        assert!(r[5].parse::<f64>().unwrap() >= 0.0);
    }
    // Same scenario, same seed: exact never needs more drones than approx, nor the
    // near-optimal selection more than greedy over the same BCPF configurations.
    let drones = |r: &Vec<&str>| r[4].parse::<usize>().unwrap();
    for run in rows.chunks(5) {
        let methods: Vec<&str> = run.iter().map(|r| r[3]).collect();
        assert_eq!(
            methods,
            ["approx", "exact", "bcpf-0.1", "bcpf-0.1-near", "grid-10"]
        );
        assert!(drones(&run[1]) <= drones(&run[0]));
        assert!(drones(&run[3]) <= drones(&run[2]));
    }
    for svg in ["targets.svg", "r_max.svg", "aov.svg"] {
        let text = std::fs::read_to_string(out.join(svg)).unwrap();
        assert!(
            text.starts_with("<svg") && text.contains("bcpf-0.1"),
            "{svg}"
        );
    }
    assert!(stdout.contains("| targets |"), "{stdout}");
}
