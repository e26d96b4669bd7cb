//! Exported missions read back: every camera's waypoint, converted back to the local frame, is
//! where the plan puts the camera (within 5 cm), its yaw the plan's heading turned to
//! clockwise-from-north (within 0.01°), in the order of the route; for both firmwares and both
//! formats, on a 2D and a 3D scenario, and one mission per sortie for a drone that needs
//! several batteries. The files are also written under
//! `target/tmp/missions/` for CI's checks with MAVSDK's and pymavlink's own loaders.

use argus_core::file::{read_scenario, Plan};
use argus_core::geo::{EnuFrame, Geodetic};
use argus_core::model::Fleet;
use argus_core::Scenario;
use argus_sim::export::{missions, qgc_plan, wpl, Firmware, Mission};
use std::path::Path;

/// A mission item as read back from a file: command and params (lat, lon, alt in 4..7).
#[derive(Debug)]
struct Read {
    command: u16,
    params: [f64; 7],
}

fn from_qgc(text: &str) -> (Vec<Read>, [f64; 3]) {
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    assert_eq!(v["version"], 1);
    assert_eq!(v["mission"]["version"], 2);
    assert_eq!(v["geoFence"]["version"], 2);
    assert_eq!(v["rallyPoints"]["version"], 2);
    let home = v["mission"]["plannedHomePosition"].as_array().unwrap();
    let home = [0, 1, 2].map(|i| home[i].as_f64().unwrap());
    let items = v["mission"]["items"]
        .as_array()
        .unwrap()
        .iter()
        .map(|item| {
            let p = item["params"].as_array().unwrap();
            Read {
                command: item["command"].as_u64().unwrap() as u16,
                params: std::array::from_fn(|i| p[i].as_f64().unwrap_or(f64::NAN)),
            }
        })
        .collect();
    (items, home)
}

fn from_wpl(text: &str) -> (Vec<Read>, [f64; 3]) {
    let mut rows = text.lines();
    assert_eq!(rows.next(), Some("QGC WPL 110"));
    let rows: Vec<Vec<f64>> = rows
        .map(|r| r.split('\t').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 12);
        assert_eq!(r[0], k as f64);
    }
    let home = [rows[0][8], rows[0][9], rows[0][10]];
    let items = rows[1..]
        .iter()
        .map(|r| Read {
            command: r[3] as u16,
            params: std::array::from_fn(|i| r[4 + i]),
        })
        .collect();
    (items, home)
}

/// The camera waypoints of `items` with their yaw: PX4's waypoint before its capture (yaw in
/// p4), ArduPilot's before its CONDITION_YAW (yaw in its p1).
fn shots(items: &[Read], firmware: Firmware) -> Vec<(&Read, f64)> {
    let mut out = Vec::new();
    for (k, item) in items.iter().enumerate() {
        match firmware {
            Firmware::Px4 if item.command == 2000 => {
                let wp = &items[k - 1];
                assert_eq!(wp.command, 16);
                out.push((wp, wp.params[3]));
            }
            Firmware::ArduPilot if item.command == 115 => {
                let wp = &items[k - 1];
                assert_eq!(wp.command, 16);
                assert_eq!(items[k + 1].command, 2000);
                assert_eq!(items[k + 2].command, 19);
                out.push((wp, item.params[0]));
            }
            _ => {}
        }
    }
    out
}

fn geo_referenced(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../datasets/{name}.json"));
    let mut s = read_scenario(&path).unwrap();
    s.origin = Some(Geodetic {
        lat_deg: 47.397742,
        lon_deg: 8.545594,
        alt_m: 488.0,
    });
    s.fleet = Some(Fleet {
        altitude: 3.0,
        dwell_s: 1.0,
        speed_mps: 3.0,
        ..Fleet::with_drones(2)
    });
    s
}

fn routed(s: &Scenario) -> Plan {
    let options = argus_core::PlanOptions::default();
    let mut plan = argus_3d::plan_any(s, argus_3d::Planner::Auto, &options, None, false)
        .unwrap()
        .plan;
    plan.routes = argus_sim::route(s, &plan, s.fleet.as_ref().unwrap(), 1)
        .unwrap()
        .routes;
    plan
}

fn check(s: &Scenario, plan: &Plan, mission: &Mission, firmware: Firmware, format: &str) {
    let text = match format {
        "plan" => qgc_plan(mission, firmware),
        _ => wpl(mission),
    };
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/tmp/missions");
    std::fs::create_dir_all(&dir).unwrap();
    let fw = match firmware {
        Firmware::Px4 => "px4",
        Firmware::ArduPilot => "ardupilot",
    };
    let file = dir.join(format!("{}-{fw}-{}.{format}", s.name, mission.name));
    std::fs::write(&file, &text).unwrap();
    // What CI's check with MAVSDK and pymavlink (.ci/check_missions.py) expects of the file.
    let altitude = s.fleet.as_ref().unwrap().altitude;
    let cameras: Vec<serde_json::Value> = mission
        .cameras
        .iter()
        .map(|id| {
            let c = plan.cameras.iter().find(|c| &c.id == id).unwrap();
            let p = c.position.with_altitude(altitude);
            serde_json::json!({"id": id, "position": [p.x, p.y, p.z], "heading_deg": c.heading_deg})
        })
        .collect();
    let origin = plan.origin.unwrap();
    let expect = serde_json::json!({
        "firmware": fw,
        "origin": {"lat_deg": origin.lat_deg, "lon_deg": origin.lon_deg, "alt_m": origin.alt_m},
        "cameras": cameras,
    });
    std::fs::write(file.with_extension("expect.json"), expect.to_string()).unwrap();
    let (items, home) = match format {
        "plan" => from_qgc(&text),
        _ => from_wpl(&text),
    };
    let frame = EnuFrame::new(plan.origin.unwrap());
    let home_alt = home[2];
    assert_eq!(items.first().unwrap().command, 22, "take-off first");
    assert_eq!(items.last().unwrap().command, 20, "return to launch last");
    let found = shots(&items, firmware);
    assert_eq!(found.len(), mission.cameras.len(), "{file:?}");
    for ((wp, yaw), id) in found.iter().zip(&mission.cameras) {
        let camera = plan.cameras.iter().find(|c| &c.id == id).unwrap();
        let altitude = s.fleet.as_ref().unwrap().altitude;
        let want = camera.position.with_altitude(altitude);
        let at = frame.to_enu(Geodetic {
            lat_deg: wp.params[4],
            lon_deg: wp.params[5],
            alt_m: home_alt + wp.params[6],
        });
        assert!(
            at.distance(want) < 0.05,
            "{file:?} {id}: {at} against {want}"
        );
        let expected = (90.0 - camera.heading_deg).rem_euclid(360.0);
        let off = (yaw - expected + 540.0).rem_euclid(360.0) - 180.0;
        assert!(
            off.abs() < 0.01,
            "{file:?} {id}: yaw {yaw} against {expected}"
        );
    }
    if format == "plan" {
        inside_the_fence(&text, &items, &frame, home_alt, mission.ceiling_m, &file);
    }
    // Home is the drone's pad.
    let pad = frame.to_enu(Geodetic {
        lat_deg: home[0],
        lon_deg: home[1],
        alt_m: home[2],
    });
    assert!(
        pad.z.abs() < 0.05 && pad.truncate().length() < 20.0,
        "{pad}"
    );
}

/// Every positioned item of a `.plan` file lies within its geofence polygon (a box in the
/// local frame, as `argus export` writes it) and under `ceiling_m` above home.
fn inside_the_fence(
    text: &str,
    items: &[Read],
    frame: &EnuFrame,
    home_alt: f64,
    ceiling_m: f64,
    file: &Path,
) {
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    let polygons = v["geoFence"]["polygons"].as_array().unwrap();
    assert_eq!(polygons.len(), 1, "{file:?}");
    assert_eq!(polygons[0]["inclusion"], true);
    let corners: Vec<glam::DVec3> = polygons[0]["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            frame.to_enu(Geodetic {
                lat_deg: c[0].as_f64().unwrap(),
                lon_deg: c[1].as_f64().unwrap(),
                alt_m: frame.origin().alt_m,
            })
        })
        .collect();
    assert_eq!(corners.len(), 4, "{file:?}");
    let lo = corners.iter().fold(glam::DVec3::INFINITY, |a, &c| a.min(c));
    let hi = corners
        .iter()
        .fold(glam::DVec3::NEG_INFINITY, |a, &c| a.max(c));
    let positioned = items
        .iter()
        .filter(|i| i.params[4].is_finite() && i.params[4] != 0.0);
    let mut n = 0;
    for item in positioned {
        let at = frame.to_enu(Geodetic {
            lat_deg: item.params[4],
            lon_deg: item.params[5],
            alt_m: home_alt + item.params[6],
        });
        let (x, y) = (at.x, at.y);
        assert!(
            x > lo.x && x < hi.x && y > lo.y && y < hi.y,
            "{file:?}: item {} at {at} outside the fence {lo}–{hi}",
            item.command
        );
        assert!(
            item.params[6] < ceiling_m,
            "{file:?}: {at} above {ceiling_m} m"
        );
        n += 1;
    }
    assert!(n > 0, "{file:?}: no positioned item");
}

#[test]
fn exported_missions_put_every_camera_where_the_plan_does() {
    for name in ["paper-small", "plaza-3d"] {
        let s = geo_referenced(name);
        let plan = routed(&s);
        for firmware in [Firmware::Px4, Firmware::ArduPilot] {
            let missions = missions(&s, &plan, firmware).unwrap();
            let visited: usize = missions.iter().map(|m| m.cameras.len()).sum();
            assert_eq!(visited, plan.cameras.len(), "{name}: every camera once");
            for m in &missions {
                for format in ["plan", "waypoints"] {
                    check(&s, &plan, m, firmware, format);
                }
            }
        }
    }
}

#[test]
fn a_drone_that_flies_sorties_gets_one_mission_per_sortie() {
    // datasets/field-sorties.json: one drone, three batteries.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../datasets/field-sorties.json");
    let s = read_scenario(&path).unwrap();
    let plan = routed(&s);
    assert_eq!(plan.routes.len(), 3);
    for firmware in [Firmware::Px4, Firmware::ArduPilot] {
        let missions = missions(&s, &plan, firmware).unwrap();
        let names: Vec<&str> = missions.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, ["d1-s1", "d1-s2", "d1-s3"]);
        for (m, route) in missions.iter().zip(&plan.routes) {
            assert_eq!(m.cameras, route.cameras);
            // Each takes off from the pad and returns to it.
            for format in ["plan", "waypoints"] {
                check(&s, &plan, m, firmware, format);
            }
        }
    }
}

#[test]
fn exports_are_refused_without_an_origin_routes_or_fleet() {
    let mut s = geo_referenced("testbed-5");
    let plan = routed(&s);
    let unrouted = Plan {
        routes: Vec::new(),
        ..plan.clone()
    };
    let e = missions(&s, &unrouted, Firmware::Px4).unwrap_err();
    assert!(e.to_string().contains("--drones K"), "{e}");
    let nowhere = Plan {
        origin: None,
        ..plan.clone()
    };
    s.origin = None;
    let e = missions(&s, &nowhere, Firmware::Px4).unwrap_err();
    assert!(e.to_string().contains("\"origin\""), "{e}");
    s.origin = plan.origin;
    s.fleet = None;
    let e = missions(&s, &plan, Firmware::Px4).unwrap_err();
    assert!(e.to_string().contains("fleet"), "{e}");
}
