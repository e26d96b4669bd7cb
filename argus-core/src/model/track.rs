//! Moving targets (paper §8.4, continuous updates): where a target is at each time.
//!
//! A [`Track`] is a list of [`Key`] poses at increasing times, the first the target's pose in
//! the scenario file at `t = 0`; between keys the midpoint moves in a straight line at constant
//! speed and the heading turns the short way round; after the last key the target stands
//! still. A [`RandomWalk`] is a seeded way of making such keys. The target moves rigidly: its
//! segment, feature and pose turn and shift together.

use super::{Obstacle, Scenario, Target};
use crate::geometry::{normalize_signed, point_segment_distance, segments_intersect, Segment};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// One pose of a moving target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Key {
    /// Time, s.
    pub t: f64,
    /// Where the target's midpoint is, m.
    pub at: DVec2,
    /// Direction of the target's pose, radians counter-clockwise from +x.
    pub heading: f64,
}

/// How one target moves.
///
/// ```
/// use argus_core::model::{Key, Track};
/// use glam::DVec2;
/// let track = Track {
///     target: 0,
///     keys: vec![
///         Key { t: 0.0, at: DVec2::ZERO, heading: 0.0 },
///         Key { t: 10.0, at: DVec2::new(10.0, 0.0), heading: std::f64::consts::FRAC_PI_2 },
///     ],
/// };
/// let (at, heading) = track.pose_at(5.0);
/// assert_eq!(at, DVec2::new(5.0, 0.0));
/// assert!((heading - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
/// assert_eq!(track.pose_at(99.0).0, DVec2::new(10.0, 0.0)); // stands still after the last key
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// Index of the target in the scenario.
    pub target: usize,
    /// Poses at strictly increasing times, the first at `t = 0`.
    pub keys: Vec<Key>,
}

impl Track {
    /// The midpoint and heading at time `t` (clamped to the keys' times).
    pub fn pose_at(&self, t: f64) -> (DVec2, f64) {
        let k = &self.keys;
        let i = k.partition_point(|key| key.t <= t);
        if i == 0 {
            return (k[0].at, k[0].heading);
        }
        if i == k.len() {
            let last = k[k.len() - 1];
            return (last.at, last.heading);
        }
        let (p, q) = (k[i - 1], k[i]);
        let s = (t - p.t) / (q.t - p.t);
        let turn = normalize_signed(q.heading - p.heading);
        (p.at.lerp(q.at, s), p.heading + turn * s)
    }

    /// The rigid motion that carries `start` (the target at `t = 0`) to where the track has
    /// it at `t`: `p ↦ rotate(turn, p) + shift`, as `(shift, turn)` (radians).
    ///
    /// ```
    /// use argus_core::model::{Key, Track};
    /// use argus_core::Target;
    /// use glam::DVec2;
    /// let start = Target::facing_left("t", DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0));
    /// let track = Track { target: 0, keys: vec![
    ///     Key { t: 0.0, at: DVec2::ZERO, heading: start.pose.to_angle() },
    ///     Key { t: 1.0, at: DVec2::new(3.0, 0.0), heading: 0.0 }, // turned right by 90°
    /// ] };
    /// let (shift, turn) = track.displacement(&start, 1.0);
    /// let moved = start.moved(DVec2::new(3.0, 0.0), 0.0);
    /// assert!((DVec2::from_angle(turn).rotate(start.a) + shift - moved.a).length() < 1e-12);
    /// ```
    pub fn displacement(&self, start: &Target, t: f64) -> (DVec2, f64) {
        let (at, heading) = self.pose_at(t);
        let turn = heading - start.pose.to_angle();
        (at - DVec2::from_angle(turn).rotate(start.midpoint()), turn)
    }

    /// Time of the last key, s: the target stands still from then on.
    pub fn end(&self) -> f64 {
        self.keys.last().map_or(0.0, |k| k.t)
    }
}

impl Target {
    /// The same target moved rigidly so that its midpoint is at `at` and its pose points
    /// along `heading` (radians).
    ///
    /// ```
    /// use argus_core::Target;
    /// use glam::DVec2;
    /// let t = Target::facing_left("t", DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0)); // faces +y
    /// let m = t.moved(DVec2::new(5.0, 5.0), 0.0); // now faces +x
    /// assert!((m.pose - DVec2::X).length() < 1e-12);
    /// assert!((m.a - DVec2::new(5.0, 6.0)).length() < 1e-12);
    /// ```
    pub fn moved(&self, at: DVec2, heading: f64) -> Target {
        let m = self.midpoint();
        let turn = DVec2::from_angle(heading - self.pose.to_angle());
        let place = |p: DVec2| at + turn.rotate(p - m);
        Target {
            a: place(self.a),
            b: place(self.b),
            pose: DVec2::from_angle(heading),
            ..self.clone()
        }
    }
}

impl Scenario {
    /// Whether some target moves.
    pub fn moving(&self) -> bool {
        !self.tracks.is_empty()
    }

    /// The scenario at time `t`: every tracked target where its track puts it (the tracks are
    /// kept, so `s.at(a).at(b)` is `s.at(b)` up to rounding).
    ///
    /// ```
    /// use argus_core::model::{Key, Track};
    /// # let mut s = argus_core::file::read_scenario("../datasets/testbed-1.json".as_ref()).unwrap();
    /// let start = s.targets[0].midpoint();
    /// s.tracks = vec![Track { target: 0, keys: vec![
    ///     Key { t: 0.0, at: start, heading: s.targets[0].pose.to_angle() },
    ///     Key { t: 2.0, at: start + glam::DVec2::X, heading: s.targets[0].pose.to_angle() },
    /// ] }];
    /// assert!((s.at(1.0).targets[0].midpoint() - start - glam::DVec2::X * 0.5).length() < 1e-12);
    /// ```
    pub fn at(&self, t: f64) -> Scenario {
        let mut s = self.clone();
        self.place_targets(t, &mut s.targets);
        s
    }

    /// Write the tracked targets' poses at `t` into `targets` (this scenario's targets, or a
    /// copy of them), leaving the others as they are: [`Scenario::at`] without copying the
    /// rest of the scenario, for a simulation that moves its targets every step.
    pub fn place_targets(&self, t: f64, targets: &mut [Target]) {
        for track in &self.tracks {
            let (at, heading) = track.pose_at(t);
            targets[track.target] = self.targets[track.target].moved(at, heading);
        }
    }

    /// When the last tracked target stops, s (0 without tracks).
    pub fn tracks_end(&self) -> f64 {
        self.tracks.iter().map(Track::end).fold(0.0, f64::max)
    }
}

/// Clearance a random walk keeps between a target's segment and every obstacle, m.
pub const WALK_CLEARANCE_M: f64 = 0.5;

/// Headings a random walk tries at each step before it stands still for the step.
pub const WALK_TRIES: usize = 16;

/// A seeded random walk: every `step_s` the target turns by a uniform angle in
/// `[-turn, turn]` and walks `speed · step_s` on, staying inside `within` and
/// [`WALK_CLEARANCE_M`] away from obstacles (when a step would not, it tries up to
/// [`WALK_TRIES`] headings, the later ones uniform, and else stands still for that step).
/// Other targets are not avoided: walkers pass through each other.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomWalk {
    /// Walking speed, m/s.
    pub speed_mps: f64,
    /// Largest turn per step, radians.
    pub turn: f64,
    /// Time between turns, s.
    pub step_s: f64,
    /// How long it walks, s; it stands still after.
    pub duration_s: f64,
    /// Seed of the random number generator (ChaCha8).
    pub seed: u64,
    /// The box `(min, max)` the midpoint stays in.
    pub within: (DVec2, DVec2),
    /// Whether the target turns to face where it walks (a person), or keeps its pose.
    pub face_motion: bool,
}

impl RandomWalk {
    /// The keys of `target` walking among `obstacles`, from its pose at `t = 0`.
    ///
    /// ```
    /// use argus_core::model::RandomWalk;
    /// use argus_core::Target;
    /// use glam::DVec2;
    /// let walk = RandomWalk {
    ///     speed_mps: 1.0, turn: 0.5, step_s: 1.0, duration_s: 60.0, seed: 7,
    ///     within: (DVec2::splat(-10.0), DVec2::splat(10.0)), face_motion: true,
    /// };
    /// let t = Target::facing_left("p", DVec2::new(-0.2, 0.0), DVec2::new(0.2, 0.0));
    /// let keys = walk.keys(&t, &[]);
    /// assert_eq!(keys.len(), 61);
    /// assert!(keys.iter().all(|k| k.at.abs().max_element() <= 10.0));
    /// assert_eq!(keys, walk.keys(&t, &[])); // seeded
    /// ```
    pub fn keys(&self, target: &Target, obstacles: &[Obstacle]) -> Vec<Key> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut at = target.midpoint();
        let mut pose = target.pose.to_angle();
        // The walking direction; a target that keeps its pose starts walking along it.
        let mut walk = pose;
        let mut keys = vec![Key {
            t: 0.0,
            at,
            heading: pose,
        }];
        let steps = (self.duration_s / self.step_s).ceil() as usize;
        let stride = self.speed_mps * self.step_s;
        let (lo, hi) = self.within;
        for i in 1..=steps {
            let t = (i as f64 * self.step_s).min(self.duration_s);
            let dt = t - keys[keys.len() - 1].t;
            for attempt in 0..WALK_TRIES {
                let dir = if attempt == 0 {
                    walk + rng.random_range(-self.turn..=self.turn)
                } else {
                    rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
                };
                let next = at + DVec2::from_angle(dir) * (stride * dt / self.step_s);
                let heading = if self.face_motion { dir } else { pose };
                let inside = next.cmpge(lo).all() && next.cmple(hi).all();
                if inside && clear(&target.moved(next, heading), at, next, obstacles) {
                    (at, walk, pose) = (next, dir, heading);
                    break;
                }
            }
            keys.push(Key {
                t,
                at,
                heading: pose,
            });
        }
        keys
    }
}

/// Whether a target at its new pose, walking `from → to`, keeps clear of every obstacle.
fn clear(target: &Target, from: DVec2, to: DVec2, obstacles: &[Obstacle]) -> bool {
    let body = target.segment();
    let step = Segment::new(from, to);
    obstacles.iter().all(|o| {
        let inside = o.closed && crate::geometry::winding_number(&o.points, to) != 0;
        !inside
            && o.edges().all(|e| {
                !segments_intersect(&e, &body)
                    && !segments_intersect(&e, &step)
                    && [
                        point_segment_distance(body.a, &e),
                        point_segment_distance(body.b, &e),
                        point_segment_distance(e.a, &body),
                        point_segment_distance(e.b, &body),
                    ]
                    .iter()
                    .all(|&d| d >= WALK_CLEARANCE_M)
            })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walker() -> Target {
        Target::facing_left("p", DVec2::new(-0.25, 0.0), DVec2::new(0.25, 0.0))
    }

    fn walk(seed: u64) -> RandomWalk {
        RandomWalk {
            speed_mps: 1.2,
            turn: 0.6,
            step_s: 0.5,
            duration_s: 300.0,
            seed,
            within: (DVec2::splat(-8.0), DVec2::splat(8.0)),
            face_motion: true,
        }
    }

    #[test]
    fn a_walk_keeps_clear_of_walls_and_inside_its_box() {
        // A wall across the box and a solid block: the walker never touches either.
        let wall = Obstacle {
            id: "w".into(),
            points: vec![DVec2::new(-8.0, 3.0), DVec2::new(4.0, 3.0)],
            closed: false,
            height: None,
        };
        let block = Obstacle {
            id: "b".into(),
            points: vec![
                DVec2::new(2.0, -6.0),
                DVec2::new(6.0, -6.0),
                DVec2::new(6.0, -2.0),
                DVec2::new(2.0, -2.0),
            ],
            closed: true,
            height: Some(5.0),
        };
        let obstacles = [wall, block];
        for seed in 0..20 {
            let w = walk(seed);
            let keys = w.keys(&walker(), &obstacles);
            let track = Track {
                target: 0,
                keys: keys.clone(),
            };
            let mut moved = 0.0;
            for pair in keys.windows(2) {
                moved += pair[0].at.distance(pair[1].at);
                assert!(pair[0].at.distance(pair[1].at) <= 1.2 * 0.5 + 1e-9);
            }
            assert!(moved > 100.0, "seed {seed}: walked only {moved} m");
            // Sampled between keys too: the segment never meets an obstacle.
            for i in 0..=3000 {
                let (at, heading) = track.pose_at(i as f64 * 0.1);
                assert!(at.cmpge(w.within.0).all() && at.cmple(w.within.1).all());
                let body = walker().moved(at, heading).segment();
                for o in &obstacles {
                    assert!(
                        o.edges().all(|e| !segments_intersect(&e, &body)),
                        "seed {seed}"
                    );
                    assert!(!(o.closed && crate::geometry::winding_number(&o.points, at) != 0));
                }
            }
        }
    }

    #[test]
    fn a_walker_that_keeps_its_pose_never_turns() {
        let w = RandomWalk {
            face_motion: false,
            ..walk(3)
        };
        let keys = w.keys(&walker(), &[]);
        assert!(keys.iter().all(|k| k.heading == walker().pose.to_angle()));
        assert!(keys.iter().any(|k| k.at.length() > 1.0));
    }

    #[test]
    fn headings_turn_the_short_way_round() {
        let track = Track {
            target: 0,
            keys: vec![
                Key {
                    t: 0.0,
                    at: DVec2::ZERO,
                    heading: 170f64.to_radians(),
                },
                Key {
                    t: 1.0,
                    at: DVec2::ZERO,
                    heading: -170f64.to_radians(),
                },
            ],
        };
        let (_, h) = track.pose_at(0.5);
        assert!((normalize_signed(h) - std::f64::consts::PI).abs() < 1e-9);
    }

    #[test]
    fn moving_keeps_the_shape_and_the_feature() {
        let t = Target {
            feature_width: Some(0.2),
            ..Target::facing_left("t", DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.5))
        };
        let m = t.moved(DVec2::new(-3.0, 4.0), 2.0);
        assert!((m.width() - t.width()).abs() < 1e-12);
        assert!((m.midpoint() - DVec2::new(-3.0, 4.0)).length() < 1e-12);
        assert!(m.faces_left());
        assert!((m.feature().length() - 0.2).abs() < 1e-12);
    }
}
