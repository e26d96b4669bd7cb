//! Where a watching fleet loses coverage: watches a scenario's moving targets as `argus
//! simulate` does with no options but the fleet size and replan period and prints,
//! per 10 s of the watch, the share of the targets covered against the reach bound
//! ([`argus_sim::bound::bounds`]) and how many drones were on their way to a configuration;
//! then, from the moment every drone sent out has arrived
//! ([`argus_sim::SimReport::settled_at`]), what each target sample that was not covered was
//! waiting for: no drone's configuration at the last replan covered it, its drone was still
//! flying there (faster than half the cruise speed), or its drone was there and lost it.
//! `--no-separation` flies without the separation layer ([`argus_sim::SimOptions::separation`]),
//! to tell what giving way costs in coverage (collisions are then counted, not prevented):
//!
//! `cargo run --release -p argus-sim --example losses -- datasets/plaza-walk.json 20 2`

use argus_sim::surveil::{default_planner, static_planner};
use argus_sim::{Environment, SimOptions, Surveillance};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let separation = !args.iter().any(|a| a == "--no-separation");
    let args: Vec<&String> = args.iter().filter(|a| *a != "--no-separation").collect();
    let usage = "usage: losses SCENARIO K R [DURATION] [--no-separation]";
    let (file, k, r) = match args.as_slice() {
        [f, k, r] | [f, k, r, _] => (f, k.parse::<usize>()?, r.parse::<f64>()?),
        _ => return Err(usage.into()),
    };
    let s = argus_core::file::read_scenario(file.as_ref())?;
    let fleet = s.fleet.clone().ok_or("the scenario has no fleet")?;
    let until = match args.get(3) {
        Some(d) => d.parse()?,
        None => s.tracks_end().clamp(1.0, 600.0),
    };
    let o = SimOptions {
        duration_s: until + 600.0,
        separation,
        ..SimOptions::for_fleet(&fleet, Environment::of(&fleet))
    };
    let watching = Surveillance {
        replan_s: r,
        until_s: until,
        planner: &default_planner,
    };
    let report = argus_sim::surveil(&s, k, &o, &watching, |_| {})?;
    let n = s.targets.len() as f64;
    let times: Vec<f64> = (0..).map(|i| i as f64).take_while(|&t| t < until).collect();
    let reach = argus_sim::bound::Reach {
        depot: fleet.depot,
        speed_mps: fleet.speed_mps,
    };
    let bounds = argus_sim::bound::bounds(&s, k, fleet.altitude, &times, &static_planner, reach)?;
    let bins = (until / 10.0).ceil() as usize;
    // Per 10 s: coverage, reach bound, drones in transit, airborne (sums) and samples.
    let mut sums = vec![[0.0; 4]; bins];
    let mut counts = vec![[0usize; 2]; bins];
    for (c, &(airborne, transit)) in report.coverage.iter().zip(&report.flying) {
        if c.t < until {
            let b = (c.t / 10.0) as usize;
            sums[b][0] += c.covered.len() as f64 / n;
            sums[b][2] += transit as f64;
            sums[b][3] += airborne as f64;
            counts[b][0] += 1;
        }
    }
    for c in &bounds.within_reach {
        let b = (c.t / 10.0) as usize;
        sums[b][1] += c.covered.len() as f64 / n;
        counts[b][1] += 1;
    }
    println!("seconds   covered  reach bound  in transit of airborne");
    for (b, (sum, count)) in sums.iter().zip(&counts).enumerate() {
        let (c, r) = (count[0].max(1) as f64, count[1].max(1) as f64);
        println!(
            "{:>3}-{:<3}  {:6.1} %  {:9.1} %  {:5.1} of {:4.1}",
            10 * b,
            10 * b + 10,
            100.0 * sum[0] / c,
            100.0 * sum[1] / r,
            sum[2] / c,
            sum[3] / c
        );
    }
    println!(
        "over the watch: {:.1} % covered, the reach bound {:.1} %",
        100.0 * report.coverage_fraction(0.0, until).unwrap_or(0.0),
        100.0
            * bounds
                .within_reach
                .iter()
                .map(|c| c.covered.len() as f64 / n)
                .sum::<f64>()
            / bounds.within_reach.len().max(1) as f64
    );
    let Some(from) = report.settled_at() else {
        println!("some drone sent out never arrived");
        return Ok(());
    };
    // covered, unassigned, on the way, lost
    let mut tally = [0usize; 4];
    for c in report
        .coverage
        .iter()
        .filter(|c| c.t >= from && c.t < until)
    {
        let Some(replan) = report.replans.iter().rev().find(|p| p.t <= c.t) else {
            continue;
        };
        for x in 0..s.targets.len() {
            if c.covered.binary_search(&x).is_ok() {
                tally[0] += 1;
                continue;
            }
            let owner = replan
                .assigned
                .iter()
                .position(|a| a.as_ref().is_some_and(|a| a.covers.contains(&x)));
            let Some(d) = owner else {
                tally[1] += 1;
                continue;
            };
            let at = report.samples[d].partition_point(|p| p.t < c.t);
            let speed = report.samples[d]
                .get(at.min(report.samples[d].len().saturating_sub(1)))
                .map_or(0.0, |p| p.velocity.length());
            tally[if speed > 0.5 * fleet.speed_mps { 2 } else { 3 }] += 1;
        }
    }
    let all = tally.iter().sum::<usize>().max(1) as f64;
    let share = |i: usize| 100.0 * tally[i] as f64 / all;
    println!(
        "from {from:.1} s: covered {:.1} %; not covered: in no configuration of the last replan \
         {:.1} %, its drone on the way {:.1} %, its drone there {:.1} %",
        share(0),
        share(1),
        share(2),
        share(3)
    );
    println!(
        "collisions: {}; every drone landed: {}",
        report.collisions.len(),
        report.completed
    );
    Ok(())
}
