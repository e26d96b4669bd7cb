//! What a watching drone holds: a configuration ([`Offer`]) and, once sent there, the targets
//! it keeps in view as they move ([`Watch`]).

use crate::pace::BRAKE_MPS2;
use crate::path::{clear_beside, CLEARANCE_M};
use argus_core::geometry::normalize_signed;
use argus_core::Scenario;
use glam::{DVec2, DVec3};

/// A configuration this close to a drone whose way there is one straight leg is left to the
/// watch itself to reach, without a transit before it ([`crate::approach::tasks_to`]), m.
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
    /// When the anchors were observed, s.
    pub since_s: f64,
    /// How far the straight moves of the drone keep from everything, m: the path clearance
    /// and the distance it needs to stop from cruise speed ([`Watch::clearance_for`]).
    pub clearance_m: f64,
}

impl Watch {
    /// The clearance of a watch flown at `speed_mps`: [`CLEARANCE_M`] and the braking
    /// distance at [`BRAKE_MPS2`], so that a drone re-tasked at speed stops short of what its
    /// new way passes.
    ///
    /// ```
    /// assert_eq!(argus_sim::watch::Watch::clearance_for(4.0), 1.0 + 4.0);
    /// ```
    pub fn clearance_for(speed_mps: f64) -> f64 {
        CLEARANCE_M + speed_mps * speed_mps / (2.0 * BRAKE_MPS2)
    }

    /// The targets' motion since the anchors: where their centre was and is now, and how far
    /// they have turned (radians): the mean of their headings' turns (a circular mean), the
    /// turn that keeps a camera where it was in front of them.
    fn motion(&self, now: &Scenario) -> (DVec2, DVec2, f64) {
        let n = self.targets.len() as f64;
        let was = self.anchors.iter().map(|a| a.0).sum::<DVec2>() / n;
        let is = self
            .targets
            .iter()
            .map(|&t| now.targets[t].midpoint())
            .sum::<DVec2>()
            / n;
        let turned: DVec2 = self
            .targets
            .iter()
            .zip(&self.anchors)
            .map(|(&t, a)| DVec2::from_angle(now.targets[t].pose.to_angle() - a.1))
            .sum();
        let turn = if turned.length() > 1e-9 {
            turned.y.atan2(turned.x)
        } else {
            0.0
        };
        (was, is, turn)
    }

    /// Where to hold and which way to look now that the targets are where `now` puts them,
    /// for a drone whose setpoint is at `from`: the configuration carried along with its
    /// targets' centre and turned about it as far as they have turned (the mean of their
    /// headings' turns), its pan turned with them, so that it stays where it was in front of
    /// them (a watch whose targets have all left it stays where it is). The drone goes there
    /// when the straight way from `from` is clear by [`Watch::clearance_m`] at the lower of
    /// the two altitudes ([`clear_beside`]); else it holds where it is.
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
    ///     tilt: 0.0, targets: vec![0], anchors: vec![(DVec2::ZERO, 0.0)], since_s: 0.0,
    ///     clearance_m: 1.0 };
    /// // The target turns 30° to the left: the camera goes round with it.
    /// s.targets[0] = s.targets[0].moved(DVec2::ZERO, 30f64.to_radians());
    /// let (at, yaw) = w.follow(&s, w.position);
    /// assert!((at.truncate() - DVec2::from_angle(30f64.to_radians()) * 5.0).length() < 1e-9);
    /// assert!((yaw - (-150f64).to_radians()).abs() < 1e-9); // 210°, in (−180°, 180°]
    /// ```
    pub fn follow(&self, now: &Scenario, from: DVec3) -> (DVec3, f64) {
        // A watch whose targets have all left it stays where it is.
        let (was, is, turn) = if self.targets.is_empty() {
            (DVec2::ZERO, DVec2::ZERO, 0.0)
        } else {
            self.motion(now)
        };
        let ideal = is + DVec2::from_angle(turn).rotate(self.position.truncate() - was);
        let there = ideal.extend(self.position.z);
        let ok = clear_beside(now, from, there, self.clearance_m);
        let at = if ok { ideal } else { from.truncate() };
        (
            at.extend(self.position.z),
            normalize_signed(self.yaw + turn),
        )
    }

    /// The targets' mean velocity between the anchors (at [`Watch::since_s`]) and `now` (at
    /// `t`), m/s: what a drone in formation moves with. Zero until half a second has passed.
    pub fn velocity(&self, now: &Scenario, t: f64) -> DVec2 {
        let dt = t - self.since_s;
        if self.targets.is_empty() || dt < 0.5 {
            return DVec2::ZERO;
        }
        let (was, is, _) = self.motion(now);
        (is - was) / dt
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
    /// The watch that holds this configuration, anchored on the targets' poses in `now` at
    /// time `t`, its straight moves `clearance_m` clear of everything.
    pub fn watch(&self, now: &Scenario, t: f64, clearance_m: f64) -> Watch {
        Watch {
            since_s: t,
            clearance_m,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_watch_whose_targets_have_left_holds_unless_its_way_is_clear() {
        let s = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
        // Across building3 at 4 m (as `clear_beside`'s example has it): the drone holds where
        // it is instead of flying straight through, targets or none.
        let (from, to) = (DVec3::new(10.0, 40.0, 4.0), DVec3::new(45.0, 40.0, 4.0));
        let w = Watch {
            position: to,
            yaw: 0.0,
            tilt: 0.0,
            targets: vec![],
            anchors: vec![],
            since_s: 0.0,
            clearance_m: 5.0,
        };
        assert_eq!(w.follow(&s, from).0, from);
        // Beside the plaza, over open ground, it goes.
        let (from, to) = (DVec3::new(-10.0, 40.0, 4.0), DVec3::new(-10.0, 60.0, 4.0));
        let w = Watch { position: to, ..w };
        assert_eq!(w.follow(&s, from).0, to);
    }
}
