use super::*;
use argus_core::{Camera, Obstacle, Target};
use parry3d_f64::query::{Ray, RayCast};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn person(id: &str, x: f64, y: f64) -> Target {
    Target::facing_left(id, v(x, y), v(x + 0.5, y)).standing(0.0, 1.8)
}

fn wall(id: &str, a: DVec2, b: DVec2, height: Option<f64>) -> Obstacle {
    Obstacle {
        id: id.into(),
        points: vec![a, b],
        closed: false,
        height,
    }
}

fn scene(targets: Vec<Target>, obstacles: Vec<Obstacle>) -> Scenario {
    Scenario {
        name: "t".into(),
        camera: Camera {
            vertical_aov: 60f64.to_radians(),
            ..Camera::new_deg(90.0, 25.0)
        },
        targets,
        obstacles,
        fleet: None,
        altitudes: Default::default(),
        tracks: Vec::new(),
        origin: None,
    }
}

fn aim(s: &Scenario, p: DVec3, t: usize) -> Pose3 {
    let c = Coverage3::new(s).scene().features[t].centre();
    Pose3::looking_at(p, c)
}

#[test]
fn each_condition_fails_alone() {
    let s = scene(vec![person("p", 0.0, 0.0)], vec![]);
    let c = Coverage3::new(&s);
    let p = DVec3::new(0.25, 8.0, 3.0);
    assert_eq!(c.check(&aim(&s, p, 0), 0), Ok(()));
    // Too far: 30 m away.
    let far = DVec3::new(0.25, 30.0, 3.0);
    assert!(matches!(
        c.check(&aim(&s, far, 0), 0),
        Err(Failure::TooFar { .. })
    ));
    // Behind.
    let behind = DVec3::new(0.25, -8.0, 3.0);
    assert!(matches!(
        c.check(&aim(&s, behind, 0), 0),
        Err(Failure::Facing { .. })
    ));
    // Steeper than 60° above the centre.
    let steep = DVec3::new(0.25, 2.0, 8.0);
    assert!(matches!(
        c.check(&aim(&s, steep, 0), 0),
        Err(Failure::Elevation { .. })
    ));
    // Looking away.
    let away = Pose3 {
        pan: 0.0,
        ..aim(&s, p, 0)
    };
    assert!(matches!(
        c.check(&away, 0),
        Err(Failure::OutsideView { .. })
    ));
    // Tilt beyond the gimbal's 30° upper limit.
    let up = Pose3 {
        tilt: 40f64.to_radians(),
        ..aim(&s, p, 0)
    };
    assert!(matches!(c.check(&up, 0), Err(Failure::Tilt { .. })));
    // Too near for r_min.
    let mut near = s.clone();
    near.camera.r_min = 10.0;
    let cn = Coverage3::new(&near);
    assert!(matches!(
        cn.check(&aim(&near, p, 0), 0),
        Err(Failure::TooClose { .. })
    ));
}

#[test]
fn a_low_wall_blocks_from_low_and_not_from_high() {
    let s = scene(
        vec![person("p", 0.0, 0.0)],
        vec![wall("w", v(-3.0, 3.0), v(3.0, 3.0), Some(2.5))],
    );
    let c = Coverage3::new(&s);
    let low = DVec3::new(0.25, 8.0, 2.0);
    assert_eq!(
        c.check(&aim(&s, low, 0), 0),
        Err(Failure::Occluded {
            by: Occluder::Obstacle(0)
        })
    );
    let high = DVec3::new(0.25, 8.0, 10.0);
    assert_eq!(c.check(&aim(&s, high, 0), 0), Ok(()));
    // Without a height the wall is unbounded and blocks from any altitude.
    let mut tall = s.clone();
    tall.obstacles[0].height = None;
    let ct = Coverage3::new(&tall);
    assert!(ct.check(&aim(&tall, high, 0), 0).is_err());
}

#[test]
fn a_person_in_front_blocks_only_when_level() {
    let s = scene(
        vec![person("back", 0.0, 0.0), person("front", 0.0, 2.0)],
        vec![],
    );
    let c = Coverage3::new(&s);
    let level = DVec3::new(0.25, 8.0, 1.5);
    assert_eq!(
        c.check(&aim(&s, level, 0), 0),
        Err(Failure::Occluded {
            by: Occluder::Target(1)
        })
    );
    let above = DVec3::new(0.25, 8.0, 12.0);
    assert_eq!(c.check(&aim(&s, above, 0), 0), Ok(()));
}

#[test]
fn touching_the_target_itself_does_not_block() {
    // A neighbour sharing an edge, and the facade the target hangs on.
    let poster = Target::facing_left("poster", v(0.0, 0.0), v(1.0, 0.0)).standing(2.0, 1.0);
    let neighbour = Target::facing_left("next", v(1.0, 0.0), v(2.0, 0.0)).standing(2.0, 1.0);
    let facade = wall("facade", v(-5.0, 0.0), v(5.0, 0.0), Some(10.0));
    let s = scene(vec![poster, neighbour], vec![facade]);
    let c = Coverage3::new(&s);
    let p = DVec3::new(0.5, 6.0, 3.0);
    assert_eq!(c.check(&aim(&s, p, 0), 0), Ok(()));
}

#[test]
fn inside_a_building_below_its_roof() {
    let building = Obstacle {
        id: "b".into(),
        points: vec![v(2.0, 2.0), v(6.0, 2.0), v(6.0, 6.0), v(2.0, 6.0)],
        closed: true,
        height: Some(10.0),
    };
    let s = scene(vec![person("p", 0.0, 0.0)], vec![building]);
    let c = Coverage3::new(&s);
    assert_eq!(
        c.scene().inside_obstacle(DVec3::new(4.0, 4.0, 5.0)),
        Some(0)
    );
    assert_eq!(c.scene().inside_obstacle(DVec3::new(4.0, 4.0, 11.0)), None);
}

/// Whether any of a dense grid of sightlines from `p` to target `t`'s feature hits a wall other
/// than `t`'s own, by parry3d ray casts on the walls' triangles.
fn rays_blocked(c: &Coverage3<'_>, p: DVec3, t: usize, n: usize) -> bool {
    let scene = c.scene();
    let r = &scene.features[t];
    let top = r.z1.max(p.z) + 1.0;
    let tris: Vec<Triangle> = scene
        .walls
        .iter()
        .filter(|w| w.by != Occluder::Target(t))
        .flat_map(|w| {
            let [c0, c1, c2, c3] = Rect {
                z1: w.rect.z1.min(top),
                ..w.rect
            }
            .corners();
            [Triangle::new(c0, c1, c2), Triangle::new(c0, c2, c3)]
        })
        .collect();
    (0..=n).any(|i| {
        (0..=n).any(|j| {
            let (u, w) = (i as f64 / n as f64, j as f64 / n as f64);
            let q = (r.a + (r.b - r.a) * u).extend(r.z0 + (r.z1 - r.z0) * w);
            let ray = Ray::new(p, q - p);
            tris.iter().any(|tri| {
                tri.cast_local_ray(&ray, 1.0 - 1e-9, true)
                    .is_some_and(|toi| toi > 1e-9)
            })
        })
    })
}

/// The exact occlusion test against ray casting on random scenes: when GJK finds the pyramid
/// free, no sampled sightline is blocked; when it finds it blocked, a dense sample almost
/// always finds the blocked sightline (the rest are slivers between samples).
#[test]
fn occlusion_agrees_with_ray_casting() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut free, mut blocked, mut unseen) = (0, 0, 0);
    for _ in 0..400 {
        let mut targets = vec![person("t", 0.0, 0.0)];
        let mut obstacles = Vec::new();
        for k in 0..rng.random_range(1..5) {
            let m = v(rng.random_range(-4.0..4.0), rng.random_range(1.0..6.0));
            let d = DVec2::from_angle(rng.random_range(0.0..std::f64::consts::TAU));
            if rng.random_bool(0.5) {
                let h = rng.random_range(0.5..3.0);
                targets.push(
                    Target::facing_left(format!("o{k}"), m, m + d * 0.5)
                        .standing(rng.random_range(0.0..1.0), h),
                );
            } else {
                let len = rng.random_range(0.5..4.0);
                obstacles.push(wall(
                    &format!("w{k}"),
                    m,
                    m + d * len,
                    Some(rng.random_range(0.5..4.0)),
                ));
            }
        }
        let s = scene(targets, obstacles);
        let c = Coverage3::new(&s);
        let p = DVec3::new(
            rng.random_range(-6.0..6.0),
            rng.random_range(7.0..12.0),
            rng.random_range(0.5..8.0),
        );
        match c.occluder(p, 0) {
            None => {
                free += 1;
                assert!(
                    !rays_blocked(&c, p, 0, 24),
                    "GJK free but a ray is blocked at {p}"
                );
            }
            Some(_) => {
                blocked += 1;
                if !rays_blocked(&c, p, 0, 48) {
                    unseen += 1;
                }
            }
        }
    }
    eprintln!(
        "occlusion vs rays: {free} free, {blocked} blocked, {unseen} blocked between samples"
    );
    assert!(
        free > 50 && blocked > 50,
        "both outcomes exercised: {free} / {blocked}"
    );
    assert!(
        unseen * 50 <= blocked,
        "{unseen} of {blocked} blocked cases unseen by rays"
    );
}
