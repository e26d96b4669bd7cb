//! Flying real missions: every viewpoint visited, every target captured from the actual
//! poses, no collision, small position error, energy near the hover figure.

use argus_core::file::{read_scenario, Plan, Route};
use argus_sim::{simulate, EventKind, SimOptions};
use std::path::Path;

fn dataset(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../datasets")
        .join(name)
}

/// The plan with its cameras dealt round-robin to `k` drones (routing is argus-mtsp's job;
/// here any valid routes do).
fn with_routes(mut plan: Plan, k: usize) -> Plan {
    plan.routes = (0..k)
        .map(|d| Route {
            drone: format!("d{}", d + 1),
            sortie: 1,
            start_s: 0.0,
            cameras: plan
                .cameras
                .iter()
                .skip(d)
                .step_by(k)
                .map(|c| c.id.clone())
                .collect(),
            arrivals_s: Vec::new(),
            length_m: 0.0,
            time_s: 0.0,
            energy_j: 0.0,
        })
        .collect();
    plan
}

#[test]
fn three_drones_fly_the_plaza_plan() {
    let s = read_scenario(&dataset("plaza-3d.json")).unwrap();
    let mut small = s.clone();
    small.targets.truncate(12);
    let plan = argus_3d::plan(&small, &Default::default()).unwrap();
    let plan = with_routes(plan, 3);
    let o = SimOptions {
        speed_mps: 4.0,
        depot: glam::DVec3::new(50.0, 50.0, 0.0),
        ..Default::default()
    };
    let t0 = std::time::Instant::now();
    let r = simulate(&small, &plan, &o).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    assert!(r.completed, "all landed within {} s", r.duration_s);
    assert!(r.safe(), "{:?} {:?}", r.collisions, r.breaches);
    assert_eq!(r.captures.len(), plan.cameras.len());
    for c in &r.captures {
        for t in &c.planned {
            assert!(c.covered.contains(t), "capture {c:?}");
        }
    }
    assert_eq!(r.captured().len(), small.targets.len());
    eprintln!(
        "plaza (12 targets, {} cameras, 3 drones): {:.0} s simulated in {wall:.2} s ({:.0}× real time); position RMS at capture {:.3} m; energy {:?} J",
        plan.cameras.len(),
        r.duration_s,
        r.duration_s / wall,
        r.position_rms_m(),
        r.energy_j.iter().map(|e| e.round()).collect::<Vec<_>>()
    );
    assert!(r.position_rms_m() <= 0.05, "{}", r.position_rms_m());
}

/// Collision detection is real: two drones sent to the same spot hit each other.
/// Collisions are detected and reported: two drones sent to one spot, with the separation
/// that would keep them apart switched off.
#[test]
fn two_drones_at_one_spot_collide() {
    let s = read_scenario(&dataset("plaza-3d.json")).unwrap();
    let mut small = s.clone();
    small.targets.truncate(1);
    let mut plan = argus_3d::plan(&small, &Default::default()).unwrap();
    let mut twin = plan.cameras[0].clone();
    twin.id = "twin".into();
    plan.cameras.push(twin);
    let plan = with_routes(plan, 2);
    let o = SimOptions {
        speed_mps: 4.0,
        duration_s: 300.0,
        depot: glam::DVec3::new(50.0, 50.0, 0.0),
        separation: false,
        ..Default::default()
    };
    let r = simulate(&small, &plan, &o).unwrap();
    assert!(
        r.collisions
            .iter()
            .any(|(_, what)| what.starts_with("drone")),
        "{:?}",
        r.collisions
    );
    assert!(r.events.iter().any(|e| e.kind == EventKind::Collision));
    // With separation on, the second steps aside until the first has gone, then shoots.
    let r = simulate(
        &small,
        &plan,
        &SimOptions {
            separation: true,
            ..o
        },
    )
    .unwrap();
    assert!(r.safe(), "{:?} {:?}", r.collisions, r.breaches);
    assert!(r.completed);
    assert_eq!(r.viewpoints_visited().len(), 2);
}

/// Hovering draws the paper's 61.125 W: a drone that only takes off and lands spends about
/// that power over its flight.
#[test]
fn energy_is_close_to_hover_power_times_time() {
    let s = read_scenario(&dataset("plaza-3d.json")).unwrap();
    let mut small = s.clone();
    small.targets.truncate(2);
    let plan = with_routes(argus_3d::plan(&small, &Default::default()).unwrap(), 1);
    let o = SimOptions {
        depot: glam::DVec3::new(50.0, 50.0, 0.0),
        ..Default::default()
    };
    let r = simulate(&small, &plan, &o).unwrap();
    let airborne = r.duration_s;
    let mean_w = r.energy_j[0] / airborne;
    assert!(
        (mean_w - 61.125).abs() < 0.1 * 61.125,
        "{mean_w} W over {airborne} s"
    );
}

/// A drone that fails mid-mission: the others take over its viewpoints and every viewpoint is
/// still captured.
#[test]
fn survivors_take_over_a_failed_drones_viewpoints() {
    let s = read_scenario(&dataset("plaza-3d.json")).unwrap();
    let mut small = s.clone();
    small.targets.truncate(12);
    let plan = with_routes(argus_3d::plan(&small, &Default::default()).unwrap(), 3);
    let o = SimOptions {
        speed_mps: 4.0,
        depot: glam::DVec3::new(50.0, 50.0, 0.0),
        failures: vec![(0, 10.0)],
        ..Default::default()
    };
    let r = simulate(&small, &plan, &o).unwrap();
    assert!(r.completed);
    assert!(r.safe(), "{:?} {:?}", r.collisions, r.breaches);
    assert!(r
        .events
        .iter()
        .any(|e| e.kind == EventKind::Failure && e.drone == Some(0)));
    assert!(r.events.iter().any(|e| e.kind == EventKind::Reroute));
    let mut visited: Vec<usize> = r.captures.iter().map(|c| c.camera).collect();
    visited.sort_unstable();
    visited.dedup();
    assert_eq!(
        visited.len(),
        plan.cameras.len(),
        "every viewpoint captured"
    );
    assert!(r.captures.iter().all(|c| c.drone != 0 || c.t < 10.0));
    assert_eq!(r.captured().len(), small.targets.len());
}

#[test]
fn a_fleet_flown_faster_than_the_default_speed_limit_keeps_off_the_buildings() {
    // At 8 m/s, above the default vehicle's 5 m/s limit: under that limit the drones fell
    // ever farther behind their setpoints and cut the corners of their ways round the
    // buildings (here building6, building1 and building3). The controller's limit rises with
    // the cruise speed (`Vehicle::cruising`).
    let s = read_scenario(&dataset("plaza-3d.json")).unwrap();
    let plan = with_routes(argus_3d::plan(&s, &Default::default()).unwrap(), 3);
    let fleet = argus_core::model::Fleet::with_drones(3);
    let o = SimOptions {
        speed_mps: 8.0,
        ..SimOptions::for_fleet(&fleet, argus_sim::Environment::of(&fleet))
    };
    assert!(o.speed_mps > o.vehicle.max_speed_mps);
    let r = simulate(&s, &plan, &o).unwrap();
    assert!(r.safe(), "{:?} {:?}", r.collisions, r.breaches);
    assert!(r.completed, "all landed within {} s", r.duration_s);
    assert_eq!(r.captures.len(), plan.cameras.len());
    // Each leg's setpoint leaves at 8 m/s while the drone is still; it slows for a drone
    // that falls behind (`pace::paced`), which kept them within 5.2 m of it (8.0 m when
    // it went on at cruise speed).
    let (_, worst) = r.tracking_error_m();
    assert!(worst < 6.0, "{worst} m behind the setpoint");
}

/// A drone flying on a GNSS estimate takes its shots once it has come to its viewpoints as
/// nearly as its estimate lets one tell, without waiting for a lull in the estimate's wander:
/// on open ground (no building to keep clear of, so the ways barely depend on the error:
/// only the pads stand wider apart), the routes flown on a σ 1 m
/// estimate take at most 1.5 s a viewpoint longer than on a perfect one (5.4 s when a
/// drone was held to 5 cm and 0.1 m/s whatever its estimate).
#[test]
fn on_a_gnss_estimate_drones_do_not_wait_at_their_viewpoints_for_a_lull() {
    let s = read_scenario(&dataset("plaza-3d.json")).unwrap();
    let mut open = s.clone();
    open.targets.truncate(12);
    open.obstacles.clear();
    let plan = with_routes(argus_3d::plan(&open, &Default::default()).unwrap(), 2);
    let fly = |environment| {
        let o = SimOptions {
            speed_mps: 4.0,
            depot: glam::DVec3::ZERO,
            environment,
            ..Default::default()
        };
        let r = simulate(&open, &plan, &o).unwrap();
        assert!(
            r.completed && r.safe(),
            "{:?} {:?}",
            r.collisions,
            r.breaches
        );
        assert_eq!(r.viewpoints_visited().len(), plan.cameras.len());
        r.duration_s
    };
    let calm = fly(argus_sim::Environment::CALM);
    let noisy = fly(argus_sim::Environment {
        seed: 3,
        ..argus_sim::Environment::gnss(1.0)
    });
    let per_viewpoint = (noisy - calm) / plan.cameras.len() as f64;
    eprintln!(
        "{} viewpoints: {calm:.1} s on a perfect estimate, {noisy:.1} s at σ 1 m ({per_viewpoint:.2} s more a viewpoint)",
        plan.cameras.len()
    );
    assert!(per_viewpoint < 1.5, "{per_viewpoint} s a viewpoint");
}
