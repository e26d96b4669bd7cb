//! GeoJSON (RFC 7946: WGS84, positions `[longitude, latitude]`) in and out: sites drawn in GIS
//! tools become scenarios ([`import_geojson`]), and plans go back onto the map
//! ([`plan_to_geojson`]).
//!
//! **In.** A FeatureCollection whose features are
//! - targets: LineStrings of two positions with `"role": "target"` and an `id`; `facing`
//!   `"left"` or `"right"` of the line's direction (first position to second) or a compass
//!   bearing in degrees (clockwise from north), `"left"` when absent; optional `height`, `base`
//!   and `feature_width` (m), as in scenario files;
//! - obstacles: LineStrings with `"role": "obstacle"` (open walls) and Polygons (closed; each
//!   ring a wall, so a courtyard's inner ring is one too), with an `id` and an optional
//!   `height` (m).
//!
//! Positions become local metres through [`crate::geo`] about the origin, which is given or
//! the mean of every position. What is wrong is named by the feature's index
//! (`features[3].geometry.type: …`), and what the scenario rules refuse (crossing targets, a
//! facing parallel to its target, …) by its feature too.

use super::{
    validate_scenario, CameraSpec, InputError, ObstacleSpec, Plan, Problem, ScenarioFile,
    TargetSpec, SCENARIO_FORMAT,
};
use crate::geo::{compass_deg, EnuFrame, Geodetic};
use crate::model::Scenario;
use glam::{DVec2, DVec3};
use serde_json::{json, Map, Value};

/// What the GeoJSON does not say.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportOptions {
    /// The camera every drone carries.
    pub camera: CameraSpec,
    /// The frame's origin; `None`: the mean of every position, at altitude 0.
    pub origin: Option<Geodetic>,
    /// The scenario's name; `None`: the file's stem, as for scenario files.
    pub name: Option<String>,
}

/// The scenario file of GeoJSON `text` (`file` names it in errors), checked by every rule of
/// scenario files.
///
/// ```
/// use argus_core::file::{import_geojson, CameraSpec, ImportOptions};
/// let site = r#"{"type": "FeatureCollection", "features": [
///   {"type": "Feature", "properties": {"role": "target", "id": "door", "facing": "right", "height": 2.1},
///    "geometry": {"type": "LineString", "coordinates": [[8.54559, 47.39774], [8.54561, 47.39774]]}},
///   {"type": "Feature", "properties": {"id": "kiosk", "height": 3},
///    "geometry": {"type": "Polygon", "coordinates": [[[8.5457, 47.3979], [8.5458, 47.3979],
///      [8.5458, 47.3980], [8.5457, 47.3979]]]}}]}"#;
/// let options = ImportOptions { camera: CameraSpec::new(90.0, 10.0), origin: None, name: None };
/// let f = import_geojson(site, "site.geojson", &options).unwrap();
/// assert_eq!((f.targets.len(), f.obstacles.len()), (1, 1));
/// assert!((f.targets[0].a[0] - f.targets[0].b[0] + 1.5).abs() < 0.01); // 0.00002° east: 1.5 m
/// assert!(f.obstacles[0].closed && f.obstacles[0].points.len() == 3);
/// ```
pub fn import_geojson(
    text: &str,
    file: &str,
    options: &ImportOptions,
) -> Result<ScenarioFile, InputError> {
    let invalid = |problems: Vec<Problem>| InputError::Invalid {
        file: file.to_string(),
        problems,
    };
    let root: Value = serde_json::from_str(text).map_err(|e| InputError::Syntax {
        file: file.to_string(),
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    let mut p = Vec::new();
    let mut add = |path: String, message: String| p.push(Problem { path, message });
    if root.get("type").and_then(Value::as_str) != Some("FeatureCollection") {
        add(
            "type".into(),
            "expected \"FeatureCollection\" (a GeoJSON file of features, RFC 7946)".into(),
        );
        return Err(invalid(p));
    }
    let Some(features) = root.get("features").and_then(Value::as_array) else {
        add("features".into(), "is missing or not an array".into());
        return Err(invalid(p));
    };
    let mut read: Vec<Read> = Vec::new();
    for (k, f) in features.iter().enumerate() {
        let path = format!("features[{k}]");
        let properties = f
            .get("properties")
            .and_then(Value::as_object)
            .cloned()
            .unwrap_or_default();
        let geometry = f.get("geometry").and_then(Value::as_object);
        let kind = geometry.and_then(|g| g.get("type")).and_then(Value::as_str);
        let role = properties.get("role").and_then(Value::as_str);
        let (kind, rings) = match (kind, role) {
            (Some("LineString"), Some("target")) => {
                (Kind::Target, line(&geometry.unwrap()["coordinates"]))
            }
            (Some("LineString"), Some("obstacle")) => {
                (Kind::Wall, line(&geometry.unwrap()["coordinates"]))
            }
            (Some("LineString"), other) => {
                add(
                    format!("{path}.properties.role"),
                    format!(
                        "is {}, expected \"target\" or \"obstacle\" for a LineString",
                        other.map_or("missing".into(), |r| format!("\"{r}\""))
                    ),
                );
                continue;
            }
            (Some("Polygon"), Some("target")) => {
                add(
                    format!("{path}.geometry.type"),
                    "is \"Polygon\", but a target is a LineString of two positions".into(),
                );
                continue;
            }
            (Some("Polygon"), _) => (Kind::Block, polygon(&geometry.unwrap()["coordinates"])),
            (Some(other), Some("target")) => {
                add(
                    format!("{path}.geometry.type"),
                    format!("is \"{other}\", but a target is a LineString of two positions"),
                );
                continue;
            }
            (Some(other), _) => {
                add(
                    format!("{path}.geometry.type"),
                    format!("is \"{other}\", expected a LineString or a Polygon"),
                );
                continue;
            }
            (None, _) => {
                add(
                    format!("{path}.geometry"),
                    "is missing or has no type".into(),
                );
                continue;
            }
        };
        let Some(rings) = rings else {
            add(
                format!("{path}.geometry.coordinates"),
                "expected positions [longitude, latitude]".into(),
            );
            continue;
        };
        let mut ok = true;
        for (r, ring) in rings.iter().enumerate() {
            for (j, q) in ring.iter().enumerate() {
                if !(q[0].abs() <= 180.0 && q[1].abs() <= 90.0) {
                    let at = if kind == Kind::Block {
                        format!("{path}.geometry.coordinates[{r}][{j}]")
                    } else {
                        format!("{path}.geometry.coordinates[{j}]")
                    };
                    add(
                        at,
                        format!(
                            "is [{}, {}], expected [longitude in [-180, 180], latitude in [-90, 90]]",
                            q[0], q[1]
                        ),
                    );
                    ok = false;
                }
            }
        }
        if kind == Kind::Target && rings[0].len() != 2 {
            add(
                format!("{path}.geometry.coordinates"),
                format!(
                    "has {} positions, but a target is a segment: two",
                    rings[0].len()
                ),
            );
            ok = false;
        }
        match properties.get("id") {
            Some(Value::String(_)) => {}
            Some(Value::Number(_)) => {}
            _ => {
                add(
                    format!("{path}.properties.id"),
                    "is missing, expected a string".into(),
                );
                ok = false;
            }
        }
        if ok {
            read.push(Read {
                index: k,
                kind,
                rings,
                properties,
            });
        }
    }
    if !p.is_empty() {
        return Err(invalid(p));
    }
    let origin = options.origin.unwrap_or_else(|| centroid(&read));
    let frame = EnuFrame::new(origin);
    let local = |q: [f64; 2]| {
        let v = frame.to_enu(Geodetic {
            lon_deg: q[0],
            lat_deg: q[1],
            alt_m: origin.alt_m,
        });
        [v.x, v.y]
    };
    let number =
        |props: &Map<String, Value>, key: &str, path: &str, p: &mut Vec<Problem>| match props
            .get(key)
        {
            None | Some(Value::Null) => None,
            Some(Value::Number(n)) => n.as_f64(),
            Some(other) => {
                p.push(Problem {
                    path: format!("{path}.properties.{key}"),
                    message: format!("is {other}, expected a number of metres"),
                });
                None
            }
        };
    let mut targets = Vec::new();
    let mut obstacles = Vec::new();
    // Where each target and obstacle came from, for the scenario rules' problems.
    let (mut target_feature, mut obstacle_feature) = (Vec::new(), Vec::new());
    for Read {
        index: k,
        kind,
        rings,
        properties: props,
    } in &read
    {
        let path = format!("features[{k}]");
        let id = match &props["id"] {
            Value::String(s) => s.clone(),
            other => other.to_string(),
        };
        let height = number(props, "height", &path, &mut p);
        match kind {
            Kind::Target => {
                let (a, b) = (local(rings[0][0]), local(rings[0][1]));
                let d = DVec2::from(b) - DVec2::from(a);
                let facing = match props.get("facing") {
                    None | Some(Value::Null) => None,
                    Some(Value::String(s)) if s == "left" => None,
                    Some(Value::String(s)) if s == "right" => Some((-d.perp()).to_array()),
                    Some(Value::Number(n)) => {
                        let bearing = n.as_f64().unwrap_or(0.0).to_radians();
                        Some([bearing.sin(), bearing.cos()])
                    }
                    Some(other) => {
                        p.push(Problem {
                            path: format!("{path}.properties.facing"),
                            message: format!(
                                "is {other}, expected \"left\", \"right\" or a compass bearing in degrees"
                            ),
                        });
                        None
                    }
                };
                targets.push(TargetSpec {
                    id,
                    a,
                    b,
                    facing,
                    feature_width: number(props, "feature_width", &path, &mut p),
                    height,
                    base: number(props, "base", &path, &mut p),
                });
                target_feature.push(*k);
            }
            Kind::Wall => {
                obstacles.push(ObstacleSpec {
                    id,
                    points: rings[0].iter().map(|&q| local(q)).collect(),
                    closed: false,
                    height,
                });
                obstacle_feature.push(*k);
            }
            Kind::Block => {
                for (r, ring) in rings.iter().enumerate() {
                    let mut points: Vec<[f64; 2]> = ring.iter().map(|&q| local(q)).collect();
                    // A ring repeats its first position at its end.
                    if points.len() > 1 && ring.first() == ring.last() {
                        points.pop();
                    }
                    obstacles.push(ObstacleSpec {
                        id: if r == 0 {
                            id.clone()
                        } else {
                            format!("{id}/ring{r}")
                        },
                        points,
                        closed: true,
                        height,
                    });
                    obstacle_feature.push(*k);
                }
            }
        }
    }
    if !p.is_empty() {
        return Err(invalid(p));
    }
    let scenario = ScenarioFile {
        format: SCENARIO_FORMAT.to_string(),
        name: options.name.clone(),
        camera: options.camera.clone(),
        targets,
        obstacles,
        fleet: None,
        altitudes: None,
        origin: Some(origin),
        tracks: Vec::new(),
    };
    let stem = std::path::Path::new(file)
        .file_stem()
        .map_or("site".into(), |s| s.to_string_lossy().into_owned());
    validate_scenario(&scenario, &stem).map_err(|problems| {
        // The rules' paths, told by the feature they came from.
        let rename = |path: String| {
            for (prefix, from) in [
                ("targets", &target_feature),
                ("obstacles", &obstacle_feature),
            ] {
                if let Some(rest) = path.strip_prefix(&format!("{prefix}[")) {
                    if let Some((i, tail)) = rest.split_once(']') {
                        if let Some(k) = i.parse::<usize>().ok().and_then(|i| from.get(i)) {
                            return format!("features[{k}] ({prefix}[{i}]){tail}");
                        }
                    }
                }
            }
            path
        };
        invalid(
            problems
                .into_iter()
                .map(|q| Problem {
                    path: rename(q.path),
                    message: q.message,
                })
                .collect(),
        )
    })?;
    Ok(scenario)
}

/// A feature read: its index, what it becomes, its positions in degrees (rings: one for a
/// LineString), its properties.
struct Read {
    index: usize,
    kind: Kind,
    rings: Vec<Vec<[f64; 2]>>,
    properties: Map<String, Value>,
}

/// What a feature becomes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Target,
    /// An open wall (a LineString obstacle).
    Wall,
    /// A closed obstacle (a Polygon).
    Block,
}

/// A LineString's positions, as one ring.
fn line(coordinates: &Value) -> Option<Vec<Vec<[f64; 2]>>> {
    Some(vec![positions(coordinates)?])
}

/// A Polygon's rings.
fn polygon(coordinates: &Value) -> Option<Vec<Vec<[f64; 2]>>> {
    coordinates.as_array()?.iter().map(positions).collect()
}

fn positions(v: &Value) -> Option<Vec<[f64; 2]>> {
    v.as_array()?
        .iter()
        .map(|q| {
            let q = q.as_array()?;
            (q.len() >= 2).then_some([q[0].as_f64()?, q[1].as_f64()?])
        })
        .collect()
}

/// The mean of every position, at altitude 0.
fn centroid(read: &[Read]) -> Geodetic {
    let all: Vec<[f64; 2]> = read
        .iter()
        .flat_map(|f| f.rings.iter().flatten().copied())
        .collect();
    let n = all.len().max(1) as f64;
    Geodetic {
        lon_deg: all.iter().map(|q| q[0]).sum::<f64>() / n,
        lat_deg: all.iter().map(|q| q[1]).sum::<f64>() / n,
        alt_m: 0.0,
    }
}

/// Why a plan cannot go onto a map.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the plan has no origin: its scenario needs \"origin\": {{\"lat_deg\", \"lon_deg\", \"alt_m\"}} (argus import gives one), then plan again"
)]
pub struct NoOrigin;

/// `plan` on the map: a FeatureCollection of the scenario's targets (LineStrings, `role`
/// `target`, with the camera that covers each), its obstacles (`role` `obstacle`: LineStrings,
/// Polygons when closed), the cameras (Points: `id`, `heading_deg` as in the plan, `yaw_deg`
/// clockwise from north, `tilt_deg`, `altitude_m` above the origin, `covers`) and the routes
/// (LineStrings from the first camera to the last, `drone`, `cameras`).
pub fn plan_to_geojson(
    scenario: &Scenario,
    plan: &Plan,
    altitude: f64,
) -> Result<String, NoOrigin> {
    let origin = plan.origin.or(scenario.origin).ok_or(NoOrigin)?;
    let frame = EnuFrame::new(origin);
    let lonlat = |p: DVec2| {
        let g = frame.to_geodetic(DVec3::new(p.x, p.y, 0.0));
        json!([g.lon_deg, g.lat_deg])
    };
    let mut features = Vec::new();
    for t in &scenario.targets {
        let by: Vec<&str> = plan
            .cameras
            .iter()
            .filter(|c| c.covers.contains(&t.id))
            .map(|c| c.id.as_str())
            .collect();
        features.push(json!({"type": "Feature",
            "properties": {"role": "target", "id": t.id, "covered_by": by},
            "geometry": {"type": "LineString", "coordinates": [lonlat(t.a), lonlat(t.b)]}}));
    }
    for o in &scenario.obstacles {
        let mut ring: Vec<Value> = o.points.iter().map(|&p| lonlat(p)).collect();
        let geometry = if o.closed {
            ring.push(ring[0].clone());
            json!({"type": "Polygon", "coordinates": [ring]})
        } else {
            json!({"type": "LineString", "coordinates": ring})
        };
        features.push(json!({"type": "Feature",
            "properties": {"role": "obstacle", "id": o.id, "height": o.height},
            "geometry": geometry}));
    }
    for c in &plan.cameras {
        let p = c.position.with_altitude(altitude);
        let g = frame.to_geodetic(p);
        features.push(json!({"type": "Feature",
            "properties": {"role": "camera", "id": c.id, "heading_deg": c.heading_deg,
                "yaw_deg": compass_deg(c.heading_deg),
                "tilt_deg": c.tilt_deg.unwrap_or(0.0), "altitude_m": p.z, "covers": c.covers},
            "geometry": {"type": "Point", "coordinates": [g.lon_deg, g.lat_deg, g.alt_m]}}));
    }
    for r in &plan.routes {
        let stops: Vec<Value> = r
            .cameras
            .iter()
            .filter_map(|id| plan.cameras.iter().find(|c| &c.id == id))
            .map(|c| lonlat(DVec2::from(c.position.xy)))
            .collect();
        if stops.len() >= 2 {
            features.push(json!({"type": "Feature",
                "properties": {"role": "route", "drone": r.drone, "sortie": r.sortie,
                    "cameras": r.cameras},
                "geometry": {"type": "LineString", "coordinates": stops}}));
        }
    }
    let mut text =
        serde_json::to_string_pretty(&json!({"type": "FeatureCollection", "features": features}))
            .expect("JSON values serialise");
    text.push('\n');
    Ok(text)
}
