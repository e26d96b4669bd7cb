//! A simulation run as MCAP with Foxglove protobuf schemas, for Foxglove and for Rerun (which
//! opens such files directly: FrameTransform becomes Transform3D, Log becomes TextLog).
//!
//! ```text
//! /tf        FrameTransform   world → d<k> every sample; world → <target id> at t = 0 (moving
//!                             targets: 10 times a second)
//! /scene     SceneUpdate      obstacles (in world) and targets (in their own frames) as line
//!                             outlines, once, at t = 0
//! /events    Log              take-off, arrive, capture, land, collision, failure, reroute,
//!                             replan, handover, fence (name: the drone, or `fleet`);
//!                             collisions and fence breaches at level ERROR
//! ```
//!
//! Log times are simulated time in nanoseconds from 0.

use crate::CliError;
use argus_core::Scenario;
use argus_sim::SimReport;
use foxglove::messages::{
    line_primitive, log, Color, FrameTransform, LinePrimitive, Log, Point3, Quaternion,
    SceneEntity, SceneUpdate, Timestamp, Vector3,
};
use foxglove::{ChannelBuilder, Context, McapWriter};
use glam::{DQuat, DVec3};
use std::path::Path;

/// Topic of the transforms.
pub const TF: &str = "/tf";
/// Topic of the static geometry.
pub const SCENE: &str = "/scene";
/// Topic of the mission events.
pub const EVENTS: &str = "/events";

fn nanos(t: f64) -> u64 {
    (t * 1e9).round().max(0.0) as u64
}

fn stamp(t: f64) -> Option<Timestamp> {
    let n = nanos(t);
    Some(Timestamp::new(
        (n / 1_000_000_000) as u32,
        (n % 1_000_000_000) as u32,
    ))
}

fn vector(v: DVec3) -> Option<Vector3> {
    Some(Vector3 {
        x: v.x,
        y: v.y,
        z: v.z,
    })
}

fn outline(points: impl IntoIterator<Item = DVec3>, color: [f64; 3]) -> LinePrimitive {
    LinePrimitive {
        r#type: line_primitive::Type::LineStrip as i32,
        thickness: 2.0,
        scale_invariant: true,
        points: points
            .into_iter()
            .map(|p| Point3 {
                x: p.x,
                y: p.y,
                z: p.z,
            })
            .collect(),
        color: Some(Color {
            r: color[0],
            g: color[1],
            b: color[2],
            a: 1.0,
        }),
        ..Default::default()
    }
}

/// Write the run to `path` (through a temporary file beside it, renamed at the end).
pub fn write(path: &Path, s: &Scenario, r: &SimReport) -> Result<(), CliError> {
    let fail = |e: &dyn std::fmt::Display| CliError {
        code: 2,
        message: format!("{}: cannot write: {e}", path.display()),
    };
    let tmp = path.with_extension("mcap.partial");
    let _ = std::fs::remove_file(&tmp);
    let ctx = Context::new();
    let writer = McapWriter::new()
        .context(&ctx)
        .create_new_buffered_file(&tmp)
        .map_err(|e| fail(&e))?;
    let tf = ChannelBuilder::new(TF)
        .context(&ctx)
        .build::<FrameTransform>();
    let scene = ChannelBuilder::new(SCENE)
        .context(&ctx)
        .build::<SceneUpdate>();
    let events = ChannelBuilder::new(EVENTS).context(&ctx).build::<Log>();

    let mut entities = Vec::new();
    // Every frame transform, written in time order once all are made (targets and drones
    // interleaved), so that the file's chunks are ordered by time and players can seek.
    let mut transforms: Vec<(u64, FrameTransform)> = Vec::new();
    // A target's frame sits at its centre, turned by how far it has turned since t = 0; its
    // outline is drawn in that frame, so that it moves with it.
    let motion_times: Vec<f64> = (0..=(r.duration_s * 10.0).ceil() as usize)
        .map(|i| i as f64 * 0.1)
        .collect();
    for (i, t) in s.targets.iter().enumerate() {
        let centre = t.midpoint().extend((t.base + t.top()) * 0.5);
        let track = s.tracks.iter().find(|k| k.target == i);
        let times = if track.is_some() {
            &motion_times[..]
        } else {
            &[0.0][..]
        };
        for &time in times {
            let (at, turn) = track.map_or((centre, DQuat::IDENTITY), |k| {
                let (at, heading) = k.pose_at(time);
                (
                    at.extend(centre.z),
                    DQuat::from_rotation_z(heading - t.pose.to_angle()),
                )
            });
            transforms.push((
                nanos(time),
                FrameTransform {
                    timestamp: stamp(time),
                    parent_frame_id: "world".into(),
                    child_frame_id: t.id.clone(),
                    translation: vector(at),
                    rotation: Some(Quaternion {
                        x: turn.x,
                        y: turn.y,
                        z: turn.z,
                        w: turn.w,
                    }),
                },
            ));
        }
        let (z0, z1) = (t.base, t.top());
        let corners = [
            t.a.extend(z0),
            t.b.extend(z0),
            t.b.extend(z1),
            t.a.extend(z1),
            t.a.extend(z0),
        ]
        .map(|p| p - centre);
        entities.push(SceneEntity {
            timestamp: stamp(0.0),
            frame_id: t.id.clone(),
            id: format!("target/{}", t.id),
            lines: vec![outline(corners, [0.2, 0.8, 0.35])],
            ..Default::default()
        });
    }
    for o in &s.obstacles {
        let h = o.height.unwrap_or(0.0);
        let mut lines: Vec<LinePrimitive> = o
            .edges()
            .map(|e| {
                outline(
                    [
                        e.a.extend(0.0),
                        e.b.extend(0.0),
                        e.b.extend(h),
                        e.a.extend(h),
                        e.a.extend(0.0),
                    ],
                    [0.6, 0.6, 0.65],
                )
            })
            .collect();
        if lines.is_empty() {
            lines.push(outline(
                o.points.iter().map(|p| p.extend(0.0)),
                [0.6, 0.6, 0.65],
            ));
        }
        entities.push(SceneEntity {
            timestamp: stamp(0.0),
            frame_id: "world".into(),
            id: format!("obstacle/{}", o.id),
            lines,
            ..Default::default()
        });
    }
    scene.log_with_time(
        &SceneUpdate {
            deletions: Vec::new(),
            entities,
        },
        0u64,
    );

    for (k, samples) in r.samples.iter().enumerate() {
        let drone = format!("d{}", k + 1);
        for x in samples {
            let q = x.rotation;
            transforms.push((
                nanos(x.t),
                FrameTransform {
                    timestamp: stamp(x.t),
                    parent_frame_id: "world".into(),
                    child_frame_id: drone.clone(),
                    translation: vector(x.position),
                    rotation: Some(Quaternion {
                        x: q.x,
                        y: q.y,
                        z: q.z,
                        w: q.w,
                    }),
                },
            ));
        }
    }
    // Stable: at equal times, targets before drones, each in its own order.
    transforms.sort_by_key(|&(time, _)| time);
    for (time, transform) in &transforms {
        tf.log_with_time(transform, *time);
    }
    for e in &r.events {
        let level = if e.kind.is_defect() {
            log::Level::Error
        } else {
            log::Level::Info
        };
        events.log_with_time(
            &Log {
                timestamp: stamp(e.t),
                level: level as i32,
                message: format!("{}: {}", e.kind, e.text),
                name: e.drone.map_or("fleet".into(), |k| format!("d{}", k + 1)),
                ..Default::default()
            },
            nanos(e.t),
        );
    }
    writer.close().map_err(|e| fail(&e))?;
    std::fs::rename(&tmp, path).map_err(|e| fail(&e))?;
    Ok(())
}
