//! The planner: candidates → angular sweep → greedy set cover → plan (paper §6).

use crate::bcpf::Bcpf;
use crate::candidates::{BcpfSampling, Candidate, CandidateGenerator, Comprehensive, GridSampling};
use crate::coverage::{Coverage, Failure};
use crate::file::{Plan, PlanTolerance, PlannedCamera, Stats, Uncoverable, PLAN_FORMAT};
use crate::model::{PoseTolerance, Scenario};
use crate::set_cover::{greedy, CandidateSet};
use crate::sweep::{Configuration, Found, HeadingRule, SweepScratch};

mod selector;
mod swept;
use glam::DVec2;
use rayon::prelude::*;
pub use selector::{windows, Selection, Selector, WINDOW_TARGETS};
use std::collections::BTreeMap;
use std::fmt;
use std::str::FromStr;
use std::time::Instant;
use swept::{distinct_cover_sets, Swept};

/// Which spatial discretiser proposes candidate locations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// BCPF sampling (paper §6.1.2), the default.
    #[default]
    Bcpf,
    /// The uniform grid baseline (paper §7.2), spacing [`PlanOptions::grid_eps`].
    Grid,
    /// The comprehensive discretisation (paper §6.1.1): greedy over it is the O(log n)
    /// approximation. O(N⁴) candidates: for small scenarios.
    Approx,
    /// The comprehensive candidates with the set cover solved to optimality (an integer
    /// program) instead of greedily; time-limited by [`PlanOptions::time_limit`].
    Exact,
    /// The point-model baseline ([`crate::point`], paper §7.1): targets as blips, no facing,
    /// width or occlusion. Its plans claim covers the real predicate rejects, on purpose.
    Point,
}

impl Method {
    /// The name used on the command line and in plan files.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Bcpf => "bcpf",
            Method::Grid => "grid",
            Method::Approx => "approx",
            Method::Exact => "exact",
            Method::Point => crate::point::METHOD,
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = crate::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "bcpf" => Ok(Method::Bcpf),
            "grid" => Ok(Method::Grid),
            "approx" => Ok(Method::Approx),
            "exact" => Ok(Method::Exact),
            "point" => Ok(Method::Point),
            other => Err(crate::names::UnknownName::new(
                "method",
                other,
                "one of: bcpf, grid, approx, exact, point",
            )),
        }
    }
}

/// How to plan.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOptions {
    /// Candidate generator.
    pub method: Method,
    /// Angular step of BCPF sampling, radians (default 0.1, as in the paper's simulations).
    pub eps_a: f64,
    /// Radial step of BCPF sampling, metres (default `r_max`: boundary only).
    pub eps_r: Option<f64>,
    /// Grid spacing of the grid baseline, metres (default 5, the paper's medium grid).
    pub grid_eps: f64,
    /// How each configuration's heading is chosen within its feasible arc (default f1).
    pub heading: HeadingRule,
    /// Record the planning time in `stats.seconds` (makes the output vary run to run).
    pub timings: bool,
    /// `exact`: stop the integer program after this many seconds (the plan then says
    /// `optimal: false`); `None` waits for the proof.
    pub time_limit: Option<f64>,
    /// How the cover is chosen from the configurations (default [`Selector::NearOptimal`]);
    /// [`Method::Exact`] always solves the integer program.
    pub selector: Selector,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            method: Method::Bcpf,
            eps_a: 0.1,
            eps_r: None,
            grid_eps: 5.0,
            heading: HeadingRule::F1,
            timings: false,
            time_limit: None,
            selector: Selector::default(),
        }
    }
}

/// Options that cannot be planned with.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// An option is out of its range.
    #[error("option {option}: {message}")]
    InvalidOption {
        /// The option's name.
        option: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The exact set cover's solver failed.
    #[error("{0}")]
    Solver(String),
    /// The scenario has heights ([`Scenario::is_3d`]): the 2D planner would drop them.
    #[error("scenario \"{0}\" has heights: plan it in 3D with argus_3d::plan (argus plan --method slice)")]
    ThreeD(String),
}

/// The BCPF sampling steps, as both planners check them: `eps_a` radians and `eps_r` metres,
/// positive. A failure names the option as the `argus` flag does (`eps-a`, `eps-r`).
///
/// ```
/// use argus_core::planner::check_sampling;
/// assert!(check_sampling(0.1, None).is_ok());
/// let err = check_sampling(0.0, None).unwrap_err();
/// assert_eq!(err.to_string(), "option eps-a: is 0, must be a positive number of radians");
/// ```
pub fn check_sampling(eps_a: f64, eps_r: Option<f64>) -> Result<(), PlanError> {
    if !(eps_a.is_finite() && eps_a > 0.0) {
        return Err(PlanError::InvalidOption {
            option: "eps-a",
            message: format!("is {eps_a}, must be a positive number of radians"),
        });
    }
    match eps_r {
        Some(r) if !(r.is_finite() && r > 0.0) => Err(PlanError::InvalidOption {
            option: "eps-r",
            message: format!("is {r}, must be a positive number of metres"),
        }),
        _ => Ok(()),
    }
}

/// The exact selector's time limit, as both planners check it: seconds, non-negative. A
/// failure names the option as the `argus` flag does (`time-limit`).
///
/// ```
/// use argus_core::planner::check_time_limit;
/// assert!(check_time_limit(Some(0.0)).is_ok() && check_time_limit(None).is_ok());
/// assert!(check_time_limit(Some(-1.0)).is_err());
/// ```
pub fn check_time_limit(time_limit: Option<f64>) -> Result<(), PlanError> {
    match time_limit {
        Some(t) if !(t.is_finite() && t >= 0.0) => Err(PlanError::InvalidOption {
            option: "time-limit",
            message: format!("is {t}, must be a non-negative number of seconds"),
        }),
        _ => Ok(()),
    }
}

/// Plan the fewest drones that fully cover every coverable target of `scenario`, a 2D scenario
/// (one with heights is refused with [`PlanError::ThreeD`]: `argus_3d::plan` plans it).
///
/// The result is deterministic: the same scenario and options give the same plan whatever the
/// number of rayon threads.
///
/// ```
/// use argus_core::{plan, Camera, PlanOptions, Scenario, Target};
/// use glam::DVec2;
/// let scenario = Scenario {
///     targets: vec![
///         Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(0.4, 0.0)),
///         Target::facing_left("t2", DVec2::new(0.6, 0.0), DVec2::new(1.0, 0.0)),
///     ],
///     ..Scenario::new("two", Camera::new_deg(75.0, 2.0))
/// };
/// let p = plan(&scenario, &PlanOptions::default()).unwrap();
/// assert_eq!(p.cameras.len(), 1);
/// assert_eq!(p.cameras[0].covers, ["t1", "t2"]);
///
/// let mut tall = scenario.clone();
/// tall.targets[0].height = Some(1.8);
/// let refused = plan(&tall, &PlanOptions::default()).unwrap_err();
/// assert!(refused.to_string().contains("argus_3d::plan"), "{refused}");
/// ```
pub fn plan(scenario: &Scenario, options: &PlanOptions) -> Result<Plan, PlanError> {
    // No trace is returned: its set system is not made.
    plan_with(scenario, options, false).map(|(plan, _)| plan)
}

/// What the planner did, for inspection: the candidates it swept and the greedy selection step
/// by step (the viewer draws them).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    /// Candidate locations, in generation order.
    pub candidates: Vec<Candidate>,
    /// Per candidate, the most targets one configuration there covers.
    pub candidate_cover: Vec<u32>,
    /// One entry per chosen camera, in the order chosen.
    pub steps: Vec<GreedyStep>,
    /// The configurations selected from: one per distinct set of covered targets (the one
    /// with the least deviation), in sweep order. Empty from [`plan_with`] unless asked for.
    pub set_system: Vec<Configuration>,
}

/// One round of the greedy selection.
#[derive(Debug, Clone, PartialEq)]
pub struct GreedyStep {
    /// Index of the camera chosen (into `Plan::cameras`).
    pub camera: usize,
    /// Targets it covers that no earlier camera did.
    pub newly_covered: Vec<usize>,
    /// Coverable targets still uncovered after this step.
    pub uncovered_after: usize,
}

/// [`plan`], also returning the [`Trace`] of how the plan was made.
pub fn plan_traced(scenario: &Scenario, options: &PlanOptions) -> Result<(Plan, Trace), PlanError> {
    plan_with(scenario, options, true)
}

/// [`plan_traced`], the trace's [`Trace::set_system`] made only when `set_system` is set
/// (otherwise empty): a copy of every distinct configuration, the costliest part of a trace.
///
/// ```
/// use argus_core::{plan_traced, plan_with, Camera, PlanOptions, Scenario, Target};
/// use glam::DVec2;
/// let scenario = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::new(0.4, 0.0))],
///     ..Scenario::new("one", Camera::new_deg(75.0, 2.0))
/// };
/// let options = PlanOptions::default();
/// let (plan, trace) = plan_with(&scenario, &options, false).unwrap();
/// let (full_plan, full) = plan_traced(&scenario, &options).unwrap();
/// assert_eq!((plan, &trace.steps), (full_plan, &full.steps));
/// assert!(trace.set_system.is_empty() && !full.set_system.is_empty());
/// ```
pub fn plan_with(
    scenario: &Scenario,
    options: &PlanOptions,
    set_system: bool,
) -> Result<(Plan, Trace), PlanError> {
    let started = Instant::now();
    if scenario.is_3d() {
        return Err(PlanError::ThreeD(scenario.name.clone()));
    }
    check_sampling(options.eps_a, options.eps_r)?;
    check_time_limit(options.time_limit)?;
    if !(options.grid_eps.is_finite() && options.grid_eps > 0.0) {
        return Err(PlanError::InvalidOption {
            option: "eps",
            message: format!(
                "is {}, must be a positive number of metres",
                options.grid_eps
            ),
        });
    }
    let candidates = match options.method {
        Method::Bcpf => BcpfSampling {
            eps_a: options.eps_a,
            eps_r: options.eps_r,
        }
        .candidates(scenario),
        Method::Grid => GridSampling {
            eps: options.grid_eps,
        }
        .candidates(scenario),
        Method::Approx | Method::Exact => Comprehensive::default().candidates(scenario),
        Method::Point => {
            let mut plan = crate::point::plan(scenario, options.eps_a);
            if options.timings {
                plan.stats.seconds = Some(started.elapsed().as_secs_f64());
            }
            return Ok((plan, Trace::default()));
        }
    };
    let selector = options
        .selector
        .resolve(options.method == Method::Exact, options.time_limit);
    let (mut plan, trace) = select_with(
        scenario,
        candidates,
        options.method.name(),
        options.heading,
        selector,
        set_system,
    )?;
    if options.timings {
        plan.stats.seconds = Some(started.elapsed().as_secs_f64());
    }
    Ok((plan, trace))
}

/// Sweep every candidate, select, and write the plan. Shared by every method.
pub fn select(
    scenario: &Scenario,
    candidates: Vec<Candidate>,
    method: &str,
    heading: HeadingRule,
    selector: Selector,
) -> Result<(Plan, Trace), PlanError> {
    select_with(scenario, candidates, method, heading, selector, true)
}

/// [`select`], the trace's set system made only when `set_system` is set.
fn select_with(
    scenario: &Scenario,
    candidates: Vec<Candidate>,
    method: &str,
    heading: HeadingRule,
    selector: Selector,
    set_system: bool,
) -> Result<(Plan, Trace), PlanError> {
    let coverage = Coverage::new(scenario);
    // Each rayon job sweeps a run of candidates into one buffer; the runs come back in
    // candidate order, whatever the thread count.
    let runs: Vec<(Found, Vec<u32>)> = candidates
        .par_iter()
        .fold(
            || (Found::default(), Vec::new(), SweepScratch::default()),
            |(mut found, mut most, mut scratch), c| {
                let before = found.len();
                found.sweep(&coverage, c.position, heading, &mut scratch);
                let best = (before..found.len()).map(|k| found.covers(k).len());
                most.push(best.max().unwrap_or(0) as u32);
                (found, most, scratch)
            },
        )
        .map(|(found, most, _)| (found, most))
        .collect();
    let candidate_cover = runs.iter().flat_map(|(_, most)| most).copied().collect();
    let configurations = Swept::new(runs.into_iter().map(|(found, _)| found));
    let distinct = distinct_cover_sets(&configurations);
    let sets: Vec<CandidateSet<'_>> = distinct
        .iter()
        .map(|&i| CandidateSet {
            elements: configurations.covers(i),
            cost: configurations.deviation(i),
        })
        .collect();
    let n = scenario.targets.len();
    let midpoints: Vec<DVec2> = scenario.targets.iter().map(|t| t.midpoint()).collect();
    let (chosen, lower_bound, optimal) =
        selector.choose(n, &sets, &windows(&midpoints), || greedy(n, &sets))?;

    // Every cover set is among the distinct ones.
    let mut coverable = vec![false; scenario.targets.len()];
    for set in &sets {
        for &t in set.elements {
            coverable[t as usize] = true;
        }
    }
    let cameras = chosen
        .iter()
        .enumerate()
        .map(|(k, &s)| {
            let (run, c) = configurations.locate(distinct[s]);
            PlannedCamera {
                id: format!("c{}", k + 1),
                position: run.position(c).to_array().into(),
                heading_deg: run.heading_deg(c),
                tilt_deg: None,
                covers: run
                    .covers(c)
                    .iter()
                    .map(|&t| scenario.targets[t as usize].id.clone())
                    .collect(),
            }
        })
        .collect();
    let uncoverable = (0..scenario.targets.len())
        .filter(|&t| !coverable[t])
        .map(|t| Uncoverable {
            target: scenario.targets[t].id.clone(),
            reason: explain_uncoverable(&coverage, &candidates, t),
        })
        .collect();
    let mut covered = vec![false; scenario.targets.len()];
    let mut remaining = coverable.iter().filter(|&&c| c).count();
    let steps = chosen
        .iter()
        .enumerate()
        .map(|(camera, &s)| {
            let newly: Vec<usize> = configurations
                .covers(distinct[s])
                .iter()
                .map(|&t| t as usize)
                .filter(|&t| !std::mem::replace(&mut covered[t], true))
                .collect();
            remaining -= newly.len();
            GreedyStep {
                camera,
                newly_covered: newly,
                uncovered_after: remaining,
            }
        })
        .collect();
    let plan = Plan {
        format: PLAN_FORMAT.to_string(),
        scenario: scenario.name.clone(),
        origin: scenario.origin,
        method: method.to_string(),
        cameras,
        uncoverable,
        stats: Stats {
            candidates: candidates.len(),
            configurations: configurations.len(),
            seconds: None,
            lower_bound,
            optimal,
        },
        routes: Vec::new(),
        tolerance: PlanTolerance::of(scenario.camera.tolerance),
    };
    // `distinct` is ascending: those configurations in sweep order, made in parallel.
    let set_system = if set_system {
        distinct
            .par_iter()
            .map(|&i| configurations.configuration(i))
            .collect()
    } else {
        Vec::new()
    };
    let trace = Trace {
        candidates,
        candidate_cover,
        steps,
        set_system,
    };
    Ok((plan, trace))
}

/// Why no configuration covers target `t`: its BCPF is empty, or every candidate that could see
/// it fails a condition (tallied, most frequent first).
pub fn explain_uncoverable(coverage: &Coverage<'_>, candidates: &[Candidate], t: usize) -> String {
    at_tolerance(
        why_uncoverable(coverage, candidates, t),
        coverage.pose_tolerance(),
    )
}

/// An uncoverable target's `reason`, saying the pose tolerance it holds at when there is one.
///
/// ```
/// use argus_core::model::PoseTolerance;
/// use argus_core::planner::at_tolerance;
/// let why = "wider than the angle of view allows within r_max".to_string();
/// assert_eq!(at_tolerance(why.clone(), PoseTolerance::default()), why);
/// let tol = PoseTolerance::planar(1.5, 3f64.to_radians());
/// assert!(at_tolerance(why, tol).ends_with("; at the pose tolerance of 1.5 m, 3°"));
/// ```
pub fn at_tolerance(reason: String, tolerance: PoseTolerance) -> String {
    if tolerance.is_zero() {
        reason
    } else {
        format!("{reason}; at the pose tolerance of {tolerance}")
    }
}

fn why_uncoverable(coverage: &Coverage<'_>, candidates: &[Candidate], t: usize) -> String {
    let scenario = coverage.scenario();
    let field = Bcpf::new(&scenario.targets[t], &scenario.camera);
    if let Err(empty) = field.axis_interval() {
        return empty.reason().to_string();
    }
    let mut tried: Vec<_> = candidates
        .iter()
        .filter(|c| c.source == Some(t))
        .map(|c| c.position)
        .collect();
    if tried.is_empty() {
        // A generator that does not sample per target (grid), or found no critical point
        // (approx, a field fully occluded): sample the BCPF to say why.
        tried = BcpfSampling::default().sample(&scenario.targets[t], &scenario.camera);
    }
    let mut keys = Vec::new();
    for p in tried {
        let failure = match coverage.inside_obstacle(p) {
            Some(obstacle) => Failure::InsideObstacle { obstacle },
            None => match coverage.placement(&coverage.view(p), t) {
                Err(f) => f,
                Ok(_) => Failure::OutsideView { excess: 0.0 },
            },
        };
        keys.push(failure_key(&failure, scenario));
    }
    format!(
        "no sampled location in its BCPF sees all of it ({} tried): {}",
        keys.len(),
        tally(keys)
    )
}

/// How a failure is tallied when explaining an uncoverable target: the obstacle or target by
/// name when there is one, otherwise the condition alone.
pub fn failure_key(failure: &Failure, scenario: &Scenario) -> String {
    match failure {
        Failure::Occluded { .. } | Failure::InsideObstacle { .. } => failure.describe(scenario),
        other => other.condition().to_string(),
    }
}

/// The three most frequent keys with their counts, most frequent first (ties by name):
/// `occluded by obstacle w1 (12), range (3)`.
///
/// ```
/// let keys = ["range", "facing", "range"].map(String::from);
/// assert_eq!(argus_core::planner::tally(keys), "range (2), facing (1)");
/// ```
pub fn tally(keys: impl IntoIterator<Item = String>) -> String {
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for k in keys {
        *counts.entry(k).or_default() += 1;
    }
    let mut counts: Vec<(String, usize)> = counts.into_iter().collect();
    counts.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
    counts
        .iter()
        .take(3)
        .map(|(k, n)| format!("{k} ({n})"))
        .collect::<Vec<_>>()
        .join(", ")
}
