//! Rerun recordings of scenarios, planner internals and plans.
//!
//! [`Recording::open`] picks the sink (a `.rrd` file written atomically, a spawned viewer, or a
//! running viewer at a gRPC URL) and sends the blueprint; [`Recording::scenario`],
//! [`Recording::planner`], [`Recording::plan`] and [`Recording::simulation`] log the parts. Entity paths are in [`paths`].
//! Everything is in the scenario's ENU frame, metres, z up; 2D scenes lie in z = 0.

pub mod paths;
mod plan;
mod planner;
mod scene;
mod sim;
mod style;

pub use sim::SIM_TIME;

use crate::CliError;
use std::path::{Path, PathBuf};

/// Where a recording goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Sink {
    /// A `.rrd` file.
    File(PathBuf),
    /// A viewer spawned from the `rerun` binary on PATH.
    Spawn,
    /// A running viewer, e.g. `rerun+http://127.0.0.1:9876/proxy`.
    Connect(String),
}

/// What to draw besides the scene and the plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Options {
    /// Also draw each target's AOV circle.
    pub debug_geometry: bool,
    /// Lay the viewer out for a simulation run (drone time series, event log, `sim_time`).
    pub simulation: bool,
}

/// An open recording.
pub struct Recording {
    rec: rerun::RecordingStream,
    /// For a file sink: the temporary file and the final path.
    file: Option<(PathBuf, PathBuf)>,
    options: Options,
}

impl Recording {
    /// Open a recording named after the scenario, with the Argus blueprint.
    pub fn open(sink: &Sink, name: &str, options: Options) -> Result<Recording, CliError> {
        let builder = rerun::RecordingStreamBuilder::new("argus")
            .recording_name(name)
            .with_blueprint(style::blueprint(options.simulation));
        let fail = |what: &str, e: &dyn std::fmt::Display| CliError {
            code: 2,
            message: format!("{what}: {e}"),
        };
        let (rec, file) = match sink {
            Sink::File(path) => {
                let tmp = temporary_beside(path);
                let rec = builder
                    .save(&tmp)
                    .map_err(|e| fail(&path.display().to_string(), &e))?;
                (rec, Some((tmp, path.clone())))
            }
            Sink::Spawn => (builder.spawn().map_err(|e| fail("--spawn", &e))?, None),
            Sink::Connect(url) => (
                builder
                    .connect_grpc_opts(url.clone())
                    .map_err(|e| fail(&format!("--connect {url}"), &e))?,
                None,
            ),
        };
        let r = Recording { rec, file, options };
        r.rec
            .log_static(paths::WORLD, &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())
            .map_err(|e| fail("recording", &e))?;
        Ok(r)
    }

    /// The stream, for logging.
    pub(crate) fn stream(&self) -> &rerun::RecordingStream {
        &self.rec
    }

    /// Drawing options.
    pub(crate) fn options(&self) -> Options {
        self.options
    }

    /// Flush, close and (for a file) move the recording into place.
    pub fn finish(self) -> Result<(), CliError> {
        let Recording { rec, file, .. } = self;
        rec.flush_blocking().map_err(|e| CliError {
            code: 2,
            message: format!("recording: {e}"),
        })?;
        drop(rec);
        if let Some((tmp, path)) = file {
            std::fs::rename(&tmp, &path).map_err(|e| {
                let _ = std::fs::remove_file(&tmp);
                CliError {
                    code: 2,
                    message: format!("{}: cannot write: {e}", path.display()),
                }
            })?;
        }
        Ok(())
    }
}

/// Log errors are unexpected (the sinks buffer); report them as failures of the recording.
pub(crate) fn log_err(e: rerun::RecordingStreamError) -> CliError {
    CliError {
        code: 2,
        message: format!("recording: {e}"),
    }
}

fn temporary_beside(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "recording.rrd".into());
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    let tmp = format!(".{name}.{}.tmp", std::process::id());
    match dir {
        Some(d) => d.join(tmp),
        None => PathBuf::from(tmp),
    }
}
