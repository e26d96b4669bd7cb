//! The summaries `argus simulate` prints on stderr at the end of a run.

use argus_core::file::Plan;
use argus_core::Scenario;
use argus_sim::{EventKind, SimReport};

/// The end of a watch: coverage over time, replans and handovers, and what every run reports.
pub(crate) fn watch_summary(r: &SimReport, until_s: f64, wall_s: f64) -> String {
    let percent = |f: Option<f64>| f.map_or("—".to_string(), |f| format!("{:.1} %", f * 100.0));
    let mut text = run_summary(r, wall_s);
    let settled = r.settled_at();
    let lowest = r
        .coverage
        .iter()
        .filter(|c| settled.is_some_and(|s| c.t >= s) && c.t <= until_s)
        .map(|c| c.covered.len())
        .min();
    text.push_str(&format!(
        "coverage of the {} targets over the watch: {} on average; {} from {} on (every drone sent out had arrived){}\n",
        r.targets,
        percent(r.coverage_fraction(0.0, until_s)),
        percent(settled.and_then(|s| r.coverage_fraction(s, until_s))),
        settled.map_or("—".into(), |s| format!("{s:.1} s")),
        lowest.map_or(String::new(), |l| format!(", {l} at the lowest"))
    ));
    let handovers = r
        .events
        .iter()
        .filter(|e| e.kind == EventKind::Handover)
        .count();
    text.push_str(&format!(
        "replans: {}; handovers: {handovers}; drone-time in transit: {} of the airborne time over the watch\n",
        r.replans.len(),
        percent(r.transit_share(0.0, until_s))
    ));
    text
}

/// The teleport bounds of a watch ([`argus_sim::bound::bounds`]) and the fleet's coverage
/// against each, all averaged over the watch.
pub(crate) fn bound_summary(
    r: &SimReport,
    bounds: &argus_sim::bound::Bounds,
    fleet: &argus_core::model::Fleet,
    until_s: f64,
) -> String {
    let mean = |b: &[argus_sim::CoverageSample]| {
        b.iter().map(|b| b.fraction(r.targets)).sum::<f64>() / b.len().max(1) as f64
    };
    let covered = r.coverage_fraction(0.0, until_s).unwrap_or(0.0);
    let ratio = |m: f64| if m > 0.0 { covered / m } else { 0.0 };
    let (all, near) = (mean(&bounds.teleport), mean(&bounds.within_reach));
    format!(
        "teleport bound ({} drones at the best configurations for where the targets are, every {} s): {:.1} % on average; the fleet covers {:.2}× it\n\
         within reach of the depot (none farther than {} m/s has flown since 0 s): {:.1} % on average; the fleet covers {:.2}× it\n",
        fleet.drones,
        super::simulate::BOUND_EVERY_S,
        all * 100.0,
        ratio(all),
        fleet.speed_mps,
        near * 100.0,
        ratio(near),
    )
}

/// The end of a run that flew routes: viewpoints, targets, position error at capture, energy
/// against the Table 2 estimate, and what every run reports.
pub(crate) fn sim_summary(s: &Scenario, plan: &Plan, r: &SimReport, wall_s: f64) -> String {
    let mut text = run_summary(r, wall_s);
    let coverable = s.targets.len() - plan.uncoverable.len();
    text.push_str(&format!(
        "viewpoints visited: {} of {}; targets captured (checked from the actual poses): {} of {}\n",
        r.viewpoints_visited().len(),
        plan.cameras.len(),
        r.captured().len(),
        coverable,
    ));
    text.push_str(&format!(
        "position error at capture: {:.3} m RMS\n",
        r.position_rms_m()
    ));
    let drones = argus_core::file::by_drone(&plan.routes);
    for (k, e) in r.energy_j.iter().enumerate() {
        let routes = drones.get(k).map_or(&[][..], |d| d.as_slice());
        let table: f64 = routes.iter().map(|route| route.energy_j).sum();
        text.push_str(&format!(
            "  d{}: {:.0} J simulated, {:.0} J by the Table 2 estimate\n",
            k + 1,
            e,
            table
        ));
        if routes.len() > 1 {
            // Sortie by sortie: the flights from the pad in order, against the routes.
            for (route, flown) in routes.iter().zip(r.sorties_of(k)) {
                let simulated = flown
                    .energy_j()
                    .map_or("not landed".to_string(), |e| format!("{e:.0} J simulated"));
                text.push_str(&format!(
                    "    sortie {}: {simulated}, {:.0} J by the estimate (battery budget {})\n",
                    route.sortie,
                    route.energy_j,
                    s.fleet
                        .as_ref()
                        .and_then(|f| f.usable_battery_j())
                        .map_or("unlimited".to_string(), |b| format!("{b:.0} J"))
                ));
            }
        }
    }
    text
}

/// What every run reports: simulated time and speed, collisions, airspace breaches, tracking
/// error, failures.
fn run_summary(r: &SimReport, wall_s: f64) -> String {
    let mut text = format!(
        "simulated {:.1} s in {:.2} s ({:.0}× real time){}\n",
        r.duration_s,
        wall_s,
        r.duration_s / wall_s.max(1e-9),
        if r.completed {
            ""
        } else {
            ": time ran out before every drone landed"
        }
    );
    let (rms, max) = r.tracking_error_m();
    text.push_str(&format!(
        "collisions: {}; left the airspace: {}; tracking error in flight: {rms:.2} m RMS, {max:.2} m at most; energy: {:.0} J in all\n",
        r.collisions.len(),
        r.breaches.len(),
        r.energy_j.iter().sum::<f64>()
    ));
    for e in r.events.iter().filter(|e| {
        matches!(
            e.kind,
            EventKind::Failure | EventKind::Reroute | EventKind::Collision | EventKind::Fence
        )
    }) {
        let kind = match e.kind {
            EventKind::Collision => "COLLISION",
            EventKind::Fence => "FENCE",
            _ => e.kind.name(),
        };
        text.push_str(&format!("  {:.1} s {kind}: {}\n", e.t, e.text));
    }
    text
}
