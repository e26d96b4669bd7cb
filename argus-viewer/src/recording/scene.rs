//! The scenario: targets (with facing arrows, coloured by status) and obstacles.

use super::{log_err, paths, style, Recording};
use crate::CliError;
use argus_core::verify::{TargetStatus, Verification};
use argus_core::Scenario;

/// A 2D point at z = 0, as rerun wants it.
pub(crate) fn p3(v: glam::DVec2) -> [f32; 3] {
    at(v, 0.0)
}

/// A 2D point at height `z`, as rerun wants it.
pub(crate) fn at(v: glam::DVec2, z: f64) -> [f32; 3] {
    [v.x as f32, v.y as f32, z as f32]
}

/// The outline of the vertical rectangle over `a → b` from `z0` to `z1`, as one closed strip.
fn rectangle(a: glam::DVec2, b: glam::DVec2, z0: f64, z1: f64) -> Vec<[f32; 3]> {
    vec![at(a, z0), at(b, z0), at(b, z1), at(a, z1), at(a, z0)]
}

impl Recording {
    /// Log the scenario, static. With a verification, targets are coloured covered /
    /// uncoverable / not covered.
    pub fn scenario(&self, s: &Scenario, status: Option<&Verification>) -> Result<(), CliError> {
        let rec = self.stream();
        for (i, t) in s.targets.iter().enumerate() {
            let colour = match status.map(|v| &v.targets[i]) {
                None => style::TARGET,
                Some(TargetStatus::Covered { .. }) => style::COVERED,
                Some(TargetStatus::ListedUncoverable { .. }) => style::UNCOVERABLE,
                Some(TargetStatus::NotCovered { .. }) => style::NOT_COVERED,
            };
            let path = paths::target(&t.id);
            let width = t.width() as f32;
            let outline = match t.height {
                Some(_) => rectangle(t.a, t.b, t.base, t.top()),
                None => vec![p3(t.a), p3(t.b)],
            };
            let mid = (t.base + t.top()) * 0.5;
            let arrow = (t.pose * (width as f64 * 0.6).max(0.3)).as_vec2();
            // The segment and its facing arrow in one entity and one log call: the file's
            // cost is per chunk, and a chunk is per entity and call.
            rec.log_static(
                path.as_str(),
                &[
                    &rerun::LineStrips3D::new([outline])
                        .with_colors([colour])
                        .with_radii([rerun::Radius::new_ui_points(3.0)])
                        .with_labels([t.id.as_str()])
                        as &dyn rerun::AsComponents,
                    &rerun::Arrows3D::from_vectors([[arrow.x, arrow.y, 0.0]])
                        .with_origins([at(t.midpoint(), mid)])
                        .with_colors([colour]),
                ],
            )
            .map_err(log_err)?;
        }
        for o in &s.obstacles {
            let mut pts: Vec<[f32; 3]> = o.points.iter().map(|p| p3(*p)).collect();
            if o.closed {
                pts.push(pts[0]);
            }
            let mut strips = vec![pts];
            if let Some(h) = o.height {
                // Walls: the footprint raised to the top, and the vertical edges.
                strips.push(strips[0].iter().map(|p| [p[0], p[1], h as f32]).collect());
                strips.extend(o.points.iter().map(|p| vec![p3(*p), at(*p, h)]));
            }
            let lines = rerun::LineStrips3D::new(strips)
                .with_colors([style::OBSTACLE])
                .with_radii([rerun::Radius::new_ui_points(2.0)])
                .with_labels([o.id.as_str()]);
            let path = paths::obstacle(&o.id);
            match o.height {
                Some(h) => rec.log_static(
                    path.as_str(),
                    &[&lines as &dyn rerun::AsComponents, &solid(o, h)],
                ),
                None => rec.log_static(path.as_str(), &lines),
            }
            .map_err(log_err)?;
        }
        Ok(())
    }
}

/// An obstacle with a height as a translucent mesh: a quad per wall, and the roof of a closed
/// convex footprint (a fan; other roofs are left open, their outline is drawn anyway).
fn solid(o: &argus_core::Obstacle, h: f64) -> rerun::Mesh3D {
    let mut vertices: Vec<[f32; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    for e in o.edges() {
        let k = vertices.len() as u32;
        vertices.extend([p3(e.a), p3(e.b), at(e.b, h), at(e.a, h)]);
        triangles.extend([[k, k + 1, k + 2], [k, k + 2, k + 3]]);
    }
    let pts = &o.points;
    let n = pts.len();
    let turns: Vec<argus_core::geometry::Side> = (0..n)
        .map(|i| argus_core::geometry::orient(pts[i], pts[(i + 1) % n], pts[(i + 2) % n]))
        .collect();
    if o.closed && n >= 3 && turns.windows(2).all(|w| w[0] == w[1]) {
        let k = vertices.len() as u32;
        vertices.extend(pts.iter().map(|p| at(*p, h)));
        triangles.extend((1..n as u32 - 1).map(|i| [k, k + i, k + i + 1]));
    }
    rerun::Mesh3D::new(vertices)
        .with_triangle_indices(triangles)
        .with_albedo_factor(style::SOLID)
}
