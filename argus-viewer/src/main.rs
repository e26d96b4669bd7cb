//! The `argus` binary: parse flags, call [`argus_viewer::commands`], print, exit.

use argus_3d::generate::PlazaOptions;
use argus_core::generate::GenerateOptions;
use argus_core::model::{Altitudes, PoseTolerance};
use argus_core::planner::Selector;
use argus_core::sweep::HeadingRule;
use argus_core::{Method, PlanOptions};
use argus_mtsp::{Distance, Objective, SolveOptions, StopBounds};
use argus_viewer::commands::{self, PlanArgs, Planner};
use argus_viewer::recording::{Options as RecordOptions, Sink};
use argus_viewer::route;
use argus_viewer::{CliError, Output};
use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Plan where camera drones must fly and look to fully cover oriented line segment targets.
#[derive(Debug, Parser)]
#[command(name = "argus", version, about, long_about = None)]
struct Cli {
    /// Worker threads for planning (default: one per core). Results do not depend on it.
    #[arg(long, global = true, value_name = "N")]
    threads: Option<usize>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Plan the fewest drones that fully cover every target of a scenario.
    #[command(
        after_help = "Example:\n  argus plan datasets/courtyard.json -o courtyard.plan.json"
    )]
    Plan {
        /// Scenario file (argus-scenario/1 JSON).
        scenario: PathBuf,
        /// Planner: bcpf (2D BCPF sampling), approx (2D comprehensive discretisation, the
        /// O(log n) approximation; small scenarios), exact (the optimum cover of approx's
        /// configurations, an integer program), grid (the 2D uniform grid baseline), point (the
        /// point-model baseline: its covers are claims, `argus verify` shows which are false),
        /// slice (3D: one 2D problem per flying altitude) or slice-exact (3D: the optimum cover
        /// of slice's configurations, an integer program) [default: slice when a target or
        /// obstacle has a height, else bcpf].
        #[arg(long, value_parser = parse_method)]
        method: Option<Planner>,
        /// 3D: flying altitudes MIN:MAX:STEP, metres, or a single altitude H (overrides the
        /// scenario's altitudes).
        #[arg(long, value_name = "MIN:MAX:STEP", value_parser = parse_altitudes)]
        altitudes: Option<Altitudes>,
        /// 3D: among configurations that cover the same targets, keep the one nearest this
        /// altitude [default: the scenario's, else the lowest].
        #[arg(long, value_name = "M")]
        preferred_altitude: Option<f64>,
        /// 3D: how far every camera stays from walls, roof edges and people, metres; a
        /// candidate closer is dropped (0 keeps them all, as the paper's point model does)
        /// [default: 1].
        #[arg(long, value_name = "M")]
        standoff: Option<f64>,
        /// Pose tolerance M[,DEG[,VM[,TILT]]]: every camera must cover its targets from every
        /// position within M metres horizontally (3D: and VM vertically) of its own, every
        /// heading within DEG degrees and every tilt within TILT degrees of its own (overrides
        /// the scenario camera's position_tolerance_m and the like) [default: the scenario's,
        /// else 0].
        #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]", value_parser = parse_tolerance)]
        tolerance: Option<PoseTolerance>,
        /// Grid baseline: grid spacing, metres (the paper uses 10, 5 and 2).
        #[arg(long, default_value_t = 5.0, value_name = "M")]
        eps: f64,
        /// Heading within each configuration's feasible arc: mid (middle), f1 (least total
        /// deviation from the targets' bearings) or finf (least largest deviation).
        #[arg(long, default_value = "f1", value_parser = parse_heading)]
        heading: HeadingRule,
        /// BCPF sampling (and the point model's range circles): angular step, radians.
        #[arg(long, default_value_t = 0.1, value_name = "RAD")]
        eps_a: f64,
        /// BCPF sampling: radial step between inward layers, metres [default: r_max, the
        /// boundary only].
        #[arg(long, value_name = "M")]
        eps_r: Option<f64>,
        /// Write the plan here instead of standard output.
        #[arg(short, long, value_name = "PLAN")]
        output: Option<PathBuf>,
        /// Record the planning time in stats.seconds (the file then differs run to run).
        #[arg(long)]
        timings: bool,
        /// exact, slice-exact: stop the integer program after S seconds; the plan then says
        /// whether it is proven optimal (stats.optimal) [default: no limit].
        #[arg(long, value_name = "S")]
        time_limit: Option<f64>,
        /// How the cameras are chosen from the configurations: near-optimal (Lagrangian
        /// relaxation and local search from greedy, with a lower bound on the fewest cameras:
        /// stats.lower_bound, stats.optimal), greedy (the paper's §6.3) or exact (the integer
        /// program, as --method exact and slice-exact do, over this method's configurations).
        #[arg(long, default_value = "near-optimal", value_parser = parse_selection)]
        selection: Selector,
        /// Also write the configurations the cameras were selected from, as JSON
        /// ({"targets": [...], "configurations": [{"position", "heading_deg", "covers"}]}).
        #[arg(long, value_name = "FILE")]
        dump_set_system: Option<PathBuf>,
        /// Route this many drones over the planned cameras (overrides the scenario's
        /// fleet.drones; without a fleet section the depot is the origin).
        #[arg(long, value_name = "K")]
        drones: Option<usize>,
        /// Routing objective: min-max, min-sum or energy [default: the scenario's, else
        /// min-max].
        #[arg(long, value_name = "OBJECTIVE")]
        objective: Option<String>,
        /// Seed of the routing search.
        #[arg(long, default_value_t = 1, value_name = "N")]
        seed: u64,
        #[command(flatten)]
        record: RecordArgs,
    },
    /// Plan, route a fleet, and fly it in a physics simulation (rapier3d quadrotors); every
    /// shot is checked with the coverage predicate from the pose the drone actually had.
    /// When the scenario's targets move (`tracks`), the fleet watches them instead: it
    /// replans every --replan seconds on where they are, hands configurations over to the
    /// drones with the least travel (Hungarian assignment), tracks locally in between, and
    /// reports the fraction of targets covered over time.
    #[command(
        after_help = "Examples:\n  argus simulate datasets/plaza-3d.json --drones 3 --rrd plaza-sim.rrd\n  argus plan datasets/plaza-3d.json --method slice-exact -o best.plan.json\n  argus simulate datasets/plaza-3d.json --plan best.plan.json --drones 3\n  argus simulate datasets/plaza-walk.json --replan 5 --rrd walk.rrd\n  rerun plaza-sim.rrd"
    )]
    Simulate {
        /// Scenario file (argus-scenario/1 JSON).
        scenario: PathBuf,
        /// Drones in the fleet (overrides the scenario's fleet.drones) [default: the
        /// scenario's, else 3].
        #[arg(long, value_name = "K")]
        drones: Option<usize>,
        /// Routes: stop after this much simulated time [default: 3600]. Moving targets: watch
        /// this long, then fly home [default: until the last target stops, at most 600];
        /// seconds.
        #[arg(long, value_name = "S")]
        duration: Option<f64>,
        /// Moving targets: replan every S seconds on where the targets are [default: 5].
        #[arg(long, value_name = "S")]
        replan: Option<f64>,
        /// Cruise speed, m/s [default: the scenario's fleet.speed_mps, else 1, the speed of
        /// the paper's Table 2 energy figures].
        #[arg(long, value_name = "M/S")]
        speed: Option<f64>,
        /// Seed of the routing search.
        #[arg(long, default_value_t = 1, value_name = "N")]
        seed: u64,
        /// Fly this plan (argus-plan/1, e.g. from `argus plan --method slice-exact` or
        /// `--standoff`) instead of planning with the defaults; its cameras are routed anew for
        /// this fleet. A plan that fails `argus verify` is flown all the same and makes the exit
        /// status 1. Not with moving targets.
        #[arg(long, value_name = "PLAN")]
        plan: Option<PathBuf>,
        /// GNSS error: each drone's position estimate wanders with standard deviation SIGMA
        /// metres per horizontal axis (half of it vertically) over a minute's correlation
        /// time, its heading estimate with 1°; the drones fly on the estimate, shots are
        /// checked from where they really are [default: the scenario's fleet.environment,
        /// else a perfect estimate].
        #[arg(long, value_name = "SIGMA")]
        gnss: Option<f64>,
        /// Wind VX,VY[,GUST]: the mean wind towards east and north, m/s, and the gusts'
        /// standard deviation per axis (correlation time 3 s) [default: the scenario's
        /// fleet.environment, else still air].
        #[arg(long, value_name = "VX,VY[,GUST]", value_parser = parse_wind)]
        wind: Option<[f64; 3]>,
        /// Seed of the GNSS error and the gusts [default: the scenario's
        /// fleet.environment.seed, else 0].
        #[arg(long, value_name = "N")]
        noise_seed: Option<u64>,
        /// Plan for this pose tolerance M[,DEG[,VM[,TILT]]] (see `argus plan --tolerance`).
        #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]", value_parser = parse_tolerance)]
        tolerance: Option<PoseTolerance>,
        /// Routes: write the plan, with its routes, here too (moving targets have no one plan).
        #[arg(short, long, value_name = "PLAN")]
        output: Option<PathBuf>,
        /// Remove drone ID (d1, d2, …) at T seconds; the others take over the viewpoints it
        /// has not captured (moving targets: a replan at once hands its targets over).
        /// Repeatable.
        #[arg(long = "fail-drone", value_name = "ID@T", value_parser = parse_failure)]
        fail_drone: Vec<(usize, f64)>,
        /// Also write the run as MCAP with Foxglove schemas (FrameTransform per drone and
        /// target, SceneUpdate for the geometry, Log for events); Foxglove and Rerun open it.
        #[arg(long, value_name = "FILE")]
        mcap: Option<PathBuf>,
        #[command(flatten)]
        record: RecordArgs,
    },
    /// Record a scenario, and optionally a plan, for the Rerun viewer, without planning.
    #[command(
        after_help = "Example:\n  argus view datasets/courtyard.json courtyard.plan.json --rrd courtyard.rrd\n  rerun courtyard.rrd"
    )]
    View {
        /// Scenario file.
        scenario: PathBuf,
        /// Plan file to draw with it.
        plan: Option<PathBuf>,
        #[command(flatten)]
        record: RecordArgs,
    },
    /// Check a plan: which camera covers each target, or which condition fails.
    #[command(
        after_help = "Exit status: 0 when every target not listed as uncoverable is covered and every\ncamera's `covers` list is true, 1 otherwise, 2 on bad input.\n\nExample:\n  argus verify datasets/courtyard.json courtyard.plan.json"
    )]
    Verify {
        /// Scenario file.
        scenario: PathBuf,
        /// Plan file (argus-plan/1 JSON).
        plan: PathBuf,
        /// Check at this pose tolerance M[,DEG[,VM[,TILT]]] instead of the one the plan
        /// records: every claimed cover must hold from every position within M metres (and VM
        /// vertically) and every heading within DEG degrees (tilt within TILT) of the camera's
        /// [default: the plan's tolerance, else 0].
        #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]", value_parser = parse_tolerance)]
        tolerance: Option<PoseTolerance>,
    },
    /// How a plan fares when the drones miss their poses: every camera moved uniformly within
    /// a disk and turned uniformly within an angle, every target checked by the exact
    /// predicate (3D for 3D scenarios), over many trials; prints the mean and worst fraction of
    /// targets covered.
    #[command(
        after_help = "Example:\n  argus plan datasets/paper-large.json --tolerance 1.5,3 -o robust.plan.json\n  argus perturb datasets/paper-large.json robust.plan.json --error 1.5,3 --trials 1000"
    )]
    Perturb {
        /// Scenario file.
        scenario: PathBuf,
        /// Plan file (argus-plan/1 JSON).
        plan: PathBuf,
        /// The error M[,DEG[,VM[,TILT]]]: each camera anywhere within M metres horizontally
        /// (3D: VM vertically), DEG degrees of heading and TILT of tilt of its planned pose.
        #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]", value_parser = parse_tolerance)]
        error: PoseTolerance,
        /// Trials.
        #[arg(long, default_value_t = 1000, value_name = "N")]
        trials: usize,
        /// Seed of the errors.
        #[arg(long, default_value_t = 1, value_name = "N")]
        seed: u64,
    },
    /// Write a random scenario as in the paper's simulation study (§7.2).
    #[command(after_help = "Example:\n  argus generate --targets 140 --seed 7 -o random-140.json")]
    Generate {
        /// Number of targets (with --plaza: people) [required unless --plaza, which has 40].
        #[arg(long, value_name = "N", required_unless_present = "plaza")]
        targets: Option<usize>,
        /// A 3D plaza instead (as datasets/plaza-3d.json, which is --plaza --seed 1): buildings
        /// 10–30 m tall, low walls and kiosks, people 1.8 m tall in groups; --width is its side.
        #[arg(long)]
        plaza: bool,
        /// Random seed.
        #[arg(long, value_name = "S")]
        seed: u64,
        /// Area width, metres.
        #[arg(long, default_value_t = 100.0, value_name = "M")]
        width: f64,
        /// Area height, metres.
        #[arg(long, default_value_t = 100.0, value_name = "M")]
        height: f64,
        /// Width of every target, metres.
        #[arg(long, default_value_t = 1.0, value_name = "M")]
        target_width: f64,
        /// Camera angle of view, degrees [default: 100; with --plaza 90].
        #[arg(long, value_name = "DEG")]
        aov: Option<f64>,
        /// Camera range r_max, metres [default: 30; with --plaza 25].
        #[arg(long, value_name = "M")]
        r_max: Option<f64>,
        /// Number of random walls.
        #[arg(long, default_value_t = 0, value_name = "K")]
        obstacles: usize,
        /// With --plaza: every person walks (a seeded random walk at this speed, facing where
        /// they walk) for `argus simulate` to follow.
        #[arg(long, value_name = "M/S", requires = "plaza")]
        walk: Option<f64>,
        /// Write the scenario here instead of standard output.
        #[arg(short, long, value_name = "FILE")]
        output: Option<PathBuf>,
    },
    /// Route a fleet over a TSPLIB instance (multiple travelling salesmen), to benchmark the
    /// router against published values.
    #[command(
        after_help = "Node 1 is the depot unless --depot says otherwise. Routes are printed with TSPLIB's\n1-based node numbers.\n\nExample:\n  argus route argus-mtsp/tests/data/eil51.tsp --drones 3 --objective min-max"
    )]
    Route {
        /// The TSPLIB .tsp file (EUC_2D, CEIL_2D, ATT or GEO, with NODE_COORD_SECTION).
        instance: PathBuf,
        /// Number of drones (salesmen).
        #[arg(long, default_value_t = 1, value_name = "M")]
        drones: usize,
        /// What to minimise: min-max (longest route), min-sum (total length).
        #[arg(long, default_value = "min-max", value_parser = parse_objective)]
        objective: Objective,
        /// The depot's node number.
        #[arg(long, default_value_t = 1, value_name = "NODE")]
        depot: usize,
        /// Every drone visits at least this many nodes.
        #[arg(long, default_value_t = 0, value_name = "A")]
        min_stops: usize,
        /// No drone visits more than this many nodes [default: no limit].
        #[arg(long, value_name = "B")]
        max_stops: Option<usize>,
        /// Stop searching after this many seconds.
        #[arg(long, default_value_t = 10.0, value_name = "S")]
        time_limit: f64,
        /// Ruin-and-recreate iterations at most.
        #[arg(long, default_value_t = 1_000_000, value_name = "N")]
        iterations: usize,
        /// Stop when the best routing has not improved for this many iterations.
        #[arg(long, default_value_t = 20_000, value_name = "N")]
        patience: usize,
        /// Random seed of the search.
        #[arg(long, default_value_t = 1, value_name = "N")]
        seed: u64,
        /// Distances: real (floating point, as the mTSPLib min-max tables) or rounded
        /// (TSPLIB's integer rule, as TSPLIB optima).
        #[arg(long, default_value = "real", value_parser = parse_distance)]
        distance: Distance,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Reproduce the paper's simulation study (§7.2): random scenarios sweeping the target
    /// count, r_max and the angle of view, planned by every method and verified; writes
    /// bench.csv and one SVG plot per sweep, prints mean drones and seconds as tables.
    #[command(
        after_help = "Example:\n  argus bench --out docs/results   (1 280 plans, about 40 s on 2 cores in a release build)"
    )]
    Bench {
        /// Directory for bench.csv, targets.svg, r_max.svg and aov.svg.
        #[arg(long, default_value = "bench", value_name = "DIR")]
        out: PathBuf,
        /// Random scenarios per point (the paper: 10).
        #[arg(long, default_value_t = 10, value_name = "N")]
        seeds: u64,
        /// Two values per sweep and four methods (approx, exact, bcpf-0.1, grid-10): a smoke
        /// run.
        #[arg(long)]
        quick: bool,
    },
    /// Print the JSON Schema of scenario files.
    Schema,
}

fn parse_objective(s: &str) -> Result<Objective, String> {
    s.parse()
}

fn parse_distance(s: &str) -> Result<Distance, String> {
    match s {
        "real" => Ok(Distance::Real),
        "rounded" => Ok(Distance::Rounded),
        other => Err(format!(
            "unknown distance \"{other}\"; expected real or rounded"
        )),
    }
}

/// Where a Rerun recording goes (at most one of these).
#[derive(Debug, clap::Args)]
struct RecordArgs {
    /// Write a Rerun recording (.rrd) here; open it with `rerun FILE` (rerun-sdk 0.36.3).
    #[arg(long, value_name = "FILE", group = "sink")]
    rrd: Option<PathBuf>,
    /// Send the recording to a viewer started from the `rerun` binary on PATH.
    #[arg(long, group = "sink")]
    spawn: bool,
    /// Send the recording to a running viewer, e.g. rerun+http://127.0.0.1:9876/proxy.
    #[arg(long, value_name = "URL", group = "sink")]
    connect: Option<String>,
    /// Also draw each target's AOV circle.
    #[arg(long)]
    debug_geometry: bool,
}

impl RecordArgs {
    fn sink(&self) -> Option<(Sink, RecordOptions)> {
        let options = RecordOptions {
            debug_geometry: self.debug_geometry,
            simulation: false,
        };
        let sink = match (&self.rrd, self.spawn, &self.connect) {
            (Some(p), _, _) => Sink::File(p.clone()),
            (_, true, _) => Sink::Spawn,
            (_, _, Some(url)) => Sink::Connect(url.clone()),
            _ => return None,
        };
        Some((sink, options))
    }
}

fn parse_wind(s: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| format!("\"{x}\" is not a number"))
        })
        .collect::<Result<_, _>>()?;
    match v[..] {
        [x, y] | [x, y, _] if !(x.is_finite() && y.is_finite()) => {
            Err("the wind must be finite".into())
        }
        [_, _, g] if !(g.is_finite() && g >= 0.0) => Err(format!(
            "the gusts' standard deviation is {g}, must not be negative"
        )),
        [x, y] => Ok([x, y, 0.0]),
        [x, y, g] => Ok([x, y, g]),
        _ => Err(format!("\"{s}\": expected VX,VY or VX,VY,GUST (m/s)")),
    }
}

fn parse_tolerance(s: &str) -> Result<PoseTolerance, String> {
    s.parse()
        .map_err(|e: argus_core::model::ParseToleranceError| e.to_string())
}

fn parse_heading(s: &str) -> Result<HeadingRule, String> {
    s.parse()
}

fn parse_selection(s: &str) -> Result<Selector, String> {
    match s {
        "near-optimal" => Ok(Selector::NearOptimal),
        "greedy" => Ok(Selector::Greedy),
        // The time limit is --time-limit's, set by the planner.
        "exact" => Ok(Selector::Exact { time_limit: None }),
        other => Err(format!(
            "unknown selection \"{other}\"; expected one of: near-optimal, greedy, exact"
        )),
    }
}

fn parse_method(s: &str) -> Result<Planner, String> {
    match s {
        "slice" => Ok(Planner::Slice { exact: false }),
        "slice-exact" => Ok(Planner::Slice { exact: true }),
        other => other.parse::<Method>().map(Planner::Flat).map_err(|_| {
            format!("unknown method \"{other}\"; expected one of: bcpf, approx, exact, grid, point, slice, slice-exact")
        }),
    }
}

fn parse_failure(s: &str) -> Result<(usize, f64), String> {
    let bad = || format!("{s}: expected ID@T, e.g. d2@30 (drone d2 at 30 s)");
    let (id, t) = s.split_once('@').ok_or_else(bad)?;
    let k: usize = id
        .strip_prefix('d')
        .and_then(|k| k.parse().ok())
        .ok_or_else(bad)?;
    let t: f64 = t.parse().map_err(|_| bad())?;
    if k == 0 || !(t >= 0.0 && t.is_finite()) {
        return Err(bad());
    }
    Ok((k - 1, t))
}

fn parse_altitudes(s: &str) -> Result<Altitudes, String> {
    let parts: Vec<f64> = s
        .split(':')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("\"{v}\" is not a number"))
        })
        .collect::<Result<_, _>>()?;
    let (min, max, step) = match parts[..] {
        [h] => (h, h, 1.0),
        [min, max, step] => (min, max, step),
        _ => return Err("expected MIN:MAX:STEP or a single altitude".into()),
    };
    let ok = [min, max, step].iter().all(|v| v.is_finite())
        && min >= 0.0
        && max >= min
        && step > 0.0
        && (max - min) / step <= 1000.0;
    if !ok {
        return Err(format!(
            "{s}: expected 0 ≤ MIN ≤ MAX, STEP > 0 and at most 1000 altitudes"
        ));
    }
    Ok(Altitudes {
        min,
        max,
        step,
        preferred: None,
    })
}

fn run(cli: Cli) -> Result<Output, CliError> {
    match cli.command {
        Command::Plan {
            scenario,
            method,
            altitudes,
            preferred_altitude,
            standoff,
            tolerance,
            eps,
            heading,
            eps_a,
            eps_r,
            output,
            timings,
            time_limit,
            selection,
            dump_set_system,
            drones,
            objective,
            seed,
            record,
        } => commands::plan(&PlanArgs {
            scenario,
            planner: method.unwrap_or(Planner::Auto),
            altitudes,
            preferred_altitude,
            standoff,
            tolerance,
            options: PlanOptions {
                method: Method::Bcpf,
                eps_a,
                eps_r,
                grid_eps: eps,
                heading,
                timings,
                time_limit,
                selector: selection,
            },
            output,
            dump_set_system,
            drones,
            objective,
            seed,
            recording: record.sink(),
        }),
        Command::View {
            scenario,
            plan,
            record,
        } => match record.sink() {
            Some((sink, options)) => commands::view(&scenario, plan.as_deref(), &sink, options),
            None => Err(CliError::input(
                "argus view needs --rrd FILE, --spawn or --connect URL",
            )),
        },
        Command::Verify {
            scenario,
            plan,
            tolerance,
        } => commands::verify(&scenario, &plan, tolerance),
        Command::Perturb {
            scenario,
            plan,
            error,
            trials,
            seed,
        } => commands::perturb(&scenario, &plan, error, trials, seed),
        Command::Simulate {
            scenario,
            drones,
            duration,
            replan,
            speed,
            seed,
            plan,
            gnss,
            wind,
            noise_seed,
            tolerance,
            output,
            fail_drone,
            mcap,
            record,
        } => commands::simulate(&commands::SimulateArgs {
            plan,
            tolerance,
            gnss,
            wind,
            noise_seed,
            failures: fail_drone,
            mcap,
            scenario,
            drones,
            duration_s: duration,
            replan_s: replan,
            speed_mps: speed,
            seed,
            output,
            recording: record.sink().map(|(sink, o)| {
                (
                    sink,
                    RecordOptions {
                        simulation: true,
                        ..o
                    },
                )
            }),
        }),
        Command::Generate {
            targets,
            plaza: true,
            seed,
            width,
            aov,
            r_max,
            output,
            walk,
            ..
        } => {
            let d = PlazaOptions::default();
            let options = PlazaOptions {
                seed,
                size: width,
                people: targets.unwrap_or(d.people),
                camera: (
                    aov.unwrap_or(d.camera.0),
                    d.camera.1,
                    r_max.unwrap_or(d.camera.2),
                ),
                walk_mps: walk,
                ..d
            };
            commands::generate_plaza(&options, output.as_deref())
        }
        Command::Generate {
            targets,
            seed,
            width,
            height,
            target_width,
            aov,
            r_max,
            obstacles,
            output,
            ..
        } => commands::generate(
            &GenerateOptions {
                targets: targets.unwrap_or_default(),
                seed,
                width,
                height,
                target_width,
                aov_deg: aov.unwrap_or(100.0),
                r_max: r_max.unwrap_or(30.0),
                obstacles,
                ..GenerateOptions::default()
            },
            output.as_deref(),
        ),
        Command::Route {
            instance,
            drones,
            objective,
            depot,
            min_stops,
            max_stops,
            time_limit,
            iterations,
            patience,
            seed,
            distance,
            json,
        } => route::route(&route::RouteArgs {
            instance,
            drones,
            objective,
            depot,
            bounds: StopBounds {
                min_stops,
                max_stops: max_stops.unwrap_or(usize::MAX),
            },
            options: SolveOptions {
                seed,
                iterations,
                patience,
                time_limit: route::seconds(time_limit),
                target: None,
            },
            distance,
            json,
        }),
        Command::Bench { out, seeds, quick } => {
            argus_viewer::bench::bench(&argus_viewer::bench::BenchOptions { seeds, out, quick })
        }
        Command::Schema => Ok(commands::schema()),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.threads {
        Some(n) => match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
            Ok(pool) => pool.install(|| run(cli)),
            Err(e) => Err(CliError::input(format!("--threads {n}: {e}"))),
        },
        None => run(cli),
    };
    match result {
        Ok(out) => {
            let _ = std::io::stdout().write_all(out.stdout.as_bytes());
            let _ = std::io::stderr().write_all(out.stderr.as_bytes());
            ExitCode::from(out.code)
        }
        Err(e) => {
            eprintln!("error: {}", e.message.replace('\n', "\nerror: "));
            ExitCode::from(e.code)
        }
    }
}
