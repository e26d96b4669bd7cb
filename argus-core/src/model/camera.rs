/// The camera every drone carries (paper §3.1): angle of view θ, range `[r_min, r_max]`, and the
/// largest angle φ between a target's pose and the line of sight from its midpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Angle of view θ, radians, in `(0, 2π]`.
    pub aov: f64,
    /// Nearest acceptable distance to any point of a target, metres.
    pub r_min: f64,
    /// Farthest acceptable distance to any point of a target, metres.
    pub r_max: f64,
    /// φ, radians, in `(0, π/2]`.
    pub max_view_angle: f64,
    /// 3D only: vertical angle of view θ_v of the pinhole, radians, in `(0, π)`.
    pub vertical_aov: f64,
    /// 3D only: lowest gimbal tilt, radians (0 is horizontal, negative looks down).
    pub tilt_min: f64,
    /// 3D only: highest gimbal tilt, radians.
    pub tilt_max: f64,
    /// 3D only: the largest elevation of the camera above (or below) a target's centre, seen
    /// from that centre, at which its front still counts as seen; radians in `(0, π/2]`.
    pub max_elevation: f64,
}

impl Camera {
    /// A camera with `r_min = 0` and φ = 90°, angles given in degrees, and the 3D defaults of
    /// a scenario file: the vertical angle of a 4:3 sensor ([`Camera::vertical_aov_for`]), tilt
    /// from −90° to +30°, maximum elevation 60°.
    ///
    /// ```
    /// let cam = argus_core::Camera::new_deg(75.0, 2.0);
    /// assert!((cam.aov - 75f64.to_radians()).abs() < 1e-15);
    /// assert_eq!(cam.max_view_angle, std::f64::consts::FRAC_PI_2);
    /// assert_eq!(cam.max_elevation, 60f64.to_radians());
    /// ```
    pub fn new_deg(aov_deg: f64, r_max: f64) -> Self {
        let aov = aov_deg.to_radians();
        Camera {
            aov,
            r_min: 0.0,
            r_max,
            max_view_angle: std::f64::consts::FRAC_PI_2,
            vertical_aov: Self::vertical_aov_for(aov),
            tilt_min: -std::f64::consts::FRAC_PI_2,
            tilt_max: 30f64.to_radians(),
            max_elevation: 60f64.to_radians(),
        }
    }

    /// The vertical angle of view of a 4:3 pinhole whose horizontal angle is `aov` (radians):
    /// `2·atan(¾·tan(aov/2))`, the default when a file gives none. Horizontal angles of 180° or
    /// more (no pinhole has them) give 135°.
    ///
    /// ```
    /// let v = argus_core::Camera::vertical_aov_for(90f64.to_radians()).to_degrees();
    /// assert!((v - 73.74).abs() < 0.01);
    /// ```
    pub fn vertical_aov_for(aov: f64) -> f64 {
        if aov >= std::f64::consts::PI {
            135f64.to_radians()
        } else {
            2.0 * (0.75 * (aov * 0.5).tan()).atan()
        }
    }
}
