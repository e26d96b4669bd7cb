//! The quadrotor: its parameters, rotor mixing, motor lag and the rotor power model.

use glam::{DMat4, DVec3, DVec4};

/// Gravity, m/s².
pub const G: f64 = 9.81;

/// Sea-level air density, kg/m³.
pub const AIR_DENSITY: f64 = 1.225;

/// The paper's hover power for its AR.Drone 2.0 (Table 2), watts.
pub const HOVER_POWER_W: f64 = 61.125;

/// A quadrotor in the X configuration; the defaults are AR.Drone-2.0-like.
///
/// ```
/// let v = argus_sim::Vehicle::default();
/// // The power model is calibrated so that hovering draws the paper's 61.125 W.
/// let hover = v.mass_kg * argus_sim::vehicle::G / 4.0;
/// assert!((v.power_w([hover; 4]) - 61.125).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Take-off mass, kg.
    pub mass_kg: f64,
    /// Principal moments of inertia (body x, y, z), kg·m².
    pub inertia: [f64; 3],
    /// Distance from the centre to each rotor, m.
    pub arm_m: f64,
    /// Largest thrust of one rotor, N.
    pub max_thrust_n: f64,
    /// First-order time constant of a motor's thrust response, s.
    pub motor_tau_s: f64,
    /// Reaction torque per newton of thrust, m (yaw authority).
    pub torque_per_thrust_m: f64,
    /// Linear drag coefficient: drag force = −c·v, N·s/m.
    pub drag_ns_per_m: f64,
    /// Rotor radius, m (momentum theory).
    pub rotor_radius_m: f64,
    /// Collision radius of the airframe, m.
    pub radius_m: f64,
    /// Largest tilt the controller commands, radians.
    pub max_tilt: f64,
    /// Largest speed the controller commands, m/s; flown at a cruise speed, at least
    /// [`SPEED_HEADROOM`] times that ([`Vehicle::cruising`]).
    pub max_speed_mps: f64,
}

/// How much faster than its cruise speed the controller lets a drone fly, at the least: a
/// drone that lags its setpoint catches up with it instead of falling ever farther behind and
/// cutting the corners of its way (flown at 8 m/s under a 5 m/s limit, drones lagged their
/// setpoints by 18 m and flew into the buildings their ways went round).
pub const SPEED_HEADROOM: f64 = 1.25;

impl Default for Vehicle {
    fn default() -> Self {
        Vehicle {
            mass_kg: 0.42,
            inertia: [2.4e-3, 2.4e-3, 4.5e-3],
            arm_m: 0.18,
            max_thrust_n: 3.0,
            motor_tau_s: 0.03,
            torque_per_thrust_m: 0.016,
            drag_ns_per_m: 0.15,
            rotor_radius_m: 0.1,
            radius_m: 0.3,
            max_tilt: 30f64.to_radians(),
            max_speed_mps: 5.0,
        }
    }
}

impl Vehicle {
    /// The defaults with a scenario's `fleet.vehicle` overrides; the moments of inertia scale
    /// with mass × arm².
    ///
    /// ```
    /// use argus_core::file::VehicleSpec;
    /// let v = argus_sim::Vehicle::from_spec(&VehicleSpec { mass_kg: Some(1.2), ..Default::default() });
    /// assert_eq!((v.mass_kg, v.arm_m), (1.2, 0.18));
    /// ```
    pub fn from_spec(spec: &argus_core::file::VehicleSpec) -> Self {
        let d = Vehicle::default();
        let (mass_kg, arm_m) = (
            spec.mass_kg.unwrap_or(d.mass_kg),
            spec.arm_m.unwrap_or(d.arm_m),
        );
        let scale = mass_kg / d.mass_kg * (arm_m / d.arm_m).powi(2);
        Vehicle {
            mass_kg,
            arm_m,
            inertia: d.inertia.map(|j| j * scale),
            max_thrust_n: spec.max_thrust_n.unwrap_or(d.max_thrust_n),
            motor_tau_s: spec.motor_tau_s.unwrap_or(d.motor_tau_s),
            drag_ns_per_m: spec.drag_ns_per_m.unwrap_or(d.drag_ns_per_m),
            rotor_radius_m: spec.rotor_radius_m.unwrap_or(d.rotor_radius_m),
            radius_m: spec.radius_m.unwrap_or(d.radius_m),
            max_tilt: spec.max_tilt_deg.map_or(d.max_tilt, f64::to_radians),
            ..d
        }
    }

    /// This vehicle flown at a cruise speed of `speed_mps`: its controller's speed limit
    /// raised to [`SPEED_HEADROOM`] times that where it is lower.
    ///
    /// ```
    /// let v = argus_sim::Vehicle::default();
    /// assert_eq!(v.cruising(4.0).max_speed_mps, 5.0);
    /// assert_eq!(v.cruising(8.0).max_speed_mps, 10.0);
    /// ```
    pub fn cruising(&self, speed_mps: f64) -> Vehicle {
        Vehicle {
            max_speed_mps: self.max_speed_mps.max(SPEED_HEADROOM * speed_mps),
            ..self.clone()
        }
    }

    /// Rotor positions in the body frame (x forward, y left, z up) and spin signs; rotors 0
    /// and 2 spin one way, 1 and 3 the other.
    pub fn rotors(&self) -> [(DVec3, f64); 4] {
        let d = self.arm_m * std::f64::consts::FRAC_1_SQRT_2;
        [
            (DVec3::new(d, -d, 0.0), 1.0),
            (DVec3::new(d, d, 0.0), -1.0),
            (DVec3::new(-d, d, 0.0), 1.0),
            (DVec3::new(-d, -d, 0.0), -1.0),
        ]
    }

    /// The map from rotor thrusts to (total thrust, body torques x, y, z).
    fn mixer(&self) -> DMat4 {
        let r = self.rotors();
        let col = |(p, s): (DVec3, f64)| DVec4::new(1.0, p.y, -p.x, s * self.torque_per_thrust_m);
        DMat4::from_cols(col(r[0]), col(r[1]), col(r[2]), col(r[3]))
    }

    /// Rotor thrusts that produce `thrust` and body `torque` as nearly as the limits allow:
    /// thrust and roll/pitch first, the yaw torque scaled down to what the rotors have left,
    /// each rotor then clamped to `[0, max_thrust_n]`.
    pub fn allocate(&self, thrust: f64, torque: DVec3) -> [f64; 4] {
        let inv = self.mixer().inverse();
        let base = inv * DVec4::new(thrust, torque.x, torque.y, 0.0);
        let yaw = inv * DVec4::new(0.0, 0.0, 0.0, torque.z);
        let mut scale: f64 = 1.0;
        for i in 0..4 {
            let (b, y) = (base[i], yaw[i]);
            if y > 0.0 {
                scale = scale.min(((self.max_thrust_n - b) / y).max(0.0));
            } else if y < 0.0 {
                scale = scale.min((b / -y).max(0.0));
            }
        }
        (base + yaw * scale)
            .to_array()
            .map(|v| v.clamp(0.0, self.max_thrust_n))
    }

    /// Total thrust and body torque of rotor thrusts `t`.
    pub fn wrench(&self, t: [f64; 4]) -> (f64, DVec3) {
        let w = self.mixer() * DVec4::from_array(t);
        (w.x, DVec3::new(w.y, w.z, w.w))
    }

    /// Electrical power drawn at rotor thrusts `t`: the ideal induced power of momentum theory,
    /// `T^{3/2} / sqrt(2ρA)` per rotor, divided by one efficiency calibrated so that the
    /// default vehicle's hover draws [`HOVER_POWER_W`] (a heavier vehicle draws more).
    pub fn power_w(&self, t: [f64; 4]) -> f64 {
        // Calibrated once, on the default vehicle: this runs at every physics step.
        static EFFICIENCY: std::sync::LazyLock<f64> = std::sync::LazyLock::new(|| {
            let d = Vehicle::default();
            4.0 * ideal_power(d.mass_kg * G / 4.0, d.rotor_radius_m) / HOVER_POWER_W
        });
        t.iter()
            .map(|&t| ideal_power(t, self.rotor_radius_m))
            .sum::<f64>()
            / *EFFICIENCY
    }

    /// One step of the motors' first-order lag from `actual` towards `command`.
    pub fn motor_step(&self, actual: [f64; 4], command: [f64; 4], dt: f64) -> [f64; 4] {
        let a = 1.0 - (-dt / self.motor_tau_s).exp();
        std::array::from_fn(|i| actual[i] + (command[i] - actual[i]) * a)
    }
}

/// Ideal induced power of one rotor of this radius at thrust `t`, W.
fn ideal_power(t: f64, radius_m: f64) -> f64 {
    t.max(0.0).powf(1.5) / disc_factor(radius_m)
}

/// `sqrt(2ρA)` of a rotor disc of this radius.
fn disc_factor(radius_m: f64) -> f64 {
    (2.0 * AIR_DENSITY * std::f64::consts::PI * radius_m.powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allocation_inverts_the_wrench() {
        let v = Vehicle::default();
        let t = v.allocate(5.0, DVec3::new(0.01, -0.02, 0.005));
        let (f, m) = v.wrench(t);
        assert!((f - 5.0).abs() < 1e-9);
        assert!((m - DVec3::new(0.01, -0.02, 0.005)).length() < 1e-9);
    }

    #[test]
    fn motors_approach_their_command() {
        let v = Vehicle::default();
        let mut t = [0.0; 4];
        for _ in 0..240 {
            t = v.motor_step(t, [1.0; 4], 1.0 / 240.0);
        }
        assert!((t[0] - 1.0).abs() < 1e-6, "{t:?}");
    }
}
