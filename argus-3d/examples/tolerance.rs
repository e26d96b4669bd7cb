//! How conservative the pose tolerance tests are (docs/results.md, "Positioning tolerance").
//!
//! For random scenarios, every (pose, target) that the exact predicate accepts at a random
//! candidate pose is probed at `PROBES` poses of its tolerance set (a quarter of each
//! coordinate at its bound). Those no probe breaks are *robust by probing*; the figure is the
//! share of them that the tolerance test rejects. Probing can miss a failing pose, so the
//! share is an upper bound on how conservative the test is. Also counted: pairs the test
//! accepts that a probe breaks (soundness; must be 0).
//!
//! ```sh
//! cargo run --release -p argus-3d --example tolerance
//! ```

use argus_3d::generate::{plaza, PlazaOptions};
use argus_3d::{Coverage3, Pose3};
use argus_core::file::validate_scenario;
use argus_core::generate::{generate, GenerateOptions};
use argus_core::model::PoseTolerance;
use argus_core::sweep::sweep;
use argus_core::{CameraPose, Coverage, Scenario};
use glam::{DVec2, DVec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

const PROBES: usize = 2000;

/// `bound` or `−bound` a quarter of the time, else uniform in between.
fn within(bound: f64, rng: &mut ChaCha8Rng) -> f64 {
    if rng.random_bool(0.25) {
        bound.copysign(rng.random_range(-1.0..1.0))
    } else {
        bound * rng.random_range(-1.0..=1.0)
    }
}

/// A horizontal offset in the disk of radius `r`, on its circle a quarter of the time.
fn in_disk(r: f64, rng: &mut ChaCha8Rng) -> DVec2 {
    let d = if rng.random_bool(0.25) {
        r
    } else {
        r * rng.random::<f64>().sqrt()
    };
    DVec2::from_angle(rng.random_range(0.0..TAU)) * d
}

#[derive(Default)]
struct Tally {
    pairs: usize,
    robust: usize,
    robust_rejected: usize,
    accepted_broken: usize,
}

impl Tally {
    fn add(&mut self, probed_robust: bool, accepted: bool) {
        self.pairs += 1;
        self.robust += usize::from(probed_robust);
        self.robust_rejected += usize::from(probed_robust && !accepted);
        self.accepted_broken += usize::from(!probed_robust && accepted);
    }

    fn print(&self, what: &str) {
        println!(
            "{what}: {} pairs covered at the nominal pose, {} robust by probing ({PROBES} poses each); the test rejects {} of those ({:.1} %) and accepts {} that a probe breaks",
            self.pairs,
            self.robust,
            self.robust_rejected,
            100.0 * self.robust_rejected as f64 / self.robust.max(1) as f64,
            self.accepted_broken
        );
    }
}

fn planar(rng: &mut ChaCha8Rng) -> Tally {
    let mut tally = Tally::default();
    for case in 0..30 {
        let f = generate(&GenerateOptions {
            targets: rng.random_range(5..=25),
            seed: case,
            width: 40.0,
            height: 40.0,
            aov_deg: rng.random_range(40.0..150.0),
            r_max: rng.random_range(8.0..25.0),
            obstacles: rng.random_range(0..=6),
            ..GenerateOptions::default()
        })
        .unwrap();
        let mut s: Scenario = validate_scenario(&f, "random").unwrap();
        if rng.random_bool(0.5) {
            s.camera.r_min = rng.random_range(0.5..3.0);
        }
        if rng.random_bool(0.5) {
            s.camera.max_view_angle = rng.random_range(30f64..89.0).to_radians();
        }
        let tol = PoseTolerance::planar(
            rng.random_range(0.05..1.5),
            rng.random_range(0.0..3f64).to_radians(),
        );
        let exact = Coverage::new(&s);
        let tolerant_scenario = s.with_tolerance(tol);
        let tolerant = Coverage::new(&tolerant_scenario);
        for _ in 0..60 {
            let t = &s.targets[rng.random_range(0..s.targets.len())];
            let at = t.midpoint()
                + DVec2::from_angle(rng.random_range(0.0..TAU))
                    * rng.random_range(0.0..s.camera.r_max);
            for c in sweep(&exact, at) {
                let pose = CameraPose::from_degrees(c.position, c.heading_deg);
                for &t in &c.covers {
                    let t = t as usize;
                    let robust = (0..PROBES).all(|_| {
                        let probe = CameraPose {
                            position: pose.position + in_disk(tol.horizontal, rng),
                            heading: pose.heading + within(tol.heading, rng),
                        };
                        exact.check(&probe, t).is_ok()
                    });
                    tally.add(robust, tolerant.check(&pose, t).is_ok());
                }
            }
        }
    }
    tally
}

fn spatial(rng: &mut ChaCha8Rng) -> Tally {
    let mut tally = Tally::default();
    let mut seed = 0;
    let mut done = 0;
    while done < 15 {
        seed += 1;
        let Ok(file) = plaza(&PlazaOptions {
            seed,
            size: 40.0,
            buildings: rng.random_range(0..3),
            walls: rng.random_range(0..4),
            kiosks: rng.random_range(0..3),
            people: rng.random_range(3..10),
            groups: 0,
            camera: (90.0, 60.0, 20.0),
            ..PlazaOptions::default()
        }) else {
            continue;
        };
        done += 1;
        let s = validate_scenario(&file, "plaza").unwrap();
        let tol = PoseTolerance {
            horizontal: rng.random_range(0.1..1.5),
            vertical: rng.random_range(0.0..0.5),
            heading: rng.random_range(0f64..3.0).to_radians(),
            tilt: rng.random_range(0f64..3.0).to_radians(),
        };
        let exact = Coverage3::new(&s);
        let tolerant_scenario = s.with_tolerance(tol);
        let tolerant = Coverage3::new(&tolerant_scenario);
        for _ in 0..600 {
            let t = rng.random_range(0..s.targets.len());
            let centre = s.targets[t].midpoint();
            let flat = centre
                + DVec2::from_angle(rng.random_range(0.0..TAU)) * rng.random_range(1.0..20.0);
            let at = DVec3::new(flat.x, flat.y, rng.random_range(1.0..12.0));
            let aim = Pose3::looking_at(at, DVec3::new(centre.x, centre.y, 0.9));
            let pose = Pose3 {
                pan: aim.pan + rng.random_range(-0.2..0.2),
                tilt: aim.tilt + rng.random_range(-0.2..0.2),
                ..aim
            };
            if exact.check(&pose, t).is_err() {
                continue;
            }
            let robust = (0..PROBES).all(|_| {
                let d = in_disk(tol.horizontal, rng);
                let probe = Pose3 {
                    position: pose.position + DVec3::new(d.x, d.y, within(tol.vertical, rng)),
                    pan: pose.pan + within(tol.heading, rng),
                    tilt: pose.tilt + within(tol.tilt, rng),
                };
                exact.check(&probe, t).is_ok()
            });
            tally.add(robust, tolerant.check(&pose, t).is_ok());
        }
    }
    tally
}

fn main() {
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    planar(&mut rng).print("2D");
    spatial(&mut rng).print("3D");
}
