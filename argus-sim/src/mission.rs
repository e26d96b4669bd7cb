//! What each drone does: take off from its pad, fly to each of its cameras along a path that
//! climbs over every obstacle on the way, turn to the planned heading, hold for the dwell time
//! and capture, then fly back and land.

pub use crate::error::MissionError;
use crate::path::{inside, path_within};
use crate::watch::Watch;
use argus_core::file::{by_drone, Plan, Route};
use argus_core::geometry::point_segment_distance;
use argus_core::Scenario;
use glam::{DVec2, DVec3};

/// Least spacing of the take-off pads, m: with a perfect estimate drone k starts
/// `k · PAD_SPACING_M` east of the depot ([`Pads`]).
pub const PAD_SPACING_M: f64 = 1.5;

/// One thing a drone does.
#[derive(Debug, Clone, PartialEq)]
pub enum Task {
    /// Fly from `from` through `points` at cruise speed, then stop at the last one. Every leg,
    /// the first from `from`, is what was checked clear: a drone set aside from one (to keep
    /// it apart from another) is put back onto it.
    Fly {
        /// Where the transit starts: the drone's setpoint when it begins.
        from: DVec3,
        /// The points flown through, ending at the goal.
        points: Vec<DVec3>,
    },
    /// Turn to `yaw` (radians) where it is, tilt the gimbal to `tilt`, hold `dwell_s`, then
    /// capture for plan camera `camera`.
    Capture {
        /// Index into `plan.cameras`.
        camera: usize,
        /// Heading, radians.
        yaw: f64,
        /// Gimbal tilt, radians.
        tilt: f64,
        /// Hold time before the shot, s.
        dwell_s: f64,
    },
    /// Hold a configuration and keep its targets in view as they move, until re-tasked
    /// ([`crate::surveil`](mod@crate::surveil)).
    Track(Box<Watch>),
    /// Descend to the pad and switch the motors off.
    Land,
    /// Stay on the pad, motors off, while the battery is swapped (`s` seconds); the next
    /// task takes off on the fresh battery.
    Swap {
        /// How long the swap takes, s.
        s: f64,
    },
}

/// Where the drones take off and land: drone k's pad is `k · spacing_m` east of the depot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pads {
    /// The first drone's pad, m.
    pub depot: DVec3,
    /// How far apart neighbouring pads are, m.
    pub spacing_m: f64,
}

impl Pads {
    /// Pads [`PAD_SPACING_M`] apart from `depot` on.
    pub fn new(depot: DVec3) -> Self {
        Pads {
            depot,
            spacing_m: PAD_SPACING_M,
        }
    }

    /// The pad of drone `k`.
    pub fn of(&self, k: usize) -> DVec3 {
        self.depot + DVec3::X * (self.spacing_m * k as f64)
    }

    /// Check that the pads of `drones` drones keep `clearance` metres from every obstacle and
    /// target: a drone taking off or landing drifts as far as its navigation error, beside
    /// whatever stands next to its pad.
    ///
    /// ```
    /// let s = argus_core::file::read_scenario("../datasets/plaza-3d.json".as_ref()).unwrap();
    /// use glam::DVec3;
    /// use argus_sim::mission::{MissionError, Pads};
    /// assert!(Pads::new(DVec3::ZERO).check(&s, 3, 3.0).is_ok());
    /// // Beside building5's south-west wall, 1.6 m away.
    /// let e = Pads::new(DVec3::new(50.0, 50.0, 0.0)).check(&s, 3, 3.0).unwrap_err();
    /// assert!(matches!(e, MissionError::Pad { drone: 1, .. }), "{e}");
    /// ```
    pub fn check(
        &self,
        scenario: &Scenario,
        drones: usize,
        clearance: f64,
    ) -> Result<(), MissionError> {
        for k in 0..drones {
            let p = self.of(k).truncate();
            if let Some((distance, what)) = nearest(scenario, p).filter(|(d, _)| *d < clearance) {
                return Err(MissionError::Pad {
                    drone: k + 1,
                    pad: p.to_array(),
                    what,
                    distance,
                    clearance,
                    spacing: self.spacing_m,
                });
            }
        }
        Ok(())
    }

    /// Where drone `k` comes down while drones stand on the ground at `standing` (their
    /// estimates; its own left out): its pad, unless one of them stands nearer than
    /// `keep_out_m` to it (a landing drone drifts in gusts, and one may have come down next
    /// to its pad); then the nearest point of rings about the pad, every half a pad spacing
    /// out to four spacings, sixteen to a ring, that keeps `keep_out_m` from each of them and
    /// `clearance` from every obstacle and target. A flying drone keeps off a standing one,
    /// so a drone whose pad is taken could otherwise never land. The pad when none is free.
    ///
    /// ```
    /// use argus_core::{Camera, Scenario};
    /// use argus_sim::mission::Pads;
    /// use glam::DVec3;
    /// let pads = Pads::new(DVec3::ZERO);
    /// let open = Scenario::new("open", Camera::new_deg(90.0, 10.0));
    /// // Drone 2's pad is free while drone 1 stands on its own.
    /// assert_eq!(pads.touchdown(1, &[pads.of(0)], 1.1, &open, 1.0), pads.of(1));
    /// // Drone 1 came down 0.8 m east, 0.7 m from drone 2's pad: drone 2 lands 0.75 m on.
    /// let beside = pads.touchdown(1, &[DVec3::new(0.8, 0.0, 0.0)], 1.1, &open, 1.0);
    /// assert!(beside.distance(pads.of(1)) == 0.75 && beside.distance(DVec3::new(0.8, 0.0, 0.0)) >= 1.1);
    /// ```
    pub fn touchdown(
        &self,
        k: usize,
        standing: &[DVec3],
        keep_out_m: f64,
        scenario: &Scenario,
        clearance: f64,
    ) -> DVec3 {
        let pad = self.of(k);
        let free = |p: DVec3| {
            standing
                .iter()
                .all(|s| s.truncate().distance(p.truncate()) >= keep_out_m)
        };
        if free(pad) {
            return pad;
        }
        (1..=8)
            .flat_map(|ring| {
                (0..16).map(move |i| {
                    let at = DVec2::from_angle(i as f64 * std::f64::consts::TAU / 16.0);
                    pad + (at * self.spacing_m * 0.5 * ring as f64).extend(0.0)
                })
            })
            .find(|&p| {
                free(p) && nearest(scenario, p.truncate()).is_none_or(|(d, _)| d >= clearance)
            })
            .unwrap_or(pad)
    }
}

/// How far `p` is from the nearest obstacle (0 inside a closed one) or target, and which.
fn nearest(scenario: &Scenario, p: DVec2) -> Option<(f64, String)> {
    let obstacles = scenario.obstacles.iter().flat_map(|o| {
        let within = o.closed && inside(&o.points, p);
        o.edges().map(move |e| {
            let d = if within {
                0.0
            } else {
                point_segment_distance(p, &e)
            };
            (d, format!("obstacle {}", o.id))
        })
    });
    let targets = scenario.targets.iter().map(|t| {
        (
            point_segment_distance(p, &t.segment()),
            format!("target {}", t.id),
        )
    });
    obstacles.chain(targets).min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The tasks of every drone of `plan.routes`, in order ([`by_drone`]): each sortie flown
/// from the drone's pad and back, with a battery swap of `swap_s` between two sorties.
/// Cameras of 2D plans fly at `altitude`.
pub fn missions(
    scenario: &Scenario,
    plan: &Plan,
    pads: Pads,
    altitude: f64,
    dwell_s: f64,
    swap_s: f64,
    clearance_m: f64,
) -> Result<Vec<Vec<Task>>, MissionError> {
    if plan.routes.is_empty() {
        return Err(MissionError::NoRoutes);
    }
    let index = |id: &str| plan.cameras.iter().position(|c| c.id == id);
    let layers = layers(&plan.routes);
    by_drone(&plan.routes)
        .iter()
        .enumerate()
        .map(|(k, sorties)| {
            let leg = Leg {
                scenario,
                plan,
                drone: layers[k],
                home: pads.of(k),
                altitude,
                dwell_s,
                clearance_m,
            };
            let mut tasks = Vec::new();
            for (i, route) in sorties.iter().enumerate() {
                if i > 0 {
                    tasks.push(Task::Swap { s: swap_s });
                }
                let cameras: Vec<usize> = route.cameras.iter().filter_map(|id| index(id)).collect();
                tasks.extend(leg.tasks(pads.of(k), &cameras)?);
            }
            Ok(tasks)
        })
        .collect()
}

/// Each drone's cruise layers for a fleet's `routes` ([`by_drone`]), as `(rank, of)` for
/// [`path`](crate::path::path): the drones that fly are ranked in order and share the layers
/// among themselves only, so that drones left on their pads do not spread the flying ones'
/// layers apart. A drone that did not fly at first and takes over later shares its rank's
/// layers with a flying one (the separation of [`crate::setpoint`] keeps them apart if they
/// meet).
///
/// ```
/// use argus_core::file::Route;
/// let route = |drone: &str, sortie, cameras: &[&str]| Route { drone: drone.into(), sortie,
///     start_s: 0.0, cameras: cameras.iter().map(|c| c.to_string()).collect(),
///     arrivals_s: vec![], length_m: 0.0, time_s: 0.0, energy_j: 0.0 };
/// let routes = [route("d1", 1, &["c1"]), route("d2", 1, &[]), route("d3", 1, &["c2"]),
///     route("d3", 2, &["c3"])];
/// assert_eq!(argus_sim::mission::layers(&routes), vec![(0, 2), (1, 2), (1, 2)]);
/// ```
pub fn layers(routes: &[Route]) -> Vec<(usize, usize)> {
    let flies: Vec<bool> = by_drone(routes)
        .iter()
        .map(|d| d.iter().any(|r| !r.cameras.is_empty()))
        .collect();
    let flying = flies.iter().filter(|&&f| f).count().max(1);
    let mut rank = 0;
    flies
        .iter()
        .enumerate()
        .map(|(k, &f)| {
            if f {
                rank += 1;
                (rank - 1, flying)
            } else {
                (k % flying, flying)
            }
        })
        .collect()
}

/// What a drone's task list is made from.
#[derive(Debug, Clone, Copy)]
pub struct Leg<'a> {
    /// The scenario flown in.
    pub scenario: &'a Scenario,
    /// The plan whose cameras are visited.
    pub plan: &'a Plan,
    /// Drone index and fleet size (for the cruise layers).
    pub drone: (usize, usize),
    /// The drone's pad.
    pub home: DVec3,
    /// Altitude of 2D plans' cameras.
    pub altitude: f64,
    /// Hold time before each shot.
    pub dwell_s: f64,
    /// Clearance of the transits from everything, m ([`CLEARANCE_M`](crate::path::CLEARANCE_M) unless the navigation
    /// error needs more).
    pub clearance_m: f64,
}

impl Leg<'_> {
    /// Where camera `c` is flown to.
    pub fn position(&self, c: usize) -> DVec3 {
        self.plan.cameras[c].position.with_altitude(self.altitude)
    }

    /// From `from`, visit `cameras` in order (fly, capture), fly back above the pad and land.
    pub fn tasks(&self, from: DVec3, cameras: &[usize]) -> Result<Vec<Task>, MissionError> {
        let mut tasks = Vec::new();
        let mut at = from;
        for &c in cameras {
            let cam = &self.plan.cameras[c];
            let p = self.position(c);
            tasks.push(Task::Fly {
                from: at,
                points: path_within(self.scenario, at, p, self.drone, self.clearance_m)?,
            });
            tasks.push(Task::Capture {
                camera: c,
                yaw: cam.heading_deg.to_radians(),
                tilt: cam.tilt_deg.unwrap_or(0.0).to_radians(),
                dwell_s: self.dwell_s,
            });
            at = p;
        }
        if !cameras.is_empty() || at.distance(from) > 0.0 {
            tasks.extend(homeward(
                self.scenario,
                at,
                self.home,
                self.altitude,
                self.drone,
                self.clearance_m,
            )?);
        } else {
            tasks.push(Task::Land);
        }
        Ok(tasks)
    }
}

/// Fly from `from` to above `home` (at `altitude`, at least 1 m) and land there.
pub fn homeward(
    scenario: &Scenario,
    from: DVec3,
    home: DVec3,
    altitude: f64,
    layer: (usize, usize),
    clearance_m: f64,
) -> Result<Vec<Task>, MissionError> {
    let above = home + DVec3::Z * altitude.max(1.0);
    Ok(vec![
        Task::Fly {
            from,
            points: path_within(scenario, from, above, layer, clearance_m)?,
        },
        Task::Land,
    ])
}

/// The cameras still to visit among `tasks`.
pub fn cameras_in(tasks: &[Task]) -> Vec<usize> {
    tasks
        .iter()
        .filter_map(|t| match t {
            Task::Capture { camera, .. } => Some(*camera),
            _ => None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use argus_core::{Camera, Obstacle};

    #[test]
    fn a_drone_whose_pad_is_taken_comes_down_clear_of_walls_too() {
        // A wall 1 m north of the pads, a drone standing 0.7 m west of drone 2's pad.
        let walled = Scenario {
            obstacles: vec![Obstacle {
                id: "wall".into(),
                points: vec![DVec2::new(-5.0, 1.0), DVec2::new(5.0, 1.0)],
                closed: false,
                height: None,
            }],
            ..Scenario::new("walled", Camera::new_deg(90.0, 10.0))
        };
        let pads = Pads::new(DVec3::ZERO);
        let standing = DVec3::new(0.8, 0.0, 0.0);
        let at = pads.touchdown(1, &[standing], 1.1, &walled, 1.2);
        assert_ne!(at, pads.of(1));
        assert!(at.distance(standing) >= 1.1, "{at}");
        let wall = &walled.obstacles[0].edges().next().unwrap();
        assert!(point_segment_distance(at.truncate(), wall) >= 1.2, "{at}");
        assert!(at.distance(pads.of(1)) <= pads.spacing_m, "{at}");
    }
}
