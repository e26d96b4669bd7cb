//! The semantic rules of scenario and plan files (docs/formats.md lists them).

use super::{Plan, Problem, ScenarioFile};
use crate::geometry::segment::segments_meet_other_than_shared_end;
use crate::model::{Altitudes, Camera, Fleet, Obstacle, PoseTolerance, Scenario, Target};
use glam::DVec2;
use std::collections::{HashMap, HashSet};

pub(super) struct Problems(pub(super) Vec<Problem>);

impl Problems {
    pub(super) fn add(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.0.push(Problem {
            path: path.into(),
            message: message.into(),
        });
    }

    pub(super) fn finite(&mut self, path: &str, v: f64) -> bool {
        let ok = v.is_finite();
        if !ok {
            self.add(path, format!("is {v}, expected a finite number"));
        }
        ok
    }

    pub(super) fn point(&mut self, path: &str, p: [f64; 2]) -> bool {
        let ok = p.iter().all(|v| v.is_finite());
        if !ok {
            self.add(path, format!("is {p:?}, expected finite coordinates"));
        }
        ok
    }
}

/// Check a scenario file against every rule and build the model; `default_name` is used when
/// the file has none. Returns every problem found.
pub fn validate_scenario(f: &ScenarioFile, default_name: &str) -> Result<Scenario, Vec<Problem>> {
    let mut p = Problems(Vec::new());
    let c = &f.camera;
    if p.finite("camera.aov_deg", c.aov_deg) && !(c.aov_deg > 0.0 && c.aov_deg <= 360.0) {
        p.add(
            "camera.aov_deg",
            format!("is {}, expected a value in (0, 360]", c.aov_deg),
        );
    }
    if p.finite("camera.r_min", c.r_min) && c.r_min < 0.0 {
        p.add(
            "camera.r_min",
            format!("is {}, must not be negative", c.r_min),
        );
    }
    if p.finite("camera.r_max", c.r_max) && c.r_max <= 0.0 {
        p.add("camera.r_max", format!("is {}, must be positive", c.r_max));
    }
    if c.r_min.is_finite() && c.r_max.is_finite() && c.r_min >= c.r_max {
        p.add(
            "camera.r_min",
            format!("is {}, must be less than r_max ({})", c.r_min, c.r_max),
        );
    }
    if p.finite("camera.max_view_angle_deg", c.max_view_angle_deg)
        && !(c.max_view_angle_deg > 0.0 && c.max_view_angle_deg <= 90.0)
    {
        p.add(
            "camera.max_view_angle_deg",
            format!("is {}, expected a value in (0, 90]", c.max_view_angle_deg),
        );
    }

    let gimbal = validate_gimbal(c, &mut p);

    let mut ids: HashMap<String, String> = HashMap::new();
    let mut check_id = |p: &mut Problems, path: String, id: &str| {
        if id.is_empty() {
            p.add(format!("{path}.id"), "is empty");
        } else if let Some(first) = ids.get(id) {
            p.add(
                format!("{path}.id"),
                format!("\"{id}\" is already used by {first}"),
            );
        } else {
            ids.insert(id.to_string(), path);
        }
    };

    let mut targets = Vec::with_capacity(f.targets.len());
    for (i, t) in f.targets.iter().enumerate() {
        let path = format!("targets[{i}]");
        check_id(&mut p, path.clone(), &t.id);
        let ok_a = p.point(&format!("{path}.a"), t.a);
        let ok_b = p.point(&format!("{path}.b"), t.b);
        if !(ok_a && ok_b) {
            continue;
        }
        let (a, b) = (DVec2::from(t.a), DVec2::from(t.b));
        if a == b {
            p.add(
                format!("{path}.b"),
                format!("equals a {:?}: zero-length target", t.a),
            );
            continue;
        }
        let left = (b - a).perp().normalize();
        let pose = match t.facing {
            None => left,
            Some(fv) => {
                if !p.point(&format!("{path}.facing"), fv) {
                    continue;
                }
                let fv = DVec2::from(fv);
                let along = fv.length() * (b - a).length();
                let cross = (b - a).perp_dot(fv);
                if fv == DVec2::ZERO {
                    p.add(format!("{path}.facing"), "is [0, 0], expected a direction");
                    continue;
                } else if cross.abs() <= 1e-9 * along {
                    p.add(
                        format!("{path}.facing"),
                        format!(
                            "{:?} is parallel to the segment a → b; it must point to one side",
                            t.facing.unwrap()
                        ),
                    );
                    continue;
                }
                if cross > 0.0 {
                    left
                } else {
                    -left
                }
            }
        };
        if let Some(fw) = t.feature_width {
            let width = a.distance(b);
            if !p.finite(&format!("{path}.feature_width"), fw) {
                continue;
            }
            if fw <= 0.0 || fw > width * (1.0 + 1e-12) {
                p.add(
                    format!("{path}.feature_width"),
                    format!("is {fw}, expected a value in (0, {width}] (the target's width)"),
                );
                continue;
            }
        }
        if let Some(h) = t.height {
            if p.finite(&format!("{path}.height"), h) && h <= 0.0 {
                p.add(
                    format!("{path}.height"),
                    format!("is {h}, must be positive"),
                );
            }
        }
        if let Some(base) = t.base {
            if t.height.is_none() {
                p.add(
                    format!("{path}.base"),
                    "is given without a height; a base needs a height",
                );
            } else if p.finite(&format!("{path}.base"), base) && base < 0.0 {
                p.add(
                    format!("{path}.base"),
                    format!("is {base}, must not be negative"),
                );
            }
        }
        targets.push((
            i,
            Target {
                id: t.id.clone(),
                a,
                b,
                pose,
                feature_width: t.feature_width,
                height: t.height,
                base: t.base.unwrap_or(0.0),
            },
        ));
    }
    check_crossings(&targets, &mut p);

    let mut obstacles = Vec::with_capacity(f.obstacles.len());
    for (k, o) in f.obstacles.iter().enumerate() {
        let path = format!("obstacles[{k}]");
        check_id(&mut p, path.clone(), &o.id);
        let need = if o.closed { 3 } else { 2 };
        if o.points.len() < need {
            p.add(
                format!("{path}.points"),
                format!(
                    "has {} point(s), a{} obstacle needs at least {need}",
                    o.points.len(),
                    if o.closed { " closed" } else { "n" }
                ),
            );
            continue;
        }
        let mut ok = true;
        for (j, q) in o.points.iter().enumerate() {
            ok &= p.point(&format!("{path}.points[{j}]"), *q);
        }
        let points: Vec<DVec2> = o.points.iter().map(|q| DVec2::from(*q)).collect();
        let n = points.len();
        let edges = if o.closed { n } else { n - 1 };
        for j in 0..edges {
            if ok && points[j] == points[(j + 1) % n] {
                p.add(
                    format!("{path}.points[{}]", (j + 1) % n),
                    format!("repeats {:?}: zero-length edge", o.points[j]),
                );
                ok = false;
            }
        }
        if let Some(h) = o.height {
            if p.finite(&format!("{path}.height"), h) && h <= 0.0 {
                p.add(
                    format!("{path}.height"),
                    format!("is {h}, must be positive"),
                );
            }
        }
        if ok {
            obstacles.push(Obstacle {
                id: o.id.clone(),
                points,
                closed: o.closed,
                height: o.height,
            });
        }
    }

    let tolerance = validate_tolerance(c, &mut p);
    let is_3d = f.targets.iter().any(|t| t.height.is_some())
        || f.obstacles.iter().any(|o| o.height.is_some());
    if is_3d {
        check_3d(f, &mut p);
    }
    let altitudes = match &f.altitudes {
        Some(a) => validate_altitudes(a, &mut p),
        None => Altitudes::default(),
    };

    let fleet = f.fleet.as_ref().and_then(|fl| validate_fleet(fl, &mut p));
    let targets: Vec<Target> = targets.into_iter().map(|(_, t)| t).collect();
    let tracks = if p.0.is_empty() {
        super::validate_tracks::validate_tracks(&f.tracks, &targets, &obstacles, &mut p)
    } else {
        Vec::new()
    };

    if !p.0.is_empty() {
        return Err(p.0);
    }
    Ok(Scenario {
        name: f.name.clone().unwrap_or_else(|| default_name.to_string()),
        camera: Camera {
            aov: c.aov_deg.to_radians(),
            r_min: c.r_min,
            r_max: c.r_max,
            max_view_angle: c.max_view_angle_deg.to_radians(),
            vertical_aov: gimbal[0],
            tilt_min: gimbal[1],
            tilt_max: gimbal[2],
            max_elevation: gimbal[3],
            tolerance,
        },
        targets,
        obstacles,
        fleet,
        altitudes,
        tracks,
    })
}

/// The camera's pose tolerance: lengths non-negative, angles in `[0°, 90°)`.
fn validate_tolerance(c: &super::CameraSpec, p: &mut Problems) -> PoseTolerance {
    let mut length = |path: &str, v: Option<f64>| match v {
        Some(v) if p.finite(path, v) && v < 0.0 => {
            p.add(path, format!("is {v}, must not be negative"));
            0.0
        }
        Some(v) if v.is_finite() => v,
        _ => 0.0,
    };
    let horizontal = length("camera.position_tolerance_m", c.position_tolerance_m);
    let vertical = length("camera.vertical_tolerance_m", c.vertical_tolerance_m);
    let mut angle = |path: &str, v: Option<f64>| match v {
        Some(v) if p.finite(path, v) && !(0.0..90.0).contains(&v) => {
            p.add(path, format!("is {v}, expected a value in [0, 90)"));
            0.0
        }
        Some(v) if v.is_finite() => v.to_radians(),
        _ => 0.0,
    };
    let heading = angle("camera.heading_tolerance_deg", c.heading_tolerance_deg);
    let tilt = angle("camera.tilt_tolerance_deg", c.tilt_tolerance_deg);
    PoseTolerance {
        horizontal,
        vertical,
        heading,
        tilt,
    }
}

/// The 3D camera fields, in radians: `[vertical_aov, tilt_min, tilt_max, max_elevation]`.
fn validate_gimbal(c: &super::CameraSpec, p: &mut Problems) -> [f64; 4] {
    let mut in_range = |path: &str, v: Option<f64>, default: f64, lo: f64, hi: f64, open: bool| {
        let Some(v) = v else {
            return default;
        };
        if p.finite(path, v) {
            let ok = if open {
                v > lo && v < hi
            } else {
                v >= lo && v <= hi
            };
            if !ok {
                let (l, r) = if open { ("(", ")") } else { ("[", "]") };
                p.add(
                    path,
                    format!("is {v}, expected a value in {l}{lo}, {hi}{r}"),
                );
            }
        }
        v.to_radians()
    };
    let vertical = in_range(
        "camera.vertical_aov_deg",
        c.vertical_aov_deg,
        Camera::vertical_aov_for(c.aov_deg.to_radians()).to_degrees(),
        0.0,
        180.0,
        true,
    );
    let tilt_min = in_range(
        "camera.tilt_min_deg",
        c.tilt_min_deg,
        -90.0,
        -90.0,
        90.0,
        false,
    );
    let tilt_max = in_range(
        "camera.tilt_max_deg",
        c.tilt_max_deg,
        30.0,
        -90.0,
        90.0,
        false,
    );
    if tilt_min > tilt_max {
        p.add(
            "camera.tilt_min_deg",
            format!(
                "is {}, must not exceed tilt_max_deg ({})",
                tilt_min.to_degrees(),
                tilt_max.to_degrees()
            ),
        );
    }
    let elevation = c.max_elevation_deg.unwrap_or(60.0);
    if p.finite("camera.max_elevation_deg", elevation) && !(elevation > 0.0 && elevation <= 90.0) {
        p.add(
            "camera.max_elevation_deg",
            format!("is {elevation}, expected a value in (0, 90]"),
        );
    }
    [vertical, tilt_min, tilt_max, elevation.to_radians()]
}

/// Rules that hold once any height makes the scenario 3D.
fn check_3d(f: &ScenarioFile, p: &mut Problems) {
    if f.camera.aov_deg >= 180.0 {
        p.add(
            "camera.aov_deg",
            format!(
                "is {}, but a 3D scenario (it has heights) needs a pinhole camera, below 180",
                f.camera.aov_deg
            ),
        );
    }
    for (i, t) in f.targets.iter().enumerate() {
        if t.height.is_none() {
            p.add(
                format!("targets[{i}].height"),
                "is missing; in a 3D scenario (some target or obstacle has a height) every target needs one",
            );
        }
    }
}

fn validate_altitudes(a: &super::AltitudesSpec, p: &mut Problems) -> Altitudes {
    let ok = [
        ("altitudes.min", a.min),
        ("altitudes.max", a.max),
        ("altitudes.step", a.step),
    ]
    .iter()
    .all(|(path, v)| p.finite(path, *v));
    if let Some(h) = a.preferred_altitude {
        p.finite("altitudes.preferred_altitude", h);
    }
    if ok {
        if a.min < 0.0 {
            p.add(
                "altitudes.min",
                format!("is {}, must not be negative", a.min),
            );
        }
        if a.max < a.min {
            p.add(
                "altitudes.max",
                format!("is {}, must not be below min ({})", a.max, a.min),
            );
        }
        if a.step <= 0.0 {
            p.add("altitudes.step", format!("is {}, must be positive", a.step));
        } else if (a.max - a.min) / a.step > 1000.0 {
            p.add(
                "altitudes.step",
                format!(
                    "is {}: {} to {} would be more than 1000 altitudes",
                    a.step, a.min, a.max
                ),
            );
        }
    }
    Altitudes {
        min: a.min,
        max: a.max,
        step: a.step,
        preferred: a.preferred_altitude,
    }
}

fn validate_fleet(f: &super::FleetSpec, p: &mut Problems) -> Option<Fleet> {
    let before = p.0.len();
    if f.drones == 0 {
        p.add("fleet.drones", "is 0, expected at least 1");
    }
    p.point("fleet.depot", [f.depot[0], f.depot[1]]);
    p.finite("fleet.depot[2]", f.depot[2]);
    if let Some(a) = f.altitude_m {
        p.finite("fleet.altitude_m", a);
    }
    for (path, v) in [
        ("fleet.speed_mps", f.speed_mps),
        ("fleet.yaw_rate_deg_s", f.yaw_rate_deg_s),
    ] {
        if p.finite(path, v) && v <= 0.0 {
            p.add(path, format!("is {v}, must be positive"));
        }
    }
    if p.finite("fleet.dwell_s", f.dwell_s) && f.dwell_s < 0.0 {
        p.add(
            "fleet.dwell_s",
            format!("is {}, must not be negative", f.dwell_s),
        );
    }
    if !super::FLEET_OBJECTIVES.contains(&f.objective.as_str()) {
        p.add(
            "fleet.objective",
            format!(
                "is \"{}\", expected one of {:?}",
                f.objective,
                super::FLEET_OBJECTIVES
            ),
        );
    }
    if let Some(b) = f.battery_j {
        if p.finite("fleet.battery_j", b) && b <= 0.0 {
            p.add("fleet.battery_j", format!("is {b}, must be positive"));
        }
    }
    if let Some(v) = &f.vehicle {
        let fields = [
            ("mass_kg", v.mass_kg),
            ("arm_m", v.arm_m),
            ("max_thrust_n", v.max_thrust_n),
            ("motor_tau_s", v.motor_tau_s),
            ("drag_ns_per_m", v.drag_ns_per_m),
            ("rotor_radius_m", v.rotor_radius_m),
            ("radius_m", v.radius_m),
            ("max_tilt_deg", v.max_tilt_deg),
        ];
        for (name, value) in fields {
            if let Some(x) = value {
                let path = format!("fleet.vehicle.{name}");
                if p.finite(&path, x) && x <= 0.0 {
                    p.add(path, format!("is {x}, must be positive"));
                }
            }
        }
        if let Some(t) = v.max_tilt_deg {
            if t >= 90.0 {
                p.add(
                    "fleet.vehicle.max_tilt_deg",
                    format!("is {t}, must be below 90"),
                );
            }
        }
        if let (Some(m), Some(t)) = (v.mass_kg, v.max_thrust_n) {
            if 4.0 * t <= m * 9.81 {
                p.add(
                    "fleet.vehicle.max_thrust_n",
                    format!("is {t}: four rotors cannot lift {m} kg"),
                );
            }
        }
    }
    if let Some(e) = &f.environment {
        for (name, value) in [
            ("gnss_sigma_m", e.gnss_sigma_m),
            ("gnss_vertical_sigma_m", e.gnss_vertical_sigma_m),
            ("heading_sigma_deg", e.heading_sigma_deg),
            ("gust_sigma_mps", e.gust_sigma_mps),
        ] {
            let path = format!("fleet.environment.{name}");
            if let Some(x) = value {
                if p.finite(&path, x) && x < 0.0 {
                    p.add(path, format!("is {x}, must not be negative"));
                }
            }
        }
        for (name, value) in [("gnss_tau_s", e.gnss_tau_s), ("gust_tau_s", e.gust_tau_s)] {
            let path = format!("fleet.environment.{name}");
            if let Some(x) = value {
                if p.finite(&path, x) && x <= 0.0 {
                    p.add(path, format!("is {x}, must be positive"));
                }
            }
        }
        if let Some(x) = e.gnss_own_share {
            let path = "fleet.environment.gnss_own_share";
            if p.finite(path, x) && !(0.0..=1.0).contains(&x) {
                p.add(path, format!("is {x}, expected a value in [0, 1]"));
            }
        }
        if let Some(w) = e.wind_mps {
            p.point("fleet.environment.wind_mps", w);
        }
    }
    (p.0.len() == before).then(|| Fleet {
        drones: f.drones,
        depot: glam::DVec3::from(f.depot),
        altitude: f.altitude_m.unwrap_or(f.depot[2]),
        speed_mps: f.speed_mps,
        yaw_rate: f.yaw_rate_deg_s.to_radians(),
        dwell_s: f.dwell_s,
        objective: f.objective.clone(),
        battery_j: f.battery_j,
        vehicle: f.vehicle.clone().unwrap_or_default(),
        environment: f.environment.clone(),
    })
}

/// Targets may meet only at a common end point (paper §3.2). Sort-and-sweep on x so the check
/// stays near-linear for spread-out scenes.
fn check_crossings(targets: &[(usize, Target)], p: &mut Problems) {
    let mut order: Vec<usize> = (0..targets.len()).collect();
    let lo_x = |i: usize| targets[i].1.a.x.min(targets[i].1.b.x);
    let hi_x = |i: usize| targets[i].1.a.x.max(targets[i].1.b.x);
    order.sort_by(|&i, &j| lo_x(i).total_cmp(&lo_x(j)).then(i.cmp(&j)));
    let mut found = Vec::new();
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if lo_x(j) > hi_x(i) {
                break;
            }
            let (si, sj) = (targets[i].1.segment(), targets[j].1.segment());
            if segments_meet_other_than_shared_end(&si, &sj) {
                found.push((i.min(j), i.max(j)));
            }
        }
    }
    found.sort_unstable();
    for (i, j) in found {
        p.add(
            format!("targets[{}]", targets[i].0),
            format!(
                "\"{}\" crosses target \"{}\" other than at a shared end point; targets may only meet at their end points",
                targets[i].1.id, targets[j].1.id
            ),
        );
    }
}

/// Check a plan against the scenario it claims to be for: names, ids, finite numbers. A plan
/// for another scenario gets that one problem, not one per target id it does not know.
pub fn check_plan(plan: &Plan, scenario: &Scenario) -> Result<(), Vec<Problem>> {
    let mut p = Problems(Vec::new());
    if plan.scenario != scenario.name {
        p.add(
            "scenario",
            format!(
                "is \"{}\", but the scenario given is \"{}\"",
                plan.scenario, scenario.name
            ),
        );
        return Err(p.0);
    }
    let targets: HashSet<&str> = scenario.targets.iter().map(|t| t.id.as_str()).collect();
    let mut seen = HashSet::new();
    for (i, c) in plan.cameras.iter().enumerate() {
        let path = format!("cameras[{i}]");
        if !seen.insert(c.id.as_str()) {
            p.add(format!("{path}.id"), format!("\"{}\" is used twice", c.id));
        }
        let position = format!("{path}.position");
        if c.position.coordinates().any(|v| !v.is_finite()) {
            p.add(
                &position,
                format!("is {:?}, expected finite coordinates", c.position.xy),
            );
        }
        if c.position.z.is_some() != scenario.is_3d() {
            p.add(
                position,
                if scenario.is_3d() {
                    "has 2 coordinates, but the scenario is 3D: expected [x, y, z]"
                } else {
                    "has 3 coordinates, but the scenario is 2D: expected [x, y]"
                },
            );
        }
        p.finite(&format!("{path}.heading_deg"), c.heading_deg);
        if let Some(tilt) = c.tilt_deg {
            p.finite(&format!("{path}.tilt_deg"), tilt);
        }
        for (j, t) in c.covers.iter().enumerate() {
            if !targets.contains(t.as_str()) {
                p.add(
                    format!("{path}.covers[{j}]"),
                    format!("\"{t}\" is not a target of the scenario"),
                );
            }
        }
    }
    let cameras: HashSet<&str> = plan.cameras.iter().map(|c| c.id.as_str()).collect();
    let mut routed = HashSet::new();
    for (i, r) in plan.routes.iter().enumerate() {
        for (j, c) in r.cameras.iter().enumerate() {
            let path = format!("routes[{i}].cameras[{j}]");
            if !cameras.contains(c.as_str()) {
                p.add(path, format!("\"{c}\" is not a camera of the plan"));
            } else if !routed.insert(c.as_str()) {
                p.add(path, format!("\"{c}\" is visited twice"));
            }
        }
    }
    for (i, u) in plan.uncoverable.iter().enumerate() {
        if !targets.contains(u.target.as_str()) {
            p.add(
                format!("uncoverable[{i}].target"),
                format!("\"{}\" is not a target of the scenario", u.target),
            );
        }
    }
    if p.0.is_empty() {
        Ok(())
    } else {
        Err(p.0)
    }
}
