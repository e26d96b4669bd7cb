//! The simulation: one rapier3d rigid body per drone, rotor thrusts from the controller at
//! every physics step, static colliders for obstacles and targets (kinematic ones for moving
//! targets), captures and what is covered now checked with the coverage predicate from the
//! actual simulated pose.

use crate::controller::{control, Gains, Setpoint, State};
use crate::environment::{Disturbances, Environment};
use crate::fleet::Fleet;
use crate::mission::{homeward, missions, MissionError, Pads, Task};
use crate::setpoint::{approach, separate, LANDING_MPS};
use crate::surveil::{Offer, Surveillance};
use crate::vehicle::Vehicle;
use argus_3d::{Coverage3, Pose3};
use argus_core::file::Plan;
use argus_core::geometry::point_segment_distance;
use argus_core::{CameraPose, Coverage, Scenario};
use glam::{DMat3, DQuat, DVec3};
use rapier3d_f64::prelude::*;
use std::collections::BTreeSet;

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
            depot: DVec3::ZERO,
            failures: Vec::new(),
            coverage_hz: 2.0,
            separation: true,
            environment: Environment::CALM,
        }
    }
}

impl SimOptions {
    /// Options to fly `fleet` (its speed, yaw rate, altitude, dwell, depot and vehicle) in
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
            depot: fleet.depot,
            vehicle: Vehicle::from_spec(&fleet.vehicle),
            ..SimOptions::default()
        }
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

/// Where a drone really is, beside the [`State`] it flies on.
#[derive(Debug, Clone, Copy)]
struct Truth {
    position: DVec3,
    velocity: DVec3,
    /// The yaw estimate's error: the camera pans by `setpoint yaw − heading_error`.
    heading_error: f64,
}

/// How far a drone flying in wind may lag its setpoint along a path before the setpoint waits
/// for it, m.
const MAX_LAG_M: f64 = 1.0;

/// How far off its path a setpoint may be before a flight task puts it back on, m.
const ON_PATH_M: f64 = 1e-3;

/// The point of the segment `a`–`b` nearest to `p`.
fn closest_on_segment(a: DVec3, b: DVec3, p: DVec3) -> DVec3 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + ab * t
}

/// The largest position-error integral of the integral action, m·s: a bound against wind-up.
const INTEGRAL_LIMIT_M_S: f64 = 5.0;

/// A mission event.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Simulated time, s.
    pub t: f64,
    /// Drone index; `None` for the fleet as a whole (`replan`).
    pub drone: Option<usize>,
    /// `takeoff`, `arrive`, `capture`, `land`, `collision`, `failure`, `reroute`, `replan`,
    /// `handover`.
    pub kind: &'static str,
    /// What happened, for the log.
    pub text: String,
}

/// One drone's state at one sample time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Simulated time, s.
    pub t: f64,
    /// Position, m.
    pub position: DVec3,
    /// Attitude.
    pub rotation: DQuat,
    /// Velocity, m/s.
    pub velocity: DVec3,
    /// The controller's setpoint, m.
    pub commanded: DVec3,
    /// Rotor thrusts, N.
    pub thrusts: [f64; 4],
    /// Energy spent so far, J.
    pub energy_j: f64,
    /// Gimbal tilt, radians.
    pub tilt: f64,
}

/// A capture: a drone at a plan camera, and what it saw from where it actually was.
#[derive(Debug, Clone, PartialEq)]
pub struct Capture {
    /// Drone index.
    pub drone: usize,
    /// Index into `plan.cameras`.
    pub camera: usize,
    /// Simulated time, s.
    pub t: f64,
    /// Distance from the planned position, m.
    pub position_error_m: f64,
    /// Targets the shot fully covers (indices), by the coverage predicate from the actual pose.
    pub covered: Vec<usize>,
    /// Targets the plan says this camera covers.
    pub planned: Vec<usize>,
}

/// What the fleet covered at one time: every target some flying drone's camera fully covers
/// from its actual position, with its gimbal's pan and tilt, on the targets' poses then.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageSample {
    /// Simulated time, s.
    pub t: f64,
    /// Targets covered (indices, ascending).
    pub covered: Vec<usize>,
}

/// One replan of a surveillance run.
#[derive(Debug, Clone, PartialEq)]
pub struct Replan {
    /// Simulated time, s.
    pub t: f64,
    /// Configurations the planner offered on the targets' poses then.
    pub configurations: usize,
    /// Per drone, the configuration it was sent to or told to keep (`None`: none; it carries
    /// on with what it did).
    pub assigned: Vec<Option<Offer>>,
}

/// The outcome of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SimReport {
    /// Per drone, its sampled states.
    pub samples: Vec<Vec<Sample>>,
    /// Every event, in time order.
    pub events: Vec<Event>,
    /// Every capture, in time order.
    pub captures: Vec<Capture>,
    /// Per drone, energy spent, J.
    pub energy_j: Vec<f64>,
    /// Collisions (drone index, what it hit).
    pub collisions: Vec<(usize, String)>,
    /// Simulated time at the end, s.
    pub duration_s: f64,
    /// Whether every drone landed before the time ran out.
    pub completed: bool,
    /// What the fleet covered, [`SimOptions::coverage_hz`] times a second.
    pub coverage: Vec<CoverageSample>,
    /// Number of targets.
    pub targets: usize,
    /// Surveillance runs: every replan, in time order.
    pub replans: Vec<Replan>,
}

impl SimReport {
    /// Plan cameras (indices) at which some shot was taken.
    pub fn viewpoints_visited(&self) -> BTreeSet<usize> {
        self.captures.iter().map(|c| c.camera).collect()
    }

    /// Targets captured by some shot.
    pub fn captured(&self) -> BTreeSet<usize> {
        self.captures
            .iter()
            .flat_map(|c| c.covered.iter().copied())
            .collect()
    }

    /// Root mean square and largest distance between the drones and their setpoints over the
    /// sampled flight (drones on the ground left out), m.
    pub fn tracking_error_m(&self) -> (f64, f64) {
        let errors: Vec<f64> = self
            .samples
            .iter()
            .flatten()
            .filter(|x| x.thrusts.iter().any(|&t| t > 0.0))
            .map(|x| x.position.distance(x.commanded))
            .collect();
        let n = errors.len().max(1) as f64;
        let rms = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
        (rms, errors.iter().copied().fold(0.0, f64::max))
    }

    /// The mean fraction of all targets covered at the samples in `[from, to]`; `None`
    /// without samples there.
    ///
    /// ```
    /// # use argus_sim::{CoverageSample, SimReport};
    /// let mut r = SimReport::default();
    /// r.targets = 4;
    /// r.coverage = vec![
    ///     CoverageSample { t: 0.0, covered: vec![] },
    ///     CoverageSample { t: 1.0, covered: vec![0, 1, 2] },
    ///     CoverageSample { t: 2.0, covered: vec![0, 1, 2, 3] },
    /// ];
    /// assert_eq!(r.coverage_fraction(1.0, 2.0), Some(0.875));
    /// assert_eq!(r.coverage_fraction(5.0, 9.0), None);
    /// ```
    pub fn coverage_fraction(&self, from: f64, to: f64) -> Option<f64> {
        let inside: Vec<f64> = self
            .coverage
            .iter()
            .filter(|c| c.t >= from && c.t <= to)
            .map(|c| c.covered.len() as f64 / self.targets.max(1) as f64)
            .collect();
        (!inside.is_empty()).then(|| inside.iter().sum::<f64>() / inside.len() as f64)
    }

    /// Time of the first sample at which every drone sent out at the first replan had
    /// arrived (its first `arrive` event); `None` if some never did.
    pub fn settled_at(&self) -> Option<f64> {
        let first = self.replans.first()?;
        first
            .assigned
            .iter()
            .enumerate()
            .filter(|(_, a)| a.is_some())
            .map(|(k, _)| {
                self.events
                    .iter()
                    .find(|e| e.drone == Some(k) && e.kind == "arrive")
                    .map(|e| e.t)
            })
            .try_fold(0.0, |acc: f64, t| t.map(|t| acc.max(t)))
    }

    /// Root mean square of the position errors at capture, m.
    pub fn position_rms_m(&self) -> f64 {
        let n = self.captures.len().max(1) as f64;
        (self
            .captures
            .iter()
            .map(|c| c.position_error_m.powi(2))
            .sum::<f64>()
            / n)
            .sqrt()
    }
}

/// What a drone is doing now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Phase {
    /// On the pad, before take-off.
    Ready,
    /// Working on task `i`; `since` is when it started, `leg` the path point aimed at.
    Task { i: usize, since: f64, leg: usize },
    /// Landed, motors off.
    Done,
    /// Removed from the run.
    Failed,
}

/// The coverage predicate of the scenario's kind.
pub(crate) enum Checker<'s> {
    Flat(Coverage<'s>),
    Solid(Coverage3<'s>),
}

impl Checker<'_> {
    pub(crate) fn new(s: &Scenario) -> Checker<'_> {
        if s.is_3d() {
            Checker::Solid(Coverage3::new(s))
        } else {
            Checker::Flat(Coverage::new(s))
        }
    }

    fn scenario(&self) -> &Scenario {
        match self {
            Checker::Flat(c) => c.scenario(),
            Checker::Solid(c) => c.scenario(),
        }
    }

    /// The targets a camera at `position` with pan `yaw` and tilt `tilt` fully covers; only
    /// those within range of it are put to the predicate.
    pub(crate) fn covered(&self, position: DVec3, yaw: f64, tilt: f64) -> Vec<usize> {
        let s = self.scenario();
        let reach = s.camera.r_max;
        (0..s.targets.len())
            .filter(|&t| {
                let target = &s.targets[t];
                point_segment_distance(position.truncate(), &target.segment()) <= reach
                    && self.covers(position, yaw, tilt, t)
            })
            .collect()
    }

    fn covers(&self, position: DVec3, yaw: f64, tilt: f64, t: usize) -> bool {
        match self {
            Checker::Flat(c) => c
                .check(
                    &CameraPose {
                        position: position.truncate(),
                        heading: yaw,
                    },
                    t,
                )
                .is_ok(),
            Checker::Solid(c) => c
                .check(
                    &Pose3 {
                        position,
                        pan: yaw,
                        tilt,
                    },
                    t,
                )
                .is_ok(),
        }
    }
}

/// Fly `plan`'s routes in `scenario`.
///
/// ```no_run
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let scenario = argus_core::file::read_scenario("datasets/plaza-3d.json".as_ref())?;
/// let plan = argus_core::file::read_plan("plaza.plan.json".as_ref(), &scenario)?; // with routes
/// let report = argus_sim::simulate(&scenario, &plan, &argus_sim::SimOptions::default())?;
/// println!("{} targets captured", report.captured().len());
/// # Ok(()) }
/// ```
pub fn simulate(
    scenario: &Scenario,
    plan: &Plan,
    o: &SimOptions,
) -> Result<SimReport, MissionError> {
    simulate_with_progress(scenario, plan, o, |_| {})
}

/// How far a run has got, for progress displays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Simulated time, s.
    pub t: f64,
    /// Shots taken so far.
    pub captures: usize,
    /// Viewpoints of the plan (of the latest replan when surveilling).
    pub viewpoints: usize,
    /// Targets covered at the latest coverage sample.
    pub covered: usize,
}

/// [`simulate`], calling `progress` once per simulated second.
pub fn simulate_with_progress(
    scenario: &Scenario,
    plan: &Plan,
    o: &SimOptions,
    progress: impl FnMut(Progress),
) -> Result<SimReport, MissionError> {
    let tasks = missions(
        scenario,
        plan,
        o.pads(),
        o.altitude,
        o.dwell_s,
        o.environment.clearance_m(),
    )?;
    run(scenario, tasks, Mode::Routes(plan), o, progress)
}

/// Watch `scenario`'s moving targets with `drones` drones: replan every
/// [`Surveillance::replan_s`], hand configurations over with the Hungarian algorithm, track
/// locally in between, and fly home when [`Surveillance::until_s`] is reached
/// ([`crate::surveil`](mod@crate::surveil)). `o.duration_s` still ends the run. Failures hand the failed drone's
/// targets over at once (an immediate replan). Calls `progress` once per simulated second.
///
/// ```
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// use argus_sim::surveil::{default_planner, Surveillance};
/// // One target that walks 1.2 m east in 6 s.
/// let s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
///     "camera": {"aov_deg": 75, "r_max": 3},
///     "targets": [{"id": "t1", "a": [4, 4], "b": [4.4, 4]}],
///     "tracks": [{"target": "t1", "waypoints": [{"t": 6, "at": [5.2, 4]}]}]}"#,
///     "walk.json", "walk")?;
/// let watching = Surveillance { replan_s: 3.0, until_s: 15.0, planner: &default_planner };
/// let o = argus_sim::SimOptions { altitude: 1.0, speed_mps: 2.0, ..Default::default() };
/// let r = argus_sim::surveil(&s, 1, &o, &watching, |_| {})?;
/// assert_eq!(r.replans.len(), 5); // at 0, 3, 6, 9 and 12 s
/// assert!(r.completed && r.collisions.is_empty());
/// assert!(r.coverage_fraction(9.0, 15.0).unwrap() > 0.9);
/// # Ok(()) }
/// ```
pub fn surveil(
    scenario: &Scenario,
    drones: usize,
    o: &SimOptions,
    watching: &Surveillance<'_>,
    progress: impl FnMut(Progress),
) -> Result<SimReport, MissionError> {
    let mode = Mode::Watch {
        s: *watching,
        next: 0.0,
        ended: false,
    };
    run(scenario, vec![vec![Task::Land]; drones], mode, o, progress)
}

/// What the fleet is doing: flying routes, or watching moving targets.
enum Mode<'a> {
    Routes(&'a Plan),
    Watch {
        s: Surveillance<'a>,
        /// When the next replan is due, s.
        next: f64,
        /// Whether the drones have been sent home.
        ended: bool,
    },
}

fn run(
    scenario: &Scenario,
    mut tasks: Vec<Vec<Task>>,
    mut mode: Mode<'_>,
    o: &SimOptions,
    mut progress: impl FnMut(Progress),
) -> Result<SimReport, MissionError> {
    o.pads()
        .check(scenario, tasks.len(), o.environment.clearance_m())?;
    let v = &o.vehicle;
    let dt = 1.0 / o.rate_hz;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, 0.0, -crate::vehicle::G);
    world.integration_parameters.dt = dt;
    let mut names: Vec<(ColliderHandle, String)> = Vec::new();
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let ground_collider = world.insert_collider(
        ColliderBuilder::halfspace(rapier3d_f64::na::Unit::new_unchecked(Vector::Z)),
        Some(ground),
    );
    for o in &scenario.obstacles {
        let h = o.height.unwrap_or(1000.0);
        for e in o.edges() {
            names.push((
                world_wall(&mut world, e.a, e.b, 0.0, h, None),
                format!("obstacle {}", o.id),
            ));
        }
    }
    // Moving targets with a height are kinematic bodies, moved to their track's pose each
    // step: (track index, body).
    let mut movers: Vec<(usize, RigidBodyHandle)> = Vec::new();
    for (i, t) in scenario.targets.iter().enumerate() {
        if let Some(h) = t.height {
            let track = scenario.tracks.iter().position(|k| k.target == i);
            let body =
                track.map(|_| world.insert_body(RigidBodyBuilder::kinematic_position_based()));
            let handle = world_wall(&mut world, t.a, t.b, t.base, t.base + h, body);
            names.push((handle, format!("target {}", t.id)));
            movers.extend(track.zip(body));
        }
    }
    let n = tasks.len();
    let drones: Vec<(RigidBodyHandle, ColliderHandle)> = (0..n)
        .map(|k| {
            let body = RigidBodyBuilder::dynamic()
                .translation(o.pads().of(k) + DVec3::Z * v.radius_m)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    v.mass_kg,
                    Vector::from_array(v.inertia),
                ))
                .can_sleep(false);
            let collider = ColliderBuilder::ball(v.radius_m).density(0.0);
            let (b, c) = world.insert(body, collider);
            names.push((c, format!("drone d{}", k + 1)));
            (b, c)
        })
        .collect();
    let name_of = |c: ColliderHandle| {
        names
            .iter()
            .find(|(h, _)| *h == c)
            .map(|(_, n)| n.clone())
            .unwrap_or_default()
    };
    let mut phase = vec![Phase::Ready; n];
    let mut thrusts = vec![[0.0; 4]; n];
    let mut energy = vec![0.0; n];
    let mut setpoints: Vec<Setpoint> = (0..n)
        .map(|k| Setpoint {
            position: o.pads().of(k) + DVec3::Z * v.radius_m,
            velocity: DVec3::ZERO,
            yaw: 0.0,
        })
        .collect();
    let mut tilt = vec![0.0; n];
    let mut report = SimReport {
        samples: vec![Vec::new(); n],
        energy_j: vec![0.0; n],
        targets: scenario.targets.len(),
        ..Default::default()
    };
    let mut touching: BTreeSet<(usize, String)> = BTreeSet::new();
    let sample_every = (o.rate_hz / o.sample_hz).round().max(1.0) as u64;
    let cover_every = (o.rate_hz / o.coverage_hz).round().max(1.0) as u64;
    let steps = (o.duration_s * o.rate_hz).ceil() as u64;
    // Shots are checked from the actual poses by the exact predicate: a pose tolerance is the
    // planner's margin for the error the flight itself now supplies.
    let mut now = scenario.with_tolerance(argus_core::model::PoseTolerance::default());
    let no_plan = Plan {
        format: argus_core::file::PLAN_FORMAT.into(),
        scenario: scenario.name.clone(),
        method: String::new(),
        cameras: Vec::new(),
        uncoverable: Vec::new(),
        stats: Default::default(),
        routes: Vec::new(),
        tolerance: None,
    };
    let mut airborne: Vec<Option<(DVec3, f64, f64)>> = vec![None; n];
    let mut disturbances = Disturbances::new(o.environment, n);
    let mut truth: Vec<Option<Truth>> = vec![None; n];
    let mut integral = vec![DVec3::ZERO; n];
    for step in 0..=steps {
        let t = step as f64 * dt;
        if scenario.moving() {
            scenario.place_targets(t, &mut now.targets);
            for &(k, body) in &movers {
                let track = &scenario.tracks[k];
                // The collider sits at the start pose in the body's frame: move the frame by
                // the motion that carries the start pose to the current one.
                let (shift, turn) = track.displacement(&scenario.targets[track.target], t);
                let r = DQuat::from_rotation_z(turn);
                world.bodies[body]
                    .set_next_kinematic_position(Pose::from_parts(shift.extend(0.0), r));
            }
        }
        for &(k, at) in &o.failures {
            if k < n && t >= at && !matches!(phase[k], Phase::Failed | Phase::Done) {
                world.remove_body_with_colliders(drones[k].0, true);
                match &mut mode {
                    Mode::Routes(plan) => {
                        let mut fleet = Fleet {
                            tasks: &mut tasks,
                            phase: &mut phase,
                            setpoints: &setpoints,
                        };
                        fleet.fail(k, t, scenario, plan, o, &mut report)?;
                    }
                    Mode::Watch { next, .. } => {
                        phase[k] = Phase::Failed;
                        report.events.push(Event {
                            t,
                            drone: Some(k),
                            kind: "failure",
                            text: format!("d{} fails; its targets are handed over", k + 1),
                        });
                        *next = t;
                    }
                }
            }
        }
        if let Mode::Watch { s, next, ended } = &mut mode {
            if !*ended && t >= s.until_s {
                *ended = true;
                for k in 0..n {
                    if matches!(phase[k], Phase::Task { .. }) {
                        let home = o.pads().of(k);
                        let from = setpoints[k].position;
                        let clearance = o.environment.clearance_m();
                        tasks[k] = homeward(&now, from, home, o.altitude, (k, n), clearance)?;
                        phase[k] = Phase::Task {
                            i: 0,
                            since: t,
                            leg: 0,
                        };
                    }
                }
                report.events.push(Event {
                    t,
                    drone: None,
                    kind: "replan",
                    text: format!("watch over after {:.1} s: every drone flies home", t),
                });
            } else if !*ended && t >= *next {
                let sets = (s.planner)(&now).map_err(|e| MissionError::Replan {
                    t,
                    message: e.to_string(),
                })?;
                let mut fleet = Fleet {
                    tasks: &mut tasks,
                    phase: &mut phase,
                    setpoints: &setpoints,
                };
                fleet.hand_over(t, &now, &sets, o, &mut report)?;
                while *next <= t {
                    *next += s.replan_s;
                }
            }
        }
        // Watches capture nothing: their drones get an empty plan.
        let plan = match &mode {
            Mode::Routes(plan) => *plan,
            Mode::Watch { .. } => &no_plan,
        };
        let mut states: Vec<Option<State>> = vec![None; n];
        for k in 0..n {
            if phase[k] == Phase::Failed {
                continue;
            }
            let body = &world.bodies[drones[k].0];
            // What the drone knows: its pose as the navigation filter estimates it.
            let yaw_error = DQuat::from_rotation_z(disturbances.heading_error(k));
            let state = State {
                position: body.translation() + disturbances.position_error(k),
                velocity: body.linvel(),
                attitude: DMat3::from_quat(yaw_error * *body.rotation()),
                rate: body.rotation().inverse() * body.angvel(),
            };
            truth[k] = Some(Truth {
                position: body.translation(),
                velocity: body.linvel(),
                heading_error: disturbances.heading_error(k),
            });
            let yaw_now = {
                let x = state.attitude.col(0);
                x.y.atan2(x.x)
            };
            advance(
                &tasks[k],
                &mut phase[k],
                &mut setpoints[k],
                &mut tilt[k],
                &state,
                truth[k].as_ref().expect("set above"),
                yaw_now,
                t,
                dt,
                o,
                k,
                plan,
                &now,
                &mut report,
            );
            states[k] = Some(state);
        }
        let flying: Vec<bool> = phase
            .iter()
            .map(|p| matches!(p, Phase::Task { .. }))
            .collect();
        if o.separation {
            let motion: Vec<Option<(DVec3, DVec3)>> = states
                .iter()
                .map(|x| x.map(|x| (x.position, x.velocity)))
                .collect();
            separate(
                &mut setpoints,
                &motion,
                &flying,
                &now,
                o.environment.relative_error_m(),
            );
        }
        for k in 0..n {
            airborne[k] = None;
            let Some(state) = states[k] else { continue };
            let actual = truth[k].as_ref().expect("set with the state");
            let command = if flying[k] {
                // The camera is where the drone really is, and pans by the yaw estimate.
                airborne[k] = Some((
                    actual.position,
                    setpoints[k].yaw - actual.heading_error,
                    tilt[k],
                ));
                let mut sp = setpoints[k];
                if o.gains.ki > 0.0 {
                    // Integral action, as a bias of the position setpoint: a steady wind
                    // leaves no offset.
                    integral[k] = (integral[k] + (state.position - sp.position) * dt)
                        .clamp_length_max(INTEGRAL_LIMIT_M_S);
                    sp.position -= integral[k] * (o.gains.ki / o.gains.kx);
                }
                control(v, &o.gains, &state, &sp)
            } else {
                [0.0; 4]
            };
            thrusts[k] = v.motor_step(thrusts[k], command, dt);
            energy[k] += v.power_w(thrusts[k]) * dt;
            let (f, m) = v.wrench(thrusts[k]);
            let r = *world.bodies[drones[k].0].rotation();
            // Drag acts on the airspeed; a drone on the ground is held there, out of the wind.
            let air = if flying[k] {
                disturbances.wind()
            } else {
                DVec3::ZERO
            };
            let drag = -(actual.velocity - air) * v.drag_ns_per_m;
            let b = &mut world.bodies[drones[k].0];
            b.reset_forces(true);
            b.reset_torques(true);
            b.add_force(r * DVec3::new(0.0, 0.0, f) + drag, true);
            b.add_torque(r * m, true);
            if step % sample_every == 0 {
                report.samples[k].push(Sample {
                    t,
                    position: actual.position,
                    rotation: r,
                    velocity: actual.velocity,
                    commanded: setpoints[k].position,
                    thrusts: thrusts[k],
                    energy_j: energy[k],
                    tilt: tilt[k],
                });
            }
        }
        if step % cover_every == 0 {
            let checker = Checker::new(&now);
            let mut covered: Vec<usize> = airborne
                .iter()
                .flatten()
                .flat_map(|&(p, yaw, tilt)| checker.covered(p, yaw, tilt))
                .collect();
            covered.sort_unstable();
            covered.dedup();
            report.coverage.push(CoverageSample { t, covered });
        }
        world.step();
        disturbances.step(dt);
        for pair in world.narrow_phase.contact_pairs() {
            if !pair.has_any_active_contact() {
                continue;
            }
            for (k, d) in drones.iter().enumerate() {
                let other = if pair.collider1 == d.1 {
                    pair.collider2
                } else if pair.collider2 == d.1 {
                    pair.collider1
                } else {
                    continue;
                };
                if other == ground_collider {
                    continue;
                }
                let what = name_of(other);
                if touching.insert((k, what.clone())) {
                    report.collisions.push((k, what.clone()));
                    let p = world.bodies[d.0].translation();
                    report.events.push(Event {
                        t,
                        drone: Some(k),
                        kind: "collision",
                        text: format!(
                            "d{} hit {what} at ({:.1}, {:.1}, {:.1})",
                            k + 1,
                            p.x,
                            p.y,
                            p.z
                        ),
                    });
                }
            }
        }
        report.duration_s = t;
        if step % (o.rate_hz.round().max(1.0) as u64) == 0 {
            progress(Progress {
                t,
                captures: report.captures.len(),
                viewpoints: match &mode {
                    Mode::Routes(plan) => plan.cameras.len(),
                    Mode::Watch { .. } => report
                        .replans
                        .last()
                        .map_or(0, |r| r.assigned.iter().flatten().count()),
                },
                covered: report.coverage.last().map_or(0, |c| c.covered.len()),
            });
        }
        let watching = matches!(mode, Mode::Watch { ended: false, .. });
        if !watching
            && phase
                .iter()
                .all(|p| matches!(p, Phase::Done | Phase::Failed))
        {
            report.completed = true;
            break;
        }
    }
    report.energy_j = energy;
    report
        .events
        .sort_by(|a, b| a.t.total_cmp(&b.t).then(a.drone.cmp(&b.drone)));
    Ok(report)
}

/// A thin box along `a → b` from `z0` to `z1` (10 cm thick), static or on `body`.
fn world_wall(
    world: &mut PhysicsWorld,
    a: glam::DVec2,
    b: glam::DVec2,
    z0: f64,
    z1: f64,
    body: Option<RigidBodyHandle>,
) -> ColliderHandle {
    let d = b - a;
    let centre = ((a + b) * 0.5).extend((z0 + z1) * 0.5);
    let yaw = d.y.atan2(d.x);
    let collider = ColliderBuilder::cuboid(d.length() * 0.5, 0.05, (z1 - z0).max(1e-3) * 0.5)
        .translation(centre)
        .rotation(Vector::Z * yaw);
    world.insert_collider(collider, body)
}

/// Move drone `k`'s mission on by one step: pick the setpoint, detect arrival, capture.
#[allow(clippy::too_many_arguments)]
fn advance(
    tasks: &[Task],
    phase: &mut Phase,
    sp: &mut Setpoint,
    tilt: &mut f64,
    state: &State,
    actual: &Truth,
    yaw_now: f64,
    t: f64,
    dt: f64,
    o: &SimOptions,
    k: usize,
    plan: &Plan,
    now: &Scenario,
    report: &mut SimReport,
) {
    let event = |report: &mut SimReport, kind: &'static str, text: String| {
        report.events.push(Event {
            t,
            drone: Some(k),
            kind,
            text,
        })
    };
    loop {
        match *phase {
            Phase::Done | Phase::Failed => return,
            Phase::Ready => {
                if tasks.iter().all(|x| *x == Task::Land) {
                    *phase = Phase::Done;
                    return;
                }
                event(report, "takeoff", format!("d{} takes off", k + 1));
                *phase = Phase::Task {
                    i: 0,
                    since: t,
                    leg: 0,
                };
            }
            Phase::Task { i, since, leg } => {
                let Some(task) = tasks.get(i) else {
                    *phase = Phase::Done;
                    return;
                };
                let next = Phase::Task {
                    i: i + 1,
                    since: t,
                    leg: 0,
                };
                match task {
                    Task::Fly(points) => {
                        let goal = points[leg];
                        // Back onto the path between its points, which is what was checked
                        // clear: keeping flying drones apart may have set the setpoint aside
                        // for a step, and the way on from there is not.
                        if leg > 0 {
                            let on_path = closest_on_segment(points[leg - 1], goal, sp.position);
                            if on_path.distance(sp.position) > ON_PATH_M {
                                sp.position = on_path;
                            }
                        }
                        // In wind, the setpoint waits for a drone that lags it (a headwind
                        // beyond what the tilt can hold), so that it never cuts a corner of
                        // its path. It waits without feed-forward, which would otherwise hold
                        // the drone where it is, short of the setpoint.
                        if o.environment.windy() && state.position.distance(sp.position) > MAX_LAG_M
                        {
                            sp.velocity = DVec3::ZERO;
                            return;
                        }
                        if !approach(sp, goal, o.speed_mps, dt) {
                            return;
                        }
                        if leg + 1 < points.len() {
                            *phase = Phase::Task {
                                i,
                                since,
                                leg: leg + 1,
                            };
                            return;
                        }
                        let settled =
                            state.position.distance(goal) < 0.05 && state.velocity.length() < 0.1;
                        if !settled {
                            return;
                        }
                        *phase = next;
                    }
                    Task::Capture {
                        camera,
                        yaw,
                        tilt: want,
                        dwell_s,
                    } => {
                        // Turn the setpoint at the yaw rate, the gimbal at once.
                        let turn = argus_core::geometry::normalize_signed(yaw - sp.yaw);
                        sp.yaw += turn.clamp(-o.yaw_rate * dt, o.yaw_rate * dt);
                        *tilt = *want;
                        let aligned = argus_core::geometry::normalize_signed(yaw_now - yaw).abs()
                            < 1f64.to_radians()
                            && state.position.distance(sp.position) < 0.05
                            && state.velocity.length() < 0.1;
                        if leg == 0 {
                            if !aligned {
                                return;
                            }
                            event(
                                report,
                                "arrive",
                                format!("d{} at {}", k + 1, plan.cameras[*camera].id),
                            );
                            *phase = Phase::Task {
                                i,
                                since: t,
                                leg: 1,
                            };
                            return;
                        }
                        if t - since < *dwell_s {
                            return;
                        }
                        let cam = &plan.cameras[*camera];
                        let planned_position = cam.position.with_altitude(o.altitude);
                        let scenario = now;
                        let checker = Checker::new(now);
                        let planned: Vec<usize> = cam
                            .covers
                            .iter()
                            .filter_map(|id| scenario.target_index(id))
                            .collect();
                        // The stabilised gimbal holds the planned pan and tilt; the body's yaw only
                        // has to bring it within the gimbal's pan range.
                        let covered =
                            checker.covered(actual.position, *yaw - actual.heading_error, *tilt);
                        let kept = planned.iter().filter(|x| covered.contains(x)).count();
                        event(
                            report,
                            "capture",
                            format!(
                                "d{} captures at {}: {kept} of its {} targets, {} in all",
                                k + 1,
                                cam.id,
                                planned.len(),
                                covered.len()
                            ),
                        );
                        report.captures.push(Capture {
                            drone: k,
                            camera: *camera,
                            t,
                            position_error_m: actual.position.distance(planned_position),
                            covered,
                            planned,
                        });
                        *phase = next;
                    }
                    Task::Track(w) => {
                        // Slide the setpoint towards where the watch wants it at cruise
                        // speed; turn at the yaw rate; the gimbal at once.
                        let (want, yaw) = w.follow(now);
                        approach(sp, want, o.speed_mps, dt);
                        let turn = argus_core::geometry::normalize_signed(yaw - sp.yaw);
                        sp.yaw += turn.clamp(-o.yaw_rate * dt, o.yaw_rate * dt);
                        *tilt = w.tilt;
                        if leg == 0
                            && argus_core::geometry::normalize_signed(yaw_now - yaw).abs()
                                < 2f64.to_radians()
                            && state.position.distance(want) < 0.25
                        {
                            event(report, "arrive", format!("d{} at its configuration", k + 1));
                            *phase = Phase::Task { i, since, leg: 1 };
                        }
                        return;
                    }
                    Task::Land => {
                        let ground = o.pads().of(k) + DVec3::Z * o.vehicle.radius_m;
                        if leg == 0 {
                            sp.position = state.position.truncate().extend(sp.position.z);
                            *phase = Phase::Task { i, since, leg: 1 };
                            return;
                        }
                        // Touch-down is sensed (the ground stops the descent), not estimated:
                        // the motors stop however far the estimate has drifted, and however the
                        // wind slides the drone along the ground.
                        if actual.position.z < ground.z + 0.05 && actual.velocity.z.abs() < 0.1 {
                            event(report, "land", format!("d{} lands", k + 1));
                            *phase = Phase::Done;
                            return;
                        }
                        if leg == 1 {
                            if approach(sp, ground, LANDING_MPS, dt) {
                                *phase = Phase::Task { i, since, leg: 2 };
                            }
                            return;
                        }
                        // At the estimated ground and not down yet, the estimate reads high:
                        // descend on until the ground is felt, as a land detector does.
                        sp.velocity = DVec3::NEG_Z * LANDING_MPS;
                        sp.position += sp.velocity * dt;
                        return;
                    }
                }
            }
        }
    }
}
