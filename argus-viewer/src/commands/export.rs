//! `argus export`: a routed, geo-referenced plan as one mission file per drone for PX4 or
//! ArduPilot ([`argus_sim::export`]).

use super::write_file;
use crate::{CliError, Output};
use argus_core::file::{read_plan, read_scenario};
use argus_sim::export::{missions, qgc_plan, wpl, Firmware};
use std::path::PathBuf;

/// Mission file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// QGroundControl's .plan (JSON): QGroundControl and MAVSDK import it.
    QgcPlan,
    /// QGC WPL 110 text (.waypoints): MAVProxy, Mission Planner and pymavlink read it.
    Wpl,
}

/// Arguments of `argus export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// Scenario file, with an origin (the WGS84 position of its (0, 0, 0)) and a fleet.
    pub scenario: PathBuf,
    /// Plan file with routes (argus plan SCENARIO --drones K -o PLAN).
    pub plan: PathBuf,
    /// File format.
    #[arg(long, value_enum, default_value = "qgc-plan")]
    pub format: Format,
    /// Autopilot the missions are written for: px4 or ardupilot.
    #[arg(long, default_value = "px4")]
    pub firmware: Firmware,
    /// Directory for the files, one per drone that flies: d1.plan, … (d1.waypoints, … for wpl);
    /// a drone that flies several sorties has one per sortie: d1-s1.plan, d1-s2.plan, …
    #[arg(short, long, value_name = "DIR")]
    pub output: PathBuf,
}

/// `argus export`: write every routed drone's mission; summarise on stderr.
pub fn export(args: &ExportArgs) -> Result<Output, CliError> {
    let scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    let plan = read_plan(&args.plan, &scenario).map_err(CliError::input)?;
    let missions = missions(&scenario, &plan, args.firmware)
        .map_err(|e| CliError::input(format!("{}: {e}", args.plan.display())))?;
    std::fs::create_dir_all(&args.output)
        .map_err(|e| CliError::input(format!("{}: cannot create: {e}", args.output.display())))?;
    let mut out = Output::default();
    for m in &missions {
        let (text, extension) = match args.format {
            Format::QgcPlan => (qgc_plan(m, args.firmware), "plan"),
            Format::Wpl => (wpl(m), "waypoints"),
        };
        let path = args.output.join(format!("{}.{extension}", m.name));
        write_file(&path, &text)?;
        out.stderr.push_str(&format!(
            "wrote {}: {} items, {} cameras\n",
            path.display(),
            m.items.len(),
            m.cameras.len()
        ));
    }
    if let Some(ceiling) = missions.iter().map(|m| m.ceiling_m).reduce(f64::min) {
        let inside = match args.format {
            Format::QgcPlan => "each .plan holds its geofence polygon",
            Format::Wpl => "WPL files hold no geofence",
        };
        out.stderr.push_str(&format!(
            "geofence: the airspace the simulation holds the fleet to ({inside}); its ceiling is {ceiling:.1} m above the pads: set PX4's GF_MAX_VER_DIST or ArduPilot's FENCE_ALT_MAX to it\n"
        ));
    }
    if plan.pose_tolerance().horizontal == 0.0 {
        out.stderr.push_str(&format!(
            "note: the plan has no positioning tolerance, so waypoints accept within {} m; a drone on GNSS misses its pose by more (plan with --tolerance M for the error it has)\n",
            argus_sim::export::DEFAULT_ACCEPTANCE_M
        ));
    }
    Ok(out)
}
