//! The rapier3d world a run flies in: the ground, a thin static box per obstacle edge, one per
//! target with a height (a kinematic body for a moving one), and one ball per drone.

use crate::options::SimOptions;
use argus_core::Scenario;
use glam::{DQuat, DVec2, DVec3};
use rapier3d_f64::prelude::*;

/// Obstacles without a height are walls this tall, m.
const UNBOUNDED_WALL_M: f64 = 1000.0;

/// Half the thickness of the boxes that stand for obstacle edges and targets, m.
const HALF_THICKNESS_M: f64 = 0.05;

/// The bodies of a run and what each collider is, for the collision log.
pub(crate) struct World {
    physics: PhysicsWorld,
    ground: ColliderHandle,
    /// What each collider stands for: `obstacle ID`, `target ID`, `drone dK`.
    names: Vec<(ColliderHandle, String)>,
    /// Moving targets with a height: (track index, body).
    movers: Vec<(usize, RigidBodyHandle)>,
    /// Per drone, its body and collider.
    drones: Vec<(RigidBodyHandle, ColliderHandle)>,
}

/// A drone touching something other than the ground.
pub(crate) struct Contact {
    /// The drone.
    pub drone: usize,
    /// What it touches: `obstacle ID`, `target ID`, `drone dK`.
    pub what: String,
    /// Where the drone is, m.
    pub at: DVec3,
}

impl World {
    /// The world of `scenario` with `drones` drones on their pads.
    pub(crate) fn new(scenario: &Scenario, o: &SimOptions, drones: usize) -> World {
        let v = &o.vehicle;
        let mut physics = PhysicsWorld::new();
        physics.gravity = Vector::new(0.0, 0.0, -crate::vehicle::G);
        physics.integration_parameters.dt = 1.0 / o.rate_hz;
        let mut names: Vec<(ColliderHandle, String)> = Vec::new();
        let fixed = physics.insert_body(RigidBodyBuilder::fixed());
        let ground = physics.insert_collider(
            ColliderBuilder::halfspace(rapier3d_f64::na::Unit::new_unchecked(Vector::Z)),
            Some(fixed),
        );
        for o in &scenario.obstacles {
            let h = o.height.unwrap_or(UNBOUNDED_WALL_M);
            for e in o.edges() {
                names.push((
                    wall(&mut physics, e.a, e.b, 0.0, h, None),
                    format!("obstacle {}", o.id),
                ));
            }
        }
        let mut movers: Vec<(usize, RigidBodyHandle)> = Vec::new();
        for (i, t) in scenario.targets.iter().enumerate() {
            if let Some(h) = t.height {
                let track = scenario.tracks.iter().position(|k| k.target == i);
                let body = track
                    .map(|_| physics.insert_body(RigidBodyBuilder::kinematic_position_based()));
                let handle = wall(&mut physics, t.a, t.b, t.base, t.base + h, body);
                names.push((handle, format!("target {}", t.id)));
                movers.extend(track.zip(body));
            }
        }
        let drones = (0..drones)
            .map(|k| {
                let body = RigidBodyBuilder::dynamic()
                    .translation(o.pads().of(k) + DVec3::Z * v.radius_m)
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        v.mass_kg,
                        Vector::from_array(v.inertia),
                    ))
                    .can_sleep(false);
                let collider = ColliderBuilder::ball(v.radius_m).density(0.0);
                let (b, c) = physics.insert(body, collider);
                names.push((c, format!("drone d{}", k + 1)));
                (b, c)
            })
            .collect();
        World {
            physics,
            ground,
            names,
            movers,
            drones,
        }
    }

    /// Move the moving targets' bodies to their tracks' poses at `t`.
    pub(crate) fn move_targets(&mut self, scenario: &Scenario, t: f64) {
        for &(k, body) in &self.movers {
            let track = &scenario.tracks[k];
            // The collider sits at the start pose in the body's frame: move the frame by the
            // motion that carries the start pose to the current one.
            let (shift, turn) = track.displacement(&scenario.targets[track.target], t);
            let r = DQuat::from_rotation_z(turn);
            self.physics.bodies[body]
                .set_next_kinematic_position(Pose::from_parts(shift.extend(0.0), r));
        }
    }

    /// Take drone `k` out of the world.
    pub(crate) fn remove(&mut self, k: usize) {
        self.physics
            .remove_body_with_colliders(self.drones[k].0, true);
    }

    /// Drone `k`'s body.
    pub(crate) fn drone(&self, k: usize) -> &RigidBody {
        &self.physics.bodies[self.drones[k].0]
    }

    /// Stand drone `k` on its legs (`standing`) or let it fly: a drone with its motors off
    /// rests on the ground level, at its heading, and does not roll as the ball of its
    /// collider would (one rolled 0.8 m off its pad onto the next, whose drone then could not
    /// land).
    pub(crate) fn stand(&mut self, k: usize, standing: bool) {
        let b = &mut self.physics.bodies[self.drones[k].0];
        if b.is_rotation_locked().iter().all(|&x| x) == standing {
            return;
        }
        if standing {
            let x = *b.rotation() * DVec3::X;
            b.set_rotation(DQuat::from_rotation_z(x.y.atan2(x.x)), true);
            b.set_angvel(DVec3::ZERO, true);
        }
        b.lock_rotations(standing, true);
    }

    /// Apply `force` and `torque` (world frame) to drone `k` until the next step.
    pub(crate) fn push(&mut self, k: usize, force: DVec3, torque: DVec3) {
        let b = &mut self.physics.bodies[self.drones[k].0];
        b.reset_forces(true);
        b.reset_torques(true);
        b.add_force(force, true);
        b.add_torque(torque, true);
    }

    /// One physics step.
    pub(crate) fn step(&mut self) {
        self.physics.step();
    }

    /// The drones touching something other than the ground now, pair by pair in rapier's
    /// order.
    pub(crate) fn contacts(&self) -> Vec<Contact> {
        let mut found = Vec::new();
        for pair in self.physics.narrow_phase.contact_pairs() {
            if !pair.has_any_active_contact() {
                continue;
            }
            for (k, d) in self.drones.iter().enumerate() {
                let other = if pair.collider1 == d.1 {
                    pair.collider2
                } else if pair.collider2 == d.1 {
                    pair.collider1
                } else {
                    continue;
                };
                if other == self.ground {
                    continue;
                }
                found.push(Contact {
                    drone: k,
                    what: self.name_of(other),
                    at: self.physics.bodies[d.0].translation(),
                });
            }
        }
        found
    }

    fn name_of(&self, c: ColliderHandle) -> String {
        self.names
            .iter()
            .find(|(h, _)| *h == c)
            .map(|(_, n)| n.clone())
            .unwrap_or_default()
    }
}

/// A thin box along `a → b` from `z0` to `z1`, static or on `body`.
fn wall(
    physics: &mut PhysicsWorld,
    a: DVec2,
    b: DVec2,
    z0: f64,
    z1: f64,
    body: Option<RigidBodyHandle>,
) -> ColliderHandle {
    let d = b - a;
    let centre = ((a + b) * 0.5).extend((z0 + z1) * 0.5);
    let yaw = d.y.atan2(d.x);
    let collider = ColliderBuilder::cuboid(
        d.length() * 0.5,
        HALF_THICKNESS_M,
        (z1 - z0).max(1e-3) * 0.5,
    )
    .translation(centre)
    .rotation(Vector::Z * yaw);
    physics.insert_collider(collider, body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use argus_core::Camera;

    #[test]
    fn a_drone_standing_on_the_ground_does_not_roll() {
        // Down tilted and still sliding, as a drone lands in a gust: standing, it comes to
        // rest within a centimetre, level; the ball of its collider, free, rolls on.
        let open = Scenario::new("open", Camera::new_deg(90.0, 10.0));
        let o = SimOptions::default();
        let slid = |standing: bool| {
            let mut w = World::new(&open, &o, 1);
            let b = &mut w.physics.bodies[w.drones[0].0];
            b.set_rotation(DQuat::from_rotation_y(-0.15), true);
            b.set_linvel(DVec3::new(-0.2, 0.0, 0.0), true);
            let start = b.translation();
            for _ in 0..480 {
                w.stand(0, standing);
                w.push(0, DVec3::ZERO, DVec3::ZERO);
                w.step();
            }
            let b = w.drone(0);
            let tilt = (*b.rotation() * DVec3::Z).angle_between(DVec3::Z);
            (b.translation().distance(start), tilt)
        };
        let (standing, tilt) = slid(true);
        assert!(standing < 0.01 && tilt < 1e-9, "{standing} m, {tilt} rad");
        let (rolling, _) = slid(false);
        assert!(rolling > 0.2, "{rolling} m");
    }
}
