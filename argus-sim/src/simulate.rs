//! The simulation: one rapier3d rigid body per drone, rotor thrusts from the controller at
//! every physics step, static colliders for obstacles and targets, captures checked with the
//! coverage predicate from the actual simulated pose.

use crate::controller::{control, Gains, Setpoint, State};
use crate::mission::{cameras_in, missions, pad, Leg, MissionError, Task};
use crate::vehicle::Vehicle;
use argus_3d::{Coverage3, Pose3};
use argus_core::file::Plan;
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
    /// Take-off point (drone k's pad is `k · 1.5 m` east of it).
    pub depot: DVec3,
    /// Drones to remove during the run: (drone index, time in s). The others take over its
    /// viewpoints not yet captured.
    pub failures: Vec<(usize, f64)>,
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
        }
    }
}

/// A mission event.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Simulated time, s.
    pub t: f64,
    /// Drone index.
    pub drone: usize,
    /// `takeoff`, `arrive`, `capture`, `land`, `collision`, `failure`, `reroute`.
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

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq)]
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
enum Phase {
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
enum Checker<'s> {
    Flat(Coverage<'s>),
    Solid(Coverage3<'s>),
}

impl Checker<'_> {
    fn scenario(&self) -> &Scenario {
        match self {
            Checker::Flat(c) => c.scenario(),
            Checker::Solid(c) => c.scenario(),
        }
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
    /// Viewpoints of the plan.
    pub viewpoints: usize,
}

/// [`simulate`], calling `progress` once per simulated second.
pub fn simulate_with_progress(
    scenario: &Scenario,
    plan: &Plan,
    o: &SimOptions,
    mut progress: impl FnMut(Progress),
) -> Result<SimReport, MissionError> {
    let mut tasks = missions(scenario, plan, o.depot, o.altitude, o.dwell_s)?;
    let checker = if scenario.is_3d() {
        Checker::Solid(Coverage3::new(scenario))
    } else {
        Checker::Flat(Coverage::new(scenario))
    };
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
                world_wall(&mut world, e.a, e.b, 0.0, h),
                format!("obstacle {}", o.id),
            ));
        }
    }
    for t in &scenario.targets {
        if let Some(h) = t.height {
            let handle = world_wall(&mut world, t.a, t.b, t.base, t.base + h);
            names.push((handle, format!("target {}", t.id)));
        }
    }
    let drones: Vec<(RigidBodyHandle, ColliderHandle)> = (0..tasks.len())
        .map(|k| {
            let body = RigidBodyBuilder::dynamic()
                .translation(pad(o.depot, k) + DVec3::Z * v.radius_m)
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
    let n = drones.len();
    let mut phase = vec![Phase::Ready; n];
    let mut thrusts = vec![[0.0; 4]; n];
    let mut energy = vec![0.0; n];
    let mut setpoints: Vec<Setpoint> = (0..n)
        .map(|k| Setpoint {
            position: pad(o.depot, k) + DVec3::Z * v.radius_m,
            velocity: DVec3::ZERO,
            yaw: 0.0,
        })
        .collect();
    let mut tilt = vec![0.0; n];
    let mut report = SimReport {
        samples: vec![Vec::new(); n],
        events: Vec::new(),
        captures: Vec::new(),
        energy_j: vec![0.0; n],
        collisions: Vec::new(),
        duration_s: 0.0,
        completed: false,
    };
    let mut touching: BTreeSet<(usize, String)> = BTreeSet::new();
    let sample_every = (o.rate_hz / o.sample_hz).round().max(1.0) as u64;
    let steps = (o.duration_s * o.rate_hz).ceil() as u64;
    for step in 0..=steps {
        let t = step as f64 * dt;
        for &(k, at) in &o.failures {
            if k < n && t >= at && !matches!(phase[k], Phase::Failed | Phase::Done) {
                world.remove_body_with_colliders(drones[k].0, true);
                let mut fleet = Fleet {
                    tasks: &mut tasks,
                    phase: &mut phase,
                    setpoints: &setpoints,
                };
                fleet.fail(k, t, scenario, plan, o, &mut report)?;
            }
        }
        for k in 0..n {
            if phase[k] == Phase::Failed {
                continue;
            }
            let body = &world.bodies[drones[k].0];
            let state = State {
                position: body.translation(),
                velocity: body.linvel(),
                attitude: DMat3::from_quat(*body.rotation()),
                rate: body.rotation().inverse() * body.angvel(),
            };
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
                yaw_now,
                t,
                dt,
                o,
                k,
                plan,
                &checker,
                &mut report,
            );
            let command = if phase[k] == Phase::Done || phase[k] == Phase::Ready {
                [0.0; 4]
            } else {
                control(v, &o.gains, &state, &setpoints[k])
            };
            thrusts[k] = v.motor_step(thrusts[k], command, dt);
            energy[k] += v.power_w(thrusts[k]) * dt;
            let (f, m) = v.wrench(thrusts[k]);
            let r = *world.bodies[drones[k].0].rotation();
            let drag = -state.velocity * v.drag_ns_per_m;
            let b = &mut world.bodies[drones[k].0];
            b.reset_forces(true);
            b.reset_torques(true);
            b.add_force(r * DVec3::new(0.0, 0.0, f) + drag, true);
            b.add_torque(r * m, true);
            if step % sample_every == 0 {
                report.samples[k].push(Sample {
                    t,
                    position: state.position,
                    rotation: r,
                    velocity: state.velocity,
                    commanded: setpoints[k].position,
                    thrusts: thrusts[k],
                    energy_j: energy[k],
                    tilt: tilt[k],
                });
            }
        }
        world.step();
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
                    report.events.push(Event {
                        t,
                        drone: k,
                        kind: "collision",
                        text: format!("d{} hit {what}", k + 1),
                    });
                }
            }
        }
        report.duration_s = t;
        if step % (o.rate_hz.round().max(1.0) as u64) == 0 {
            progress(Progress {
                t,
                captures: report.captures.len(),
                viewpoints: plan.cameras.len(),
            });
        }
        if phase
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

/// The drones' task lists and phases, for re-routing when one fails.
struct Fleet<'a> {
    tasks: &'a mut [Vec<Task>],
    phase: &'a mut [Phase],
    setpoints: &'a [Setpoint],
}

impl Fleet<'_> {
    /// Remove drone `k`: each viewpoint it has not captured yet goes, in its order, to the
    /// surviving drone whose last viewpoint is nearest, appended to its route.
    fn fail(
        &mut self,
        k: usize,
        t: f64,
        scenario: &Scenario,
        plan: &Plan,
        o: &SimOptions,
        report: &mut SimReport,
    ) -> Result<(), MissionError> {
        let n = self.tasks.len();
        let leg = |j: usize| Leg {
            scenario,
            plan,
            drone: (j, n),
            home: pad(o.depot, j),
            altitude: o.altitude,
            dwell_s: o.dwell_s,
        };
        let unvisited = match self.phase[k] {
            Phase::Task { i, .. } => cameras_in(&self.tasks[k][i..]),
            Phase::Ready => cameras_in(&self.tasks[k]),
            _ => Vec::new(),
        };
        self.phase[k] = Phase::Failed;
        let names = |cs: &[usize]| {
            cs.iter()
                .map(|&c| plan.cameras[c].id.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        report.events.push(Event {
            t,
            drone: k,
            kind: "failure",
            text: format!("d{} fails; viewpoints left: {}", k + 1, names(&unvisited)),
        });
        let survivors: Vec<usize> = (0..n).filter(|&j| self.phase[j] != Phase::Failed).collect();
        if survivors.is_empty() || unvisited.is_empty() {
            return Ok(());
        }
        // Each survivor's route from where it is committed to: the viewpoint it is capturing
        // or flying to, or its setpoint.
        let mut plans: Vec<(usize, DVec3, Vec<usize>)> = survivors
            .iter()
            .map(|&j| match self.phase[j] {
                Phase::Task { i, .. } => match self.tasks[j][i] {
                    Task::Capture { camera, .. } => (
                        i + 1,
                        leg(j).position(camera),
                        cameras_in(&self.tasks[j][i + 1..]),
                    ),
                    _ => (
                        i,
                        self.setpoints[j].position,
                        cameras_in(&self.tasks[j][i..]),
                    ),
                },
                _ => (0, self.setpoints[j].position, cameras_in(&self.tasks[j])),
            })
            .collect();
        let mut extra = vec![Vec::new(); survivors.len()];
        for &c in &unvisited {
            let p = leg(0).position(c);
            let last = |s: usize| {
                plans[s]
                    .2
                    .last()
                    .map_or(plans[s].1, |&l| leg(0).position(l))
                    .distance(p)
            };
            let s = (0..survivors.len())
                .min_by(|&a, &b| last(a).total_cmp(&last(b)))
                .expect("survivors");
            plans[s].2.push(c);
            extra[s].push(c);
        }
        for (s, &j) in survivors.iter().enumerate() {
            if extra[s].is_empty() {
                continue;
            }
            let (keep, from, cameras) = &plans[s];
            let tail = leg(j).tasks(*from, cameras)?;
            match self.phase[j] {
                Phase::Task { i, .. } => {
                    self.tasks[j].truncate(*keep);
                    self.tasks[j].extend(tail);
                    if *keep == i {
                        self.phase[j] = Phase::Task {
                            i,
                            since: t,
                            leg: 0,
                        };
                    }
                }
                _ => {
                    self.tasks[j] = tail;
                    self.phase[j] = Phase::Ready;
                }
            }
            report.events.push(Event {
                t,
                drone: j,
                kind: "reroute",
                text: format!("d{} takes over {} from d{}", j + 1, names(&extra[s]), k + 1),
            });
        }
        Ok(())
    }
}

/// A thin static box along `a → b` from `z0` to `z1` (10 cm thick).
fn world_wall(
    world: &mut PhysicsWorld,
    a: glam::DVec2,
    b: glam::DVec2,
    z0: f64,
    z1: f64,
) -> ColliderHandle {
    let d = b - a;
    let centre = ((a + b) * 0.5).extend((z0 + z1) * 0.5);
    let yaw = d.y.atan2(d.x);
    let collider = ColliderBuilder::cuboid(d.length() * 0.5, 0.05, (z1 - z0).max(1e-3) * 0.5)
        .translation(centre)
        .rotation(Vector::Z * yaw);
    world.insert_collider(collider, None)
}

/// Move drone `k`'s mission on by one step: pick the setpoint, detect arrival, capture.
#[allow(clippy::too_many_arguments)]
fn advance(
    tasks: &[Task],
    phase: &mut Phase,
    sp: &mut Setpoint,
    tilt: &mut f64,
    state: &State,
    yaw_now: f64,
    t: f64,
    dt: f64,
    o: &SimOptions,
    k: usize,
    plan: &Plan,
    checker: &Checker<'_>,
    report: &mut SimReport,
) {
    let event = |report: &mut SimReport, kind: &'static str, text: String| {
        report.events.push(Event {
            t,
            drone: k,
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
                        // A carrot that moves towards the goal at cruise speed.
                        let to = goal - sp.position;
                        let step = o.speed_mps * dt;
                        if to.length() > step {
                            sp.velocity = to.normalize() * o.speed_mps;
                            sp.position += sp.velocity * dt;
                            return;
                        }
                        sp.position = goal;
                        sp.velocity = DVec3::ZERO;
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
                        let scenario = checker.scenario();
                        let planned: Vec<usize> = cam
                            .covers
                            .iter()
                            .filter_map(|id| scenario.target_index(id))
                            .collect();
                        // The stabilised gimbal holds the planned pan and tilt; the body's yaw only
                        // has to bring it within the gimbal's pan range.
                        let covered: Vec<usize> = (0..scenario.targets.len())
                            .filter(|&x| checker.covers(state.position, *yaw, *tilt, x))
                            .collect();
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
                            position_error_m: state.position.distance(planned_position),
                            covered,
                            planned,
                        });
                        *phase = next;
                    }
                    Task::Land => {
                        let ground = pad(o.depot, k) + DVec3::Z * o.vehicle.radius_m;
                        if leg == 0 {
                            sp.position = state.position.truncate().extend(sp.position.z);
                            *phase = Phase::Task { i, since, leg: 1 };
                            return;
                        }
                        let to = ground - sp.position;
                        let step = 0.5 * dt;
                        if to.length() > step {
                            sp.velocity = to.normalize() * 0.5;
                            sp.position += sp.velocity * dt;
                            return;
                        }
                        sp.position = ground;
                        sp.velocity = DVec3::ZERO;
                        if state.position.z < ground.z + 0.05 && state.velocity.length() < 0.1 {
                            event(report, "land", format!("d{} lands", k + 1));
                            *phase = Phase::Done;
                        }
                        return;
                    }
                }
            }
        }
    }
}
