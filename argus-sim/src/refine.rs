//! Keeping a watch's targets in view between replans by local search: every [`REFINE_S`] a
//! tracking drone tries the poses a short way from its configuration, turned a little either
//! way, and takes the one that covers the most of its targets where they will be by the time
//! it is there — by the coverage predicate, not by carrying the configuration along with the
//! group (which keeps what the configuration covered only while the targets keep their
//! formation). A drone in transit, whose way is fixed, turns its camera to the targets no watch
//! has ([`look`]).

use crate::checker::Checker;
use crate::path::clear_beside;
use crate::surveil::SPACING_M;
use crate::watch::Watch;
use argus_core::geometry::{normalize_signed, point_segment_distance};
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

/// The pan turns tried at every position of the search, degrees.
pub const TURNS_DEG: [f64; 5] = [-30.0, -15.0, 0.0, 15.0, 30.0];

/// The best pose near `w`'s configuration: of the positions on [`RINGS`] about it (and it),
/// each at the pans [`TURNS_DEG`] from its pan, the one worth most by `checker` (the scene as
/// it will be): each of `w`'s targets it covers counts twice, each other one not `claimed` (by
/// another drone's watch) once, so that a drone keeps its own and takes in those that walk
/// into its view. A position must be [`SPACING_M`] from every pose in `others` and its
/// straight way from the configuration clear by `w.clearance_m` ([`clear_beside`]); among
/// equals the nearest and least turned wins. `reach_m` is the outer ring's radius. Returns the
/// position, the pan, and the targets it covers that are `w`'s or not claimed (ascending).
///
/// ```
/// use argus_sim::{checker::Checker, refine::refine, watch::Watch};
/// use glam::{DVec2, DVec3};
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 60, "r_max": 10},
///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
///     "s.json", "s").unwrap();
/// let checker = Checker::new(&s);
/// // Behind the target, every pose within 4 m looks at its back.
/// let w = Watch { position: DVec3::new(-3.0, 0.0, 2.0), yaw: 0.0, tilt: 0.0,
///     targets: vec![0], anchors: vec![(DVec2::ZERO, 0.0)], since_s: 0.0, clearance_m: 0.5 };
/// assert!(refine(&checker, &w, 4.0, &[], &[false]).2.is_empty());
/// // In front of it and looking south, 45° beside it: turned 30° (or moved), it is in view.
/// let w = Watch { position: DVec3::new(3.0, 3.0, 2.0), yaw: -90f64.to_radians(), ..w };
/// let (at, _, covers) = refine(&checker, &w, 4.0, &[], &[false]);
/// assert_eq!(covers, vec![0]);
/// assert!(at.distance(w.position) <= 4.0 + 1e-9);
/// // Not its own but unclaimed, it is taken in; claimed by another watch, it is left alone.
/// let stranger = Watch { targets: vec![], ..w.clone() };
/// assert_eq!(refine(&checker, &stranger, 4.0, &[], &[false]).2, vec![0]);
/// assert!(refine(&checker, &stranger, 4.0, &[], &[true]).2.is_empty());
/// ```
pub fn refine(
    checker: &Checker<'_>,
    w: &Watch,
    reach_m: f64,
    others: &[DVec3],
    claimed: &[bool],
) -> (DVec3, f64, Vec<usize>) {
    let now = checker.scenario();
    // The targets worth anything here: its own, and the unclaimed within the camera's range
    // of a pose of the search.
    let range = now.camera.r_max + reach_m;
    let near: Vec<(usize, usize)> = (0..now.targets.len())
        .filter_map(|t| {
            let d = point_segment_distance(w.position.truncate(), &now.targets[t].segment());
            if w.targets.binary_search(&t).is_ok() {
                Some((t, 2))
            } else {
                (!claimed[t] && d <= range).then_some((t, 1))
            }
        })
        .collect();
    let worth = |at: DVec3, yaw: f64| -> usize {
        near.iter()
            .filter(|&&(t, _)| checker.covers(at, yaw, w.tilt, t))
            .map(|&(_, v)| v)
            .sum()
    };
    let spaced = |at: DVec3| others.iter().all(|o| o.distance(at) >= SPACING_M);
    let positions = std::iter::once(w.position).chain(RINGS.iter().flat_map(|share| {
        (0..8).map(move |j| {
            let dir = DVec2::from_angle(j as f64 * std::f64::consts::FRAC_PI_4);
            w.position + (dir * share * reach_m).extend(0.0)
        })
    }));
    let mut best = (w.position, w.yaw, worth(w.position, w.yaw), 0.0);
    for at in positions {
        let moved = at.distance(w.position);
        if moved > 0.0 && !(spaced(at) && clear_beside(now, w.position, at, w.clearance_m)) {
            continue;
        }
        for turn in TURNS_DEG
            .iter()
            .filter(|&&turn| (moved, turn) != (0.0, 0.0))
        {
            let yaw = normalize_signed(w.yaw + turn.to_radians());
            let cost = moved / reach_m.max(1e-9) + turn.abs() / 30.0;
            let v = worth(at, yaw);
            if v > best.2 || (v == best.2 && cost < best.3) {
                best = (at, yaw, v, cost);
            }
        }
    }
    let (at, yaw) = (best.0, best.1);
    let covers = near
        .iter()
        .map(|&(t, _)| t)
        .filter(|&t| checker.covers(at, yaw, w.tilt, t))
        .collect();
    (at, yaw, covers)
}

/// Each of `watches` in turn moved to its best pose by [`refine`] within `reach_m`, kept
/// [`SPACING_M`] from the others' positions, taking in no target another of them has or
/// `claimed` marks (the targets of watches not refined now, such as those drones fly to); its
/// targets become those it covers there, anchored on their poses in the checker's scene, which
/// is the scene at `t_s`.
///
/// ```
/// use argus_sim::{checker::Checker, refine::refine_all, watch::Watch};
/// use glam::{DVec2, DVec3};
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 60, "r_max": 10},
///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
///     "s.json", "s").unwrap();
/// // Two drones look at the target from in front of it; it is the first one's, and the
/// // second one does not take it in.
/// let w = Watch { position: DVec3::new(4.0, 0.0, 2.0), yaw: std::f64::consts::PI, tilt: 0.0,
///     targets: vec![0], anchors: vec![(DVec2::ZERO, 0.0)], since_s: 0.0, clearance_m: 0.5 };
/// let mut v = Watch { position: DVec3::new(5.0, 3.0, 2.0), targets: vec![], anchors: vec![],
///     ..w.clone() };
/// let mut w = w;
/// refine_all(&Checker::new(&s), &mut [&mut w, &mut v], &[false], 4.0, 1.0);
/// assert_eq!((w.targets.as_slice(), w.since_s), (&[0][..], 1.0));
/// assert!(v.targets.is_empty());
/// ```
pub fn refine_all(
    checker: &Checker<'_>,
    watches: &mut [&mut Watch],
    claimed: &[bool],
    reach_m: f64,
    t_s: f64,
) {
    let now = checker.scenario();
    for k in 0..watches.len() {
        let mut taken = claimed.to_vec();
        for (_, w) in watches.iter().enumerate().filter(|&(j, _)| j != k) {
            for &x in &w.targets {
                taken[x] = true;
            }
        }
        let others: Vec<DVec3> = (0..watches.len())
            .filter(|&j| j != k)
            .map(|j| watches[j].position)
            .collect();
        let (position, yaw, targets) = refine(checker, watches[k], reach_m, &others, &taken);
        let w = &mut *watches[k];
        w.anchors = targets
            .iter()
            .map(|&x| (now.targets[x].midpoint(), now.targets[x].pose.to_angle()))
            .collect();
        (w.position, w.yaw, w.since_s, w.targets) = (position, yaw, t_s, targets);
    }
}

/// The pans a drone in transit tries, at every 22.5°.
const LOOK_PANS: usize = 16;

/// The gimbal tilts a drone in transit tries, degrees (negative looks down).
pub const LOOK_TILTS_DEG: [f64; 5] = [-5.0, -20.0, -35.0, -50.0, -65.0];

/// Where a drone in transit that will be at `at` should look: of the pans at every 22.5° and
/// the tilts [`LOOK_TILTS_DEG`], the one whose camera covers the most targets not `claimed`
/// by `checker` (the earliest pan, then tilt, among equals); `None` when none covers any.
/// Returns the pan, the tilt (radians) and the targets it covers. A transit's way does not
/// depend on where its camera looks: this only puts its flight time to use.
///
/// ```
/// use argus_sim::{checker::Checker, refine::look};
/// use glam::DVec3;
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 60, "r_max": 10},
///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
///     "s.json", "s").unwrap();
/// let checker = Checker::new(&s);
/// // Passing 5 m in front of the target, it looks back at it (the first pan that sees it
/// // whole, 157.5°); claimed, it does not.
/// let (pan, _, covers) = look(&checker, DVec3::new(5.0, 0.0, 2.0), &[false]).unwrap();
/// assert_eq!((pan.to_degrees(), covers), (157.5, vec![0]));
/// assert!(look(&checker, DVec3::new(5.0, 0.0, 2.0), &[true]).is_none());
/// ```
pub fn look(checker: &Checker<'_>, at: DVec3, claimed: &[bool]) -> Option<(f64, f64, Vec<usize>)> {
    let now = checker.scenario();
    let range = now.camera.r_max;
    let near: Vec<usize> = (0..now.targets.len())
        .filter(|&t| {
            !claimed[t] && point_segment_distance(at.truncate(), &now.targets[t].segment()) <= range
        })
        .collect();
    if near.is_empty() {
        return None;
    }
    let tilts: &[f64] = if now.is_3d() { &LOOK_TILTS_DEG } else { &[0.0] };
    let mut best: Option<(f64, f64, Vec<usize>)> = None;
    for j in 0..LOOK_PANS {
        let pan = normalize_signed(j as f64 * std::f64::consts::TAU / LOOK_PANS as f64);
        for tilt in tilts.iter().map(|d| d.to_radians()) {
            let covers: Vec<usize> = near
                .iter()
                .copied()
                .filter(|&t| checker.covers(at, pan, tilt, t))
                .collect();
            if !covers.is_empty() && best.as_ref().is_none_or(|b| covers.len() > b.2.len()) {
                best = Some((pan, tilt, covers));
            }
        }
    }
    best
}
