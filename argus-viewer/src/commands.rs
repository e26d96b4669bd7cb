//! The subcommands: `plan`, `verify`, `generate`, `schema`.

use crate::recording::{Options as RecordOptions, Recording, Sink};
use crate::{CliError, Output};
use argus_3d::generate::{plaza, PlazaOptions};
use argus_core::file::PlanTolerance;
use argus_core::file::{self, read_plan, read_scenario, to_json, write_atomic, SetSystem};
use argus_core::generate::{generate as generate_scenario, GenerateOptions};
use argus_core::model::{Altitudes, Fleet, PoseTolerance};
use argus_core::planner::Selector;
use argus_core::set_cover::SOLVER;
use argus_core::{
    plan_with, verify as verify_plan, Method, Plan, PlanOptions, Scenario, Verification,
};
use argus_sim::{Environment, EventKind};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Which planner `argus plan` runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Planner {
    /// `slice` for 3D scenarios, `bcpf` otherwise.
    Auto,
    /// A 2D method of `argus_core`.
    Flat(Method),
    /// The 3D slice planner of `argus_3d`; `exact`: the optimum selection over its
    /// configurations instead of greedy.
    Slice {
        /// Select with the integer program (`slice-exact`).
        exact: bool,
    },
}

impl Planner {
    /// Whether this choice runs the 3D slice planner on `scenario`.
    pub fn slices(self, scenario: &Scenario) -> bool {
        match self {
            Planner::Auto => scenario.is_3d(),
            Planner::Flat(_) => false,
            Planner::Slice { .. } => true,
        }
    }
}

/// Arguments of `argus plan`.
#[derive(Debug, Clone)]
pub struct PlanArgs {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Which planner.
    pub planner: Planner,
    /// Planner options (the 3D planner reads `eps_a`, `eps_r` and `timings`).
    pub options: PlanOptions,
    /// Flying altitudes for 3D planning (overrides the scenario's `altitudes`, but for its
    /// preferred altitude).
    pub altitudes: Option<Altitudes>,
    /// Preferred altitude for 3D planning (overrides the scenario's).
    pub preferred_altitude: Option<f64>,
    /// How far a 3D plan's cameras stay from walls, metres ([`argus_3d::Options::standoff_m`]
    /// when `None`).
    pub standoff: Option<f64>,
    /// The pose tolerance to plan for (overrides the scenario camera's).
    pub tolerance: Option<PoseTolerance>,
    /// Where to write the plan; standard output when `None`.
    pub output: Option<PathBuf>,
    /// Where to write the set system selected from, if anywhere.
    pub dump_set_system: Option<PathBuf>,
    /// Route this many drones over the cameras (overrides the scenario's `fleet.drones`).
    pub drones: Option<usize>,
    /// Routing objective (overrides the scenario's `fleet.objective`).
    pub objective: Option<String>,
    /// Seed of the routing search.
    pub seed: u64,
    /// Record the scenario, the planner's internals and the plan for the Rerun viewer.
    pub recording: Option<(Sink, RecordOptions)>,
}

/// `argus plan`: plan, write the plan, summarise on stderr.
pub fn plan(args: &PlanArgs) -> Result<Output, CliError> {
    let mut scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    if let Some(t) = args.tolerance {
        scenario.camera.tolerance = t;
    }
    let slice = args.planner.slices(&scenario);
    if slice && !scenario.is_3d() {
        return Err(CliError::input(format!(
            "{}: --method slice plans 3D scenarios, and no target or obstacle has a height",
            args.scenario.display()
        )));
    }
    if !slice && scenario.is_3d() {
        return Err(CliError::input(format!(
            "{}: the scenario is 3D (it has heights); plan it with --method slice, the default for it, or slice-exact",
            args.scenario.display()
        )));
    }
    if args.standoff.is_some() && !slice {
        return Err(CliError::input(format!(
            "{}: --standoff applies to 3D planning (--method slice); the 2D planners' cameras are points",
            args.scenario.display()
        )));
    }
    if let Some(a) = args.altitudes {
        scenario.altitudes = Altitudes {
            preferred: scenario.altitudes.preferred,
            ..a
        };
    }
    if let Some(h) = args.preferred_altitude {
        if !h.is_finite() {
            return Err(CliError::input(format!(
                "--preferred-altitude {h}: expected a finite altitude"
            )));
        }
        scenario.altitudes.preferred = Some(h);
    }
    let started = Instant::now();
    let want_sets = args.dump_set_system.is_some();
    let (mut plan, trace, set_system) = with_spinner(
        &format!("planning {} targets", scenario.targets.len()),
        || {
            run_planner(
                &scenario,
                args.planner,
                &args.options,
                args.standoff,
                want_sets,
            )
        },
    )?;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    let fleet = match (&scenario.fleet, args.drones) {
        (Some(f), k) => Some(Fleet {
            drones: k.unwrap_or(f.drones),
            ..f.clone()
        }),
        (None, Some(k)) => Some(Fleet::with_drones(k)),
        (None, None) => None,
    };
    let mut fleet_summary = String::new();
    if let Some(mut f) = fleet {
        if let Some(o) = &args.objective {
            f.objective = o.clone();
        }
        if f.drones == 0 {
            return Err(CliError::input("--drones 0: at least one drone is needed"));
        }
        fleet_summary = crate::fleet::route_plan(&scenario, &mut plan, &f, args.seed)?;
    }
    let json = to_json(&plan);
    let drones = match (plan.stats.lower_bound, plan.stats.optimal) {
        (Some(lb), Some(true)) => format!(
            "{} drones (lower bound {lb}: proven optimal)",
            plan.cameras.len()
        ),
        (Some(lb), _) => format!("{} drones (lower bound {lb})", plan.cameras.len()),
        _ => format!("{} drones", plan.cameras.len()),
    };
    let solver = if exact_selection(args) {
        match plan.stats.optimal {
            Some(false) => format!("; {SOLVER}, stopped by the time limit"),
            _ => format!("; {SOLVER}"),
        }
    } else {
        String::new()
    };
    let mut out = Output {
        stderr: format!(
            "{}: {drones} for {} targets ({} uncoverable); {} candidates, {} configurations; {:.1} ms{solver}\n",
            plan.method,
            scenario.targets.len(),
            plan.uncoverable.len(),
            plan.stats.candidates,
            plan.stats.configurations,
            ms
        ),
        ..Output::default()
    };
    if let (Some(path), Some(set_system)) = (&args.dump_set_system, &set_system) {
        write_file(path, &to_json(set_system))?;
        out.stderr.push_str(&format!(
            "set system: {} configurations over {} targets written to {}\n",
            set_system.configurations.len(),
            set_system.targets.len(),
            path.display()
        ));
    }
    out.stderr.push_str(&fleet_summary);
    if let Some(recording) = &args.recording {
        let depot = (!plan.routes.is_empty()).then(|| scenario_depot(&scenario));
        out.stderr.push_str(&record(
            recording,
            &scenario,
            &plan,
            depot,
            |rec| match &trace {
                Some(trace) => rec.planner(&scenario, &plan, trace),
                None => Ok(()),
            },
        )?);
    }
    for u in &plan.uncoverable {
        out.stderr
            .push_str(&format!("  uncoverable {}: {}\n", u.target, u.reason));
    }
    write_or_print(args.output.as_deref(), json, &mut out)?;
    Ok(out)
}

/// Whether `argus plan` solves the integer program: `--method exact`, `slice-exact` or
/// `--selection exact`.
fn exact_selection(args: &PlanArgs) -> bool {
    matches!(
        args.planner,
        Planner::Flat(Method::Exact) | Planner::Slice { exact: true }
    ) || matches!(args.options.selector, Selector::Exact { .. })
}

/// Plan `scenario` with `planner` (`Auto`: slice for 3D scenarios, else BCPF): the plan, and
/// the 2D planners' trace for the recording. The 3D planner reads `eps_a`, `eps_r`,
/// `timings` and (`slice-exact`) `time_limit` of `options`, and `standoff` (its default when
/// `None`).
fn run_planner(
    scenario: &Scenario,
    planner: Planner,
    options: &PlanOptions,
    standoff: Option<f64>,
    want_sets: bool,
) -> Result<(Plan, Option<argus_core::Trace>, Option<SetSystem>), CliError> {
    if planner.slices(scenario) {
        let defaults = argus_3d::Options::default();
        let options = argus_3d::Options {
            eps_a: options.eps_a,
            eps_r: options.eps_r,
            timings: options.timings,
            standoff_m: standoff.unwrap_or(defaults.standoff_m),
            selector: options.selector.resolve(
                matches!(planner, Planner::Slice { exact: true }),
                options.time_limit,
            ),
            ..defaults
        };
        if want_sets {
            let (plan, sets) =
                argus_3d::plan_with_set_system(scenario, &options).map_err(CliError::input)?;
            Ok((plan, None, Some(sets)))
        } else {
            let plan = argus_3d::plan(scenario, &options).map_err(CliError::input)?;
            Ok((plan, None, None))
        }
    } else {
        let options = PlanOptions {
            method: match planner {
                Planner::Flat(m) => m,
                _ => Method::Bcpf,
            },
            ..options.clone()
        };
        let (plan, trace) = plan_with(scenario, &options, want_sets).map_err(CliError::input)?;
        let sets = want_sets.then(|| SetSystem::planar(scenario, &trace.set_system));
        Ok((plan, Some(trace), sets))
    }
}

/// `argus view`: record a scenario, and a plan if given, without planning.
pub fn view(
    scenario: &Path,
    plan: Option<&Path>,
    sink: &Sink,
    options: RecordOptions,
) -> Result<Output, CliError> {
    let scenario = read_scenario(scenario).map_err(CliError::input)?;
    let plan = plan
        .map(|p| read_plan(p, &scenario).map_err(CliError::input))
        .transpose()?;
    let verification = plan.as_ref().map(|p| check(&scenario, p));
    let rec = Recording::open(sink, &scenario.name, options)?;
    rec.scenario(&scenario, verification.as_ref())?;
    if let (Some(p), Some(v)) = (&plan, &verification) {
        let depot = (!p.routes.is_empty()).then(|| scenario_depot(&scenario));
        rec.plan(&scenario, p, v, depot)?;
    }
    rec.finish()?;
    Ok(Output {
        stderr: format!("recording: {}\n", describe(sink)),
        ..Output::default()
    })
}

/// Verify with the predicate of the scenario's kind: 3D when it has heights.
pub fn check(scenario: &Scenario, plan: &Plan) -> Verification {
    if scenario.is_3d() {
        argus_3d::verify(scenario, plan)
    } else {
        verify_plan(scenario, plan)
    }
}

/// Record `scenario` and `plan` (verified with [`check`]), then what `extra` logs; the
/// one-line summary for stderr.
fn record(
    (sink, options): &(Sink, RecordOptions),
    scenario: &Scenario,
    plan: &Plan,
    depot: Option<glam::DVec3>,
    extra: impl FnOnce(&Recording) -> Result<(), CliError>,
) -> Result<String, CliError> {
    let t0 = Instant::now();
    let verification = check(scenario, plan);
    let rec = Recording::open(sink, &scenario.name, *options)?;
    rec.scenario(scenario, Some(&verification))?;
    rec.plan(scenario, plan, &verification, depot)?;
    extra(&rec)?;
    rec.finish()?;
    Ok(recorded(sink, t0))
}

/// The summary line of a recording begun at `t0`.
fn recorded(sink: &Sink, t0: Instant) -> String {
    format!(
        "recording: {} in {:.1} ms\n",
        describe(sink),
        t0.elapsed().as_secs_f64() * 1e3
    )
}

/// The fleet's depot (the origin without a fleet section, as `argus plan --drones` assumes).
fn scenario_depot(s: &argus_core::Scenario) -> glam::DVec3 {
    s.fleet
        .as_ref()
        .map_or_else(|| Fleet::with_drones(1).depot, |f| f.depot)
}

fn describe(sink: &Sink) -> String {
    match sink {
        Sink::File(p) => format!("wrote {}", p.display()),
        Sink::Spawn => "sent to a spawned viewer".into(),
        Sink::Connect(url) => format!("sent to {url}"),
    }
}

/// `argus verify`: check every target and every claim, at the plan's pose tolerance or
/// `tolerance`; exit 1 when the plan fails.
pub fn verify(
    scenario: &Path,
    plan: &Path,
    tolerance: Option<PoseTolerance>,
) -> Result<Output, CliError> {
    let scenario = read_scenario(scenario).map_err(CliError::input)?;
    let mut plan = read_plan(plan, &scenario).map_err(CliError::input)?;
    if let Some(t) = tolerance {
        plan.tolerance = PlanTolerance::of(t);
    }
    let v = check(&scenario, &plan);
    let tol = plan.pose_tolerance();
    // Failures are explained with the limits they were checked against.
    let mut stdout = v.report(&scenario.with_tolerance(tol), &plan);
    if !tol.is_zero() {
        stdout.push_str(&format!(
            "checked from every pose within {tol} of each camera's\n"
        ));
    }
    Ok(Output {
        stdout,
        stderr: String::new(),
        code: if v.passed() { 0 } else { 1 },
    })
}

/// `argus perturb`: the plan's coverage under `trials` random pose errors within `error`.
pub fn perturb(
    scenario: &Path,
    plan: &Path,
    error: PoseTolerance,
    trials: usize,
    seed: u64,
) -> Result<Output, CliError> {
    if trials == 0 {
        return Err(CliError::input("--trials 0: at least one trial is needed"));
    }
    let scenario = read_scenario(scenario).map_err(CliError::input)?;
    let plan = read_plan(plan, &scenario).map_err(CliError::input)?;
    let r = if scenario.is_3d() {
        argus_3d::verify::perturbed(&scenario, &plan, error, trials, seed)
    } else {
        argus_core::perturb::perturbed(&scenario, &plan, error, trials, seed)
    };
    Ok(Output {
        stdout: format!(
            "{} cameras off by up to {error}, {} trials: {:.1} % of {} targets covered on average, {:.1} % in the worst trial; every target in {} trials\n",
            plan.cameras.len(),
            r.trials,
            r.mean * 100.0,
            r.targets,
            r.worst * 100.0,
            r.complete
        ),
        ..Output::default()
    })
}

/// `argus generate`: a random scenario file.
pub fn generate(options: &GenerateOptions, output: Option<&Path>) -> Result<Output, CliError> {
    let f = generate_scenario(options).map_err(CliError::input)?;
    let mut out = Output::default();
    write_or_print(output, to_json(&f), &mut out)?;
    Ok(out)
}

/// `argus generate --plaza`: a random 3D plaza.
pub fn generate_plaza(options: &PlazaOptions, output: Option<&Path>) -> Result<Output, CliError> {
    let f = plaza(options).map_err(CliError::input)?;
    let mut out = Output::default();
    write_or_print(output, to_json(&f), &mut out)?;
    Ok(out)
}

/// `argus schema`: the JSON Schema of scenario files.
pub fn schema() -> Output {
    Output {
        stdout: file::scenario_schema(),
        ..Output::default()
    }
}

fn write_or_print(path: Option<&Path>, text: String, out: &mut Output) -> Result<(), CliError> {
    match path {
        Some(p) => write_file(p, &text),
        None => {
            out.stdout = text;
            Ok(())
        }
    }
}

/// Write `text` to `path` atomically (all of it or nothing).
fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    write_atomic(path, text.as_bytes()).map_err(|e| CliError {
        code: 2,
        message: format!("{}: cannot write: {e}", path.display()),
    })
}

/// Arguments of `argus simulate`.
#[derive(Debug, Clone)]
pub struct SimulateArgs {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Fleet size (overrides the scenario's).
    pub drones: Option<usize>,
    /// Routes: the simulated time limit; moving targets: how long the fleet watches, s.
    pub duration_s: Option<f64>,
    /// Moving targets: time between replans, s.
    pub replan_s: Option<f64>,
    /// Cruise speed (overrides the scenario's).
    pub speed_mps: Option<f64>,
    /// Seed of the routing search.
    pub seed: u64,
    /// Fly this plan instead of planning (static targets only).
    pub plan: Option<PathBuf>,
    /// The pose tolerance to plan for (overrides the scenario camera's).
    pub tolerance: Option<PoseTolerance>,
    /// GNSS error, σ per horizontal axis, m.
    pub gnss: Option<f64>,
    /// Mean wind east and north and the gusts' σ, m/s.
    pub wind: Option<[f64; 3]>,
    /// Seed of the GNSS error and gusts (overrides the scenario's).
    pub noise_seed: Option<u64>,
    /// Where to write the routed plan, if anywhere.
    pub output: Option<PathBuf>,
    /// Where the recording goes.
    pub recording: Option<(Sink, RecordOptions)>,
    /// Drones removed during the run: (index, time s).
    pub failures: Vec<(usize, f64)>,
    /// Also write the run as MCAP here.
    pub mcap: Option<PathBuf>,
}

/// Time limit of a run that flies routes, s.
pub const ROUTES_LIMIT_S: f64 = 3600.0;
/// Longest default watch of moving targets, s.
pub const WATCH_LIMIT_S: f64 = 600.0;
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
    positive("--duration", args.duration_s)?;
    positive("--replan", args.replan_s)?;
    positive("--speed", args.speed_mps)?;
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
    if let Some(v) = args.speed_mps {
        fleet.speed_mps = v;
    }
    if fleet.drones == 0 {
        return Err(CliError::input("--drones 0: at least one drone is needed"));
    }
    if let Some(&(k, _)) = args.failures.iter().find(|f| f.0 >= fleet.drones) {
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
    if !scenario.moving() && args.replan_s.is_some() {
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
        environment = Environment {
            gnss_sigma_m: sigma,
            gnss_vertical_sigma_m: sigma * 0.5,
            heading_sigma: Environment::gnss(sigma).heading_sigma,
            ..environment
        };
    }
    if let Some([x, y, gust]) = args.wind {
        environment.wind_mps = glam::DVec3::new(x, y, 0.0);
        environment.gust_sigma_mps = gust;
    }
    if let Some(seed) = args.noise_seed {
        environment.seed = seed;
    }
    let options = argus_sim::SimOptions {
        failures: args.failures.clone(),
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
fn mission_error(scenario: &Path, e: argus_sim::mission::MissionError) -> CliError {
    match e {
        argus_sim::mission::MissionError::Pad { .. } => {
            CliError::input(format!("{}: {e}", scenario.display()))
        }
        e => CliError::input(e),
    }
}

/// How long work runs before [`with_spinner`] shows that it is still running.
const SPINNER_AFTER: std::time::Duration = std::time::Duration::from_secs(2);

/// Run `work`; if it takes longer than [`SPINNER_AFTER`], a spinner on stderr says `message`
/// and the time so far until it ends (indicatif draws it only on a terminal, so pipes and
/// files see nothing).
fn with_spinner<T: Send>(message: &str, work: impl FnOnce() -> T + Send) -> T {
    let done = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|scope| {
        scope.spawn(|| {
            let started = Instant::now();
            while started.elapsed() < SPINNER_AFTER {
                if done.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
            let spinner = ProgressBar::new_spinner()
                .with_style(
                    ProgressStyle::with_template("{spinner} {msg}, {elapsed}")
                        .expect("valid template"),
                )
                .with_elapsed(started.elapsed());
            spinner.set_message(message.to_string());
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                spinner.tick();
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
            spinner.finish_and_clear();
        });
        let out = work();
        done.store(true, std::sync::atomic::Ordering::Relaxed);
        out
    })
}

/// A progress bar on stderr (indicatif draws it only on a terminal).
fn sim_bar(template: &str) -> ProgressBar {
    ProgressBar::new(1).with_style(
        ProgressStyle::with_template(template)
            .expect("valid template")
            .progress_chars("## "),
    )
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
            let passes = check(scenario, &plan).passed();
            (plan, Some(passes))
        }
        None => {
            // A drone flying on a GNSS estimate is wherever the error puts it: the cameras
            // keep their standoff from walls plus four standard deviations of it.
            let standoff = (options.environment.gnss_sigma_m > 0.0).then(|| {
                argus_3d::Options::default().standoff_m
                    + argus_sim::environment::GNSS_SIGMAS * options.environment.gnss_sigma_m
            });
            let (plan, ..) = run_planner(
                scenario,
                Planner::Auto,
                &PlanOptions::default(),
                standoff,
                false,
            )?;
            (plan, None)
        }
    };
    let routing = crate::fleet::route_plan(scenario, &mut plan, fleet, args.seed)?;
    let planned_ms = started.elapsed().as_secs_f64() * 1e3;
    let options = argus_sim::SimOptions {
        duration_s: args.duration_s.unwrap_or(ROUTES_LIMIT_S),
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
    if let Some(recording) = &args.recording {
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
        && report.collisions.is_empty()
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
        .duration_s
        .unwrap_or_else(|| scenario.tracks_end().clamp(1.0, WATCH_LIMIT_S));
    let replan_s = args.replan_s.unwrap_or(REPLAN_S);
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
    if let Some(recording) = &args.recording {
        let t0 = Instant::now();
        let rec = Recording::open(&recording.0, &scenario.name, recording.1)?;
        rec.scenario(scenario, None)?;
        rec.depot(fleet.depot)?;
        rec.watch(scenario, &report, &out.stderr)?;
        rec.finish()?;
        out.stderr.push_str(&recorded(&recording.0, t0));
    }
    finish_sim(args, scenario, &report, None, &mut out)?;
    out.code = if report.completed && report.collisions.is_empty() {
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

/// The end of a watch: coverage over time, replans and handovers, and what every run reports.
fn watch_summary(r: &argus_sim::SimReport, until_s: f64, wall_s: f64) -> String {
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
        "replans: {}; handovers: {handovers}\n",
        r.replans.len()
    ));
    text
}

/// The end of a run that flew routes: viewpoints, targets, position error at capture, energy
/// against the Table 2 estimate, and what every run reports.
fn sim_summary(s: &Scenario, plan: &Plan, r: &argus_sim::SimReport, wall_s: f64) -> String {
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
    for (k, e) in r.energy_j.iter().enumerate() {
        let table = plan.routes.get(k).map_or(0.0, |route| route.energy_j);
        text.push_str(&format!(
            "  d{}: {:.0} J simulated, {:.0} J by the Table 2 estimate\n",
            k + 1,
            e,
            table
        ));
    }
    text
}

/// What every run reports: simulated time and speed, collisions, tracking error, failures.
fn run_summary(r: &argus_sim::SimReport, wall_s: f64) -> String {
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
        "collisions: {}; tracking error in flight: {rms:.2} m RMS, {max:.2} m at most; energy: {:.0} J in all\n",
        r.collisions.len(),
        r.energy_j.iter().sum::<f64>()
    ));
    for e in r.events.iter().filter(|e| {
        matches!(
            e.kind,
            EventKind::Failure | EventKind::Reroute | EventKind::Collision
        )
    }) {
        let kind = if e.kind == EventKind::Collision {
            "COLLISION"
        } else {
            e.kind.name()
        };
        text.push_str(&format!("  {:.1} s {kind}: {}\n", e.t, e.text));
    }
    text
}
