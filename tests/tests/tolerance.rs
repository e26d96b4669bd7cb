//! The pose tolerance through the binary: `plan --tolerance` records it, `verify` checks with
//! the plan's tolerance or `--tolerance`, `perturb` measures a plan under random error, and
//! bad tolerances are refused with exit code 2.

mod common;
use common::{argus, dataset, parts};

fn plan(scenario: &str, tolerance: &str, out: &std::path::Path) -> String {
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        dataset(scenario).as_os_str(),
        "--tolerance".as_ref(),
        tolerance.as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    err
}

fn verify(scenario: &str, plan: &std::path::Path, tolerance: Option<&str>) -> (i32, String) {
    let mut args = vec![
        "verify".into(),
        dataset(scenario).into_os_string(),
        plan.as_os_str().to_owned(),
    ];
    if let Some(t) = tolerance {
        args.extend(["--tolerance".into(), t.into()]);
    }
    let (code, out, _) = parts(&argus(args));
    (code, out)
}

#[test]
fn a_tolerant_plan_passes_at_its_tolerance_and_survives_that_error() {
    let dir = tempfile::tempdir().unwrap();
    let robust = dir.path().join("robust.plan.json");
    let nominal = dir.path().join("nominal.plan.json");
    plan("paper-large.json", "1.5,3", &robust);
    plan("paper-large.json", "0", &nominal);
    let recorded: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&robust).unwrap()).unwrap();
    assert_eq!(recorded["tolerance"]["position_m"], 1.5);
    assert_eq!(recorded["tolerance"]["heading_deg"], 3.0);
    let (code, out) = verify("paper-large.json", &robust, None);
    assert_eq!(code, 0, "{out}");
    assert!(
        out.contains("checked from every pose within 1.5 m, 3°"),
        "{out}"
    );
    // Looser checks pass too; the nominal plan fails at the tolerance.
    assert_eq!(verify("paper-large.json", &robust, Some("0.5")).0, 0);
    let (code, out) = verify("paper-large.json", &nominal, Some("1.5,3"));
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("(from every pose within 1.5 m, 3°)"), "{out}");
    // Under random error within the tolerance, every trial covers every target.
    let perturb = |plan: &std::path::Path| {
        let (code, out, err) = parts(&argus([
            "perturb".as_ref(),
            dataset("paper-large.json").as_os_str(),
            plan.as_os_str(),
            "--error".as_ref(),
            "1.5,3".as_ref(),
            "--trials".as_ref(),
            "200".as_ref(),
        ]));
        assert_eq!(code, 0, "{err}");
        out
    };
    let out = perturb(&robust);
    assert!(out.contains("every target in 200 trials"), "{out}");
    let out = perturb(&nominal);
    assert!(out.contains("every target in 0 trials"), "{out}");
}

#[test]
fn a_tolerance_nothing_can_hold_is_a_plan_of_uncoverable_targets() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("none.plan.json");
    let err = plan("testbed-5.json", "5", &p);
    assert!(err.contains("0 drones"), "{err}");
    assert!(err.contains("at the pose tolerance of 5 m, 0°"), "{err}");
    let (code, out) = verify("testbed-5.json", &p, None);
    assert_eq!(code, 0, "{out}");
}

#[test]
fn bad_tolerances_are_refused() {
    for (bad, message) in [
        ("-1", "must be a finite number, not negative"),
        ("NaN", "must be a finite number, not negative"),
        ("abc", "\"abc\" is not a number"),
        ("1,95", "must be below 90°"),
        ("1,2,3,4,5", "expected M[,DEG[,VM[,TILT]]]"),
    ] {
        for command in ["plan", "verify", "simulate"] {
            let mut args = vec![
                command.to_string(),
                dataset("testbed-5.json").display().to_string(),
            ];
            if command == "verify" {
                args.push(dataset("testbed-5.json").display().to_string());
            }
            args.push(format!("--tolerance={bad}"));
            let (code, _, err) = parts(&argus(&args));
            assert_eq!(code, 2, "{command} --tolerance {bad}: {err}");
            assert!(
                err.contains("--tolerance") && err.contains(message),
                "{err}"
            );
        }
    }
}

/// `simulate` flies on a GNSS estimate (σ 0.5 m) in a 5 m/s wind with 1.5 m/s gusts: the plan
/// for a 1.5 m, 3°, 0.75 m tolerance captures all 40 plaza targets from the actual poses with
/// no collision; the plan without a tolerance, through the same error, misses some.
#[test]
fn a_tolerant_plan_survives_gnss_error_and_wind_in_the_simulation() {
    let fly = |tolerance: &str| {
        let (code, _, err) = parts(&argus([
            "simulate",
            dataset("plaza-3d.json").to_str().unwrap(),
            "--drones",
            "3",
            "--gnss",
            "0.5",
            "--wind",
            "5,0,1.5",
            "--noise-seed",
            "4",
            &format!("--tolerance={tolerance}"),
        ]));
        assert!(err.contains("collisions: 0;"), "{err}");
        (code, err)
    };
    let (code, err) = fly("1.5,3,0.75");
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("captured (checked from the actual poses): 40 of 40"),
        "{err}"
    );
    let (_, err) = fly("0");
    assert!(!err.contains("actual poses): 40 of 40"), "{err}");
}

/// plaza-3d with its depot (`fleet.depot`) at `depot`, written into `dir`.
fn plaza_with_depot(dir: &std::path::Path, depot: [f64; 3]) -> std::path::PathBuf {
    let text = std::fs::read_to_string(dataset("plaza-3d.json")).unwrap();
    let mut s: serde_json::Value = serde_json::from_str(&text).unwrap();
    s["fleet"] = serde_json::json!({"drones": 3, "depot": depot, "speed_mps": 4, "dwell_s": 1});
    let path = dir.join("plaza-depot.json");
    std::fs::write(&path, serde_json::to_string(&s).unwrap()).unwrap();
    path
}

/// Taking off from and landing among the buildings through GNSS error and wind: the pads are
/// spaced for the error, a drone whose estimate reads high still lands (the ground is felt,
/// not estimated), a drone held back by its lag does not float short of its setpoint, and
/// setpoints set aside to keep drones apart go back onto the path that was checked clear. Noise
/// seed 3 from a depot at (60, 48) once ended with a drone hovering until the time ran out, and
/// from (65, 50) with a drone cutting into building1.
#[test]
fn a_fleet_based_in_the_plaza_flies_through_gnss_error_and_wind_without_touching_anything() {
    let dir = tempfile::tempdir().unwrap();
    for depot in [[60.0, 48.0, 0.0], [65.0, 50.0, 0.0]] {
        let scenario = plaza_with_depot(dir.path(), depot);
        let (code, _, err) = parts(&argus([
            "simulate",
            scenario.to_str().unwrap(),
            "--gnss",
            "0.5",
            "--wind",
            "5,0,1.5",
            "--noise-seed",
            "3",
            "--tolerance",
            "1.5,3,0.75",
        ]));
        assert_eq!(code, 0, "{depot:?}: {err}");
        assert!(err.contains("collisions: 0;"), "{depot:?}: {err}");
        assert!(!err.contains("time ran out"), "{depot:?}: {err}");
        assert!(err.contains("actual poses): 40 of 40"), "{depot:?}: {err}");
    }
}

/// A depot whose pads stand closer to a wall or a person than the drones' clearance (1 m and
/// four σ of the GNSS error) is refused with exit code 2, naming the field and what is too near.
#[test]
fn a_depot_beside_a_building_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = plaza_with_depot(dir.path(), [50.0, 50.0, 0.0]);
    let (code, _, err) = parts(&argus([
        "simulate",
        scenario.to_str().unwrap(),
        "--gnss",
        "0.5",
    ]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("fleet.depot"), "{err}");
    assert!(err.contains("obstacle building5"), "{err}");
}
