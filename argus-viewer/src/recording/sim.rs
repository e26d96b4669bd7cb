//! A simulation run on the `sim_time` timeline: per drone its pose, velocity, setpoint, rotor
//! thrusts, energy and camera; per target whether it has been captured and whether it is
//! covered now, and how it moves; the fraction covered now; the configurations of every
//! replan; the event log.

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
    /// Log a run that flew routes: time series in columns (one chunk per entity and
    /// component), events and captures as they happened.
    pub fn simulation(&self, s: &Scenario, plan: &Plan, r: &SimReport) -> Result<(), CliError> {
        self.fleet(s, r)?;
        let rec = self.stream();
        // A marker on each target from the first shot, from the actual pose, that covers it.
        let mut seen = vec![false; s.targets.len()];
        for c in &r.captures {
            rec.set_duration_secs(SIM_TIME, c.t);
            for &t in &c.covered {
                if std::mem::replace(&mut seen[t], true) {
                    continue;
                }
                let target = &s.targets[t];
                rec.log(
                    format!("{}/captured", paths::target(&target.id)),
                    &rerun::Points3D::new([f32s(centre(target))])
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

    /// Log a watch of moving targets: what every run has, the configurations of every
    /// replan, labelled with the drone sent to each, and `summary` as the statistics.
    pub fn watch(
        &self,
        s: &Scenario,
        r: &SimReport,
        bounds: &argus_sim::bound::Bounds,
        summary: &str,
    ) -> Result<(), CliError> {
        self.fleet(s, r)?;
        let rec = self.stream();
        // The teleport bounds beside the fleet's coverage.
        for (path, bound) in [
            (paths::COVERAGE_BOUND, &bounds.teleport),
            (paths::COVERAGE_REACH, &bounds.within_reach),
        ] {
            send(
                rec,
                path,
                TimeColumn::new_duration_secs(SIM_TIME, bound.iter().map(|b| b.t)),
                rerun::Scalars::new(bound.iter().map(|b| b.fraction(r.targets)))
                    .columns_of_unit_batches(),
            )?;
        }
        rec.log_static(
            paths::STATS,
            &rerun::TextDocument::from_markdown(format!(
                "# Watch of {}\n\n```text\n{summary}```\n",
                s.name
            )),
        )
        .map_err(log_err)?;
        for replan in &r.replans {
            rec.set_duration_secs(SIM_TIME, replan.t);
            let sent: Vec<(usize, &argus_sim::watch::Offer)> = replan
                .assigned
                .iter()
                .enumerate()
                .filter_map(|(k, a)| a.as_ref().map(|a| (k, a)))
                .collect();
            rec.log(
                paths::WATCH_CAMERAS,
                &rerun::Points3D::new(sent.iter().map(|(_, a)| f32s(a.position)))
                    .with_colors([style::CAMERA])
                    .with_radii([rerun::Radius::new_ui_points(6.0)])
                    .with_labels(sent.iter().map(|(k, a)| {
                        format!(
                            "d{}{}: {} targets",
                            k + 1,
                            if a.holder == Some(*k) { " keeps" } else { "" },
                            a.covers.len()
                        )
                    })),
            )
            .map_err(log_err)?;
            // Where the fleet predicted each target would walk over the replan's horizon.
            let strips = replan.predicted.iter().map(|m| {
                (0..=argus_sim::surveil::HORIZON_S as usize)
                    .map(|dt| {
                        let (at, _) = m.after(dt as f64);
                        [at.x as f32, at.y as f32, 0.1]
                    })
                    .collect::<Vec<_>>()
            });
            rec.log(
                paths::WATCH_PREDICTED,
                &rerun::LineStrips3D::new(strips)
                    .with_colors([style::PREDICTED])
                    .with_radii([rerun::Radius::new_ui_points(1.5)]),
            )
            .map_err(log_err)?;
        }
        rec.reset_time();
        Ok(())
    }

    /// What every run logs: the drones, the events, what is covered now, how targets move.
    fn fleet(&self, s: &Scenario, r: &SimReport) -> Result<(), CliError> {
        self.drones(s, r)?;
        self.coverage(s, r)?;
        if s.moving() {
            self.motion(s, r)?;
        }
        let rec = self.stream();
        for e in &r.events {
            rec.set_duration_secs(SIM_TIME, e.t);
            let level = if e.kind.is_defect() {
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
        rec.reset_time();
        Ok(())
    }

    /// Per target a marker coloured by whether some drone covers it now (logged when that
    /// changes), and the fraction of targets covered now.
    fn coverage(&self, s: &Scenario, r: &SimReport) -> Result<(), CliError> {
        let rec = self.stream();
        for (i, target) in s.targets.iter().enumerate() {
            let path = format!("{}/now", paths::target(&target.id));
            rec.log_static(
                path.as_str(),
                &rerun::Points3D::new([f32s(centre(target) + DVec3::Z * 0.3)])
                    .with_radii([rerun::Radius::new_ui_points(5.0)]),
            )
            .map_err(log_err)?;
            let mut changes: Vec<(f64, bool)> = Vec::new();
            for c in &r.coverage {
                let now = c.covered.binary_search(&i).is_ok();
                if changes.last().is_none_or(|&(_, was)| was != now) {
                    changes.push((c.t, now));
                }
            }
            let colors =
                rerun::Points3D::update_fields().with_colors(changes.iter().map(|&(_, c)| {
                    if c {
                        style::COVERED
                    } else {
                        style::NOT_COVERED
                    }
                }));
            send(
                rec,
                path.as_str(),
                TimeColumn::new_duration_secs(SIM_TIME, changes.iter().map(|c| c.0)),
                colors.columns_of_unit_batches(),
            )?;
        }
        let fraction = rerun::Scalars::new(r.coverage.iter().map(|c| c.fraction(r.targets)));
        send(
            rec,
            paths::COVERAGE,
            TimeColumn::new_duration_secs(SIM_TIME, r.coverage.iter().map(|c| c.t)),
            fraction.columns_of_unit_batches(),
        )
    }

    /// Moving targets: a transform per target, 10 times a simulated second, that carries its
    /// outline (logged where it stood at t = 0) to where its track puts it.
    fn motion(&self, s: &Scenario, r: &SimReport) -> Result<(), CliError> {
        let rec = self.stream();
        let times: Vec<f64> = (0..=(r.duration_s * 10.0).ceil() as usize)
            .map(|i| i as f64 * 0.1)
            .collect();
        for track in &s.tracks {
            let target = &s.targets[track.target];
            let poses: Vec<(DVec3, DQuat)> = times
                .iter()
                .map(|&t| {
                    let (shift, turn) = track.displacement(target, t);
                    (shift.extend(0.0), DQuat::from_rotation_z(turn))
                })
                .collect();
            let pose = rerun::Transform3D::update_fields()
                .with_many_translation(poses.iter().map(|p| f32s(p.0)))
                .with_many_quaternion(poses.iter().map(|p| quat(p.1)));
            send(
                rec,
                paths::target(&target.id).as_str(),
                TimeColumn::new_duration_secs(SIM_TIME, times.iter().copied()),
                pose.columns_of_unit_batches(),
            )?;
        }
        Ok(())
    }

    /// Per drone: pose, camera, velocity, setpoint, thrusts, energy, tracking error.
    fn drones(&self, s: &Scenario, r: &SimReport) -> Result<(), CliError> {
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
        Ok(())
    }
}

/// The middle of a target's rectangle (its midpoint in 2D).
fn centre(t: &argus_core::Target) -> DVec3 {
    t.midpoint().extend((t.base + t.top()) * 0.5)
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
