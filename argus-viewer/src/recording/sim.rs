//! A simulation run on the `sim_time` timeline: per drone its pose, velocity, setpoint, rotor
//! thrusts, energy and camera; per target whether it has been captured; the event log.

use super::{log_err, paths, style, Recording};
use crate::CliError;
use argus_core::{Plan, Scenario};
use argus_sim::SimReport;
use glam::{DMat3, DQuat, DVec3};
use rerun::TimeColumn;

/// Name of the simulation timeline.
pub const SIM_TIME: &str = "sim_time";

fn f32s(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

fn quat(q: DQuat) -> rerun::Quaternion {
    let q = q.as_quat();
    rerun::Quaternion::from_xyzw([q.x, q.y, q.z, q.w])
}

impl Recording {
    /// Log the run: time series in columns (one chunk per entity and component), events and
    /// captures as they happened.
    pub fn simulation(&self, s: &Scenario, plan: &Plan, r: &SimReport) -> Result<(), CliError> {
        let rec = self.stream();
        let cam = &s.camera;
        let aspect = if s.is_3d() {
            (cam.aov * 0.5).tan() / (cam.vertical_aov * 0.5).tan()
        } else {
            4.0 / 3.0
        };
        let fov_y = if s.is_3d() {
            cam.vertical_aov
        } else {
            2.0 * (0.75 * (cam.aov.min(3.0) * 0.5).tan()).atan()
        };
        for (k, samples) in r.samples.iter().enumerate() {
            let drone = format!("d{}", k + 1);
            let path = paths::drone(&drone);
            let times = || TimeColumn::new_duration_secs(SIM_TIME, samples.iter().map(|x| x.t));
            let pose = rerun::Transform3D::update_fields()
                .with_many_translation(samples.iter().map(|x| f32s(x.position)))
                .with_many_quaternion(samples.iter().map(|x| quat(x.rotation)));
            send(rec, path.as_str(), times(), pose.columns_of_unit_batches())?;
            rec.log_static(
                format!("{path}/body"),
                &rerun::Boxes3D::from_half_sizes([[0.25, 0.25, 0.05]])
                    .with_colors([style::ROUTES[k % style::ROUTES.len()]])
                    .with_labels([drone.as_str()]),
            )
            .map_err(log_err)?;
            // The camera: the gimbal's pan and tilt relative to the body.
            let camera_axes = |x: &argus_sim::Sample, yaw: f64| {
                let (sa, ca) = yaw.sin_cos();
                let (sb, cb) = x.tilt.sin_cos();
                let forward = DVec3::new(cb * ca, cb * sa, sb);
                let right = DVec3::new(sa, -ca, 0.0);
                let down = -right.cross(forward);
                let world = DMat3::from_cols(right, down, forward);
                DQuat::from_mat3(&(DMat3::from_quat(x.rotation).transpose() * world))
            };
            let yaws: Vec<f64> = samples
                .iter()
                .map(|x| {
                    let b = DMat3::from_quat(x.rotation).col(0);
                    b.y.atan2(b.x)
                })
                .collect();
            let camera = rerun::Transform3D::update_fields().with_many_quaternion(
                samples
                    .iter()
                    .zip(&yaws)
                    .map(|(x, &yaw)| quat(camera_axes(x, yaw))),
            );
            send(
                rec,
                format!("{path}/camera").as_str(),
                times(),
                camera.columns_of_unit_batches(),
            )?;
            rec.log_static(
                format!("{path}/camera"),
                &rerun::Pinhole::from_fov_and_aspect_ratio(fov_y as f32, aspect as f32)
                    .with_camera_xyz(rerun::components::ViewCoordinates::RDF)
                    .with_image_plane_distance(2.0),
            )
            .map_err(log_err)?;
            let velocity = rerun::Arrows3D::update_fields()
                .with_vectors(samples.iter().map(|x| f32s(x.velocity)))
                .with_origins(samples.iter().map(|x| f32s(x.position)));
            send(
                rec,
                paths::drone_part(&drone, "velocity").as_str(),
                times(),
                velocity.columns_of_unit_batches(),
            )?;
            let setpoint = rerun::Points3D::update_fields()
                .with_positions(samples.iter().map(|x| f32s(x.commanded)));
            send(
                rec,
                paths::drone_part(&drone, "setpoint").as_str(),
                times(),
                setpoint.columns_of_unit_batches(),
            )?;
            for rotor in 0..4 {
                let thrust = rerun::Scalars::new(samples.iter().map(|x| x.thrusts[rotor]));
                send(
                    rec,
                    format!("{}/thrust/r{rotor}", paths::series(&drone)).as_str(),
                    times(),
                    thrust.columns_of_unit_batches(),
                )?;
            }
            let energy = rerun::Scalars::new(samples.iter().map(|x| x.energy_j));
            send(
                rec,
                format!("{}/energy_j", paths::series(&drone)).as_str(),
                times(),
                energy.columns_of_unit_batches(),
            )?;
            let error =
                rerun::Scalars::new(samples.iter().map(|x| x.position.distance(x.commanded)));
            send(
                rec,
                format!("{}/tracking_error_m", paths::series(&drone)).as_str(),
                times(),
                error.columns_of_unit_batches(),
            )?;
        }
        for e in &r.events {
            rec.set_duration_secs(SIM_TIME, e.t);
            let level = if e.kind == "collision" {
                rerun::TextLogLevel::ERROR
            } else {
                rerun::TextLogLevel::INFO
            };
            rec.log(
                paths::EVENTS,
                &rerun::TextLog::new(format!("{}: {}", e.kind, e.text)).with_level(level),
            )
            .map_err(log_err)?;
        }
        // A marker on each target from the first shot, from the actual pose, that covers it.
        let mut seen = vec![false; s.targets.len()];
        for c in &r.captures {
            rec.set_duration_secs(SIM_TIME, c.t);
            for &t in &c.covered {
                if std::mem::replace(&mut seen[t], true) {
                    continue;
                }
                let target = &s.targets[t];
                let centre = target.midpoint().extend((target.base + target.top()) * 0.5);
                rec.log(
                    format!("{}/captured", paths::target(&target.id)),
                    &rerun::Points3D::new([f32s(centre)])
                        .with_colors([style::COVERED])
                        .with_radii([rerun::Radius::new_ui_points(8.0)])
                        .with_labels([format!("captured by {}", plan.cameras[c.camera].id)]),
                )
                .map_err(log_err)?;
            }
        }
        rec.reset_time();
        Ok(())
    }
}

/// One archetype's columns on the `sim_time` column `times`.
fn send(
    rec: &rerun::RecordingStream,
    path: &str,
    times: TimeColumn,
    columns: rerun::SerializationResult<impl IntoIterator<Item = rerun::SerializedComponentColumn>>,
) -> Result<(), CliError> {
    rec.send_columns(path, [times], columns.map_err(ser_err)?)
        .map_err(log_err)
}

fn ser_err(e: rerun::SerializationError) -> CliError {
    CliError {
        code: 1,
        message: format!("recording: {e}"),
    }
}
