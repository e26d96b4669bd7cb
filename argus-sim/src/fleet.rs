//! The fleet's decisions during a run: re-routing the viewpoints of a drone that fails, and
//! handing configurations over to the drones at each replan of a watch.

use crate::approach::{approach_bound_s, approach_s, tasks_to, DETOUR_CLEARANCE_M};
use crate::checker::Checker;
use crate::controller::Setpoint;
use crate::detour::DetourCache;
use crate::drone::{in_transit, Phase};
use crate::error::MissionError;
use crate::mission::{cameras_in, Leg, Task};
use crate::options::SimOptions;
use crate::path::polyline_length;
use crate::report::{Event, EventKind, Replan, SimReport};
use crate::surveil::{assign_views_bounded, offers};
use crate::watch::{Offer, Watch};
use argus_core::file::{Plan, SetSystem};
use argus_core::Scenario;
use glam::DVec3;
use std::collections::BTreeSet;

/// A drone in transit slower than this at a replan, m/s, has stalled (held up by the others)
/// and may be re-tasked; a faster one keeps going.
pub(crate) const STALLED_MPS: f64 = 0.5;

/// The drones' task lists and phases, for re-routing when one fails and handing over at a
/// replan.
pub(crate) struct Fleet<'a> {
    pub(crate) tasks: &'a mut [Vec<Task>],
    pub(crate) phase: &'a mut [Phase],
    pub(crate) setpoints: &'a [Setpoint],
    /// Each drone's speed now, m/s.
    pub(crate) speeds: &'a [f64],
}

impl Fleet<'_> {
    /// Remove drone `k`: each viewpoint it has not captured yet goes, in its order, to the
    /// surviving drone whose last viewpoint is nearest, appended to its route.
    pub(crate) fn fail(
        &mut self,
        k: usize,
        t: f64,
        scenario: &Scenario,
        plan: &Plan,
        o: &SimOptions,
        report: &mut SimReport,
    ) -> Result<(), MissionError> {
        let n = self.tasks.len();
        let layers = crate::mission::layers(&plan.routes);
        let leg = |j: usize| Leg {
            scenario,
            plan,
            drone: layers[j],
            home: o.pads().of(j),
            altitude: o.altitude,
            dwell_s: o.dwell_s,
            clearance_m: o.environment.clearance_m(),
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
            drone: Some(k),
            kind: EventKind::Failure,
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
                Phase::Done => (0, self.setpoints[j].position, Vec::new()),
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
        // Where batteries are swapped, what a drone takes over is a sortie of its own, after
        // its others: its current sortie was sized for its battery.
        let sorties = plan.routes.iter().any(|r| r.sortie > 1);
        for (s, &j) in survivors.iter().enumerate() {
            if extra[s].is_empty() {
                continue;
            }
            if sorties {
                let tail = leg(j).tasks(o.pads().of(j), &extra[s])?;
                let swap = Task::Swap { s: o.swap_s };
                if matches!(self.phase[j], Phase::Task { .. }) {
                    self.tasks[j].push(swap);
                    self.tasks[j].extend(tail);
                } else {
                    let landed = self.phase[j] == Phase::Done;
                    self.tasks[j] = if landed { vec![swap] } else { Vec::new() };
                    self.tasks[j].extend(tail);
                    self.phase[j] = if landed {
                        Phase::Task {
                            i: 0,
                            since: t,
                            leg: 0,
                        }
                    } else {
                        Phase::Ready
                    };
                }
            } else {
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
            }
            report.events.push(Event {
                t,
                drone: Some(j),
                kind: EventKind::Reroute,
                text: format!("d{} takes over {} from d{}", j + 1, names(&extra[s]), k + 1),
            });
        }
        Ok(())
    }
}

impl Fleet<'_> {
    /// At time `t`, send the drones still in the run to configurations for the targets where
    /// `now` has them (the scene predicted for time `ahead_t`): at most one each, paired among
    /// the replan's configurations `sets` and the drones' commitments for the coverage they
    /// deliver ([`assign_views_bounded`], each move priced as flown); a drone in transit
    /// keeps its way unless it has stalled on it ([`STALLED_MPS`]). Logs the replan and
    /// every handover, a target whose drone changes.
    pub(crate) fn hand_over(
        &mut self,
        t: f64,
        now: &Scenario,
        ahead_t: f64,
        sets: &SetSystem,
        o: &SimOptions,
        report: &mut SimReport,
    ) -> Result<(), MissionError> {
        let n = self.tasks.len();
        let alive: Vec<usize> = (0..n).filter(|&k| self.phase[k] != Phase::Failed).collect();
        let checker = Checker::new(now);
        // A drone flying on a GNSS estimate may be off by its error bound: it holds no
        // configuration that near a wall, and its moves keep that much more clear.
        let error = o.environment.error_bound_m();
        let mut all = offers(sets, now, o.altitude, o.environment.clearance_m());
        // Each drone's commitment: the watch it holds or flies to, where that watch would be
        // now, with what it would cover from there.
        for &k in &alive {
            let Phase::Task { i, .. } = self.phase[k] else {
                continue;
            };
            let Some(w) = self.tasks[k][i..].iter().find_map(|task| match task {
                Task::Track(w) => Some(w),
                _ => None,
            }) else {
                continue;
            };
            let (position, yaw) = w.follow(now, self.setpoints[k].position);
            all.push(Offer {
                holder: Some(k),
                position,
                yaw,
                tilt: w.tilt,
                covers: checker.covered(position, yaw, w.tilt),
            });
        }
        // A drone on its way along a climb-over path keeps going: re-tasked at speed beside
        // a roof or a wall it could not stop on its new way in time. One that has come
        // (nearly) to a stop on the way, held up by the others, may be re-tasked: its way's
        // end may be where another's watch has come to, and it would wait there for good.
        let in_transit: Vec<bool> = (0..n)
            .map(|k| in_transit(&self.phase[k], &self.tasks[k]) && self.speeds[k] >= STALLED_MPS)
            .collect();
        let speed = o.speed_mps;
        let clearance = Watch::clearance_for(speed) + error;
        // The ways round tall obstacles at the altitudes the drones fly at.
        let detours = DetourCache::new(now, DETOUR_CLEARANCE_M + error);
        let from = |k: usize| self.setpoints[k].position;
        let picks = assign_views_bounded(
            &all,
            now.targets.len(),
            &alive,
            |k, c| {
                if in_transit[k] {
                    f64::INFINITY
                } else {
                    approach_bound_s(from(k), all[c].position, speed)
                }
            },
            |k, c| {
                approach_s(
                    now,
                    from(k),
                    all[c].position,
                    speed,
                    clearance,
                    (k, n),
                    &detours,
                )
                .unwrap_or(f64::INFINITY)
            },
        );
        let mut assigned = vec![None; n];
        let (mut travelled, mut kept, mut sent) = (0.0, 0, 0);
        for (i, &k) in alive.iter().enumerate() {
            let Some(c) = picks[i] else { continue };
            let offer = &all[c];
            let w = offer.watch(now, ahead_t, clearance);
            if offer.holder == Some(k) {
                // It keeps its commitment: the watch is anchored anew where it is going.
                kept += 1;
                if let Phase::Task { i, .. } = self.phase[k] {
                    let at = i + self.tasks[k][i..]
                        .iter()
                        .position(|task| matches!(task, Task::Track(_)))
                        .expect("a held watch");
                    self.tasks[k][at] = Task::Track(Box::new(w));
                }
            } else {
                sent += 1;
                let from = self.setpoints[k].position;
                self.tasks[k] = tasks_to(now, from, w, (k, n), &detours)?;
                // What it flies: the transit's points, or straight across to the watch.
                travelled += match &self.tasks[k][0] {
                    Task::Fly { points, .. } => polyline_length(from, points),
                    _ => from.distance(offer.position),
                };
                self.phase[k] = match self.phase[k] {
                    Phase::Task { .. } => Phase::Task {
                        i: 0,
                        since: t,
                        leg: 0,
                    },
                    _ => Phase::Ready,
                };
            }
            assigned[k] = Some(offer.clone());
        }
        let covered: BTreeSet<usize> = assigned
            .iter()
            .flatten()
            .flat_map(|a: &Offer| a.covers.iter().copied())
            .collect();
        report.events.push(Event {
            t,
            drone: None,
            kind: EventKind::Replan,
            text: format!(
                "{} configurations for {} targets; {} drones keep theirs, {} are sent to new ones; together they cover {}; {:.1} m of travel",
                sets.configurations.len(),
                now.targets.len(),
                kept,
                sent,
                covered.len(),
                travelled
            ),
        });
        // Handovers: each target's drone before and after.
        let owners = |assigned: &[Option<Offer>]| {
            let mut owner = vec![None; now.targets.len()];
            for (k, a) in assigned.iter().enumerate() {
                for &t in a.iter().flat_map(|a| a.covers.iter()) {
                    owner[t].get_or_insert(k);
                }
            }
            owner
        };
        if let Some(last) = report.replans.last() {
            let (before, after) = (owners(&last.assigned), owners(&assigned));
            let mut moves: std::collections::BTreeMap<(usize, usize), Vec<&str>> =
                Default::default();
            for (i, (b, a)) in before.iter().zip(&after).enumerate() {
                if let (Some(b), Some(a)) = (b, a) {
                    if b != a {
                        moves.entry((*b, *a)).or_default().push(&now.targets[i].id);
                    }
                }
            }
            for ((from, to), ids) in moves {
                report.events.push(Event {
                    t,
                    drone: Some(to),
                    kind: EventKind::Handover,
                    text: format!("{}: d{} → d{}", ids.join(", "), from + 1, to + 1),
                });
            }
        }
        report.replans.push(Replan {
            t,
            configurations: sets.configurations.len(),
            assigned,
            predicted: Vec::new(),
        });
        Ok(())
    }
}
