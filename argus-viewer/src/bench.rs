//! `argus bench`: the paper's simulation study ([`argus_core::study`]) run, its rows written
//! as `bench.csv`, one SVG chart per sweep, and the mean table on stdout.

use crate::{CliError, Output};
use argus_core::file::write_atomic;
use argus_core::study::{means, points, run, specs, summary, to_csv, Mean, Means, Spec};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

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
    let rows = run(&points, &specs, options.seeds, |point, spec| {
        bar.set_message(format!(
            "{} = {} {}",
            point.parameter, point.value, spec.name
        ));
        bar.inc(1);
    })
    .map_err(CliError::input)?;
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
