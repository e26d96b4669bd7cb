//! Planner internals under `planner/`: BCPF outlines, exact CPF boundaries, AOV circles,
//! candidates, the greedy selection on the `greedy_step` timeline.

use super::scene::p3;
use super::{log_err, paths, style, Recording};
use crate::CliError;
use argus_core::bcpf::Bcpf;
use argus_core::cpf::Cpf;
use argus_core::geometry::Curve;
use argus_core::Coverage;
use argus_core::{Method, Plan, Scenario, Trace};
use glam::DVec2;
use rayon::prelude::*;

/// Points per metre at which a BCPF curve is tested for membership of the field.
const OUTLINE_SAMPLES_PER_M: f64 = 8.0;
/// Angle between the drawn points of an arc, radians (2°: smooth at any zoom that shows it).
const ARC_STEP_RAD: f64 = 0.035;

impl Recording {
    /// Log BCPF outlines, candidates with the number of targets each covers, and the greedy
    /// steps.
    pub fn planner(&self, s: &Scenario, plan: &Plan, trace: &Trace) -> Result<(), CliError> {
        let rec = self.stream();
        // One entity per kind of outline, a strip labelled with its target's id per piece: the
        // file's cost is per entity, and the outlines are hidden and shown together anyway.
        let mut bcpf = Outlines::default();
        let mut aov = Outlines::default();
        // Tracing an outline tests membership densely: one target per task.
        let traced: Vec<Vec<Vec<[f32; 3]>>> = s
            .targets
            .par_iter()
            .map(|t| outline(&Bcpf::new(t, &s.camera), s.camera.r_max))
            .collect();
        for (t, strips) in s.targets.iter().zip(traced) {
            bcpf.add(&t.id, strips);
            if self.options().debug_geometry && s.camera.aov < std::f64::consts::PI {
                // The circle through a' and b' on which the feature spans exactly θ.
                let f = t.feature();
                let w = f.length();
                let radius = w / (2.0 * s.camera.aov.sin());
                let centre = f.midpoint() + t.pose * (w / (2.0 * s.camera.aov.tan()));
                let circle: Vec<[f32; 3]> = (0..=96)
                    .map(|k| {
                        let a = k as f64 * std::f64::consts::TAU / 96.0;
                        p3(centre + DVec2::from_angle(a) * radius)
                    })
                    .collect();
                aov.add(&t.id, vec![circle]);
            }
        }
        self.outlines(paths::BCPF, bcpf, style::BCPF, 1.0)?;
        self.outlines(paths::AOV, aov, style::AOV, 1.0)?;
        // The exact fields (occlusion areas cut out) are what approx and exact draw their
        // candidates from; for the samplers they are extra work, drawn on request.
        let comprehensive = matches!(plan.method.parse(), Ok(Method::Approx | Method::Exact));
        if comprehensive || self.options().debug_geometry {
            let coverage = Coverage::new(s);
            let mut cpf = Outlines::default();
            let traced: Vec<Vec<Vec<[f32; 3]>>> = (0..s.targets.len())
                .into_par_iter()
                .map(|t| {
                    let field = Cpf::new(&coverage, t);
                    field.boundary().iter().map(polyline).collect()
                })
                .collect();
            for (target, strips) in s.targets.iter().zip(traced) {
                cpf.add(&target.id, strips);
            }
            self.outlines(paths::CPF, cpf, style::CPF, 1.5)?;
        }
        let labels: Vec<String> = trace
            .candidate_cover
            .iter()
            .map(|n| n.to_string())
            .collect();
        rec.log_static(
            paths::CANDIDATES,
            &rerun::Points3D::new(trace.candidates.iter().map(|c| p3(c.position)))
                .with_colors([style::CANDIDATE])
                .with_radii([rerun::Radius::new_ui_points(2.0)])
                .with_labels(labels)
                .with_show_labels(false),
        )
        .map_err(log_err)?;

        let total: usize = trace
            .steps
            .first()
            .map_or(0, |st| st.uncovered_after + st.newly_covered.len());
        rec.set_time_sequence(paths::GREEDY_STEP, 0);
        rec.log(paths::UNCOVERED, &rerun::Scalars::single(total as f64))
            .map_err(log_err)?;
        for (k, step) in trace.steps.iter().enumerate() {
            rec.set_time_sequence(paths::GREEDY_STEP, k as i64 + 1);
            let cam = &plan.cameras[step.camera];
            rec.log(
                paths::GREEDY_PICK,
                &rerun::Points3D::new([p3(cam.position.xy())])
                    .with_colors([style::PICK])
                    .with_radii([rerun::Radius::new_ui_points(8.0)])
                    .with_labels([format!("{} (+{})", cam.id, step.newly_covered.len())]),
            )
            .map_err(log_err)?;
            let strips: Vec<[[f32; 3]; 2]> = step
                .newly_covered
                .iter()
                .map(|&t| [p3(s.targets[t].a), p3(s.targets[t].b)])
                .collect();
            rec.log(
                paths::GREEDY_NEW,
                &rerun::LineStrips3D::new(strips)
                    .with_colors([style::PICK])
                    .with_radii([rerun::Radius::new_ui_points(5.0)]),
            )
            .map_err(log_err)?;
            rec.log(
                paths::UNCOVERED,
                &rerun::Scalars::single(step.uncovered_after as f64),
            )
            .map_err(log_err)?;
        }
        rec.reset_time();
        Ok(())
    }
}

/// The outlines of many targets' fields, drawn as one entity.
#[derive(Default)]
struct Outlines {
    strips: Vec<Vec<[f32; 3]>>,
    /// Per strip, the id of the target whose field it outlines.
    labels: Vec<String>,
}

impl Outlines {
    fn add(&mut self, target: &str, strips: Vec<Vec<[f32; 3]>>) {
        self.labels
            .extend(std::iter::repeat_n(target.to_string(), strips.len()));
        self.strips.extend(strips);
    }
}

impl Recording {
    /// Log outlines (nothing when there are none), static; labels show on hover.
    fn outlines(
        &self,
        path: &str,
        outlines: Outlines,
        colour: [u8; 4],
        radius_ui: f32,
    ) -> Result<(), CliError> {
        if outlines.strips.is_empty() {
            return Ok(());
        }
        self.stream()
            .log_static(
                path,
                &rerun::LineStrips3D::new(outlines.strips)
                    .with_colors([colour])
                    .with_radii([rerun::Radius::new_ui_points(radius_ui)])
                    .with_labels(outlines.labels)
                    .with_show_labels(false),
            )
            .map_err(log_err)
    }
}

/// The outline of a BCPF as polylines: its boundary curves, sampled, cut where they leave the
/// field.
fn outline(field: &Bcpf, r_max: f64) -> Vec<Vec<[f32; 3]>> {
    let mut strips = Vec::new();
    for curve in field.boundary_curves() {
        let mut current: Vec<[f32; 3]> = Vec::new();
        for p in curve.sample(test_step(r_max)) {
            if field.contains(p) {
                current.push(p3(p));
            } else if current.len() > 1 {
                strips.push(thin(&curve, std::mem::take(&mut current), r_max));
            } else {
                current.clear();
            }
        }
        if current.len() > 1 {
            strips.push(thin(&curve, current, r_max));
        }
    }
    strips
}

/// A curve drawn as a polyline: straight segments by their end points, arcs every
/// [`ARC_STEP_RAD`].
fn polyline(curve: &Curve) -> Vec<[f32; 3]> {
    match *curve {
        Curve::Line { a, b } => vec![p3(a), p3(b)],
        Curve::Arc { sweep, .. } => {
            let k = (sweep.abs() / ARC_STEP_RAD).ceil().max(1.0) as usize;
            (0..=k).map(|i| p3(curve.at(i as f64 / k as f64))).collect()
        }
    }
}

/// Spacing at which membership is tested along a BCPF curve, metres.
fn test_step(r_max: f64) -> f64 {
    (1.0 / OUTLINE_SAMPLES_PER_M).max(r_max / 400.0)
}

/// Keep only the points a run along `curve` needs to be drawn: the two ends of a straight run,
/// one point per [`ARC_STEP_RAD`] of an arc (the tested points are much denser).
fn thin(curve: &Curve, run: Vec<[f32; 3]>, r_max: f64) -> Vec<[f32; 3]> {
    match *curve {
        Curve::Line { .. } => vec![run[0], run[run.len() - 1]],
        Curve::Arc { radius, .. } => {
            let keep = ((radius * ARC_STEP_RAD) / test_step(r_max))
                .floor()
                .max(1.0) as usize;
            let last = run.len() - 1;
            run.iter()
                .enumerate()
                .filter(|(i, _)| i % keep == 0 || *i == last)
                .map(|(_, p)| *p)
                .collect()
        }
    }
}
