//! `argus simulate`: plan, route a fleet and fly it in the rapier3d simulation, or, when the
//! targets move, watch them; summarise on stderr, record if asked.

// Flag docs are clap's help text, where `M[,DEG[,VM[,TILT]]]` is syntax, not a link.
#![allow(rustdoc::broken_intra_doc_links)]

use super::parse::{parse_failure, parse_wind};
use super::progress::sim_bar;
use super::summary::{bound_summary, sim_summary, watch_summary};
use super::{record, recorded, route_plan, write_or_print, RecordArgs};
use crate::recording::Recording;
use crate::{CliError, Output};
use argus_3d::{plan_any, verify_any, Planner};
use argus_core::file::{read_plan, read_scenario, to_json, Plan};
use argus_core::model::{Fleet, PoseTolerance};
use argus_core::{PlanOptions, Scenario};
use argus_sim::{Environment, MissionError};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `argus simulate`.
#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// Scenario file (argus-scenario/1 JSON).
    pub scenario: PathBuf,
    /// Drones in the fleet (overrides the scenario's fleet.drones) [default: the
    /// scenario's, else 3].
    #[arg(long, value_name = "K")]
    pub drones: Option<usize>,
    /// Routes: stop after this much simulated time [default: 3600, or twice the routes'
    /// makespan when that is longer]. Moving targets: watch this long, then fly home
    /// [default: until the last target stops, at most 600]; seconds.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Moving targets: replan every S seconds on where the targets are [default: 5].
    #[arg(long, value_name = "S")]
    pub replan: Option<f64>,
    /// Cruise speed, m/s [default: the scenario's fleet.speed_mps, else 1, the speed of
    /// the paper's Table 2 energy figures].
    #[arg(long, value_name = "M/S")]
    pub speed: Option<f64>,
    /// Seed of the routing search.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seed: u64,
    /// Fly this plan (argus-plan/1, e.g. from `argus plan --method slice-exact` or
    /// `--standoff`) instead of planning with the defaults; its cameras are routed anew for
    /// this fleet. A plan that fails `argus verify` is flown all the same and makes the exit
    /// status 1. Not with moving targets.
    #[arg(long, value_name = "PLAN")]
    pub plan: Option<PathBuf>,
    /// GNSS error: each drone's position estimate wanders with standard deviation SIGMA
    /// metres per horizontal axis (half of it vertically) over a minute's correlation
    /// time, its heading estimate with 1°; the drones fly on the estimate, shots are
    /// checked from where they really are [default: the scenario's fleet.environment,
    /// else a perfect estimate].
    #[arg(long, value_name = "SIGMA")]
    pub gnss: Option<f64>,
    /// Wind VX,VY[,GUST]: the mean wind towards east and north, m/s, and the gusts'
    /// standard deviation per axis (correlation time 3 s) [default: the scenario's
    /// fleet.environment, else still air].
    #[arg(long, value_name = "VX,VY[,GUST]", value_parser = parse_wind)]
    pub wind: Option<[f64; 3]>,
    /// Seed of the GNSS error and the gusts [default: the scenario's
    /// fleet.environment.seed, else 0].
    #[arg(long, value_name = "N")]
    pub noise_seed: Option<u64>,
    /// Plan for this pose tolerance M[,DEG[,VM[,TILT]]] (see `argus plan --tolerance`).
    #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]")]
    pub tolerance: Option<PoseTolerance>,
    /// Routes: write the plan, with its routes, here too (moving targets have no one plan).
    #[arg(short, long, value_name = "PLAN")]
    pub output: Option<PathBuf>,
    /// Remove drone ID (d1, d2, …) at T seconds; the others take over the viewpoints it
    /// has not captured (moving targets: a replan at once hands its targets over).
    /// Repeatable.
    #[arg(long = "fail-drone", value_name = "ID@T", value_parser = parse_failure)]
    pub fail_drone: Vec<(usize, f64)>,
    /// Also write the run as MCAP with Foxglove schemas (FrameTransform per drone and
    /// target, SceneUpdate for the geometry, Log for events); Foxglove and Rerun open it.
    #[arg(long, value_name = "FILE")]
    pub mcap: Option<PathBuf>,
    #[command(flatten)]
    pub record: RecordArgs,
}

/// Time limit of a run that flies routes, s.
pub const ROUTES_LIMIT_S: f64 = 3600.0;
/// Longest default watch of moving targets, s.
pub const WATCH_LIMIT_S: f64 = 600.0;
/// How often the teleport bound of a watch is sampled, s.
pub const BOUND_EVERY_S: f64 = 2.0;
/// Time a watch allows for flying home and landing, s.
pub const HOMING_S: f64 = 600.0;
/// Default time between replans, s.
pub const REPLAN_S: f64 = 5.0;

fn positive(flag: &str, v: Option<f64>) -> Result<(), CliError> {
    match v {
        Some(v) if !(v > 0.0 && v.is_finite()) => Err(CliError::input(format!(
            "{flag} {v}: expected a positive number"
        ))),
        _ => Ok(()),
    }
}

/// `argus simulate`: plan, route, fly, summarise; record if asked. With moving targets:
/// watch them, replanning as they move.
pub fn simulate(args: &SimulateArgs) -> Result<Output, CliError> {
    positive("--duration", args.duration)?;
    positive("--replan", args.replan)?;
    positive("--speed", args.speed)?;
    let mut scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    if let Some(t) = args.tolerance {
        scenario.camera.tolerance = t;
    }
    let mut fleet = match &scenario.fleet {
        Some(f) => f.clone(),
        None => Fleet {
            dwell_s: 1.0,
            altitude: 2.0,
            ..Fleet::with_drones(3)
        },
    };
    if let Some(k) = args.drones {
        fleet.drones = k;
    }
    if let Some(v) = args.speed {
        fleet.speed_mps = v;
    }
    if fleet.drones == 0 {
        return Err(CliError::input("--drones 0: at least one drone is needed"));
    }
    if let Some(&(k, _)) = args.fail_drone.iter().find(|f| f.0 >= fleet.drones) {
        return Err(CliError::input(format!(
            "--fail-drone d{}: the fleet has drones d1 to d{}",
            k + 1,
            fleet.drones
        )));
    }
    if scenario.moving() && args.output.is_some() {
        return Err(CliError::input(format!(
            "-o: the targets of {} move, so no one plan is flown; the recording shows every replan",
            args.scenario.display()
        )));
    }
    if scenario.moving() && args.plan.is_some() {
        return Err(CliError::input(format!(
            "--plan: the targets of {} move, so the fleet replans as it goes; no plan file is flown",
            args.scenario.display()
        )));
    }
    if !scenario.moving() && args.replan.is_some() {
        return Err(CliError::input(format!(
            "--replan: {} has no tracks; nothing moves, so there is nothing to replan",
            args.scenario.display()
        )));
    }
    if let Some(g) = args.gnss {
        if !(g.is_finite() && g >= 0.0) {
            return Err(CliError::input(format!(
                "--gnss {g}: expected a non-negative number of metres"
            )));
        }
    }
    // The scenario's environment, then the flags over it.
    let mut environment = Environment::of(&fleet);
    if let Some(sigma) = args.gnss {
        environment = environment.with_gnss(sigma);
    }
    if let Some([x, y, gust]) = args.wind {
        environment.wind_mps = glam::DVec3::new(x, y, 0.0);
        environment.gust_sigma_mps = gust;
    }
    if let Some(seed) = args.noise_seed {
        environment.seed = seed;
    }
    let options = argus_sim::SimOptions {
        failures: args.fail_drone.clone(),
        ..argus_sim::SimOptions::for_fleet(&fleet, environment)
    };
    if scenario.moving() {
        watch(args, &scenario, &fleet, options)
    } else {
        fly_routes(args, &scenario, &fleet, options)
    }
}

/// A mission that cannot be flown: exit code 2; a pad too near something is the scenario's
/// `fleet.depot`, and is said with the file's name.
fn mission_error(scenario: &Path, e: MissionError) -> CliError {
    match e {
        MissionError::Pad { .. } => CliError::input(format!("{}: {e}", scenario.display())),
        e => CliError::input(e),
    }
}

fn fly_routes(
    args: &SimulateArgs,
    scenario: &Scenario,
    fleet: &Fleet,
    options: argus_sim::SimOptions,
) -> Result<Output, CliError> {
    let started = Instant::now();
    // A given plan is checked first: flown all the same if it fails, but then the run fails.
    let (mut plan, passes) = match &args.plan {
        Some(path) => {
            let plan = read_plan(path, scenario).map_err(CliError::input)?;
            let passes = verify_any(scenario, &plan).passed();
            (plan, Some(passes))
        }
        None => {
            // A drone flying on a GNSS estimate is wherever the error puts it: the cameras
            // keep their standoff from walls plus four standard deviations of it.
            let standoff = options
                .environment
                .standoff_m(argus_3d::Options::default().standoff_m);
            let planned = plan_any(
                scenario,
                Planner::Auto,
                &PlanOptions::default(),
                standoff,
                false,
            )
            .map_err(CliError::input)?;
            (planned.plan, None)
        }
    };
    let routing = route_plan(scenario, &mut plan, fleet, &options.environment, args.seed)?;
    let planned_ms = started.elapsed().as_secs_f64() * 1e3;
    let options = argus_sim::SimOptions {
        duration_s: args
            .duration
            .unwrap_or(ROUTES_LIMIT_S.max(2.0 * routing.makespan_s())),
        ..options
    };
    let flown = Instant::now();
    let bar = sim_bar("[{bar:30}] {pos}/{len} shots, {msg} simulated");
    let report = argus_sim::simulate_with_progress(scenario, &plan, &options, |p| {
        bar.set_length(p.viewpoints as u64);
        bar.set_position(p.captures as u64);
        bar.set_message(format!("{:.0} s", p.t));
    })
    .map_err(|e| mission_error(&args.scenario, e))?;
    bar.finish_and_clear();
    let wall = flown.elapsed().as_secs_f64();
    let mut out = Output {
        stderr: format!(
            "{}: {} cameras for {} targets ({} uncoverable); {:.0} ms\n{routing}",
            plan.method,
            plan.cameras.len(),
            scenario.targets.len(),
            plan.uncoverable.len(),
            planned_ms
        ),
        ..Output::default()
    };
    if let (Some(path), Some(passes)) = (&args.plan, passes) {
        let verdict = if passes {
            format!("{}: passes verify\n", path.display())
        } else {
            format!(
                "{}: FAILS verify (argus verify {} {} says why); flown all the same\n",
                path.display(),
                args.scenario.display(),
                path.display()
            )
        };
        out.stderr.insert_str(0, &verdict);
    }
    out.stderr
        .push_str(&sim_summary(scenario, &plan, &report, wall));
    if let Some(recording) = &args.record.sink(true) {
        out.stderr.push_str(&record(
            recording,
            scenario,
            &plan,
            Some(fleet.depot),
            |rec| rec.simulation(scenario, &plan, &report),
        )?);
    }
    finish_sim(args, scenario, &report, Some(&plan), &mut out)?;
    let ok = report.completed
        && report.safe()
        && report.viewpoints_visited().len() == plan.cameras.len()
        && passes != Some(false);
    out.code = if ok { 0 } else { 1 };
    Ok(out)
}

/// Moving targets: watch them with the fleet, replanning every `--replan` seconds.
fn watch(
    args: &SimulateArgs,
    scenario: &Scenario,
    fleet: &Fleet,
    options: argus_sim::SimOptions,
) -> Result<Output, CliError> {
    let until_s = args
        .duration
        .unwrap_or_else(|| scenario.tracks_end().clamp(1.0, WATCH_LIMIT_S));
    let replan_s = args.replan.unwrap_or(REPLAN_S);
    let watching = argus_sim::Surveillance {
        replan_s,
        until_s,
        planner: &argus_sim::surveil::default_planner,
    };
    let options = argus_sim::SimOptions {
        duration_s: until_s + HOMING_S,
        ..options
    };
    let flown = Instant::now();
    let bar = sim_bar("[{bar:30}] {pos}/{len} s watched, {msg}");
    bar.set_length(until_s.ceil() as u64);
    let targets = scenario.targets.len();
    let report = argus_sim::surveil(scenario, fleet.drones, &options, &watching, |p| {
        bar.set_position(p.t.min(until_s) as u64);
        bar.set_message(format!("{} of {targets} targets covered", p.covered));
    })
    .map_err(|e| mission_error(&args.scenario, e))?;
    bar.finish_and_clear();
    let wall = flown.elapsed().as_secs_f64();
    let mut out = Output {
        stderr: format!(
            "watch: {} drones over {} moving of {} targets for {:.0} s, replanning every {} s ({} replans)\n",
            fleet.drones,
            scenario.tracks.len(),
            targets,
            until_s,
            replan_s,
            report.replans.len()
        ),
        ..Output::default()
    };
    out.stderr.push_str(&watch_summary(&report, until_s, wall));
    // What a teleporting fleet of as many drones covers: the reference the watch is set
    // against, on configurations sampled as finely as a static plan's (the replans sample
    // more coarsely, for speed; the bound should not be lowered by that).
    let times: Vec<f64> = (0..)
        .map(|i| i as f64 * BOUND_EVERY_S)
        .take_while(|&t| t <= until_s)
        .collect();
    let reach = argus_sim::bound::Reach {
        depot: fleet.depot,
        speed_mps: fleet.speed_mps,
    };
    let bounds = argus_sim::bound::bounds(
        scenario,
        fleet.drones,
        fleet.altitude,
        &times,
        &argus_sim::surveil::static_planner,
        reach,
    )
    .map_err(CliError::input)?;
    out.stderr
        .push_str(&bound_summary(&report, &bounds, fleet, until_s));
    if let Some(recording) = &args.record.sink(true) {
        let t0 = Instant::now();
        let rec = Recording::open(&recording.0, &scenario.name, recording.1)?;
        rec.scenario(scenario, None)?;
        rec.depot(fleet.depot)?;
        rec.watch(scenario, &report, &bounds, &out.stderr)?;
        rec.finish()?;
        out.stderr.push_str(&recorded(&recording.0, t0));
    }
    finish_sim(args, scenario, &report, None, &mut out)?;
    out.code = if report.completed && report.safe() {
        0
    } else {
        1
    };
    Ok(out)
}

/// The MCAP file and the plan file, when asked for.
fn finish_sim(
    args: &SimulateArgs,
    scenario: &Scenario,
    report: &argus_sim::SimReport,
    plan: Option<&Plan>,
    out: &mut Output,
) -> Result<(), CliError> {
    if let Some(path) = &args.mcap {
        crate::mcap::write(path, scenario, report)?;
        out.stderr
            .push_str(&format!("mcap: wrote {}\n", path.display()));
    }
    if let (Some(path), Some(plan)) = (&args.output, plan) {
        write_or_print(Some(path), to_json(plan), out)?;
    }
    Ok(())
}
