//! The fleet and altitude sections of a scenario file.

use super::problems::Problems;
use super::{AltitudesSpec, FleetSpec, FLEET_OBJECTIVES};
use crate::model::{Altitudes, Fleet};

/// The flying altitudes, or problems with them.
pub(super) fn validate_altitudes(a: &AltitudesSpec, p: &mut Problems) -> Altitudes {
    let ok = [
        ("altitudes.min", a.min),
        ("altitudes.max", a.max),
        ("altitudes.step", a.step),
    ]
    .iter()
    .all(|(path, v)| p.finite(path, *v));
    if let Some(h) = a.preferred_altitude {
        p.finite("altitudes.preferred_altitude", h);
    }
    if ok {
        if a.min < 0.0 {
            p.add(
                "altitudes.min",
                format!("is {}, must not be negative", a.min),
            );
        }
        if a.max < a.min {
            p.add(
                "altitudes.max",
                format!("is {}, must not be below min ({})", a.max, a.min),
            );
        }
        if a.step <= 0.0 {
            p.add("altitudes.step", format!("is {}, must be positive", a.step));
        } else if (a.max - a.min) / a.step > 1000.0 {
            p.add(
                "altitudes.step",
                format!(
                    "is {}: {} to {} would be more than 1000 altitudes",
                    a.step, a.min, a.max
                ),
            );
        }
    }
    Altitudes {
        min: a.min,
        max: a.max,
        step: a.step,
        preferred: a.preferred_altitude,
    }
}

/// The fleet, or `None` with problems.
pub(super) fn validate_fleet(f: &FleetSpec, p: &mut Problems) -> Option<Fleet> {
    let before = p.0.len();
    if f.drones == 0 {
        p.add("fleet.drones", "is 0, expected at least 1");
    }
    p.point("fleet.depot", [f.depot[0], f.depot[1]]);
    p.finite("fleet.depot[2]", f.depot[2]);
    if let Some(a) = f.altitude_m {
        p.finite("fleet.altitude_m", a);
    }
    p.positive("fleet.speed_mps", f.speed_mps);
    p.positive("fleet.yaw_rate_deg_s", f.yaw_rate_deg_s);
    p.non_negative("fleet.dwell_s", f.dwell_s);
    if !FLEET_OBJECTIVES.contains(&f.objective.as_str()) {
        p.add(
            "fleet.objective",
            format!(
                "is \"{}\", expected one of {:?}",
                f.objective, FLEET_OBJECTIVES
            ),
        );
    }
    p.positive_if_given("fleet.battery_j", f.battery_j);
    if let Some(x) = f.reserve_fraction {
        let path = "fleet.reserve_fraction";
        if p.finite(path, x) && !(0.0..1.0).contains(&x) {
            p.add(path, format!("is {x}, expected a value in [0, 1)"));
        }
    }
    p.non_negative_if_given("fleet.swap_s", f.swap_s);
    if let Some(v) = &f.vehicle {
        let fields = [
            ("mass_kg", v.mass_kg),
            ("arm_m", v.arm_m),
            ("max_thrust_n", v.max_thrust_n),
            ("motor_tau_s", v.motor_tau_s),
            ("drag_ns_per_m", v.drag_ns_per_m),
            ("rotor_radius_m", v.rotor_radius_m),
            ("radius_m", v.radius_m),
            ("max_tilt_deg", v.max_tilt_deg),
        ];
        for (name, value) in fields {
            p.positive_if_given(&format!("fleet.vehicle.{name}"), value);
        }
        if let Some(t) = v.max_tilt_deg {
            if t >= 90.0 {
                p.add(
                    "fleet.vehicle.max_tilt_deg",
                    format!("is {t}, must be below 90"),
                );
            }
        }
        if let (Some(m), Some(t)) = (v.mass_kg, v.max_thrust_n) {
            if 4.0 * t <= m * 9.81 {
                p.add(
                    "fleet.vehicle.max_thrust_n",
                    format!("is {t}: four rotors cannot lift {m} kg"),
                );
            }
        }
    }
    if let Some(e) = &f.environment {
        for (name, value) in [
            ("gnss_sigma_m", e.gnss_sigma_m),
            ("gnss_vertical_sigma_m", e.gnss_vertical_sigma_m),
            ("heading_sigma_deg", e.heading_sigma_deg),
            ("gust_sigma_mps", e.gust_sigma_mps),
        ] {
            p.non_negative_if_given(&format!("fleet.environment.{name}"), value);
        }
        for (name, value) in [("gnss_tau_s", e.gnss_tau_s), ("gust_tau_s", e.gust_tau_s)] {
            p.positive_if_given(&format!("fleet.environment.{name}"), value);
        }
        if let Some(x) = e.gnss_own_share {
            let path = "fleet.environment.gnss_own_share";
            if p.finite(path, x) && !(0.0..=1.0).contains(&x) {
                p.add(path, format!("is {x}, expected a value in [0, 1]"));
            }
        }
        if let Some(w) = e.wind_mps {
            p.point("fleet.environment.wind_mps", w);
        }
    }
    (p.0.len() == before).then(|| Fleet {
        drones: f.drones,
        depot: glam::DVec3::from(f.depot),
        altitude: f.altitude_m.unwrap_or(f.depot[2]),
        speed_mps: f.speed_mps,
        yaw_rate: f.yaw_rate_deg_s.to_radians(),
        dwell_s: f.dwell_s,
        objective: f.objective.clone(),
        battery_j: f.battery_j,
        reserve_fraction: f.reserve_fraction.unwrap_or(0.0),
        swap_s: f.swap_s.unwrap_or(0.0),
        vehicle: f.vehicle.clone().unwrap_or_default(),
        environment: f.environment.clone(),
    })
}
