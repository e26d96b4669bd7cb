//! The subcommands, as functions of their parsed arguments that return what to print and the
//! exit code: each command's flags are declared once, on its `clap::Args` struct beside it.

pub mod export;
pub mod generate;
pub mod geojson;
pub mod inspect;
mod parse;
pub mod plan;
mod progress;
pub mod route;
pub mod simulate;
mod summary;

use crate::recording::{Options as RecordOptions, Recording, Sink};
use crate::CliError;
use crate::Output;
use argus_3d::verify_any;
use argus_core::file::{write_atomic, Plan};
use argus_core::model::Fleet;
use argus_core::Scenario;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Where a Rerun recording goes (at most one of these).
#[derive(Debug, clap::Args)]
pub struct RecordArgs {
    /// Write a Rerun recording (.rrd) here; open it with `rerun FILE` (rerun-sdk 0.36.3).
    #[arg(long, value_name = "FILE", group = "sink")]
    pub rrd: Option<PathBuf>,
    /// Send the recording to a viewer started from the `rerun` binary on PATH.
    #[arg(long, group = "sink")]
    pub spawn: bool,
    /// Send the recording to a running viewer, e.g. rerun+http://127.0.0.1:9876/proxy.
    #[arg(long, value_name = "URL", group = "sink")]
    pub connect: Option<String>,
    /// Also draw each target's AOV circle.
    #[arg(long)]
    pub debug_geometry: bool,
}

impl RecordArgs {
    /// Where the recording goes and how, if anywhere; `simulation` for `argus simulate`.
    pub fn sink(&self, simulation: bool) -> Option<(Sink, RecordOptions)> {
        let options = RecordOptions {
            debug_geometry: self.debug_geometry,
            simulation,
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

/// Route `fleet`, flying in `environment`, over `plan`'s cameras ([`argus_sim::route_in`]),
/// and store the routes in the plan.
fn route_plan(
    scenario: &Scenario,
    plan: &mut Plan,
    fleet: &Fleet,
    environment: &argus_sim::Environment,
    seed: u64,
) -> Result<argus_sim::Routing, CliError> {
    let routing =
        argus_sim::route_in(scenario, plan, fleet, environment, seed).map_err(CliError::input)?;
    plan.routes = routing.routes.clone();
    Ok(routing)
}

/// Record `scenario` and `plan` (verified with [`verify_any`]), then what `extra` logs; the
/// one-line summary for stderr.
pub(crate) fn record(
    (sink, options): &(Sink, RecordOptions),
    scenario: &Scenario,
    plan: &Plan,
    depot: Option<glam::DVec3>,
    extra: impl FnOnce(&Recording) -> Result<(), CliError>,
) -> Result<String, CliError> {
    let t0 = Instant::now();
    let verification = verify_any(scenario, plan);
    let rec = Recording::open(sink, &scenario.name, *options)?;
    rec.scenario(scenario, Some(&verification))?;
    rec.plan(scenario, plan, &verification, depot)?;
    extra(&rec)?;
    rec.finish()?;
    Ok(recorded(sink, t0))
}

/// The summary line of a recording begun at `t0`.
pub(crate) fn recorded(sink: &Sink, t0: Instant) -> String {
    format!(
        "recording: {} in {:.1} ms\n",
        describe(sink),
        t0.elapsed().as_secs_f64() * 1e3
    )
}

/// The fleet's depot (the origin without a fleet section, as `argus plan --drones` assumes).
pub(crate) fn scenario_depot(s: &Scenario) -> glam::DVec3 {
    s.fleet
        .as_ref()
        .map_or_else(|| Fleet::with_drones(1).depot, |f| f.depot)
}

pub(crate) fn describe(sink: &Sink) -> String {
    match sink {
        Sink::File(p) => format!("wrote {}", p.display()),
        Sink::Spawn => "sent to a spawned viewer".into(),
        Sink::Connect(url) => format!("sent to {url}"),
    }
}

pub(crate) fn write_or_print(
    path: Option<&Path>,
    text: String,
    out: &mut Output,
) -> Result<(), CliError> {
    match path {
        Some(p) => write_file(p, &text),
        None => {
            out.stdout = text;
            Ok(())
        }
    }
}

/// Write `text` to `path` atomically (all of it or nothing).
pub(crate) fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    write_atomic(path, text.as_bytes()).map_err(|e| CliError {
        code: 2,
        message: format!("{}: cannot write: {e}", path.display()),
    })
}
