//! 3D through the binary: plaza-3d plans (slice, chosen on its own) and verifies, 3D plans are
//! checked in 3D, 3D fields are validated, and the recording carries altitudes.

mod common;
use argus_core::file::{read_plan, read_scenario};
use argus_core::geometry::point_segment_distance;
use common::{argus, dataset, parts};
use serde_json::Value;
use std::path::Path;

fn plan(scenario: &Path, out: &Path, extra: &[&str]) -> (i32, String) {
    let mut args: Vec<&std::ffi::OsStr> = vec![
        "plan".as_ref(),
        scenario.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ];
    args.extend(extra.iter().map(std::ffi::OsStr::new));
    let (code, _, err) = parts(&argus(args));
    (code, err)
}

/// `argus verify scenario plan`: exit code, stdout, stderr.
fn verify(scenario: &Path, plan: &Path) -> (i32, String, String) {
    parts(&argus([
        "verify".as_ref(),
        scenario.as_os_str(),
        plan.as_os_str(),
    ]))
}

fn read(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

#[test]
fn plaza_plans_in_3d_and_verifies() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("plaza-3d.json");
    let out = dir.path().join("plaza.plan.json");
    let (code, err) = plan(&s, &out, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(err.starts_with("slice: "), "{err}");
    let p = read(&out);
    assert_eq!(p["method"], "slice");
    assert!(p["uncoverable"].as_array().unwrap().is_empty());
    for c in p["cameras"].as_array().unwrap() {
        assert_eq!(c["position"].as_array().unwrap().len(), 3, "{c}");
        assert!(c["tilt_deg"].is_f64(), "{c}");
    }
    let (code, report, _) = verify(&s, &out);
    assert_eq!(code, 0, "{report}");
    assert!(report.contains("PASS: 40 of 40 targets"), "{report}");

    // The same plan with a camera tilted to the sky fails, naming the frame.
    let mut bad = p.clone();
    bad["cameras"][0]["tilt_deg"] = serde_json::json!(30.0);
    let bad_path = dir.path().join("bad.plan.json");
    std::fs::write(&bad_path, bad.to_string()).unwrap();
    let (code, report, _) = verify(&s, &bad_path);
    assert_eq!(code, 1, "{report}");
    assert!(report.contains("angle of view"), "{report}");

    // A 2D position in a 3D plan is bad input.
    bad["cameras"][0]["position"] = serde_json::json!([1.0, 2.0]);
    std::fs::write(&bad_path, bad.to_string()).unwrap();
    let (code, _, err) = verify(&s, &bad_path);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("cameras[0].position") && err.contains("[x, y, z]"),
        "{err}"
    );
}

#[test]
fn plaza_plans_are_identical_with_one_or_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("plaza-3d.json");
    let (a, b) = (dir.path().join("a.json"), dir.path().join("b.json"));
    assert_eq!(plan(&s, &a, &["--threads", "1"]).0, 0);
    assert_eq!(plan(&s, &b, &["--threads", "2"]).0, 0);
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn altitude_options_restrict_the_band() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("plaza-3d.json");
    let out = dir.path().join("p.json");
    let (code, err) = plan(&s, &out, &["--altitudes", "6"]);
    assert_eq!(code, 0, "{err}");
    for c in read(&out)["cameras"].as_array().unwrap() {
        assert_eq!(c["position"][2], 6.0, "{c}");
    }
    let (code, err) = plan(
        &s,
        &out,
        &["--altitudes", "8:12:2", "--preferred-altitude", "12"],
    );
    assert_eq!(code, 0, "{err}");
    for c in read(&out)["cameras"].as_array().unwrap() {
        let z = c["position"][2].as_f64().unwrap();
        assert!([8.0, 10.0, 12.0].contains(&z), "{c}");
    }
    let (code, err) = plan(&s, &out, &["--altitudes", "5:2:1"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn methods_must_match_the_scenario_kind() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p.json");
    let (code, err) = plan(&dataset("plaza-3d.json"), &out, &["--method", "bcpf"]);
    assert_eq!(code, 2);
    assert!(err.contains("--method slice"), "{err}");
    let (code, err) = plan(&dataset("courtyard.json"), &out, &["--method", "slice"]);
    assert_eq!(code, 2);
    assert!(err.contains("no target or obstacle has a height"), "{err}");
    assert!(!out.exists(), "nothing written");
}

#[test]
fn three_d_fields_are_validated() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            r#"{"id": "p", "a": [0, 0], "b": [1, 0], "height": -1}"#,
            "",
            "targets[0].height",
            "must be positive",
        ),
        (
            r#"{"id": "p", "a": [0, 0], "b": [1, 0], "base": 1}"#,
            "",
            "targets[0].base",
            "needs a height",
        ),
        (
            r#"{"id": "p", "a": [0, 0], "b": [1, 0]}"#,
            r#", "obstacles": [{"id": "w", "points": [[0, 2], [1, 2]], "height": 2}]"#,
            "targets[0].height",
            "every target needs one",
        ),
        (
            r#"{"id": "p", "a": [0, 0], "b": [1, 0], "height": 1}"#,
            r#", "altitudes": {"min": 5, "max": 2, "step": 1}"#,
            "altitudes.max",
            "must not be below min",
        ),
        (
            r#"{"id": "p", "a": [0, 0], "b": [1, 0], "height": 1}"#,
            r#", "altitudes": {"min": 0, "max": 2, "step": 0}"#,
            "altitudes.step",
            "must be positive",
        ),
    ];
    for (k, (target, extra, path, message)) in cases.iter().enumerate() {
        let text = format!(
            r#"{{"format": "argus-scenario/1", "camera": {{"aov_deg": 90, "r_max": 25}}, "targets": [{target}]{extra}}}"#
        );
        let f = dir.path().join(format!("s{k}.json"));
        std::fs::write(&f, text).unwrap();
        let out = dir.path().join("p.json");
        let (code, err) = plan(&f, &out, &[]);
        assert_eq!(code, 2, "case {k}: {err}");
        assert!(
            err.contains(path) && err.contains(message),
            "case {k}: {err}"
        );
        assert!(!out.exists());
    }
    let camera_cases = [
        (
            r#""aov_deg": 200, "r_max": 25"#,
            "camera.aov_deg",
            "pinhole",
        ),
        (
            r#""aov_deg": 90, "r_max": 25, "vertical_aov_deg": 180"#,
            "camera.vertical_aov_deg",
            "(0, 180)",
        ),
        (
            r#""aov_deg": 90, "r_max": 25, "tilt_min_deg": 10, "tilt_max_deg": 0"#,
            "camera.tilt_min_deg",
            "must not exceed",
        ),
        (
            r#""aov_deg": 90, "r_max": 25, "max_elevation_deg": 95"#,
            "camera.max_elevation_deg",
            "(0, 90]",
        ),
    ];
    for (k, (camera, path, message)) in camera_cases.iter().enumerate() {
        let text = format!(
            r#"{{"format": "argus-scenario/1", "camera": {{{camera}}}, "targets": [{{"id": "p", "a": [0, 0], "b": [1, 0], "height": 1}}]}}"#
        );
        let f = dir.path().join(format!("c{k}.json"));
        std::fs::write(&f, text).unwrap();
        let (code, err) = plan(&f, &dir.path().join("p.json"), &[]);
        assert_eq!(code, 2, "camera case {k}: {err}");
        assert!(
            err.contains(path) && err.contains(message),
            "camera case {k}: {err}"
        );
    }
}

#[test]
fn generate_plaza_reproduces_the_shipped_dataset() {
    let (code, out, err) = parts(&argus(["generate", "--plaza", "--seed", "1"]));
    assert_eq!(code, 0, "{err}");
    let shipped = std::fs::read_to_string(dataset("plaza-3d.json")).unwrap();
    assert_eq!(out, shipped);
    let (code, _, err) = parts(&argus([
        "generate", "--plaza", "--seed", "1", "--width", "10",
    ]));
    assert_eq!(code, 2);
    assert!(err.contains("cannot place everything apart"), "{err}");
}

#[test]
fn a_failed_drones_viewpoints_are_flown_by_the_survivors() {
    let s = dataset("plaza-3d.json");
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        s.as_os_str(),
        "--drones=3".as_ref(),
        "--speed=4".as_ref(),
        "--fail-drone=d2@20".as_ref(),
    ]));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("viewpoints visited: 11 of 11"), "{err}");
    assert!(
        err.contains("failure: d2 fails") && err.contains("reroute: d"),
        "{err}"
    );
    assert!(err.contains("collisions: 0"), "{err}");
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        s.as_os_str(),
        "--drones=3".as_ref(),
        "--fail-drone=d4@1".as_ref(),
    ]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("d1 to d3"), "{err}");
}

#[test]
fn the_fleet_vehicle_is_validated_and_used() {
    let dir = tempfile::tempdir().unwrap();
    let mut s: Value = read(&dataset("plaza-3d.json"));
    s["fleet"] = serde_json::json!({"drones": 2, "vehicle": {"mass_kg": 1.2, "max_thrust_n": 2}});
    let weak = dir.path().join("weak.json");
    std::fs::write(&weak, s.to_string()).unwrap();
    let (code, _, err) = parts(&argus(["simulate".as_ref(), weak.as_os_str()]));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("fleet.vehicle.max_thrust_n") && err.contains("cannot lift"),
        "{err}"
    );
    s["fleet"] = serde_json::json!({"drones": 2, "speed_mps": 4, "vehicle": {"mass_kg": 1.2, "max_thrust_n": 6}});
    let heavy = dir.path().join("heavy.json");
    std::fs::write(&heavy, s.to_string()).unwrap();
    let (code, _, err) = parts(&argus(["simulate".as_ref(), heavy.as_os_str()]));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("viewpoints visited: 11 of 11"), "{err}");
}

#[test]
fn standoff_keeps_cameras_away_from_walls() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("plaza-3d.json");
    let scenario = read_scenario(&s).unwrap();
    let out = dir.path().join("p.json");
    let standoff = 2.5;
    let (code, err) = plan(&s, &out, &["--standoff", "2.5"]);
    assert_eq!(code, 0, "{err}");
    let (code, report, _) = verify(&s, &out);
    assert_eq!(code, 0, "{report}");
    // Walls: obstacle edges from the ground up, and targets (people) over their height.
    let walls = scenario.obstacles.iter().flat_map(|o| {
        o.edges()
            .map(|e| (e, 0.0, o.height.unwrap_or(f64::INFINITY)))
    });
    let people = scenario
        .targets
        .iter()
        .map(|t| (t.segment(), t.base, t.top()));
    let walls: Vec<_> = walls.chain(people).collect();
    let planned = read_plan(&out, &scenario).unwrap();
    assert!(!planned.cameras.is_empty());
    for c in &planned.cameras {
        let (q, z) = (c.position.xy(), c.position.z.unwrap());
        for (seg, z0, z1) in &walls {
            if *z0 < z + standoff && *z1 > z - standoff {
                let d = point_segment_distance(q, seg);
                assert!(d >= standoff - 1e-9, "{} is {d} m from a wall", c.id);
            }
        }
    }

    // No standoff keeps more candidates than the default 1 m; bad values and 2D scenarios are
    // refused.
    let candidates = |extra: &[&str]| {
        let (code, err) = plan(&s, &out, extra);
        assert_eq!(code, 0, "{err}");
        read(&out)["stats"]["candidates"].as_u64().unwrap()
    };
    assert!(candidates(&["--standoff", "0"]) > candidates(&[]));
    for bad in ["-1", "nan", "inf"] {
        let (code, err) = plan(&s, &out, &[&format!("--standoff={bad}")]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("standoff"), "{err}");
    }
    let (code, err) = plan(&dataset("courtyard.json"), &out, &["--standoff", "1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--standoff applies to 3D"), "{err}");
}

#[test]
fn slice_exact_selects_the_optimum_over_the_slice_configurations() {
    // Plaza seed 2: greedy needs 9 drones, the optimum over the same configurations 8, which
    // the default near-optimal selection finds too.
    let dir = tempfile::tempdir().unwrap();
    let s = dir.path().join("plaza-2.json");
    let (code, _, err) = parts(&argus([
        "generate".as_ref(),
        "--plaza".as_ref(),
        "--seed".as_ref(),
        "2".as_ref(),
        "-o".as_ref(),
        s.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let (greedy, exact) = (dir.path().join("g.json"), dir.path().join("e.json"));
    assert_eq!(plan(&s, &greedy, &["--selection", "greedy"]).0, 0);
    let near = dir.path().join("n.json");
    let (code, err) = plan(&s, &near, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("drones (lower bound "), "{err}");
    let (code, err) = plan(&s, &exact, &["--method", "slice-exact"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.starts_with("slice-exact: ") && err.contains("proven optimal"),
        "{err}"
    );
    let (g, e) = (read(&greedy), read(&exact));
    assert_eq!(e["method"], "slice-exact");
    assert_eq!(e["stats"]["optimal"], true);
    assert_eq!(g["stats"]["configurations"], e["stats"]["configurations"]);
    let count = |p: &Value| p["cameras"].as_array().unwrap().len();
    assert!(
        count(&e) < count(&g),
        "exact {} greedy {}",
        count(&e),
        count(&g)
    );
    assert!(e["stats"]["lower_bound"].as_u64().unwrap() <= count(&e) as u64);
    let n = read(&near);
    assert_eq!(count(&n), count(&e), "near-optimal against the optimum");
    assert!(n["stats"]["lower_bound"].as_u64().unwrap() <= count(&e) as u64);
    for p in [&exact, &near] {
        let (code, report, _) = verify(&s, p);
        assert_eq!(code, 0, "{report}");
    }

    let (code, err) = plan(&s, &exact, &["--method", "slice-exact", "--time-limit=-1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("time-limit"), "{err}");
    let (code, err) = plan(
        &dataset("courtyard.json"),
        &exact,
        &["--method", "slice-exact"],
    );
    assert_eq!(code, 2, "{err}");
}

#[test]
fn simulate_flies_a_given_plan_and_fails_on_one_that_fails_verify() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("plaza-3d.json");
    // A plan the default simulation would not fly: cameras 2.5 m from the walls.
    let far = dir.path().join("far.plan.json");
    let (code, err) = plan(&s, &far, &["--standoff", "2.5"]);
    assert_eq!(code, 0, "{err}");
    let cameras = read(&far)["cameras"].as_array().unwrap().len();
    let fly = |p: &Path| {
        parts(&argus([
            "simulate".as_ref(),
            s.as_os_str(),
            "--plan".as_ref(),
            p.as_os_str(),
            "--drones=3".as_ref(),
            "--speed=4".as_ref(),
        ]))
    };
    let (code, _, err) = fly(&far);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("far.plan.json: passes verify"), "{err}");
    assert!(
        err.contains(&format!("viewpoints visited: {cameras} of {cameras}"))
            && err.contains("targets captured (checked from the actual poses): 40 of 40"),
        "{err}"
    );
    // Turned away from its targets, a camera makes the plan fail verify: flown, exit 1.
    let mut turned = read(&far);
    turned["cameras"][0]["heading_deg"] =
        serde_json::json!(turned["cameras"][0]["heading_deg"].as_f64().unwrap() + 180.0);
    let bad = dir.path().join("bad.plan.json");
    std::fs::write(&bad, turned.to_string()).unwrap();
    let (code, _, err) = fly(&bad);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("bad.plan.json: FAILS verify"), "{err}");
    assert!(
        !err.contains("captured (checked from the actual poses): 40 of 40"),
        "{err}"
    );
    // Moving targets are replanned as they go: no plan file.
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        dataset("plaza-walk.json").as_os_str(),
        "--plan".as_ref(),
        far.as_os_str(),
    ]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--plan: the targets of"), "{err}");
}
