//! A disturbance observer: the force on a drone beyond its rotors' thrust and gravity — the
//! drag of the wind and of its own motion, a gust, a push — estimated in flight from how its
//! velocity changes, for the controller to cancel. A first-order low-pass of
//! `m·a − thrust + m·g`: unlike integral action on the position error it does not wind up
//! on the lag behind a moving setpoint or the overshoot past one that stopped, and it acts
//! during transits as well as in the hover.

use crate::vehicle::G;
use glam::DVec3;

/// How long the estimate takes to follow a change of the disturbance (its time constant), s:
/// the wind's gusts change over seconds.
pub const OBSERVER_TAU_S: f64 = 0.5;

/// One drone's disturbance estimate.
///
/// ```
/// use argus_sim::disturbance::DisturbanceObserver;
/// use glam::DVec3;
/// // A 1 kg drone whose thrust holds it up while a 2 N gust pushes it east.
/// let (m, dt) = (1.0, 0.01);
/// let thrust = DVec3::Z * (m * argus_sim::vehicle::G);
/// let (mut d, mut v) = (DisturbanceObserver::default(), DVec3::ZERO);
/// for _ in 0..300 {
///     d.observe(v, m, dt, 0.5);
///     d.pushed(v, thrust);
///     v += DVec3::X * 2.0 / m * dt;
/// }
/// assert!((d.force() - DVec3::X * 2.0).length() < 0.01);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DisturbanceObserver {
    force: DVec3,
    /// The velocity at the start of the step last flown, and the thrust force (world frame)
    /// applied over it.
    last: Option<(DVec3, DVec3)>,
}

impl DisturbanceObserver {
    /// The disturbance force estimated, N.
    pub fn force(&self) -> DVec3 {
        self.force
    }

    /// Take in the velocity now, at the end of the step last [`pushed`](Self::pushed): the
    /// force that changed it beyond thrust and gravity, followed with time constant `tau_s`.
    pub fn observe(&mut self, velocity: DVec3, mass_kg: f64, dt: f64, tau_s: f64) {
        if let Some((before, thrust)) = self.last {
            let seen = (velocity - before) * (mass_kg / dt) - thrust + DVec3::Z * (mass_kg * G);
            self.force += (seen - self.force) * (dt / tau_s).min(1.0);
        }
    }

    /// The step about to be flown: the velocity at its start and the thrust force applied.
    pub fn pushed(&mut self, velocity: DVec3, thrust: DVec3) {
        self.last = Some((velocity, thrust));
    }

    /// Forget everything: on the ground, for the next take-off.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}
