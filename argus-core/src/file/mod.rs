//! Scenario and plan files: the JSON formats (docs/formats.md), reading with precise errors,
//! validation, and atomic writing.
//!
//! Reading goes text → JSON value (syntax errors carry line:column) → `format` check → typed
//! file struct (type errors and unknown fields carry a JSON path) → semantic validation (every
//! problem found, each with its JSON path). Nothing is planned from a file that failed.

mod check_plan;
mod error;
mod geojson;
mod plan_file;
mod problems;
mod scenario_file;
mod set_system;
mod validate;
mod validate_camera;
mod validate_fleet;
mod validate_tracks;

pub use check_plan::check_plan;
pub use error::{InputError, Problem};
pub use geojson::{import_geojson, plan_to_geojson, ImportOptions, NoOrigin};
pub use plan_file::{
    by_drone, route_names, Plan, PlanTolerance, PlannedCamera, Position, Route, Stats, Uncoverable,
    PLAN_FORMAT,
};
pub use scenario_file::{
    scenario_schema, AltitudesSpec, CameraSpec, EnvironmentSpec, FleetSpec, ObstacleSpec,
    RandomWalkSpec, ScenarioFile, TargetSpec, TrackSpec, VehicleSpec, WaypointSpec,
    FLEET_OBJECTIVES, SCENARIO_FORMAT,
};
pub use set_system::{SetConfiguration, SetSystem};
pub use validate::validate_scenario;

use crate::model::Scenario;
use serde::de::DeserializeOwned;
use std::path::Path;

/// Read, parse and validate a scenario file.
pub fn read_scenario(path: &Path) -> Result<Scenario, InputError> {
    let text = read_text(path)?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    parse_scenario(&text, &path.display().to_string(), &stem)
}

/// Parse and validate scenario JSON; `file` names it in errors, `default_name` is used when
/// the file has no `name`.
///
/// ```
/// let json = r#"{"format": "argus-scenario/1", "name": "one",
///   "camera": {"aov_deg": 75, "r_max": 2},
///   "targets": [{"id": "t1", "a": [0, 0], "b": [0.4, 0]}]}"#;
/// let s = argus_core::file::parse_scenario(json, "one.json", "one").unwrap();
/// assert_eq!(s.targets[0].pose, glam::DVec2::new(0.0, 1.0));
/// let bad = json.replace("0.4, 0]", "0, 0]");
/// let err = argus_core::file::parse_scenario(&bad, "bad.json", "bad").unwrap_err();
/// assert!(err.to_string().contains("targets[0]"));
/// ```
pub fn parse_scenario(text: &str, file: &str, default_name: &str) -> Result<Scenario, InputError> {
    let spec: ScenarioFile = parse_typed(text, file, SCENARIO_FORMAT)?;
    validate_scenario(&spec, default_name).map_err(|problems| InputError::Invalid {
        file: file.to_string(),
        problems,
    })
}

/// Read and parse a plan file, and check it against `scenario` (ids, format).
pub fn read_plan(path: &Path, scenario: &Scenario) -> Result<Plan, InputError> {
    let text = read_text(path)?;
    let file = path.display().to_string();
    let plan: Plan = parse_typed(&text, &file, PLAN_FORMAT)?;
    check_plan(&plan, scenario).map_err(|problems| InputError::Invalid { file, problems })?;
    Ok(plan)
}

fn read_text(path: &Path) -> Result<String, InputError> {
    std::fs::read_to_string(path).map_err(|source| InputError::Io {
        file: path.display().to_string(),
        source,
    })
}

/// Text → value → format check → typed struct.
fn parse_typed<T: DeserializeOwned>(text: &str, file: &str, format: &str) -> Result<T, InputError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| InputError::Syntax {
        file: file.to_string(),
        line: e.line(),
        column: e.column(),
        message: strip_position(&e.to_string()),
    })?;
    let invalid = |path: &str, message: String| InputError::Invalid {
        file: file.to_string(),
        problems: vec![Problem {
            path: path.to_string(),
            message,
        }],
    };
    if !value.is_object() {
        return Err(invalid("", "expected a JSON object".into()));
    }
    match value.get("format") {
        Some(serde_json::Value::String(f)) if f == format => {}
        Some(other) => {
            return Err(invalid(
                "format",
                format!("is {other}, expected \"{format}\""),
            ))
        }
        None => return Err(invalid("format", format!("missing, expected \"{format}\""))),
    }
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { path };
        invalid(&path, e.inner().to_string())
    })
}

/// serde_json appends " at line L column C"; the error type carries those separately.
fn strip_position(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.to_string(),
    }
}

/// Pretty JSON with a final newline: the form every file Argus writes takes.
pub fn to_json<T: serde::Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).expect("plain data serialises");
    s.push('\n');
    s
}

/// Write `contents` to `path` atomically: a temporary file beside it, then a rename, so a
/// failed run never leaves half a file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
