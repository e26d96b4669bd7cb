//! `argus import` (a GeoJSON site drawn in a GIS tool → a scenario) and `argus export-geojson`
//! (a plan → GeoJSON, to see it on a map).

use super::parse::parse_origin;
use super::write_or_print;
use crate::{CliError, Output};
use argus_core::file::{
    import_geojson, plan_to_geojson, read_plan, read_scenario, to_json, CameraSpec, ImportOptions,
    InputError,
};
use argus_core::geo::Geodetic;
use std::path::PathBuf;

/// Arguments of `argus import`.
#[derive(Debug, clap::Args)]
pub struct ImportArgs {
    /// GeoJSON FeatureCollection (RFC 7946, WGS84): LineStrings with "role": "target" (two
    /// positions, "id", "facing" left/right or a compass bearing, optional "height", "base",
    /// "feature_width") and "role": "obstacle", Polygons as closed obstacles ("id", optional
    /// "height").
    pub geojson: PathBuf,
    /// The local frame's origin LAT,LON,ALT (degrees, degrees, metres) [default: the mean of
    /// every position, altitude 0].
    #[arg(long, value_name = "LAT,LON,ALT", value_parser = parse_origin)]
    pub origin: Option<Geodetic>,
    /// Camera angle of view, degrees.
    #[arg(long, default_value_t = 90.0, value_name = "DEG")]
    pub aov: f64,
    /// Camera range r_max, metres.
    #[arg(long, default_value_t = 20.0, value_name = "M")]
    pub r_max: f64,
    /// Camera range r_min, metres.
    #[arg(long, default_value_t = 0.0, value_name = "M")]
    pub r_min: f64,
    /// Largest angle between a target's facing and the sightline, degrees (φ).
    #[arg(long, default_value_t = 90.0, value_name = "DEG")]
    pub max_view_angle: f64,
    /// Scenario name [default: the file's stem].
    #[arg(long)]
    pub name: Option<String>,
    /// Write the scenario here instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `argus import`: the scenario of a GeoJSON site, checked by every rule of scenario files.
pub fn import(args: &ImportArgs) -> Result<Output, CliError> {
    let file = args.geojson.display().to_string();
    let text = std::fs::read_to_string(&args.geojson).map_err(|source| {
        CliError::input(InputError::Io {
            file: file.clone(),
            source,
        })
    })?;
    let options = ImportOptions {
        camera: CameraSpec {
            r_min: args.r_min,
            max_view_angle_deg: args.max_view_angle,
            ..CameraSpec::new(args.aov, args.r_max)
        },
        origin: args.origin,
        name: args.name.clone(),
    };
    let scenario = import_geojson(&text, &file, &options).map_err(CliError::input)?;
    let origin = scenario.origin.expect("imports are geo-referenced");
    let mut out = Output {
        stderr: format!(
            "{file}: {} targets, {} obstacles; origin {}, {}, {} m\n",
            scenario.targets.len(),
            scenario.obstacles.len(),
            origin.lat_deg,
            origin.lon_deg,
            origin.alt_m
        ),
        ..Output::default()
    };
    write_or_print(args.output.as_deref(), to_json(&scenario), &mut out)?;
    Ok(out)
}

/// Arguments of `argus export-geojson`.
#[derive(Debug, clap::Args)]
pub struct ExportGeojsonArgs {
    /// Scenario file, with an origin.
    pub scenario: PathBuf,
    /// Plan file.
    pub plan: PathBuf,
    /// Write the GeoJSON here instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `argus export-geojson`: targets, obstacles, cameras and routes as a GeoJSON
/// FeatureCollection.
pub fn export_geojson(args: &ExportGeojsonArgs) -> Result<Output, CliError> {
    let scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    let plan = read_plan(&args.plan, &scenario).map_err(CliError::input)?;
    // 2D cameras fly at the fleet's altitude.
    let altitude = scenario.fleet.as_ref().map_or(0.0, |f| f.altitude);
    let text = plan_to_geojson(&scenario, &plan, altitude)
        .map_err(|e| CliError::input(format!("{}: {e}", args.plan.display())))?;
    let mut out = Output::default();
    write_or_print(args.output.as_deref(), text, &mut out)?;
    Ok(out)
}
