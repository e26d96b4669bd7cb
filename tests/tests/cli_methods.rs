//! `argus plan --method approx | exact | point` and `--dump-set-system`, through the binary and
//! the files it writes.

mod common;
use common::{argus, dataset, parts, verify};
use std::path::Path;

fn plan(scenario: &Path, method: &str, out: &Path, extra: &[&str]) -> (i32, String) {
    let mut args = vec![
        "plan".to_string(),
        scenario.display().to_string(),
        "--method".into(),
        method.into(),
        "-o".into(),
        out.display().to_string(),
    ];
    args.extend(extra.iter().map(|s| s.to_string()));
    let (code, _, err) = parts(&argus(&args));
    (code, err)
}

/// A JSON array of ids, sorted.
fn sorted_ids(v: &serde_json::Value) -> Vec<&str> {
    let mut ids: Vec<&str> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    ids.sort_unstable();
    ids
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn approx_and_exact_plans_verify_from_their_files() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["courtyard.json", "paper-small.json", "testbed-5.json"] {
        let s = dataset(name);
        let mut drones = Vec::new();
        for method in ["approx", "exact"] {
            let out = dir.path().join(format!("{name}.{method}.plan.json"));
            let (code, err) = plan(&s, method, &out, &[]);
            assert_eq!(code, 0, "{name} {method}: {err}");
            let (code, report) = verify(&s, &out);
            assert_eq!(code, 0, "{name} {method}:\n{report}");
            let p = json(&out);
            assert_eq!(p["method"], method);
            drones.push(p["cameras"].as_array().unwrap().len());
            if method == "exact" {
                assert_eq!(p["stats"]["optimal"], true, "{name}");
                let lb = p["stats"]["lower_bound"].as_u64().unwrap() as usize;
                assert!(lb <= drones[1], "{name}: bound {lb} above {}", drones[1]);
                assert!(err.contains("proven optimal"), "{err}");
            } else {
                // The default near-optimal selection: a bound below its count, and "optimal"
                // exactly when they meet.
                let lb = p["stats"]["lower_bound"].as_u64().unwrap() as usize;
                assert!(lb <= drones[0], "{name}: bound {lb} above {}", drones[0]);
                assert_eq!(p["stats"]["optimal"], lb == drones[0], "{name}");
            }
        }
        assert!(drones[1] <= drones[0], "{name}: exact {drones:?}");
    }
}

/// The point model's plan claims covers that the real predicate rejects, and `argus verify`
/// says why, target by target.
#[test]
fn point_model_plans_fail_verify_with_reasons() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("courtyard.json");
    let out = dir.path().join("point.plan.json");
    let (code, err) = plan(&s, "point", &out, &[]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["method"], "point");
    let (code, report) = verify(&s, &out);
    assert_eq!(code, 1, "{report}");
    assert!(report.contains("claims"), "{report}");
    assert!(
        ["facing", "occluded", "range", "angle of view"]
            .iter()
            .any(|r| report.contains(r)),
        "{report}"
    );
}

/// The dumped set system lists every target, every configuration's covers are true under the
/// predicate (checked by verifying it as a plan), and the chosen cameras are among them.
#[test]
fn dumped_set_system_is_what_the_cameras_were_chosen_from() {
    let dir = tempfile::tempdir().unwrap();
    for (name, method) in [
        ("courtyard.json", "bcpf"),
        ("courtyard.json", "exact"),
        ("plaza-3d.json", "slice"),
    ] {
        let s = dataset(name);
        let out = dir.path().join(format!("{method}.plan.json"));
        let sets = dir.path().join(format!("{method}.sets.json"));
        let (code, err) = plan(
            &s,
            method,
            &out,
            &["--dump-set-system", sets.to_str().unwrap()],
        );
        assert_eq!(code, 0, "{err}");
        let system = json(&sets);
        let scenario = json(&s);
        assert_eq!(
            system["targets"].as_array().unwrap().len(),
            scenario["targets"].as_array().unwrap().len()
        );
        let configurations = system["configurations"].as_array().unwrap();
        assert!(!configurations.is_empty());
        // Every configuration as a camera of one plan: verify checks each claim.
        let cameras: Vec<serde_json::Value> = configurations
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let mut cam = c.clone();
                cam["id"] = format!("k{k}").into();
                cam
            })
            .collect();
        let mut as_plan = json(&out);
        as_plan["cameras"] = cameras.into();
        let all = dir.path().join(format!("{method}.all.plan.json"));
        std::fs::write(&all, as_plan.to_string()).unwrap();
        let (code, report) = verify(&s, &all);
        assert_eq!(
            code, 0,
            "{name} {method}: a configuration's covers are false\n{report}"
        );
        for cam in json(&out)["cameras"].as_array().unwrap() {
            let covers = sorted_ids(&cam["covers"]);
            assert!(
                configurations
                    .iter()
                    .any(|c| sorted_ids(&c["covers"]) == covers),
                "{name} {method}: camera {} covers a set not in the system",
                cam["id"]
            );
        }
    }
}

/// `--time-limit 0`: the search is cut short, the plan is still a verified cover, and it says
/// it is not proven optimal (paper-small: greedy 13, optimum and LP bound 12).
#[test]
fn exact_with_no_time_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("paper-small.json");
    let out = dir.path().join("exact.plan.json");
    let (code, err) = plan(&s, "exact", &out, &["--time-limit", "0"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("stopped by the time limit"), "{err}");
    assert!(err.contains("(lower bound 12)"), "{err}");
    let p = json(&out);
    assert_eq!(p["stats"]["optimal"], false);
    assert_eq!(p["stats"]["lower_bound"], 12);
    assert_eq!(verify(&s, &out).0, 0);
    let (code, err) = plan(&s, "exact", &out, &["--time-limit=-1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("time-limit"), "{err}");
}

/// The default selection on paper-large: 14 drones, proven optimal by its lower bound, where
/// greedy over the same configurations takes 18; both verify. A selection that does not exist
/// is refused with exit code 2.
#[test]
fn near_optimal_selection_beats_greedy_with_a_certificate() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("paper-large.json");
    let (near, greedy) = (dir.path().join("near.json"), dir.path().join("greedy.json"));
    let (code, err) = plan(&s, "bcpf", &near, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("14 drones (lower bound 14: proven optimal)"),
        "{err}"
    );
    let (code, err) = plan(&s, "bcpf", &greedy, &["--selection", "greedy"]);
    assert_eq!(code, 0, "{err}");
    let (n, g) = (json(&near), json(&greedy));
    assert_eq!(n["stats"]["configurations"], g["stats"]["configurations"]);
    assert_eq!(n["cameras"].as_array().unwrap().len(), 14);
    assert_eq!(g["cameras"].as_array().unwrap().len(), 18);
    assert_eq!(n["stats"]["lower_bound"], 14);
    assert_eq!(n["stats"]["optimal"], true);
    assert!(g["stats"].get("lower_bound").is_none());
    for p in [&near, &greedy] {
        assert_eq!(verify(&s, p).0, 0);
    }
    let (code, err) = plan(&s, "bcpf", &near, &["--selection", "best"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("unknown selection"), "{err}");
}
