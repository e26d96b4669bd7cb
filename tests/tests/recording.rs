//! Rerun recordings, decoded again with rerun's own decoder and checked entity by entity.
//! The files are left in CARGO_TARGET_TMPDIR/rrd for `.ci/run` to check with `rerun rrd verify`.

mod common;
use common::{argus, dataset, parts};
use re_chunk::Chunk;
use re_log_types::{LogMsg, StoreKind};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn rrd_dir() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("rrd");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// All data chunks of the recording store, by entity path.
fn decode(path: &Path) -> BTreeMap<String, Vec<Chunk>> {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut out: BTreeMap<String, Vec<Chunk>> = BTreeMap::new();
    for msg in re_log_encoding::DecoderApp::decode_eager(file).unwrap() {
        if let LogMsg::ArrowMsg(store, arrow) = msg.unwrap() {
            if store.kind() != StoreKind::Recording {
                continue;
            }
            let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
            out.entry(chunk.entity_path().to_string())
                .or_default()
                .push(chunk);
        }
    }
    out
}

fn has_component(chunks: &[Chunk], component: &str) -> bool {
    chunks.iter().any(|c| {
        c.component_descriptors()
            .any(|d| d.component.as_str() == component)
    })
}

fn positions(chunks: &[Chunk]) -> Vec<[f32; 3]> {
    chunks
        .iter()
        .flat_map(|c| {
            c.iter_component::<rerun::components::Position3D>("Points3D:positions".into())
                .flat_map(|batch| batch.iter().map(|p| p.0 .0).collect::<Vec<_>>())
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The labels of an entity's line strips, one per strip.
fn strip_labels(chunks: &[Chunk]) -> Vec<String> {
    chunks
        .iter()
        .flat_map(|c| {
            c.iter_component::<rerun::components::Text>("LineStrips3D:labels".into())
                .flat_map(|batch| {
                    batch
                        .iter()
                        .map(|t| t.as_str().to_string())
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// How many line strips an entity has.
fn strip_count(chunks: &[Chunk]) -> usize {
    chunks
        .iter()
        .flat_map(|c| {
            c.iter_component::<rerun::components::LineStrip3D>("LineStrips3D:strips".into())
                .map(|batch| batch.len())
                .collect::<Vec<_>>()
        })
        .sum()
}

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

#[test]
fn plan_recording_has_every_target_camera_and_route() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = rrd_dir().join("courtyard.rrd");
    let plan_path = dir.path().join("p.json");
    let s = dataset("courtyard.json");
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        s.as_os_str(),
        "--drones=2".as_ref(),
        "--debug-geometry".as_ref(),
        "--rrd".as_ref(),
        rrd.as_os_str(),
        "-o".as_ref(),
        plan_path.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("recording: wrote"), "{err}");
    let scenario = read_json(&s);
    let plan = read_json(&plan_path);
    let entities = decode(&rrd);

    let targets: Vec<&str> = scenario["targets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["id"].as_str().unwrap())
        .collect();
    let logged_targets: Vec<&String> = entities
        .keys()
        .filter(|k| k.starts_with("/world/targets/") && k.matches('/').count() == 3)
        .collect();
    assert_eq!(logged_targets.len(), targets.len(), "{logged_targets:?}");
    // The outlines of each kind are one entity, every strip labelled with its target; with
    // --debug-geometry the exact CPFs are drawn for any method.
    let bcpf = strip_labels(&entities["/planner/bcpf"]);
    let cpf = strip_labels(&entities["/planner/cpf"]);
    let aov = strip_labels(&entities["/planner/aov"]);
    assert_eq!(strip_count(&entities["/planner/bcpf"]), bcpf.len());
    assert_eq!(aov.len(), targets.len(), "one AOV circle per target");
    for t in &targets {
        let chunks = &entities[&format!("/world/targets/{t}")];
        assert!(has_component(chunks, "LineStrips3D:strips"), "{t}");
        assert!(has_component(chunks, "Arrows3D:vectors"), "facing of {t}");
        for (kind, labels) in [("bcpf", &bcpf), ("cpf", &cpf), ("aov", &aov)] {
            assert!(labels.iter().any(|l| l == t), "{kind} of {t}");
        }
    }
    for l in bcpf.iter().chain(&cpf).chain(&aov) {
        assert!(targets.contains(&l.as_str()), "outline labelled {l}");
    }
    for o in scenario["obstacles"].as_array().unwrap() {
        assert!(entities.contains_key(&format!("/world/obstacles/{}", o["id"].as_str().unwrap())));
    }
    let cameras = plan["cameras"].as_array().unwrap();
    let logged_cameras = entities
        .keys()
        .filter(|k| k.starts_with("/world/cameras/") && k.matches('/').count() == 3)
        .count();
    assert_eq!(logged_cameras, cameras.len());
    for c in cameras {
        let id = c["id"].as_str().unwrap();
        let pos = positions(&entities[&format!("/world/cameras/{id}")]);
        let want = [
            c["position"][0].as_f64().unwrap() as f32,
            c["position"][1].as_f64().unwrap() as f32,
            0.0,
        ];
        assert_eq!(pos, vec![want], "{id}");
        // The wedge, then a sightline per covered target.
        let covers = c["covers"].as_array().unwrap().len();
        assert_eq!(
            strip_count(&entities[&format!("/world/cameras/{id}")]),
            1 + covers,
            "{id}"
        );
    }
    for r in plan["routes"].as_array().unwrap() {
        let d = r["drone"].as_str().unwrap();
        assert!(has_component(
            &entities[&format!("/world/routes/{d}")],
            "LineStrips3D:strips"
        ));
    }
    // One greedy pick per camera, and the uncovered count from the total down to zero.
    let picks: usize = entities["/planner/greedy/pick"]
        .iter()
        .map(|c| c.num_rows())
        .sum();
    assert_eq!(picks, cameras.len());
    let uncovered: usize = entities["/planner/uncovered"]
        .iter()
        .map(|c| c.num_rows())
        .sum();
    assert_eq!(uncovered, cameras.len() + 1);
    assert!(has_component(&entities["/stats"], "TextDocument:text"));
    let candidates = positions(&entities["/planner/candidates"]);
    assert_eq!(
        candidates.len() as u64,
        plan["stats"]["candidates"].as_u64().unwrap()
    );
}

#[test]
fn view_records_an_existing_plan_without_planning() {
    let dir = tempfile::tempdir().unwrap();
    let s = dataset("testbed-5.json");
    let plan_path = dir.path().join("p.json");
    let o = argus([
        "plan".as_ref(),
        s.as_os_str(),
        "-o".as_ref(),
        plan_path.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(0));
    let rrd = rrd_dir().join("testbed-5-view.rrd");
    let (code, _, err) = parts(&argus([
        "view".as_ref(),
        s.as_os_str(),
        plan_path.as_os_str(),
        "--rrd".as_ref(),
        rrd.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let entities = decode(&rrd);
    assert!(
        entities.keys().all(|k| !k.starts_with("/planner")),
        "no planner internals"
    );
    let plan = read_json(&plan_path);
    for c in plan["cameras"].as_array().unwrap() {
        assert!(entities.contains_key(&format!("/world/cameras/{}", c["id"].as_str().unwrap())));
    }
    for k in 1..=5 {
        assert!(entities.contains_key(&format!("/world/targets/t{k}")));
    }
    // A scenario alone, and a missing sink.
    let alone = rrd_dir().join("testbed-5-scene.rrd");
    let (code, _, err) = parts(&argus([
        "view".as_ref(),
        s.as_os_str(),
        "--rrd".as_ref(),
        alone.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    assert!(decode(&alone)
        .keys()
        .all(|k| !k.starts_with("/world/cameras")));
    let (code, _, err) = parts(&argus(["view".as_ref(), s.as_os_str()]));
    assert_eq!(code, 2);
    assert!(
        err.contains("needs --rrd FILE, --spawn or --connect URL"),
        "{err}"
    );
}

#[test]
fn paper_large_recording_stays_small() {
    let rrd = rrd_dir().join("paper-large.rrd");
    let s = dataset("paper-large.json");
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        s.as_os_str(),
        "--rrd".as_ref(),
        rrd.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let bytes = std::fs::metadata(&rrd).unwrap().len();
    assert!(bytes <= 5 * 1024 * 1024, "paper-large.rrd is {bytes} bytes");
    assert_eq!(
        decode(&rrd)
            .keys()
            .filter(|k| k.starts_with("/world/targets/") && k.matches('/').count() == 3)
            .count(),
        80
    );
}

#[test]
fn plaza_recording_puts_cameras_at_their_altitude() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = rrd_dir().join("plaza-3d.rrd");
    let plan_path = dir.path().join("p.json");
    let s = dataset("plaza-3d.json");
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        s.as_os_str(),
        "--drones=3".as_ref(),
        "--rrd".as_ref(),
        rrd.as_os_str(),
        "-o".as_ref(),
        plan_path.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let plan = read_json(&plan_path);
    let entities = decode(&rrd);
    for c in plan["cameras"].as_array().unwrap() {
        let id = c["id"].as_str().unwrap();
        let want: Vec<f32> = c["position"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap() as f32)
            .collect();
        let pos = positions(&entities[&format!("/world/cameras/{id}")]);
        assert_eq!(pos, vec![[want[0], want[1], want[2]]], "{id}");
        let view = &entities[&format!("/world/cameras/{id}/view")];
        assert!(has_component(view, "Pinhole:image_from_camera"), "{id}");
        assert!(has_component(view, "Transform3D:translation"), "{id}");
    }
    // Buildings are drawn with their walls: footprint, roof outline and vertical edges.
    let building = &entities["/world/obstacles/building1"];
    assert!(has_component(building, "LineStrips3D:strips"));
    assert!(has_component(building, "Mesh3D:triangle_indices"));
    assert_eq!(plan["routes"].as_array().unwrap().len(), 3);
}

#[test]
fn simulation_flies_plaza_and_records_every_drone() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = rrd_dir().join("plaza-3d-sim.rrd");
    let mcap = rrd_dir().join("plaza-3d-sim.mcap");
    let _ = std::fs::remove_file(&mcap);
    let plan_path = dir.path().join("p.json");
    let s = dataset("plaza-3d.json");
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        s.as_os_str(),
        "--drones=3".as_ref(),
        "--speed=4".as_ref(),
        "--mcap".as_ref(),
        mcap.as_os_str(),
        "--rrd".as_ref(),
        rrd.as_os_str(),
        "-o".as_ref(),
        plan_path.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    let plan = read_json(&plan_path);
    let n = plan["cameras"].as_array().unwrap().len();
    assert!(
        err.contains(&format!("viewpoints visited: {n} of {n}")),
        "{err}"
    );
    assert!(
        err.contains("targets captured (checked from the actual poses): 40 of 40"),
        "{err}"
    );
    assert!(err.contains("collisions: 0"), "{err}");
    let entities = decode(&rrd);
    for d in ["d1", "d2", "d3"] {
        let pose = &entities[&format!("/world/drones/{d}")];
        assert!(has_component(pose, "Transform3D:translation"), "{d}");
        let rows: usize = pose.iter().map(|c| c.num_rows()).sum();
        assert!(rows > 100, "{d}: {rows} samples");
        assert!(has_component(
            &entities[&format!("/world/drones/{d}/camera")],
            "Pinhole:image_from_camera"
        ));
        assert!(has_component(
            &entities[&format!("/drones/{d}/energy_j")],
            "Scalars:scalars"
        ));
    }
    let events: usize = entities["/events"].iter().map(|c| c.num_rows()).sum();
    // Take-off, landing, and an arrival and a capture per camera, at least.
    assert!(events >= 2 * 3 + 2 * n, "{events} events");

    // The MCAP file holds the same run: per drone as many transforms as the recording has
    // samples, ending at the same position; the same events.
    use foxglove::messages::{FrameTransform, Log};
    use foxglove::Decode;
    let bytes = std::fs::read(&mcap).unwrap();
    let mut per_drone: BTreeMap<String, Vec<[f64; 3]>> = BTreeMap::new();
    let mut logs = 0;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        match m.channel.topic.as_str() {
            "/tf" => {
                let tf = FrameTransform::decode(&m.data[..]).unwrap();
                if tf.child_frame_id.starts_with('d') {
                    let v = tf.translation.unwrap();
                    per_drone
                        .entry(tf.child_frame_id)
                        .or_default()
                        .push([v.x, v.y, v.z]);
                }
            }
            "/events" => {
                Log::decode(&m.data[..]).unwrap();
                logs += 1;
            }
            _ => {}
        }
    }
    assert_eq!(logs, events);
    for d in ["d1", "d2", "d3"] {
        let chunks = &entities[&format!("/world/drones/{d}")];
        let rows: usize = chunks.iter().map(|c| c.num_rows()).sum();
        let from_mcap = &per_drone[d];
        assert_eq!(from_mcap.len(), rows, "{d}");
        let last_rrd = chunks
            .iter()
            .flat_map(|c| {
                c.iter_component::<rerun::components::Translation3D>(
                    "Transform3D:translation".into(),
                )
                .flat_map(|b| b.iter().map(|t| t.0 .0).collect::<Vec<_>>())
                .collect::<Vec<_>>()
            })
            .last()
            .unwrap();
        let last_mcap = from_mcap.last().unwrap();
        for i in 0..3 {
            assert!(
                (last_rrd[i] as f64 - last_mcap[i]).abs() < 1e-3,
                "{d}: {last_rrd:?} vs {last_mcap:?}"
            );
        }
    }
}

#[test]
fn a_watch_of_walkers_is_recorded_with_their_motion_and_coverage() {
    let rrd = rrd_dir().join("plaza-walk-sim.rrd");
    let mcap = rrd_dir().join("plaza-walk-sim.mcap");
    let s = dataset("plaza-walk.json");
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        s.as_os_str(),
        "--drones=4".as_ref(),
        "--duration=20".as_ref(),
        "--replan=5".as_ref(),
        "--mcap".as_ref(),
        mcap.as_os_str(),
        "--rrd".as_ref(),
        rrd.as_os_str(),
    ]));
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("watch: 4 drones over 40 moving of 40 targets for 20 s, replanning every 5 s (4 replans)"),
        "{err}"
    );
    assert!(
        err.contains("coverage of the 40 targets over the watch:"),
        "{err}"
    );
    assert!(err.contains("collisions: 0"), "{err}");
    assert!(err.contains("within reach of the depot"), "{err}");
    let entities = decode(&rrd);
    for series in ["/coverage", "/coverage/bound", "/coverage/reach"] {
        assert!(
            has_component(&entities[series], "Scalars:scalars"),
            "{series}"
        );
    }
    assert!(has_component(
        &entities["/world/watch/cameras"],
        "Points3D:positions"
    ));
    let motion = &entities["/world/targets/p1"];
    assert!(has_component(motion, "Transform3D:translation"));
    let rows: usize = motion
        .iter()
        .filter(|c| !c.is_static())
        .map(|c| c.num_rows())
        .sum();
    assert!(rows >= 200, "{rows} poses of p1");
    assert!(has_component(
        &entities["/world/targets/p1/now"],
        "Points3D:colors"
    ));
    let events: usize = entities["/events"].iter().map(|c| c.num_rows()).sum();
    assert!(events >= 4 + 4 + 4, "{events} events");

    // The MCAP file moves the targets' frames as often, and its transforms come in time order
    // (targets' and drones' interleaved), so its chunks are ordered for players that seek.
    use foxglove::messages::FrameTransform;
    use foxglove::Decode;
    let bytes = std::fs::read(&mcap).unwrap();
    let mut p1 = 0;
    let mut last_time = 0;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        if m.channel.topic == "/tf" {
            assert!(m.log_time >= last_time, "{} after {last_time}", m.log_time);
            last_time = m.log_time;
            if FrameTransform::decode(&m.data[..]).unwrap().child_frame_id == "p1" {
                p1 += 1;
            }
        }
    }
    assert_eq!(p1, rows);
}

#[test]
fn replanning_needs_moving_targets_and_a_watch_writes_no_plan() {
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        dataset("plaza-3d.json").as_os_str(),
        "--replan=5".as_ref(),
    ]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("has no tracks"), "{err}");
    let (code, _, err) = parts(&argus([
        "simulate".as_ref(),
        dataset("plaza-walk.json").as_os_str(),
        "-o".as_ref(),
        "x.plan.json".as_ref(),
    ]));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no one plan is flown"), "{err}");
}
