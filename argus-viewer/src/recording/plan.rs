//! The plan: cameras with their fields of view and sightlines, fleet routes, statistics.

use super::scene::{at, p3};
use super::{log_err, paths, style, Recording};
use crate::CliError;
use argus_core::verify::Verification;
use argus_core::{Plan, Scenario};
use glam::DVec2;
use std::fmt::Write as _;

impl Recording {
    /// Log the fleet's depot, static.
    pub fn depot(&self, depot: glam::DVec3) -> Result<(), CliError> {
        let d = [depot.x as f32, depot.y as f32, depot.z as f32];
        self.stream()
            .log_static(
                paths::DEPOT,
                &rerun::Points3D::new([d])
                    .with_radii([rerun::Radius::new_ui_points(8.0)])
                    .with_labels(["depot"]),
            )
            .map_err(log_err)
    }

    /// Log the plan's cameras, routes and a statistics document, static.
    pub fn plan(
        &self,
        s: &Scenario,
        plan: &Plan,
        verification: &Verification,
        depot: Option<glam::DVec3>,
    ) -> Result<(), CliError> {
        let rec = self.stream();
        let half = s.camera.aov.min(std::f64::consts::TAU) * 0.5;
        for cam in &plan.cameras {
            let path = paths::camera(&cam.id);
            let p = cam.position.xy();
            let z = cam.position.z.unwrap_or(0.0);
            let point = rerun::Points3D::new([at(p, z)])
                .with_colors([style::CAMERA])
                .with_radii([rerun::Radius::new_ui_points(6.0)])
                .with_labels([cam.id.as_str()]);
            if let Some(tilt) = cam.tilt_deg {
                rec.log_static(path.as_str(), &point).map_err(log_err)?;
                frustum(rec, &path, s, cam, tilt)?;
                continue;
            }
            // The view as one set of strips: the wedge (the camera, out along the sector's
            // edge, round the arc at r_max, back), then a sightline per covered target.
            let heading = cam.heading_deg.to_radians();
            let steps = 48;
            let mut wedge = vec![p3(p)];
            for k in 0..=steps {
                let a = heading - half + 2.0 * half * k as f64 / steps as f64;
                wedge.push(p3(p + DVec2::from_angle(a) * s.camera.r_max));
            }
            wedge.push(p3(p));
            let strips = std::iter::once(wedge).chain(
                cam.covers
                    .iter()
                    .filter_map(|id| s.target_index(id))
                    .map(|t| vec![p3(p), p3(s.targets[t].midpoint())]),
            );
            // Position and view in one entity and one log call (the file's cost is per chunk).
            rec.log_static(
                path.as_str(),
                &[
                    &point as &dyn rerun::AsComponents,
                    &rerun::LineStrips3D::new(strips).with_colors([style::FOV]),
                ],
            )
            .map_err(log_err)?;
        }
        if let Some(depot) = depot {
            self.depot(depot)?;
            let d = [depot.x as f32, depot.y as f32, depot.z as f32];
            let names = argus_core::file::route_names(&plan.routes);
            let drones: Vec<&str> = argus_core::file::by_drone(&plan.routes)
                .iter()
                .map(|d| d[0].drone.as_str())
                .collect();
            for (r, name) in plan.routes.iter().zip(&names) {
                // A drone's sorties share its colour.
                let k = drones.iter().position(|d| *d == r.drone).unwrap_or(0);
                let mut pts = vec![d];
                for id in &r.cameras {
                    if let Some(c) = plan.cameras.iter().find(|c| &c.id == id) {
                        pts.push(at(c.position.xy(), c.position.z.unwrap_or(0.0)));
                    }
                }
                pts.push(d);
                let label = format!("{name}: {}", r.cameras.join(" → "));
                rec.log_static(
                    paths::route(name).as_str(),
                    &rerun::LineStrips3D::new([pts])
                        .with_colors([style::ROUTES[k % style::ROUTES.len()]])
                        .with_radii([rerun::Radius::new_ui_points(2.0)])
                        .with_labels([label]),
                )
                .map_err(log_err)?;
            }
        }
        rec.log_static(
            paths::STATS,
            &rerun::TextDocument::from_markdown(statistics(s, plan, verification)),
        )
        .map_err(log_err)?;
        Ok(())
    }
}

/// A 3D camera: a Transform3D and Pinhole at `<camera>/view`, so the viewer draws its frustum
/// (out to the farthest target it covers) and can look through it; sightlines to the centres of
/// the targets it covers.
fn frustum(
    rec: &rerun::RecordingStream,
    path: &str,
    s: &Scenario,
    cam: &argus_core::file::PlannedCamera,
    tilt_deg: f64,
) -> Result<(), CliError> {
    let p = cam.position.with_altitude(0.0);
    let centres: Vec<glam::DVec3> = cam
        .covers
        .iter()
        .filter_map(|id| s.target_index(id))
        .map(|t| {
            let t = &s.targets[t];
            t.midpoint().extend((t.base + t.top()) * 0.5)
        })
        .collect();
    let reach = centres.iter().map(|c| c.distance(p)).fold(1.0, f64::max);
    let (pan, tilt) = (cam.heading_deg.to_radians(), tilt_deg.to_radians());
    let (sa, ca) = pan.sin_cos();
    let (sb, cb) = tilt.sin_cos();
    let forward = glam::DVec3::new(cb * ca, cb * sa, sb);
    let right = glam::DVec3::new(sa, -ca, 0.0);
    let up = right.cross(forward);
    let f32s = |v: glam::DVec3| v.as_vec3().to_array();
    // Columns: the camera's right, down and forward axes (RDF) in the world.
    let axes = [f32s(right), f32s(-up), f32s(forward)];
    let aspect = (s.camera.aov * 0.5).tan() / (s.camera.vertical_aov * 0.5).tan();
    rec.log_static(
        format!("{path}/view"),
        &[
            &rerun::Transform3D::from_translation_mat3x3(f32s(p), axes) as &dyn rerun::AsComponents,
            &rerun::Pinhole::from_fov_and_aspect_ratio(s.camera.vertical_aov as f32, aspect as f32)
                .with_camera_xyz(rerun::components::ViewCoordinates::RDF)
                .with_image_plane_distance(reach as f32),
        ],
    )
    .map_err(log_err)?;
    let lines: Vec<[[f32; 3]; 2]> = centres.iter().map(|c| [f32s(p), f32s(*c)]).collect();
    rec.log_static(
        format!("{path}/sightlines"),
        &rerun::LineStrips3D::new(lines).with_colors([style::FOV]),
    )
    .map_err(log_err)?;
    Ok(())
}

/// The statistics document.
fn statistics(s: &Scenario, plan: &Plan, v: &Verification) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# {}\n", s.name);
    let _ = writeln!(md, "| | |\n|---|---|");
    let _ = writeln!(md, "| method | {} |", plan.method);
    let _ = writeln!(md, "| targets | {} |", s.targets.len());
    let _ = writeln!(md, "| drones | {} |", plan.cameras.len());
    let _ = writeln!(md, "| covered | {} |", v.covered());
    let _ = writeln!(md, "| uncoverable | {} |", plan.uncoverable.len());
    let _ = writeln!(md, "| candidates | {} |", plan.stats.candidates);
    let _ = writeln!(md, "| configurations | {} |", plan.stats.configurations);
    let _ = writeln!(
        md,
        "| camera | θ {:.0}°, r {}–{} m, φ {:.0}° |",
        s.camera.aov.to_degrees(),
        s.camera.r_min,
        s.camera.r_max,
        s.camera.max_view_angle.to_degrees()
    );
    let _ = writeln!(
        md,
        "| verify | {} |",
        if v.passed() { "PASS" } else { "FAIL" }
    );
    if !plan.routes.is_empty() {
        let _ = writeln!(
            md,
            "\n## Routes\n\n| drone | cameras | length | time | energy |\n|---|---|---|---|---|"
        );
        for (r, name) in plan
            .routes
            .iter()
            .zip(argus_core::file::route_names(&plan.routes))
        {
            let _ = writeln!(
                md,
                "| {} | {} | {:.1} m | {:.1} s | {:.0} J |",
                name,
                r.cameras.join(" → "),
                r.length_m,
                r.time_s,
                r.energy_j
            );
        }
    }
    if !plan.uncoverable.is_empty() {
        let _ = writeln!(md, "\n## Uncoverable\n");
        for u in &plan.uncoverable {
            let _ = writeln!(md, "- **{}**: {}", u.target, u.reason);
        }
    }
    md
}
