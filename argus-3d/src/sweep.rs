//! The pan-tilt sweep: at one camera location, the maximal target subsets one (pan, tilt)
//! inside the gimbal's limits covers.
//!
//! Each target that passes the position-only conditions (range, facing, elevation) and is free
//! of every wall's [slice shadow](crate::slice::shadowed) at this altitude gets a pan arc — the
//! headings that hold its footprint's azimuth span within θ_h, `[s + w − θ_h/2, s + θ_h/2]` as in
//! 2D — and a tilt interval — the tilts that hold its corners' elevations within θ_v, cut by the
//! gimbal limits. The maximal cliques of the pan arcs ([`argus_core::sweep::arc_cliques`]) are
//! split into the maximal cliques of their tilt intervals; each gets the middle of its common
//! pan arc and tilt interval. Angular spans are measured as on a sphere, which a pinhole only
//! approximates away from the optical axis, so every member is then checked against the
//! frustum ([`Coverage3::in_frame`]) at that pose, as a plan file stores it (degrees), and only
//! those inside are kept.

use crate::coverage::{Coverage3, Pose3};
use crate::slice::shadowed;
use argus_core::geometry::{normalize_pos, normalize_signed, polar};
use argus_core::sweep::arc_cliques;
use argus_core::{Camera, Occluder};
use glam::DVec3;

/// A 3D camera configuration: where, which way, and the targets it covers.
#[derive(Debug, Clone, PartialEq)]
pub struct Configuration3 {
    /// Camera position.
    pub position: DVec3,
    /// Pan, degrees in (−180, 180], as written to plan files.
    pub pan_deg: f64,
    /// Tilt, degrees, as written to plan files.
    pub tilt_deg: f64,
    /// Covered targets, ascending indices.
    pub covers: Vec<u32>,
    /// Total deviation f1: sum of the angles between the optical axis and the directions to the
    /// covered targets' centres, radians.
    pub deviation: f64,
}

impl Configuration3 {
    /// The pose, converted from degrees exactly as `argus verify` does.
    pub fn pose(&self) -> Pose3 {
        Pose3::from_degrees(self.position, self.pan_deg, self.tilt_deg)
    }
}

/// A target in view from the sweep's location.
#[derive(Debug, Clone, Copy)]
struct Visible {
    target: u32,
    /// Pan arc: start in [0, 2π) and length.
    pan: (f64, f64),
    /// Tilt interval.
    tilt: (f64, f64),
}

/// All configurations at `p` found by the pan-tilt sweep, in sweep order. Occlusion is judged
/// by the slice; the exact check of [`Coverage3::check`] is the caller's. Pan arcs and tilt
/// intervals are those of `view`, the scenario's camera or one narrowed by a planning margin
/// ([`crate::planner::Margin`]).
pub fn sweep(coverage: &Coverage3<'_>, view: &Camera, p: DVec3) -> Vec<Configuration3> {
    let scene = coverage.scene();
    if scene.inside_obstacle(p).is_some() {
        return Vec::new();
    }
    let cam = &coverage.scenario().camera;
    let eps = coverage.tolerance().length;
    let mut near = Vec::new();
    coverage.walls_near(p.truncate(), cam.r_max + eps, &mut near);
    let visible: Vec<Visible> = near
        .iter()
        .filter_map(|&w| match scene.walls[w as usize].by {
            Occluder::Target(t) => Some(t),
            Occluder::Obstacle(_) => None,
        })
        .filter(|&t| coverage.placement(p, t).is_ok())
        .filter(|&t| {
            let feature = &scene.features[t];
            near.iter().all(|&w| {
                let wall = &scene.walls[w as usize];
                wall.by == Occluder::Target(t)
                    || !shadowed(p.truncate(), p.z, feature, &wall.rect, eps)
            })
        })
        .filter_map(|t| visible(coverage, view, p, t))
        .collect();
    let arcs: Vec<(f64, f64)> = visible.iter().map(|v| v.pan).collect();
    let mut out = Vec::new();
    let mut members: Vec<usize> = Vec::new();
    arc_cliques(&arcs, |active, pan, _| {
        members.clear();
        members.extend((0..visible.len()).filter(|&j| active[j]));
        tilt_cliques(&visible, &members, |clique, tilt| {
            let pose =
                Pose3::from_degrees(p, normalize_signed(pan).to_degrees(), tilt.to_degrees());
            let covers: Vec<u32> = clique
                .iter()
                .map(|&j| visible[j].target)
                .filter(|&t| coverage.in_frame(&pose, t as usize).is_ok())
                .collect();
            if !covers.is_empty() {
                out.push(Configuration3 {
                    position: p,
                    pan_deg: pose.pan.to_degrees(),
                    tilt_deg: pose.tilt.to_degrees(),
                    deviation: coverage.deviation(&pose, &covers),
                    covers,
                });
            }
        });
    });
    out
}

/// Target `t`'s pan arc and tilt interval from `p`, if the angles of view of `cam` can hold it.
fn visible(coverage: &Coverage3<'_>, cam: &Camera, p: DVec3, t: usize) -> Option<Visible> {
    let r = &coverage.scene().features[t];
    let (da, db) = (r.a - p.truncate(), r.b - p.truncate());
    // With a pose tolerance, each end's direction moves by up to asin(reach / distance) over
    // the cylinder and the camera turns by up to γ (pan) and τ (tilt): the spans are widened
    // by as much, so that the pose chosen holds the targets from all of the set.
    let tol = coverage.pose_tolerance();
    let reach = coverage.reach();
    let widen = |d: f64| (reach / d).min(1.0).asin();
    let (wa, wb) = (widen(da.length()), widen(db.length()));
    let width = da.angle_to(db).abs();
    // The end met first counter-clockwise, and each end's widening from it on.
    let (first, ws, we) = if da.perp_dot(db) >= 0.0 {
        (da, wa, wb)
    } else {
        (db, wb, wa)
    };
    let (ws, we) = (ws + tol.heading, we + tol.heading);
    let widened = width + ws + we;
    if widened > cam.aov {
        return None;
    }
    let start = polar(first) - ws;
    let (lo, hi) = r
        .corners()
        .iter()
        .map(|c| {
            let d = *c - p;
            let e = d.z.atan2(d.truncate().length());
            let w = widen(d.length()) + tol.tilt;
            (e - w, e + w)
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (el, eh)| {
            (l.min(el), h.max(eh))
        });
    let tilt = (
        (hi - cam.vertical_aov * 0.5).max(cam.tilt_min + tol.tilt),
        (lo + cam.vertical_aov * 0.5).min(cam.tilt_max - tol.tilt),
    );
    (tilt.0 <= tilt.1).then_some(Visible {
        target: t as u32,
        pan: (
            normalize_pos(start + widened - cam.aov * 0.5),
            cam.aov - widened,
        ),
        tilt,
    })
}

fn tilt_cliques(visible: &[Visible], members: &[usize], mut visit: impl FnMut(&[usize], f64)) {
    let mut events: Vec<(f64, u8, usize)> = members
        .iter()
        .flat_map(|&j| [(visible[j].tilt.0, 0, j), (visible[j].tilt.1, 1, j)])
        .collect();
    events.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut active: Vec<usize> = Vec::with_capacity(members.len());
    let mut started = false;
    for (value, kind, j) in events {
        if kind == 0 {
            active.push(j);
            started = true;
            continue;
        }
        if started {
            let lo = active
                .iter()
                .map(|&k| visible[k].tilt.0)
                .fold(f64::NEG_INFINITY, f64::max);
            let mut clique = active.clone();
            clique.sort_unstable();
            visit(&clique, (lo + value) * 0.5);
            started = false;
        }
        active.retain(|&k| k != j);
    }
}
