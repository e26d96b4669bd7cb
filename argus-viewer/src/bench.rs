//! `argus bench`: the paper's simulation study (§7.2, Table 3, Figs. 11–14), reproduced.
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

use crate::{CliError, Output};
use argus_core::file::{validate_scenario, write_atomic};
use argus_core::generate::{generate, GenerateOptions};
use argus_core::planner::Selector;
use argus_core::{plan, verify, Method, PlanOptions};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The largest scenario `approx` and `exact` are run on.
pub const SMALL: usize = 30;

/// What to run: the arguments of `argus bench`.
#[derive(Debug, Clone, PartialEq, clap::Args)]
pub struct BenchOptions {
    /// Directory for bench.csv, targets.svg, r_max.svg and aov.svg.
    #[arg(long, default_value = "bench", value_name = "DIR")]
    pub out: PathBuf,
    /// Random scenarios per point (the paper: 10).
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub seeds: u64,
    /// Two values per sweep and four methods (approx, exact, bcpf-0.1, grid-10): a smoke
    /// run.
    #[arg(long)]
    pub quick: bool,
}

/// One point of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    parameter: &'static str,
    value: f64,
    targets: usize,
    r_max: f64,
    aov_deg: f64,
}

/// One method of the study.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Spec {
    name: &'static str,
    method: Method,
    eps_a: f64,
    grid_eps: f64,
    small_only: bool,
    selector: Selector,
}

impl Spec {
    /// Whether this method is run at `point` (approx and exact only on small scenarios).
    fn applies(&self, point: &Point) -> bool {
        !self.small_only || point.targets <= SMALL
    }
}

/// One measured plan: a line of `bench.csv`.
#[derive(Debug, Clone, PartialEq)]
struct Row {
    point: Point,
    seed: u64,
    method: &'static str,
    drones: usize,
    seconds: f64,
    verified: bool,
}

fn points(quick: bool) -> Vec<Point> {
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

fn specs(quick: bool) -> Vec<Spec> {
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

/// Run the study, write `bench.csv` and one SVG per sweep into `options.out`, and return a
/// summary table (markdown) for stdout.
pub fn bench(options: &BenchOptions) -> Result<Output, CliError> {
    if options.seeds == 0 {
        return Err(CliError::input("--seeds 0: at least one seed is needed"));
    }
    std::fs::create_dir_all(&options.out)
        .map_err(|e| CliError::input(format!("{}: cannot create: {e}", options.out.display())))?;
    let points = points(options.quick);
    let specs = specs(options.quick);
    let runs: u64 = points
        .iter()
        .map(|p| specs.iter().filter(|s| s.applies(p)).count() as u64)
        .sum::<u64>()
        * options.seeds;
    let bar = ProgressBar::new(runs).with_style(
        ProgressStyle::with_template(
            "{bar:30} {pos}/{len} plans, {elapsed} elapsed, ~{eta} left {msg}",
        )
        .expect("valid template"),
    );
    let mut rows = Vec::new();
    for point in &points {
        for seed in 0..options.seeds {
            let file = generate(&GenerateOptions {
                targets: point.targets,
                seed,
                r_max: point.r_max,
                aov_deg: point.aov_deg,
                ..Default::default()
            })
            .map_err(CliError::input)?;
            let scenario = validate_scenario(&file, "bench")
                .map_err(|p| CliError::input(format!("generated scenario invalid: {p:?}")))?;
            for spec in specs.iter().filter(|s| s.applies(point)) {
                bar.set_message(format!(
                    "{} = {} {}",
                    point.parameter, point.value, spec.name
                ));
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
                )
                .map_err(CliError::input)?;
                let seconds = started.elapsed().as_secs_f64();
                rows.push(Row {
                    point: *point,
                    seed,
                    method: spec.name,
                    drones: p.cameras.len(),
                    seconds,
                    verified: verify(&scenario, &p).passed(),
                });
                bar.inc(1);
            }
        }
    }
    bar.finish_and_clear();

    let csv = options.out.join("bench.csv");
    write_atomic(&csv, to_csv(&rows).as_bytes())
        .map_err(|e| CliError::input(format!("{}: cannot write: {e}", csv.display())))?;
    let means = means(&rows);
    let mut written = vec![csv.display().to_string()];
    for parameter in ["targets", "r_max", "aov"] {
        let path = options.out.join(format!("{parameter}.svg"));
        plot(&path, parameter, &means, &specs)
            .map_err(|e| CliError::input(format!("{}: cannot plot: {e}", path.display())))?;
        written.push(path.display().to_string());
    }
    let failed = rows.iter().filter(|r| !r.verified).count();
    Ok(Output {
        stdout: summary(&points, &means, &specs),
        stderr: format!(
            "{} plans, {} failed verification; wrote {}\n",
            rows.len(),
            failed,
            written.join(", ")
        ),
        code: u8::from(failed > 0),
    })
}

fn to_csv(rows: &[Row]) -> String {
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
struct Mean {
    value: f64,
    drones: f64,
    seconds: f64,
}

/// Means per (parameter, method), values ascending.
type Means = BTreeMap<(&'static str, &'static str), Vec<Mean>>;

fn means(rows: &[Row]) -> Means {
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

fn summary(points: &[Point], means: &Means, specs: &[Spec]) -> String {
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

/// Two charts side by side: mean drones and mean seconds (log scale) against the parameter,
/// one line per method.
fn plot(
    path: &Path,
    parameter: &str,
    means: &Means,
    specs: &[Spec],
) -> Result<(), Box<dyn std::error::Error>> {
    let series: Vec<(usize, &Spec, &Vec<Mean>)> = specs
        .iter()
        .enumerate()
        .filter_map(|(i, s)| means.get(&(parameter, s.name)).map(|m| (i, s, m)))
        .collect();
    let all = series.iter().flat_map(|s| s.2.iter());
    let (mut x0, mut x1, mut d1, mut t0, mut t1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0f64,
        f64::INFINITY,
        0.0f64,
    );
    for &Mean {
        value: x,
        drones: d,
        seconds: t,
    } in all
    {
        x0 = x0.min(x);
        x1 = x1.max(x);
        d1 = d1.max(d);
        t0 = t0.min(t);
        t1 = t1.max(t);
    }
    if !x0.is_finite() {
        return Ok(());
    }
    let pad = ((x1 - x0) * 0.05).max(1.0);
    let label = match parameter {
        "targets" => "targets",
        "r_max" => "r_max (m)",
        _ => "angle of view θ (°)",
    };
    let root = SVGBackend::new(path, (1200, 480)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(600);
    let mut drones = ChartBuilder::on(&left)
        .caption(format!("mean drones vs {label}"), ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(x0 - pad..x1 + pad, 0.0..d1 * 1.1 + 1.0)?;
    drones
        .configure_mesh()
        .x_desc(label)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("drones")
        .draw()?;
    let mut time = ChartBuilder::on(&right)
        .caption(format!("mean planning time vs {label}"), ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            x0 - pad..x1 + pad,
            (t0.max(1e-6) * 0.5..t1.max(1e-5) * 2.0).log_scale(),
        )?;
    time.configure_mesh()
        .x_desc(label)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("seconds (log)")
        .draw()?;
    for (i, spec, m) in series {
        let colour = Palette99::pick(i).to_rgba();
        drones
            .draw_series(LineSeries::new(
                m.iter().map(|p| (p.value, p.drones)),
                colour.stroke_width(2),
            ))?
            .label(spec.name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        drones.draw_series(
            m.iter()
                .map(|p| Circle::new((p.value, p.drones), 3, colour.filled())),
        )?;
        time.draw_series(LineSeries::new(
            m.iter().map(|p| (p.value, p.seconds.max(1e-6))),
            colour.stroke_width(2),
        ))?;
        time.draw_series(
            m.iter()
                .map(|p| Circle::new((p.value, p.seconds.max(1e-6)), 3, colour.filled())),
        )?;
    }
    drones
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
