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
    /// How far the drone carrying it may be off its planned pose ([`PoseTolerance`]); zero
    /// unless the scenario gives `position_tolerance_m` and the like.
    pub tolerance: PoseTolerance,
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
            tolerance: PoseTolerance::default(),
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

/// How far a drone may be from the pose it was sent to (paper §8.4, *positioning tolerance*):
/// a configuration covers a target *with tolerance* when every pose within these bounds covers
/// it by the exact predicate ([`crate::Coverage`] built with the tolerance decides that).
///
/// All zero (the default) is the paper's model: the pose exactly as planned.
///
/// ```
/// use argus_core::model::PoseTolerance;
/// let gnss = PoseTolerance::planar(1.5, 3f64.to_radians());
/// assert!(!gnss.is_zero() && PoseTolerance::default().is_zero());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PoseTolerance {
    /// δ: the horizontal radius within which the camera may be, metres.
    pub horizontal: f64,
    /// 3D: the camera may be this much higher or lower, metres (δ_v).
    pub vertical: f64,
    /// γ: the heading may be off by this much either way, radians.
    pub heading: f64,
    /// 3D: the gimbal's tilt may be off by this much either way, radians.
    pub tilt: f64,
}

impl PoseTolerance {
    /// A 2D tolerance: `horizontal` metres, `heading` radians, nothing vertical.
    pub fn planar(horizontal: f64, heading: f64) -> Self {
        PoseTolerance {
            horizontal,
            heading,
            ..Self::default()
        }
    }

    /// Whether every bound is zero: poses exactly as planned.
    pub fn is_zero(&self) -> bool {
        self.horizontal == 0.0 && self.vertical == 0.0 && self.heading == 0.0 && self.tilt == 0.0
    }
}

/// `1.5 m, 3°` (and `, vertical 0.5 m, tilt 2°` when those are set): degrees to a millionth.
///
/// ```
/// use argus_core::model::PoseTolerance;
/// let t = PoseTolerance::planar(1.5, 3f64.to_radians());
/// assert_eq!(t.to_string(), "1.5 m, 3°");
/// ```
impl std::fmt::Display for PoseTolerance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let deg = |rad: f64| (rad.to_degrees() * 1e6).round() / 1e6;
        write!(f, "{} m, {}°", self.horizontal, deg(self.heading))?;
        if self.vertical != 0.0 || self.tilt != 0.0 {
            write!(
                f,
                ", vertical {} m, tilt {}°",
                self.vertical,
                deg(self.tilt)
            )?;
        }
        Ok(())
    }
}

/// Why a pose tolerance given as text (`M[,DEG]`) is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ParseToleranceError(String);

impl std::str::FromStr for PoseTolerance {
    type Err = ParseToleranceError;

    /// `M[,DEG[,VM[,TILT]]]`: the horizontal position tolerance in metres, the heading
    /// tolerance in degrees, and for 3D the vertical tolerance in metres and the tilt tolerance
    /// in degrees, as `argus plan --tolerance` takes them. Lengths are non-negative, angles in
    /// [0, 90); the ones left out are 0.
    ///
    /// ```
    /// use argus_core::model::PoseTolerance;
    /// let t: PoseTolerance = "1.5,3".parse().unwrap();
    /// assert_eq!((t.horizontal, t.heading), (1.5, 3f64.to_radians()));
    /// assert_eq!("0.1".parse::<PoseTolerance>().unwrap().heading, 0.0);
    /// let t: PoseTolerance = "1.5,3,0.5,2".parse().unwrap();
    /// assert_eq!((t.vertical, t.tilt), (0.5, 2f64.to_radians()));
    /// assert!("-1".parse::<PoseTolerance>().is_err());
    /// assert!("1,x".parse::<PoseTolerance>().is_err());
    /// assert!("NaN".parse::<PoseTolerance>().is_err());
    /// assert!("1,95".parse::<PoseTolerance>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = s.split(',').collect();
        if parts.len() > 4 {
            return Err(ParseToleranceError(format!(
                "\"{s}\": expected M[,DEG[,VM[,TILT]]] (metres, degrees, metres, degrees)"
            )));
        }
        let what = [
            "the position tolerance (metres)",
            "the heading tolerance (degrees)",
            "the vertical tolerance (metres)",
            "the tilt tolerance (degrees)",
        ];
        let mut v = [0.0; 4];
        for (i, text) in parts.iter().enumerate() {
            let x: f64 = text.trim().parse().map_err(|_| {
                ParseToleranceError(format!("{} \"{text}\" is not a number", what[i]))
            })?;
            if !x.is_finite() || x < 0.0 {
                return Err(ParseToleranceError(format!(
                    "{} is {x}, must be a finite number, not negative",
                    what[i]
                )));
            }
            if i % 2 == 1 && x >= 90.0 {
                return Err(ParseToleranceError(format!(
                    "{} is {x}°, must be below 90°",
                    what[i]
                )));
            }
            v[i] = x;
        }
        Ok(PoseTolerance {
            horizontal: v[0],
            heading: v[1].to_radians(),
            vertical: v[2],
            tilt: v[3].to_radians(),
        })
    }
}
