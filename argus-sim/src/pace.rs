//! How a setpoint moves on towards its goal: at up to cruise speed, braking to a stop there
//! (`approach`), and no faster than its drone keeps up ([`paced`]).

use crate::controller::Setpoint;
use glam::DVec3;

/// Deceleration of the setpoint as it comes to a path corner, a configuration or the ground,
/// m/s²: it stops there instead of overshooting at cruise speed.
pub const BRAKE_MPS2: f64 = 2.0;

/// Descent speed when landing, m/s.
pub const LANDING_MPS: f64 = 0.5;

/// How far a drone may lag its setpoint before the setpoint slows for it, m ([`paced`]).
pub const LEAD_M: f64 = 1.5;

/// The lag [`paced`] counts is what the drone would not have closed in this long at the
/// speed it closes on its setpoint now, s: a drone speeding up behind it is catching up.
pub const CATCH_UP_S: f64 = 0.5;

/// The speed a setpoint moves on at, up to `speed`, when its drone, at `at` with `velocity`,
/// lags it: full speed while the drone would close to within [`LEAD_M`] of it in
/// [`CATCH_UP_S`], slowing linearly to a stop at twice that. A drone re-tasked the other way,
/// or held back by a headwind, then does not fall far behind a setpoint that goes on at
/// cruise speed: with its own speed limit barely above cruise, it would take many seconds to
/// catch up.
///
/// ```
/// use argus_sim::controller::Setpoint;
/// use argus_sim::pace::{paced, LEAD_M};
/// use glam::DVec3;
/// let sp = Setpoint { position: DVec3::new(2.25, 0.0, 4.0), velocity: DVec3::X * 4.0, yaw: 0.0 };
/// let at = DVec3::new(0.0, 0.0, 4.0);
/// // 1.5 LEAD_M behind and still: half speed; catching up at 4 m/s: full speed.
/// assert_eq!(paced(4.0, &sp, at, DVec3::ZERO), 2.0);
/// assert_eq!(paced(4.0, &sp, at, DVec3::X * 4.0), 4.0);
/// // Twice LEAD_M behind, flying the other way: stopped.
/// assert_eq!(paced(4.0, &sp, at - DVec3::X * 0.75, DVec3::X * -3.0), 0.0);
/// ```
pub fn paced(speed: f64, sp: &Setpoint, at: DVec3, velocity: DVec3) -> f64 {
    let to = sp.position - at;
    let closing = velocity.dot(to.normalize_or_zero()).max(0.0);
    let lag = to.length() - closing * CATCH_UP_S;
    speed * (2.0 - lag / LEAD_M).clamp(0.0, 1.0)
}

/// Move the setpoint one step of `dt` towards `goal` at up to `speed`, braking at
/// [`BRAKE_MPS2`] to stop there; whether it is there.
pub(crate) fn approach(sp: &mut Setpoint, goal: DVec3, speed: f64, dt: f64) -> bool {
    let to = goal - sp.position;
    let speed = speed.min((2.0 * BRAKE_MPS2 * to.length()).sqrt());
    if to.length() > speed * dt {
        sp.velocity = to.normalize() * speed;
        sp.position += sp.velocity * dt;
        false
    } else {
        sp.position = goal;
        sp.velocity = DVec3::ZERO;
        true
    }
}
