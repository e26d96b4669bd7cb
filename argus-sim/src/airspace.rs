//! The airspace a run's drones must stay in, as an autopilot's geofence keeps a real one: a
//! box round everything the mission concerns. A drone outside it has flown away (a runaway
//! setpoint, a controller that lost its drone), which no collision check sees; the run reports
//! it as an [`EventKind::Fence`](crate::EventKind::Fence) breach, a defect like a collision.

use crate::environment::Environment;
use crate::path::{CLEARANCE_M, LAYER_M};
use argus_core::file::Plan;
use argus_core::Scenario;
use glam::{DVec2, DVec3};

/// How far the airspace reaches beyond what a drone is ever sent to, m, horizontally and
/// above the highest cruise layer: room for braking past a goal, giving way and being lifted
/// clear by the separation layer ([`crate::setpoint`]), and the wind's gusts.
pub const FENCE_MARGIN_M: f64 = 10.0;

/// A box in the run's frame (ENU, metres) that the drones must not leave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Airspace {
    /// South-west corner, on the ground.
    pub min: DVec3,
    /// North-east corner at the ceiling.
    pub max: DVec3,
}

impl Airspace {
    /// The airspace of a run of `drones` drones in `scenario` from `pads` (their positions),
    /// flying `plan`'s cameras (if any) and watching at `altitude`.
    ///
    /// Horizontally: the box round the targets (wherever their tracks take them), the
    /// obstacles, the pads and the plan's cameras, widened by the camera's range (a watch's
    /// configurations lie within it of its targets) plus [`FENCE_MARGIN_M`]. Vertically: up
    /// to the highest thing anyone must clear (obstacle and target tops, raised by
    /// `environment`'s vertical error bound), camera or watch altitude, plus the clearance
    /// kept above it, every drone's cruise layer ([`LAYER_M`] apart) and [`FENCE_MARGIN_M`].
    ///
    /// ```
    /// use argus_sim::airspace::Airspace;
    /// use glam::DVec3;
    /// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
    /// let pads = [DVec3::new(50.0, -5.0, 0.0)];
    /// let air = Airspace::of(&s, None, &pads, 2.0, 1, &argus_sim::Environment::CALM);
    /// assert!(air.contains(DVec3::new(50.0, 50.0, 20.0)));
    /// assert!(!air.contains(DVec3::new(50.0, 50.0, 200.0)));
    /// assert!(!air.contains(DVec3::new(500.0, 50.0, 20.0)));
    /// ```
    pub fn of(
        scenario: &Scenario,
        plan: Option<&Plan>,
        pads: &[DVec3],
        altitude: f64,
        drones: usize,
        environment: &Environment,
    ) -> Airspace {
        let mut points: Vec<DVec2> = Vec::new();
        for t in &scenario.targets {
            points.extend([t.a, t.b]);
        }
        for track in &scenario.tracks {
            let half = scenario.targets[track.target].width() / 2.0;
            for k in &track.keys {
                points.extend([k.at - DVec2::splat(half), k.at + DVec2::splat(half)]);
            }
        }
        for o in &scenario.obstacles {
            points.extend(o.points.iter().copied());
        }
        points.extend(pads.iter().map(|p| p.truncate()));
        let mut top = altitude.max(pads.iter().map(|p| p.z).fold(0.0, f64::max));
        if let Some(plan) = plan {
            for c in &plan.cameras {
                points.push(c.position.xy());
                top = top.max(c.position.z.unwrap_or(altitude));
            }
        }
        if scenario.is_3d() {
            top = top.max(scenario.altitudes.max);
        }
        let raise = environment.vertical_error_bound_m();
        for o in &scenario.obstacles {
            top = top.max(o.height.unwrap_or(0.0) + raise);
        }
        for t in &scenario.targets {
            top = top.max(t.base + t.height.unwrap_or(0.0) + raise);
        }
        let (lo, hi) = points.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let reach = scenario.camera.r_max + FENCE_MARGIN_M + environment.error_bound_m();
        let ceiling = top
            + CLEARANCE_M
            + environment.error_bound_m()
            + drones as f64 * LAYER_M
            + FENCE_MARGIN_M;
        Airspace {
            min: (lo - reach).extend(f64::NEG_INFINITY),
            max: (hi + reach).extend(ceiling),
        }
    }

    /// Whether `p` is inside (the faces included).
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn walled() -> Scenario {
        argus_core::file::parse_scenario(
            r#"{"format": "argus-scenario/1",
            "camera": {"aov_deg": 60, "r_max": 10},
            "targets": [{"id": "t", "a": [20, 0], "b": [21, 0], "height": 1.8}],
            "obstacles": [{"id": "w", "points": [[0, 5], [10, 5]], "height": 30}]}"#,
            "s.json",
            "s",
        )
        .unwrap()
    }

    #[test]
    fn the_ceiling_clears_the_tallest_obstacle_every_cruise_layer_and_the_margin() {
        let pads = [DVec3::ZERO];
        let air = Airspace::of(&walled(), None, &pads, 2.0, 5, &Environment::CALM);
        assert_eq!(
            air.max.z,
            30.0 + CLEARANCE_M + 5.0 * LAYER_M + FENCE_MARGIN_M
        );
        // From the pad at x = 0 to the target's end at x = 21, widened by range and margin.
        assert_eq!(air.min.x, -20.0);
        assert_eq!(air.max.x, 41.0);
        assert!(air.contains(DVec3::new(10.0, 5.0, 40.0)));
        assert!(!air.contains(DVec3::new(10.0, 5.0, 47.0)));
    }

    #[test]
    fn navigation_error_widens_it() {
        let pads = [DVec3::ZERO];
        let calm = Airspace::of(&walled(), None, &pads, 2.0, 1, &Environment::CALM);
        let env = Environment {
            gnss_sigma_m: 1.0,
            gnss_vertical_sigma_m: 1.5,
            ..Environment::CALM
        };
        let rough = Airspace::of(&walled(), None, &pads, 2.0, 1, &env);
        assert!(rough.max.z > calm.max.z + env.vertical_error_bound_m());
        assert!(rough.max.x > calm.max.x && rough.min.y < calm.min.y);
    }

    #[test]
    fn a_walker_s_whole_track_is_inside() {
        let s = argus_core::file::parse_scenario(
            r#"{"format": "argus-scenario/1",
            "camera": {"aov_deg": 60, "r_max": 5},
            "targets": [{"id": "t", "a": [0, 0], "b": [1, 0]}],
            "tracks": [{"target": "t", "waypoints": [{"t": 100, "at": [200, 0]}]}]}"#,
            "s.json",
            "s",
        )
        .unwrap();
        let air = Airspace::of(&s, None, &[DVec3::ZERO], 2.0, 1, &Environment::CALM);
        assert!(air.contains(DVec3::new(210.0, 0.0, 2.0)));
        assert!(!air.contains(DVec3::new(220.0, 0.0, 2.0)));
    }
}
