//! `argus plan`: plan a scenario with the right planner, route a fleet if asked, write the
//! plan, summarise on stderr.

// Flag docs are clap's help text, where `M[,DEG[,VM[,TILT]]]` is syntax, not a link.
#![allow(rustdoc::broken_intra_doc_links)]

use super::parse::parse_altitudes;
use super::progress::with_spinner;
use super::{record, route_plan, scenario_depot, write_file, write_or_print, RecordArgs};
use crate::{CliError, Output};
use argus_3d::{plan_any, Planned, Planner};
use argus_core::file::{read_scenario, to_json};
use argus_core::model::{Altitudes, Fleet, PoseTolerance};
use argus_core::planner::Selector;
use argus_core::set_cover::SOLVER;
use argus_core::sweep::HeadingRule;
use argus_core::{Method, PlanOptions};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `argus plan`.
#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// Scenario file (argus-scenario/1 JSON).
    pub scenario: PathBuf,
    /// Planner: bcpf (2D BCPF sampling), approx (2D comprehensive discretisation, the
    /// O(log n) approximation; small scenarios), exact (the optimum cover of approx's
    /// configurations, an integer program), grid (the 2D uniform grid baseline), point (the
    /// point-model baseline: its covers are claims, `argus verify` shows which are false),
    /// slice (3D: one 2D problem per flying altitude) or slice-exact (3D: the optimum cover
    /// of slice's configurations, an integer program) [default: slice when a target or
    /// obstacle has a height, else bcpf].
    #[arg(long)]
    pub method: Option<Planner>,
    /// 3D: flying altitudes MIN:MAX:STEP, metres, or a single altitude H (overrides the
    /// scenario's altitudes).
    #[arg(long, value_name = "MIN:MAX:STEP", value_parser = parse_altitudes)]
    pub altitudes: Option<Altitudes>,
    /// 3D: among configurations that cover the same targets, keep the one nearest this
    /// altitude [default: the scenario's, else the lowest].
    #[arg(long, value_name = "M")]
    pub preferred_altitude: Option<f64>,
    /// 3D: how far every camera stays from walls, roof edges and people, metres; a
    /// candidate closer is dropped (0 keeps them all, as the paper's point model does)
    /// [default: 1].
    #[arg(long, value_name = "M")]
    pub standoff: Option<f64>,
    /// Pose tolerance M[,DEG[,VM[,TILT]]]: every camera must cover its targets from every
    /// position within M metres horizontally (3D: and VM vertically) of its own, every
    /// heading within DEG degrees and every tilt within TILT degrees of its own (overrides
    /// the scenario camera's position_tolerance_m and the like) [default: the scenario's,
    /// else 0].
    #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]")]
    pub tolerance: Option<PoseTolerance>,
    /// Grid baseline: grid spacing, metres (the paper uses 10, 5 and 2).
    #[arg(long, default_value_t = 5.0, value_name = "M")]
    pub eps: f64,
    /// Heading within each configuration's feasible arc: mid (middle), f1 (least total
    /// deviation from the targets' bearings) or finf (least largest deviation).
    #[arg(long, default_value = "f1")]
    pub heading: HeadingRule,
    /// BCPF sampling (and the point model's range circles): angular step, radians.
    #[arg(long, default_value_t = 0.1, value_name = "RAD")]
    pub eps_a: f64,
    /// BCPF sampling: radial step between inward layers, metres [default: r_max, the
    /// boundary only].
    #[arg(long, value_name = "M")]
    pub eps_r: Option<f64>,
    /// Write the plan here instead of standard output.
    #[arg(short, long, value_name = "PLAN")]
    pub output: Option<PathBuf>,
    /// Record the planning time in stats.seconds (the file then differs run to run).
    #[arg(long)]
    pub timings: bool,
    /// exact, slice-exact: stop the integer program after S seconds; the plan then says
    /// whether it is proven optimal (stats.optimal) [default: no limit].
    #[arg(long, value_name = "S")]
    pub time_limit: Option<f64>,
    /// How the cameras are chosen from the configurations: near-optimal (Lagrangian
    /// relaxation and local search from greedy, with a lower bound on the fewest cameras:
    /// stats.lower_bound, stats.optimal), greedy (the paper's §6.3) or exact (the integer
    /// program, as --method exact and slice-exact do, over this method's configurations).
    #[arg(long, default_value = "near-optimal")]
    pub selection: Selector,
    /// Also write the configurations the cameras were selected from, as JSON
    /// ({"targets": [...], "configurations": [{"position", "heading_deg", "covers"}]}).
    #[arg(long, value_name = "FILE")]
    pub dump_set_system: Option<PathBuf>,
    /// Route this many drones over the planned cameras (overrides the scenario's
    /// fleet.drones; without a fleet section the depot is the origin).
    #[arg(long, value_name = "K")]
    pub drones: Option<usize>,
    /// Routing objective: min-max, min-sum or energy [default: the scenario's, else
    /// min-max].
    #[arg(long, value_name = "OBJECTIVE")]
    pub objective: Option<String>,
    /// Seed of the routing search.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seed: u64,
    #[command(flatten)]
    pub record: RecordArgs,
}

impl PlanArgs {
    /// The planner options the flags set (the method is the planner's: see [`plan_any`]).
    pub fn options(&self) -> PlanOptions {
        PlanOptions {
            method: Method::Bcpf,
            eps_a: self.eps_a,
            eps_r: self.eps_r,
            grid_eps: self.eps,
            heading: self.heading,
            timings: self.timings,
            time_limit: self.time_limit,
            selector: self.selection,
        }
    }
}

/// `argus plan`: plan, write the plan, summarise on stderr.
pub fn plan(args: &PlanArgs) -> Result<Output, CliError> {
    let mut scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    if let Some(t) = args.tolerance {
        scenario.camera.tolerance = t;
    }
    let planner = args.method.unwrap_or_default();
    let slice = planner.slices(&scenario);
    if slice && !scenario.is_3d() {
        return Err(CliError::input(format!(
            "{}: --method slice plans 3D scenarios, and no target or obstacle has a height",
            args.scenario.display()
        )));
    }
    if !slice && scenario.is_3d() {
        return Err(CliError::input(format!(
            "{}: the scenario is 3D (it has heights); plan it with --method slice, the default for it, or slice-exact",
            args.scenario.display()
        )));
    }
    if args.standoff.is_some() && !slice {
        return Err(CliError::input(format!(
            "{}: --standoff applies to 3D planning (--method slice); the 2D planners' cameras are points",
            args.scenario.display()
        )));
    }
    if let Some(a) = args.altitudes {
        scenario.altitudes = Altitudes {
            preferred: scenario.altitudes.preferred,
            ..a
        };
    }
    if let Some(h) = args.preferred_altitude {
        if !h.is_finite() {
            return Err(CliError::input(format!(
                "--preferred-altitude {h}: expected a finite altitude"
            )));
        }
        scenario.altitudes.preferred = Some(h);
    }
    let started = Instant::now();
    let want_sets = args.dump_set_system.is_some();
    let Planned {
        mut plan,
        trace,
        set_system,
    } = with_spinner(
        &format!("planning {} targets", scenario.targets.len()),
        || {
            plan_any(
                &scenario,
                planner,
                &args.options(),
                args.standoff,
                want_sets,
            )
        },
    )
    .map_err(CliError::input)?;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    let fleet = match (&scenario.fleet, args.drones) {
        (Some(f), k) => Some(Fleet {
            drones: k.unwrap_or(f.drones),
            ..f.clone()
        }),
        (None, Some(k)) => Some(Fleet::with_drones(k)),
        (None, None) => None,
    };
    let mut fleet_summary = String::new();
    if let Some(mut f) = fleet {
        if let Some(o) = &args.objective {
            f.objective = o.clone();
        }
        if f.drones == 0 {
            return Err(CliError::input("--drones 0: at least one drone is needed"));
        }
        fleet_summary = route_plan(
            &scenario,
            &mut plan,
            &f,
            &argus_sim::Environment::of(&f),
            args.seed,
        )?
        .to_string();
    }
    let json = to_json(&plan);
    let drones = match (plan.stats.lower_bound, plan.stats.optimal) {
        (Some(lb), Some(true)) => format!(
            "{} drones (lower bound {lb}: proven optimal)",
            plan.cameras.len()
        ),
        (Some(lb), _) => format!("{} drones (lower bound {lb})", plan.cameras.len()),
        _ => format!("{} drones", plan.cameras.len()),
    };
    let exact = planner.exact() || matches!(args.selection, Selector::Exact { .. });
    let solver = if exact {
        match plan.stats.optimal {
            Some(false) => format!("; {SOLVER}, stopped by the time limit"),
            _ => format!("; {SOLVER}"),
        }
    } else {
        String::new()
    };
    let mut out = Output {
        stderr: format!(
            "{}: {drones} for {} targets ({} uncoverable); {} candidates, {} configurations; {:.1} ms{solver}\n",
            plan.method,
            scenario.targets.len(),
            plan.uncoverable.len(),
            plan.stats.candidates,
            plan.stats.configurations,
            ms
        ),
        ..Output::default()
    };
    if let (Some(path), Some(set_system)) = (&args.dump_set_system, &set_system) {
        write_file(path, &to_json(set_system))?;
        out.stderr.push_str(&format!(
            "set system: {} configurations over {} targets written to {}\n",
            set_system.configurations.len(),
            set_system.targets.len(),
            path.display()
        ));
    }
    out.stderr.push_str(&fleet_summary);
    if let Some(recording) = &args.record.sink(false) {
        let depot = (!plan.routes.is_empty()).then(|| scenario_depot(&scenario));
        out.stderr.push_str(&record(
            recording,
            &scenario,
            &plan,
            depot,
            |rec| match &trace {
                Some(trace) => rec.planner(&scenario, &plan, trace),
                None => Ok(()),
            },
        )?);
    }
    for u in &plan.uncoverable {
        out.stderr
            .push_str(&format!("  uncoverable {}: {}\n", u.target, u.reason));
    }
    write_or_print(args.output.as_deref(), json, &mut out)?;
    Ok(out)
}
