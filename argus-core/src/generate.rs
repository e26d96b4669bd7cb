//! Random scenarios as in the paper's simulation study (§7.2, Table 3): targets of a fixed
//! width at uniformly random positions and orientations (hence random facings) that do not
//! touch, optionally with random straight walls.

use crate::file::{CameraSpec, ObstacleSpec, ScenarioFile, TargetSpec, SCENARIO_FORMAT};
use crate::geometry::{point_segment_distance, segments_intersect, Segment};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// Parameters of a random scenario; the defaults are the paper's nominal values.
#[derive(Debug, Clone, PartialEq)]
pub struct GenerateOptions {
    /// Number of targets.
    pub targets: usize,
    /// Seed of the random number generator (ChaCha8).
    pub seed: u64,
    /// Area width (x), metres.
    pub width: f64,
    /// Area height (y), metres.
    pub height: f64,
    /// Width of every target, metres.
    pub target_width: f64,
    /// Camera angle of view θ, degrees.
    pub aov_deg: f64,
    /// Camera range `r_max`, metres.
    pub r_max: f64,
    /// Number of random walls.
    pub obstacles: usize,
    /// Smallest gap between any two targets or walls, metres.
    pub clearance: f64,
}

impl Default for GenerateOptions {
    fn default() -> Self {
        GenerateOptions {
            targets: 30,
            seed: 0,
            width: 100.0,
            height: 100.0,
            target_width: 1.0,
            aov_deg: 100.0,
            r_max: 30.0,
            obstacles: 0,
            clearance: 0.05,
        }
    }
}

/// Why no scenario could be generated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GenerateError {
    /// A parameter is out of range.
    #[error("{0}")]
    Invalid(String),
    /// The area is too crowded to place everything apart.
    #[error("could only place {placed} of {wanted} {what} apart in a {width} × {height} m area")]
    Crowded {
        /// What was being placed.
        what: &'static str,
        /// How many were placed.
        placed: usize,
        /// How many were asked for.
        wanted: usize,
        /// Area width.
        width: f64,
        /// Area height.
        height: f64,
    },
}

/// A random scenario file. Coordinates are rounded to the millimetre; the same options always
/// give the same file.
///
/// ```
/// use argus_core::generate::{generate, GenerateOptions};
/// let f = generate(&GenerateOptions { targets: 20, seed: 3, ..Default::default() }).unwrap();
/// assert_eq!(f.targets.len(), 20);
/// assert_eq!(f, generate(&GenerateOptions { targets: 20, seed: 3, ..Default::default() }).unwrap());
/// ```
pub fn generate(o: &GenerateOptions) -> Result<ScenarioFile, GenerateError> {
    let positive = [
        ("width", o.width),
        ("height", o.height),
        ("target width", o.target_width),
        ("r_max", o.r_max),
        ("aov", o.aov_deg),
    ];
    for (name, v) in positive {
        if !(v.is_finite() && v > 0.0) {
            return Err(GenerateError::Invalid(format!(
                "{name} is {v}, must be positive"
            )));
        }
    }
    if o.aov_deg > 360.0 {
        return Err(GenerateError::Invalid(format!(
            "aov is {}, at most 360",
            o.aov_deg
        )));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(o.seed);
    let mut placed: Vec<Segment> = Vec::new();
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    let place = |rng: &mut ChaCha8Rng, len_lo: f64, len_hi: f64, placed: &mut Vec<Segment>| {
        for _ in 0..10_000 {
            let m = DVec2::new(
                rng.random::<f64>() * o.width,
                rng.random::<f64>() * o.height,
            );
            let len = if len_hi > len_lo {
                rng.random_range(len_lo..len_hi)
            } else {
                len_lo
            };
            let dir = DVec2::from_angle(rng.random::<f64>() * TAU);
            let a = (m - dir * (len * 0.5)).to_array().map(round);
            let b = (m + dir * (len * 0.5)).to_array().map(round);
            let s = Segment::new(DVec2::from(a), DVec2::from(b));
            if s.a != s.b
                && placed
                    .iter()
                    .all(|q| segment_distance(&s, q) >= o.clearance)
            {
                placed.push(s);
                return Some((a, b));
            }
        }
        None
    };
    let mut obstacles = Vec::with_capacity(o.obstacles);
    for k in 0..o.obstacles {
        let wall_hi = (o.width.min(o.height) * 0.1).max(2.5);
        let Some((a, b)) = place(&mut rng, 2.0, wall_hi, &mut placed) else {
            return Err(GenerateError::Crowded {
                what: "walls",
                placed: k,
                wanted: o.obstacles,
                width: o.width,
                height: o.height,
            });
        };
        obstacles.push(ObstacleSpec {
            id: format!("w{}", k + 1),
            points: vec![a, b],
            closed: false,
            height: None,
        });
    }
    let mut targets = Vec::with_capacity(o.targets);
    for k in 0..o.targets {
        let Some((a, b)) = place(&mut rng, o.target_width, o.target_width, &mut placed) else {
            return Err(GenerateError::Crowded {
                what: "targets",
                placed: k,
                wanted: o.targets,
                width: o.width,
                height: o.height,
            });
        };
        targets.push(TargetSpec {
            id: format!("t{}", k + 1),
            a,
            b,
            facing: None,
            feature_width: None,
            height: None,
            base: None,
        });
    }
    Ok(ScenarioFile {
        format: SCENARIO_FORMAT.to_string(),
        name: Some(format!("random-n{}-s{}", o.targets, o.seed)),
        camera: CameraSpec::new(o.aov_deg, o.r_max),
        targets,
        obstacles,
        fleet: None,
        altitudes: None,
        tracks: Vec::new(),
        origin: None,
    })
}

/// Distance between two closed segments (0 when they meet).
fn segment_distance(s: &Segment, t: &Segment) -> f64 {
    if segments_intersect(s, t) {
        return 0.0;
    }
    [
        point_segment_distance(s.a, t),
        point_segment_distance(s.b, t),
        point_segment_distance(t.a, s),
        point_segment_distance(t.b, s),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}
