//! Battery-sized sorties, routed and flown: on datasets/field-sorties.json (one drone whose
//! work needs three batteries) every camera is visited once, every sortie's estimate is within
//! the battery less its reserve, and the simulated flight spends within 15 % of each sortie's
//! estimate (and never more than a whole battery). The routes' times and energies are checked
//! against simulated flights at several speeds: they are what the batteries are sized by.

use argus_core::file::{read_scenario, Plan};
use argus_core::Scenario;
use argus_sim::{simulate, Environment, EventKind, SimOptions};
use std::path::Path;

fn dataset(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../datasets/{name}.json"));
    read_scenario(&path).unwrap()
}

fn routed(s: &Scenario) -> (Plan, argus_sim::Routing) {
    let mut plan = argus_core::plan(s, &Default::default()).unwrap();
    let routing = argus_sim::route(s, &plan, s.fleet.as_ref().unwrap(), 1).unwrap();
    plan.routes = routing.routes.clone();
    (plan, routing)
}

fn options(s: &Scenario) -> SimOptions {
    let fleet = s.fleet.as_ref().unwrap();
    SimOptions::for_fleet(fleet, Environment::of(fleet))
}

#[test]
fn three_batteries_every_camera_once_every_sortie_within_its_battery() {
    let s = dataset("field-sorties");
    let fleet = s.fleet.as_ref().unwrap();
    let usable = fleet.usable_battery_j().unwrap();
    let (plan, routing) = routed(&s);
    // Two batteries cannot hold the work: three sorties.
    assert!(routing.energy_j() > 2.0 * usable, "{routing}");
    assert_eq!(routing.sorties(), 3, "{routing}");
    let mut visited: Vec<&str> = plan
        .routes
        .iter()
        .flat_map(|r| r.cameras.iter().map(String::as_str))
        .collect();
    visited.sort_unstable();
    let mut cameras: Vec<&str> = plan.cameras.iter().map(|c| c.id.as_str()).collect();
    cameras.sort_unstable();
    assert_eq!(visited, cameras, "every camera once");
    for r in &plan.routes {
        assert!(
            r.energy_j <= usable,
            "{} s{}: {} J",
            r.drone,
            r.sortie,
            r.energy_j
        );
    }
    // Sortie k + 1 takes off a swap after sortie k lands.
    for w in plan.routes.windows(2) {
        assert_eq!(w[1].sortie, w[0].sortie + 1);
        assert!((w[1].start_s - (w[0].end_s() + fleet.swap_s)).abs() < 1e-9);
    }
    let unlimited = routing
        .unlimited_makespan_s
        .expect("more sorties than drones");
    assert!(unlimited < routing.makespan_s(), "{routing}");

    let report = simulate(&s, &plan, &options(&s)).unwrap();
    assert!(report.completed && report.safe());
    assert_eq!(report.viewpoints_visited().len(), plan.cameras.len());
    assert_eq!(report.captured().len(), s.targets.len());
    let flown: Vec<_> = report.sorties_of(0).collect();
    assert_eq!(flown.len(), 3);
    for (route, flight) in plan.routes.iter().zip(&flown) {
        let simulated = flight.energy_j().expect("landed");
        let off = simulated / route.energy_j - 1.0;
        assert!(
            off.abs() < 0.15,
            "sortie {}: {simulated:.0} J simulated, {:.0} J estimated",
            route.sortie,
            route.energy_j
        );
        assert!(simulated < fleet.battery_j.unwrap());
        // It takes off when the plan says, within a few seconds a sortie.
        assert!(
            (flight.takeoff_s - route.start_s).abs() < 5.0 * route.sortie as f64,
            "sortie {} takes off at {:.1} s, planned {:.1} s",
            route.sortie,
            flight.takeoff_s,
            route.start_s
        );
    }
    // The motors are off during the swaps: next to nothing is spent between landing and
    // take-off.
    for w in flown.windows(2) {
        let (landed_s, landed_j) = w[0].landed.unwrap();
        assert!(w[1].takeoff_s - landed_s >= fleet.swap_s - 1e-9);
        let spent = w[1].takeoff_energy_j - landed_j;
        // What the spinning-down rotors draw: the motors' time constant at hover power.
        assert!(spent < 10.0, "{spent} J spent on the ground");
    }
}

/// When the one drone of `report` landed, s, and how far its flight's time and energy are off
/// `route`'s estimates, as fractions of them.
fn off_estimate(report: &argus_sim::SimReport, route: &argus_core::file::Route) -> (f64, f64, f64) {
    let landed = report
        .events
        .iter()
        .find(|e| e.kind == EventKind::Land)
        .unwrap()
        .t;
    (
        landed,
        landed / route.time_s - 1.0,
        report.energy_j[0] / route.energy_j - 1.0,
    )
}

#[test]
fn route_times_and_energies_are_what_the_flights_spend() {
    for speed in [1.0, 2.0, 3.0, 4.0] {
        let mut s = dataset("field-sitl");
        let fleet = s.fleet.as_mut().unwrap();
        fleet.drones = 1;
        fleet.speed_mps = speed;
        let (plan, _) = routed(&s);
        let report = simulate(&s, &plan, &options(&s)).unwrap();
        assert!(report.completed);
        let route = &plan.routes[0];
        let (landed, time, energy) = off_estimate(&report, route);
        assert!(
            time.abs() < 0.05 && energy.abs() < 0.08,
            "{speed} m/s: {landed:.1} s and {:.0} J simulated, {:.1} s and {:.0} J estimated",
            report.energy_j[0],
            route.time_s,
            route.energy_j
        );
    }
}

/// On a GNSS estimate the drones climb over the buildings wider clear of them
/// ([`Environment::clearance_m`]), and the routes are priced so ([`argus_sim::route_in`]): on
/// plaza-3d at σ 1 m, one drone's flight lands within 10 % of its route's time and spends
/// within 8 % of its energy (6.7 % and 4.4 %); priced at the calm clearance, the route's time
/// is 21 % short of the flight.
#[test]
fn on_a_gnss_estimate_the_routes_are_priced_as_flown_there() {
    let mut s = dataset("plaza-3d");
    s.targets.truncate(12);
    let fleet = argus_core::model::Fleet {
        speed_mps: 4.0,
        dwell_s: 1.0,
        altitude: 2.0,
        ..argus_core::model::Fleet::with_drones(1)
    };
    let environment = Environment {
        seed: 2,
        ..Environment::gnss(1.0)
    };
    let mut plan = argus_3d::plan(&s, &Default::default()).unwrap();
    let routing = argus_sim::route_in(&s, &plan, &fleet, &environment, 1).unwrap();
    plan.routes = routing.routes.clone();
    let report = simulate(&s, &plan, &SimOptions::for_fleet(&fleet, environment)).unwrap();
    assert!(report.completed && report.safe());
    let route = &plan.routes[0];
    let (landed, time, energy) = off_estimate(&report, route);
    let calm = argus_sim::route(&s, &plan, &fleet, 1).unwrap();
    let summary = format!(
        "{landed:.1} s and {:.0} J simulated, {:.1} s and {:.0} J estimated ({:.1} s at the calm clearance)",
        report.energy_j[0],
        route.time_s,
        route.energy_j,
        calm.makespan_s()
    );
    eprintln!("{summary}");
    assert!(time.abs() < 0.10 && energy.abs() < 0.08, "{summary}");
    assert!(calm.makespan_s() < 0.85 * landed, "{summary}");
}
