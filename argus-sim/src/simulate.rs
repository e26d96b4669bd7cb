//! The simulation: one rapier3d rigid body per drone, rotor thrusts from the controller at
//! every physics step, static colliders for obstacles and targets (kinematic ones for moving
//! targets), captures and what is covered now checked with the coverage predicate from the
//! actual simulated pose.

use crate::airspace::{Airspace, FENCE_MARGIN_M};
use crate::checker::Checker;
use crate::controller::{control, Setpoint, State};
use crate::disturbance::DisturbanceObserver;
use crate::drone::{advance, en_route, in_transit, landing, motors_on, Moment, Phase, Truth};
use crate::environment::Disturbances;
use crate::error::MissionError;
use crate::fleet::Fleet;
use crate::mission::{homeward, Task};
use crate::options::SimOptions;
use crate::predict::Observer;
use crate::refine::{refine_all, REFINE_MARGIN, REFINE_S};
use crate::report::{CoverageSample, Event, EventKind, Progress, SimReport};
use crate::setpoint::{separate, Margin, KEEP_OUT_M};
use crate::surveil::{Surveillance, LEAD_S};
use crate::watch::Watch;
use crate::world::World;
use argus_core::file::Plan;
use argus_core::geometry::normalize_signed;
use argus_core::Scenario;
use glam::{DMat3, DQuat, DVec3};
use std::collections::BTreeSet;

/// A drone is clear of the ground, for its disturbance observer, this far above it, m.
const AIRBORNE_M: f64 = 0.5;

/// A landing drone whose pad another drone stands too near comes down this much farther
/// from the standing drones than the separation layer's keep-out, m ([`Run::touchdown`]).
const TOUCHDOWN_MARGIN_M: f64 = 0.2;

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

/// [`simulate`], calling `progress` once per simulated second.
pub fn simulate_with_progress(
    scenario: &Scenario,
    plan: &Plan,
    o: &SimOptions,
    progress: impl FnMut(Progress),
) -> Result<SimReport, MissionError> {
    let tasks = o.missions(scenario, plan)?;
    run(scenario, tasks, Mode::Routes(plan), o, progress)
}

/// Watch `scenario`'s moving targets with `drones` drones: replan every
/// [`Surveillance::replan_s`] on the scene predicted from what the fleet has seen, pair drones
/// with configurations for the coverage they deliver ([`crate::surveil::assign_views`]), track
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
/// assert!(r.completed && r.safe());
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

impl<'a> Mode<'a> {
    /// The plan whose routes are flown; none while watching.
    fn plan(&self) -> Option<&'a Plan> {
        match self {
            Mode::Routes(plan) => Some(plan),
            Mode::Watch { .. } => None,
        }
    }
}

fn run(
    scenario: &Scenario,
    tasks: Vec<Vec<Task>>,
    mut mode: Mode<'_>,
    o: &SimOptions,
    mut progress: impl FnMut(Progress),
) -> Result<SimReport, MissionError> {
    o.pads()
        .check(scenario, tasks.len(), o.environment.clearance_m())?;
    let mut run = Run::new(scenario, tasks, mode.plan(), o);
    let steps = (o.duration_s * o.rate_hz).ceil() as u64;
    let sample_every = (o.rate_hz / o.sample_hz).round().max(1.0) as u64;
    let cover_every = (o.rate_hz / o.coverage_hz).round().max(1.0) as u64;
    let progress_every = o.rate_hz.round().max(1.0) as u64;
    // Watches capture nothing: their drones get an empty plan.
    let no_plan = Plan::new(scenario, "");
    for step in 0..=steps {
        let t = step as f64 * run.dt;
        if scenario.moving() {
            scenario.place_targets(t, &mut run.now.targets);
            if let Some((base, now)) = &mut run.solid {
                base.place_targets(t, &mut now.targets);
            }
            run.world.move_targets(scenario, t);
        }
        run.fail_drones(t, &mut mode)?;
        if let Mode::Watch { s, next, ended } = &mut mode {
            // The fleet sees the targets as often as it samples its coverage.
            if step % cover_every == 0 {
                run.observer.observe(t, &run.now);
            }
            run.watch(t, s, next, ended)?;
        }
        let (states, truth) = run.advance_all(t, mode.plan().unwrap_or(&no_plan));
        let airborne = run.fly(step % sample_every == 0, t, &states, &truth);
        run.log_breaches(t, &truth);
        if step % cover_every == 0 {
            run.cover(t, &airborne);
        }
        run.world.step();
        run.disturbances.step(run.dt);
        run.log_collisions(t);
        run.report.duration_s = t;
        if step % progress_every == 0 {
            progress(run.progress(t, &mode));
        }
        let watching = matches!(mode, Mode::Watch { ended: false, .. });
        if !watching
            && run
                .phase
                .iter()
                .all(|p| matches!(p, Phase::Done | Phase::Failed))
        {
            run.report.completed = true;
            break;
        }
    }
    let mut report = run.report;
    report.energy_j = run.energy;
    report
        .events
        .sort_by(|a, b| a.t.total_cmp(&b.t).then(a.drone.cmp(&b.drone)));
    Ok(report)
}

/// A run in progress: the world, every drone's mission state and controller memory, and the
/// report so far.
struct Run<'a> {
    scenario: &'a Scenario,
    o: &'a SimOptions,
    /// The vehicle as its controller flies it at the options' cruise speed
    /// ([`crate::Vehicle::cruising`]).
    cruising: crate::Vehicle,
    /// The physics step, s.
    dt: f64,
    world: World,
    disturbances: Disturbances,
    /// The scene now: targets where they are, no pose tolerance (shots are checked from the
    /// actual poses by the exact predicate: the tolerance was the planner's margin for the
    /// error the flight itself now supplies).
    now: Scenario,
    /// The scene as a drone flying on its estimate must keep clear of it: every obstacle and
    /// target raised by the estimate's vertical error bound
    /// ([`crate::Environment::vertical_error_bound_m`]), as the base the targets are placed
    /// from and as the scene now. Every decision (replans, moves, giving way) is taken on it,
    /// every shot checked on [`Run::now`]; `None` with a perfect vertical estimate.
    solid: Option<(Scenario, Scenario)>,
    /// Per drone: its tasks, what it does now, its setpoint, gimbal tilt, rotor thrusts (N),
    /// energy spent (J) and the disturbance it estimates.
    tasks: Vec<Vec<Task>>,
    phase: Vec<Phase>,
    setpoints: Vec<Setpoint>,
    tilt: Vec<f64>,
    thrusts: Vec<[f64; 4]>,
    energy: Vec<f64>,
    disturbance: Vec<DisturbanceObserver>,
    /// Where each braking drone began to brake (see [`separate`]).
    held: Vec<Option<DVec3>>,
    /// What each drone has touched already (a contact is logged once).
    touching: BTreeSet<(usize, String)>,
    /// The box the drones must stay in.
    airspace: Airspace,
    /// Per drone, whether it is outside the airspace now (a breach is logged once per
    /// excursion).
    outside: Vec<bool>,
    /// Watching: what the fleet has seen of the targets' motion.
    observer: Observer,
    /// Watching: when the tracking drones next search for better poses ([`crate::refine`]), s.
    next_refine: f64,
    /// Watching: where each drone in transit looks ([`refine_all`]): pan and tilt, radians.
    looks: Vec<Option<(f64, f64)>>,
    /// Where each landing drone comes down ([`Run::touchdown`]).
    touchdown: Vec<Option<DVec3>>,
    report: SimReport,
}

impl<'a> Run<'a> {
    fn new(
        scenario: &'a Scenario,
        tasks: Vec<Vec<Task>>,
        plan: Option<&Plan>,
        o: &'a SimOptions,
    ) -> Self {
        let n = tasks.len();
        let on_pad = |k: usize| o.pads().of(k) + DVec3::Z * o.vehicle.radius_m;
        let airspace = Airspace::of(scenario, plan, &tasks, o);
        Run {
            scenario,
            o,
            cruising: o.vehicle.cruising(o.speed_mps),
            dt: 1.0 / o.rate_hz,
            world: World::new(scenario, o, n),
            disturbances: Disturbances::new(o.environment, n),
            now: scenario.with_tolerance(argus_core::model::PoseTolerance::default()),
            solid: raised(scenario, o.environment.vertical_error_bound_m()).map(|base| {
                let now = base.with_tolerance(argus_core::model::PoseTolerance::default());
                (base, now)
            }),
            tasks,
            phase: vec![Phase::Ready; n],
            setpoints: (0..n)
                .map(|k| Setpoint {
                    position: on_pad(k),
                    velocity: DVec3::ZERO,
                    yaw: 0.0,
                })
                .collect(),
            tilt: vec![0.0; n],
            thrusts: vec![[0.0; 4]; n],
            energy: vec![0.0; n],
            disturbance: vec![DisturbanceObserver::default(); n],
            held: vec![None; n],
            touching: BTreeSet::new(),
            airspace,
            outside: vec![false; n],
            observer: Observer::default(),
            next_refine: 0.0,
            looks: vec![None; n],
            touchdown: vec![None; n],
            report: SimReport {
                samples: vec![Vec::new(); n],
                energy_j: vec![0.0; n],
                targets: scenario.targets.len(),
                ..Default::default()
            },
        }
    }

    fn drones(&self) -> usize {
        self.tasks.len()
    }

    /// Each drone's speed now, m/s (0 for a failed one, whose body is gone).
    fn speeds(&self) -> Vec<f64> {
        (0..self.drones())
            .map(|k| match self.phase[k] {
                Phase::Failed => 0.0,
                _ => self.world.drone(k).linvel().length(),
            })
            .collect()
    }

    /// Remove the drones whose failure time has come; the others take over their work.
    fn fail_drones(&mut self, t: f64, mode: &mut Mode<'_>) -> Result<(), MissionError> {
        for &(k, at) in &self.o.failures {
            if k >= self.drones() || t < at || matches!(self.phase[k], Phase::Failed | Phase::Done)
            {
                continue;
            }
            let speeds = self.speeds();
            self.world.remove(k);
            match mode {
                Mode::Routes(plan) => {
                    let mut fleet = Fleet {
                        tasks: &mut self.tasks,
                        phase: &mut self.phase,
                        setpoints: &self.setpoints,
                        speeds: &speeds,
                    };
                    fleet.fail(k, t, self.scenario, plan, self.o, &mut self.report)?;
                }
                Mode::Watch { next, .. } => {
                    self.phase[k] = Phase::Failed;
                    self.report.events.push(Event {
                        t,
                        drone: Some(k),
                        kind: EventKind::Failure,
                        text: format!("d{} fails; its targets are handed over", k + 1),
                    });
                    *next = t;
                }
            }
        }
        Ok(())
    }

    /// Watching: send every drone home when the watch is over, else replan when one is due.
    fn watch(
        &mut self,
        t: f64,
        s: &Surveillance<'_>,
        next: &mut f64,
        ended: &mut bool,
    ) -> Result<(), MissionError> {
        let n = self.drones();
        if !*ended && t >= s.until_s {
            *ended = true;
            for k in 0..n {
                if matches!(self.phase[k], Phase::Task { .. }) {
                    let home = self.o.pads().of(k);
                    let from = self.setpoints[k].position;
                    let clearance = self.o.environment.clearance_m();
                    let seen = decided_on(&self.solid, &self.now);
                    self.tasks[k] = homeward(seen, from, home, self.o.altitude, (k, n), clearance)?;
                    self.phase[k] = Phase::Task {
                        i: 0,
                        since: t,
                        leg: 0,
                    };
                }
            }
            self.report.events.push(Event {
                t,
                drone: None,
                kind: EventKind::Replan,
                text: format!("watch over after {:.1} s: every drone flies home", t),
            });
        } else if !*ended && t >= *next {
            // Plan for where the targets will be once a drone sent now is there, as their
            // observed motion predicts.
            let seen = self.observer.last_seen().unwrap_or(t);
            let solid = decided_on(&self.solid, &self.now);
            let ahead = self.observer.predicted(solid, t - seen + LEAD_S);
            let sets = (s.planner)(&ahead).map_err(|e| MissionError::Replan {
                t,
                message: e.to_string(),
            })?;
            let speeds = self.speeds();
            let mut fleet = Fleet {
                tasks: &mut self.tasks,
                phase: &mut self.phase,
                setpoints: &self.setpoints,
                speeds: &speeds,
            };
            fleet.hand_over(t, &ahead, t + LEAD_S, &sets, self.o, &mut self.report)?;
            if let Some(r) = self.report.replans.last_mut() {
                r.predicted = self.observer.motions().to_vec();
            }
            while *next <= t {
                *next += s.replan_s;
            }
        }
        if !*ended && t >= self.next_refine {
            self.refine(t);
            while self.next_refine <= t {
                self.next_refine += REFINE_S;
            }
        }
        Ok(())
    }

    /// The fleet's local search ([`refine_all`]) for where the targets will be in
    /// [`REFINE_S`]: every tracking drone's watch moved to a pose near it and every drone in
    /// transit pointed ([`Run::looks`]), together for the targets they cover.
    fn refine(&mut self, t: f64) {
        let seen = self.observer.last_seen().unwrap_or(t);
        let solid = decided_on(&self.solid, &self.now);
        let mut ahead = self.observer.predicted(solid, t - seen + REFINE_S);
        ahead.camera = REFINE_MARGIN.narrow(&ahead.camera);
        // The drones in transit, from where they will be.
        let transit: Vec<usize> = (0..self.drones())
            .filter(|&k| in_transit(&self.phase[k], &self.tasks[k]))
            .collect();
        let transits: Vec<DVec3> = transit
            .iter()
            .map(|&k| self.setpoints[k].position + self.setpoints[k].velocity * REFINE_S)
            .collect();
        // The watches held now (a failed or landed drone watches nothing).
        let mut held: Vec<&mut Watch> = self
            .tasks
            .iter_mut()
            .zip(&self.phase)
            .filter_map(|(tasks, phase)| match phase {
                Phase::Task { i, .. } => match tasks.get_mut(*i) {
                    Some(Task::Track(w)) => Some(w.as_mut()),
                    _ => None,
                },
                _ => None,
            })
            .collect();
        let reach = self.o.speed_mps * REFINE_S;
        let looks = refine_all(
            &Checker::new(&ahead),
            &mut held,
            &transits,
            reach,
            t + REFINE_S,
        );
        self.looks.fill(None);
        for (k, l) in transit.into_iter().zip(looks) {
            self.looks[k] = l;
        }
    }

    /// Where drone `k` comes down if it lands now, the drones in `standing` on the ground:
    /// its pad, or, once one of them stands within the separation layer's keep-out of it,
    /// the nearest place [`TOUCHDOWN_MARGIN_M`] farther from them
    /// ([`crate::mission::Pads::touchdown`]). Kept while it lands until one stands within
    /// the keep-out of it, as the estimates wander.
    fn touchdown(&mut self, k: usize, standing: &[Option<DVec3>]) -> DVec3 {
        let pads = self.o.pads();
        if !landing(&self.phase[k], &self.tasks[k]) {
            self.touchdown[k] = None;
            return pads.of(k);
        }
        let others: Vec<DVec3> = (0..standing.len())
            .filter(|&j| j != k)
            .filter_map(|j| standing[j])
            .collect();
        let keep_out = KEEP_OUT_M + self.o.environment.relative_error_m();
        let taken = |p: DVec3| {
            others
                .iter()
                .any(|s| s.truncate().distance(p.truncate()) < keep_out)
        };
        match self.touchdown[k] {
            Some(p) if !taken(p) => p,
            _ => {
                let scene = decided_on(&self.solid, &self.now);
                let clearance = self.o.environment.clearance_m();
                let p = pads.touchdown(k, &others, keep_out + TOUCHDOWN_MARGIN_M, scene, clearance);
                self.touchdown[k] = Some(p);
                p
            }
        }
    }

    /// Every drone's estimate and true state now, its mission moved on by one step.
    fn advance_all(&mut self, t: f64, plan: &Plan) -> (Vec<Option<State>>, Vec<Option<Truth>>) {
        let n = self.drones();
        let mut states: Vec<Option<State>> = vec![None; n];
        let mut truth: Vec<Option<Truth>> = vec![None; n];
        // Where the drones standing on the ground are, by their estimates.
        let standing: Vec<Option<DVec3>> = (0..n)
            .map(|j| {
                (self.phase[j] != Phase::Failed && !motors_on(&self.phase[j], &self.tasks[j])).then(
                    || self.world.drone(j).translation() + self.disturbances.position_error(j),
                )
            })
            .collect();
        for k in 0..n {
            if self.phase[k] == Phase::Failed {
                continue;
            }
            let touchdown = self.touchdown(k, &standing);
            let body = self.world.drone(k);
            // What the drone knows: its pose as the navigation filter estimates it.
            let heading_error = self.disturbances.heading_error(k);
            let yaw_error = DQuat::from_rotation_z(heading_error);
            let state = State {
                position: body.translation() + self.disturbances.position_error(k),
                velocity: body.linvel(),
                attitude: DMat3::from_quat(yaw_error * *body.rotation()),
                rate: body.rotation().inverse() * body.angvel(),
            };
            let actual = Truth {
                position: body.translation(),
                velocity: body.linvel(),
                heading_error,
            };
            let yaw_now = {
                let x = state.attitude.col(0);
                x.y.atan2(x.x)
            };
            let moment = Moment {
                t,
                dt: self.dt,
                k,
                state: &state,
                actual: &actual,
                yaw_now,
                o: self.o,
                plan,
                now: decided_on(&self.solid, &self.now),
                energy_j: self.energy[k],
                touchdown,
            };
            advance(
                &mut self.tasks[k],
                &mut self.phase[k],
                &mut self.setpoints[k],
                &mut self.tilt[k],
                &moment,
                &mut self.report,
            );
            // A drone in transit turns its camera to where it looks, at the yaw rate.
            let transit = in_transit(&self.phase[k], &self.tasks[k]);
            if let Some((pan, tilt)) = self.looks[k].filter(|_| transit) {
                let sp = &mut self.setpoints[k];
                let turn = normalize_signed(pan - sp.yaw);
                let most = self.o.yaw_rate * self.dt;
                sp.yaw = normalize_signed(sp.yaw + turn.clamp(-most, most));
                self.tilt[k] = tilt;
            }
            states[k] = Some(state);
            truth[k] = Some(actual);
        }
        (states, truth)
    }

    /// Keep the flying drones apart, then run each one's controller, motors and forces for
    /// the step; sample the state when `sample`. Returns the flying drones' camera poses:
    /// (position, pan, tilt).
    fn fly(
        &mut self,
        sample: bool,
        t: f64,
        states: &[Option<State>],
        truth: &[Option<Truth>],
    ) -> Vec<Option<(DVec3, f64, f64)>> {
        let (o, v, dt) = (self.o, &self.o.vehicle, self.dt);
        let flying: Vec<bool> = self
            .phase
            .iter()
            .zip(&self.tasks)
            .map(|(p, tasks)| motors_on(p, tasks))
            .collect();
        if o.separation {
            let motion: Vec<Option<(DVec3, DVec3)>> = states
                .iter()
                .map(|x| x.map(|x| (x.position, x.velocity)))
                .collect();
            separate(
                &mut self.setpoints,
                &motion,
                &flying,
                decided_on(&self.solid, &self.now),
                Margin {
                    horizontal_m: o.environment.relative_error_m(),
                    vertical_m: o.environment.vertical_relative_error_m(),
                },
                self.airspace.max.z - FENCE_MARGIN_M,
                &mut self.held,
            );
        }
        let mut airborne = vec![None; self.drones()];
        for k in 0..self.drones() {
            let (Some(state), Some(actual)) = (states[k], truth[k]) else {
                continue;
            };
            let command = if flying[k] {
                // The camera is where the drone really is, and pans by the yaw estimate.
                airborne[k] = Some((
                    actual.position,
                    self.setpoints[k].yaw - actual.heading_error,
                    self.tilt[k],
                ));
                let mut sp = self.setpoints[k];
                if o.gains.observer_tau_s > 0.0 {
                    // Cancel the disturbance observed, as a bias of the position setpoint (the
                    // position loop's force is `m·kx` per metre).
                    // It learns only while the drone is clear of the ground and not landing:
                    // the ground's push on a drone that touches it is no wind, and cancelling
                    // it slid one along the ground into a kiosk. Landing, it keeps cancelling
                    // the wind it learnt aloft.
                    let d = &mut self.disturbance[k];
                    let aloft = actual.position.z > v.radius_m + AIRBORNE_M
                        && !landing(&self.phase[k], &self.tasks[k]);
                    if aloft {
                        d.observe(state.velocity, v.mass_kg, dt, o.gains.observer_tau_s);
                    }
                    sp.position -= d.force() / (v.mass_kg * o.gains.kx);
                }
                control(&self.cruising, &o.gains, &state, &sp)
            } else {
                // On the ground the observer starts afresh for the next take-off.
                self.disturbance[k].reset();
                [0.0; 4]
            };
            self.thrusts[k] = v.motor_step(self.thrusts[k], command, dt);
            self.energy[k] += v.power_w(self.thrusts[k]) * dt;
            let (f, m) = v.wrench(self.thrusts[k]);
            if flying[k] {
                // What the drone knows of the step: its velocity and its thrust, along its
                // attitude as estimated.
                self.disturbance[k]
                    .pushed(state.velocity, state.attitude * DVec3::new(0.0, 0.0, f));
            }
            self.world.stand(k, !flying[k]);
            let r = *self.world.drone(k).rotation();
            // Drag acts on the airspeed; a drone on the ground is held there, out of the wind.
            let air = if flying[k] {
                self.disturbances.wind()
            } else {
                DVec3::ZERO
            };
            let drag = -(actual.velocity - air) * v.drag_ns_per_m;
            self.world
                .push(k, r * DVec3::new(0.0, 0.0, f) + drag, r * m);
            if sample {
                self.report.samples[k].push(crate::report::Sample {
                    t,
                    position: actual.position,
                    rotation: r,
                    velocity: actual.velocity,
                    commanded: self.setpoints[k].position,
                    thrusts: self.thrusts[k],
                    energy_j: self.energy[k],
                    tilt: self.tilt[k],
                });
            }
        }
        airborne
    }

    /// What the flying cameras cover now, by the predicate from their actual poses.
    fn cover(&mut self, t: f64, airborne: &[Option<(DVec3, f64, f64)>]) {
        let checker = Checker::new(&self.now);
        let mut covered: Vec<usize> = airborne
            .iter()
            .flatten()
            .flat_map(|&(p, yaw, tilt)| checker.covered(p, yaw, tilt))
            .collect();
        covered.sort_unstable();
        covered.dedup();
        self.report.coverage.push(CoverageSample { t, covered });
        let transit = (0..self.drones())
            .filter(|&k| {
                let at = self.setpoints[k].position;
                airborne[k].is_some() && en_route(&self.phase[k], &self.tasks[k], at, &self.now)
            })
            .count();
        let flying = airborne.iter().flatten().count();
        self.report.flying.push((flying, transit));
    }

    /// Log every new contact of a drone with something other than the ground.
    fn log_collisions(&mut self, t: f64) {
        for c in self.world.contacts() {
            if self.touching.insert((c.drone, c.what.clone())) {
                self.report.collisions.push((c.drone, c.what.clone()));
                let p = c.at;
                self.report.events.push(Event {
                    t,
                    drone: Some(c.drone),
                    kind: EventKind::Collision,
                    text: format!(
                        "d{} hit {} at ({:.1}, {:.1}, {:.1})",
                        c.drone + 1,
                        c.what,
                        p.x,
                        p.y,
                        p.z
                    ),
                });
            }
        }
    }

    /// Log every drone that has just left the airspace (by where it really is).
    fn log_breaches(&mut self, t: f64, truth: &[Option<Truth>]) {
        for (k, actual) in truth.iter().enumerate() {
            let Some(p) = actual.map(|a| a.position) else {
                continue;
            };
            let out = !self.airspace.contains(p);
            if out && !self.outside[k] {
                self.report.breaches.push((k, t));
                self.report.events.push(Event {
                    t,
                    drone: Some(k),
                    kind: EventKind::Fence,
                    text: format!(
                        "d{} left the airspace at ({:.1}, {:.1}, {:.1})",
                        k + 1,
                        p.x,
                        p.y,
                        p.z
                    ),
                });
            }
            self.outside[k] = out;
        }
    }

    fn progress(&self, t: f64, mode: &Mode<'_>) -> Progress {
        Progress {
            t,
            captures: self.report.captures.len(),
            viewpoints: match mode {
                Mode::Routes(plan) => plan.cameras.len(),
                Mode::Watch { .. } => self
                    .report
                    .replans
                    .last()
                    .map_or(0, |r| r.assigned.iter().flatten().count()),
            },
            covered: self.report.coverage.last().map_or(0, |c| c.covered.len()),
        }
    }
}

/// The scene a flight's decisions are taken on: the raised one (`Run::solid`), else `now`.
fn decided_on<'s>(solid: &'s Option<(Scenario, Scenario)>, now: &'s Scenario) -> &'s Scenario {
    solid.as_ref().map_or(now, |(_, raised)| raised)
}

/// `scenario` with every obstacle of bounded height and every target raised by `by` metres
/// (a drone whose altitude estimate may read `by` too high keeps clear of them so); `None`
/// for `by` = 0.
fn raised(scenario: &Scenario, by: f64) -> Option<Scenario> {
    (by > 0.0).then(|| {
        let mut s = scenario.clone();
        for o in &mut s.obstacles {
            o.height = o.height.map(|h| h + by);
        }
        for t in &mut s.targets {
            t.height = t.height.map(|h| h + by);
        }
        s
    })
}
