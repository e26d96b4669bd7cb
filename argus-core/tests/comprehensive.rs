//! Theorem 2 of the paper, checked: every subset of targets that some camera position covers
//! is covered (or exceeded) by a configuration at a comprehensive candidate.

use argus_core::candidates::{CandidateGenerator, Comprehensive, GridSampling};
use argus_core::file::validate_scenario;
use argus_core::generate::{generate, GenerateOptions};
use argus_core::sweep::sweep;
use argus_core::{Coverage, Scenario};
use std::collections::BTreeSet;

fn cover_sets(scenario: &Scenario, gen: &dyn CandidateGenerator) -> Vec<BTreeSet<u32>> {
    let coverage = Coverage::new(scenario);
    gen.candidates(scenario)
        .iter()
        .flat_map(|c| sweep(&coverage, c.position))
        .map(|c| c.covers.into_iter().collect())
        .collect()
}

/// Crowded random scenarios (so fields overlap and occlude each other), probed by a fine grid:
/// no subset the grid finds is missing from the comprehensive set. (Seeds 35, 37 and 39 have
/// subsets that only the CPF–CPF crossings find: without them this test fails.)
#[test]
fn fine_grid_finds_nothing_the_comprehensive_set_misses() {
    let mut grid_sets = 0;
    for seed in 30..42u64 {
        let f = generate(&GenerateOptions {
            targets: 8,
            seed,
            width: 8.0,
            height: 8.0,
            target_width: 1.0,
            aov_deg: [40.0, 60.0, 100.0, 140.0][seed as usize % 4],
            r_max: 4.0,
            obstacles: 1,
            clearance: 0.1,
        })
        .unwrap();
        let s = validate_scenario(&f, "crowded").unwrap();
        let ours = cover_sets(&s, &Comprehensive::default());
        let fine = cover_sets(&s, &GridSampling { eps: 0.03 });
        let ours: BTreeSet<_> = ours.into_iter().collect();
        let fine: BTreeSet<_> = fine.into_iter().collect();
        grid_sets += fine.len();
        for want in &fine {
            assert!(
                ours.iter().any(|have| have.is_superset(want)),
                "seed {seed}: the grid covers {want:?} from one place, no comprehensive candidate does"
            );
        }
    }
    assert!(grid_sets > 30, "{grid_sets}");
}
