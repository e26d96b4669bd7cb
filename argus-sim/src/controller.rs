//! The geometric tracking controller on SE(3) of Lee, Leok and McClamroch (CDC 2010), with
//! speed and tilt saturation.

use crate::vehicle::{Vehicle, G};
use glam::{DMat3, DVec3};

/// Controller gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Position gain, per kg (N/m ÷ mass).
    pub kx: f64,
    /// Velocity gain, per kg.
    pub kv: f64,
    /// Attitude natural frequency, rad/s (gains are `J·ω²`).
    pub attitude_hz: f64,
    /// Attitude damping ratio.
    pub damping: f64,
    /// Yaw natural frequency, Hz (yaw authority comes from rotor drag, far weaker than roll
    /// and pitch).
    pub yaw_hz: f64,
    /// Time constant of the disturbance observer, s
    /// ([`crate::disturbance::DisturbanceObserver`]), whose estimate of the wind's force the
    /// controller cancels: 0, the default, flies without one, which still air does not need;
    /// [`Gains::windy`] sets [`crate::disturbance::OBSERVER_TAU_S`].
    pub observer_tau_s: f64,
}

impl Gains {
    /// The default gains with the disturbance observer, for flights in wind.
    pub fn windy() -> Self {
        Gains {
            observer_tau_s: crate::disturbance::OBSERVER_TAU_S,
            ..Gains::default()
        }
    }
}

impl Default for Gains {
    fn default() -> Self {
        Gains {
            kx: 6.0,
            kv: 4.5,
            attitude_hz: 3.0,
            damping: 0.9,
            yaw_hz: 1.0,
            observer_tau_s: 0.0,
        }
    }
}

/// Where the vehicle should be: position, velocity and heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setpoint {
    /// Position, m.
    pub position: DVec3,
    /// Feed-forward velocity, m/s.
    pub velocity: DVec3,
    /// Heading of the body x axis, radians counter-clockwise from +x.
    pub yaw: f64,
}

/// The state the controller reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Position, m.
    pub position: DVec3,
    /// Velocity, m/s.
    pub velocity: DVec3,
    /// Attitude: body to world.
    pub attitude: DMat3,
    /// Angular velocity in the body frame, rad/s.
    pub rate: DVec3,
}

/// Rotor thrust commands for `state` to track `setpoint`.
pub fn control(v: &Vehicle, gains: &Gains, state: &State, setpoint: &Setpoint) -> [f64; 4] {
    let m = v.mass_kg;
    // Position loop, with the velocity error bounded by the speed limit.
    let ex = state.position - setpoint.position;
    let v_des = (setpoint.velocity - ex * (gains.kx / gains.kv)).clamp_length_max(v.max_speed_mps);
    let ev = state.velocity - v_des;
    let mut f = -ev * (gains.kv * m) + DVec3::Z * (m * G);
    // Tilt saturation: keep the horizontal part within tan(max_tilt) of the vertical one.
    f.z = f.z.max(0.2 * m * G);
    let horizontal = f.truncate();
    let limit = f.z * v.max_tilt.tan();
    if horizontal.length() > limit {
        let h = horizontal.normalize() * limit;
        f.x = h.x;
        f.y = h.y;
    }
    let r = state.attitude;
    let thrust = f.dot(r.col(2)).max(0.0);
    // Desired attitude: b3 along f, b1 as near the heading as b3 allows.
    let b3 = f.normalize();
    let heading = DVec3::new(setpoint.yaw.cos(), setpoint.yaw.sin(), 0.0);
    let b2 = b3.cross(heading).normalize();
    let b1 = b2.cross(b3);
    let rd = DMat3::from_cols(b1, b2, b3);
    // Attitude loop.
    let e = (rd.transpose() * r - r.transpose() * rd) * 0.5;
    let e_r = DVec3::new(e.col(1).z, e.col(2).x, e.col(0).y);
    let j = DVec3::from_array(v.inertia);
    let w = std::f64::consts::TAU * gains.attitude_hz;
    let wz = std::f64::consts::TAU * gains.yaw_hz;
    let omega = DVec3::new(w, w, wz);
    let k_r = j * omega * omega;
    let k_w = j * omega * (2.0 * gains.damping);
    let torque = -k_r * e_r - k_w * state.rate + state.rate.cross(j * state.rate);
    v.allocate(thrust, torque)
}
