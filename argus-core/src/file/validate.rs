//! The semantic rules of scenario files (docs/formats.md lists them), section by section:
//! the camera ([`super::validate_camera`]), targets and obstacles (here), altitudes and fleet
//! ([`super::validate_fleet`]), tracks ([`super::validate_tracks`]).

use super::problems::Problems;
use super::validate_camera::validate_camera;
use super::validate_fleet::{validate_altitudes, validate_fleet};
use super::validate_tracks::validate_tracks;
use super::{ObstacleSpec, Problem, ScenarioFile, TargetSpec};
use crate::geo::Geodetic;
use crate::geometry::segment::segments_meet_other_than_shared_end;
use crate::model::{Altitudes, Obstacle, Scenario, Target};
use glam::DVec2;
use std::collections::HashMap;

/// Check a scenario file against every rule and build the model; `default_name` is used when
/// the file has none. Returns every problem found.
pub fn validate_scenario(f: &ScenarioFile, default_name: &str) -> Result<Scenario, Vec<Problem>> {
    let mut p = Problems::default();
    let camera = validate_camera(&f.camera, &mut p);
    let mut ids = Ids::default();
    let targets: Vec<(usize, Target)> = f
        .targets
        .iter()
        .enumerate()
        .filter_map(|(i, t)| Some((i, validate_target(i, t, &mut ids, &mut p)?)))
        .collect();
    check_crossings(&targets, &mut p);
    let obstacles: Vec<Obstacle> = f
        .obstacles
        .iter()
        .enumerate()
        .filter_map(|(k, o)| validate_obstacle(k, o, &mut ids, &mut p))
        .collect();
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
    if let Some(o) = &f.origin {
        validate_origin(o, &mut p);
    }
    let targets: Vec<Target> = targets.into_iter().map(|(_, t)| t).collect();
    // Tracks are checked against valid targets and obstacles only.
    let tracks = if p.0.is_empty() {
        validate_tracks(&f.tracks, &targets, &obstacles, &mut p)
    } else {
        Vec::new()
    };
    if !p.0.is_empty() {
        return Err(p.0);
    }
    Ok(Scenario {
        name: f.name.clone().unwrap_or_else(|| default_name.to_string()),
        camera,
        targets,
        obstacles,
        fleet,
        altitudes,
        tracks,
        origin: f.origin,
    })
}

/// The origin: a WGS84 latitude in [−90°, 90°], longitude in [−180°, 180°], a finite altitude.
fn validate_origin(o: &Geodetic, p: &mut Problems) {
    for (path, v, limit) in [
        ("origin.lat_deg", o.lat_deg, 90.0),
        ("origin.lon_deg", o.lon_deg, 180.0),
    ] {
        if p.finite(path, v) && v.abs() > limit {
            p.add(
                path,
                format!("is {v}, expected a value in [-{limit}, {limit}] (degrees, WGS84)"),
            );
        }
    }
    p.finite("origin.alt_m", o.alt_m);
}

/// The ids seen so far, each with the path of its first use: target and obstacle ids share
/// one namespace.
#[derive(Default)]
struct Ids(HashMap<String, String>);

impl Ids {
    /// Check `id` at `path` (non-empty, not used before) and remember it.
    fn check(&mut self, p: &mut Problems, path: &str, id: &str) {
        if id.is_empty() {
            p.add(format!("{path}.id"), "is empty");
        } else if let Some(first) = self.0.get(id) {
            p.add(
                format!("{path}.id"),
                format!("\"{id}\" is already used by {first}"),
            );
        } else {
            self.0.insert(id.to_string(), path.to_string());
        }
    }
}

/// Target `i`, or `None` with problems.
fn validate_target(i: usize, t: &TargetSpec, ids: &mut Ids, p: &mut Problems) -> Option<Target> {
    let path = format!("targets[{i}]");
    ids.check(p, &path, &t.id);
    let ok_a = p.point(&format!("{path}.a"), t.a);
    let ok_b = p.point(&format!("{path}.b"), t.b);
    if !(ok_a && ok_b) {
        return None;
    }
    let (a, b) = (DVec2::from(t.a), DVec2::from(t.b));
    if a == b {
        p.add(
            format!("{path}.b"),
            format!("equals a {:?}: zero-length target", t.a),
        );
        return None;
    }
    let left = (b - a).perp().normalize();
    let pose = match t.facing {
        None => left,
        Some(fv) => {
            if !p.point(&format!("{path}.facing"), fv) {
                return None;
            }
            let fv = DVec2::from(fv);
            let along = fv.length() * (b - a).length();
            let cross = (b - a).perp_dot(fv);
            if fv == DVec2::ZERO {
                p.add(format!("{path}.facing"), "is [0, 0], expected a direction");
                return None;
            } else if cross.abs() <= 1e-9 * along {
                p.add(
                    format!("{path}.facing"),
                    format!(
                        "{:?} is parallel to the segment a → b; it must point to one side",
                        t.facing.unwrap()
                    ),
                );
                return None;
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
            return None;
        }
        if fw <= 0.0 || fw > width * (1.0 + 1e-12) {
            p.add(
                format!("{path}.feature_width"),
                format!("is {fw}, expected a value in (0, {width}] (the target's width)"),
            );
            return None;
        }
    }
    p.positive_if_given(&format!("{path}.height"), t.height);
    if let Some(base) = t.base {
        if t.height.is_none() {
            p.add(
                format!("{path}.base"),
                "is given without a height; a base needs a height",
            );
        } else {
            p.non_negative(&format!("{path}.base"), base);
        }
    }
    Some(Target {
        id: t.id.clone(),
        a,
        b,
        pose,
        feature_width: t.feature_width,
        height: t.height,
        base: t.base.unwrap_or(0.0),
    })
}

/// Obstacle `k`, or `None` with problems.
fn validate_obstacle(
    k: usize,
    o: &ObstacleSpec,
    ids: &mut Ids,
    p: &mut Problems,
) -> Option<Obstacle> {
    let path = format!("obstacles[{k}]");
    ids.check(p, &path, &o.id);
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
        return None;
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
    p.positive_if_given(&format!("{path}.height"), o.height);
    ok.then(|| Obstacle {
        id: o.id.clone(),
        points,
        closed: o.closed,
        height: o.height,
    })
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
