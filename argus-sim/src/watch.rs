//! What a watching drone holds: a configuration ([`Offer`]) and, once sent there, the targets
//! it keeps in view as they move ([`Watch`]).

use crate::path::clear;
use argus_core::geometry::normalize_signed;
use argus_core::Scenario;
use glam::{DVec2, DVec3};

/// How far a drone shifts from its configuration on its own to follow its targets, m.
pub const TRACK_RADIUS_M: f64 = 6.0;

/// A configuration a drone holds, and the targets it keeps in view there.
#[derive(Debug, Clone, PartialEq)]
pub struct Watch {
    /// The configuration's position, m.
    pub position: DVec3,
    /// Its pan, radians.
    pub yaw: f64,
    /// Its gimbal tilt, radians.
    pub tilt: f64,
    /// The targets it covers (indices).
    pub targets: Vec<usize>,
    /// Their midpoints and headings (radians) when it was planned.
    pub anchors: Vec<(DVec2, f64)>,
}

impl Watch {
    /// Where to hold and which way to look now that the targets are where `now` puts them.
    /// The ideal is the configuration carried along with its targets as one rigid group:
    /// turned about their centre by their mean turn and moved with the centre. The drone goes
    /// there when that is within [`TRACK_RADIUS_M`] and the straight way is clear (else as
    /// far along as [`TRACK_RADIUS_M`] allows, or not at all), and looks at the centre as the
    /// ideal would.
    ///
    /// ```
    /// use argus_sim::watch::Watch;
    /// use glam::{DVec2, DVec3};
    /// let mut s = argus_core::file::parse_scenario(r#"{"format": "argus-scenario/1",
    ///     "camera": {"aov_deg": 60, "r_max": 10},
    ///     "targets": [{"id": "t", "a": [0, -0.5], "b": [0, 0.5], "facing": [1, 0]}]}"#,
    ///     "s.json", "s").unwrap();
    /// // A camera 5 m in front of the target, looking back at it.
    /// let w = Watch { position: DVec3::new(5.0, 0.0, 2.0), yaw: std::f64::consts::PI,
    ///     tilt: 0.0, targets: vec![0], anchors: vec![(DVec2::ZERO, 0.0)] };
    /// // The target turns 30° to the left: the camera goes round with it.
    /// s.targets[0] = s.targets[0].moved(DVec2::ZERO, 30f64.to_radians());
    /// let (at, yaw) = w.follow(&s);
    /// assert!((at.truncate() - DVec2::from_angle(30f64.to_radians()) * 5.0).length() < 1e-9);
    /// assert!((yaw - (-150f64).to_radians()).abs() < 1e-9); // 210°, in (−180°, 180°]
    /// ```
    pub fn follow(&self, now: &Scenario) -> (DVec3, f64) {
        let n = self.targets.len();
        if n == 0 {
            return (self.position, self.yaw);
        }
        let centre = |v: &mut dyn Iterator<Item = DVec2>| v.sum::<DVec2>() / n as f64;
        let was = centre(&mut self.anchors.iter().map(|a| a.0));
        let is = centre(&mut self.targets.iter().map(|&t| now.targets[t].midpoint()));
        // The mean turn, as the direction of the mean of unit turns.
        let turn = self
            .targets
            .iter()
            .zip(&self.anchors)
            .map(|(&t, a)| DVec2::from_angle(now.targets[t].pose.to_angle() - a.1))
            .sum::<DVec2>();
        let turn = if turn.length() > 1e-9 {
            turn.to_angle()
        } else {
            0.0
        };
        let home = self.position.truncate();
        let ideal = is + DVec2::from_angle(turn).rotate(home - was);
        let mut at = home + (ideal - home).clamp_length_max(TRACK_RADIUS_M);
        if !clear(now, home, at, self.position.z) {
            at = home;
        }
        // Look at the centre as the ideal pose would.
        let ideal_yaw = self.yaw + turn;
        let (from_ideal, from_here) = (is - ideal, is - at);
        let yaw = if from_ideal.length() > 0.5 && from_here.length() > 0.5 {
            ideal_yaw + normalize_signed(from_here.to_angle() - from_ideal.to_angle())
        } else {
            ideal_yaw
        };
        (at.extend(self.position.z), normalize_signed(yaw))
    }
}

/// A configuration a drone can be sent to.
#[derive(Debug, Clone, PartialEq)]
pub struct Offer {
    /// The drone that holds it or flies to it now.
    pub holder: Option<usize>,
    /// Where, m.
    pub position: DVec3,
    /// Pan, radians.
    pub yaw: f64,
    /// Gimbal tilt, radians.
    pub tilt: f64,
    /// The targets it fully covers (indices, ascending).
    pub covers: Vec<usize>,
}

impl Offer {
    /// The watch that holds this configuration, anchored on the targets' poses in `now`.
    pub fn watch(&self, now: &Scenario) -> Watch {
        Watch {
            position: self.position,
            yaw: self.yaw,
            tilt: self.tilt,
            anchors: self
                .covers
                .iter()
                .map(|&t| (now.targets[t].midpoint(), now.targets[t].pose.to_angle()))
                .collect(),
            targets: self.covers.clone(),
        }
    }
}
