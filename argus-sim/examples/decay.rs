//! How fast a watch's configurations lose their targets when no flight is in the way: a fleet
//! that *teleports* to the best `K` configurations (greedy, as the teleport bound chooses
//! them) every `R` seconds and, each second between, stays put (`static`), follows its
//! targets as a formation (`follow`, [`Watch::follow`]) or searches about itself within what a
//! drone flies in a second (`refine`, [`refine_all`], as the watching drones do every
//! [`REFINE_S`](argus_sim::refine::REFINE_S), here once a second). Prints the
//! mean share of the targets covered over the first 120 s, sampled each second, and how far
//! the teleported configurations dissolve whatever a drone does: of each one's targets, the
//! share some single configuration of the scene at each second still covers together (the
//! best of the fine planner's, anywhere), against the share the fleet keeps in view:
//!
//! `cargo run --release -p argus-sim --example decay -- datasets/plaza-walk.json 20 10 refine`

use argus_sim::checker::Checker;
use argus_sim::path::CLEARANCE_M;
use argus_sim::refine::{refine_all, REFINE_MARGIN};
use argus_sim::surveil::{choose, offers, static_planner};
use argus_sim::watch::Watch;

/// The time between the example's samples, s: the scene moves on, the fleet teleports or
/// searches, and coverage is counted, once a step.
const STEP_S: f64 = 1.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: decay SCENARIO K R static|follow|refine";
    let [_, file, k, r, mode] = args.as_slice() else {
        return Err(usage.into());
    };
    if !["static", "follow", "refine"].contains(&mode.as_str()) {
        return Err(usage.into());
    }
    let s = argus_core::file::read_scenario(file.as_ref())?;
    let (k, r): (usize, f64) = (k.parse()?, r.parse()?);
    let speed = s.fleet.as_ref().map_or(4.0, |f| f.speed_mps);
    let mut now = s.with_tolerance(argus_core::model::PoseTolerance::default());
    let n = now.targets.len();
    let (mut watches, mut next, mut sum) = (Vec::<Watch>::new(), 0.0, 0.0);
    // Each teleported configuration's targets, and over the seconds after the teleports the
    // sum of their sizes, of what the fleet keeps of them and of what one pose could.
    let (mut sets, mut size, mut kept, mut together) = (Vec::<Vec<usize>>::new(), 0, 0, 0);
    let steps = 120;
    for step in 0..steps {
        let t = step as f64 * STEP_S;
        s.place_targets(t, &mut now.targets);
        let checker = Checker::new(&now);
        let mut all = offers(&static_planner(&now)?, &now, s.altitudes.min, CLEARANCE_M);
        for o in &mut all {
            o.covers = checker.covered(o.position, o.yaw, o.tilt);
        }
        let teleport = t >= next;
        if teleport {
            watches = choose(&all, n, k)
                .into_iter()
                .map(|c| all[c].watch(&now, t, 0.0))
                .collect();
            sets = watches.iter().map(|w| w.targets.clone()).collect();
            next += r;
        } else if mode == "refine" {
            let mut narrowed = now.clone();
            narrowed.camera = REFINE_MARGIN.narrow(&now.camera);
            let mut held: Vec<&mut Watch> = watches.iter_mut().collect();
            refine_all(&Checker::new(&narrowed), &mut held, &[], speed * STEP_S, t);
        } else if mode == "follow" {
            for w in &mut watches {
                (w.position, w.yaw) = w.follow(&now, w.position);
                w.anchors = w
                    .targets
                    .iter()
                    .map(|&x| (now.targets[x].midpoint(), now.targets[x].pose.to_angle()))
                    .collect();
            }
        }
        let mut covered = vec![false; n];
        for (w, set) in watches.iter().zip(&sets) {
            let seen = checker.covered(w.position, w.yaw, w.tilt);
            for &x in &seen {
                covered[x] = true;
            }
            if !teleport {
                let of = |covers: &[usize]| set.iter().filter(|x| covers.contains(x)).count();
                size += set.len();
                kept += of(&seen);
                together += all.iter().map(|o| of(&o.covers)).max().unwrap_or(0);
            }
        }
        sum += covered.iter().filter(|&&c| c).count() as f64 / n as f64;
    }
    println!(
        "{k} drones teleported every {r} s, {mode} between: {:.1} % covered on average",
        100.0 * sum / steps as f64
    );
    if size > 0 {
        println!(
            "of each configuration's targets, over the seconds after its teleport: {:.1} % kept \
             in view, {:.1} % still covered together by some one configuration",
            100.0 * kept as f64 / size as f64,
            100.0 * together as f64 / size as f64
        );
    }
    Ok(())
}
