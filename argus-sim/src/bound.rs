//! An upper bound to set a watching fleet against: a *teleporting* fleet that at every sample
//! time stands at the best `k` configurations for where the targets are then — a planner's
//! configurations (`argus simulate` takes [`crate::surveil::static_planner`]'s, sampled as
//! finely as a static plan, not as coarsely as the replans), each one's cover recomputed by
//! the exact predicate for the real camera, `k` of them chosen greedily ([`choose`]). No real
//! fleet does better than the greedy choice of the same configurations without flying; greedy
//! set cover is within `1 − 1/e` of the best `k` of them.

use crate::checker::Checker;
use crate::path::CLEARANCE_M;
use crate::report::CoverageSample;
use crate::surveil::{choose, offers, Planner};
use crate::watch::Offer;
use argus_core::{PlanError, Scenario};
use glam::DVec3;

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
            let all = offers_at(scenario, &mut now, t, altitude, planner)?;
            Ok(best(&all, t, now.targets.len(), drones))
        })
        .collect()
}

/// Where a fleet starts and how fast it flies: by time `t` (s) no drone is farther than
/// `speed_mps · t` from `depot`, in a straight line (a bound on any way round obstacles, and
/// on the climb).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Where the drones take off, m.
    pub depot: DVec3,
    /// The fleet's speed, m/s.
    pub speed_mps: f64,
}

impl Reach {
    /// Whether a drone could be at `p` by `t`.
    ///
    /// ```
    /// let r = argus_sim::bound::Reach { depot: glam::DVec3::ZERO, speed_mps: 4.0 };
    /// assert!(r.reaches(glam::DVec3::new(30.0, 40.0, 0.0), 12.5));
    /// assert!(!r.reaches(glam::DVec3::new(30.0, 40.0, 0.0), 12.0));
    /// ```
    pub fn reaches(&self, p: DVec3, t: f64) -> bool {
        p.distance(self.depot) <= self.speed_mps * t
    }
}

/// [`teleport`], and the same fleet teleporting only within `reach`: at each time, the best
/// `drones` configurations that a drone flying from the depot since 0 s could be at by then.
/// That counts the fly-out, which no watching fleet avoids: set against it, the rest is what
/// the fleet's own moves and choices lose. One planner run a time serves both.
///
/// ```
/// use argus_sim::bound::{bounds, Reach};
/// use argus_sim::surveil::default_planner;
/// // The target walks in front of the depot: at 0 s no drone has left it, and by 6 s one
/// // flying 2 m/s could be anywhere within 12 m.
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 75, "r_max": 3},
///     "targets": [{"id": "t1", "a": [4, 4], "b": [4.4, 4]}],
///     "tracks": [{"target": "t1", "waypoints": [{"t": 6, "at": [5.2, 4]}]}]}"#,
///     "walk.json", "walk")?;
/// let reach = Reach { depot: glam::DVec3::new(4.2, 0.0, 0.0), speed_mps: 2.0 };
/// let b = bounds(&s, 1, 1.0, &[0.0, 6.0], &default_planner, reach)?;
/// assert_eq!((b.teleport[0].covered.len(), b.teleport[1].covered.len()), (1, 1));
/// assert_eq!((b.within_reach[0].covered.len(), b.within_reach[1].covered.len()), (0, 1));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn bounds(
    scenario: &Scenario,
    drones: usize,
    altitude: f64,
    times: &[f64],
    planner: &Planner,
    reach: Reach,
) -> Result<Bounds, PlanError> {
    let mut now = scenario.with_tolerance(argus_core::model::PoseTolerance::default());
    let mut b = Bounds::default();
    for &t in times {
        let all = offers_at(scenario, &mut now, t, altitude, planner)?;
        b.teleport.push(best(&all, t, now.targets.len(), drones));
        let near: Vec<Offer> = all
            .into_iter()
            .filter(|o| reach.reaches(o.position, t))
            .collect();
        b.within_reach
            .push(best(&near, t, now.targets.len(), drones));
    }
    Ok(b)
}

/// What [`bounds`] finds: the two teleporting fleets' coverage at each sample time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Bounds {
    /// Teleporting anywhere.
    pub teleport: Vec<CoverageSample>,
    /// Teleporting within reach of the depot.
    pub within_reach: Vec<CoverageSample>,
}

/// The offers of `planner` for the targets' poses at `t` (placed into `now`), each one's cover
/// by the exact predicate.
fn offers_at(
    scenario: &Scenario,
    now: &mut Scenario,
    t: f64,
    altitude: f64,
    planner: &Planner,
) -> Result<Vec<Offer>, PlanError> {
    scenario.place_targets(t, &mut now.targets);
    let sets = planner(now)?;
    let checker = Checker::new(now);
    let mut all = offers(&sets, now, altitude, CLEARANCE_M);
    for o in &mut all {
        o.covers = checker.covered(o.position, o.yaw, o.tilt);
    }
    Ok(all)
}

/// What the best `drones` of `all` cover ([`choose`]).
fn best(all: &[Offer], t: f64, targets: usize, drones: usize) -> CoverageSample {
    let mut covered: Vec<usize> = choose(all, targets, drones)
        .into_iter()
        .flat_map(|c| all[c].covers.clone())
        .collect();
    covered.sort_unstable();
    covered.dedup();
    CoverageSample { t, covered }
}
