//! What the real world adds to a flight: navigation error and wind.
//!
//! * **GNSS error**: each drone's position estimate is off by a first-order Gauss–Markov
//!   process per axis (standard deviation σ, correlation time τ): slowly wandering, as a
//!   consumer receiver's fix does (σ ≈ 0.5–1.5 m horizontally over tens of seconds). Most of
//!   it is common to receivers a few metres apart (the same satellites through the same
//!   atmosphere): a share [`Environment::gnss_own_share`] of σ is each drone's own, the rest
//!   the fleet's.
//! * **Heading error**: the yaw estimate is off by another such process; the stabilised
//!   gimbal points by the estimate, so the camera's real pan is off by as much.
//! * **Wind**: a mean horizontal wind plus gusts, a Gauss–Markov process per axis shared by
//!   the fleet; the rotors' drag acts on the airspeed, the velocity relative to the air.
//!
//! The controller flies on the *estimated* state; shots are checked from the *actual* pose,
//! so a plan's positioning tolerance is put to the test. Every draw comes from one ChaCha8
//! stream of [`Environment::seed`]: the same seed gives the same flight.

use crate::mission::PAD_SPACING_M;
use crate::path::CLEARANCE_M;
use crate::setpoint::KEEP_OUT_M;
use glam::DVec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How many standard deviations of the GNSS error the drones keep from walls, roofs and people
/// on top of their clearance (and `argus simulate`'s cameras on top of their standoff).
pub const GNSS_SIGMAS: f64 = 4.0;

/// What pads keep beyond the keep-out of landed drones, m ([`Environment::pad_spacing_m`]).
const PAD_MARGIN_M: f64 = 0.3;

/// The disturbances of a simulated flight. [`Environment::CALM`] (the default) is a perfect
/// state estimate in still air.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// GNSS horizontal error, standard deviation per axis, m.
    pub gnss_sigma_m: f64,
    /// GNSS vertical error, standard deviation, m.
    pub gnss_vertical_sigma_m: f64,
    /// Correlation time of the GNSS error, s.
    pub gnss_tau_s: f64,
    /// The share of the GNSS error's σ that is each drone's own (multipath, receiver noise);
    /// the rest, `√(1 − share²)·σ`, is common to the fleet.
    pub gnss_own_share: f64,
    /// Heading (yaw) estimate error, standard deviation, radians.
    pub heading_sigma: f64,
    /// Mean wind, m/s (east, north; vertical ignored).
    pub wind_mps: DVec3,
    /// Gusts: standard deviation of the wind's variation per horizontal axis, m/s.
    pub gust_sigma_mps: f64,
    /// Correlation time of the gusts, s.
    pub gust_tau_s: f64,
    /// Seed of every draw.
    pub seed: u64,
}

impl Default for Environment {
    fn default() -> Self {
        Self::CALM
    }
}

impl Environment {
    /// A perfect state estimate in still air: what the simulation flew before disturbances.
    pub const CALM: Environment = Environment {
        gnss_sigma_m: 0.0,
        gnss_vertical_sigma_m: 0.0,
        gnss_tau_s: 60.0,
        gnss_own_share: 0.3,
        heading_sigma: 0.0,
        wind_mps: DVec3::ZERO,
        gust_sigma_mps: 0.0,
        gust_tau_s: 3.0,
        seed: 0,
    };

    /// A consumer GNSS receiver without RTK: σ `sigma_m` horizontally, half of it vertically
    /// (a barometer helps), correlated over a minute, heading σ 1°.
    ///
    /// ```
    /// let e = argus_sim::Environment::gnss(0.5);
    /// assert_eq!((e.gnss_sigma_m, e.gnss_vertical_sigma_m, e.gnss_tau_s), (0.5, 0.25, 60.0));
    /// assert!(!e.is_calm());
    /// ```
    pub fn gnss(sigma_m: f64) -> Environment {
        Environment {
            gnss_sigma_m: sigma_m,
            gnss_vertical_sigma_m: sigma_m * 0.5,
            heading_sigma: 1f64.to_radians(),
            ..Self::CALM
        }
    }

    /// This environment with [`Environment::gnss`]'s receiver of σ `sigma_m` instead of its
    /// own (wind, seed and the rest kept).
    ///
    /// ```
    /// use argus_sim::Environment;
    /// let e = Environment { seed: 7, ..Environment::CALM }.with_gnss(0.5);
    /// assert_eq!((e.gnss_sigma_m, e.gnss_vertical_sigma_m, e.seed), (0.5, 0.25, 7));
    /// ```
    pub fn with_gnss(self, sigma_m: f64) -> Environment {
        let receiver = Environment::gnss(sigma_m);
        Environment {
            gnss_sigma_m: receiver.gnss_sigma_m,
            gnss_vertical_sigma_m: receiver.gnss_vertical_sigma_m,
            heading_sigma: receiver.heading_sigma,
            ..self
        }
    }

    /// How far the cameras of a plan flown here should stay from walls: `standoff_m` plus
    /// [`GNSS_SIGMAS`] standard deviations of the GNSS error (a drone is wherever the error
    /// puts it); `None` (the planner's own standoff) with a perfect estimate.
    ///
    /// ```
    /// use argus_sim::Environment;
    /// assert_eq!(Environment::CALM.standoff_m(1.0), None);
    /// assert_eq!(Environment::gnss(0.5).standoff_m(1.0), Some(3.0));
    /// ```
    pub fn standoff_m(&self, standoff_m: f64) -> Option<f64> {
        (self.gnss_sigma_m > 0.0).then_some(standoff_m + GNSS_SIGMAS * self.gnss_sigma_m)
    }

    /// The GNSS error's shares of σ: (each drone's own, the fleet's common).
    fn shares(&self) -> (f64, f64) {
        let own = self.gnss_own_share.clamp(0.0, 1.0);
        (own, (1.0 - own * own).sqrt())
    }

    /// How far two drones' position errors may differ, horizontally: three standard
    /// deviations of the difference of their own parts, m. The separation layer keeps its
    /// distance this much wider, as it sees only the estimates.
    ///
    /// ```
    /// let e = argus_sim::Environment::gnss(0.5);
    /// assert!((e.relative_error_m() - 3.0 * 2f64.sqrt() * 0.15).abs() < 1e-12);
    /// assert_eq!(argus_sim::Environment::CALM.relative_error_m(), 0.0);
    /// ```
    pub fn relative_error_m(&self) -> f64 {
        3.0 * std::f64::consts::SQRT_2 * self.shares().0 * self.gnss_sigma_m
    }

    /// [`Environment::relative_error_m`] vertically: how far two drones' altitude errors may
    /// differ, m.
    ///
    /// ```
    /// let e = argus_sim::Environment::gnss(0.5);
    /// assert!((e.vertical_relative_error_m() - 3.0 * 2f64.sqrt() * 0.3 * 0.25).abs() < 1e-12);
    /// assert_eq!(argus_sim::Environment::CALM.vertical_relative_error_m(), 0.0);
    /// ```
    pub fn vertical_relative_error_m(&self) -> f64 {
        3.0 * std::f64::consts::SQRT_2 * self.shares().0 * self.gnss_vertical_sigma_m
    }

    /// How far apart the take-off pads are, m: [`PAD_SPACING_M`], or wider where the
    /// estimates' [relative error](Self::relative_error_m) could put a drone landing on its pad
    /// within the [`KEEP_OUT_M`] (widened by that error) a flying drone keeps from a landed
    /// neighbour, as both the landing drone's and the neighbour's estimates may be off by it.
    ///
    /// ```
    /// use argus_sim::{mission::PAD_SPACING_M, Environment};
    /// assert_eq!(Environment::CALM.pad_spacing_m(), PAD_SPACING_M);
    /// assert!(Environment::gnss(0.5).pad_spacing_m() > 2.0);
    /// ```
    pub fn pad_spacing_m(&self) -> f64 {
        PAD_SPACING_M.max(KEEP_OUT_M + 2.0 * self.relative_error_m() + PAD_MARGIN_M)
    }

    /// The clearance transits keep from walls, roofs and people: [`CLEARANCE_M`] plus four
    /// standard deviations of the GNSS error, m.
    ///
    /// ```
    /// use argus_sim::Environment;
    /// assert_eq!(Environment::CALM.clearance_m(), argus_sim::path::CLEARANCE_M);
    /// assert_eq!(Environment::gnss(0.5).clearance_m(), 3.0);
    /// ```
    pub fn clearance_m(&self) -> f64 {
        CLEARANCE_M + self.error_bound_m()
    }

    /// How far a drone's position estimate wanders in `dt` seconds however still the drone
    /// holds it: the RMS change of the GNSS error over `dt`, in 3D, m (0 with a perfect
    /// estimate). The controller holds the estimate on the setpoint, so the drone moves with
    /// the error's wander; whether it has come to a point can be told no finer than this.
    ///
    /// ```
    /// use argus_sim::Environment;
    /// assert_eq!(Environment::CALM.wander_m(1.0), 0.0);
    /// let e = Environment::gnss(1.0);
    /// // σ 1 m and 0.5 m vertically, a minute's correlation: 0.27 m in a second.
    /// assert!((e.wander_m(1.0) - 0.273).abs() < 1e-3);
    /// assert!(e.wander_m(60.0) > e.wander_m(1.0));
    /// ```
    pub fn wander_m(&self, dt: f64) -> f64 {
        let sigma = (2.0 * self.gnss_sigma_m.powi(2) + self.gnss_vertical_sigma_m.powi(2)).sqrt();
        sigma * (2.0 * (1.0 - (-dt / self.gnss_tau_s).exp())).sqrt()
    }

    /// How far a drone's true position may be from its estimate, horizontally: [`GNSS_SIGMAS`]
    /// standard deviations of the GNSS error, m (0 with a perfect estimate).
    ///
    /// ```
    /// use argus_sim::Environment;
    /// assert_eq!(Environment::CALM.error_bound_m(), 0.0);
    /// assert_eq!(Environment::gnss(0.5).error_bound_m(), 2.0);
    /// ```
    pub fn error_bound_m(&self) -> f64 {
        GNSS_SIGMAS * self.gnss_sigma_m
    }

    /// How far a drone's true altitude may be from its estimate: [`GNSS_SIGMAS`] standard
    /// deviations of the vertical GNSS error, m (0 with a perfect estimate).
    ///
    /// ```
    /// use argus_sim::Environment;
    /// assert_eq!(Environment::CALM.vertical_error_bound_m(), 0.0);
    /// assert_eq!(Environment::gnss(1.0).vertical_error_bound_m(), 2.0);
    /// ```
    pub fn vertical_error_bound_m(&self) -> f64 {
        GNSS_SIGMAS * self.gnss_vertical_sigma_m
    }

    /// The environment `fleet.environment` describes, calm without one.
    pub fn of(fleet: &argus_core::model::Fleet) -> Environment {
        fleet
            .environment
            .as_ref()
            .map_or(Environment::CALM, Environment::from_spec)
    }

    /// A scenario's `fleet.environment` over the consumer-grade defaults of
    /// [`Environment::gnss`]`(0.5)`.
    ///
    /// ```
    /// use argus_core::file::EnvironmentSpec;
    /// use argus_sim::Environment;
    /// let e = Environment::from_spec(&EnvironmentSpec {
    ///     wind_mps: Some([5.0, 0.0]),
    ///     ..Default::default()
    /// });
    /// assert_eq!((e.gnss_sigma_m, e.wind_mps.x), (0.5, 5.0));
    /// ```
    pub fn from_spec(spec: &argus_core::file::EnvironmentSpec) -> Environment {
        let sigma = spec.gnss_sigma_m.unwrap_or(0.5);
        let d = Environment::gnss(sigma);
        let wind = spec.wind_mps.unwrap_or([0.0; 2]);
        Environment {
            gnss_sigma_m: sigma,
            gnss_vertical_sigma_m: spec
                .gnss_vertical_sigma_m
                .unwrap_or(d.gnss_vertical_sigma_m),
            gnss_tau_s: spec.gnss_tau_s.unwrap_or(d.gnss_tau_s),
            gnss_own_share: spec.gnss_own_share.unwrap_or(d.gnss_own_share),
            heading_sigma: spec
                .heading_sigma_deg
                .map_or(d.heading_sigma, f64::to_radians),
            wind_mps: DVec3::new(wind[0], wind[1], 0.0),
            gust_sigma_mps: spec.gust_sigma_mps.unwrap_or(0.0),
            gust_tau_s: spec.gust_tau_s.unwrap_or(d.gust_tau_s),
            seed: spec.seed.unwrap_or(0),
        }
    }

    /// Whether the air moves (the controller then cancels the disturbance it observes).
    pub fn windy(&self) -> bool {
        self.wind_mps != DVec3::ZERO || self.gust_sigma_mps > 0.0
    }

    /// Whether nothing disturbs the flight.
    pub fn is_calm(&self) -> bool {
        self.gnss_sigma_m == 0.0
            && self.gnss_vertical_sigma_m == 0.0
            && self.heading_sigma == 0.0
            && self.wind_mps == DVec3::ZERO
            && self.gust_sigma_mps == 0.0
    }
}

/// The disturbances' state during one run: per drone its navigation errors, and the gust.
#[derive(Debug, Clone)]
pub struct Disturbances {
    env: Environment,
    rng: ChaCha8Rng,
    /// The fleet's common part of the position error, m.
    common_error: DVec3,
    /// Per drone: its own part of the position error, m.
    position_error: Vec<DVec3>,
    /// Per drone: estimated minus actual yaw, radians.
    heading_error: Vec<f64>,
    gust: DVec3,
}

impl Disturbances {
    /// The state at take-off for `drones` drones: every process drawn from its stationary
    /// distribution.
    pub fn new(env: Environment, drones: usize) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(env.seed);
        let (own, common) = env.shares();
        let mut draw = |share: f64| {
            DVec3::new(
                normal(&mut rng) * env.gnss_sigma_m,
                normal(&mut rng) * env.gnss_sigma_m,
                normal(&mut rng) * env.gnss_vertical_sigma_m,
            ) * share
        };
        let common_error = draw(common);
        let position_error = (0..drones).map(|_| draw(own)).collect();
        let heading_error = (0..drones)
            .map(|_| normal(&mut rng) * env.heading_sigma)
            .collect();
        let gust = DVec3::new(normal(&mut rng), normal(&mut rng), 0.0) * env.gust_sigma_mps;
        Disturbances {
            env,
            rng,
            common_error,
            position_error,
            heading_error,
            gust,
        }
    }

    /// Advance every process by `dt` seconds.
    pub fn step(&mut self, dt: f64) {
        let e = self.env;
        let rng = &mut self.rng;
        let (own, common) = e.shares();
        let mut wander = |x: &mut DVec3, share: f64| {
            x.x = markov(x.x, e.gnss_sigma_m * share, e.gnss_tau_s, dt, rng);
            x.y = markov(x.y, e.gnss_sigma_m * share, e.gnss_tau_s, dt, rng);
            x.z = markov(x.z, e.gnss_vertical_sigma_m * share, e.gnss_tau_s, dt, rng);
        };
        wander(&mut self.common_error, common);
        for x in &mut self.position_error {
            wander(x, own);
        }
        for h in &mut self.heading_error {
            *h = markov(*h, e.heading_sigma, e.gnss_tau_s, dt, rng);
        }
        self.gust.x = markov(self.gust.x, e.gust_sigma_mps, e.gust_tau_s, dt, rng);
        self.gust.y = markov(self.gust.y, e.gust_sigma_mps, e.gust_tau_s, dt, rng);
    }

    /// Drone `k`'s position estimation error (estimate minus actual), m.
    pub fn position_error(&self, k: usize) -> DVec3 {
        self.common_error + self.position_error[k]
    }

    /// Drone `k`'s yaw estimation error (estimate minus actual), radians.
    pub fn heading_error(&self, k: usize) -> f64 {
        self.heading_error[k]
    }

    /// The wind now, m/s.
    pub fn wind(&self) -> DVec3 {
        DVec3::new(self.env.wind_mps.x, self.env.wind_mps.y, 0.0) + self.gust
    }
}

/// One step of a first-order Gauss–Markov process of standard deviation `sigma` and
/// correlation time `tau`: exact discretisation, `x ← a·x + σ·√(1 − a²)·w`, `a = e^(−dt/τ)`.
fn markov(x: f64, sigma: f64, tau: f64, dt: f64, rng: &mut ChaCha8Rng) -> f64 {
    if sigma == 0.0 {
        return 0.0;
    }
    let a = (-dt / tau).exp();
    a * x + sigma * (1.0 - a * a).sqrt() * normal(rng)
}

/// A standard normal draw (Box–Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_processes_keep_their_standard_deviation() {
        let env = Environment {
            gust_sigma_mps: 2.0,
            gust_tau_s: 1.0,
            ..Environment::gnss(0.8)
        };
        let mut d = Disturbances::new(env, 1);
        let dt = 0.05;
        let (mut sum2, mut gust2, mut n) = (0.0, 0.0, 0);
        for _ in 0..200_000 {
            d.step(dt);
            let x = d.position_error(0).x;
            sum2 += x * x;
            gust2 += d.gust.x * d.gust.x;
            n += 1;
        }
        let sigma = (sum2 / n as f64).sqrt();
        assert!((sigma - 0.8).abs() < 0.08, "GNSS σ {sigma}");
        let gust = (gust2 / n as f64).sqrt();
        assert!((gust - 2.0).abs() < 0.1, "gust σ {gust}");
        // Calm: nothing moves.
        let mut calm = Disturbances::new(Environment::CALM, 2);
        calm.step(dt);
        assert_eq!(
            (calm.position_error(1), calm.wind()),
            (DVec3::ZERO, DVec3::ZERO)
        );
    }
}
