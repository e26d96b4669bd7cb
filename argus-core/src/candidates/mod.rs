//! Candidate camera locations (paper §6.1, the *spatial discretiser*).
//!
//! A generator proposes points; the angular sweep ([`crate::sweep`]) turns each into
//! configurations and the coverage predicate decides what they really cover, so a generator
//! can never make a plan wrong, only better or worse.

mod bcpf;
mod comprehensive;
mod grid;

pub use self::bcpf::BcpfSampling;
pub use self::comprehensive::{aov_arcs, Comprehensive};
pub use self::grid::GridSampling;

use crate::model::Scenario;
use glam::DVec2;

/// A proposed camera location.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// Where the camera would stand.
    pub position: DVec2,
    /// The target whose field proposed it, if any (used to explain uncoverable targets).
    pub source: Option<usize>,
}

/// A spatial discretiser: proposes candidate locations for a scenario.
pub trait CandidateGenerator {
    /// The candidates, in a deterministic order.
    fn candidates(&self, scenario: &Scenario) -> Vec<Candidate>;
}
