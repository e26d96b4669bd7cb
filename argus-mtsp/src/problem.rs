//! What to route: stops, the fleet, the objective, the constraints.

use crate::cost::Cost;

/// A place a drone must visit: how long it stays, and the heading it turns to there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// Time spent at the stop (taking the shot), seconds.
    pub dwell_s: f64,
    /// Heading to turn to at the stop, radians counter-clockwise from +x; `None`: any.
    pub heading: Option<f64>,
}

impl Default for Stop {
    fn default() -> Self {
        Stop {
            dwell_s: 0.0,
            heading: None,
        }
    }
}

/// The drones: how many, and how they move. All drones are alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fleet {
    /// Number of drones, at least 1.
    pub drones: usize,
    /// Cruise speed, m/s.
    pub speed_mps: f64,
    /// Yaw rate when turning to a stop's heading, rad/s.
    pub yaw_rate: f64,
    /// Energy each drone may spend, joules; `None`: unlimited.
    pub battery_j: Option<f64>,
    /// Time every route that visits a stop spends beyond its legs, hovering: taking off and
    /// landing, seconds (default 0). Counted in each such route's time and energy, and so
    /// against its battery.
    pub sortie_s: f64,
}

impl Fleet {
    /// `drones` drones at 1 m/s, turning at 90°/s, unlimited battery.
    pub fn new(drones: usize) -> Self {
        Fleet {
            drones,
            speed_mps: 1.0,
            yaw_rate: std::f64::consts::FRAC_PI_2,
            battery_j: None,
            sortie_s: 0.0,
        }
    }
}

/// Energy use of a drone (paper Table 2, measured on an AR.Drone 2.0). The default is the
/// table as printed, whose 65.63 J/m are its 65.625 W of horizontal motion at 1 m/s; a fleet
/// that cruises at another speed spends [`EnergyModel::cruising`]'s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyModel {
    /// Horizontal motion, joules per metre (65.63 J/m).
    pub j_per_m: f64,
    /// Rotating in place, watts (68.75 W).
    pub rotate_w: f64,
    /// Hovering, watts (61.125 W).
    pub hover_w: f64,
}

/// Table 2's power of horizontal motion, W.
const MOTION_W: f64 = 65.625;

impl EnergyModel {
    /// Table 2's figures for a drone that cruises at `speed_mps`: its 65.625 W of horizontal
    /// motion spread over `speed_mps` metres a second.
    ///
    /// ```
    /// let e = argus_mtsp::EnergyModel::cruising(3.0);
    /// assert!((e.j_per_m - 21.875).abs() < 1e-12);
    /// assert_eq!(e.hover_w, 61.125);
    /// ```
    pub fn cruising(speed_mps: f64) -> Self {
        EnergyModel {
            j_per_m: MOTION_W / speed_mps,
            ..EnergyModel::default()
        }
    }
}

impl Default for EnergyModel {
    fn default() -> Self {
        EnergyModel {
            j_per_m: 65.63,
            rotate_w: 68.75,
            hover_w: 61.125,
        }
    }
}

/// What the routing minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Objective {
    /// The longest route's duration (travel, turning and dwell): the makespan. Ties are broken
    /// by the total.
    #[default]
    MinMax,
    /// The total length of all routes.
    MinSum,
    /// The total energy of all routes ([`EnergyModel`]).
    Energy,
}

impl Objective {
    /// The name used on the command line and in files.
    pub fn name(&self) -> &'static str {
        match self {
            Objective::MinMax => "min-max",
            Objective::MinSum => "min-sum",
            Objective::Energy => "energy",
        }
    }
}

impl std::str::FromStr for Objective {
    type Err = UnknownObjective;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "min-max" => Ok(Objective::MinMax),
            "min-sum" => Ok(Objective::MinSum),
            "energy" => Ok(Objective::Energy),
            other => Err(UnknownObjective(other.to_string())),
        }
    }
}

/// A routing objective that is none of `min-max`, `min-sum` and `energy` (the name given).
///
/// ```
/// let e = "fastest".parse::<argus_mtsp::Objective>().unwrap_err();
/// assert_eq!(e.to_string(), "unknown objective \"fastest\"; expected min-max, min-sum or energy");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown objective \"{0}\"; expected min-max, min-sum or energy")]
pub struct UnknownObjective(pub String);

/// Bounds on how many stops each drone visits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StopBounds {
    /// Every drone visits at least this many stops (1 = "use all drones").
    pub min_stops: usize,
    /// No drone visits more than this many.
    pub max_stops: usize,
}

impl Default for StopBounds {
    fn default() -> Self {
        StopBounds {
            min_stops: 0,
            max_stops: usize::MAX,
        }
    }
}

/// A routing problem. Node 0 is the depot, node `i ≥ 1` is `stops[i − 1]`; `cost` gives the
/// travel distance between nodes.
pub struct Problem {
    /// The stops.
    pub stops: Vec<Stop>,
    /// The fleet.
    pub fleet: Fleet,
    /// What to minimise.
    pub objective: Objective,
    /// Stops per drone.
    pub bounds: StopBounds,
    /// Energy use (for the energy objective, battery budgets and reports).
    pub energy: EnergyModel,
    /// Travel distances between nodes.
    pub cost: Box<dyn Cost>,
}

impl std::fmt::Debug for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Problem")
            .field("stops", &self.stops.len())
            .field("fleet", &self.fleet)
            .field("objective", &self.objective)
            .field("bounds", &self.bounds)
            .finish()
    }
}
