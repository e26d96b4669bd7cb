//! The camera section of a scenario file: the 2D camera, its 3D gimbal and its pose
//! tolerance.

use super::problems::Problems;
use super::CameraSpec;
use crate::model::{Camera, PoseTolerance};

/// The camera, or problems with it.
pub(super) fn validate_camera(c: &CameraSpec, p: &mut Problems) -> Camera {
    if p.finite("camera.aov_deg", c.aov_deg) && !(c.aov_deg > 0.0 && c.aov_deg <= 360.0) {
        p.add(
            "camera.aov_deg",
            format!("is {}, expected a value in (0, 360]", c.aov_deg),
        );
    }
    p.non_negative("camera.r_min", c.r_min);
    p.positive("camera.r_max", c.r_max);
    if c.r_min.is_finite() && c.r_max.is_finite() && c.r_min >= c.r_max {
        p.add(
            "camera.r_min",
            format!("is {}, must be less than r_max ({})", c.r_min, c.r_max),
        );
    }
    if p.finite("camera.max_view_angle_deg", c.max_view_angle_deg)
        && !(c.max_view_angle_deg > 0.0 && c.max_view_angle_deg <= 90.0)
    {
        p.add(
            "camera.max_view_angle_deg",
            format!("is {}, expected a value in (0, 90]", c.max_view_angle_deg),
        );
    }
    let gimbal = validate_gimbal(c, p);
    let tolerance = validate_tolerance(c, p);
    Camera {
        aov: c.aov_deg.to_radians(),
        r_min: c.r_min,
        r_max: c.r_max,
        max_view_angle: c.max_view_angle_deg.to_radians(),
        vertical_aov: gimbal[0],
        tilt_min: gimbal[1],
        tilt_max: gimbal[2],
        max_elevation: gimbal[3],
        tolerance,
    }
}

/// The camera's pose tolerance: lengths non-negative, angles in `[0°, 90°)`.
fn validate_tolerance(c: &CameraSpec, p: &mut Problems) -> PoseTolerance {
    let mut length = |path: &str, v: Option<f64>| match v {
        Some(v) if p.non_negative(path, v) => v,
        _ => 0.0,
    };
    let horizontal = length("camera.position_tolerance_m", c.position_tolerance_m);
    let vertical = length("camera.vertical_tolerance_m", c.vertical_tolerance_m);
    let mut angle = |path: &str, v: Option<f64>| match v {
        Some(v) if p.finite(path, v) && !(0.0..90.0).contains(&v) => {
            p.add(path, format!("is {v}, expected a value in [0, 90)"));
            0.0
        }
        Some(v) if v.is_finite() => v.to_radians(),
        _ => 0.0,
    };
    let heading = angle("camera.heading_tolerance_deg", c.heading_tolerance_deg);
    let tilt = angle("camera.tilt_tolerance_deg", c.tilt_tolerance_deg);
    PoseTolerance {
        horizontal,
        vertical,
        heading,
        tilt,
    }
}

/// The 3D camera fields, in radians: `[vertical_aov, tilt_min, tilt_max, max_elevation]`.
fn validate_gimbal(c: &CameraSpec, p: &mut Problems) -> [f64; 4] {
    let mut in_range = |path: &str, v: Option<f64>, default: f64, lo: f64, hi: f64, open: bool| {
        let Some(v) = v else {
            return default;
        };
        if p.finite(path, v) {
            let ok = if open {
                v > lo && v < hi
            } else {
                v >= lo && v <= hi
            };
            if !ok {
                let (l, r) = if open { ("(", ")") } else { ("[", "]") };
                p.add(
                    path,
                    format!("is {v}, expected a value in {l}{lo}, {hi}{r}"),
                );
            }
        }
        v.to_radians()
    };
    let vertical = in_range(
        "camera.vertical_aov_deg",
        c.vertical_aov_deg,
        Camera::vertical_aov_for(c.aov_deg.to_radians()).to_degrees(),
        0.0,
        180.0,
        true,
    );
    let tilt_min = in_range(
        "camera.tilt_min_deg",
        c.tilt_min_deg,
        -90.0,
        -90.0,
        90.0,
        false,
    );
    let tilt_max = in_range(
        "camera.tilt_max_deg",
        c.tilt_max_deg,
        30.0,
        -90.0,
        90.0,
        false,
    );
    if tilt_min > tilt_max {
        p.add(
            "camera.tilt_min_deg",
            format!(
                "is {}, must not exceed tilt_max_deg ({})",
                tilt_min.to_degrees(),
                tilt_max.to_degrees()
            ),
        );
    }
    let elevation = c.max_elevation_deg.unwrap_or(60.0);
    if p.finite("camera.max_elevation_deg", elevation) && !(elevation > 0.0 && elevation <= 90.0) {
        p.add(
            "camera.max_elevation_deg",
            format!("is {elevation}, expected a value in (0, 90]"),
        );
    }
    [vertical, tilt_min, tilt_max, elevation.to_radians()]
}
