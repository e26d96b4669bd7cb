//! The `argus` binary: parse flags, call [`argus_viewer::commands`], print, exit.

use argus_viewer::bench::{bench, BenchOptions};
use argus_viewer::commands::export::{self, ExportArgs};
use argus_viewer::commands::generate::{self, GenerateArgs};
use argus_viewer::commands::geojson::{self, ExportGeojsonArgs, ImportArgs};
use argus_viewer::commands::inspect::{self, PerturbArgs, VerifyArgs, ViewArgs};
use argus_viewer::commands::plan::{self, PlanArgs};
use argus_viewer::commands::route::{self, RouteArgs};
use argus_viewer::commands::simulate::{self, SimulateArgs};
use argus_viewer::{CliError, Output};
use clap::{Parser, Subcommand};
use std::io::Write;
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
    Plan(PlanArgs),
    /// Plan, route a fleet, and fly it in a physics simulation (rapier3d quadrotors); every
    /// shot is checked with the coverage predicate from the pose the drone actually had.
    /// When the scenario's targets move (`tracks`), the fleet watches them instead: it
    /// replans every --replan seconds on where they will be, pairs drones and configurations
    /// for the coverage they deliver less what the flight there costs, tracks locally in
    /// between, and reports the fraction of targets covered over time against a teleporting
    /// fleet's.
    #[command(
        after_help = "Examples:\n  argus simulate datasets/plaza-3d.json --drones 3 --rrd plaza-sim.rrd\n  argus plan datasets/plaza-3d.json --method slice-exact -o best.plan.json\n  argus simulate datasets/plaza-3d.json --plan best.plan.json --drones 3\n  argus simulate datasets/plaza-walk.json --replan 5 --rrd walk.rrd\n  rerun plaza-sim.rrd"
    )]
    Simulate(SimulateArgs),
    /// Record a scenario, and optionally a plan, for the Rerun viewer, without planning.
    #[command(
        after_help = "Example:\n  argus view datasets/courtyard.json courtyard.plan.json --rrd courtyard.rrd\n  rerun courtyard.rrd"
    )]
    View(ViewArgs),
    /// Check a plan: which camera covers each target, or which condition fails.
    #[command(
        after_help = "Exit status: 0 when every target not listed as uncoverable is covered and every\ncamera's `covers` list is true, 1 otherwise, 2 on bad input.\n\nExample:\n  argus verify datasets/courtyard.json courtyard.plan.json"
    )]
    Verify(VerifyArgs),
    /// How a plan fares when the drones miss their poses: every camera moved uniformly within
    /// a disk and turned uniformly within an angle, every target checked by the exact
    /// predicate (3D for 3D scenarios), over many trials; prints the mean and worst fraction of
    /// targets covered.
    #[command(
        after_help = "Example:\n  argus plan datasets/paper-large.json --tolerance 1.5,3 -o robust.plan.json\n  argus perturb datasets/paper-large.json robust.plan.json --error 1.5,3 --trials 1000"
    )]
    Perturb(PerturbArgs),
    /// Write a routed plan of a geo-referenced scenario as missions for real drones: one
    /// file per drone (QGroundControl .plan or QGC WPL) for PX4 or ArduPilot, with take-off,
    /// the climb-over transits, a waypoint per camera with its heading, gimbal pitch and one
    /// shot, and return to launch.
    #[command(
        after_help = "Example:\n  argus plan site.json --drones 2 --tolerance 1.5,3 -o site.plan.json\n  argus export site.json site.plan.json --format qgc-plan --firmware px4 -o missions/"
    )]
    Export(ExportArgs),
    /// Write a plan onto the map: its targets, obstacles, cameras (points with heading, tilt
    /// and the targets each covers) and routes as a GeoJSON FeatureCollection.
    #[command(
        after_help = "Example:\n  argus export-geojson datasets/field-sitl.json field.plan.json -o field.geojson"
    )]
    ExportGeojson(ExportGeojsonArgs),
    /// Make a scenario of a site drawn in a GIS tool: a GeoJSON FeatureCollection of targets
    /// (LineStrings, "role": "target") and obstacles (LineStrings, "role": "obstacle", and
    /// Polygons), in WGS84, turned into local metres about an origin.
    #[command(
        after_help = "Example:\n  argus import datasets/field-sitl.geojson --origin 47.397742,8.545594,488 --aov 100 --r-max 20 -o site.json"
    )]
    Import(ImportArgs),
    /// Write a random scenario as in the paper's simulation study (§7.2).
    #[command(after_help = "Example:\n  argus generate --targets 140 --seed 7 -o random-140.json")]
    Generate(GenerateArgs),
    /// Route a fleet over a TSPLIB instance (multiple travelling salesmen), to benchmark the
    /// router against published values.
    #[command(
        after_help = "Node 1 is the depot unless --depot says otherwise. Routes are printed with TSPLIB's\n1-based node numbers.\n\nExample:\n  argus route argus-mtsp/tests/data/eil51.tsp --drones 3 --objective min-max"
    )]
    Route(RouteArgs),
    /// Reproduce the paper's simulation study (§7.2): random scenarios sweeping the target
    /// count, r_max and the angle of view, planned by every method and verified; writes
    /// bench.csv and one SVG plot per sweep, prints mean drones and seconds as tables.
    #[command(
        after_help = "Example:\n  argus bench --out docs/results   (1 280 plans, about 40 s on 2 cores in a release build)"
    )]
    Bench(BenchOptions),
    /// Print the JSON Schema of scenario files.
    Schema,
}

fn run(cli: Cli) -> Result<Output, CliError> {
    match cli.command {
        Command::Plan(args) => plan::plan(&args),
        Command::Simulate(args) => simulate::simulate(&args),
        Command::View(args) => inspect::view(&args),
        Command::Verify(args) => inspect::verify(&args),
        Command::Perturb(args) => inspect::perturb(&args),
        Command::Export(args) => export::export(&args),
        Command::Import(args) => geojson::import(&args),
        Command::ExportGeojson(args) => geojson::export_geojson(&args),
        Command::Generate(args) => generate::generate(&args),
        Command::Route(args) => route::route(&args),
        Command::Bench(args) => bench(&args),
        Command::Schema => Ok(generate::schema()),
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
