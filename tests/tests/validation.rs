//! Every validation rule: a clear message naming file, JSON path and problem, exit code 2, and
//! nothing written.

mod common;
use common::{argus, parts};
use serde_json::{json, Value};

fn base() -> Value {
    json!({
        "format": "argus-scenario/1",
        "name": "v",
        "camera": {"aov_deg": 75, "r_min": 0.0, "r_max": 2.0, "max_view_angle_deg": 90},
        "targets": [
            {"id": "t1", "a": [0, 0], "b": [0.4, 0], "facing": [0, 1]},
            {"id": "t2", "a": [1, 0], "b": [1.4, 0]}
        ],
        "obstacles": [{"id": "wall", "points": [[1, 1], [3, 1]], "closed": false}]
    })
}

/// Plan `text` with `-o`; expect exit 2, every fragment on stderr, and no plan file.
fn refused(text: &str, fragments: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.json");
    let out = dir.path().join("out.plan.json");
    std::fs::write(&file, text).unwrap();
    let (code, stdout, stderr) = parts(&argus([
        "plan".as_ref(),
        file.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]));
    assert_eq!(code, 2, "exit code for {text}\nstderr: {stderr}");
    assert!(stdout.is_empty());
    assert!(stderr.contains("bad.json"), "file not named: {stderr}");
    for f in fragments {
        assert!(stderr.contains(f), "missing {f:?} in: {stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists(), "a plan was written");
    let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "temporary files left: {leftovers:?}");
}

fn refused_value(v: Value, fragments: &[&str]) {
    refused(&serde_json::to_string_pretty(&v).unwrap(), fragments);
}

#[test]
fn the_base_scenario_is_valid() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ok.json");
    std::fs::write(&file, base().to_string()).unwrap();
    let (code, _, err) = parts(&argus(["plan".as_ref(), file.as_os_str()]));
    assert_eq!(code, 0, "{err}");
}

#[test]
fn malformed_json_gives_line_and_column() {
    refused(
        "{\"format\": \"argus-scenario/1\",\n  \"camera\": {\"aov_deg\": 75,}}",
        &["bad.json:2:28: malformed JSON", "trailing comma"],
    );
}

#[test]
fn wrong_format_is_refused() {
    let mut v = base();
    v["format"] = json!("argus-plan/1");
    refused_value(
        v,
        &["format: is \"argus-plan/1\", expected \"argus-scenario/1\""],
    );
    let mut v = base();
    v.as_object_mut().unwrap().remove("format");
    refused_value(v, &["format: missing"]);
}

#[test]
fn non_finite_numbers_are_refused() {
    let text = base()
        .to_string()
        .replace("\"r_max\":2.0", "\"r_max\":1e999");
    refused(&text, &["malformed JSON: number out of range"]);
    let text = base().to_string().replace("\"r_max\":2.0", "\"r_max\":NaN");
    refused(&text, &["malformed JSON"]);
}

#[test]
fn zero_length_target_is_refused() {
    let mut v = base();
    v["targets"][1]["b"] = json!([1, 0]);
    refused_value(
        v,
        &["targets[1].b: equals a [1.0, 0.0]: zero-length target"],
    );
}

#[test]
fn duplicate_ids_are_refused() {
    let mut v = base();
    v["targets"][1]["id"] = json!("t1");
    refused_value(v, &["targets[1].id: \"t1\" is already used by targets[0]"]);
    let mut v = base();
    v["obstacles"][0]["id"] = json!("t2");
    refused_value(
        v,
        &["obstacles[0].id: \"t2\" is already used by targets[1]"],
    );
}

#[test]
fn angle_of_view_out_of_range_is_refused() {
    for bad in [0.0, -10.0, 360.5] {
        let mut v = base();
        v["camera"]["aov_deg"] = json!(bad);
        refused_value(v, &["camera.aov_deg: is", "expected a value in (0, 360]"]);
    }
}

#[test]
fn negative_r_min_is_refused() {
    let mut v = base();
    v["camera"]["r_min"] = json!(-0.5);
    refused_value(v, &["camera.r_min: is -0.5, must not be negative"]);
}

#[test]
fn an_origin_off_the_globe_is_refused() {
    let mut v = base();
    v["origin"] = json!({"lat_deg": 95.0, "lon_deg": -181.5, "alt_m": 12.0});
    refused_value(
        v,
        &[
            "origin.lat_deg: is 95, expected a value in [-90, 90] (degrees, WGS84)",
            "origin.lon_deg: is -181.5, expected a value in [-180, 180] (degrees, WGS84)",
        ],
    );
    let mut v = base();
    v["origin"] = json!({"lat_deg": 52.2, "lon_deg": 0.12});
    refused_value(v, &["alt_m"]);
}

#[test]
fn r_min_not_below_r_max_is_refused() {
    let mut v = base();
    v["camera"]["r_min"] = json!(2.0);
    refused_value(v, &["camera.r_min: is 2, must be less than r_max (2)"]);
}

#[test]
fn max_view_angle_out_of_range_is_refused() {
    let mut v = base();
    v["camera"]["max_view_angle_deg"] = json!(120);
    refused_value(
        v,
        &["camera.max_view_angle_deg: is 120, expected a value in (0, 90]"],
    );
}

#[test]
fn crossing_targets_are_refused() {
    let mut v = base();
    v["targets"][1]["a"] = json!([0.2, -0.5]);
    v["targets"][1]["b"] = json!([0.2, 0.5]);
    refused_value(v, &["targets[0]: \"t1\" crosses target \"t2\""]);
    // A T-junction is a crossing too; a shared end point is not.
    let mut v = base();
    v["targets"][1]["a"] = json!([0.2, 0]);
    v["targets"][1]["b"] = json!([0.2, 0.5]);
    refused_value(v, &["crosses target"]);
}

#[test]
fn obstacle_with_too_few_points_is_refused() {
    let mut v = base();
    v["obstacles"][0]["points"] = json!([[1, 1]]);
    refused_value(
        v,
        &["obstacles[0].points: has 1 point(s), an obstacle needs at least 2"],
    );
    let mut v = base();
    v["obstacles"][0]["closed"] = json!(true);
    refused_value(
        v,
        &["obstacles[0].points: has 2 point(s), a closed obstacle needs at least 3"],
    );
}

#[test]
fn zero_length_obstacle_edge_is_refused() {
    let mut v = base();
    v["obstacles"][0]["points"] = json!([[1, 1], [1, 1], [2, 2]]);
    refused_value(
        v,
        &["obstacles[0].points[1]: repeats [1.0, 1.0]: zero-length edge"],
    );
}

#[test]
fn facing_parallel_to_the_target_is_refused() {
    let mut v = base();
    v["targets"][0]["facing"] = json!([-2, 0]);
    refused_value(v, &["targets[0].facing:", "is parallel to the segment"]);
    let mut v = base();
    v["targets"][0]["facing"] = json!([0, 0]);
    refused_value(v, &["targets[0].facing: is [0, 0]"]);
}

#[test]
fn feature_wider_than_the_target_is_refused() {
    let mut v = base();
    v["targets"][0]["feature_width"] = json!(0.5);
    refused_value(
        v,
        &["targets[0].feature_width: is 0.5, expected a value in (0, 0.4]"],
    );
}

#[test]
fn unknown_and_missing_fields_are_refused() {
    let mut v = base();
    v["targets"][0]["facin"] = json!([0, 1]);
    refused_value(
        v,
        &["targets[0].facin: unknown field `facin`, expected one of"],
    );
    let mut v = base();
    v["camera"].as_object_mut().unwrap().remove("r_max");
    refused_value(v, &["camera: missing field `r_max`"]);
    let mut v = base();
    v["targets"][0]["a"] = json!("origin");
    refused_value(v, &["targets[0].a: invalid type"]);
}

#[test]
fn several_problems_are_all_reported() {
    let mut v = base();
    v["camera"]["aov_deg"] = json!(0);
    v["targets"][1]["b"] = json!([1, 0]);
    refused_value(v, &["camera.aov_deg", "targets[1].b"]);
}

#[test]
fn missing_file_is_refused() {
    let (code, _, err) = parts(&argus(["plan", "/nonexistent/scenario.json"]));
    assert_eq!(code, 2);
    assert!(
        err.contains("/nonexistent/scenario.json: cannot read"),
        "{err}"
    );
}

#[test]
fn plan_that_does_not_match_the_scenario_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("s.json");
    std::fs::write(&scenario, base().to_string()).unwrap();
    let plan = dir.path().join("p.json");
    let write = |p: Value| std::fs::write(&plan, p.to_string()).unwrap();
    let good = json!({"format": "argus-plan/1", "scenario": "v", "method": "bcpf",
        "cameras": [{"id": "c1", "position": [0.2, 1.0], "heading_deg": -90.0, "covers": ["t9"]}],
        "uncoverable": [], "stats": {"candidates": 0, "configurations": 0}});
    write(good.clone());
    let run = || {
        parts(&argus([
            "verify".as_ref(),
            scenario.as_os_str(),
            plan.as_os_str(),
        ]))
    };
    let (code, _, err) = run();
    assert_eq!(code, 2);
    assert!(
        err.contains("p.json: cameras[0].covers[0]: \"t9\" is not a target of the scenario"),
        "{err}"
    );
    // A plan for another scenario: that one error, not one per target id it does not know.
    let mut other = good.clone();
    other["scenario"] = json!("elsewhere");
    write(other);
    let (code, _, err) = run();
    assert_eq!(code, 2);
    assert!(
        err.contains("scenario: is \"elsewhere\", but the scenario given is \"v\""),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    let mut bad_format = good;
    bad_format["format"] = json!("argus-scenario/1");
    write(bad_format);
    let (code, _, err) = run();
    assert_eq!(code, 2);
    assert!(
        err.contains("format: is \"argus-scenario/1\", expected \"argus-plan/1\""),
        "{err}"
    );
}

#[test]
fn bad_options_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ok.json");
    std::fs::write(&file, base().to_string()).unwrap();
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        file.as_os_str(),
        "--eps-a=0".as_ref(),
    ]));
    assert_eq!(code, 2);
    assert!(err.contains("eps-a: is 0"), "{err}");
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        file.as_os_str(),
        "--method=magic".as_ref(),
    ]));
    assert_eq!(code, 2);
    assert!(err.contains("unknown method \"magic\""), "{err}");
}

#[test]
fn bad_tracks_are_refused() {
    let with = |tracks: Value| {
        let mut v = base();
        v["tracks"] = tracks;
        v
    };
    refused_value(
        with(json!([{"target": "t9", "waypoints": [{"t": 1, "at": [0, 0]}]}])),
        &["tracks[0].target: is \"t9\", which is no target's id"],
    );
    refused_value(
        with(json!([{"target": "t1"}])),
        &["tracks[0]: needs exactly one of \"waypoints\" and \"random_walk\""],
    );
    refused_value(
        with(json!([
            {"target": "t1", "waypoints": [{"t": 2, "at": [0, 0]}, {"t": 2, "at": [1, 0]}]},
            {"target": "t1", "random_walk": {"speed_mps": 1}}
        ])),
        &[
            "tracks[0].waypoints[1].t: is 2, expected a time after 2 (the previous waypoint's)",
            "tracks[1].target: \"t1\" already has a track (tracks[0])",
        ],
    );
    refused_value(
        with(json!([{"target": "t2", "waypoints": [{"t": 0, "at": [0, 0]}]}])),
        &["tracks[0].waypoints[0].t: is 0, expected a time after 0 (the start"],
    );
    refused_value(
        with(json!([{"target": "t2", "random_walk": {
            "speed_mps": -1, "turn_deg": 200, "within": [[5, 5], [0, 0]]}}])),
        &[
            "tracks[0].random_walk.speed_mps: is -1, must be positive",
            "tracks[0].random_walk.turn_deg: is 200, expected a value in [0, 180]",
            "tracks[0].random_walk.within: is [[5.0, 5.0], [0.0, 0.0]]",
        ],
    );
    refused_value(
        with(json!([{"target": "t2", "random_walk": {
            "speed_mps": 1, "step_s": 0.001, "duration_s": 1000}}])),
        &["tracks[0].random_walk.duration_s: is 1000 s, more than 100000 steps"],
    );
}

#[test]
fn pose_tolerances_out_of_range_are_refused_with_their_field() {
    for (field, value, message) in [
        (
            "position_tolerance_m",
            json!(-1.0),
            "is -1, must not be negative",
        ),
        (
            "vertical_tolerance_m",
            json!(-0.5),
            "is -0.5, must not be negative",
        ),
        (
            "heading_tolerance_deg",
            json!(90),
            "is 90, expected a value in [0, 90)",
        ),
        (
            "tilt_tolerance_deg",
            json!(-2),
            "is -2, expected a value in [0, 90)",
        ),
    ] {
        let mut v = base();
        v["camera"][field] = value;
        refused_value(v, &[&format!("camera.{field}: {message}")]);
    }
    let mut v = base();
    v["camera"]["position_tolerance_m"] = json!("1.5 m");
    refused_value(v, &["camera.position_tolerance_m", "invalid type: string"]);
}

#[test]
fn a_fleet_environment_out_of_range_is_refused_with_its_field() {
    for (field, value, message) in [
        ("gnss_sigma_m", json!(-0.5), "is -0.5, must not be negative"),
        ("gnss_tau_s", json!(0), "is 0, must be positive"),
        (
            "gnss_own_share",
            json!(1.5),
            "is 1.5, expected a value in [0, 1]",
        ),
        ("gust_sigma_mps", json!(-1), "is -1, must not be negative"),
    ] {
        let mut v = base();
        v["fleet"] = json!({"drones": 2, "environment": {field: value}});
        refused_value(v, &[&format!("fleet.environment.{field}: {message}")]);
    }
    let mut v = base();
    v["fleet"] = json!({"drones": 2, "environment": {"wind": [5, 0]}});
    refused_value(v, &["fleet.environment", "unknown field `wind`"]);
}
