//! Where the targets will be: a constant-velocity, constant-turn-rate estimate of each target's
//! motion from its observed past poses only (never its track), and the scene it predicts.

use argus_core::geometry::normalize_signed;
use argus_core::Scenario;
use glam::DVec2;

/// One target's estimated motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Where its midpoint was last seen, m.
    pub at: DVec2,
    /// Its heading then, radians.
    pub heading: f64,
    /// Velocity, m/s.
    pub velocity: DVec2,
    /// Turn rate of its heading, rad/s.
    pub turn_rate: f64,
}

impl Motion {
    /// Where the midpoint and heading will be `dt` seconds after it was last seen: moving on
    /// at its speed, the velocity and heading turning at the turn rate.
    ///
    /// ```
    /// use argus_sim::predict::Motion;
    /// use glam::DVec2;
    /// let m = Motion { at: DVec2::ZERO, heading: 0.0, velocity: DVec2::X, turn_rate: 0.0 };
    /// assert_eq!(m.after(2.0), (DVec2::new(2.0, 0.0), 0.0));
    /// // A quarter turn in π/2 s at 1 m/s: an arc of radius 1.
    /// let m = Motion { turn_rate: 1.0, ..m };
    /// let (at, heading) = m.after(std::f64::consts::FRAC_PI_2);
    /// assert!((at - DVec2::new(1.0, 1.0)).length() < 1e-12);
    /// assert!((heading - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    /// ```
    pub fn after(&self, dt: f64) -> (DVec2, f64) {
        let w = self.turn_rate;
        let heading = normalize_signed(self.heading + w * dt);
        if w.abs() < 1e-6 {
            return (self.at + self.velocity * dt, heading);
        }
        // The velocity turning at w: ∫ R(w s) v ds = (R(w dt) − I) J⁻¹ v / w.
        let (s, c) = (w * dt).sin_cos();
        let v = self.velocity;
        let moved = DVec2::new(s * v.x - (1.0 - c) * v.y, (1.0 - c) * v.x + s * v.y) / w;
        (self.at + moved, heading)
    }
}

/// How far back the observer looks to estimate a motion, s: over a window this long the
/// estimate averages out a walker's step-to-step turns.
pub const WINDOW_S: f64 = 2.0;

/// Follows the targets from observation to observation: each observation's poses against
/// those of [`WINDOW_S`] before (or the oldest kept) give every target's velocity and turn
/// rate.
#[derive(Debug, Clone, Default)]
pub struct Observer {
    history: std::collections::VecDeque<(f64, Vec<(DVec2, f64)>)>,
    motions: Vec<Motion>,
}

impl Observer {
    /// Take in the targets' poses in `now`, seen at time `t`.
    ///
    /// ```
    /// use argus_sim::predict::Observer;
    /// let mut s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
    ///     "camera": {"aov_deg": 60, "r_max": 10},
    ///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
    ///     "s.json", "s").unwrap();
    /// let mut o = Observer::default();
    /// o.observe(0.0, &s);
    /// s.targets[0] = s.targets[0].moved(glam::DVec2::new(0.5, 0.0), 0.0);
    /// o.observe(1.0, &s);
    /// assert_eq!(o.motions()[0].velocity, glam::DVec2::new(0.5, 0.0));
    /// // Two seconds on, it is 1 m further east.
    /// let ahead = o.predicted(&s, 2.0);
    /// assert!((ahead.targets[0].midpoint() - glam::DVec2::new(1.5, 0.0)).length() < 1e-12);
    /// ```
    pub fn observe(&mut self, t: f64, now: &Scenario) {
        let poses: Vec<(DVec2, f64)> = now
            .targets
            .iter()
            .map(|x| (x.midpoint(), x.pose.to_angle()))
            .collect();
        // Keep the newest observation at least WINDOW_S old, and everything after it.
        while self.history.len() >= 2 && t - self.history[1].0 >= WINDOW_S {
            self.history.pop_front();
        }
        self.motions = match self.history.front() {
            Some((t0, before)) if t > *t0 && before.len() == poses.len() => {
                let dt = t - t0;
                poses
                    .iter()
                    .zip(before)
                    .map(|(&(at, heading), &(was, turned_from))| Motion {
                        at,
                        heading,
                        velocity: (at - was) / dt,
                        turn_rate: normalize_signed(heading - turned_from) / dt,
                    })
                    .collect()
            }
            _ => poses
                .iter()
                .map(|&(at, heading)| Motion {
                    at,
                    heading,
                    ..Default::default()
                })
                .collect(),
        };
        self.history.push_back((t, poses));
    }

    /// When the targets were last observed, s.
    pub fn last_seen(&self) -> Option<f64> {
        self.history.back().map(|h| h.0)
    }

    /// Every target's motion as last estimated.
    pub fn motions(&self) -> &[Motion] {
        &self.motions
    }

    /// The scene `dt` seconds after the last observation, the targets where their motions
    /// take them; `now`'s obstacles and everything else as they are.
    pub fn predicted(&self, now: &Scenario, dt: f64) -> Scenario {
        let mut ahead = now.clone();
        for (target, m) in ahead.targets.iter_mut().zip(&self.motions) {
            let (at, heading) = m.after(dt);
            *target = target.moved(at, heading);
        }
        ahead
    }
}
