//! The 3D pose tolerance test is sound: every camera of a tolerant 3D plan covers its targets
//! from every pose of its tolerance set (the cylinder of radius δ and half-height δ_v, pans
//! within γ, tilts within τ) by the exact 3D predicate. Random plazas with buildings, walls and
//! kiosks; 1000 poses probed per (camera, target), a quarter of each coordinate at its bound.

use argus_3d::generate::{plaza, PlazaOptions};
use argus_3d::{plan, verify, Coverage3, Options, Pose3};
use argus_core::file::validate_scenario;
use argus_core::model::PoseTolerance;
use glam::{DVec2, DVec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

const PROBES: usize = 1000;

/// `bound` or `−bound` a quarter of the time, else uniform in between.
fn within(bound: f64, rng: &mut ChaCha8Rng) -> f64 {
    if rng.random_bool(0.25) {
        bound.copysign(rng.random_range(-1.0..1.0))
    } else {
        bound * rng.random_range(-1.0..=1.0)
    }
}

#[test]
fn every_tolerant_3d_camera_covers_from_every_pose_of_its_tolerance() {
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    let (mut pairs, mut failures) = (0, Vec::new());
    let mut seed = 0;
    let mut done = 0;
    while done < 12 {
        seed += 1;
        let options = PlazaOptions {
            seed,
            size: rng.random_range(30.0..50.0),
            buildings: rng.random_range(0..3),
            walls: rng.random_range(0..4),
            kiosks: rng.random_range(0..3),
            people: rng.random_range(3..10),
            groups: rng.random_range(0..3),
            group_radius: rng.random_range(1.5..4.0),
            camera: (
                rng.random_range(60.0..120.0),
                rng.random_range(45.0..90.0),
                rng.random_range(15.0..30.0),
            ),
            walk_mps: None,
        };
        let Ok(file) = plaza(&options) else {
            continue;
        };
        done += 1;
        let mut s = validate_scenario(&file, "random").unwrap();
        s.camera.max_view_angle = rng.random_range(50f64..90.0).to_radians();
        s.altitudes.min = 3.0;
        s.altitudes.max = 12.0;
        s.altitudes.step = 3.0;
        let tol = PoseTolerance {
            horizontal: rng.random_range(0.1..1.5),
            vertical: rng.random_range(0.0..0.5),
            heading: rng.random_range(0f64..3.0).to_radians(),
            tilt: rng.random_range(0f64..3.0).to_radians(),
        };
        s.camera.tolerance = tol;
        let p = plan(&s, &Options::default()).unwrap();
        let recorded = p.pose_tolerance();
        assert!(
            (recorded.heading - tol.heading).abs() < 1e-10
                && (recorded.tilt - tol.tilt).abs() < 1e-10
                && (recorded.horizontal, recorded.vertical) == (tol.horizontal, tol.vertical),
            "the plan records its tolerance: {recorded:?} for {tol:?}"
        );
        let v = verify(&s, &p);
        assert!(v.passed(), "seed {seed}: {}", v.report(&s, &p));
        let exact = s.with_tolerance(PoseTolerance::default());
        let coverage = Coverage3::new(&exact);
        // The plan's cameras, and random poses aimed near a target that the tolerant test
        // accepts (so that every condition is probed where it binds, not only where the
        // planner's sweep put the poses).
        let mut accepted: Vec<(Pose3, usize, String)> = Vec::new();
        for c in &p.cameras {
            let pose = argus_3d::verify::pose_of(c);
            for id in &c.covers {
                accepted.push((pose, s.target_index(id).unwrap(), c.id.clone()));
            }
        }
        let tolerant = Coverage3::new(&s);
        for _ in 0..400 {
            let t = rng.random_range(0..s.targets.len());
            let centre = s.targets[t].midpoint();
            let flat = centre
                + DVec2::from_angle(rng.random_range(0.0..TAU))
                    * rng.random_range(1.0..s.camera.r_max);
            let at = DVec3::new(flat.x, flat.y, rng.random_range(1.0..12.0));
            let aim = Pose3::looking_at(at, DVec3::new(centre.x, centre.y, 0.9));
            let pose = Pose3 {
                pan: aim.pan + rng.random_range(-0.3..0.3),
                tilt: aim.tilt + rng.random_range(-0.3..0.3),
                ..aim
            };
            if tolerant.check(&pose, t).is_ok() {
                accepted.push((pose, t, "a random pose".into()));
            }
        }
        for (pose, t, by) in &accepted {
            pairs += 1;
            for _ in 0..PROBES {
                let r = if rng.random_bool(0.25) {
                    tol.horizontal
                } else {
                    tol.horizontal * rng.random::<f64>().sqrt()
                };
                let flat = DVec2::from_angle(rng.random_range(0.0..TAU)) * r;
                let probe = Pose3 {
                    position: pose.position
                        + DVec3::new(flat.x, flat.y, within(tol.vertical, &mut rng)),
                    pan: pose.pan + within(tol.heading, &mut rng),
                    tilt: pose.tilt + within(tol.tilt, &mut rng),
                };
                if let Err(f) = coverage.check(&probe, *t) {
                    failures.push(format!(
                        "seed {seed}: {by} covers {} with tolerance, but {probe:?} fails: {}",
                        s.targets[*t].id,
                        f.describe(&s)
                    ));
                }
            }
        }
    }
    assert!(pairs > 300, "only {pairs} pairs probed");
    assert!(
        failures.is_empty(),
        "{} of {} probes failed, e.g.\n{}",
        failures.len(),
        pairs * PROBES,
        failures[..failures.len().min(5)].join("\n")
    );
}
