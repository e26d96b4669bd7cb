//! The paper's simulation study (§7.2, Table 3, Figs. 11–14): what `argus bench` runs.
//!
//! Random scenarios of the paper's table (100 × 100 m, 1 m targets at random positions and
//! poses, no obstacles: every object is a target, the most work per object), varying one
//! parameter at a time with the other two at their nominal values:
//!
//! | sweep     | values                                  | fixed                    |
//! |-----------|-----------------------------------------|--------------------------|
//! | `targets` | 10, 20, 30, 40, 60, 80, 100, 120, 140   | r_max 30 m, θ 100°       |
//! | `r_max`   | 10, 20, 30, 40, 50 m                    | 30 targets, θ 100°       |
//! | `aov`     | 40, 60, 80, 100, 120, 140°              | 30 targets, r_max 20 m   |
//!
//! Methods: `approx` and `exact` (scenarios of at most [`SMALL`] targets, as in the paper),
//! `bcpf-0.1` and `bcpf-0.01` (ε_a in radians), `grid-10`, `grid-5` and `grid-2` (ε in
//! metres), each selecting greedily as the paper does; and `bcpf-0.1-near`, BCPF sampling with
//! the default near-optimal selection ([`Selector::NearOptimal`]), to show what it saves.
//! Every plan is checked with the coverage predicate (`verified`); the time is the planner's
//! wall clock in this process, one plan at a time (each planner uses every rayon
//! thread inside). Seed `k` of a point is generated with seed `k`, so every method plans the
//! same scenarios.

use crate::file::{validate_scenario, Problem};
use crate::generate::{generate, GenerateError, GenerateOptions};
use crate::planner::{PlanError, Selector};
use crate::{plan, verify, Method, PlanOptions};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::time::Instant;

/// The largest scenario `approx` and `exact` are run on.
pub const SMALL: usize = 30;

/// Why the study stopped.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A scenario could not be generated.
    #[error("generating a scenario: {0}")]
    Generate(#[from] GenerateError),
    /// A generated scenario broke a rule (a defect of the generator).
    #[error("generated scenario invalid: {0:?}")]
    Invalid(Vec<Problem>),
    /// A planner failed.
    #[error("planning: {0}")]
    Plan(#[from] PlanError),
}

/// One point of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The swept parameter: `targets`, `r_max` or `aov`.
    pub parameter: &'static str,
    /// Its value here.
    pub value: f64,
    /// Targets per scenario.
    pub targets: usize,
    /// Camera range, m.
    pub r_max: f64,
    /// Angle of view, degrees.
    pub aov_deg: f64,
}

/// One method of the study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// The method's name in the CSV (`bcpf-0.1`, …).
    pub name: &'static str,
    /// Candidate generator.
    pub method: Method,
    /// BCPF angular step, radians.
    pub eps_a: f64,
    /// Grid spacing, m.
    pub grid_eps: f64,
    /// Run only on scenarios of at most [`SMALL`] targets.
    pub small_only: bool,
    /// How cameras are chosen.
    pub selector: Selector,
}

impl Spec {
    /// Whether this method is run at `point` (approx and exact only on small scenarios).
    pub fn applies(&self, point: &Point) -> bool {
        !self.small_only || point.targets <= SMALL
    }
}

/// One measured plan: a line of `bench.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Where in the sweeps.
    pub point: Point,
    /// Scenario seed.
    pub seed: u64,
    /// The method's name.
    pub method: &'static str,
    /// Cameras in the plan.
    pub drones: usize,
    /// Planning time, s.
    pub seconds: f64,
    /// Whether the plan passes the predicate.
    pub verified: bool,
}

/// The sweeps' points (with `quick`, two values per sweep).
pub fn points(quick: bool) -> Vec<Point> {
    let pick = |v: &[f64]| -> Vec<f64> {
        if quick {
            vec![v[0], v[1]]
        } else {
            v.to_vec()
        }
    };
    let mut out = Vec::new();
    for n in pick(&[10.0, 20.0, 30.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0]) {
        out.push(Point {
            parameter: "targets",
            value: n,
            targets: n as usize,
            r_max: 30.0,
            aov_deg: 100.0,
        });
    }
    for r in pick(&[10.0, 20.0, 30.0, 40.0, 50.0]) {
        out.push(Point {
            parameter: "r_max",
            value: r,
            targets: 30,
            r_max: r,
            aov_deg: 100.0,
        });
    }
    for a in pick(&[40.0, 60.0, 80.0, 100.0, 120.0, 140.0]) {
        out.push(Point {
            parameter: "aov",
            value: a,
            targets: 30,
            r_max: 20.0,
            aov_deg: a,
        });
    }
    out
}

/// The methods (with `quick`, approx, exact, bcpf-0.1, bcpf-0.1-near and grid-10).
pub fn specs(quick: bool) -> Vec<Spec> {
    let spec = |name, method, eps_a, grid_eps, small_only| Spec {
        name,
        method,
        eps_a,
        grid_eps,
        small_only,
        selector: Selector::Greedy,
    };
    let all = vec![
        spec("approx", Method::Approx, 0.1, 5.0, true),
        spec("exact", Method::Exact, 0.1, 5.0, true),
        spec("bcpf-0.1", Method::Bcpf, 0.1, 5.0, false),
        Spec {
            selector: Selector::NearOptimal,
            ..spec("bcpf-0.1-near", Method::Bcpf, 0.1, 5.0, false)
        },
        spec("bcpf-0.01", Method::Bcpf, 0.01, 5.0, false),
        spec("grid-10", Method::Grid, 0.1, 10.0, false),
        spec("grid-5", Method::Grid, 0.1, 5.0, false),
        spec("grid-2", Method::Grid, 0.1, 2.0, false),
    ];
    if quick {
        all.into_iter()
            .filter(|s| {
                matches!(
                    s.name,
                    "approx" | "exact" | "bcpf-0.1" | "bcpf-0.1-near" | "grid-10"
                )
            })
            .collect()
    } else {
        all
    }
}

/// Plan every applicable method on `seeds` scenarios per point (seed `k` generates scenario
/// `k`, so every method plans the same ones) and verify every plan; `progress` is called
/// before each plan.
///
/// ```
/// use argus_core::study::{means, points, run, specs};
/// let (points, specs) = (&points(true)[..1], &specs(true)[2..3]); // 10 targets, bcpf-0.1
/// let rows = run(points, specs, 2, |_, _| {}).unwrap();
/// assert_eq!(rows.len(), 2);
/// assert!(rows.iter().all(|r| r.verified && r.drones > 0));
/// assert_eq!(means(&rows)[&("targets", "bcpf-0.1")].len(), 1);
/// ```
pub fn run(
    points: &[Point],
    specs: &[Spec],
    seeds: u64,
    mut progress: impl FnMut(&Point, &Spec),
) -> Result<Vec<Row>, StudyError> {
    let mut rows = Vec::new();
    for point in points {
        for seed in 0..seeds {
            let file = generate(&GenerateOptions {
                targets: point.targets,
                seed,
                r_max: point.r_max,
                aov_deg: point.aov_deg,
                ..Default::default()
            })?;
            let scenario = validate_scenario(&file, "bench").map_err(StudyError::Invalid)?;
            for spec in specs.iter().filter(|s| s.applies(point)) {
                progress(point, spec);
                let started = Instant::now();
                let p = plan(
                    &scenario,
                    &PlanOptions {
                        method: spec.method,
                        eps_a: spec.eps_a,
                        grid_eps: spec.grid_eps,
                        selector: spec.selector,
                        ..Default::default()
                    },
                )?;
                let seconds = started.elapsed().as_secs_f64();
                rows.push(Row {
                    point: *point,
                    seed,
                    method: spec.name,
                    drones: p.cameras.len(),
                    seconds,
                    verified: verify(&scenario, &p).passed(),
                });
            }
        }
    }
    Ok(rows)
}

/// The rows as `bench.csv`: `parameter,value,seed,method,drones,seconds,verified`.
pub fn to_csv(rows: &[Row]) -> String {
    let mut s = String::from("parameter,value,seed,method,drones,seconds,verified\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.6},{}",
            r.point.parameter, r.point.value, r.seed, r.method, r.drones, r.seconds, r.verified
        );
    }
    s
}

/// Mean drones and seconds at one value of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Mean {
    /// The parameter's value.
    pub value: f64,
    /// Mean cameras.
    pub drones: f64,
    /// Mean planning time, s.
    pub seconds: f64,
}

/// Means per (parameter, method), values ascending.
pub type Means = BTreeMap<(&'static str, &'static str), Vec<Mean>>;

/// Mean drones and seconds per (parameter, method, value).
pub fn means(rows: &[Row]) -> Means {
    let mut sums: BTreeMap<(&'static str, &'static str, u64), (Mean, f64)> = BTreeMap::new();
    for r in rows {
        let (m, n) = sums
            .entry((r.point.parameter, r.method, r.point.value.to_bits()))
            .or_default();
        m.value = r.point.value;
        m.drones += r.drones as f64;
        m.seconds += r.seconds;
        *n += 1.0;
    }
    let mut out: Means = BTreeMap::new();
    for ((parameter, method, _), (m, n)) in sums {
        out.entry((parameter, method)).or_default().push(Mean {
            value: m.value,
            drones: m.drones / n,
            seconds: m.seconds / n,
        });
    }
    for v in out.values_mut() {
        v.sort_by(|a, b| a.value.total_cmp(&b.value));
    }
    out
}

/// The means as one markdown table per sweep: mean drones (mean seconds), a column per method.
pub fn summary(points: &[Point], means: &Means, specs: &[Spec]) -> String {
    let mut s = String::new();
    for parameter in ["targets", "r_max", "aov"] {
        let _ = writeln!(s, "\n{parameter}: mean drones (mean seconds)\n");
        let mut header = format!("| {parameter} |");
        let mut rule = String::from("|---|");
        for spec in specs {
            let _ = write!(header, " {} |", spec.name);
            rule.push_str("---|");
        }
        let _ = writeln!(s, "{header}\n{rule}");
        for v in points
            .iter()
            .filter(|p| p.parameter == parameter)
            .map(|p| p.value)
        {
            let mut line = format!("| {v} |");
            for spec in specs {
                let cell = means
                    .get(&(parameter, spec.name))
                    .and_then(|m| m.iter().find(|x| x.value == v));
                match cell {
                    Some(m) => {
                        let _ = write!(line, " {:.1} ({:.3}) |", m.drones, m.seconds);
                    }
                    None => line.push_str(" – |"),
                }
            }
            let _ = writeln!(s, "{line}");
        }
    }
    s
}
