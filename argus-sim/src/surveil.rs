//! Watching moving targets (paper §5 and §8.4). Every `replan_s` the planner runs on where
//! the targets are now and offers its configurations (its set system); beside them stand the
//! configurations the drones hold or fly to, carried along with their targets. Drones and
//! configurations are paired greedily for the coverage they deliver ([`assign_views`]): a
//! configuration counts the targets it adds, discounted by how long the drone takes to be
//! there on the horizon over which a configuration keeps its value ([`horizon_s`]), so that transit
//! counts as lost coverage ([`approach_s`](crate::approach::approach_s): the legs as flown,
//! round buildings or over them, and [`SWITCH_S`] for any move but a short one, so that a
//! drone is not pulled away for a marginal gain). A target whose drone changes is handed
//! over. Between replans each drone moves with the group it watches
//! ([`Watch::follow`](crate::watch::Watch::follow)), and every
//! [`REFINE_S`](crate::refine::REFINE_S) the fleet searches together for the poses near the
//! drones that keep the most targets in view, each drone's own first
//! ([`crate::refine`]).

use crate::path::clear_beside;
use crate::watch::Offer;
use argus_core::file::SetSystem;
use argus_core::{PlanError, Scenario};
use std::collections::BinaryHeap;

/// How much more the configuration a drone holds or flies to is worth than a new one covering
/// as many targets not yet covered: a new one must cover `1 + HOLD_BONUS` times as many.
pub const HOLD_BONUS: f64 = 1.0;

/// The planner run at each replan: a scenario in, the configurations to choose from out (its
/// set system), each of which covers what it says by the coverage predicate.
pub type Planner = dyn Fn(&Scenario) -> Result<SetSystem, PlanError> + Sync;

/// The default planner's configurations (its set system, which does not depend on how the
/// plan's cover is then chosen, so the quickest selector, greedy, chooses it): those of BCPF
/// sampling every [`WATCH_EPS_A`] and the angular sweep in 2D, on a camera narrowed by
/// [`argus_3d::Margin`]'s default (so that a drone a few centimetres off still covers what it
/// was sent for; the claims hold for the real camera too), and those of the slice planner,
/// which has that margin already, at the same sampling step in 3D.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/testbed-3.json".as_ref()).unwrap();
/// let sets = argus_sim::surveil::default_planner(&s).unwrap();
/// let coverage = argus_core::Coverage::new(&s);
/// for c in &sets.configurations {
///     let pose = argus_core::CameraPose {
///         position: glam::DVec2::from(c.position.xy),
///         heading: c.heading_deg.to_radians(),
///     };
///     for id in &c.covers {
///         assert!(coverage.check(&pose, s.target_index(id).unwrap()).is_ok());
///     }
/// }
/// ```
pub fn default_planner(s: &Scenario) -> Result<SetSystem, PlanError> {
    sampled_planner(s, WATCH_EPS_A)
}

/// The BCPF sampling step of [`default_planner`], radians: twice the static planner's
/// (`argus_core::PlanOptions::default().eps_a`, 0.1). A replan is then 0.6× as long
/// (`cargo bench -p argus-sim --bench replan`), and the local search between replans
/// ([`crate::refine`]) moves the drones off the sampled poses anyway.
pub const WATCH_EPS_A: f64 = 0.2;

/// [`sampled_planner`] as finely as a static plan samples (`argus_core::PlanOptions`'
/// default `eps_a`): the configurations the teleport bound ([`crate::bound`]) stands at, so
/// that the replans' coarser [`WATCH_EPS_A`] cannot lower it.
pub fn static_planner(s: &Scenario) -> Result<SetSystem, PlanError> {
    sampled_planner(s, argus_core::PlanOptions::default().eps_a)
}

/// [`default_planner`] with the BCPF boundaries sampled every `eps_a` radians.
///
/// ```
/// let s = argus_core::file::read_scenario("../datasets/testbed-3.json".as_ref()).unwrap();
/// let fine = argus_sim::surveil::sampled_planner(&s, 0.1).unwrap();
/// let coarse = argus_sim::surveil::sampled_planner(&s, 0.4).unwrap();
/// assert!(coarse.configurations.len() < fine.configurations.len());
/// ```
pub fn sampled_planner(s: &Scenario, eps_a: f64) -> Result<SetSystem, PlanError> {
    // Only the configurations are wanted, not the plan's cover: greedy picks it fastest.
    let selector = argus_core::planner::Selector::Greedy;
    if s.is_3d() {
        let options = argus_3d::Options {
            selector,
            eps_a,
            ..Default::default()
        };
        argus_3d::plan_with_set_system(s, &options).map(|(_, sets)| sets)
    } else {
        let narrowed = Scenario {
            camera: argus_3d::Margin::default().narrow(&s.camera),
            ..s.clone()
        };
        let options = argus_core::PlanOptions {
            selector,
            eps_a,
            ..Default::default()
        };
        let (_, trace) = argus_core::plan_traced(&narrowed, &options)?;
        Ok(SetSystem::planar(s, &trace.set_system))
    }
}

/// How to watch moving targets.
#[derive(Clone, Copy)]
pub struct Surveillance<'a> {
    /// Time between replans, s (> 0).
    pub replan_s: f64,
    /// How long the fleet watches, s; then every drone flies home and lands.
    pub until_s: f64,
    /// The planner run at each replan.
    pub planner: &'a Planner,
}

impl std::fmt::Debug for Surveillance<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Surveillance")
            .field("replan_s", &self.replan_s)
            .field("until_s", &self.until_s)
            .finish_non_exhaustive()
    }
}

/// The configurations of `sets`, 2D ones at `altitude`, leaving out those a drone cannot
/// hold: within `clearance_m` of something as tall ([`clear_beside`]; at least
/// [`CLEARANCE_M`](crate::path::CLEARANCE_M), and more for a drone whose position estimate
/// may be off, [`Environment::clearance_m`](crate::Environment::clearance_m)); the planner's
/// poses are points, a drone is not.
pub fn offers(sets: &SetSystem, now: &Scenario, altitude: f64, clearance_m: f64) -> Vec<Offer> {
    let index: std::collections::HashMap<&str, usize> = now
        .targets
        .iter()
        .enumerate()
        .map(|(i, t)| (t.id.as_str(), i))
        .collect();
    sets.configurations
        .iter()
        .filter(|cam| {
            let p = cam.position.with_altitude(altitude);
            clear_beside(now, p, p, clearance_m)
        })
        .map(|cam| {
            let mut covers: Vec<usize> = cam
                .covers
                .iter()
                .filter_map(|id| index.get(id.as_str()).copied())
                .collect();
            covers.sort_unstable();
            Offer {
                holder: None,
                position: cam.position.with_altitude(altitude),
                yaw: cam.heading_deg.to_radians(),
                tilt: cam.tilt_deg.unwrap_or(0.0).to_radians(),
                covers,
            }
        })
        .collect()
}

/// Two chosen configurations are at least this far apart, m: drones hold them side by side.
pub const SPACING_M: f64 = 2.5;

/// Up to `k` of `offers`, chosen greedily to cover the most targets, a held view's gain
/// counting [`HOLD_BONUS`] more, none within [`SPACING_M`] of one chosen before; ties go to
/// the earlier offer. Indices, ascending.
pub fn choose(offers: &[Offer], targets: usize, k: usize) -> Vec<usize> {
    let mut covered = vec![false; targets];
    let mut chosen: Vec<usize> = Vec::new();
    while chosen.len() < k {
        let value = |o: &Offer| {
            let gain = o.covers.iter().filter(|&&t| !covered[t]).count() as f64;
            if o.holder.is_some() {
                gain * (1.0 + HOLD_BONUS)
            } else {
                gain
            }
        };
        let spaced = |c: usize| {
            chosen
                .iter()
                .all(|&d| offers[d].position.distance(offers[c].position) >= SPACING_M)
        };
        let best = (0..offers.len())
            .filter(|&c| !chosen.contains(&c) && spaced(c))
            .map(|c| (c, value(&offers[c])))
            .filter(|&(_, v)| v > 0.0)
            .fold(None, |best: Option<(usize, f64)>, (c, v)| match best {
                Some((_, bv)) if bv >= v => best,
                _ => Some((c, v)),
            });
        let Some((best, _)) = best else { break };
        for &t in &offers[best].covers {
            covered[t] = true;
        }
        chosen.push(best);
    }
    chosen.sort_unstable();
    chosen
}

/// How long a configuration keeps its value, s, as its targets walk apart, where each drone
/// has up to [`HORIZON_TARGETS_PER_DRONE`] targets to watch: a configuration reached in `t`
/// seconds is worth the targets it adds times `h · exp(−t / h)`, `h` the horizon
/// ([`horizon_s`]). On plaza-walk and the walking plazas of seeds 2 and 3 (10 and 20 drones,
/// replanning every 2 s, tracking by [`crate::refine`]), 4 to 7 s cover as much within a run's
/// noise, 3 s and 10 s about a point less, 20 s eight points less.
pub const HORIZON_S: f64 = 5.0;

/// Targets per drone up to which the horizon is [`HORIZON_S`]; beyond, it grows in proportion,
/// up to [`HORIZON_MAX_S`].
pub const HORIZON_TARGETS_PER_DRONE: f64 = 4.0;

/// The longest horizon, s ([`horizon_s`]).
pub const HORIZON_MAX_S: f64 = 10.0;

/// The horizon of a pairing of `drones` drones with `targets` targets, s: [`HORIZON_S`] up to
/// [`HORIZON_TARGETS_PER_DRONE`] targets a drone, in proportion beyond, at most
/// [`HORIZON_MAX_S`]. A small fleet among many targets does best to fly to the large groups
/// (the teleport bound's configurations) and a long horizon prices the flight less against
/// the group's worth; a large one, whose drones watch a few targets each, re-forms groups a
/// few metres away and loses by moves that a long horizon makes look cheap
/// (docs/results.md, "Moving targets", has the figures).
///
/// ```
/// use argus_sim::surveil::horizon_s;
/// assert_eq!(horizon_s(40, 20), 5.0);
/// assert_eq!(horizon_s(40, 10), 5.0);
/// assert_eq!(horizon_s(40, 8), 6.25);
/// assert_eq!(horizon_s(40, 5), 10.0);
/// assert_eq!(horizon_s(40, 2), 10.0);
/// assert_eq!(horizon_s(40, 0), 10.0);
/// ```
pub fn horizon_s(targets: usize, drones: usize) -> f64 {
    let per_drone = targets as f64 / drones.max(1) as f64;
    (HORIZON_S * per_drone / HORIZON_TARGETS_PER_DRONE).clamp(HORIZON_S, HORIZON_MAX_S)
}

/// How far ahead a replan plans, s: for where the targets will be, as their observed motion
/// predicts ([`crate::predict`]), once a drone sent now has settled there.
pub const LEAD_S: f64 = 1.0;

/// What a drone's move to another configuration costs beyond its flight, s of coverage: it
/// settles there, and the hysteresis that keeps a drone from being pulled away for a marginal
/// gain.
pub const SWITCH_S: f64 = 3.0;

/// What a target of the view a drone holds counts in the pairing ([`assign_views`]) when a
/// view chosen before covers it too, against 1 for a target it adds: the second view is a
/// hedge against the first losing the target as it walks (out of range, out of the angle of
/// view, turned away) before the next replan, and a drone that keeps it is not pulled away
/// to add one target seconds later. On the walking plazas of plaza-walk and seeds 2–8 (20
/// drones, replanning every 2 s for 120 s) 0.25 covers 65.4 % against 63.3 % without
/// (0.15: 65.0 %, 0.4: 64.3 %); with 5 and 10 drones, which have few views to spare, as much
/// within a run's noise (30.6 against 31.1 %, 45.9 against 46.1 %). Counting such targets for
/// views a drone would fly to as well sends spare drones about for them: 50.7 % against
/// 61.6 % (plaza-walk and seeds 2, 3 and 5, 20 drones).
pub const REDUNDANT_HOLD: f64 = 0.25;

/// Configurations for the drones, each drone at most one, chosen greedily to deliver the most
/// coverage: a pair (drone `k`, offer `c`) is worth the targets `c` adds to those chosen
/// before (and, for the offer `k` holds, [`REDUNDANT_HOLD`] for each of its others) times
/// `h · exp(−t / h)`, `h` the horizon for so many targets and drones ([`horizon_s`]), `t` the
/// time it costs `k` to be there (0 for the offer it holds, `eta(k, c)` for any other,
/// infinite for a pair that cannot be). An offer held by one drone is for that drone only;
/// none is within [`SPACING_M`] of one chosen before. Returns, per drone (`drones` of them),
/// the offer chosen for it; drones for which every pair left is worth nothing get none.
pub fn assign_views(
    offers: &[Offer],
    targets: usize,
    drones: &[usize],
    eta: impl Fn(usize, usize) -> f64,
) -> Vec<Option<usize>> {
    let start = starts(offers, drones, |k, c| (eta(k, c), true));
    pair(offers, targets, drones, start, eta)
}

/// [`assign_views`] with a lower bound `lower(k, c)` of every `eta(k, c)` (such as
/// [`approach_bound_s`](crate::approach::approach_bound_s), the straight way): a pair's `eta`
/// is asked only when its bound could make it the best pair left (lazy greedy), and the
/// choice is the same as with `eta` alone.
pub fn assign_views_bounded(
    offers: &[Offer],
    targets: usize,
    drones: &[usize],
    lower: impl Fn(usize, usize) -> f64,
    eta: impl Fn(usize, usize) -> f64,
) -> Vec<Option<usize>> {
    let start = starts(offers, drones, |k, c| (lower(k, c), false));
    pair(offers, targets, drones, start, eta)
}

/// The time each pair's view would start, and whether it is exact or a bound: 0 for the
/// offer a drone holds, never for another's, `time` else.
fn starts(
    offers: &[Offer],
    drones: &[usize],
    time: impl Fn(usize, usize) -> (f64, bool),
) -> Vec<Vec<(f64, bool)>> {
    drones
        .iter()
        .map(|&k| {
            (0..offers.len())
                .map(|c| match offers[c].holder {
                    Some(h) if h == k => (0.0, true),
                    Some(_) => (f64::INFINITY, true),
                    None => time(k, c),
                })
                .collect()
        })
        .collect()
}

/// The greedy pairing of [`assign_views`] from the pairs' start times `start`, those that
/// are bounds made exact by `eta` when they come to the top. Lazy greedy (Minoux) over the
/// offers: each offer keeps its drones in order of their start times, and waits in a heap by
/// the worth last found with its first drone, which only falls as targets are covered, bounds
/// are made exact and drones are taken; an offer at the top whose worth is up to date and
/// whose first drone is free and exact is the best pair, the earliest drone and offer among
/// equals, as a scan of every pair would find it.
fn pair(
    offers: &[Offer],
    targets: usize,
    drones: &[usize],
    start: Vec<Vec<(f64, bool)>>,
    eta: impl Fn(usize, usize) -> f64,
) -> Vec<Option<usize>> {
    let mut covered = vec![false; targets];
    let mut out: Vec<Option<usize>> = vec![None; drones.len()];
    let mut open = vec![true; offers.len()];
    let h = horizon_s(targets, drones.len());
    let worth = |covered: &[bool], c: usize, t0: f64| {
        let adds = offers[c].covers.iter().filter(|&&t| !covered[t]).count();
        let kept = if offers[c].holder.is_some() {
            REDUNDANT_HOLD * (offers[c].covers.len() - adds) as f64
        } else {
            0.0
        };
        (adds as f64 + kept) * h * (-t0 / h).exp()
    };
    // Per offer, the drones that may take it: (start time, exact, drone), earliest first.
    let mut queues: Vec<Vec<(f64, bool, usize)>> = (0..offers.len())
        .map(|c| {
            let mut q: Vec<(f64, bool, usize)> = (0..drones.len())
                .filter(|&i| start[i][c].0.is_finite())
                .map(|i| (start[i][c].0, start[i][c].1, i))
                .collect();
            q.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.2.cmp(&b.2)));
            q
        })
        .collect();
    // How many targets were covered when an entry's worth was found.
    let mut version = 0;
    let mut heap: BinaryHeap<Pair> = queues
        .iter()
        .enumerate()
        .filter_map(|(c, q)| q.first().map(|&(t0, _, i)| (c, t0, i)))
        .map(|(c, t0, i)| Pair {
            worth: worth(&covered, c, t0),
            i,
            c,
            version: 0,
        })
        .filter(|p| p.worth > 0.0)
        .collect();
    while let Some(p) = heap.pop() {
        let c = p.c;
        if !open[c] {
            continue;
        }
        let q = &mut queues[c];
        q.retain(|&(_, _, i)| out[i].is_none());
        let Some(&(t0, exact, i)) = q.first() else {
            continue;
        };
        if p.version != version || p.i != i || !exact {
            // Out of date, or a bound: make the first drone's time exact, find the offer's
            // worth now and put it back.
            if !exact {
                let t = eta(drones[i], c).max(t0);
                q.remove(0);
                if t.is_finite() {
                    let at = q.partition_point(|e| (e.0, e.2) < (t, i));
                    q.insert(at, (t, true, i));
                }
            }
            if let Some(&(t0, _, i)) = q.first() {
                let w = worth(&covered, c, t0);
                if w > 0.0 {
                    heap.push(Pair {
                        worth: w,
                        i,
                        c,
                        version,
                    });
                }
            }
            continue;
        }
        open[c] = false;
        let crowded = out
            .iter()
            .flatten()
            .any(|&d| offers[d].position.distance(offers[c].position) < SPACING_M);
        if crowded {
            continue;
        }
        for &t in &offers[c].covers {
            if !covered[t] {
                covered[t] = true;
                version += 1;
            }
        }
        out[i] = Some(c);
    }
    out
}

/// An offer in [`pair`]'s heap with its first drone: the greatest worth first, then the
/// earliest drone and offer.
#[derive(Debug, Clone, Copy)]
struct Pair {
    worth: f64,
    i: usize,
    c: usize,
    version: usize,
}

impl PartialEq for Pair {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == std::cmp::Ordering::Equal
    }
}

impl Eq for Pair {}

impl Ord for Pair {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.worth
            .total_cmp(&other.worth)
            .then(other.i.cmp(&self.i))
            .then(other.c.cmp(&self.c))
    }
}

impl PartialOrd for Pair {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::CLEARANCE_M;
    use argus_core::file::read_scenario;
    use glam::{DVec2, DVec3};

    fn offer(covers: &[usize], holder: Option<usize>) -> Offer {
        Offer {
            holder,
            position: DVec3::ZERO,
            yaw: 0.0,
            tilt: 0.0,
            covers: covers.to_vec(),
        }
    }

    #[test]
    fn choose_covers_most_and_keeps_held_views_unless_clearly_beaten() {
        let s = read_scenario("../datasets/paper-small.json".as_ref()).unwrap();
        let sets = default_planner(&s).unwrap();
        let all = offers(&sets, &s, 2.0, CLEARANCE_M);
        // Enough drones: a cover of everything any configuration covers, no more than greedy
        // set cover needs.
        let union = |cs: &mut dyn Iterator<Item = &Offer>| {
            cs.flat_map(|o| o.covers.iter().copied())
                .collect::<std::collections::BTreeSet<usize>>()
        };
        let enough = choose(&all, s.targets.len(), usize::MAX);
        assert_eq!(
            union(&mut enough.iter().map(|&c| &all[c])),
            union(&mut all.iter())
        );
        let plan = argus_core::plan(&s, &Default::default()).unwrap();
        assert!(enough.len() <= plan.cameras.len() + 1, "{}", enough.len());
        // Greedy: the first pick covers the most.
        let one = choose(&all, s.targets.len(), 1);
        let most = all.iter().map(|o| o.covers.len()).max().unwrap();
        assert_eq!(all[one[0]].covers.len(), most);
        // A held view of 2 is worth a new one of 4 (the tie goes to the earlier offer), not
        // one of 5.
        assert_eq!(HOLD_BONUS, 1.0);
        let held = offer(&[0, 1], Some(0));
        assert_eq!(
            choose(&[held.clone(), offer(&[2, 3, 4, 5], None)], 7, 1),
            vec![0]
        );
        assert_eq!(
            choose(&[held, offer(&[2, 3, 4, 5, 6], None)], 7, 1),
            vec![1]
        );
        // Two drones cannot hold one spot: of two offers at one place, one is taken.
        assert_eq!(
            choose(&[offer(&[0], None), offer(&[1], None)], 2, 2),
            vec![0]
        );
        let apart = Offer {
            position: DVec3::X * SPACING_M,
            ..offer(&[1], None)
        };
        assert_eq!(choose(&[offer(&[0], None), apart], 2, 2), vec![0, 1]);
        // Nothing left to gain: fewer than k.
        assert_eq!(
            choose(&[offer(&[0], None), offer(&[0], None)], 1, 2),
            vec![0]
        );
    }

    #[test]
    fn the_lazy_pairing_chooses_as_the_full_one_does() {
        // Offers on a line, drones elsewhere on it; the time a pair costs is its distance and
        // a detour that depends on the pair, never less than the distance.
        let offers: Vec<Offer> = (0..30)
            .map(|c| Offer {
                position: DVec3::new(c as f64 * 3.0, 0.0, 4.0),
                ..offer(&[c % 7, (c * 3) % 11, (c * 5) % 13], (c == 4).then_some(1))
            })
            .collect();
        let drones = [0, 1, 2, 3, 4];
        let at = |k: usize| DVec3::new(k as f64 * 17.0, 5.0, 4.0);
        let lower = |k: usize, c: usize| at(k).distance(offers[c].position) / 4.0;
        let eta = |k: usize, c: usize| lower(k, c) + ((k * 31 + c * 17) % 9) as f64;
        let full = assign_views(&offers, 13, &drones, eta);
        assert_eq!(assign_views_bounded(&offers, 13, &drones, lower, eta), full);
        assert_eq!(full[1], Some(4), "the held offer stays with its drone");
        assert!(full.iter().flatten().count() >= 4);
    }

    #[test]
    fn a_small_fleet_flies_farther_for_a_large_group() {
        // Drone 0 holds a view of 2 targets; a view of 5 others is 9 s away. Alone among 8
        // targets (a 10 s horizon) it goes: 5 · 10 · e^−0.9 = 20.3 > 2 · 10. With a second
        // drone, which can take nothing (4 targets a drone, a 5 s horizon), it stays:
        // 5 · 5 · e^−1.8 = 4.1 < 2 · 5.
        let offers = [offer(&[0, 1], Some(0)), offer(&[2, 3, 4, 5, 6], None)];
        let eta = |k: usize, _: usize| if k == 0 { 9.0 } else { f64::INFINITY };
        assert_eq!(assign_views(&offers, 8, &[0], eta), vec![Some(1)]);
        assert_eq!(assign_views(&offers, 8, &[0, 1], eta), vec![Some(0), None]);
    }

    #[test]
    fn a_drone_keeps_a_view_another_covers_too_unless_a_move_adds_enough() {
        // Drone 1's view covers drone 0's two targets and one more, so it comes first; drone
        // 0's view then adds nothing, but keeping it is worth 2 · 0.25 · 5 = 2.5, more than
        // flying 5 s to add target 3 (5 · e^−1 = 1.8) and less than flying 2 s (5 · e^−0.4
        // = 3.4).
        let apart = |x: f64, o: Offer| Offer {
            position: DVec3::new(x, 0.0, 4.0),
            ..o
        };
        let offers = [
            apart(0.0, offer(&[0, 1], Some(0))),
            apart(5.0, offer(&[0, 1, 2], Some(1))),
            apart(10.0, offer(&[3], None)),
        ];
        let far = |k: usize, _: usize| if k == 0 { 5.0 } else { f64::INFINITY };
        let near = |k: usize, _: usize| if k == 0 { 2.0 } else { f64::INFINITY };
        assert_eq!(
            assign_views(&offers, 8, &[0, 1], far),
            vec![Some(0), Some(1)]
        );
        assert_eq!(
            assign_views(&offers, 8, &[0, 1], near),
            vec![Some(2), Some(1)]
        );
    }

    /// The greedy pairing by a scan of every pair at every step: the best worth, then the
    /// earliest drone, then the earliest offer; a crowded best offer is dropped.
    fn scan(
        offers: &[Offer],
        targets: usize,
        drones: &[usize],
        eta: impl Fn(usize, usize) -> f64,
    ) -> Vec<Option<usize>> {
        let mut covered = vec![false; targets];
        let mut out = vec![None; drones.len()];
        let mut open = vec![true; offers.len()];
        loop {
            let mut best: Option<(f64, usize, usize)> = None;
            for (i, &k) in drones.iter().enumerate().filter(|&(i, _)| out[i].is_none()) {
                for c in (0..offers.len()).filter(|&c| open[c]) {
                    let t0 = match offers[c].holder {
                        Some(h) if h == k => 0.0,
                        Some(_) => continue,
                        None => eta(k, c),
                    };
                    let adds = offers[c].covers.iter().filter(|&&t| !covered[t]).count();
                    let kept = match offers[c].holder {
                        Some(_) => REDUNDANT_HOLD * (offers[c].covers.len() - adds) as f64,
                        None => 0.0,
                    };
                    let h = horizon_s(targets, drones.len());
                    let w = (adds as f64 + kept) * h * (-t0 / h).exp();
                    if w > 0.0 && best.is_none_or(|(bw, _, _)| w > bw) {
                        best = Some((w, i, c));
                    }
                }
            }
            let Some((_, i, c)) = best else { break };
            open[c] = false;
            let crowded = out
                .iter()
                .flatten()
                .any(|&d: &usize| offers[d].position.distance(offers[c].position) < SPACING_M);
            if !crowded {
                for &t in &offers[c].covers {
                    covered[t] = true;
                }
                out[i] = Some(c);
            }
        }
        out
    }

    #[test]
    fn the_pairing_chooses_as_a_scan_of_every_pair_does() {
        // Scattered offers with overlapping covers, drones with held offers, times with ties
        // (whole seconds) and impossible pairs: the lazy pairing, with and without bounds,
        // chooses what the scan does.
        let hash = |x: usize| (x.wrapping_mul(2654435761) >> 7) % 1000;
        for seed in 0..40 {
            let n = 10 + seed % 25;
            let offers: Vec<Offer> = (0..n)
                .map(|c| {
                    let h = hash(seed * 1000 + c);
                    let covers: Vec<usize> = (0..1 + h % 4).map(|j| (h / 7 + j * 3) % 12).collect();
                    let mut covers = covers;
                    covers.sort_unstable();
                    covers.dedup();
                    Offer {
                        position: DVec3::new((h % 40) as f64, (h / 40 % 25) as f64, 4.0),
                        holder: (h % 11 == 0).then_some(h % 6),
                        ..offer(&covers, None)
                    }
                })
                .collect();
            let drones: Vec<usize> = (0..6).collect();
            let lower = |k: usize, c: usize| (hash(k * 77 + c * 13 + seed) % 12) as f64;
            let eta = |k: usize, c: usize| {
                let extra = hash(k * 31 + c * 17 + seed) % 5;
                if extra == 4 {
                    f64::INFINITY
                } else {
                    lower(k, c) + extra as f64
                }
            };
            let want = scan(&offers, 12, &drones, eta);
            assert_eq!(assign_views(&offers, 12, &drones, eta), want, "seed {seed}");
            assert_eq!(
                assign_views_bounded(&offers, 12, &drones, lower, eta),
                want,
                "seed {seed}"
            );
        }
    }

    #[test]
    fn a_watch_follows_its_targets_and_keeps_out_of_walls() {
        let mut s = read_scenario("../datasets/testbed-3.json".as_ref()).unwrap();
        let sets = default_planner(&s).unwrap();
        let w = offers(&sets, &s, 2.0, CLEARANCE_M)[0].watch(&s, 0.0, 1.0);
        assert_eq!(w.follow(&s, w.position), (w.position, w.yaw));
        // Move every target 1 m east: the watch moves with them and looks the same way.
        let east = DVec2::X;
        for t in &mut s.targets {
            t.a += east;
            t.b += east;
        }
        s.obstacles.clear();
        let (at, yaw) = w.follow(&s, w.position);
        assert!((at - w.position - east.extend(0.0)).length() < 1e-9);
        assert!((yaw - w.yaw).abs() < 1e-9);
        // A wall across the way: it stays and only turns.
        let wall = argus_core::Obstacle {
            id: "w".into(),
            points: vec![
                w.position.truncate() + DVec2::new(0.5, -5.0),
                w.position.truncate() + DVec2::new(0.5, 5.0),
            ],
            closed: false,
            height: None,
        };
        s.obstacles.push(wall);
        let (at, _) = w.follow(&s, w.position);
        assert_eq!(at, w.position);
    }
}
