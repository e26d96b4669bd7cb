//! `argus export` through the binary: missions for every drone that flies, and refusals that
//! say what is missing.

mod common;
use common::{argus, dataset, parts, plan_to};

#[test]
fn field_sitl_exports_one_mission_per_drone_for_both_firmwares() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("field.plan.json");
    let scenario = dataset("field-sitl.json");
    let (code, err) = plan_to(&scenario, &plan);
    assert_eq!(code, 0, "{err}");
    let routes: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    let flying = routes["routes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| !r["cameras"].as_array().unwrap().is_empty())
        .count();
    assert!(flying >= 1);
    for (format, firmware, extension) in [
        ("qgc-plan", "px4", "plan"),
        ("wpl", "ardupilot", "waypoints"),
    ] {
        let out = dir.path().join(firmware);
        let (code, _, err) = parts(&argus([
            "export".as_ref(),
            scenario.as_os_str(),
            plan.as_os_str(),
            "--format".as_ref(),
            format.as_ref(),
            "--firmware".as_ref(),
            firmware.as_ref(),
            "-o".as_ref(),
            out.as_os_str(),
        ]));
        assert_eq!(code, 0, "{err}");
        let files = std::fs::read_dir(&out).unwrap().count();
        assert_eq!(files, flying, "{err}");
        let d1 = std::fs::read_to_string(out.join(format!("d1.{extension}"))).unwrap();
        match extension {
            "plan" => {
                let v: serde_json::Value = serde_json::from_str(&d1).unwrap();
                assert_eq!(v["mission"]["firmwareType"], 12);
                assert_eq!(v["mission"]["cruiseSpeed"], 3.0);
            }
            _ => assert!(d1.starts_with("QGC WPL 110\n0\t1\t0\t16\t"), "{d1}"),
        }
        // The plan has a 1.5 m tolerance: no note about a missing one.
        assert!(!err.contains("no positioning tolerance"), "{err}");
    }
}

#[test]
fn field_sorties_plans_three_sorties_and_exports_one_mission_each() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("sorties.plan.json");
    let scenario = dataset("field-sorties.json");
    let (code, err) = plan_to(&scenario, &plan);
    assert_eq!(code, 0, "{err}");
    // The summary sets the sorties against unlimited batteries.
    assert!(
        err.contains("sorties: 3 on one battery each; makespan"),
        "{err}"
    );
    assert!(err.contains("with unlimited batteries"), "{err}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    let routes = v["routes"].as_array().unwrap();
    assert_eq!(routes.len(), 3);
    // The first sortie writes no sortie number or start; the others do.
    assert!(routes[0].get("sortie").is_none() && routes[0].get("start_s").is_none());
    assert_eq!(routes[2]["sortie"], 3);
    assert!(routes[2]["start_s"].as_f64().unwrap() > 0.0);
    let (code, out, err) = parts(&argus([
        "verify".as_ref(),
        scenario.as_os_str(),
        plan.as_os_str(),
    ]));
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("routes: 1 drones (1 flying, 3 sorties)"),
        "{out}"
    );
    let missions = dir.path().join("missions");
    let (code, _, err) = parts(&argus([
        "export".as_ref(),
        scenario.as_os_str(),
        plan.as_os_str(),
        "-o".as_ref(),
        missions.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let mut files: Vec<String> = std::fs::read_dir(&missions)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(files, ["d1-s1.plan", "d1-s2.plan", "d1-s3.plan"]);
}

#[test]
fn a_bad_reserve_or_swap_is_refused_with_its_field() {
    let dir = tempfile::tempdir().unwrap();
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dataset("field-sorties.json")).unwrap())
            .unwrap();
    v["fleet"]["reserve_fraction"] = 1.0.into();
    v["fleet"]["swap_s"] = (-5.0).into();
    let f = dir.path().join("bad.json");
    std::fs::write(&f, v.to_string()).unwrap();
    let (code, _, err) = parts(&argus(["plan".as_ref(), f.as_os_str()]));
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("fleet.reserve_fraction: is 1, expected a value in [0, 1)"),
        "{err}"
    );
    assert!(err.contains("fleet.swap_s"), "{err}");
}

#[test]
fn a_plan_without_origin_or_routes_is_refused_with_how_to_get_them() {
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("p.json");
    let scenario = dataset("testbed-5.json");
    let (code, err) = plan_to(&scenario, &plan);
    assert_eq!(code, 0, "{err}");
    let out = dir.path().join("missions");
    let (code, _, err) = parts(&argus([
        "export".as_ref(),
        scenario.as_os_str(),
        plan.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]));
    assert_eq!(code, 2);
    assert!(
        err.contains("has no origin") && err.contains("\"origin\""),
        "{err}"
    );
    assert!(!out.exists(), "nothing written");
    // Geo-referenced but not routed.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dataset("field-sitl.json")).unwrap())
            .unwrap();
    v.as_object_mut().unwrap().remove("fleet");
    let site = dir.path().join("site.json");
    std::fs::write(&site, v.to_string()).unwrap();
    let unrouted = dir.path().join("unrouted.json");
    let (code, err) = plan_to(&site, &unrouted);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = parts(&argus([
        "export".as_ref(),
        site.as_os_str(),
        unrouted.as_os_str(),
        "-o".as_ref(),
        out.as_os_str(),
    ]));
    assert_eq!(code, 2);
    assert!(
        err.contains("no routes") && err.contains("--drones K"),
        "{err}"
    );
}

#[test]
fn a_geojson_site_round_trips_through_import_plan_and_export_geojson() {
    use argus_core::geo::{EnuFrame, Geodetic};
    let dir = tempfile::tempdir().unwrap();
    let site = dataset("field-sitl.geojson");
    let scenario = dir.path().join("site.json");
    let (code, _, err) = parts(&argus([
        "import".as_ref(),
        site.as_os_str(),
        "--origin".as_ref(),
        "47.397742,8.545594,488".as_ref(),
        "--aov".as_ref(),
        "100".as_ref(),
        "--r-max".as_ref(),
        "20".as_ref(),
        "-o".as_ref(),
        scenario.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let plan = dir.path().join("site.plan.json");
    let (code, err) = plan_to(&scenario, &plan);
    assert_eq!(code, 0, "{err}");
    let map = dir.path().join("site.geojson");
    let (code, _, err) = parts(&argus([
        "export-geojson".as_ref(),
        scenario.as_os_str(),
        plan.as_os_str(),
        "-o".as_ref(),
        map.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let read = |p: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let (drawn, planned, back) = (read(&site), read(&plan), read(&map));
    let ids = |v: &serde_json::Value, role: &str| -> Vec<String> {
        let mut ids: Vec<String> = v["features"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|f| f["properties"]["role"] == role)
            .map(|f| f["properties"]["id"].as_str().unwrap().to_string())
            .collect();
        ids.sort();
        ids
    };
    assert_eq!(ids(&drawn, "target"), ids(&back, "target"));
    assert_eq!(ids(&drawn, "target").len(), 30);
    let frame = EnuFrame::new(Geodetic {
        lat_deg: 47.397742,
        lon_deg: 8.545594,
        alt_m: 488.0,
    });
    let cameras = planned["cameras"].as_array().unwrap();
    let points: Vec<&serde_json::Value> = back["features"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["properties"]["role"] == "camera")
        .collect();
    assert_eq!(points.len(), cameras.len());
    for (c, p) in cameras.iter().zip(points) {
        assert_eq!(c["id"], p["properties"]["id"]);
        let q = p["geometry"]["coordinates"].as_array().unwrap();
        let at = frame.to_enu(Geodetic {
            lon_deg: q[0].as_f64().unwrap(),
            lat_deg: q[1].as_f64().unwrap(),
            alt_m: q[2].as_f64().unwrap(),
        });
        let xy = c["position"].as_array().unwrap();
        let (x, y) = (xy[0].as_f64().unwrap(), xy[1].as_f64().unwrap());
        assert!(
            (at.x - x).hypot(at.y - y) < 0.05 && at.z.abs() < 0.05,
            "{}: {at} against ({x}, {y}, 0)",
            c["id"]
        );
        assert_eq!(c["covers"], p["properties"]["covers"]);
    }
}

#[test]
fn bad_geojson_is_refused_with_the_feature_and_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            r#"{"type": "Feature"}"#,
            "type: expected \"FeatureCollection\"",
        ),
        (
            r#"{"type": "FeatureCollection", "features": [{"type": "Feature",
               "properties": {"role": "target", "id": "t"},
               "geometry": {"type": "Point", "coordinates": [8.5, 47.4]}}]}"#,
            "features[0].geometry.type: is \"Point\", but a target is a LineString",
        ),
        (
            r#"{"type": "FeatureCollection", "features": [{"type": "Feature",
               "properties": {"role": "target"},
               "geometry": {"type": "LineString", "coordinates": [[8.5, 47.4], [8.5001, 47.4]]}}]}"#,
            "features[0].properties.id: is missing",
        ),
        (
            r#"{"type": "FeatureCollection", "features": [{"type": "Feature",
               "properties": {"role": "target", "id": "t"},
               "geometry": {"type": "LineString", "coordinates": [[8.5, 47.4], [8.5001, 97.4]]}}]}"#,
            "features[0].geometry.coordinates[1]: is [8.5001, 97.4], expected [longitude",
        ),
        ("not json", "malformed JSON"),
    ];
    for (k, (text, expected)) in cases.iter().enumerate() {
        let file = dir.path().join(format!("bad{k}.geojson"));
        std::fs::write(&file, text).unwrap();
        let out = dir.path().join(format!("bad{k}.json"));
        let (code, _, err) = parts(&argus([
            "import".as_ref(),
            file.as_os_str(),
            "-o".as_ref(),
            out.as_os_str(),
        ]));
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(expected), "{k}: {err}");
        assert!(!out.exists());
    }
}
