//! The slice planner (paper §8.1): one 2D problem per flying altitude, candidates from the
//! foundation's BCPF sampler, a pan-tilt sweep at each, configurations merged across altitudes,
//! greedy set cover (over the band and over each altitude's share of it, the fewest cameras
//! winning), then pan-tilt optimisation of the chosen cameras.

use crate::coverage::{Coverage3, Pose3};
use crate::scene::Rect;
use crate::slice::ranges;
use crate::sweep::{sweep, Configuration3};
use argus_core::bcpf::Bcpf;
use argus_core::candidates::BcpfSampling;
use argus_core::file::{
    Plan, PlanTolerance, PlannedCamera, SetSystem, Stats, Uncoverable, PLAN_FORMAT,
};
use argus_core::geometry::{normalize_signed, point_segment_distance, Segment};
use argus_core::planner::{failure_key, tally, windows, Selector};
use argus_core::set_cover::{greedy, CandidateSet};
use argus_core::{Camera, PlanError, Scenario};
use glam::DVec3;
use rayon::prelude::*;
use std::collections::HashMap;

/// The method name written to plan files.
pub const METHOD: &str = "slice";

/// The plan's `method` when the slice planner selects the optimum ([`Selector::Exact`]).
pub const METHOD_EXACT: &str = "slice-exact";

/// How to plan in 3D.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Angular step of BCPF sampling per slice, radians (default 0.1).
    pub eps_a: f64,
    /// Radial step of BCPF sampling, metres (default: the slice's range, boundary only).
    pub eps_r: Option<f64>,
    /// Record the planning time in `stats.seconds`.
    pub timings: bool,
    /// How far inside every limit candidates and poses are placed, so that a drone a little
    /// off its planned pose still covers its targets.
    pub margin: Margin,
    /// How far a camera stays from every wall, roof edge and person, metres (default 1): a
    /// drone is not a point, and one planned 0.3 m from a wall hits it. A candidate is dropped
    /// when a wall's footprint comes within this distance horizontally while the wall reaches
    /// within it of the altitude. 0 keeps every candidate, as the paper's model has them;
    /// negative or non-finite values are refused ([`PlanError::InvalidOption`]).
    pub standoff_m: f64,
    /// How the cameras are chosen from the configurations: greedy (the default; the fewest of
    /// greedy over the band and over each altitude's share), or the optimum over the same
    /// configurations ([`argus_core::set_cover::exact`], the plan's method then
    /// [`METHOD_EXACT`], its stats the LP bound and whether the optimum is proven).
    pub selector: Selector,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            eps_a: 0.1,
            eps_r: None,
            timings: false,
            margin: Margin::default(),
            standoff_m: 1.0,
            selector: Selector::default(),
        }
    }
}

/// A planning margin: candidates are sampled on the slice BCPFs of a camera whose range is
/// narrowed by `length_m` at both ends and whose angle limits (φ, elevation, gimbal) by
/// `angle`, and the sweep fits targets into angles of view narrowed by `angle` on every side.
/// Coverage itself is always the exact predicate with the real limits; the margin only keeps
/// the chosen poses away from them. The BCPF sampling of the paper puts candidates on the
/// field's boundary, where a millimetre off loses the target: a simulated drone showed it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margin {
    /// Metres (default 0.1).
    pub length_m: f64,
    /// Radians (default 1°).
    pub angle: f64,
}

impl Default for Margin {
    fn default() -> Self {
        Margin {
            length_m: 0.1,
            angle: 1f64.to_radians(),
        }
    }
}

impl Margin {
    /// No margin: poses on the limits, as the paper's sampling has them.
    pub const NONE: Margin = Margin {
        length_m: 0.0,
        angle: 0.0,
    };

    /// `camera` with every limit moved inwards by the margin (never past the middle of its
    /// range).
    pub fn narrow(&self, camera: &Camera) -> Camera {
        let (m, a) = (self.length_m, self.angle);
        let half = (camera.r_max - camera.r_min) * 0.5;
        Camera {
            r_min: if camera.r_min > 0.0 {
                camera.r_min + m.min(half)
            } else {
                0.0
            },
            r_max: camera.r_max - m.min(half),
            max_view_angle: (camera.max_view_angle - a).max(camera.max_view_angle * 0.5),
            max_elevation: (camera.max_elevation - a).max(camera.max_elevation * 0.5),
            aov: (camera.aov - 2.0 * a).max(camera.aov * 0.5),
            vertical_aov: (camera.vertical_aov - 2.0 * a).max(camera.vertical_aov * 0.5),
            tilt_min: camera.tilt_min + a.min((camera.tilt_max - camera.tilt_min) * 0.5),
            tilt_max: camera.tilt_max - a.min((camera.tilt_max - camera.tilt_min) * 0.5),
            tolerance: camera.tolerance,
        }
    }
}

/// A candidate location: where, and which target's slice BCPF it was sampled on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate3 {
    /// Position; `z` is the slice's altitude.
    pub position: DVec3,
    /// The target whose BCPF produced it.
    pub source: usize,
}

/// Plan the fewest drones that fully cover every coverable target of a 3D `scenario`.
///
/// Deterministic: the same scenario and options give the same plan whatever the number of
/// rayon threads. Every camera's `covers` passes [`Coverage3::check`] at the pose exactly as
/// written.
///
/// ```
/// use argus_3d::{plan, Options};
/// use argus_core::{Camera, Obstacle, Scenario, Target};
/// use glam::DVec2;
/// // Two people facing a 2.5 m wall 2 m away; seen from at least 5 m, within 60° of their
/// // facing, so from beyond the wall.
/// let person = |id: &str, x: f64| {
///     Target::facing_left(id, DVec2::new(x, 0.0), DVec2::new(x + 0.5, 0.0)).standing(0.0, 1.8)
/// };
/// let s = Scenario {
///     name: "wall".into(),
///     camera: Camera {
///         r_min: 5.0,
///         max_view_angle: 60f64.to_radians(),
///         ..Camera::new_deg(90.0, 25.0)
///     },
///     targets: vec![person("p1", 0.0), person("p2", 2.0)],
///     obstacles: vec![Obstacle {
///         id: "wall".into(),
///         points: vec![DVec2::new(-30.0, 2.0), DVec2::new(30.0, 2.0)],
///         closed: false,
///         height: Some(2.5),
///     }],
///     fleet: None,
///     altitudes: Default::default(),
///     tracks: Vec::new(),
///     origin: None,
/// };
/// let p = plan(&s, &Options::default()).unwrap();
/// assert_eq!(p.cameras.len(), 1);
/// let z = p.cameras[0].position.z.unwrap();
/// assert!(z > 2.5, "flies over the wall: {z}");
/// assert!(argus_3d::verify(&s, &p).passed());
///
/// // The optimum over the same configurations: never more cameras, and proven here.
/// use argus_core::planner::Selector;
/// let exact = Options {
///     selector: Selector::Exact { time_limit: None },
///     ..Options::default()
/// };
/// let best = plan(&s, &exact).unwrap();
/// assert_eq!(best.method, argus_3d::METHOD_EXACT);
/// assert_eq!(best.stats.optimal, Some(true));
/// assert!(best.cameras.len() <= p.cameras.len());
/// assert!(argus_3d::verify(&s, &best).passed());
/// ```
pub fn plan(scenario: &Scenario, options: &Options) -> Result<Plan, PlanError> {
    plan_impl(scenario, options, false).map(|(plan, _)| plan)
}

/// [`plan`], also returning the configurations the cameras were selected from (after merging
/// the slices), for `argus plan --dump-set-system`.
pub fn plan_with_set_system(
    scenario: &Scenario,
    options: &Options,
) -> Result<(Plan, SetSystem), PlanError> {
    plan_impl(scenario, options, true).map(|(plan, sets)| (plan, sets.unwrap_or_default()))
}

fn plan_impl(
    scenario: &Scenario,
    options: &Options,
    with_sets: bool,
) -> Result<(Plan, Option<SetSystem>), PlanError> {
    argus_core::planner::check_sampling(options.eps_a, options.eps_r)?;
    if !(options.standoff_m >= 0.0 && options.standoff_m.is_finite()) {
        return Err(PlanError::InvalidOption {
            option: "standoff",
            message: format!(
                "is {}, must be a non-negative number of metres",
                options.standoff_m
            ),
        });
    }
    if let Selector::Exact { time_limit } = options.selector {
        argus_core::planner::check_time_limit(time_limit)?;
    }
    let started = std::time::Instant::now();
    let coverage = Coverage3::new(scenario);
    let view = options.margin.narrow(&scenario.camera);
    let candidates = candidates(&coverage, options);
    let configurations: Vec<Configuration3> = candidates
        .par_iter()
        .flat_map_iter(|c| sweep(&coverage, &view, c.position))
        .collect();
    let swept = configurations.len();
    let (kept, found) = merge(&coverage, configurations);
    let sets: Vec<CandidateSet<'_>> = kept
        .iter()
        .map(|c| CandidateSet {
            elements: &c.covers,
            cost: c.deviation,
        })
        .collect();
    let n = scenario.targets.len();
    let midpoints: Vec<_> = scenario.targets.iter().map(|t| t.midpoint()).collect();
    let (chosen, lower_bound, optimal) =
        options
            .selector
            .choose(n, &sets, &windows(&midpoints), || select(n, &found, &sets))?;
    let set_system = with_sets.then(|| {
        let mut sets = SetSystem::new(scenario);
        for c in &kept {
            sets.push(
                c.position.to_array().into(),
                c.pan_deg,
                Some(c.tilt_deg),
                &c.covers,
            );
        }
        sets
    });
    let mut coverable = vec![false; n];
    for c in &kept {
        for &t in &c.covers {
            coverable[t as usize] = true;
        }
    }
    let cameras = chosen
        .par_iter()
        .map(|&i| optimise(&coverage, &view, &kept[i]))
        .collect::<Vec<_>>()
        .into_iter()
        .enumerate()
        .map(|(k, c)| PlannedCamera {
            id: format!("c{}", k + 1),
            position: c.position.to_array().into(),
            heading_deg: c.pan_deg,
            tilt_deg: Some(c.tilt_deg),
            covers: c
                .covers
                .iter()
                .map(|&t| scenario.targets[t as usize].id.clone())
                .collect(),
        })
        .collect();
    let uncoverable = (0..n)
        .filter(|&t| !coverable[t])
        .map(|t| Uncoverable {
            target: scenario.targets[t].id.clone(),
            reason: explain_uncoverable(&coverage, &candidates, t),
        })
        .collect();
    let plan = Plan {
        format: PLAN_FORMAT.to_string(),
        scenario: scenario.name.clone(),
        origin: scenario.origin,
        method: match options.selector {
            Selector::Greedy | Selector::NearOptimal => METHOD,
            Selector::Exact { .. } => METHOD_EXACT,
        }
        .to_string(),
        cameras,
        uncoverable,
        stats: Stats {
            candidates: candidates.len(),
            configurations: swept,
            seconds: options.timings.then(|| started.elapsed().as_secs_f64()),
            lower_bound,
            optimal,
        },
        routes: Vec::new(),
        tolerance: PlanTolerance::of(scenario.camera.tolerance),
    };
    Ok((plan, set_system))
}

/// Candidates of every slice: for each altitude and target, BCPF sampling with the slice's
/// horizontal ranges, in (altitude, target) order.
pub fn candidates(coverage: &Coverage3<'_>, options: &Options) -> Vec<Candidate3> {
    let scenario = coverage.scenario();
    let camera = options.margin.narrow(&scenario.camera);
    let levels = scenario.altitudes.levels();
    let jobs: Vec<(f64, usize)> = levels
        .iter()
        .flat_map(|&h| (0..scenario.targets.len()).map(move |t| (h, t)))
        .collect();
    let per_job: Vec<Vec<Candidate3>> = jobs
        .par_iter()
        .map(|&(h, t)| {
            let rect = &coverage.scene().features[t];
            let Some(cam) = slice_camera(&camera, rect, h) else {
                return Vec::new();
            };
            let sampling = BcpfSampling {
                eps_a: options.eps_a,
                eps_r: options.eps_r,
            };
            let mut near = Vec::new();
            sampling
                .sample(&scenario.targets[t], &cam)
                .into_iter()
                .map(|p| p.extend(h))
                .filter(|&p| clear_of_walls(coverage, p, options.standoff_m, &mut near))
                .map(|position| Candidate3 {
                    position,
                    source: t,
                })
                .collect()
        })
        .collect();
    per_job.into_iter().flatten().collect()
}

/// Whether a drone at `p` keeps `standoff` from every wall (obstacles' and targets'): no wall
/// both within `standoff` horizontally and reaching within `standoff` of `p`'s height. `near`
/// is scratch.
fn clear_of_walls(coverage: &Coverage3<'_>, p: DVec3, standoff: f64, near: &mut Vec<u32>) -> bool {
    if standoff <= 0.0 {
        return true;
    }
    let q = p.truncate();
    coverage.walls_near(q, standoff, near);
    let walls_clear = near.iter().all(|&w| {
        let r = &coverage.scene().walls[w as usize].rect;
        let beside = r.z0 < p.z + standoff && r.z1 > p.z - standoff;
        !(beside && point_segment_distance(q, &Segment::new(r.a, r.b)) < standoff)
    });
    // Nor inside a closed obstacle or within `standoff` above its roof.
    let over_roof = coverage
        .scene()
        .inside_obstacle(p - DVec3::Z * standoff)
        .is_some();
    walls_clear && !over_roof
}

/// The 2D camera of one slice for one target: the horizontal ranges of [`ranges`].
fn slice_camera(camera: &Camera, rect: &Rect, h: f64) -> Option<Camera> {
    let (lo, hi) = ranges(camera, rect, h)?;
    Some(Camera {
        r_min: lo,
        r_max: hi,
        ..*camera
    })
}

/// Merge the slices: one configuration per cover set, the one nearest the preferred altitude
/// (else the lowest), then the least deviation, then the earliest; each then checked exactly,
/// keeping only the targets [`Coverage3::check`] accepts.
fn merge(
    coverage: &Coverage3<'_>,
    configurations: Vec<Configuration3>,
) -> (Vec<Configuration3>, Vec<Vec<f64>>) {
    let preferred = coverage.scenario().altitudes.preferred;
    let rank = |c: &Configuration3| match preferred {
        Some(h) => (c.position.z - h).abs(),
        None => c.position.z,
    };
    // Per cover set: the configuration kept, and every altitude it was found at.
    let mut best: HashMap<&[u32], (usize, Vec<f64>)> = HashMap::new();
    for (i, c) in configurations.iter().enumerate() {
        let z = c.position.z;
        best.entry(&c.covers)
            .and_modify(|(j, found)| {
                let o = &configurations[*j];
                let better = rank(c)
                    .total_cmp(&rank(o))
                    .then(c.deviation.total_cmp(&o.deviation))
                    .is_lt();
                if better {
                    *j = i;
                }
                if !found.contains(&z) {
                    found.push(z);
                }
            })
            .or_insert((i, vec![z]));
    }
    let mut distinct: Vec<(usize, Vec<f64>)> = best.into_values().collect();
    distinct.sort_unstable_by_key(|d| d.0);
    distinct
        .into_par_iter()
        .filter_map(|(i, found)| {
            let c = &configurations[i];
            let pose = c.pose();
            let covers: Vec<u32> = c
                .covers
                .iter()
                .copied()
                .filter(|&t| coverage.check(&pose, t as usize).is_ok())
                .collect();
            (!covers.is_empty()).then(|| {
                let kept = Configuration3 {
                    deviation: coverage.deviation(&pose, &covers),
                    covers,
                    ..c.clone()
                };
                (kept, found)
            })
        })
        .unzip()
}

/// Greedy over the whole band, and over the configurations each single altitude offers (those
/// whose cover set was found at that altitude): the fewest cameras that cover as much as the
/// band's greedy win, the band on ties. Greedy over the merged slices can need more cameras
/// than over one of them, its early picks mixing altitudes; this way the band needs no more
/// than greedy over any one altitude's share of its configurations. `found` holds, per set,
/// the altitudes its cover set was found at.
fn select(n: usize, found: &[Vec<f64>], sets: &[CandidateSet<'_>]) -> Vec<usize> {
    let mut levels: Vec<f64> = found.iter().flatten().copied().collect();
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    let band = greedy(n, sets);
    if levels.len() < 2 {
        return band;
    }
    let covered = |chosen: &[usize]| {
        let mut seen = vec![false; n];
        for &i in chosen {
            for &t in sets[i].elements {
                seen[t as usize] = true;
            }
        }
        seen.into_iter().filter(|&c| c).count()
    };
    let all = covered(&band);
    let singles: Vec<Vec<usize>> = levels
        .par_iter()
        .map(|h| {
            let at: Vec<usize> = (0..sets.len()).filter(|&i| found[i].contains(h)).collect();
            let subset: Vec<CandidateSet<'_>> = at.iter().map(|&i| sets[i]).collect();
            greedy(n, &subset).into_iter().map(|k| at[k]).collect()
        })
        .collect();
    singles
        .into_iter()
        .filter(|chosen| covered(chosen) == all)
        .fold(band, |best, chosen| {
            if chosen.len() < best.len() {
                chosen
            } else {
                best
            }
        })
}

/// Pan-tilt optimisation of a chosen camera: move the optical axis towards the direction that
/// best centres the covered targets (the mean of the unit vectors to their centres, within the
/// gimbal's limits), as far as every covered target stays fully covered with no less frame
/// margin than before or than `view` asks, halving the step until it does.
fn optimise(coverage: &Coverage3<'_>, view: &Camera, c: &Configuration3) -> Configuration3 {
    let cam = view;
    let p = c.position;
    let worst = |pose: &Pose3| {
        c.covers
            .iter()
            .map(|&t| coverage.frame_excess(pose, &coverage.scene().features[t as usize]))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let margin = (coverage.scenario().camera.aov - view.aov) * 0.5;
    let allowed = worst(&c.pose()).max(-margin);
    let mean: DVec3 = c
        .covers
        .iter()
        .map(|&t| (coverage.scene().features[t as usize].centre() - p).normalize())
        .sum();
    let aim = Pose3::looking_at(p, p + mean);
    let goal = (
        normalize_signed(aim.pan - c.pan_deg.to_radians()),
        aim.tilt.clamp(cam.tilt_min, cam.tilt_max) - c.tilt_deg.to_radians(),
    );
    let mut step = 1.0;
    for _ in 0..8 {
        let pan_deg = normalize_signed(c.pan_deg.to_radians() + goal.0 * step).to_degrees();
        let tilt_deg = (c.tilt_deg.to_radians() + goal.1 * step).to_degrees();
        let pose = Pose3::from_degrees(p, pan_deg, tilt_deg);
        let ok = worst(&pose) <= allowed
            && c.covers
                .iter()
                .all(|&t| coverage.check(&pose, t as usize).is_ok());
        let deviation = coverage.deviation(&pose, &c.covers);
        if ok && deviation < c.deviation {
            return Configuration3 {
                pan_deg,
                tilt_deg,
                deviation,
                ..c.clone()
            };
        }
        step *= 0.5;
    }
    c.clone()
}

/// Why no configuration covers target `t`: no altitude allows the range, or the conditions
/// that fail at its own candidates, aiming straight at it (tallied, most frequent first).
pub fn explain_uncoverable(
    coverage: &Coverage3<'_>,
    candidates: &[Candidate3],
    t: usize,
) -> String {
    argus_core::planner::at_tolerance(
        why_uncoverable(coverage, candidates, t),
        coverage.pose_tolerance(),
    )
}

fn why_uncoverable(coverage: &Coverage3<'_>, candidates: &[Candidate3], t: usize) -> String {
    let scenario = coverage.scenario();
    let cam = &scenario.camera;
    let rect = &coverage.scene().features[t];
    let a = &scenario.altitudes;
    if a.levels().iter().all(|&h| ranges(cam, rect, h).is_none()) {
        return format!(
            "no altitude from {} m to {} m keeps all of it within r_max = {} m and {}° elevation",
            a.min,
            a.max,
            cam.r_max,
            cam.max_elevation.to_degrees()
        );
    }
    let keys: Vec<String> = candidates
        .iter()
        .filter(|c| c.source == t)
        .map(|c| {
            let aim = Pose3::looking_at(c.position, rect.centre());
            let pose = Pose3 {
                tilt: aim.tilt.clamp(cam.tilt_min, cam.tilt_max),
                ..aim
            };
            match coverage.check(&pose, t) {
                Ok(()) => "seen alone, but not with the sweep's pan and tilt".to_string(),
                Err(f) => failure_key(&f, scenario),
            }
        })
        .collect();
    if keys.is_empty() {
        let field = Bcpf::new(&scenario.targets[t], cam);
        let why = field
            .axis_interval()
            .err()
            .map_or("no candidate", |e| e.reason());
        return format!("no slice has a candidate for it: {why}");
    }
    format!(
        "no sampled location on its slices' BCPFs sees all of it ({} tried): {}",
        keys.len(),
        tally(keys)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_needs_no_more_cameras_than_one_altitude_s_share() {
        // At 1 m a set of four tempts greedy, which then needs two more; at 2 m two sets do.
        let elements: [&[u32]; 5] = [&[1, 2, 3, 4], &[0], &[5], &[0, 1, 2], &[3, 4, 5]];
        let found = vec![vec![1.0], vec![1.0], vec![1.0], vec![2.0], vec![2.0]];
        let sets: Vec<CandidateSet<'_>> = elements
            .iter()
            .map(|e| CandidateSet {
                elements: e,
                cost: 0.0,
            })
            .collect();
        assert_eq!(
            greedy(6, &sets),
            vec![0, 1, 2],
            "plain greedy over the band"
        );
        assert_eq!(select(6, &found, &sets), vec![3, 4]);
        // A share that does not cover what the band covers does not count.
        let found = vec![vec![1.0], vec![1.0], vec![1.0], vec![2.0], vec![1.0]];
        assert_eq!(select(6, &found, &sets), vec![0, 1, 2]);
    }
}
