//! `argus route`: fleet routing on a TSPLIB instance, for benchmarks against published values.

use crate::{CliError, Output};
use argus_mtsp::{
    solve, Distance, Fleet, Objective, Problem, SolveOptions, Stop, StopBounds, Tsplib,
};
use std::path::PathBuf;
use std::time::Duration;

/// Arguments of `argus route`.
#[derive(Debug, clap::Args)]
pub struct RouteArgs {
    /// The TSPLIB .tsp file (EUC_2D, CEIL_2D, ATT or GEO, with NODE_COORD_SECTION).
    pub instance: PathBuf,
    /// Number of drones (salesmen).
    #[arg(long, default_value_t = 1, value_name = "M")]
    pub drones: usize,
    /// What to minimise: min-max (longest route), min-sum (total length).
    #[arg(long, default_value = "min-max")]
    pub objective: Objective,
    /// The depot's node number.
    #[arg(long, default_value_t = 1, value_name = "NODE")]
    pub depot: usize,
    /// Every drone visits at least this many nodes.
    #[arg(long, default_value_t = 0, value_name = "A")]
    pub min_stops: usize,
    /// No drone visits more than this many nodes [default: no limit].
    #[arg(long, value_name = "B")]
    pub max_stops: Option<usize>,
    /// Stop searching after this many seconds.
    #[arg(long, default_value_t = 10.0, value_name = "S")]
    pub time_limit: f64,
    /// Ruin-and-recreate iterations at most.
    #[arg(long, default_value_t = 1_000_000, value_name = "N")]
    pub iterations: usize,
    /// Stop when the best routing has not improved for this many iterations.
    #[arg(long, default_value_t = 20_000, value_name = "N")]
    pub patience: usize,
    /// Random seed of the search.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seed: u64,
    /// Distances: real (floating point, as the mTSPLib min-max tables) or rounded
    /// (TSPLIB's integer rule, as TSPLIB optima).
    #[arg(long, default_value = "real", value_parser = parse_distance)]
    pub distance: Distance,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

impl RouteArgs {
    /// The per-drone stop bounds the flags set.
    pub fn bounds(&self) -> StopBounds {
        StopBounds {
            min_stops: self.min_stops,
            max_stops: self.max_stops.unwrap_or(usize::MAX),
        }
    }

    /// The search budget the flags set.
    pub fn options(&self) -> SolveOptions {
        SolveOptions {
            seed: self.seed,
            iterations: self.iterations,
            patience: self.patience,
            time_limit: seconds(self.time_limit),
            target: None,
        }
    }
}

fn parse_distance(s: &str) -> Result<Distance, String> {
    match s {
        "real" => Ok(Distance::Real),
        "rounded" => Ok(Distance::Rounded),
        other => Err(format!(
            "unknown distance \"{other}\"; expected real or rounded"
        )),
    }
}

/// Route the instance and print value, routes (TSPLIB node numbers) and time.
pub fn route(args: &RouteArgs) -> Result<Output, CliError> {
    let file = args.instance.display().to_string();
    let text = std::fs::read_to_string(&args.instance)
        .map_err(|e| CliError::input(format!("{file}: cannot read: {e}")))?;
    let t = Tsplib::parse(&text).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let n = t.coords.len();
    if args.depot == 0 || args.depot > n {
        return Err(CliError::input(format!(
            "--depot {}: the instance has nodes 1 to {n}",
            args.depot
        )));
    }
    let depot = args.depot - 1;
    let problem = Problem {
        stops: vec![Stop::default(); n - 1],
        fleet: Fleet::new(args.drones),
        objective: args.objective,
        bounds: args.bounds(),
        energy: Default::default(),
        cost: Box::new(t.matrix(depot, args.distance)),
    };
    let s = solve(&problem, &args.options()).map_err(CliError::input)?;
    // Matrix index i ≥ 1 is the i-th non-depot node in file order.
    let node_of = |stop: usize| {
        let i = stop + 1;
        let file_index = if i <= depot { i - 1 } else { i };
        file_index + 1
    };
    let routes: Vec<Vec<usize>> = s
        .routes
        .iter()
        .map(|r| r.iter().map(|&v| node_of(v)).collect())
        .collect();
    let stdout = if args.json {
        let json = serde_json::json!({
            "instance": t.name,
            "drones": args.drones,
            "objective": args.objective.name(),
            "distance": match args.distance { Distance::Real => "real", Distance::Rounded => "rounded" },
            "depot": args.depot,
            "value": s.value,
            "seconds": s.elapsed.as_secs_f64(),
            "found_after_seconds": s.found_after.as_secs_f64(),
            "routes": routes.iter().zip(&s.reports).map(|(r, rep)| serde_json::json!({
                "nodes": r, "length": rep.length_m })).collect::<Vec<_>>(),
        });
        format!("{}\n", serde_json::to_string_pretty(&json).expect("json"))
    } else {
        let mut out = format!(
            "{} {} drones {}: {:.4} (found after {:.2} s of {:.2} s)\n",
            t.name,
            args.drones,
            args.objective.name(),
            s.value,
            s.found_after.as_secs_f64(),
            s.elapsed.as_secs_f64()
        );
        for (k, (r, rep)) in routes.iter().zip(&s.reports).enumerate() {
            let nodes: Vec<String> = std::iter::once(args.depot)
                .chain(r.iter().copied())
                .chain(std::iter::once(args.depot))
                .map(|v| v.to_string())
                .collect();
            out.push_str(&format!(
                "  drone {}: length {:.4}: {}\n",
                k + 1,
                rep.length_m,
                nodes.join(" ")
            ));
        }
        out
    };
    Ok(Output {
        stdout,
        ..Output::default()
    })
}

/// A time limit from seconds.
pub fn seconds(s: f64) -> Option<Duration> {
    (s > 0.0 && s.is_finite()).then(|| Duration::from_secs_f64(s))
}
