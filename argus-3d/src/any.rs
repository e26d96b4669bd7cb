//! Any scenario, the right planner: the 3D slice planner for scenarios with heights, a 2D
//! method of `argus_core` otherwise ([`plan_any`]), and verification by the predicate of the
//! scenario's kind ([`verify_any`]).

use argus_core::file::{Plan, SetSystem};
use argus_core::names::UnknownName;
use argus_core::planner::{plan_with, PlanError};
use argus_core::{Method, PlanOptions, Scenario, Trace, Verification};
use std::str::FromStr;

/// Which planner to run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Planner {
    /// [`Planner::Slice`] for 3D scenarios ([`Scenario::is_3d`]), BCPF sampling otherwise.
    #[default]
    Auto,
    /// A 2D method of `argus_core`.
    Flat(Method),
    /// The 3D slice planner ([`crate::plan`]); `exact`: the optimum selection over its
    /// configurations (`slice-exact`).
    Slice {
        /// Select with the integer program.
        exact: bool,
    },
}

impl Planner {
    /// Whether this choice runs the 3D slice planner on `scenario`.
    pub fn slices(self, scenario: &Scenario) -> bool {
        match self {
            Planner::Auto => scenario.is_3d(),
            Planner::Flat(_) => false,
            Planner::Slice { .. } => true,
        }
    }

    /// Whether it selects with the integer program whatever `options.selector` says
    /// (`exact`, `slice-exact`).
    pub fn exact(self) -> bool {
        matches!(
            self,
            Planner::Flat(Method::Exact) | Planner::Slice { exact: true }
        )
    }
}

impl FromStr for Planner {
    type Err = UnknownName;

    /// `slice`, `slice-exact`, or a 2D method's name ([`Method`]).
    ///
    /// ```
    /// use argus_3d::Planner;
    /// assert_eq!("slice-exact".parse(), Ok(Planner::Slice { exact: true }));
    /// assert_eq!("grid".parse(), Ok(Planner::Flat(argus_core::Method::Grid)));
    /// assert!("slcie".parse::<Planner>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "slice" => Ok(Planner::Slice { exact: false }),
            "slice-exact" => Ok(Planner::Slice { exact: true }),
            other => other.parse::<Method>().map(Planner::Flat).map_err(|_| {
                UnknownName::new(
                    "method",
                    other,
                    "one of: bcpf, approx, exact, grid, point, slice, slice-exact",
                )
            }),
        }
    }
}

/// What [`plan_any`] made: the plan, the 2D planners' trace (for recordings), and the
/// configurations selected from when asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Planned {
    /// The plan.
    pub plan: Plan,
    /// The 2D planners' internals; `None` from the slice planner.
    pub trace: Option<Trace>,
    /// The configurations the cameras were selected from, when asked for.
    pub set_system: Option<SetSystem>,
}

/// The slice planner's options from the 2D ones: `eps_a`, `eps_r`, `timings`, the selector
/// (the integer program when `exact`, within `time_limit`), and `standoff_m` (its default
/// when `None`).
pub fn slice_options(
    options: &PlanOptions,
    standoff_m: Option<f64>,
    exact: bool,
) -> crate::Options {
    let defaults = crate::Options::default();
    crate::Options {
        eps_a: options.eps_a,
        eps_r: options.eps_r,
        timings: options.timings,
        standoff_m: standoff_m.unwrap_or(defaults.standoff_m),
        selector: options.selector.resolve(exact, options.time_limit),
        ..defaults
    }
}

/// Plan `scenario` with `planner`: the slice planner for 3D scenarios (with
/// [`slice_options`]), else the 2D method (`Auto`: BCPF) with `options`. With `set_system`,
/// also the configurations selected from.
///
/// ```
/// use argus_3d::{plan_any, verify_any, Planner};
/// let plaza = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
/// let courtyard = argus_core::file::read_scenario("../datasets/courtyard.json".as_ref()).unwrap();
/// let options = argus_core::PlanOptions::default();
/// for scenario in [&plaza, &courtyard] {
///     let planned = plan_any(scenario, Planner::Auto, &options, None, false).unwrap();
///     assert!(verify_any(scenario, &planned.plan).passed());
/// }
/// ```
pub fn plan_any(
    scenario: &Scenario,
    planner: Planner,
    options: &PlanOptions,
    standoff_m: Option<f64>,
    set_system: bool,
) -> Result<Planned, PlanError> {
    if planner.slices(scenario) {
        let options = slice_options(options, standoff_m, planner.exact());
        if set_system {
            let (plan, sets) = crate::plan_with_set_system(scenario, &options)?;
            Ok(Planned {
                plan,
                trace: None,
                set_system: Some(sets),
            })
        } else {
            Ok(Planned {
                plan: crate::plan(scenario, &options)?,
                trace: None,
                set_system: None,
            })
        }
    } else {
        let options = PlanOptions {
            method: match planner {
                Planner::Flat(m) => m,
                _ => Method::Bcpf,
            },
            ..options.clone()
        };
        let (plan, trace) = plan_with(scenario, &options, set_system)?;
        let set_system = set_system.then(|| SetSystem::planar(scenario, &trace.set_system));
        Ok(Planned {
            plan,
            trace: Some(trace),
            set_system,
        })
    }
}

/// Verify `plan` with the predicate of the scenario's kind: [`crate::verify()`] when it has
/// heights, [`argus_core::verify()`] otherwise.
pub fn verify_any(scenario: &Scenario, plan: &Plan) -> Verification {
    if scenario.is_3d() {
        crate::verify(scenario, plan)
    } else {
        argus_core::verify(scenario, plan)
    }
}
