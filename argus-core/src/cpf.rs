//! The Camera Placement Field (paper §5.1, Fig. 4): where a camera may stand to cover one
//! target fully, with every other target and obstacle in the way.
//!
//! The CPF is the target's [BCPF](crate::bcpf) minus the *occlusion area* of every occluder
//! (other targets' whole segments, obstacle edges) near it. For a feature `a'b'` and an occluder
//! `o₁o₂`, a camera at `x` is blocked exactly when the closed triangle `(x, a', b')` meets the
//! occluder, which starts or stops happening only when `x` crosses a line through a feature end
//! point and an occluder end point (beyond the occluder), or crosses the occluder itself. So the
//! CPF's boundary is made of pieces of
//!
//! * the BCPF's own curves (range arcs, the AOV arc, the facing rays, the `r_min` capsule), and
//! * per occluder, its segment and the four rays from `a'` and `b'` through `o₁` and `o₂`,
//!
//! all kept exact ([`Curve`]: arcs stay arcs). The construction splits every such curve at every
//! crossing with the others (the *arrangement*) and keeps a piece when the two sides of its
//! midpoint, [`Cpf::PROBE`] away, disagree about membership. Membership itself is decided by the
//! full-coverage predicate ([`Coverage::visible`]), the single source of truth, so the field is
//! exactly the set of positions from which some heading covers the target.
//!
//! The end points of the kept pieces are the CPF's *critical points* ([`Cpf::corners`]).

use crate::bcpf::Bcpf;
use crate::coverage::{Coverage, Occluder};
use crate::geometry::{point_segment_distance, Curve};
use glam::DVec2;

/// A point where two curves meet, with the unit tangent of each there. The two curves cut the
/// plane near the point into up to four sectors; [`Vertex::probes`] gives a point in each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vertex {
    /// The point.
    pub point: DVec2,
    /// Unit tangents of the two curves at the point.
    pub tangents: [DVec2; 2],
}

impl Vertex {
    /// The vertex itself and one point `delta` away inside each sector the two curves make
    /// around it: along `±t₁ ± t₂` (the bisectors), or, for curves that touch tangentially,
    /// along both normals and both tangents.
    ///
    /// ```
    /// use argus_core::cpf::Vertex;
    /// use glam::DVec2;
    /// let v = Vertex { point: DVec2::ZERO, tangents: [DVec2::X, DVec2::Y] };
    /// let p = v.probes(1.0);
    /// assert_eq!(p[0], DVec2::ZERO);
    /// // One probe per quadrant.
    /// assert!(p[1..].iter().all(|q| (q.length() - 1.0).abs() < 1e-12 && q.x != 0.0 && q.y != 0.0));
    /// ```
    pub fn probes(&self, delta: f64) -> [DVec2; 5] {
        let [t1, t2] = self.tangents;
        let p = self.point;
        let dirs = if t1.perp_dot(t2).abs() < 1e-6 || t1 == DVec2::ZERO || t2 == DVec2::ZERO {
            let t = if t1 == DVec2::ZERO { t2 } else { t1 };
            let n = t.perp();
            [n, -n, t, -t]
        } else {
            [t1 + t2, t1 - t2, t2 - t1, -t1 - t2].map(|d| d.normalize())
        };
        [
            p,
            p + dirs[0] * delta,
            p + dirs[1] * delta,
            p + dirs[2] * delta,
            p + dirs[3] * delta,
        ]
    }
}

/// The exact CPF of one target: its boundary pieces and critical points.
#[derive(Debug, Clone, PartialEq)]
pub struct Cpf {
    target: usize,
    boundary: Vec<Curve>,
    corners: Vec<Vertex>,
    bbox: Option<(DVec2, DVec2)>,
}

impl Cpf {
    /// How far from a piece's midpoint membership is probed on each side, relative to `r_max`.
    /// Well above the predicate's tolerances (1e-9 of the scene scale), far below any feature
    /// a plan could rely on.
    pub const PROBE: f64 = 1e-6;

    /// The CPF of target `t` of `coverage`'s scenario.
    ///
    /// ```
    /// use argus_core::{cpf::Cpf, Camera, Coverage, Scenario, Target};
    /// use glam::DVec2;
    /// let s = Scenario {
    ///     targets: vec![
    ///         Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)),
    ///         Target::facing_left("blocker", DVec2::new(0.2, 2.0), DVec2::new(0.8, 2.0)),
    ///     ],
    ///     ..Scenario::new("pair", Camera::new_deg(90.0, 5.0))
    /// };
    /// let coverage = Coverage::new(&s);
    /// let cpf = Cpf::new(&coverage, 0);
    /// assert!(!cpf.contains(&coverage, DVec2::new(0.5, 3.0))); // behind the blocker
    /// assert!(cpf.contains(&coverage, DVec2::new(0.5, 1.5)));
    /// // The blocker's shadow adds critical points to the BCPF's.
    /// assert!(cpf.corners().len() > Cpf::new(&Coverage::new(&Scenario { targets: s.targets[..1].to_vec(), ..s.clone() }), 0).corners().len());
    /// ```
    pub fn new(coverage: &Coverage<'_>, t: usize) -> Cpf {
        let scenario = coverage.scenario();
        let cam = &scenario.camera;
        let target = &scenario.targets[t];
        let mut cpf = Cpf {
            target: t,
            boundary: Vec::new(),
            corners: Vec::new(),
            bbox: None,
        };
        let field = Bcpf::new(target, cam);
        if field.axis_interval().is_err() {
            return cpf;
        }
        let feature = target.feature();
        let m = feature.midpoint();
        // Every sightline is at most r_max long from a feature point.
        let reach = cam.r_max + feature.length() * 0.5;
        let mut curves = field.boundary_curves();
        for (seg, owner) in coverage.occluders_near(m, reach) {
            if owner == Occluder::Target(t) || point_segment_distance(m, &seg) > reach {
                continue;
            }
            curves.push(Curve::Line { a: seg.a, b: seg.b });
            for o in [seg.a, seg.b] {
                for q in [feature.a, feature.b] {
                    let d = o - q;
                    if d.length() > 1e-12 * reach {
                        curves.push(Curve::Line {
                            a: o,
                            b: o + d.normalize() * (2.0 * reach),
                        });
                    }
                }
            }
        }

        let delta = Self::PROBE * cam.r_max;
        let inside = |x: DVec2| cpf_contains(coverage, t, x);
        // Cut parameters per curve, with the tangent of the curve that cuts there.
        let mut cuts: Vec<Vec<(f64, DVec2)>> = curves
            .iter()
            .map(|c| vec![(0.0, c.tangent(0.0).perp()), (1.0, c.tangent(1.0).perp())])
            .collect();
        for i in 0..curves.len() {
            for j in i + 1..curves.len() {
                for x in curves[i].crossings(&curves[j]) {
                    cuts[i].push((x.s, curves[j].tangent(x.u)));
                    cuts[j].push((x.u, curves[i].tangent(x.s)));
                }
            }
        }
        for (curve, mut cut) in curves.iter().zip(cuts) {
            cut.sort_by(|a, b| a.0.total_cmp(&b.0));
            cut.dedup_by(|b, a| (b.0 - a.0).abs() <= 1e-12);
            for w in cut.windows(2) {
                let ((s0, t0), (s1, t1)) = (w[0], w[1]);
                let piece = curve.piece(s0, s1);
                if piece.length() <= delta {
                    continue;
                }
                let mid = piece.at(0.5);
                let n = piece.tangent(0.5).perp() * delta;
                if inside(mid + n) == inside(mid - n) {
                    continue;
                }
                cpf.corners.push(Vertex {
                    point: curve.at(s0),
                    tangents: [curve.tangent(s0), t0],
                });
                cpf.corners.push(Vertex {
                    point: curve.at(s1),
                    tangents: [curve.tangent(s1), t1],
                });
                let (lo, hi) = piece.bbox();
                cpf.bbox = Some(match cpf.bbox {
                    None => (lo, hi),
                    Some((a, b)) => (a.min(lo), b.max(hi)),
                });
                cpf.boundary.push(piece);
            }
        }
        cpf
    }

    /// The target this field belongs to.
    pub fn target(&self) -> usize {
        self.target
    }

    /// Whether no camera position covers the target.
    pub fn is_empty(&self) -> bool {
        self.boundary.is_empty()
    }

    /// The boundary pieces, exact arcs and segments.
    pub fn boundary(&self) -> &[Curve] {
        &self.boundary
    }

    /// The critical points: end points of boundary pieces (each once per piece end, so a
    /// corner shared by two pieces appears twice, with the tangents seen from each).
    pub fn corners(&self) -> &[Vertex] {
        &self.corners
    }

    /// Bounding box of the boundary, `None` when empty.
    pub fn bbox(&self) -> Option<(DVec2, DVec2)> {
        self.bbox
    }

    /// Whether some heading lets a camera at `x` cover the target: the coverage predicate
    /// without its heading condition.
    pub fn contains(&self, coverage: &Coverage<'_>, x: DVec2) -> bool {
        cpf_contains(coverage, self.target, x)
    }
}

fn cpf_contains(coverage: &Coverage<'_>, t: usize, x: DVec2) -> bool {
    coverage.inside_obstacle(x).is_none() && coverage.visible(&coverage.view(x), t).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Camera, Obstacle, Scenario, Target};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn scenario() -> Scenario {
        Scenario {
            name: "cpf".into(),
            camera: Camera {
                r_min: 0.5,
                ..Camera::new_deg(80.0, 6.0)
            },
            targets: vec![
                Target::facing_left("t", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)),
                Target::facing_left("u", DVec2::new(-1.0, 2.0), DVec2::new(-0.2, 2.5)),
            ],
            obstacles: vec![Obstacle {
                id: "w".into(),
                points: vec![DVec2::new(1.5, 1.0), DVec2::new(2.5, 3.0)],
                closed: false,
                height: None,
            }],
            fleet: None,
            altitudes: Default::default(),
            tracks: Vec::new(),
            origin: None,
        }
    }

    /// Every boundary piece separates the field from its outside, and random points' membership
    /// changes only across the boundary: walking from a point inside to one outside crosses a
    /// boundary piece.
    #[test]
    fn boundary_separates_inside_from_outside() {
        let s = scenario();
        let coverage = Coverage::new(&s);
        let cpf = Cpf::new(&coverage, 0);
        assert!(cpf.boundary().len() >= 8, "{}", cpf.boundary().len());
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let (lo, hi) = cpf.bbox().unwrap();
        let mut checked = 0;
        for _ in 0..400 {
            let p = DVec2::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
            let q = DVec2::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
            if cpf.contains(&coverage, p) == cpf.contains(&coverage, q) {
                continue;
            }
            checked += 1;
            let walk = Curve::Line { a: p, b: q };
            let crossed = cpf
                .boundary()
                .iter()
                .any(|c| !c.crossings(&walk).is_empty());
            assert!(
                crossed,
                "{p} → {q} changes membership without crossing the boundary"
            );
        }
        assert!(checked > 50, "{checked}");
    }

    #[test]
    fn occluders_add_their_shadow_to_the_boundary() {
        let s = scenario();
        let coverage = Coverage::new(&s);
        let alone = Scenario {
            targets: s.targets[..1].to_vec(),
            obstacles: vec![],
            ..s.clone()
        };
        let bare = Cpf::new(&Coverage::new(&alone), 0);
        let cut = Cpf::new(&coverage, 0);
        assert!(cut.boundary().len() > bare.boundary().len());
        // Directly behind the wall, seen from the target: outside.
        assert!(!cut.contains(&coverage, DVec2::new(3.0, 4.0)));
        assert!(bare.contains(&Coverage::new(&alone), DVec2::new(3.0, 4.0)));
    }

    #[test]
    fn an_uncoverable_target_has_an_empty_field() {
        let s = Scenario {
            camera: Camera::new_deg(10.0, 2.0),
            ..scenario()
        };
        assert!(Cpf::new(&Coverage::new(&s), 0).is_empty());
    }
}
