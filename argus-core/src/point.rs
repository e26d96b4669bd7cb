//! The point-model baseline, "blips on the radar" (paper §7.1): what a planner that knows only
//! where targets are would do.
//!
//! Each target is its midpoint `M`; a camera at `P` with heading `α` "covers" it when
//! `r_min ≤ |P − M| ≤ r_max` and `M` is within `θ / 2` of `α`. No facing, no width, no
//! occlusion. Candidates are the points of each range circle (`r_max` and, if positive, `r_min`
//! around every midpoint) at arc-length spacing `eps_a · r_max`, plus every crossing of two of
//! those circles; the angular sweep takes the maximal cliques of the heading arcs
//! `[β − θ/2, β + θ/2]` (β the bearing of `M`), and greedy set cover selects.
//!
//! The plan it writes claims those covers. `argus verify` then checks them with the real
//! predicate and reports, per target, why the point model was wrong (seen from behind,
//! occluded, too wide for the view): the paper's headline comparison. The plan is reported,
//! not repaired.

use crate::file::{Plan, PlannedCamera, Stats};
use crate::geometry::{normalize_pos, normalize_signed, polar, Curve};
use crate::model::Scenario;
use crate::set_cover::{greedy, CandidateSet};
use crate::sweep::arc_cliques;
use glam::DVec2;
use std::f64::consts::TAU;

/// The plan file's `method` for point-model plans.
pub const METHOD: &str = "point";

/// Plan `scenario` under the point model, with circle sampling step `eps_a` radians.
///
/// ```
/// use argus_core::{point, verify, Camera, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![
///         Target::facing_left("north", DVec2::new(0.0, 0.1), DVec2::new(1.0, 0.1)),
///         Target::facing_left("south", DVec2::new(1.0, -0.1), DVec2::new(0.0, -0.1)),
///     ],
///     ..Scenario::new("back to back", Camera::new_deg(90.0, 10.0))
/// };
/// let p = point::plan(&s, 0.1);
/// assert_eq!(p.cameras.len(), 1); // two blips, one camera...
/// assert!(!verify(&s, &p).passed()); // ...but one of them faces away from it.
/// ```
pub fn plan(scenario: &Scenario, eps_a: f64) -> Plan {
    let cam = &scenario.camera;
    let blips: Vec<DVec2> = scenario.targets.iter().map(|t| t.midpoint()).collect();
    let candidates = candidates(&blips, cam.r_min, cam.r_max, eps_a);
    let tol = scenario.tolerance();
    let mut configurations: Vec<(DVec2, f64, Vec<u32>)> = Vec::new();
    for &p in &candidates {
        let seen: Vec<(u32, f64)> = blips
            .iter()
            .enumerate()
            .filter(|(_, m)| {
                let d = p.distance(**m);
                d <= cam.r_max + tol.length && d >= cam.r_min - tol.length && d > 0.0
            })
            .map(|(t, m)| (t as u32, polar(*m - p)))
            .collect();
        if seen.is_empty() {
            continue;
        }
        if cam.aov >= TAU {
            configurations.push((p, 0.0, seen.iter().map(|s| s.0).collect()));
            continue;
        }
        let arcs: Vec<(f64, f64)> = seen
            .iter()
            .map(|&(_, b)| (normalize_pos(b - cam.aov * 0.5), cam.aov))
            .collect();
        arc_cliques(&arcs, |active, centre, _| {
            let covers = seen
                .iter()
                .zip(active)
                .filter(|(_, &a)| a)
                .map(|(s, _)| s.0)
                .collect();
            configurations.push((p, normalize_signed(centre), covers));
        });
    }
    let sets: Vec<CandidateSet<'_>> = configurations
        .iter()
        .map(|c| CandidateSet {
            elements: &c.2,
            cost: 0.0,
        })
        .collect();
    let chosen = greedy(blips.len(), &sets);
    let cameras = chosen
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            let (p, heading, covers) = &configurations[i];
            PlannedCamera {
                id: format!("c{}", k + 1),
                position: p.to_array().into(),
                heading_deg: heading.to_degrees(),
                tilt_deg: None,
                covers: covers
                    .iter()
                    .map(|&t| scenario.targets[t as usize].id.clone())
                    .collect(),
            }
        })
        .collect();
    Plan {
        cameras,
        stats: Stats {
            candidates: candidates.len(),
            configurations: configurations.len(),
            ..Default::default()
        },
        ..Plan::new(scenario, METHOD)
    }
}

/// Points on every range circle around the blips, and the crossings of every two circles.
fn candidates(blips: &[DVec2], r_min: f64, r_max: f64, eps_a: f64) -> Vec<DVec2> {
    let circle = |centre: DVec2, radius: f64| Curve::Arc {
        centre,
        radius,
        start: 0.0,
        sweep: TAU,
    };
    // Samples on the inside edge of the annulus, so rounding keeps each point in range.
    let inset = 1e-6 * r_max;
    let rings: Vec<(f64, f64)> = [(r_max, r_max - inset), (r_min, r_min + inset)]
        .into_iter()
        .filter(|&(r, _)| r > 0.0)
        .collect();
    let mut out = Vec::new();
    for &m in blips {
        for &(_, sampled) in &rings {
            out.extend(circle(m, sampled).sample(eps_a * r_max).skip(1));
        }
    }
    let circles: Vec<Curve> = blips
        .iter()
        .flat_map(|&m| rings.iter().map(move |&(r, _)| circle(m, r)))
        .collect();
    for (i, c) in circles.iter().enumerate() {
        for d in &circles[i + 1..] {
            out.extend(c.crossings(d).into_iter().map(|x| x.point));
        }
    }
    out
}
