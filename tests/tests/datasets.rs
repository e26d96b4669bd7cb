//! The shipped datasets through the binary: the paper's testbed counts, occlusion in the
//! courtyard, and `argus verify` on every plan.

mod common;
use common::{argus, dataset, parts, verify};
use serde_json::Value;
use std::path::Path;

fn plan_file(scenario: &Path, dir: &Path) -> (std::path::PathBuf, Value) {
    let out = dir.join(format!(
        "{}.plan.json",
        scenario.file_stem().unwrap().to_string_lossy()
    ));
    let o = argus([
        "plan".as_ref(),
        scenario.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]);
    let (code, _, err) = parts(&o);
    assert_eq!(code, 0, "argus plan {}: {err}", scenario.display());
    let plan: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    (out, plan)
}

#[test]
fn testbeds_need_one_one_one_two_two_drones() {
    let dir = tempfile::tempdir().unwrap();
    let mut counts = Vec::new();
    for k in 1..=5 {
        let s = dataset(&format!("testbed-{k}.json"));
        let (path, plan) = plan_file(&s, dir.path());
        counts.push(plan["cameras"].as_array().unwrap().len());
        let (code, report) = verify(&s, &path);
        assert_eq!(code, 0, "{report}");
    }
    assert_eq!(counts, [1, 1, 1, 2, 2]);
}

#[test]
fn every_shipped_dataset_plans_and_verifies() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["paper-small", "paper-large", "courtyard"] {
        let s = dataset(&format!("{name}.json"));
        let (path, plan) = plan_file(&s, dir.path());
        assert!(plan["uncoverable"].as_array().unwrap().is_empty(), "{name}");
        let (code, report) = verify(&s, &path);
        assert_eq!(code, 0, "{name}: {report}");
        assert!(report.contains("PASS"), "{report}");
    }
}

#[test]
fn courtyard_obstacles_cost_drones() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("courtyard.json");
    let (_, with) = plan_file(&s, dir.path());
    let mut open: Value = serde_json::from_str(&std::fs::read_to_string(&s).unwrap()).unwrap();
    open["obstacles"] = Value::Array(vec![]);
    let open_path = dir.path().join("courtyard-open.json");
    std::fs::write(&open_path, open.to_string()).unwrap();
    let (_, without) = plan_file(&open_path, dir.path());
    let n_with = with["cameras"].as_array().unwrap().len();
    let n_without = without["cameras"].as_array().unwrap().len();
    assert!(
        n_with > n_without,
        "{n_with} drones with obstacles, {n_without} without"
    );
}

#[test]
fn verify_names_the_condition_that_fails() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("testbed-1.json");
    let (path, mut plan) = plan_file(&s, dir.path());
    // Turn the camera round: the target leaves the angle of view.
    let h = plan["cameras"][0]["heading_deg"].as_f64().unwrap();
    plan["cameras"][0]["heading_deg"] = (h + 180.0).into();
    std::fs::write(&path, plan.to_string()).unwrap();
    let (code, report) = verify(&s, &path);
    assert_eq!(code, 1, "{report}");
    assert!(
        report.contains("NOT COVERED: c1: angle of view"),
        "{report}"
    );
    assert!(
        report.contains("c1 claims t1 but: angle of view"),
        "{report}"
    );
    // Behind the target.
    plan["cameras"][0]["position"] = serde_json::json!([3.0, 1.0]);
    plan["cameras"][0]["heading_deg"] = 90.0.into();
    std::fs::write(&path, plan.to_string()).unwrap();
    let (code, report) = verify(&s, &path);
    assert_eq!(code, 1);
    assert!(
        report.contains("inside obstacle") || report.contains("facing"),
        "{report}"
    );
}

#[test]
fn verify_reports_occlusion_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("courtyard.json");
    let (path, mut plan) = plan_file(&s, dir.path());
    // A camera south of the building looking north at the north-side doors: the building is
    // in the way.
    plan["cameras"] = serde_json::json!([
        {"id": "c1", "position": [20.0, 9.0], "heading_deg": 90.0, "covers": ["door-n1"]}
    ]);
    std::fs::write(&path, plan.to_string()).unwrap();
    let (code, report) = verify(&s, &path);
    assert_eq!(code, 1);
    assert!(report.contains("c1 claims door-n1 but: facing"), "{report}");
    plan["cameras"][0]["position"] = serde_json::json!([20.0, 22.0]);
    plan["cameras"][0]["heading_deg"] = (-90.0).into();
    plan["cameras"][0]["covers"] = serde_json::json!(["door-s1"]);
    std::fs::write(&path, plan.to_string()).unwrap();
    let (_, report) = verify(&s, &path);
    assert!(report.contains("door-s1"), "{report}");
    // From inside the screen's shadow: poster1 seen past screen-west.
    plan["cameras"][0]["position"] = serde_json::json!([13.0, 26.0]);
    plan["cameras"][0]["heading_deg"] = 150.0.into();
    plan["cameras"][0]["covers"] = serde_json::json!(["poster1"]);
    std::fs::write(&path, plan.to_string()).unwrap();
    let (code, report) = verify(&s, &path);
    assert_eq!(code, 1);
    assert!(
        report.contains("occluded by obstacle screen-west"),
        "{report}"
    );
}
