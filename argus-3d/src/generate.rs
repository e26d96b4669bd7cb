//! Random 3D plazas: buildings, low walls and kiosks with heights, and standing people facing
//! random ways; `datasets/plaza-3d.json` is [`plaza`] with the defaults.

use argus_core::file::{
    AltitudesSpec, CameraSpec, FleetSpec, ObstacleSpec, RandomWalkSpec, ScenarioFile, TargetSpec,
    TrackSpec, SCENARIO_FORMAT,
};
use argus_core::geometry::{point_segment_distance, segments_intersect, winding_number, Segment};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// Parameters of a random plaza; the defaults are those of `datasets/plaza-3d.json`.
#[derive(Debug, Clone, PartialEq)]
pub struct PlazaOptions {
    /// Seed of the random number generator (ChaCha8).
    pub seed: u64,
    /// Side of the square plaza, metres.
    pub size: f64,
    /// Number of buildings: rectangular solids 8–20 m wide and 10–30 m tall.
    pub buildings: usize,
    /// Number of low walls: open segments 3–10 m long, 2–3 m tall.
    pub walls: usize,
    /// Number of kiosks: closed squares 2–3 m wide, 2–3 m tall.
    pub kiosks: usize,
    /// Number of people: 0.5 m wide, 1.8 m tall, facing a random way.
    pub people: usize,
    /// People stand in this many groups, each within `group_radius` of its centre (0: spread
    /// uniformly over the plaza).
    pub groups: usize,
    /// Radius of a group, metres.
    pub group_radius: f64,
    /// Camera horizontal and vertical angles of view, degrees, and range, metres.
    pub camera: (f64, f64, f64),
    /// When set, every person walks: a random walk at this speed (m/s), turning up to 15°
    /// a second, facing where they walk, inside the plaza, for 600 s. The people of a group
    /// share one walk's seed (from `seed` and the group), so that a group strolls together.
    /// The file then has altitudes 4–12 m every 4 m (above the walkers' heads) and a fleet of
    /// 10 drones at 4 m/s waiting 5 m south of the plaza's middle, as `plaza-walk` has.
    pub walk_mps: Option<f64>,
}

impl Default for PlazaOptions {
    fn default() -> Self {
        PlazaOptions {
            seed: 1,
            size: 100.0,
            buildings: 6,
            walls: 6,
            kiosks: 6,
            people: 40,
            groups: 8,
            group_radius: 4.0,
            camera: (90.0, 60.0, 25.0),
            walk_mps: None,
        }
    }
}

/// A random plaza scenario file, coordinates rounded to the millimetre; the same options
/// always give the same file. An error when an option is out of range or the plaza is too
/// crowded to place everything apart.
///
/// ```
/// use argus_3d::generate::{plaza, PlazaOptions};
/// let f = plaza(&PlazaOptions { people: 10, ..Default::default() }).unwrap();
/// assert_eq!(f.targets.len(), 10);
/// assert!(f.targets.iter().all(|t| t.height == Some(1.8)));
/// // Walking, with the fleet and altitudes that watch them.
/// let w = plaza(&PlazaOptions { walk_mps: Some(0.8), ..Default::default() }).unwrap();
/// assert_eq!(w.tracks.len(), w.targets.len());
/// assert_eq!(w.fleet.as_ref().map(|f| (f.drones, f.speed_mps)), Some((10, 4.0)));
/// assert_eq!(w.altitudes.as_ref().map(|a| (a.min, a.max)), Some((4.0, 12.0)));
/// ```
pub fn plaza(o: &PlazaOptions) -> Result<ScenarioFile, PlazaError> {
    let (aov, vertical, r_max) = o.camera;
    let checks = [
        ("size", o.size, o.size.is_finite() && o.size > 0.0),
        (
            "group radius",
            o.group_radius,
            o.group_radius.is_finite() && o.group_radius >= 0.0,
        ),
        ("aov", aov, aov > 0.0 && aov < 180.0),
        ("vertical aov", vertical, vertical > 0.0 && vertical < 180.0),
        ("r_max", r_max, r_max.is_finite() && r_max > 0.0),
    ];
    if let Some((name, v, _)) = checks.iter().find(|c| !c.2) {
        return Err(PlazaError::OutOfRange {
            option: name,
            value: *v,
        });
    }
    if let Some(v) = o.walk_mps.filter(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(PlazaError::WalkingSpeed(v));
    }
    plaza_checked(o).ok_or(PlazaError::Crowded { size: o.size })
}

/// Why [`plaza`] made no scenario.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlazaError {
    /// An option is out of its range.
    #[error("{option} is {value}, out of range")]
    OutOfRange {
        /// The option (`size`, `group radius`, `aov`, `vertical aov`, `r_max`).
        option: &'static str,
        /// Its value.
        value: f64,
    },
    /// The walking speed is not a positive number of metres a second.
    #[error("walking speed is {0}, expected a positive speed")]
    WalkingSpeed(f64),
    /// Buildings, kiosks, walls and people do not fit apart.
    #[error("cannot place everything apart in a {size} m plaza; make it larger or emptier")]
    Crowded {
        /// The plaza's side, m.
        size: f64,
    },
}

fn plaza_checked(o: &PlazaOptions) -> Option<ScenarioFile> {
    let mut rng = ChaCha8Rng::seed_from_u64(o.seed);
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    let pt = |p: DVec2| p.to_array().map(round);
    let mut solids: Vec<Vec<DVec2>> = Vec::new();
    let mut segments: Vec<Segment> = Vec::new();
    let mut obstacles = Vec::new();
    let rect = |rng: &mut ChaCha8Rng,
                id: String,
                side: (f64, f64),
                height: (f64, f64),
                solids: &mut Vec<Vec<DVec2>>,
                segments: &mut Vec<Segment>|
     -> Option<ObstacleSpec> {
        for _ in 0..1000 {
            let (w, d) = (
                rng.random_range(side.0..side.1),
                rng.random_range(side.0..side.1),
            );
            if o.size <= 2.0 * w.max(d) {
                return None;
            }
            let c = DVec2::new(
                rng.random_range(w..o.size - w),
                rng.random_range(d..o.size - d),
            );
            let u = DVec2::from_angle(rng.random::<f64>() * TAU);
            let (hu, hv) = (u * (w * 0.5), u.perp() * (d * 0.5));
            let corners: Vec<DVec2> = [c - hu - hv, c + hu - hv, c + hu + hv, c - hu + hv]
                .map(|p| DVec2::from(pt(p)))
                .to_vec();
            let edges: Vec<Segment> = (0..4)
                .map(|i| Segment::new(corners[i], corners[(i + 1) % 4]))
                .collect();
            let clear = edges.iter().all(|e| apart(e, segments, solids, 3.0))
                && solids.iter().all(|s| winding_number(&corners, s[0]) == 0);
            if clear {
                segments.extend(edges);
                solids.push(corners.clone());
                let h = round(rng.random_range(height.0..height.1));
                return Some(ObstacleSpec {
                    id,
                    points: corners.iter().map(|p| p.to_array()).collect(),
                    closed: true,
                    height: Some(h),
                });
            }
        }
        None
    };
    for k in 0..o.buildings {
        let b = rect(
            &mut rng,
            format!("building{}", k + 1),
            (8.0, 20.0),
            (10.0, 30.0),
            &mut solids,
            &mut segments,
        )?;
        obstacles.push(b);
    }
    for k in 0..o.kiosks {
        let b = rect(
            &mut rng,
            format!("kiosk{}", k + 1),
            (2.0, 3.0),
            (2.0, 3.0),
            &mut solids,
            &mut segments,
        )?;
        obstacles.push(b);
    }
    for k in 0..o.walls {
        let s = place(&mut rng, o.size, (3.0, 10.0), &segments, &solids, 2.0)?;
        segments.push(s);
        obstacles.push(ObstacleSpec {
            id: format!("wall{}", k + 1),
            points: vec![s.a.to_array(), s.b.to_array()],
            closed: false,
            height: Some(round(rng.random_range(2.0..3.0))),
        });
    }
    let centres: Vec<DVec2> = (0..o.groups)
        .map(|_| {
            let s = place(
                &mut rng,
                o.size,
                (0.0, 0.0),
                &segments,
                &solids,
                o.group_radius,
            );
            s.map(|s| s.a)
        })
        .collect::<Option<_>>()?;
    let mut targets = Vec::with_capacity(o.people);
    for k in 0..o.people {
        let area = centres
            .get(k % o.groups.max(1))
            .map(|&c| (c, o.group_radius));
        let s = place_near(&mut rng, o.size, area, &segments, &solids)?;
        segments.push(s);
        targets.push(TargetSpec {
            id: format!("p{}", k + 1),
            a: s.a.to_array(),
            b: s.b.to_array(),
            facing: Some(pt((s.b - s.a).perp() * sign(&mut rng))),
            feature_width: None,
            height: Some(1.8),
            base: None,
        });
    }
    let (aov, vertical, r_max) = o.camera;
    let tracks = match o.walk_mps {
        Some(speed) => targets
            .iter()
            .enumerate()
            .map(|(i, t)| TrackSpec {
                target: t.id.clone(),
                waypoints: None,
                random_walk: Some(RandomWalkSpec {
                    speed_mps: speed,
                    seed: o
                        .seed
                        .wrapping_mul(1000)
                        .wrapping_add((if o.groups > 0 { i % o.groups } else { i }) as u64),
                    turn_deg: 15.0,
                    step_s: 1.0,
                    duration_s: 600.0,
                    within: Some([[0.0, 0.0], [o.size, o.size]]),
                    face_motion: true,
                }),
            })
            .collect(),
        None => Vec::new(),
    };
    Some(ScenarioFile {
        format: SCENARIO_FORMAT.to_string(),
        name: None,
        origin: None,
        camera: CameraSpec {
            vertical_aov_deg: Some(vertical),
            ..CameraSpec::new(aov, r_max)
        },
        targets,
        obstacles,
        // People who walk are watched from above their heads by a fleet waiting south of
        // the plaza; a plaza standing still is planned over the whole band.
        fleet: o.walk_mps.map(|_| FleetSpec {
            depot: [round(o.size * 0.5), -5.0, 0.0],
            altitude_m: Some(4.0),
            speed_mps: 4.0,
            ..FleetSpec::with_drones(10)
        }),
        altitudes: Some(if o.walk_mps.is_some() {
            AltitudesSpec {
                min: 4.0,
                max: 12.0,
                step: 4.0,
                preferred_altitude: None,
            }
        } else {
            AltitudesSpec {
                min: 2.0,
                max: 20.0,
                step: 2.0,
                preferred_altitude: None,
            }
        }),
        tracks,
    })
}

/// +1 or −1, evenly.
fn sign(rng: &mut ChaCha8Rng) -> f64 {
    if rng.random_bool(0.5) {
        1.0
    } else {
        -1.0
    }
}

/// A random segment of a length in `len` inside the plaza, at least `gap` from every placed
/// segment and outside every solid.
fn place(
    rng: &mut ChaCha8Rng,
    size: f64,
    len: (f64, f64),
    segments: &[Segment],
    solids: &[Vec<DVec2>],
    gap: f64,
) -> Option<Segment> {
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    for _ in 0..10_000 {
        let l = if len.1 > len.0 {
            rng.random_range(len.0..len.1)
        } else {
            len.0
        };
        if size <= 2.0 * l {
            return None;
        }
        let m = DVec2::new(rng.random_range(l..size - l), rng.random_range(l..size - l));
        let d = DVec2::from_angle(rng.random::<f64>() * TAU) * (l * 0.5);
        let s = Segment::new(
            DVec2::from((m - d).to_array().map(round)),
            DVec2::from((m + d).to_array().map(round)),
        );
        if apart(&s, segments, solids, gap) {
            return Some(s);
        }
    }
    None
}

/// A person's footprint (0.5 m) within `area` (centre, radius) or anywhere, 0.5 m from
/// everything placed (0.3 m within a group).
fn place_near(
    rng: &mut ChaCha8Rng,
    size: f64,
    area: Option<(DVec2, f64)>,
    segments: &[Segment],
    solids: &[Vec<DVec2>],
) -> Option<Segment> {
    let Some((c, r)) = area else {
        return place(rng, size, (0.5, 0.5), segments, solids, 0.5);
    };
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    for _ in 0..10_000 {
        let m = c + DVec2::from_angle(rng.random::<f64>() * TAU) * (r * rng.random::<f64>().sqrt());
        let d = DVec2::from_angle(rng.random::<f64>() * TAU) * 0.25;
        let s = Segment::new(
            DVec2::from((m - d).to_array().map(round)),
            DVec2::from((m + d).to_array().map(round)),
        );
        let inside = |p: DVec2| p.x > 0.0 && p.y > 0.0 && p.x < size && p.y < size;
        if inside(s.a) && inside(s.b) && apart(&s, segments, solids, 0.3) {
            return Some(s);
        }
    }
    None
}

/// Whether `s` keeps `gap` from every segment and lies outside every solid.
fn apart(s: &Segment, segments: &[Segment], solids: &[Vec<DVec2>], gap: f64) -> bool {
    let distance = |t: &Segment| {
        if segments_intersect(s, t) {
            0.0
        } else {
            point_segment_distance(s.a, t)
                .min(point_segment_distance(s.b, t))
                .min(point_segment_distance(t.a, s))
                .min(point_segment_distance(t.b, s))
        }
    };
    segments.iter().all(|t| distance(t) >= gap)
        && solids
            .iter()
            .all(|poly| winding_number(poly, s.a) == 0 && winding_number(poly, s.midpoint()) == 0)
}
