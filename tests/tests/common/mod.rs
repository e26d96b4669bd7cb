//! Helpers shared by the end-to-end tests: run the `argus` binary, read what it wrote.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

/// A shipped dataset.
pub fn dataset(name: &str) -> PathBuf {
    repo().join("datasets").join(name)
}

/// Run `argus` with `args` (the binary built from argus-viewer/src/main.rs).
pub fn argus<I, S>(args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    Command::new(env!("CARGO_BIN_EXE_argus-e2e"))
        .args(args)
        .output()
        .expect("run argus")
}

/// Exit code, stdout and stderr of a run, as text.
pub fn parts(o: &Output) -> (i32, String, String) {
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `argus verify SCENARIO PLAN`: the exit code, and stdout and stderr together.
pub fn verify(scenario: &Path, plan: &Path) -> (i32, String) {
    let (code, out, err) = parts(&argus([
        "verify".as_ref(),
        scenario.as_os_str(),
        plan.as_os_str(),
    ]));
    (code, out + &err)
}

/// `argus plan SCENARIO -o PLAN`: the exit code and stderr.
pub fn plan_to(scenario: &Path, plan: &Path) -> (i32, String) {
    let (code, _, err) = parts(&argus([
        "plan".as_ref(),
        scenario.as_os_str(),
        "-o".as_ref(),
        plan.as_os_str(),
    ]));
    (code, err)
}
