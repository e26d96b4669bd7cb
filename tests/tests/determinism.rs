//! Same input and seed → byte-identical output, whatever the thread count.

mod common;
use common::{argus, dataset, parts};

fn plan_bytes(scenario: &std::path::Path, threads: &str) -> Vec<u8> {
    let o = argus([
        "--threads".as_ref(),
        threads.as_ref(),
        "plan".as_ref(),
        scenario.as_os_str(),
    ]);
    let (code, _, err) = parts(&o);
    assert_eq!(code, 0, "{err}");
    o.stdout
}

#[test]
fn plans_are_byte_identical_with_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let random = dir.path().join("r.json");
    let o = argus([
        "generate",
        "--targets",
        "120",
        "--seed",
        "11",
        "--obstacles",
        "6",
        "-o",
        random.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0));
    // Every shipped dataset (the default near-optimal selection; 3D ones by the slice
    // planner), and a random scenario with walls.
    let mut scenarios: Vec<std::path::PathBuf> = std::fs::read_dir(dataset(""))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    scenarios.sort();
    assert!(scenarios.len() >= 10, "{scenarios:?}");
    scenarios.push(random);
    for s in scenarios {
        let one = plan_bytes(&s, "1");
        assert!(!one.is_empty());
        assert_eq!(one, plan_bytes(&s, "2"), "{}", s.display());
        assert_eq!(one, plan_bytes(&s, "2"), "{} (rerun)", s.display());
    }
}

#[test]
fn generate_is_reproducible_and_seed_dependent() {
    let run = |seed: &str| argus(["generate", "--targets", "50", "--seed", seed]).stdout;
    assert_eq!(run("4"), run("4"));
    assert_ne!(run("4"), run("5"));
}
