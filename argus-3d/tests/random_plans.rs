//! Every 3D plan for 100 random 3D scenarios passes the exact 3D check.

use argus_3d::generate::{plaza, PlazaOptions};
use argus_3d::{plan, verify, Options};
use argus_core::file::validate_scenario;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn every_plan_of_100_random_3d_scenarios_verifies() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut cameras, mut targets, mut uncoverable) = (0, 0, 0);
    let mut done = 0;
    let mut seed = 0;
    while done < 100 {
        seed += 1;
        let options = PlazaOptions {
            seed,
            size: rng.random_range(30.0..60.0),
            buildings: rng.random_range(0..3),
            walls: rng.random_range(0..4),
            kiosks: rng.random_range(0..3),
            people: rng.random_range(3..16),
            groups: rng.random_range(0..4),
            group_radius: rng.random_range(1.5..4.0),
            camera: (
                rng.random_range(50.0..120.0),
                rng.random_range(40.0..90.0),
                rng.random_range(10.0..30.0),
            ),
            walk_mps: None,
        };
        let Ok(file) = plaza(&options) else {
            continue;
        };
        let mut s = validate_scenario(&file, "random").expect("generated scenarios are valid");
        s.camera.tilt_min = rng.random_range(-90f64..-20.0).to_radians();
        s.camera.tilt_max = rng.random_range(0f64..40.0).to_radians();
        s.camera.max_elevation = rng.random_range(30f64..80.0).to_radians();
        s.camera.max_view_angle = rng.random_range(45f64..90.0).to_radians();
        s.altitudes.min = rng.random_range(1.0..4.0);
        s.altitudes.max = s.altitudes.min + rng.random_range(0.0..16.0);
        s.altitudes.step = rng.random_range(1.0..4.0);
        let p = plan(&s, &Options::default()).unwrap();
        let v = verify(&s, &p);
        assert!(v.passed(), "seed {seed}: {}", v.report(&s, &p));
        assert_eq!(v.covered() + p.uncoverable.len(), s.targets.len());
        let standoff = Options::default().standoff_m;
        for c in &p.cameras {
            let z = c.position.z.expect("3D cameras have an altitude");
            assert!(z >= s.altitudes.min - 1e-9 && z <= s.altitudes.max + 1e-9);
            // The drone keeps its standoff from every wall, person and roof it is level with.
            let q = c.position.xy();
            let walls = s.obstacles.iter().flat_map(|o| {
                o.edges()
                    .map(|e| (e, 0.0, o.height.unwrap_or(f64::INFINITY)))
            });
            let people = s.targets.iter().map(|t| (t.segment(), t.base, t.top()));
            for (seg, z0, z1) in walls.chain(people) {
                if z0 < z + standoff && z1 > z - standoff {
                    let d = argus_core::geometry::point_segment_distance(q, &seg);
                    assert!(
                        d >= standoff - 1e-9,
                        "seed {seed}: {} {d} m from a wall",
                        c.id
                    );
                }
            }
            for o in s.obstacles.iter().filter(|o| o.closed) {
                let roof = o.height.unwrap_or(f64::INFINITY);
                let over = argus_core::geometry::winding_number(&o.points, q) != 0;
                assert!(
                    !(over && z < roof + standoff),
                    "seed {seed}: {} on a roof",
                    c.id
                );
            }
        }
        cameras += p.cameras.len();
        targets += s.targets.len();
        uncoverable += p.uncoverable.len();
        done += 1;
    }
    eprintln!("100 random 3D scenarios: {targets} targets, {cameras} cameras, {uncoverable} uncoverable, all verified");
    assert!(cameras > 100 && uncoverable * 4 < targets);
}

#[test]
fn plans_do_not_depend_on_the_thread_count() {
    let file = plaza(&PlazaOptions::default()).unwrap();
    let s = validate_scenario(&file, "plaza-3d").unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| argus_core::file::to_json(&plan(&s, &Options::default()).unwrap()))
    };
    assert_eq!(run(1), run(2));
}
