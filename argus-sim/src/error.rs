//! Why a mission cannot be flown.

/// Why a mission cannot be flown.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MissionError {
    /// A leg crosses an obstacle without a height, which cannot be climbed over.
    #[error("no path from {from:?} to {to:?}: obstacle {obstacle} has no height to climb over")]
    Unbounded {
        /// Start of the leg.
        from: [f64; 3],
        /// End of the leg.
        to: [f64; 3],
        /// The obstacle's id.
        obstacle: String,
    },
    /// The plan has no routes.
    #[error("the plan has no routes: plan with a fleet (--drones K) first")]
    NoRoutes,
    /// A take-off pad lies too close to an obstacle or a target for the drones' clearance.
    #[error(
        "fleet.depot: d{drone}'s pad at ({:.1}, {:.1}) is {distance:.2} m from {what}; the drones \
         keep {clearance:.2} m from everything (1 m and four standard deviations of the GNSS \
         error): move the depot (pads are \
         {spacing:.2} m apart, eastwards)",
        pad[0],
        pad[1]
    )]
    Pad {
        /// The drone, from 1.
        drone: usize,
        /// Where its pad is.
        pad: [f64; 2],
        /// What is too close: `obstacle ID` or `target ID`.
        what: String,
        /// How far it is, m.
        distance: f64,
        /// The clearance the drones keep, m.
        clearance: f64,
        /// The pads' spacing, m.
        spacing: f64,
    },
    /// A replan failed.
    #[error("replanning at {t:.1} s: {message}")]
    Replan {
        /// Simulated time, s.
        t: f64,
        /// The planner's error.
        message: String,
    },
}
