//! The set system file (`argus plan --dump-set-system`): the configurations a plan was
//! selected from, so that the selection can be checked, or redone, by other tools.

use super::plan_file::Position;
use crate::model::Scenario;
use crate::sweep::Configuration;
use serde::{Deserialize, Serialize};

/// Every configuration the selector chose from, and the targets they cover.
///
/// ```
/// use argus_core::file::SetSystem;
/// let s: SetSystem = serde_json::from_str(r#"{"targets": ["t1", "t2"],
///   "configurations": [{"position": [0.5, 2.0], "heading_deg": -90.0, "covers": ["t1", "t2"]}]}"#).unwrap();
/// assert_eq!(s.configurations[0].covers.len(), 2);
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetSystem {
    /// Ids of all targets of the scenario, in scenario order (the universe).
    pub targets: Vec<String>,
    /// One per distinct set of covered targets (the least deviating configuration of those
    /// covering it), in the order the sweep produced them.
    pub configurations: Vec<SetConfiguration>,
}

/// One configuration of a [`SetSystem`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetConfiguration {
    /// `[x, y]`, or `[x, y, z]` for 3D plans, metres.
    pub position: Position,
    /// Viewing direction (pan), degrees counter-clockwise from +x.
    pub heading_deg: f64,
    /// 3D: gimbal tilt, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_deg: Option<f64>,
    /// Ids of the targets fully covered from here.
    pub covers: Vec<String>,
}

impl SetSystem {
    /// The universe of `scenario`, with no configurations yet.
    pub fn new(scenario: &Scenario) -> Self {
        SetSystem {
            targets: scenario.targets.iter().map(|t| t.id.clone()).collect(),
            configurations: Vec::new(),
        }
    }

    /// Add a configuration covering the targets of indices `covers`.
    pub fn push(
        &mut self,
        position: Position,
        heading_deg: f64,
        tilt_deg: Option<f64>,
        covers: &[u32],
    ) {
        let covers = covers
            .iter()
            .map(|&t| self.targets[t as usize].clone())
            .collect();
        self.configurations.push(SetConfiguration {
            position,
            heading_deg,
            tilt_deg,
            covers,
        });
    }

    /// The set system of 2D configurations.
    pub fn planar(scenario: &Scenario, configurations: &[Configuration]) -> Self {
        let mut s = SetSystem::new(scenario);
        for c in configurations {
            s.push(c.position.to_array().into(), c.heading_deg, None, &c.covers);
        }
        s
    }
}
