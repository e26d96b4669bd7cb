//! Keeping the targets in view between replans by local search ([`refine_all`]): every
//! [`REFINE_S`] each tracking drone tries the poses a short way from its configuration, turned
//! a little either way, and each drone in transit, whose way is fixed, every pan and tilt of
//! its camera; the fleet takes them together, greedily, for the targets they cover where the
//! targets will be by then — by the coverage predicate, not by carrying a configuration along
//! with its group (which keeps what it covered only while the targets keep their formation).

use crate::checker::Checker;
use crate::path::clear_beside;
use crate::surveil::SPACING_M;
use crate::watch::Watch;
use argus_core::geometry::normalize_signed;
use glam::{DVec2, DVec3};

/// How often a tracking drone searches for a better pose, s; the rings of the search are as
/// far as it flies at cruise speed in this time. On the walking plazas of seeds 5–8 with 20
/// drones replanning every 2 s (120 s), searching every 0.5 s covers 65.6 % of the walkers,
/// every 1 s 62.8 % and every 0.25 s 64.9 %.
pub const REFINE_S: f64 = 0.5;

/// How much narrower than the real camera the search's predicate is: a pose is chosen for
/// the targets it keeps in view while the drone, flying there, lags it by a metre or a few
/// degrees (docs/results.md, "Moving targets", has what it gains).
pub const REFINE_MARGIN: argus_3d::Margin = argus_3d::Margin {
    length_m: 1.0,
    angle: 5.0 * std::f64::consts::PI / 180.0,
};

/// The rings of the search, as shares of the distance flown in [`REFINE_S`] at cruise speed:
/// eight poses on each, at every 45°.
pub const RINGS: [f64; 3] = [0.25, 0.5, 1.0];

/// The pan turns tried at every position of the search, degrees, the unturned first.
pub const TURNS_DEG: [f64; 5] = [0.0, -15.0, 15.0, -30.0, 30.0];

/// The pans a drone in transit tries, at every 22.5°.
const LOOK_PANS: usize = 16;

/// The gimbal tilts a drone in transit tries, degrees (negative looks down).
pub const LOOK_TILTS_DEG: [f64; 5] = [-5.0, -20.0, -35.0, -50.0, -65.0];

/// A pose a drone may take at a local search, with what its camera covers there.
#[derive(Debug, Clone)]
struct Candidate {
    at: DVec3,
    yaw: f64,
    tilt: f64,
    /// Whether it is elsewhere than the watch's position.
    moved: bool,
    /// How far it is from the watch's pose: the share of the reach moved and of 30° turned.
    cost: f64,
    /// The targets it covers (ascending).
    covers: Vec<usize>,
}

/// The poses a watching drone tries: its position and those on [`RINGS`] about it within
/// `reach_m`, each at the pans [`TURNS_DEG`] from its pan; a moved one [`SPACING_M`] from
/// every position in `others`, its straight way from the watch clear by `w.clearance_m`
/// ([`clear_beside`]). The first is the watch's own pose.
fn search(checker: &Checker<'_>, w: &Watch, reach_m: f64, others: &[DVec3]) -> Vec<Candidate> {
    let now = checker.scenario();
    let positions = std::iter::once(w.position).chain(RINGS.iter().flat_map(|share| {
        (0..8).map(move |j| {
            let dir = DVec2::from_angle(j as f64 * std::f64::consts::FRAC_PI_4);
            w.position + (dir * share * reach_m).extend(0.0)
        })
    }));
    let mut out = Vec::new();
    for at in positions {
        let moved = at.distance(w.position);
        let spaced = others.iter().all(|o| o.distance(at) >= SPACING_M);
        if moved > 0.0 && !(spaced && clear_beside(now, w.position, at, w.clearance_m)) {
            continue;
        }
        for turn in TURNS_DEG {
            let yaw = normalize_signed(w.yaw + f64::to_radians(turn));
            out.push(Candidate {
                at,
                yaw,
                tilt: w.tilt,
                moved: moved > 0.0,
                cost: moved / reach_m.max(1e-9) + f64::abs(turn) / 30.0,
                covers: checker.covered(at, yaw, w.tilt),
            });
        }
    }
    out
}

/// The poses a drone in transit that will be at `at` tries: every pan at 22.5° and tilt of
/// [`LOOK_TILTS_DEG`] (level in 2D), the earlier pan, then tilt, first.
fn looks(checker: &Checker<'_>, at: DVec3) -> Vec<Candidate> {
    let now = checker.scenario();
    let tilts: &[f64] = if now.is_3d() { &LOOK_TILTS_DEG } else { &[0.0] };
    let mut out = Vec::new();
    for j in 0..LOOK_PANS {
        let yaw = normalize_signed(j as f64 * std::f64::consts::TAU / LOOK_PANS as f64);
        for tilt in tilts.iter().map(|d| d.to_radians()) {
            out.push(Candidate {
                at,
                yaw,
                tilt,
                moved: false,
                cost: 0.0,
                covers: checker.covered(at, yaw, tilt),
            });
        }
    }
    out
}

/// The local search of the whole fleet, by `checker` (the scene as it will be at `t_s`):
/// every watch of `watches` may move to one of the poses about it (its position and those on
/// [`RINGS`] within `reach_m`, each at the pans [`TURNS_DEG`] from its pan, a moved one
/// [`SPACING_M`] from the other watches and its straight way from the watch clear by
/// `w.clearance_m`, [`clear_beside`]), and every drone in transit that will be at one of
/// `transits` turns its camera to one of its pans (every 22.5°) and tilts
/// ([`LOOK_TILTS_DEG`]). The poses are taken greedily, one drone's at a time, for the
/// targets they add to those covered by the poses taken before: a watch's own targets count
/// twice, so that it keeps them, any other once, so that it takes in those who walk into its
/// view; among equals the nearest and least turned pose, then the earlier drone (the watches
/// before the transits). A moved pose must be [`SPACING_M`] from those taken. A watch that adds
/// nothing keeps its pose. Each watch's targets become those it covers at its new pose,
/// anchored on their poses in the checker's scene; returns the pan and tilt of each drone in
/// transit (radians), `None` for one that adds nothing.
///
/// ```
/// use argus_sim::{checker::Checker, refine::refine_all, watch::Watch};
/// use glam::{DVec2, DVec3};
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 60, "r_max": 10},
///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
///     "s.json", "s").unwrap();
/// let checker = Checker::new(&s);
/// // Behind the target, every pose within 4 m looks at its back.
/// let behind = Watch { position: DVec3::new(-3.0, 0.0, 2.0), yaw: 0.0, tilt: 0.0,
///     targets: vec![0], anchors: vec![(DVec2::ZERO, 0.0)], since_s: 0.0, clearance_m: 0.5 };
/// let mut w = behind.clone();
/// refine_all(&checker, &mut [&mut w], &[], 4.0, 1.0);
/// assert!(w.targets.is_empty());
/// assert_eq!((w.position, w.yaw), (behind.position, behind.yaw)); // it holds
/// // In front of it and looking south, 45° beside it: turned 30° (or moved), it is in view.
/// let beside = Watch { position: DVec3::new(3.0, 3.0, 2.0), yaw: -90f64.to_radians(),
///     ..behind.clone() };
/// let mut w = beside.clone();
/// refine_all(&checker, &mut [&mut w], &[], 4.0, 1.0);
/// assert_eq!((w.targets.as_slice(), w.since_s), (&[0][..], 1.0));
/// assert!(w.position.distance(beside.position) <= 4.0 + 1e-9);
/// // Two drones in front of it: it stays with the one whose own it is, listed second.
/// let (mut a, mut b) = (Watch { position: DVec3::new(4.0, 0.0, 2.0),
///     yaw: std::f64::consts::PI, ..behind.clone() },
///     Watch { position: DVec3::new(5.0, 3.0, 2.0), yaw: std::f64::consts::PI,
///     targets: vec![], anchors: vec![], ..behind.clone() });
/// refine_all(&checker, &mut [&mut b, &mut a], &[], 4.0, 1.0);
/// assert_eq!((a.targets.as_slice(), b.targets.as_slice()), (&[0][..], &[][..]));
/// // Passing 5 m in front of it, a drone in transit looks back at it (the first pan that
/// // sees it whole, 157.5°); one that a watch already has in view does not look for it.
/// let looks = refine_all(&checker, &mut [], &[DVec3::new(5.0, 0.0, 2.0)], 4.0, 1.0);
/// assert_eq!(looks[0].map(|l| l.0.to_degrees()), Some(157.5));
/// let mut a = Watch { targets: vec![0], ..a };
/// assert_eq!(refine_all(&checker, &mut [&mut a], &[DVec3::new(5.0, 0.0, 2.0)], 4.0, 1.0),
///     vec![None]);
/// ```
pub fn refine_all(
    checker: &Checker<'_>,
    watches: &mut [&mut Watch],
    transits: &[DVec3],
    reach_m: f64,
    t_s: f64,
) -> Vec<Option<(f64, f64)>> {
    let now = checker.scenario();
    let n = watches.len();
    let mut poses: Vec<Vec<Candidate>> = (0..n)
        .map(|k| {
            let others: Vec<DVec3> = (0..n)
                .filter(|&j| j != k)
                .map(|j| watches[j].position)
                .collect();
            search(checker, watches[k], reach_m, &others)
        })
        .collect();
    poses.extend(transits.iter().map(|&at| looks(checker, at)));
    let mut covered = vec![false; now.targets.len()];
    let mut taken: Vec<Option<usize>> = vec![None; poses.len()];
    let mut placed: Vec<DVec3> = Vec::new();
    loop {
        // The best pose of a drone not yet placed: (drone, pose, worth, cost).
        let mut best: Option<(usize, usize, usize, f64)> = None;
        for (d, candidates) in poses.iter().enumerate() {
            if taken[d].is_some() {
                continue;
            }
            let own = watches.get(d).map_or(&[][..], |w| w.targets.as_slice());
            for (j, c) in candidates.iter().enumerate() {
                if c.moved && placed.iter().any(|p| p.distance(c.at) < SPACING_M) {
                    continue;
                }
                let worth: usize = c
                    .covers
                    .iter()
                    .filter(|&&x| !covered[x])
                    .map(|x| if own.binary_search(x).is_ok() { 2 } else { 1 })
                    .sum();
                let better = match best {
                    None => worth > 0,
                    Some((_, _, w, cost)) => worth > w || (worth == w && c.cost < cost),
                };
                if better {
                    best = Some((d, j, worth, c.cost));
                }
            }
        }
        let Some((d, j, _, _)) = best else { break };
        taken[d] = Some(j);
        if d < n {
            placed.push(poses[d][j].at);
        }
        for &x in &poses[d][j].covers {
            covered[x] = true;
        }
    }
    for (k, w) in watches.iter_mut().enumerate() {
        // One that adds nothing keeps its own pose, the first of its list.
        let c = &poses[k][taken[k].unwrap_or(0)];
        w.anchors = c
            .covers
            .iter()
            .map(|&x| (now.targets[x].midpoint(), now.targets[x].pose.to_angle()))
            .collect();
        (w.position, w.yaw, w.since_s) = (c.at, c.yaw, t_s);
        w.targets = c.covers.clone();
    }
    taken[n..]
        .iter()
        .zip(&poses[n..])
        .map(|(j, candidates)| j.map(|j| (candidates[j].yaw, candidates[j].tilt)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four walkers in a row facing north: A, B and D are in view of a drone 8 m north of B;
    /// a drone to the west sees A and B, or, turned 30° to its right, C alone.
    fn row() -> argus_core::Scenario {
        let target = |id: &str, x: f64| {
            format!(
                r#"{{"id": "{id}", "a": [{}, 0], "b": [{}, 0], "facing": [0, 1]}}"#,
                x - 0.25,
                x + 0.25
            )
        };
        let targets = [("A", 0.0), ("B", 1.0), ("C", -2.3), ("D", 2.0)]
            .map(|(id, x)| target(id, x))
            .join(", ");
        argus_core::file::parse_scenario(
            &format!(
                r#"{{"format": "argus-scenario/1", "camera": {{"aov_deg": 20, "r_max": 10}},
                "targets": [{targets}]}}"#
            ),
            "row.json",
            "row",
        )
        .unwrap()
    }

    fn watch(x: f64, y: f64, yaw_deg: f64) -> Watch {
        Watch {
            position: DVec3::new(x, y, 0.0),
            yaw: yaw_deg.to_radians(),
            tilt: 0.0,
            targets: vec![],
            anchors: vec![],
            since_s: 0.0,
            clearance_m: 0.0,
        }
    }

    #[test]
    fn the_fleet_takes_the_best_pose_first_not_the_first_drones() {
        let s = row();
        let checker = Checker::new(&s);
        let (mut west, mut north) = (watch(-2.0, 5.0, -63.6), watch(1.0, 8.0, -90.0));
        assert_eq!(checker.covered(west.position, west.yaw, 0.0), vec![0, 1]);
        assert_eq!(
            checker.covered(north.position, north.yaw, 0.0),
            vec![0, 1, 3]
        );
        // Drone by drone, the western one would keep A and B and leave the northern one D
        // alone, and C out of view. Together, the northern drone's three go first and the
        // western one turns to C: all four are in view.
        refine_all(&checker, &mut [&mut west, &mut north], &[], 0.0, 1.0);
        assert_eq!(north.targets, vec![0, 1, 3]);
        assert_eq!(west.targets, vec![2]);
        assert!((west.yaw.to_degrees() + 93.6).abs() < 1e-9);
    }
}
