//! Temporary diagnosis: which drones did not land, where they were and what they last did.
use argus_sim::{Environment, SimOptions, Surveillance};
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().collect();
    let s = argus_core::file::read_scenario(a[1].as_ref())?;
    let mut fleet = s.fleet.clone().unwrap();
    fleet.drones = a[2].parse()?;
    let until: f64 = a[3].parse()?;
    let sigma: f64 = a[4].parse()?;
    let mut env = Environment::of(&fleet).with_gnss(sigma);
    env.wind_mps = glam::DVec3::new(5.0, 0.0, 0.0);
    env.gust_sigma_mps = 1.5;
    let o = SimOptions {
        duration_s: until + 600.0,
        ..SimOptions::for_fleet(&fleet, env)
    };
    let w = Surveillance {
        replan_s: 2.0,
        until_s: until,
        planner: &argus_sim::surveil::default_planner,
    };
    let r = argus_sim::surveil(&s, fleet.drones, &o, &w, |_| {})?;
    println!(
        "completed {} duration {} collisions {}",
        r.completed,
        r.duration_s,
        r.collisions.len()
    );
    let t0: f64 = std::env::var("T0")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0);
    let t1: f64 = std::env::var("T1")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0);
    let ds: Vec<usize> = std::env::var("DS")
        .unwrap_or_default()
        .split(',')
        .filter_map(|x| x.parse().ok())
        .collect();
    for &k in &ds {
        for x in r.samples[k].iter().filter(|x| x.t >= t0 && x.t <= t1) {
            println!(
                "d{} t {:.2} at {:.2?} v {:.2?} cmd {:.2?}",
                k + 1,
                x.t,
                x.position,
                x.velocity,
                x.commanded
            );
        }
        for e in r
            .events
            .iter()
            .filter(|e| e.drone == Some(k) && e.t >= t0 - 10.0 && e.t <= t1)
        {
            println!("   {:.1} {:?} {}", e.t, e.kind, e.text);
        }
    }
    for (k, sm) in r.samples.iter().enumerate() {
        let last = sm.last().unwrap();
        if last.position.z > 0.5 {
            println!(
                "d{} at {:.2?} commanded {:.2?}",
                k + 1,
                last.position,
                last.commanded
            );
            for e in r.events.iter().filter(|e| e.drone == Some(k)).rev().take(6) {
                println!("   {:.1} {:?} {}", e.t, e.kind, e.text);
            }
            // position every 50 s after the watch
            for x in sm
                .iter()
                .filter(|x| x.t >= until && (x.t - until) % 50.0 < 0.05)
            {
                println!(
                    "   t {:.0} at {:.2?} cmd {:.2?}",
                    x.t, x.position, x.commanded
                );
            }
        }
    }
    Ok(())
}
