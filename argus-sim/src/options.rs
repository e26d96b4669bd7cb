//! How to simulate: the vehicle, its controller, the mission's pace and the environment.

use crate::controller::Gains;
use crate::environment::Environment;
use crate::mission::Pads;
use crate::vehicle::Vehicle;
use glam::DVec3;

/// How to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct SimOptions {
    /// The vehicle every drone is.
    pub vehicle: Vehicle,
    /// Controller gains.
    pub gains: Gains,
    /// Physics steps per second.
    pub rate_hz: f64,
    /// Simulated time after which the run stops, s.
    pub duration_s: f64,
    /// Samples of the state kept per second (for recordings).
    pub sample_hz: f64,
    /// Cruise speed, m/s.
    pub speed_mps: f64,
    /// Largest yaw rate commanded, rad/s.
    pub yaw_rate: f64,
    /// Flying altitude of 2D plans' cameras, m.
    pub altitude: f64,
    /// Hold time at each camera before the shot, s.
    pub dwell_s: f64,
    /// Time on the pad between two sorties of a drone, motors off (the battery swap), s.
    pub swap_s: f64,
    /// Take-off point: drone k's pad is `k` [`Environment::pad_spacing_m`] east of it
    /// ([`SimOptions::pads`]).
    pub depot: DVec3,
    /// Drones to remove during the run: (drone index, time in s). The others take over its
    /// viewpoints not yet captured.
    pub failures: Vec<(usize, f64)>,
    /// How often what the fleet covers now is computed, per second.
    pub coverage_hz: f64,
    /// Whether flying drones keep apart on their own when their setpoints conflict (see
    /// [`crate::setpoint::SEPARATION_M`]); off, only the plan keeps them apart.
    pub separation: bool,
    /// Navigation error and wind ([`Environment::CALM`]: a perfect estimate in still air).
    /// The controller flies on the estimate; shots are checked from the actual pose.
    pub environment: Environment,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            vehicle: Vehicle::default(),
            gains: Gains::default(),
            rate_hz: 240.0,
            duration_s: 3600.0,
            sample_hz: 20.0,
            speed_mps: 1.0,
            yaw_rate: std::f64::consts::FRAC_PI_2,
            altitude: 2.0,
            dwell_s: 1.0,
            swap_s: 0.0,
            depot: DVec3::ZERO,
            failures: Vec::new(),
            coverage_hz: 2.0,
            separation: true,
            environment: Environment::CALM,
        }
    }
}

impl SimOptions {
    /// Options to fly `fleet` (its speed, yaw rate, altitude, dwell, swap, depot and vehicle) in
    /// `environment`, with [`Gains::windy`] where the wind blows; the rest at their defaults.
    ///
    /// ```
    /// use argus_core::model::Fleet;
    /// use argus_sim::{Environment, SimOptions};
    /// let fleet = Fleet::with_drones(3);
    /// let options = SimOptions::for_fleet(&fleet, Environment::of(&fleet));
    /// assert_eq!((options.speed_mps, options.depot), (fleet.speed_mps, fleet.depot));
    /// ```
    pub fn for_fleet(fleet: &argus_core::model::Fleet, environment: Environment) -> SimOptions {
        SimOptions {
            gains: if environment.windy() {
                Gains::windy()
            } else {
                Gains::default()
            },
            environment,
            speed_mps: fleet.speed_mps,
            yaw_rate: fleet.yaw_rate,
            altitude: fleet.altitude,
            dwell_s: fleet.dwell_s,
            swap_s: fleet.swap_s,
            depot: fleet.depot,
            vehicle: Vehicle::from_spec(&fleet.vehicle),
            ..SimOptions::default()
        }
    }

    /// Every drone's tasks for `plan`'s routes, flown with these options' pads, altitude,
    /// dwell, swap and the environment's clearance.
    pub(crate) fn missions(
        &self,
        scenario: &argus_core::Scenario,
        plan: &argus_core::file::Plan,
    ) -> Result<Vec<Vec<crate::mission::Task>>, crate::error::MissionError> {
        crate::mission::missions(
            scenario,
            plan,
            self.pads(),
            self.altitude,
            self.dwell_s,
            self.swap_s,
            self.environment.clearance_m(),
        )
    }

    /// The take-off pads: from the depot eastwards, as far apart as the environment's
    /// navigation error needs ([`Environment::pad_spacing_m`]).
    pub fn pads(&self) -> Pads {
        Pads {
            depot: self.depot,
            spacing_m: self.environment.pad_spacing_m(),
        }
    }
}
