//! The commands that read a plan without planning: `argus view` (record it), `argus verify`
//! (check it) and `argus perturb` (check it under pose errors).

// Flag docs are clap's help text, where `M[,DEG[,VM[,TILT]]]` is syntax, not a link.
#![allow(rustdoc::broken_intra_doc_links)]

use super::{describe, scenario_depot, RecordArgs};
use crate::recording::Recording;
use crate::{CliError, Output};
use argus_3d::verify_any;
use argus_core::file::{read_plan, read_scenario, PlanTolerance};
use argus_core::model::PoseTolerance;
use std::path::PathBuf;

/// Arguments of `argus view`.
#[derive(Debug, clap::Args)]
pub struct ViewArgs {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Plan file to draw with it.
    pub plan: Option<PathBuf>,
    #[command(flatten)]
    pub record: RecordArgs,
}

/// Arguments of `argus verify`.
#[derive(Debug, clap::Args)]
pub struct VerifyArgs {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Plan file (argus-plan/1 JSON).
    pub plan: PathBuf,
    /// Check at this pose tolerance M[,DEG[,VM[,TILT]]] instead of the one the plan
    /// records: every claimed cover must hold from every position within M metres (and VM
    /// vertically) and every heading within DEG degrees (tilt within TILT) of the camera's
    /// [default: the plan's tolerance, else 0].
    #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]")]
    pub tolerance: Option<PoseTolerance>,
}

/// Arguments of `argus perturb`.
#[derive(Debug, clap::Args)]
pub struct PerturbArgs {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Plan file (argus-plan/1 JSON).
    pub plan: PathBuf,
    /// The error M[,DEG[,VM[,TILT]]]: each camera anywhere within M metres horizontally
    /// (3D: VM vertically), DEG degrees of heading and TILT of tilt of its planned pose.
    #[arg(long, value_name = "M[,DEG[,VM[,TILT]]]")]
    pub error: PoseTolerance,
    /// Trials.
    #[arg(long, default_value_t = 1000, value_name = "N")]
    pub trials: usize,
    /// Seed of the errors.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub seed: u64,
}

/// `argus view`: record a scenario, and a plan if given, without planning.
pub fn view(args: &ViewArgs) -> Result<Output, CliError> {
    let Some((sink, options)) = args.record.sink(false) else {
        return Err(CliError::input(
            "argus view needs --rrd FILE, --spawn or --connect URL",
        ));
    };
    let scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    let plan = args
        .plan
        .as_ref()
        .map(|p| read_plan(p, &scenario).map_err(CliError::input))
        .transpose()?;
    let verification = plan.as_ref().map(|p| verify_any(&scenario, p));
    let rec = Recording::open(&sink, &scenario.name, options)?;
    rec.scenario(&scenario, verification.as_ref())?;
    if let (Some(p), Some(v)) = (&plan, &verification) {
        let depot = (!p.routes.is_empty()).then(|| scenario_depot(&scenario));
        rec.plan(&scenario, p, v, depot)?;
    }
    rec.finish()?;
    Ok(Output {
        stderr: format!("recording: {}\n", describe(&sink)),
        ..Output::default()
    })
}

/// `argus verify`: check every target and every claim, at the plan's pose tolerance or
/// `tolerance`; exit 1 when the plan fails.
pub fn verify(args: &VerifyArgs) -> Result<Output, CliError> {
    let scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    let mut plan = read_plan(&args.plan, &scenario).map_err(CliError::input)?;
    if let Some(t) = args.tolerance {
        plan.tolerance = PlanTolerance::of(t);
    }
    let v = verify_any(&scenario, &plan);
    let tol = plan.pose_tolerance();
    // Failures are explained with the limits they were checked against.
    let mut stdout = v.report(&scenario.with_tolerance(tol), &plan);
    if !tol.is_zero() {
        stdout.push_str(&format!(
            "checked from every pose within {tol} of each camera's\n"
        ));
    }
    Ok(Output {
        stdout,
        stderr: String::new(),
        code: if v.passed() { 0 } else { 1 },
    })
}

/// `argus perturb`: the plan's coverage under `trials` random pose errors within `error`.
pub fn perturb(args: &PerturbArgs) -> Result<Output, CliError> {
    let PerturbArgs {
        error,
        trials,
        seed,
        ..
    } = *args;
    if trials == 0 {
        return Err(CliError::input("--trials 0: at least one trial is needed"));
    }
    let scenario = read_scenario(&args.scenario).map_err(CliError::input)?;
    let plan = read_plan(&args.plan, &scenario).map_err(CliError::input)?;
    let r = if scenario.is_3d() {
        argus_3d::verify::perturbed(&scenario, &plan, error, trials, seed)
    } else {
        argus_core::perturb::perturbed(&scenario, &plan, error, trials, seed)
    };
    Ok(Output {
        stdout: format!(
            "{} cameras off by up to {error}, {} trials: {:.1} % of {} targets covered on average, {:.1} % in the worst trial; every target in {} trials\n",
            plan.cameras.len(),
            r.trials,
            r.mean * 100.0,
            r.targets,
            r.worst * 100.0,
            r.complete
        ),
        ..Output::default()
    })
}
