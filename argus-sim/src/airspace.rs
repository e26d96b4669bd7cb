//! The airspace a run's drones must stay in, as an autopilot's geofence keeps a real one: a
//! box round everything the mission concerns. A drone outside it has flown away (a runaway
//! setpoint, a controller that lost its drone), which no collision check sees; the run reports
//! it as an [`EventKind::Fence`](crate::EventKind::Fence) breach, a defect like a collision.

use crate::mission::Task;
use crate::options::SimOptions;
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
    /// South-west corner. Its z is −∞: there is no floor, since the ground is a collider and
    /// touching anything is logged as a collision.
    pub min: DVec3,
    /// North-east corner at the ceiling.
    pub max: DVec3,
}

impl Airspace {
    /// The airspace of a run of `o`'s fleet in `scenario` with `tasks` (one list a drone),
    /// flying `plan`'s cameras (if any).
    ///
    /// Horizontally: the box round the targets (wherever their tracks take them), the
    /// obstacles, the pads, the plan's cameras and every point the tasks fly through, widened
    /// by [`FENCE_MARGIN_M`] and the navigation error bound, and where the targets move by the
    /// camera's range as well (a watch's configurations lie within it of its targets).
    /// Vertically: up to the highest thing anyone must clear (obstacle and target tops,
    /// raised by the vertical error bound), camera, watch or transit altitude, plus the
    /// clearance kept above it, every drone's cruise layer ([`LAYER_M`] apart) and
    /// [`FENCE_MARGIN_M`]. `argus export` writes this box as the missions' geofence.
    ///
    /// ```
    /// use argus_sim::{airspace::Airspace, mission::Task, SimOptions};
    /// use glam::DVec3;
    /// let s = argus_core::file::read_scenario("../datasets/plaza-walk.json".as_ref()).unwrap();
    /// let o = SimOptions { depot: DVec3::new(50.0, -5.0, 0.0), ..Default::default() };
    /// let air = Airspace::of(&s, None, &[vec![Task::Land]], &o);
    /// assert!(air.contains(DVec3::new(50.0, 50.0, 20.0)));
    /// assert!(!air.contains(DVec3::new(50.0, 50.0, 200.0)));
    /// assert!(!air.contains(DVec3::new(500.0, 50.0, 20.0)));
    /// ```
    pub fn of(
        scenario: &Scenario,
        plan: Option<&Plan>,
        tasks: &[Vec<Task>],
        o: &SimOptions,
    ) -> Airspace {
        let environment = &o.environment;
        let pads: Vec<DVec3> = (0..tasks.len()).map(|k| o.pads().of(k)).collect();
        let mut points: Vec<DVec3> = Vec::new();
        for t in &scenario.targets {
            points.extend([t.a, t.b].map(|p| p.extend(0.0)));
        }
        for track in &scenario.tracks {
            let half = scenario.targets[track.target].width() / 2.0;
            for k in &track.keys {
                let corners = [k.at - DVec2::splat(half), k.at + DVec2::splat(half)];
                points.extend(corners.map(|p| p.extend(0.0)));
            }
        }
        for obstacle in &scenario.obstacles {
            points.extend(obstacle.points.iter().map(|p| p.extend(0.0)));
        }
        points.extend(&pads);
        points.push(pads.first().copied().unwrap_or(o.depot) + DVec3::Z * o.altitude);
        if let Some(plan) = plan {
            for c in &plan.cameras {
                points.push(c.position.xy().extend(c.position.z.unwrap_or(o.altitude)));
            }
        }
        for task in tasks.iter().flatten() {
            if let Task::Fly { points: way, .. } = task {
                points.extend(way);
            }
        }
        if scenario.is_3d() {
            points.push(DVec3::new(o.depot.x, o.depot.y, scenario.altitudes.max));
        }
        let raise = environment.vertical_error_bound_m();
        let tops = scenario
            .obstacles
            .iter()
            .map(|obstacle| obstacle.height.unwrap_or(0.0))
            .chain(
                scenario
                    .targets
                    .iter()
                    .map(|t| t.base + t.height.unwrap_or(0.0)),
            )
            .map(|top| top + raise);
        let top = points.iter().map(|p| p.z).chain(tops).fold(0.0, f64::max);
        let (lo, hi) = points.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(p.truncate()), hi.max(p.truncate())),
        );
        let range = if scenario.moving() {
            scenario.camera.r_max
        } else {
            0.0
        };
        let reach = range + FENCE_MARGIN_M + environment.error_bound_m();
        let ceiling = top
            + CLEARANCE_M
            + environment.error_bound_m()
            + tasks.len() as f64 * LAYER_M
            + FENCE_MARGIN_M;
        Airspace {
            min: (lo - reach).extend(f64::NEG_INFINITY),
            max: (hi + reach).extend(ceiling),
        }
    }

    /// The box's corners seen from above, counter-clockwise from the south-west one.
    pub fn corners(&self) -> [DVec2; 4] {
        let (lo, hi) = (self.min.truncate(), self.max.truncate());
        [lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y)]
    }

    /// Whether `p` is inside (the faces included).
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Environment;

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

    fn idle(drones: usize) -> Vec<Vec<Task>> {
        vec![vec![Task::Land]; drones]
    }

    #[test]
    fn the_ceiling_clears_the_tallest_obstacle_every_cruise_layer_and_the_margin() {
        let o = SimOptions::default();
        let air = Airspace::of(&walled(), None, &idle(5), &o);
        assert_eq!(
            air.max.z,
            30.0 + CLEARANCE_M + 5.0 * LAYER_M + FENCE_MARGIN_M
        );
        // From the first pad at x = 0 to the target's end at x = 21, standing targets: the
        // margin only.
        assert_eq!(air.min.x, -FENCE_MARGIN_M);
        assert_eq!(air.max.x, 21.0 + FENCE_MARGIN_M);
        assert!(air.contains(DVec3::new(10.0, 5.0, 40.0)));
        assert!(!air.contains(DVec3::new(10.0, 5.0, 47.0)));
    }

    #[test]
    fn navigation_error_widens_it() {
        let calm = Airspace::of(&walled(), None, &idle(1), &SimOptions::default());
        let env = Environment {
            gnss_sigma_m: 1.0,
            gnss_vertical_sigma_m: 1.5,
            ..Environment::CALM
        };
        let o = SimOptions {
            environment: env,
            ..SimOptions::default()
        };
        let rough = Airspace::of(&walled(), None, &idle(1), &o);
        assert!(rough.max.z > calm.max.z + env.vertical_error_bound_m());
        assert!(rough.max.x > calm.max.x && rough.min.y < calm.min.y);
    }

    #[test]
    fn a_walker_s_whole_track_and_the_camera_s_range_about_it_are_inside() {
        let s = argus_core::file::parse_scenario(
            r#"{"format": "argus-scenario/1",
            "camera": {"aov_deg": 60, "r_max": 5},
            "targets": [{"id": "t", "a": [0, 0], "b": [1, 0]}],
            "tracks": [{"target": "t", "waypoints": [{"t": 100, "at": [200, 0]}]}]}"#,
            "s.json",
            "s",
        )
        .unwrap();
        let air = Airspace::of(&s, None, &idle(1), &SimOptions::default());
        assert!(air.contains(DVec3::new(214.0, 0.0, 2.0)));
        assert!(!air.contains(DVec3::new(216.0, 0.0, 2.0)));
    }

    #[test]
    fn every_point_a_task_flies_through_is_inside() {
        let far = DVec3::new(-40.0, 60.0, 50.0);
        let tasks = vec![vec![Task::Fly {
            from: DVec3::ZERO,
            points: vec![far],
        }]];
        let air = Airspace::of(&walled(), None, &tasks, &SimOptions::default());
        assert!(air.contains(far));
        assert_eq!(air.min.x, far.x - FENCE_MARGIN_M);
        assert_eq!(air.max.z, 50.0 + CLEARANCE_M + LAYER_M + FENCE_MARGIN_M);
        let [sw, se, ne, nw] = air.corners();
        assert!(sw.x < se.x && se.y < ne.y && nw.x < ne.x && sw.y == se.y);
    }
}
