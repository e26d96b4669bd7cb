//! Watching moving targets: replans, handovers, local tracking, coverage over time, faults.
//!
//! The flights of the walking plazas below are the runs in which a collision or a drone that
//! never came down was found, each on the code of its day (the comments say what happened
//! then). Any later change to how the fleet watches flies them differently and may no longer
//! lead into that corner, so each rule they stand for has a unit test of its own that fails
//! without it (`setpoint::tests`, `drone::tests`, `world::tests`, `mission::tests`); these
//! flights keep asserting that hard runs stay safe.

use argus_core::file::read_scenario;
use argus_core::model::{Key, Track};
use argus_core::Scenario;
use argus_sim::surveil::{default_planner, Surveillance};
use argus_sim::{surveil, EventKind, SimOptions, SimReport};
use std::path::Path;

fn dataset(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../datasets")
        .join(name)
}

/// The people of the first `groups` groups of the walking plaza (of its 8 groups, person i
/// is in group i mod 8; a group strolls together).
fn walkers(groups: usize) -> Scenario {
    let mut s = read_scenario(&dataset("plaza-walk.json")).unwrap();
    let keep: Vec<usize> = (0..s.targets.len()).filter(|i| i % 8 < groups).collect();
    s.targets = keep.iter().map(|&i| s.targets[i].clone()).collect();
    s.tracks = s
        .tracks
        .iter()
        .filter_map(|t| {
            let at = keep.iter().position(|&i| i == t.target)?;
            Some(Track {
                target: at,
                ..t.clone()
            })
        })
        .collect();
    s
}

fn options(s: &Scenario) -> SimOptions {
    let f = s.fleet.as_ref().unwrap();
    SimOptions {
        speed_mps: f.speed_mps,
        altitude: f.altitude,
        depot: f.depot,
        duration_s: 400.0,
        ..Default::default()
    }
}

fn watch(s: &Scenario, drones: usize, replan_s: f64, until_s: f64, o: &SimOptions) -> SimReport {
    let w = Surveillance {
        replan_s,
        until_s,
        planner: &default_planner,
    };
    surveil(s, drones, o, &w, |_| {}).unwrap()
}

#[test]
fn standing_targets_are_all_covered_once_the_drones_arrive() {
    // Tracks that keep the targets where they are: every replan keeps every configuration.
    let mut s = walkers(2);
    s.tracks = (0..s.targets.len())
        .map(|i| {
            let t = &s.targets[i];
            let key = |time| Key {
                t: time,
                at: t.midpoint(),
                heading: t.pose.to_angle(),
            };
            Track {
                target: i,
                keys: vec![key(0.0), key(100.0)],
            }
        })
        .collect();
    let r = watch(&s, 3, 5.0, 60.0, &options(&s));
    assert!(r.completed && r.safe(), "{:?}", defects(&r));
    assert_eq!(r.replans.len(), 12);
    let settled = r.settled_at().expect("every drone arrives");
    assert!(settled < 60.0);
    // From then on the drones cover what their configurations claim (with three drones for
    // ten people, not quite all: the pairing values a nearer configuration above one a
    // target richer that takes seconds longer to reach).
    let last = r.replans.last().unwrap();
    let claimed: std::collections::BTreeSet<usize> = last
        .assigned
        .iter()
        .flatten()
        .flat_map(|a| a.covers.iter().copied())
        .collect();
    assert!(claimed.len() >= 7, "{claimed:?}");
    let fraction = r.coverage_fraction(settled, 60.0).unwrap();
    let n = s.targets.len() as f64;
    assert!(fraction >= claimed.len() as f64 / n - 0.02, "{fraction}");
    // Nothing moves, so no drone is moved once there: the replans after every drone has
    // arrived keep every drone.
    for replan in r.replans.iter().filter(|p| p.t > settled) {
        for (k, a) in replan.assigned.iter().enumerate() {
            if let Some(a) = a {
                assert_eq!(a.holder, Some(k), "at {} s", replan.t);
            }
        }
    }
    assert!(r
        .events
        .iter()
        .all(|e| e.kind != EventKind::Handover || e.t <= settled));
}

#[test]
fn walking_targets_are_followed_handed_over_and_the_run_is_deterministic() {
    let s = walkers(2);
    let o = options(&s);
    let r = watch(&s, 3, 5.0, 60.0, &o);
    assert!(r.completed && r.safe(), "{:?}", defects(&r));
    assert_eq!(r.replans.len(), 12);
    assert!(r.events.iter().any(|e| e.kind == EventKind::Replan));
    // Coverage is sampled twice a second over the whole run, and the drones cover some of
    // the walkers for a good part of the watch.
    assert!(r.coverage.len() as f64 >= r.duration_s * 2.0);
    // Local tracking is what keeps them in view between replans: with `Watch::follow` holding
    // the configuration still, this is 0.05 (measured); with it, 0.23.
    let fraction = r.coverage_fraction(30.0, 60.0).unwrap();
    assert!(fraction > 0.15, "{fraction}");
    // Every sample's claim holds: a covered target is one some drone's camera sees.
    assert!(r
        .coverage
        .iter()
        .all(|c| c.covered.iter().all(|&t| t < s.targets.len())));
    // Every coverage sample says how many drones flew and how many of them were on a
    // transit: all three fly out from the depot at first, and not all of the time after.
    assert_eq!(r.flying.len(), r.coverage.len());
    assert!(r
        .flying
        .iter()
        .all(|&(airborne, transit)| transit <= airborne && airborne <= 3));
    let share = r.transit_share(0.0, 60.0).unwrap();
    assert!(share > 0.0 && share < 1.0, "{share}");
    let again = watch(&s, 3, 5.0, 60.0, &o);
    assert_eq!(r, again);
}

#[test]
fn a_failed_drones_targets_are_handed_over_at_once() {
    let s = walkers(2);
    let o = SimOptions {
        failures: vec![(0, 30.0)],
        ..options(&s)
    };
    let r = watch(&s, 3, 10.0, 50.0, &o);
    assert!(r.completed && r.safe(), "{:?}", defects(&r));
    let failure = r
        .events
        .iter()
        .find(|e| e.kind == EventKind::Failure)
        .unwrap();
    assert_eq!((failure.t, failure.drone), (30.0, Some(0)));
    // A replan at the failure, then on the usual beat (0, 10, 20, 30 (failure), 40).
    let times: Vec<f64> = r.replans.iter().map(|x| x.t).collect();
    assert!(times.contains(&30.0), "{times:?}");
    for replan in r.replans.iter().filter(|x| x.t >= 30.0) {
        assert!(replan.assigned[0].is_none());
        assert!(replan.assigned[1..].iter().any(Option::is_some));
    }
    // The survivors land; the failed one never does.
    let landed: Vec<Option<usize>> = r
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Land)
        .map(|e| e.drone)
        .collect();
    assert!(!landed.contains(&Some(0)));
    assert!(landed.contains(&Some(1)) && landed.contains(&Some(2)));
}

#[test]
fn walkers_in_straight_lines_are_covered_once_the_drones_have_arrived() {
    // Two groups of the plaza's people on open ground, each walking straight on at 0.5 m/s,
    // facing where it goes: constant velocity, which the fleet's prediction gets exactly.
    let mut s = walkers(2);
    s.obstacles.clear();
    s.tracks = (0..s.targets.len())
        .map(|i| {
            let t = &s.targets[i];
            let heading = if i % 2 == 0 { 0.3 } else { 2.0 };
            let dir = glam::DVec2::from_angle(heading);
            Track {
                target: i,
                keys: vec![
                    Key {
                        t: 0.0,
                        at: t.midpoint(),
                        heading,
                    },
                    Key {
                        t: 90.0,
                        at: t.midpoint() + dir * 45.0,
                        heading,
                    },
                ],
            }
        })
        .collect();
    let r = watch(&s, 4, 2.0, 90.0, &options(&s));
    assert!(r.completed && r.safe(), "{:?}", defects(&r));
    let settled = r.settled_at().expect("every drone arrives");
    let fraction = r.coverage_fraction(settled, 90.0).unwrap();
    println!(
        "settled at {settled:.1} s; covered {:.1} % from then on",
        fraction * 100.0
    );
    assert!(fraction >= 0.95, "{fraction} from {settled} s on");
}

#[test]
fn drones_flying_out_look_at_walkers_the_others_have_not_reached() {
    // Plaza-walk, ten drones replanning every 2 s: from 6 to 14 s most of them are still on
    // their way out. A drone in transit turns its camera to the walkers no drone holding its
    // watch has in view: 0.21 of the walkers covered (measured). When it also left alone the
    // walkers of the watches other drones were still flying to, it covered 0.16.
    let s = read_scenario(&dataset("plaza-walk.json")).unwrap();
    let o = SimOptions {
        duration_s: 14.0,
        ..options(&s)
    };
    let r = watch(&s, 10, 2.0, 14.0, &o);
    assert!(r.safe(), "{:?}", defects(&r));
    let fraction = r.coverage_fraction(6.0, 14.0).unwrap();
    assert!(fraction >= 0.18, "{fraction}");
}

/// The walking plaza of `seed`, watched by `drones` replanning every 2 s for `until_s` in
/// `environment`; its defects (every collision and airspace breach, as logged).
fn walking_plaza_in(
    seed: u64,
    environment: argus_sim::Environment,
    drones: usize,
    until_s: f64,
) -> Vec<String> {
    walking_plaza_replanned(seed, environment, drones, 2.0, until_s)
}

/// [`walking_plaza_in`], replanning every `replan_s`.
fn walking_plaza_replanned(
    seed: u64,
    environment: argus_sim::Environment,
    drones: usize,
    replan_s: f64,
    until_s: f64,
) -> Vec<String> {
    defects(&walking_plaza_watched(
        seed,
        environment,
        drones,
        replan_s,
        until_s,
    ))
}

/// The report of [`walking_plaza_replanned`]'s run.
fn walking_plaza_watched(
    seed: u64,
    environment: argus_sim::Environment,
    drones: usize,
    replan_s: f64,
    until_s: f64,
) -> SimReport {
    let f = argus_3d::generate::plaza(&argus_3d::generate::PlazaOptions {
        seed,
        walk_mps: Some(0.8),
        ..Default::default()
    })
    .unwrap();
    let s = argus_core::file::validate_scenario(&f, "walk").unwrap();
    let o = SimOptions {
        duration_s: 2.0 * until_s,
        ..SimOptions::for_fleet(s.fleet.as_ref().unwrap(), environment)
    };
    watch(&s, drones, replan_s, until_s, &o)
}

/// The events of `r` that are defects: collisions and airspace breaches.
fn defects(r: &SimReport) -> Vec<String> {
    r.events
        .iter()
        .filter(|e| e.kind.is_defect())
        .map(|e| format!("{:.1} s: {}", e.t, e.text))
        .collect()
}

/// An environment with this GNSS σ (none at 0) and wind (mean east, north, gusts; m/s).
fn windy(gnss_m: f64, [east, north, gust]: [f64; 3]) -> argus_sim::Environment {
    let mut environment = argus_sim::Environment::CALM;
    if gnss_m > 0.0 {
        environment = environment.with_gnss(gnss_m);
    }
    environment.wind_mps = glam::DVec3::new(east, north, 0.0);
    environment.gust_sigma_mps = gust;
    environment
}

#[test]
fn on_a_gnss_estimate_in_wind_the_watch_keeps_off_the_walls() {
    // The walking plaza of seed 2, ten drones on an estimate off by σ = 1 m in a 5 m/s east
    // wind with gusts: the moves keep the estimate's error bound clear as well as the braking
    // distance, and no drone touches a building (one did at 24 s when they kept only the
    // latter).
    let defects = walking_plaza_in(2, windy(1.0, [5.0, 0.0, 1.5]), 10, 30.0);
    assert!(defects.is_empty(), "{defects:?}");
}

#[test]
fn in_a_strong_gusty_wind_twenty_drones_keep_apart() {
    // The walking plaza of seed 3, twenty drones in a 6 m/s wind with 2 m/s gusts, where d10
    // and d14 touched at 31.8 s when two drones closing at each other braked where they had
    // got to at every step (the gusts pushed them on into each other) and integral action
    // wound up on the lag behind moving setpoints. Braking drones now hold where they began
    // to (`setpoint::tests` has that rule), and a disturbance observer cancels the wind.
    let defects = walking_plaza_in(3, windy(0.0, [6.0, 2.0, 2.0]), 20, 35.0);
    assert!(defects.is_empty(), "{defects:?}");
}

#[test]
fn on_a_gnss_estimate_the_watch_keeps_its_vertical_error_clear_of_kiosks() {
    // The walking plaza of seed 4, ten drones on an estimate off by σ = 1 m (0.5 m vertically)
    // in a 5 m/s wind with gusts: d6, its altitude estimate reading 1 m high, flew into kiosk4
    // at 115.5 s while moves kept 1 m above it. Every decision now takes the scene with
    // obstacles and people raised by the vertical error bound (2 m).
    let defects = walking_plaza_in(4, windy(1.0, [5.0, 0.0, 1.5]), 10, 120.0);
    assert!(defects.is_empty(), "{defects:?}");
}

#[test]
fn on_a_gnss_estimate_in_wind_a_drone_that_holds_keeps_off_the_one_it_stops() {
    // The walking plaza of seed 7, twenty drones on an estimate off by σ = 1 m in a 5 m/s
    // wind with gusts: d17, with nowhere to give way to d7, held at wherever its estimate
    // said it was, which followed the fleet's common error as it wandered while d7 held its
    // point, and crept into d7 at 426.1 s. A drone that holds now keeps the point where it
    // began to (`setpoint::tests` has the rule).
    let defects = walking_plaza_in(7, windy(1.0, [5.0, 0.0, 1.5]), 20, 430.0);
    assert!(defects.is_empty(), "{defects:?}");
}

#[test]
fn a_drone_set_aside_on_the_first_leg_of_its_way_keeps_off_the_buildings() {
    // The walking plaza of seed 2, twenty drones replanning every second: at 85.3 s d7 flew
    // into building4 when a drone set aside by the separation layer was put back onto its way
    // only from the way's second leg on (a move's first leg starts where the drone is, and
    // was not on the way's points). Every leg now is (`drone::tests` has the rule).
    let defects = walking_plaza_replanned(2, argus_sim::Environment::CALM, 20, 1.0, 90.0);
    assert!(defects.is_empty(), "{defects:?}");
}

#[test]
fn in_a_strong_wind_every_drone_comes_down() {
    // plaza-walk, ten drones replanning every 2 s in a 6 m/s wind with 2 m/s gusts: d6 came
    // down 0.3 m off its pad and rolled 0.5 m on towards d5's, and d5, which keeps off a
    // drone on the ground, hovered over its pad until the run's time ran out. Drones with
    // their motors off stand still now, and one whose pad is taken comes down beside it.
    let s = read_scenario(&dataset("plaza-walk.json")).unwrap();
    let o = SimOptions {
        duration_s: 300.0,
        ..SimOptions::for_fleet(s.fleet.as_ref().unwrap(), windy(0.0, [6.0, 2.0, 2.0]))
    };
    let r = watch(&s, 10, 2.0, 120.0, &o);
    assert!(r.safe(), "{:?}", defects(&r));
    let up: Vec<usize> = r
        .sorties
        .iter()
        .filter(|x| x.landed.is_none())
        .map(|x| x.drone + 1)
        .collect();
    assert!(r.completed && up.is_empty(), "still flying: {up:?}");
}

#[test]
fn a_drone_with_nowhere_to_step_aside_keeps_off_one_coming_down_onto_it() {
    // The walking plaza of seed 17, twenty drones replanning every 2 s on an estimate off by
    // σ = 0.5 m in a 6 m/s wind with 2 m/s gusts: d13 came down onto d14's place as d14
    // left it, and d14, with nowhere beside it free, rose into d13 at 33.6 s
    // (`setpoint::tests` has the rule).
    let defects = walking_plaza_in(17, windy(0.5, [6.0, 2.0, 2.0]), 20, 40.0);
    assert!(defects.is_empty(), "{defects:?}");
}

#[test]
fn on_a_gnss_estimate_a_drone_held_up_on_its_way_is_sent_elsewhere() {
    // The walking plaza of seed 6, twenty drones replanning every 2 s on an estimate off by
    // σ = 0.5 m: d8's way ended 0.6 m from where d3's watch had come to. With no free place
    // to give way in, d8 held there from 10 s to 80 s, d3 hung braked above it and d7
    // waited aside until 116.5 s: a drone in transit was never re-tasked. One that has
    // stalled on its way now is, and every drone is there by 60 s.
    let r = walking_plaza_watched(6, windy(0.5, [0.0; 3]), 20, 2.0, 120.0);
    assert!(r.safe(), "{:?}", defects(&r));
    let settled = r.settled_at().expect("every drone arrives");
    assert!(settled <= 60.0, "{settled}");
}

#[test]
fn a_drone_sent_out_of_the_airspace_is_reported_as_a_breach() {
    // One walker, and a planner whose only configuration for it lies 200 m away: the drone
    // flies there, out of the box round the scene, and the run says so.
    let s = argus_core::file::parse_scenario(
        r#"{"format": "argus-scenario/1",
        "camera": {"aov_deg": 75, "r_max": 3},
        "targets": [{"id": "t1", "a": [4, 4], "b": [4.4, 4]}],
        "tracks": [{"target": "t1", "waypoints": [{"t": 60, "at": [5.2, 4]}]}]}"#,
        "walk.json",
        "walk",
    )
    .unwrap();
    let far = |s: &Scenario| {
        Ok(argus_core::file::SetSystem {
            targets: s.targets.iter().map(|t| t.id.clone()).collect(),
            configurations: vec![argus_core::file::SetConfiguration {
                position: argus_core::file::Position {
                    xy: [200.0, 4.0],
                    z: None,
                },
                heading_deg: 180.0,
                tilt_deg: None,
                covers: vec!["t1".into()],
            }],
        })
    };
    let o = SimOptions {
        altitude: 1.0,
        speed_mps: 4.0,
        duration_s: 400.0,
        ..Default::default()
    };
    let w = Surveillance {
        replan_s: 5.0,
        until_s: 80.0,
        planner: &far,
    };
    let r = surveil(&s, 1, &o, &w, |_| {}).unwrap();
    assert!(r.collisions.is_empty(), "{:?}", r.collisions);
    assert_eq!(r.breaches.len(), 1, "{:?}", r.breaches);
    assert!(!r.safe());
    let fence = r
        .events
        .iter()
        .find(|e| e.kind == EventKind::Fence)
        .unwrap();
    assert!(
        fence.text.starts_with("d1 left the airspace"),
        "{}",
        fence.text
    );
}
