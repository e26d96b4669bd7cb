//! # argus-viewer
//!
//! The `argus` command-line tool's commands ([`commands`], [`bench`](mod@bench)), as functions that take
//! parsed arguments and return what to print and the exit code, so they can be tested without
//! a process, and Argus's recordings: Rerun ([`recording`]) and MCAP ([`mcap`]). The binary
//! (`src/main.rs`) only parses flags with clap and calls these.
//!
//! Exit codes: 0 success, 1 a plan failed verification, 2 bad input (file, field and problem
//! named on stderr; nothing written).
//!
//! A command called as the binary calls it:
//!
//! ```
//! use argus_viewer::commands::inspect::{verify, VerifyArgs};
//! let args = VerifyArgs {
//!     scenario: "../datasets/testbed-1.json".into(),
//!     plan: "../datasets/testbed-1.json".into(), // not a plan
//!     tolerance: None,
//! };
//! let e = verify(&args).unwrap_err();
//! assert_eq!(e.code, 2);
//! assert!(e.message.contains("testbed-1.json"), "{}", e.message);
//! ```

pub mod bench;
pub mod commands;
pub mod mcap;
pub mod recording;

/// A failed command: the message for stderr and the exit code.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    /// Exit code: 1 verification failed, 2 bad input.
    pub code: u8,
    /// What went wrong, one problem per line.
    pub message: String,
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CliError {}

impl CliError {
    /// Bad input: exit code 2.
    ///
    /// ```
    /// let e = argus_viewer::CliError::input("--drones 0: at least one drone is needed");
    /// assert_eq!((e.code, e.to_string().as_str()), (2, "--drones 0: at least one drone is needed"));
    /// ```
    pub fn input(message: impl ToString) -> Self {
        CliError {
            code: 2,
            message: message.to_string(),
        }
    }
}

/// What a successful command prints.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Output {
    /// For standard output.
    pub stdout: String,
    /// For standard error (summaries).
    pub stderr: String,
    /// Exit code (0, or 1 when verification failed).
    pub code: u8,
}
