//! What a run reports: every drone's sampled state, the events, the shots and what the fleet
//! covered over time.

use crate::watch::Offer;
use glam::{DQuat, DVec3};
use std::collections::BTreeSet;

/// What kind of thing happened.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EventKind {
    /// A drone leaves its pad.
    Takeoff,
    /// A drone reaches a camera or the configuration it was sent to.
    Arrive,
    /// A drone takes a shot.
    Capture,
    /// A drone lands.
    Land,
    /// A drone touches an obstacle, a target or another drone.
    Collision,
    /// A drone is removed from the run.
    Failure,
    /// The others take over a failed drone's cameras.
    Reroute,
    /// The fleet replans on where the targets are (or is sent home).
    Replan,
    /// A target's watch passes from one drone to another.
    Handover,
    /// A drone leaves the run's airspace ([`crate::airspace::Airspace`]).
    Fence,
}

impl EventKind {
    /// The kind's name in logs: `takeoff`, `arrive`, `capture`, `land`, `collision`,
    /// `failure`, `reroute`, `replan`, `handover`, `fence`.
    ///
    /// ```
    /// assert_eq!(argus_sim::EventKind::Takeoff.name(), "takeoff");
    /// assert_eq!(argus_sim::EventKind::Handover.to_string(), "handover");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            EventKind::Takeoff => "takeoff",
            EventKind::Arrive => "arrive",
            EventKind::Capture => "capture",
            EventKind::Land => "land",
            EventKind::Collision => "collision",
            EventKind::Failure => "failure",
            EventKind::Reroute => "reroute",
            EventKind::Replan => "replan",
            EventKind::Handover => "handover",
            EventKind::Fence => "fence",
        }
    }

    /// Whether an event of this kind is a defect of the run: a collision or a breach of the
    /// airspace.
    ///
    /// ```
    /// use argus_sim::EventKind;
    /// assert!(EventKind::Fence.is_defect() && EventKind::Collision.is_defect());
    /// assert!(!EventKind::Handover.is_defect());
    /// ```
    pub fn is_defect(self) -> bool {
        matches!(self, EventKind::Collision | EventKind::Fence)
    }
}

impl std::fmt::Display for EventKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A mission event.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Simulated time, s.
    pub t: f64,
    /// Drone index; `None` for the fleet as a whole ([`EventKind::Replan`]).
    pub drone: Option<usize>,
    /// What kind of event.
    pub kind: EventKind,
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

impl CoverageSample {
    /// The fraction of `targets` targets covered (0 of none).
    ///
    /// ```
    /// let c = argus_sim::CoverageSample { t: 0.0, covered: vec![0, 2] };
    /// assert_eq!(c.fraction(8), 0.25);
    /// assert_eq!(c.fraction(0), 2.0); // no targets: counted against one
    /// ```
    pub fn fraction(&self, targets: usize) -> f64 {
        self.covered.len() as f64 / targets.max(1) as f64
    }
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
    /// Every target's motion as the fleet estimated it then, from what it had seen.
    pub predicted: Vec<crate::predict::Motion>,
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
    /// Drones that left the airspace (drone index, simulated time, s), once per excursion.
    pub breaches: Vec<(usize, f64)>,
    /// Simulated time at the end, s.
    pub duration_s: f64,
    /// Whether every drone landed before the time ran out.
    pub completed: bool,
    /// What the fleet covered, [`SimOptions::coverage_hz`](crate::SimOptions::coverage_hz) times a second.
    pub coverage: Vec<CoverageSample>,
    /// At each of [`SimReport::coverage`]'s samples: how many drones were airborne, and how
    /// many of those on their way to a configuration (on a transit,
    /// [`Task::Fly`](crate::mission::Task::Fly), or flown there by its watch from farther than
    /// [`TRACK_RADIUS_M`](crate::watch::TRACK_RADIUS_M)).
    pub flying: Vec<(usize, usize)>,
    /// Number of targets.
    pub targets: usize,
    /// Surveillance runs: every replan, in time order.
    pub replans: Vec<Replan>,
    /// Every flight from a pad, in take-off order.
    pub sorties: Vec<SortieFlown>,
}

/// One flight of a drone from its pad: when it took off and landed, and the energy meter then.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SortieFlown {
    /// Drone index.
    pub drone: usize,
    /// Simulated take-off time, s.
    pub takeoff_s: f64,
    /// The drone's energy spent so far at take-off, J.
    pub takeoff_energy_j: f64,
    /// Simulated landing time and the energy spent so far then; `None` while airborne (or
    /// when the run ended first).
    pub landed: Option<(f64, f64)>,
}

impl SortieFlown {
    /// The energy spent from take-off to landing, J; `None` if it has not landed.
    pub fn energy_j(&self) -> Option<f64> {
        self.landed.map(|(_, e)| e - self.takeoff_energy_j)
    }
}

impl SimReport {
    /// Whether no drone touched anything and none left the airspace.
    ///
    /// ```
    /// let mut r = argus_sim::SimReport::default();
    /// assert!(r.safe());
    /// r.breaches.push((0, 12.5));
    /// assert!(!r.safe());
    /// ```
    pub fn safe(&self) -> bool {
        self.collisions.is_empty() && self.breaches.is_empty()
    }

    /// The sorties drone `k` flew, in order.
    pub fn sorties_of(&self, k: usize) -> impl Iterator<Item = &SortieFlown> {
        self.sorties.iter().filter(move |s| s.drone == k)
    }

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
            .map(|c| c.fraction(self.targets))
            .collect();
        (!inside.is_empty()).then(|| inside.iter().sum::<f64>() / inside.len() as f64)
    }

    /// The share of the airborne drone-time spent on the way to a configuration
    /// ([`SimReport::flying`]) at the samples in `[from, to]`;
    /// `None` when no drone was airborne there.
    ///
    /// ```
    /// # use argus_sim::{CoverageSample, SimReport};
    /// let mut r = SimReport::default();
    /// r.coverage = (0..3).map(|t| CoverageSample { t: t as f64, covered: vec![] }).collect();
    /// r.flying = vec![(0, 0), (4, 3), (4, 1)];
    /// assert_eq!(r.transit_share(0.0, 2.0), Some(0.5));
    /// assert_eq!(r.transit_share(0.0, 0.0), None);
    /// ```
    pub fn transit_share(&self, from: f64, to: f64) -> Option<f64> {
        let (airborne, transit) = self
            .coverage
            .iter()
            .zip(&self.flying)
            .filter(|(c, _)| c.t >= from && c.t <= to)
            .fold((0, 0), |(a, f), (_, &(x, y))| (a + x, f + y));
        (airborne > 0).then(|| transit as f64 / airborne as f64)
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
                    .find(|e| e.drone == Some(k) && e.kind == EventKind::Arrive)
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
