//! `argus generate` (random scenarios, as in the paper's simulation study, or 3D plazas) and
//! `argus schema`.

use super::write_or_print;
use crate::{CliError, Output};
use argus_3d::generate::{plaza, PlazaOptions};
use argus_core::file::{self, to_json};
use argus_core::generate::{generate as generate_scenario, GenerateOptions};
use std::path::PathBuf;

/// Arguments of `argus generate`.
#[derive(Debug, clap::Args)]
pub struct GenerateArgs {
    /// Number of targets (with --plaza: people) [required unless --plaza, which has 40].
    #[arg(long, value_name = "N", required_unless_present = "plaza")]
    pub targets: Option<usize>,
    /// A 3D plaza instead (as datasets/plaza-3d.json, which is --plaza --seed 1): buildings
    /// 10–30 m tall, low walls and kiosks, people 1.8 m tall in groups; --width is its side.
    #[arg(long)]
    pub plaza: bool,
    /// Random seed.
    #[arg(long, value_name = "S")]
    pub seed: u64,
    /// Area width, metres.
    #[arg(long, default_value_t = 100.0, value_name = "M")]
    pub width: f64,
    /// Area height, metres.
    #[arg(long, default_value_t = 100.0, value_name = "M")]
    pub height: f64,
    /// Width of every target, metres.
    #[arg(long, default_value_t = 1.0, value_name = "M")]
    pub target_width: f64,
    /// Camera angle of view, degrees [default: 100; with --plaza 90].
    #[arg(long, value_name = "DEG")]
    pub aov: Option<f64>,
    /// Camera range r_max, metres [default: 30; with --plaza 25].
    #[arg(long, value_name = "M")]
    pub r_max: Option<f64>,
    /// Number of random walls.
    #[arg(long, default_value_t = 0, value_name = "K")]
    pub obstacles: usize,
    /// With --plaza: every person walks (a seeded random walk at this speed, facing where
    /// they walk) for `argus simulate` to follow.
    #[arg(long, value_name = "M/S", requires = "plaza")]
    pub walk: Option<f64>,
    /// Write the scenario here instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `argus generate`: a random scenario file (with `--plaza`, a random 3D plaza).
pub fn generate(args: &GenerateArgs) -> Result<Output, CliError> {
    let f = if args.plaza {
        let d = PlazaOptions::default();
        plaza(&PlazaOptions {
            seed: args.seed,
            size: args.width,
            people: args.targets.unwrap_or(d.people),
            camera: (
                args.aov.unwrap_or(d.camera.0),
                d.camera.1,
                args.r_max.unwrap_or(d.camera.2),
            ),
            walk_mps: args.walk,
            ..d
        })
        .map_err(CliError::input)?
    } else {
        generate_scenario(&GenerateOptions {
            targets: args.targets.unwrap_or_default(),
            seed: args.seed,
            width: args.width,
            height: args.height,
            target_width: args.target_width,
            aov_deg: args.aov.unwrap_or(100.0),
            r_max: args.r_max.unwrap_or(30.0),
            obstacles: args.obstacles,
            ..GenerateOptions::default()
        })
        .map_err(CliError::input)?
    };
    let mut out = Output::default();
    write_or_print(args.output.as_deref(), to_json(&f), &mut out)?;
    Ok(out)
}

/// `argus schema`: the JSON Schema of scenario files.
pub fn schema() -> Output {
    Output {
        stdout: file::scenario_schema(),
        ..Output::default()
    }
}
