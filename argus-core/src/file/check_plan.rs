//! The rules a plan file must keep with the scenario it is for.

use super::problems::Problems;
use super::Plan;
use super::Problem;
use crate::model::Scenario;
use std::collections::HashSet;

/// Check a plan against the scenario it claims to be for: names, ids, finite numbers. A plan
/// for another scenario gets that one problem, not one per target id it does not know.
pub fn check_plan(plan: &Plan, scenario: &Scenario) -> Result<(), Vec<Problem>> {
    let mut p = Problems::default();
    if plan.scenario != scenario.name {
        p.add(
            "scenario",
            format!(
                "is \"{}\", but the scenario given is \"{}\"",
                plan.scenario, scenario.name
            ),
        );
        return Err(p.0);
    }
    let targets: HashSet<&str> = scenario.targets.iter().map(|t| t.id.as_str()).collect();
    let mut seen = HashSet::new();
    for (i, c) in plan.cameras.iter().enumerate() {
        let path = format!("cameras[{i}]");
        if !seen.insert(c.id.as_str()) {
            p.add(format!("{path}.id"), format!("\"{}\" is used twice", c.id));
        }
        let position = format!("{path}.position");
        if c.position.coordinates().any(|v| !v.is_finite()) {
            p.add(
                &position,
                format!("is {:?}, expected finite coordinates", c.position.xy),
            );
        }
        if c.position.z.is_some() != scenario.is_3d() {
            p.add(
                position,
                if scenario.is_3d() {
                    "has 2 coordinates, but the scenario is 3D: expected [x, y, z]"
                } else {
                    "has 3 coordinates, but the scenario is 2D: expected [x, y]"
                },
            );
        }
        p.finite(&format!("{path}.heading_deg"), c.heading_deg);
        if let Some(tilt) = c.tilt_deg {
            p.finite(&format!("{path}.tilt_deg"), tilt);
        }
        for (j, t) in c.covers.iter().enumerate() {
            if !targets.contains(t.as_str()) {
                p.add(
                    format!("{path}.covers[{j}]"),
                    format!("\"{t}\" is not a target of the scenario"),
                );
            }
        }
    }
    let cameras: HashSet<&str> = plan.cameras.iter().map(|c| c.id.as_str()).collect();
    let mut routed = HashSet::new();
    let mut sorties = HashSet::new();
    for (i, r) in plan.routes.iter().enumerate() {
        if r.sortie == 0 {
            p.add(format!("routes[{i}].sortie"), "must be at least 1");
        } else if !sorties.insert((r.drone.as_str(), r.sortie)) {
            p.add(
                format!("routes[{i}].sortie"),
                format!("{} has sortie {} twice", r.drone, r.sortie),
            );
        }
        if !(r.start_s.is_finite() && r.start_s >= 0.0) {
            p.add(
                format!("routes[{i}].start_s"),
                format!("is {}, must be finite and ≥ 0", r.start_s),
            );
        }
        for (j, c) in r.cameras.iter().enumerate() {
            let path = format!("routes[{i}].cameras[{j}]");
            if !cameras.contains(c.as_str()) {
                p.add(path, format!("\"{c}\" is not a camera of the plan"));
            } else if !routed.insert(c.as_str()) {
                p.add(path, format!("\"{c}\" is visited twice"));
            }
        }
    }
    for (i, u) in plan.uncoverable.iter().enumerate() {
        if !targets.contains(u.target.as_str()) {
            p.add(
                format!("uncoverable[{i}].target"),
                format!("\"{}\" is not a target of the scenario", u.target),
            );
        }
    }
    if p.0.is_empty() {
        Ok(())
    } else {
        Err(p.0)
    }
}
