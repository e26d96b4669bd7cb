//! The rules of a scenario's `tracks` (docs/formats.md lists them), and the [`Track`]s they
//! make.

use super::problems::Problems;
use super::{RandomWalkSpec, TrackSpec};
use crate::model::{Key, Obstacle, RandomWalk, Target, Track};
use glam::DVec2;

/// Largest number of steps of one random walk.
pub const MAX_WALK_STEPS: f64 = 100_000.0;

/// Check `specs` against the validated `targets` and `obstacles` and build the tracks; every
/// problem goes to `p`.
pub(super) fn validate_tracks(
    specs: &[TrackSpec],
    targets: &[Target],
    obstacles: &[Obstacle],
    p: &mut Problems,
) -> Vec<Track> {
    let mut tracks: Vec<Track> = Vec::new();
    // (target, the track that claims it), failed tracks included.
    let mut claimed: Vec<(usize, usize)> = Vec::new();
    for (i, spec) in specs.iter().enumerate() {
        let path = format!("tracks[{i}]");
        let Some(target) = targets.iter().position(|t| t.id == spec.target) else {
            p.add(
                format!("{path}.target"),
                format!("is \"{}\", which is no target's id", spec.target),
            );
            continue;
        };
        if let Some(&(_, j)) = claimed.iter().find(|c| c.0 == target) {
            p.add(
                format!("{path}.target"),
                format!(
                    "\"{}\" already has a track (tracks[{}]); give each target one",
                    spec.target, j
                ),
            );
            continue;
        }
        claimed.push((target, i));
        let t = &targets[target];
        let keys = match (&spec.waypoints, &spec.random_walk) {
            (Some(w), None) => waypoints(w, t, &path, p),
            (None, Some(walk)) => random_walk(walk, t, targets, obstacles, &path, p),
            _ => {
                p.add(
                    path,
                    "needs exactly one of \"waypoints\" and \"random_walk\"",
                );
                None
            }
        };
        if let Some(keys) = keys {
            tracks.push(Track { target, keys });
        }
    }
    tracks
}

fn waypoints(
    specs: &[super::WaypointSpec],
    target: &Target,
    path: &str,
    p: &mut Problems,
) -> Option<Vec<Key>> {
    if specs.is_empty() {
        p.add(
            format!("{path}.waypoints"),
            "is empty, expected at least one",
        );
        return None;
    }
    let mut keys = vec![Key {
        t: 0.0,
        at: target.midpoint(),
        heading: target.pose.to_angle(),
    }];
    let mut ok = true;
    for (j, w) in specs.iter().enumerate() {
        let path = format!("{path}.waypoints[{j}]");
        let previous = keys[keys.len() - 1];
        let fine = p.finite(&format!("{path}.t"), w.t)
            & p.point(&format!("{path}.at"), w.at)
            & w.heading_deg
                .is_none_or(|h| p.finite(&format!("{path}.heading_deg"), h));
        if !fine {
            ok = false;
            continue;
        }
        if w.t <= previous.t {
            p.add(
                format!("{path}.t"),
                format!(
                    "is {}, expected a time after {} (the {})",
                    w.t,
                    previous.t,
                    if j == 0 {
                        "start, where `targets` puts it"
                    } else {
                        "previous waypoint's"
                    }
                ),
            );
            ok = false;
            continue;
        }
        keys.push(Key {
            t: w.t,
            at: DVec2::from(w.at),
            heading: w.heading_deg.map_or(previous.heading, |h| h.to_radians()),
        });
    }
    ok.then_some(keys)
}

fn random_walk(
    w: &RandomWalkSpec,
    target: &Target,
    targets: &[Target],
    obstacles: &[Obstacle],
    path: &str,
    p: &mut Problems,
) -> Option<Vec<Key>> {
    let path = format!("{path}.random_walk");
    let mut ok = true;
    let mut positive = |name: &str, v: f64| {
        let field = format!("{path}.{name}");
        if !p.finite(&field, v) {
            ok = false;
        } else if v <= 0.0 {
            p.add(field, format!("is {v}, must be positive"));
            ok = false;
        }
    };
    positive("speed_mps", w.speed_mps);
    positive("step_s", w.step_s);
    positive("duration_s", w.duration_s);
    if p.finite(&format!("{path}.turn_deg"), w.turn_deg) {
        if !(0.0..=180.0).contains(&w.turn_deg) {
            p.add(
                format!("{path}.turn_deg"),
                format!("is {}, expected a value in [0, 180]", w.turn_deg),
            );
            ok = false;
        }
    } else {
        ok = false;
    }
    if ok && w.duration_s / w.step_s > MAX_WALK_STEPS {
        p.add(
            format!("{path}.duration_s"),
            format!(
                "is {} s, more than {MAX_WALK_STEPS} steps of {} s; take longer steps",
                w.duration_s, w.step_s
            ),
        );
        ok = false;
    }
    let within = match w.within {
        Some([lo, hi]) => {
            let field = format!("{path}.within");
            if !(p.point(&field, lo) && p.point(&field, hi)) {
                None
            } else if lo[0] >= hi[0] || lo[1] >= hi[1] {
                p.add(
                    field,
                    format!("is [{lo:?}, {hi:?}], expected [[x_min, y_min], [x_max, y_max]] with min < max"),
                );
                None
            } else {
                Some((DVec2::from(lo), DVec2::from(hi)))
            }
        }
        None => crate::model::bounds(
            targets
                .iter()
                .flat_map(|t| [t.a, t.b])
                .chain(obstacles.iter().flat_map(|o| o.points.iter().copied())),
        ),
    };
    let within = within?;
    ok.then(|| {
        RandomWalk {
            speed_mps: w.speed_mps,
            turn: w.turn_deg.to_radians(),
            step_s: w.step_s,
            duration_s: w.duration_s,
            seed: w.seed,
            within,
            face_motion: w.face_motion,
        }
        .keys(target, obstacles)
    })
}
