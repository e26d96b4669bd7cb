//! What foresight is worth to a watching fleet. Every `STEP_S` (2 s, as the teleport bound
//! samples) the fine planner's configurations for where the targets are (the teleport bound's
//! offers, each one's cover by the exact predicate) make a layer; a fleet *hops* between them:
//! from the depot at 0 s, each drone stands at one configuration of a layer, and flies in a
//! straight line at the fleet's speed to one of a later layer (within 24 s), covering nothing
//! on the way. Over the first `DURATION` s (120 unless given) with `K` drones it prints:
//!
//! - the teleport bound ([`argus_sim::bound::teleport`]'s choice at these sample times);
//! - a *clairvoyant* fleet that knows every layer in advance: `K` paths through the layers
//!   chosen greedily, each for the (target, time) pairs the others leave;
//! - an upper bound on any fleet that hops so, clairvoyant or not: the Lagrangian dual of the
//!   paths' max-coverage problem (for prices `λ` on the (target, time) pairs,
//!   `Σ (1 − λ) + K · (the best path's price)`, minimised by subgradient steps; every `λ`
//!   gives a bound);
//! - the clairvoyant fleet replanning every 2 s over only the next `H` s (10 unless given),
//!   from where its drones are;
//! - the same receding-horizon fleet when it knows only what it has seen (twice a second):
//!   the layers ahead planned on the scene its observer predicts ([`Observer`], constant
//!   velocity and turn rate, and with the turn left out), each shot counted by the predicate
//!   on where the targets really are.
//!
//! `cargo run --release -p argus-sim --example foresight -- datasets/plaza-walk.json 5`
//!
//! The drones keep no spacing and fly through buildings at full speed from the start; a real
//! fleet also covers on the way and searches about its configurations (`argus simulate`), so
//! the hop fleets' figures are no bound on it: they set what knowing the future buys against
//! what prediction does, on the same configurations.

use argus_core::Scenario;
use argus_sim::checker::Checker;
use argus_sim::path::CLEARANCE_M;
use argus_sim::predict::{Motion, Observer};
use argus_sim::surveil::{choose, offers, static_planner};
use argus_sim::watch::Offer;
use glam::DVec3;

/// The time between layers, s.
const STEP_S: f64 = 2.0;
/// How many layers a flight between two configurations may span.
const LOOKBACK: usize = 12;
/// Subgradient steps of the Lagrangian bound.
const ITERATIONS: usize = 300;

/// The layers' sample times and how fast the drones fly.
struct Clock<'a> {
    times: &'a [f64],
    speed_mps: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: foresight SCENARIO K [DURATION [H]]";
    let (Some(file), Some(k)) = (args.get(1), args.get(2)) else {
        return Err(usage.into());
    };
    let k: usize = k.parse()?;
    let until: f64 = args.get(3).map_or(Ok(120.0), |a| a.parse())?;
    let ahead = (args.get(4).map_or(Ok(10.0), |a| a.parse::<f64>())? / STEP_S).round() as usize;
    let s = argus_core::file::read_scenario(file.as_ref())?;
    let fleet = s.fleet.clone().ok_or("the scenario has no fleet")?;
    let times: Vec<f64> = (0..)
        .map(|i| i as f64 * STEP_S)
        .take_while(|&t| t <= until)
        .collect();
    let clock = Clock {
        times: &times,
        speed_mps: fleet.speed_mps,
    };
    let mut now = s.with_tolerance(argus_core::model::PoseTolerance::default());
    let n = now.targets.len();
    let (mut layers, mut teleport) = (Vec::new(), 0usize);
    for &t in &times {
        s.place_targets(t, &mut now.targets);
        let layer = layer(&now, fleet.altitude)?;
        let mut seen = vec![false; n];
        for o in choose(&layer, n, k) {
            for &x in &layer[o].covers {
                seen[x] = true;
            }
        }
        teleport += count(&seen);
        layers.push(layer);
    }
    let pairs = (n * times.len()) as f64;
    let share = |c: f64| {
        format!(
            "{:.1} % ({:.2} of the bound)",
            100.0 * c / pairs,
            c / teleport as f64
        )
    };
    println!(
        "{k} drones, {} s: teleport bound {:.1} %",
        until,
        100.0 * teleport as f64 / pairs
    );
    let greedy = clairvoyant(&layers, &clock, fleet.depot, k, n);
    println!(
        "clairvoyant, hopping between configurations: {}",
        share(greedy)
    );
    let bound = lagrangian(&layers, &clock, fleet.depot, k, n, greedy);
    println!("at most, for any fleet that hops so: {}", share(bound));
    let h = ahead as f64 * STEP_S;
    let seen = receding(&layers, &clock, fleet.depot, k, n, ahead);
    println!(
        "clairvoyant {h} s ahead, replanning every {STEP_S} s: {}",
        share(seen)
    );
    for turning in [true, false] {
        let seen = predicted(&s, &clock, fleet.depot, fleet.altitude, k, ahead, turning)?;
        let how = if turning { "with" } else { "without" };
        println!("predicting {h} s ahead {how} the turn: {}", share(seen));
    }
    Ok(())
}

/// The configurations covering something for the targets of `now`, each one's cover by the
/// exact predicate.
fn layer(now: &Scenario, altitude: f64) -> Result<Vec<Offer>, argus_core::PlanError> {
    let checker = Checker::new(now);
    let mut all = offers(&static_planner(now)?, now, altitude, CLEARANCE_M);
    for o in &mut all {
        o.covers = checker.covered(o.position, o.yaw, o.tilt);
    }
    all.retain(|o| !o.covers.is_empty());
    Ok(all)
}

fn count(seen: &[bool]) -> usize {
    seen.iter().filter(|&&b| b).count()
}

/// The path of most weight (`w[j][o]` for configuration `o` of layer `j`) that starts at
/// `from` at layer `j0`'s time, over layers `j0..j1`: its weight and its (layer, node)s.
fn best_path(
    layers: &[Vec<Offer>],
    clock: &Clock,
    w: &[Vec<f64>],
    from: DVec3,
    (j0, j1): (usize, usize),
) -> (f64, Vec<(usize, usize)>) {
    let t = clock.times;
    let v = clock.speed_mps;
    // Per layer: each node's best weight so far and where it came from, and the nodes in
    // descending weight (a node's best predecessor is the first reachable one in that order).
    let mut value: Vec<Vec<f64>> = Vec::new();
    let mut back: Vec<Vec<Option<(usize, usize)>>> = Vec::new();
    let mut order: Vec<Vec<usize>> = Vec::new();
    for j in j0..j1 {
        let (mut vj, mut bj) = (Vec::new(), Vec::new());
        for (o, node) in layers[j].iter().enumerate() {
            let mut best: Option<(f64, Option<(usize, usize)>)> =
                (node.position.distance(from) <= v * (t[j] - t[j0]) + 1e-9).then_some((0.0, None));
            for i in j.saturating_sub(LOOKBACK).max(j0)..j {
                let reach = v * (t[j] - t[i]);
                for &q in &order[i - j0] {
                    let vq = value[i - j0][q];
                    if !vq.is_finite() || best.is_some_and(|(b, _)| b >= vq) {
                        break;
                    }
                    if layers[i][q].position.distance(node.position) <= reach {
                        best = Some((vq, Some((i, q))));
                        break;
                    }
                }
            }
            let (b, from) = best.unwrap_or((f64::NEG_INFINITY, None));
            vj.push(b + w[j][o]);
            bj.push(from);
        }
        let mut by: Vec<usize> = (0..vj.len()).collect();
        by.sort_by(|&a, &b| vj[b].total_cmp(&vj[a]));
        value.push(vj);
        back.push(bj);
        order.push(by);
    }
    let end = (j0..j1)
        .filter_map(|j| order[j - j0].first().map(|&o| (value[j - j0][o], j, o)))
        .filter(|e| e.0 > 0.0)
        .fold(None, |best: Option<(f64, usize, usize)>, e| match best {
            Some(b) if b.0 >= e.0 => Some(b),
            _ => Some(e),
        });
    let Some((b, mut j, mut o)) = end else {
        return (0.0, Vec::new());
    };
    let mut path = vec![(j, o)];
    while let Some((i, q)) = back[j - j0][o] {
        path.push((i, q));
        (j, o) = (i, q);
    }
    path.reverse();
    (b, path)
}

/// Each node's count of the targets it covers that `taken` leaves.
fn uncovered(layers: &[Vec<Offer>], taken: &[Vec<bool>]) -> Vec<Vec<f64>> {
    layers
        .iter()
        .zip(taken)
        .map(|(l, tk)| {
            l.iter()
                .map(|o| o.covers.iter().filter(|&&x| !tk[x]).count() as f64)
                .collect()
        })
        .collect()
}

/// (target, time) pairs the clairvoyant greedy fleet covers.
fn clairvoyant(layers: &[Vec<Offer>], clock: &Clock, depot: DVec3, k: usize, n: usize) -> f64 {
    let mut taken = vec![vec![false; n]; layers.len()];
    for _ in 0..k {
        let w = uncovered(layers, &taken);
        for (j, o) in best_path(layers, clock, &w, depot, (0, layers.len())).1 {
            for &x in &layers[j][o].covers {
                taken[j][x] = true;
            }
        }
    }
    taken.iter().map(|t| count(t) as f64).sum()
}

/// The least Lagrangian bound found on the (target, time) pairs any `k` hopping drones cover;
/// `reached` (what some fleet covers) sets the steps.
fn lagrangian(
    layers: &[Vec<Offer>],
    clock: &Clock,
    depot: DVec3,
    k: usize,
    n: usize,
    reached: f64,
) -> f64 {
    let mut lambda = vec![vec![0.5f64; n]; layers.len()];
    let (mut best, mut scale, mut stalled) = (f64::INFINITY, 1.0, 0);
    for _ in 0..ITERATIONS {
        let w: Vec<Vec<f64>> = layers
            .iter()
            .zip(&lambda)
            .map(|(l, lj)| {
                l.iter()
                    .map(|o| o.covers.iter().map(|&x| lj[x]).sum())
                    .collect()
            })
            .collect();
        let (price, path) = best_path(layers, clock, &w, depot, (0, layers.len()));
        let bound = lambda.iter().flatten().map(|l| 1.0 - l).sum::<f64>() + k as f64 * price;
        if bound < best - 1e-9 {
            (best, stalled) = (bound, 0);
        } else {
            stalled += 1;
            if stalled == 5 {
                (scale, stalled) = (scale * 0.5, 0);
            }
        }
        // The subgradient: −1 for every pair, +k where the best path covers it.
        let mut g = vec![vec![-1.0f64; n]; layers.len()];
        for &(j, o) in &path {
            for &x in &layers[j][o].covers {
                g[j][x] += k as f64;
            }
        }
        let norm: f64 = g.iter().flatten().map(|x| x * x).sum();
        let step = scale * (bound - reached) / norm;
        for (lj, gj) in lambda.iter_mut().zip(&g) {
            for (l, gx) in lj.iter_mut().zip(gj) {
                *l = (*l - step * gx).clamp(0.0, 1.0);
            }
        }
    }
    best
}

/// A drone's flight for one step towards the first node of `path` after those of layer
/// `j`: it stands at a node of `j` if the path begins there.
fn fly(at: &mut DVec3, path: &[(usize, usize)], layers: &[Vec<Offer>], j: usize, v: f64) {
    if let Some(&(i, o)) = path.iter().find(|&&(i, _)| i > j) {
        let to = layers[i][o].position - *at;
        let step = v * STEP_S;
        *at += if to.length() <= step {
            to
        } else {
            to.normalize() * step
        };
    }
}

/// (target, time) pairs the clairvoyant fleet covers replanning every layer over the next
/// `ahead` layers.
fn receding(
    layers: &[Vec<Offer>],
    clock: &Clock,
    depot: DVec3,
    k: usize,
    n: usize,
    ahead: usize,
) -> f64 {
    let mut drones = vec![depot; k];
    let mut got = 0.0;
    for j in 0..layers.len() {
        let span = (j, (j + ahead + 1).min(layers.len()));
        let mut taken = vec![vec![false; n]; layers.len()];
        let mut seen = vec![false; n];
        for at in &mut drones {
            let (_, path) = best_path(layers, clock, &uncovered(layers, &taken), *at, span);
            for &(i, o) in &path {
                for &x in &layers[i][o].covers {
                    taken[i][x] = true;
                }
            }
            if let Some(&(i, o)) = path.first().filter(|p| p.0 == j) {
                *at = layers[i][o].position;
                for &x in &layers[i][o].covers {
                    seen[x] = true;
                }
            }
            fly(at, &path, layers, j, clock.speed_mps);
        }
        got += count(&seen) as f64;
    }
    got
}

/// The receding-horizon fleet planning on what its observer predicts; each shot counted where
/// the targets are. `turning`: predict with the observed turn rate, else straight on.
fn predicted(
    s: &Scenario,
    clock: &Clock,
    depot: DVec3,
    altitude: f64,
    k: usize,
    ahead: usize,
    turning: bool,
) -> Result<f64, argus_core::PlanError> {
    let mut observer = Observer::default();
    let mut truth = s.with_tolerance(argus_core::model::PoseTolerance::default());
    let n = truth.targets.len();
    // Each drone: where it is, and the pose it stands at, if it has arrived at one.
    let mut drones: Vec<(DVec3, Option<(f64, f64)>)> = vec![(depot, None); k];
    let mut got = 0.0;
    for &t in clock.times {
        for ts in [t - 1.5, t - 1.0, t - 0.5, t] {
            if ts >= 0.0 && observer.last_seen().is_none_or(|l| ts > l + 1e-9) {
                s.place_targets(ts, &mut truth.targets);
                observer.observe(ts, &truth);
            }
        }
        let checker = Checker::new(&truth);
        let mut seen = vec![false; n];
        for &(at, pose) in &drones {
            if let Some((yaw, tilt)) = pose {
                for x in checker.covered(at, yaw, tilt) {
                    seen[x] = true;
                }
            }
        }
        got += count(&seen) as f64;
        // Layer 0 is now, where the drones are; layers 1.. the predicted scenes.
        let mut layers = vec![Vec::new()];
        let mut times = vec![t];
        for m in 1..=ahead {
            let dt = m as f64 * STEP_S;
            let mut scene = truth.clone();
            for (x, motion) in scene.targets.iter_mut().zip(observer.motions()) {
                let motion = Motion {
                    turn_rate: if turning { motion.turn_rate } else { 0.0 },
                    ..*motion
                };
                let (at, heading) = motion.after(dt);
                *x = x.moved(at, heading);
            }
            layers.push(layer(&scene, altitude)?);
            times.push(t + dt);
        }
        let clock = Clock {
            times: &times,
            speed_mps: clock.speed_mps,
        };
        let mut taken = vec![vec![false; n]; layers.len()];
        for (at, pose) in &mut drones {
            let w = uncovered(&layers, &taken);
            let (_, path) = best_path(&layers, &clock, &w, *at, (0, layers.len()));
            for &(i, o) in &path {
                for &x in &layers[i][o].covers {
                    taken[i][x] = true;
                }
            }
            match path.first() {
                Some(&(1, o)) => {
                    let to = &layers[1][o];
                    (*at, *pose) = (to.position, Some((to.yaw, to.tilt)));
                }
                Some(_) => {
                    fly(at, &path, &layers, 0, clock.speed_mps);
                    *pose = None;
                }
                None => {}
            }
        }
    }
    Ok(got)
}
