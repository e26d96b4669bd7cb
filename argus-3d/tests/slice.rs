//! The slice against brute force: for random (target, occluder, altitude) and camera positions
//! at that altitude, every position the slice calls free is unoccluded by parry3d ray casts on
//! a dense sample of the rectangle and by the exact predicate; how often it calls an
//! unoccluded position shadowed (how conservative it is) is printed.

use argus_3d::scene::Rect;
use argus_3d::slice::shadowed;
use argus_3d::Coverage3;
use argus_core::{Camera, Obstacle, Scenario, Target};
use glam::{DVec2, DVec3};
use parry3d_f64::query::{Ray, RayCast};
use parry3d_f64::shape::Triangle;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

fn blocked_by_rays(p: DVec3, target: &Rect, wall: &Rect, n: usize) -> bool {
    let top = wall.z1.min(target.z1.max(p.z) + 1.0);
    let [c0, c1, c2, c3] = Rect { z1: top, ..*wall }.corners();
    let tris = [Triangle::new(c0, c1, c2), Triangle::new(c0, c2, c3)];
    (0..=n).any(|i| {
        (0..=n).any(|j| {
            let (u, w) = (i as f64 / n as f64, j as f64 / n as f64);
            let q = (target.a + (target.b - target.a) * u)
                .extend(target.z0 + (target.z1 - target.z0) * w);
            let ray = Ray::new(p, q - p);
            tris.iter().any(|t| {
                t.cast_local_ray(&ray, 1.0, true)
                    .is_some_and(|toi| toi > 1e-12)
            })
        })
    })
}

#[test]
fn the_slice_never_calls_an_occluded_position_free() {
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let (mut free, mut shadow, mut conservative, mut cases) = (0usize, 0usize, 0usize, 0usize);
    while cases < 300 {
        let a = DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        let target_rect = Rect {
            a,
            b: a + DVec2::from_angle(rng.random_range(0.0..TAU)) * rng.random_range(0.3..2.0),
            z0: rng.random_range(0.0..2.0),
            z1: 0.0,
        };
        let target_rect = Rect {
            z1: target_rect.z0 + rng.random_range(0.3..3.0),
            ..target_rect
        };
        let m = DVec2::new(rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0));
        let d = DVec2::from_angle(rng.random_range(0.0..TAU)) * rng.random_range(0.5..4.0);
        let is_target = rng.random_bool(0.3);
        let (z0, z1) = if is_target {
            let z0 = rng.random_range(0.0..1.5);
            (z0, z0 + rng.random_range(0.3..2.5))
        } else if rng.random_bool(0.1) {
            (0.0, f64::INFINITY)
        } else {
            (0.0, rng.random_range(0.5..6.0))
        };
        let wall = Rect {
            a: m,
            b: m + d,
            z0,
            z1,
        };
        let h = rng.random_range(0.5..15.0);
        // Both footprints must not cross (targets may meet only at end points).
        if argus_core::geometry::segments_intersect(&target_rect.footprint(), &wall.footprint()) {
            continue;
        }
        cases += 1;
        // The exact predicate with this target and this occluder alone.
        let target = Target {
            height: Some(target_rect.z1 - target_rect.z0),
            base: target_rect.z0,
            ..Target::facing_left("t", target_rect.a, target_rect.b)
        };
        let (targets, obstacles) = if is_target {
            let other = Target {
                height: Some(z1 - z0),
                base: z0,
                ..Target::facing_left("o", wall.a, wall.b)
            };
            (vec![target, other], vec![])
        } else {
            let o = Obstacle {
                id: "w".into(),
                points: vec![wall.a, wall.b],
                closed: false,
                height: z1.is_finite().then_some(z1),
            };
            (vec![target], vec![o])
        };
        let s = Scenario {
            name: "s".into(),
            camera: Camera::new_deg(90.0, 100.0),
            targets,
            obstacles,
            fleet: None,
            altitudes: Default::default(),
            tracks: Vec::new(),
            origin: None,
        };
        let exact = Coverage3::new(&s);
        let behind = wall.footprint().midpoint() - (target_rect.a + target_rect.b) * 0.5;
        for k in 0..40 {
            // Half anywhere, half beyond the wall as seen from the target.
            let p = if k % 2 == 0 {
                DVec2::new(rng.random_range(-12.0..12.0), rng.random_range(-12.0..12.0))
            } else {
                wall.footprint().midpoint()
                    + behind * rng.random_range(0.1..3.0)
                    + DVec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0))
            };
            let p3 = p.extend(h);
            let pyramid_blocked = exact.occluder(p3, 0).is_some();
            if shadowed(p, h, &target_rect, &wall, 1e-9) {
                shadow += 1;
                if !pyramid_blocked {
                    conservative += 1;
                }
            } else {
                free += 1;
                assert!(
                    !pyramid_blocked && !blocked_by_rays(p3, &target_rect, &wall, 20),
                    "the slice calls {p3} free, but a sightline to {target_rect:?} meets {wall:?}"
                );
            }
        }
    }
    let total = free + shadow;
    eprintln!(
        "slice vs brute force: {total} positions, {free} free (0 false free), {shadow} shadowed, \
         of which {conservative} unoccluded: false \"occluded\" rate {:.1} % of shadowed, {:.1} % of all",
        100.0 * conservative as f64 / shadow.max(1) as f64,
        100.0 * conservative as f64 / total as f64
    );
    assert!(free > 1000 && shadow > 1000, "both outcomes exercised");
}
