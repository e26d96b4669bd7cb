//! 3D planning time on datasets/plaza-3d.json (its generator, seed 1), with the whole band and,
//! as a same-run baseline, with its lowest altitude alone.

use argus_3d::generate::{plaza, PlazaOptions};
use argus_3d::{plan, Options};
use argus_core::file::validate_scenario;
use argus_core::model::Altitudes;
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let file = plaza(&PlazaOptions::default()).unwrap();
    let band = validate_scenario(&file, "plaza-3d").unwrap();
    let single = argus_core::Scenario {
        altitudes: Altitudes {
            max: band.altitudes.min,
            ..band.altitudes
        },
        ..band.clone()
    };
    let mut g = c.benchmark_group("plan3d");
    g.sample_size(20);
    g.bench_function("plaza-3d band 2-20 m", |b| {
        b.iter(|| plan(&band, &Options::default()).unwrap())
    });
    g.bench_function("plaza-3d single 2 m", |b| {
        b.iter(|| plan(&single, &Options::default()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
