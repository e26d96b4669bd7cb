//! The angular sweep (paper §6.2, the *angular discretiser*): at one location, every maximal
//! subset of targets that a single heading covers, with one representative heading each.
//!
//! A target seen over directions `[s, s + w]` is in view for headings `α` in the closed arc
//! `[s + w − θ/2, s + θ/2]` of width `θ − w`. The maximal subsets are the maximal cliques of
//! these circular arcs; sweeping the arcs' end points counter-clockwise (starts before ends at
//! equal angles), the active set at an end point is a maximal clique exactly when some arc
//! started since the previous end point. The representative heading is the middle of the
//! clique's common arc (paper: `α̂ = (α_l + α_h) / 2`).
//!
//! Every configuration returned has been re-checked with the coverage predicate at the heading
//! exactly as a plan file stores it (degrees), so it is what `argus verify` will find.

use crate::coverage::{Coverage, Span, View};
use crate::geometry::{normalize_pos, normalize_signed, polar};
use glam::DVec2;
use std::f64::consts::{PI, TAU};

mod cliques;
mod found;
pub use cliques::arc_cliques;
use cliques::CliqueScratch;
pub use found::Found;
use found::Head;

/// One camera configuration: a location, a heading, and the targets it fully covers.
#[derive(Debug, Clone, PartialEq)]
pub struct Configuration {
    /// Camera location.
    pub position: DVec2,
    /// Heading in degrees, `(-180, 180]`, as written to plan files.
    pub heading_deg: f64,
    /// Covered targets, ascending indices.
    pub covers: Vec<u32>,
    /// Total deviation f1: sum over covered targets of the angle between the heading and the
    /// line of sight to the target's midpoint, radians.
    pub deviation: f64,
}

/// How to choose a configuration's heading within its feasible arc (paper §6.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HeadingRule {
    /// The middle of the arc, `(α_l + α_h) / 2`.
    Middle,
    /// Least total deviation f1: the median bearing of the covered targets, clamped to the arc.
    #[default]
    F1,
    /// Least largest deviation f∞: midway between the extreme bearings, clamped to the arc.
    FInf,
}

impl std::str::FromStr for HeadingRule {
    type Err = crate::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "mid" => Ok(HeadingRule::Middle),
            "f1" => Ok(HeadingRule::F1),
            "finf" => Ok(HeadingRule::FInf),
            other => Err(crate::names::UnknownName::new(
                "heading rule",
                other,
                "mid, f1 or finf",
            )),
        }
    }
}

/// All maximal configurations at `p`, in sweep order, headings in the middle of their arcs.
///
/// ```
/// use argus_core::{sweep::sweep, Camera, Coverage, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![
///         Target::facing_left("t1", DVec2::new(-1.5, 0.0), DVec2::new(-0.5, 0.0)),
///         Target::facing_left("t2", DVec2::new(0.5, 0.0), DVec2::new(1.5, 0.0)),
///     ],
///     ..Scenario::new("pair", Camera::new_deg(90.0, 10.0))
/// };
/// let configs = sweep(&Coverage::new(&s), DVec2::new(0.0, 3.0));
/// assert_eq!(configs.len(), 1);
/// assert_eq!(configs[0].covers, vec![0, 1]);
/// assert!((configs[0].heading_deg + 90.0).abs() < 1e-9);
/// ```
pub fn sweep(coverage: &Coverage<'_>, p: DVec2) -> Vec<Configuration> {
    sweep_with(coverage, p, HeadingRule::Middle)
}

/// [`sweep`] with the heading of each configuration chosen by `rule`.
pub fn sweep_with(coverage: &Coverage<'_>, p: DVec2, rule: HeadingRule) -> Vec<Configuration> {
    sweep_reusing(coverage, p, rule, &mut SweepScratch::default())
}

/// The working memory of one sweep, kept between sweeps so that a thread sweeping many
/// locations allocates it once. What it holds never changes a result.
#[derive(Debug, Clone, Default)]
pub struct SweepScratch {
    view: View,
    visible: Vec<Visible>,
    arcs: Vec<(f64, f64)>,
    members: Vec<Visible>,
    offsets: Vec<f64>,
    cliques: CliqueScratch,
}

/// [`sweep_with`], with its working memory in `scratch`.
///
/// ```
/// use argus_core::sweep::{sweep_reusing, sweep_with, HeadingRule, SweepScratch};
/// use argus_core::{Camera, Coverage, Scenario, Target};
/// use glam::DVec2;
/// let s = Scenario {
///     targets: vec![Target::facing_left("t1", DVec2::ZERO, DVec2::X)],
///     ..Scenario::new("one", Camera::new_deg(90.0, 5.0))
/// };
/// let coverage = Coverage::new(&s);
/// let mut scratch = SweepScratch::default();
/// for x in [0.0, 0.5, 1.0] {
///     let p = DVec2::new(x, 2.0);
///     let reused = sweep_reusing(&coverage, p, HeadingRule::F1, &mut scratch);
///     assert_eq!(reused, sweep_with(&coverage, p, HeadingRule::F1));
/// }
/// ```
pub fn sweep_reusing(
    coverage: &Coverage<'_>,
    p: DVec2,
    rule: HeadingRule,
    scratch: &mut SweepScratch,
) -> Vec<Configuration> {
    let mut found = Found::default();
    found.sweep(coverage, p, rule, scratch);
    (0..found.len()).map(|k| found.configuration(k)).collect()
}

impl Found {
    /// Append the configurations of [`sweep_reusing`] at `p`, in its order.
    pub fn sweep(
        &mut self,
        coverage: &Coverage<'_>,
        p: DVec2,
        rule: HeadingRule,
        scratch: &mut SweepScratch,
    ) {
        if coverage.inside_obstacle(p).is_some() {
            return;
        }
        let SweepScratch {
            view,
            visible,
            arcs,
            members,
            offsets,
            cliques,
        } = scratch;
        coverage.move_view(view, p);
        let targets = &coverage.scenario().targets;
        visible.clear();
        visible.extend(view.targets(targets.len()).filter_map(|t| {
            coverage.visible(view, t).map(|span| Visible {
                target: t,
                span,
                bearing: polar(targets[t].midpoint() - p),
            })
        }));
        if visible.is_empty() {
            return;
        }
        let aov = coverage.aov();
        let tol = coverage.tolerance().angle;
        if aov >= TAU - tol {
            let heading = mean_direction(p, visible.iter().map(|v| targets[v.target].midpoint()));
            self.push_configuration(coverage, p, heading, visible);
            return;
        }
        let first = self.len();
        let mut lost_members = false;

        // Heading arcs: start angle in [0, 2π) and length.
        arcs.clear();
        arcs.extend(visible.iter().map(|v| {
            let len = (aov - v.span.width).max(0.0);
            (normalize_pos(v.span.start + v.span.width - aov * 0.5), len)
        }));
        cliques.visit(arcs, |active, centre, half| {
            // The active arcs' targets, compacted without a branch per arc (which are active
            // is unpredictable): every one is written, the active ones are kept.
            members.clear();
            members.resize(visible.len(), visible[0]);
            let mut kept = 0;
            for (v, &a) in visible.iter().zip(active) {
                members[kept] = *v;
                kept += usize::from(a);
            }
            members.truncate(kept);
            let offset = optimal_offset(members, centre, half, rule, offsets);
            let before = self.len();
            self.push_configuration(coverage, p, centre + offset, members);
            // An optimised heading at the very edge of the arc may lose a member to rounding:
            // then the middle of the arc, which holds them all, is used.
            let whole = |found: &Found| {
                found.len() > before && found.heads[before].len == members.len() as u32
            };
            if offset != 0.0 && !whole(self) {
                self.truncate(before);
                self.push_configuration(coverage, p, centre, members);
            }
            lost_members |= !whole(self);
        });
        // Cliques of arcs shorter than a half-turn are never contained in one another (two arcs
        // that both held the points of two cliques would cover the circle), so only a camera
        // wider than 180°, or a member lost to rounding, can leave a configuration that another
        // one contains.
        if aov >= PI - tol || lost_members {
            self.keep_maximal(first);
        }
    }

    /// Drop the configurations from the `first`-th on whose cover set is contained in another's
    /// of them, and duplicates but the first; those kept stay in sweep order.
    fn keep_maximal(&mut self, first: usize) {
        let Found { heads, covers } = self;
        let region = &heads[first..];
        let set = |h: &Head| &covers[h.start as usize..(h.start + h.len) as usize];
        let dominated: Vec<bool> = (0..region.len())
            .map(|i| {
                let h = &region[i];
                (0..region.len()).any(|j| {
                    let o = &region[j];
                    j != i && (h.len < o.len || j < i) && is_subset(set(h), set(o))
                })
            })
            .collect();
        let mut kept = first;
        for (i, dominated) in dominated.into_iter().enumerate() {
            if !dominated {
                heads[kept] = heads[first + i];
                kept += 1;
            }
        }
        // The dropped ones' cover sets stay in the buffer, unreferenced.
        heads.truncate(kept);
    }

    /// Round the heading to what a plan file stores, keep the members the predicate accepts at
    /// that heading, and record the configuration. `members` are in ascending target order
    /// (that of the view), so the cover set is too.
    fn push_configuration(
        &mut self,
        coverage: &Coverage<'_>,
        p: DVec2,
        heading: f64,
        members: &[Visible],
    ) {
        let heading_deg = normalize_signed(heading).to_degrees();
        let alpha = heading_deg.to_radians();
        let mut deviation = 0.0;
        let start = self.covers.len();
        for v in members {
            if coverage.in_view(v.span, alpha).is_ok() {
                self.covers.push(v.target as u32);
                deviation += normalize_signed(v.bearing - alpha).abs();
            }
        }
        let len = self.covers.len() - start;
        if len > 0 {
            debug_assert!(
                self.covers[start..].is_sorted(),
                "members come in ascending target order"
            );
            self.heads.push(Head {
                position: p,
                heading_deg,
                deviation,
                start: start as u32,
                len: len as u32,
            });
        }
    }
}

/// Whether sorted `a` ⊆ sorted `b`.
fn is_subset(a: &[u32], b: &[u32]) -> bool {
    let mut it = b.iter();
    a.iter().all(|x| it.any(|y| y == x))
}

/// A target seen whole from the sweep's location.
#[derive(Debug, Clone, Copy)]
struct Visible {
    target: usize,
    span: Span,
    /// Direction of the target's midpoint.
    bearing: f64,
}

/// The offset from the arc's centre, within `±half`, that `rule` prefers.
fn optimal_offset(
    members: &[Visible],
    centre: f64,
    half: f64,
    rule: HeadingRule,
    scratch: &mut Vec<f64>,
) -> f64 {
    if members.is_empty() || rule == HeadingRule::Middle {
        return 0.0;
    }
    scratch.clear();
    scratch.extend(members.iter().map(|v| normalize_signed(v.bearing - centre)));
    let d = scratch;
    let x = match rule {
        HeadingRule::Middle => 0.0,
        HeadingRule::F1 => {
            let n = d.len();
            // Most medians fall outside the arc and are clamped to its edge: when more than half
            // the bearings lie beyond one edge, so does the median (both middle values of an
            // even count), and the edge is the answer without selecting.
            let above: usize = d.iter().map(|&x| usize::from(x > half)).sum();
            let below: usize = d.iter().map(|&x| usize::from(x < -half)).sum();
            if above > n / 2 {
                return half;
            }
            if below > n / 2 {
                return -half;
            }
            let (_, &mut upper, _) = d.select_nth_unstable_by(n / 2, f64::total_cmp);
            if n % 2 == 1 {
                upper
            } else {
                let lower = d[..n / 2].iter().copied().fold(f64::NEG_INFINITY, f64::max);
                (lower + upper) * 0.5
            }
        }
        HeadingRule::FInf => {
            let (lo, hi) = d
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                    (l.min(v), h.max(v))
                });
            (lo + hi) * 0.5
        }
    };
    x.clamp(-half, half)
}

/// Direction from `p` of the mean of the unit vectors towards `points` (0 if they cancel).
fn mean_direction(p: DVec2, points: impl Iterator<Item = DVec2>) -> f64 {
    let sum: DVec2 = points.map(|q| (q - p).normalize_or_zero()).sum();
    if sum.length_squared() > 0.0 {
        polar(sum)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Camera, Scenario, Target};

    fn row(n: usize, aov_deg: f64) -> Scenario {
        Scenario {
            targets: (0..n)
                .map(|i| {
                    let x = i as f64 * 2.0;
                    Target::facing_left(
                        format!("t{i}"),
                        DVec2::new(x, 0.0),
                        DVec2::new(x + 1.0, 0.0),
                    )
                })
                .collect(),
            ..Scenario::new("row", Camera::new_deg(aov_deg, 50.0))
        }
    }

    /// Brute force: try many headings, collect the covered sets, keep the maximal ones.
    fn brute_maximal(cov: &Coverage<'_>, p: DVec2) -> Vec<Vec<u32>> {
        let mut sets: Vec<Vec<u32>> = (0..7200)
            .map(|k| {
                let pose = crate::CameraPose {
                    position: p,
                    heading: k as f64 * TAU / 7200.0,
                };
                cov.covered_targets(&pose)
                    .into_iter()
                    .map(|t| t as u32)
                    .collect::<Vec<_>>()
            })
            .filter(|s: &Vec<u32>| !s.is_empty())
            .collect();
        sets.sort();
        sets.dedup();
        let all = sets.clone();
        sets.retain(|s| {
            !all.iter()
                .any(|o| o != s && s.iter().all(|x| o.contains(x)))
        });
        sets
    }

    #[test]
    fn sweep_finds_exactly_the_maximal_subsets() {
        for aov in [30.0, 60.0, 100.0, 179.0, 200.0, 300.0] {
            let s = row(6, aov);
            let cov = Coverage::new(&s);
            for p in [
                DVec2::new(5.0, 4.0),
                DVec2::new(-3.0, 1.0),
                DVec2::new(5.5, 0.7),
            ] {
                let mut got: Vec<Vec<u32>> = sweep(&cov, p).into_iter().map(|c| c.covers).collect();
                got.sort();
                assert_eq!(got, brute_maximal(&cov, p), "aov {aov} at {p}");
            }
        }
    }

    #[test]
    fn no_configuration_is_contained_in_another_of_its_location() {
        use crate::generate::{generate, GenerateOptions};
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let mut configurations = 0;
        for (seed, aov_deg) in [
            (1, 40.0),
            (2, 100.0),
            (3, 170.0),
            (4, 179.9),
            (5, 200.0),
            (6, 300.0),
        ] {
            let options = GenerateOptions {
                targets: 60,
                seed,
                width: 40.0,
                height: 40.0,
                aov_deg,
                r_max: 25.0,
                obstacles: 4,
                ..GenerateOptions::default()
            };
            let file = generate(&options).unwrap();
            let s = crate::file::validate_scenario(&file, "random").unwrap();
            let cov = Coverage::new(&s);
            for _ in 0..300 {
                let p = DVec2::new(rng.random_range(-5.0..45.0), rng.random_range(-5.0..45.0));
                let found = sweep_with(&cov, p, HeadingRule::F1);
                configurations += found.len();
                for (i, a) in found.iter().enumerate() {
                    for (j, b) in found.iter().enumerate() {
                        assert!(
                            i == j || !is_subset(&a.covers, &b.covers),
                            "θ {aov_deg}° at {p}: {:?} ⊆ {:?}",
                            a.covers,
                            b.covers
                        );
                    }
                }
            }
        }
        assert!(configurations > 3000, "{configurations}");
    }

    #[test]
    fn f1_and_finf_headings_never_deviate_more_than_the_middle() {
        for aov in [60.0, 100.0, 140.0, 250.0] {
            let s = row(7, aov);
            let cov = Coverage::new(&s);
            for p in [
                DVec2::new(5.0, 4.0),
                DVec2::new(1.0, 2.5),
                DVec2::new(9.0, 6.0),
            ] {
                let mid = sweep_with(&cov, p, HeadingRule::Middle);
                let f1 = sweep_with(&cov, p, HeadingRule::F1);
                let finf = sweep_with(&cov, p, HeadingRule::FInf);
                assert_eq!(mid.len(), f1.len());
                assert_eq!(mid.len(), finf.len());
                for ((m, a), b) in mid.iter().zip(&f1).zip(&finf) {
                    assert_eq!(m.covers, a.covers, "same sets whatever the heading rule");
                    assert_eq!(m.covers, b.covers);
                    assert!(
                        a.deviation <= m.deviation + 1e-9,
                        "f1 {} > mid {}",
                        a.deviation,
                        m.deviation
                    );
                    let worst = |c: &Configuration| {
                        c.covers
                            .iter()
                            .map(|&t| {
                                let b = polar(s.targets[t as usize].midpoint() - p);
                                normalize_signed(b - c.heading_deg.to_radians()).abs()
                            })
                            .fold(0.0, f64::max)
                    };
                    assert!(worst(b) <= worst(m) + 1e-9, "finf worse than mid");
                    // Every member is still covered at the optimised heading.
                    let pose = crate::CameraPose::from_degrees(p, a.heading_deg);
                    for &t in &a.covers {
                        assert_eq!(cov.check(&pose, t as usize), Ok(()));
                    }
                }
            }
        }
    }

    #[test]
    fn full_circle_camera_takes_everything_visible() {
        let s = row(5, 360.0);
        let cov = Coverage::new(&s);
        let c = sweep(&cov, DVec2::new(4.0, 3.0));
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].covers, vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn nothing_visible_from_behind() {
        let s = row(3, 90.0);
        assert!(sweep(&Coverage::new(&s), DVec2::new(2.0, -5.0)).is_empty());
    }

    #[test]
    fn f1_offset_is_the_clamped_median() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut scratch = Vec::new();
        for _ in 0..20_000 {
            let n = rng.random_range(1..9);
            // Few distinct bearings, so ties and bearings exactly on an edge are common.
            let members: Vec<Visible> = (0..n)
                .map(|t| Visible {
                    target: t,
                    span: Span {
                        start: 0.0,
                        width: 0.1,
                    },
                    bearing: rng.random_range(-4..=4) as f64 * 0.25,
                })
                .collect();
            let half = rng.random_range(0..=4) as f64 * 0.25;
            let mut d: Vec<f64> = members.iter().map(|v| v.bearing).collect();
            d.sort_by(f64::total_cmp);
            let median = if n % 2 == 1 {
                d[n / 2]
            } else {
                (d[n / 2 - 1] + d[n / 2]) * 0.5
            };
            let got = optimal_offset(&members, 0.0, half, HeadingRule::F1, &mut scratch);
            assert_eq!(got, median.clamp(-half, half), "{d:?} ±{half}");
        }
    }
}
