//! An upper bound to set a watching fleet against: a *teleporting* fleet that at every sample
//! time stands at the best `k` configurations for where the targets are then — the replan
//! planner's configurations, each one's cover recomputed by the exact predicate for the real
//! camera, `k` of them chosen greedily ([`choose`]). No real fleet does better than the
//! greedy choice of the same configurations without flying; greedy set cover is within
//! `1 − 1/e` of the best `k` of them.

use crate::checker::Checker;
use crate::path::CLEARANCE_M;
use crate::report::CoverageSample;
use crate::surveil::{choose, offers, Planner};
use argus_core::{PlanError, Scenario};

/// What the teleporting fleet of `drones` covers at each of `times` (s), the configurations
/// those of `planner` on the targets' poses then, 2D ones at `altitude`.
///
/// ```
/// use argus_sim::surveil::default_planner;
/// // One target walking 1.2 m east in 6 s: one camera covers it all the time.
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 75, "r_max": 3},
///     "targets": [{"id": "t1", "a": [4, 4], "b": [4.4, 4]}],
///     "tracks": [{"target": "t1", "waypoints": [{"t": 6, "at": [5.2, 4]}]}]}"#,
///     "walk.json", "walk")?;
/// let bound = argus_sim::bound::teleport(&s, 1, 1.0, &[0.0, 3.0, 6.0], &default_planner)?;
/// assert!(bound.iter().all(|b| b.covered == vec![0]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn teleport(
    scenario: &Scenario,
    drones: usize,
    altitude: f64,
    times: &[f64],
    planner: &Planner,
) -> Result<Vec<CoverageSample>, PlanError> {
    let mut now = scenario.with_tolerance(argus_core::model::PoseTolerance::default());
    times
        .iter()
        .map(|&t| {
            scenario.place_targets(t, &mut now.targets);
            let sets = planner(&now)?;
            let checker = Checker::new(&now);
            let mut all = offers(&sets, &now, altitude, CLEARANCE_M);
            for o in &mut all {
                o.covers = checker.covered(o.position, o.yaw, o.tilt);
            }
            let mut covered: Vec<usize> = choose(&all, now.targets.len(), drones)
                .into_iter()
                .flat_map(|c| all[c].covers.clone())
                .collect();
            covered.sort_unstable();
            covered.dedup();
            Ok(CoverageSample { t, covered })
        })
        .collect()
}
