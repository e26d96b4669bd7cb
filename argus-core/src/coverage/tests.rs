//! The predicate against named situations, and against two independent brute-force checks:
//! dense sightline sampling in floating point (random scenes, ambiguous cases set aside), and
//! exact rational sightlines on an integer grid where touching and collinear cases abound.

use super::*;
use crate::model::{Camera, Obstacle, Target};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn wall(id: &str, pts: &[(f64, f64)], closed: bool) -> Obstacle {
    Obstacle {
        id: id.into(),
        points: pts.iter().map(|&(x, y)| v(x, y)).collect(),
        closed,
        height: None,
    }
}

fn scene(camera: Camera, targets: Vec<Target>, obstacles: Vec<Obstacle>) -> Scenario {
    Scenario {
        name: "test".into(),
        camera,
        targets,
        obstacles,
        fleet: None,
        altitudes: Default::default(),
        tracks: Vec::new(),
        origin: None,
    }
}

/// Target t1 from (-1, 0) to (1, 0) facing +y, plus `obstacles`; camera θ = 90°, r_max = 10.
fn basic(obstacles: Vec<Obstacle>) -> Scenario {
    scene(
        Camera::new_deg(90.0, 10.0),
        vec![Target::facing_left("t1", v(-1.0, 0.0), v(1.0, 0.0))],
        obstacles,
    )
}

fn looking_at(p: DVec2, q: DVec2) -> CameraPose {
    CameraPose {
        position: p,
        heading: polar(q - p),
    }
}

#[test]
fn camera_exactly_at_r_max_covers() {
    let s = scene(
        Camera::new_deg(90.0, 5.0),
        vec![Target::facing_left("t1", v(-3.0, 0.0), v(3.0, 0.0))],
        vec![],
    );
    let c = Coverage::new(&s);
    assert_eq!(c.check(&looking_at(v(0.0, 4.0), v(0.0, 0.0)), 0), Ok(()));
    assert!(matches!(
        c.check(&looking_at(v(0.0, 4.0 + 1e-6), v(0.0, 0.0)), 0),
        Err(Failure::TooFar { .. })
    ));
}

#[test]
fn target_exactly_filling_the_view_is_covered() {
    // From (0, 1) the segment (-1, 0)–(1, 0) spans exactly 90°.
    let s = basic(vec![]);
    let c = Coverage::new(&s);
    assert_eq!(c.check(&looking_at(v(0.0, 1.0), v(0.0, 0.0)), 0), Ok(()));
    let tilted = CameraPose {
        position: v(0.0, 1.0),
        heading: -std::f64::consts::FRAC_PI_2 + 1e-6,
    };
    assert!(matches!(
        c.check(&tilted, 0),
        Err(Failure::OutsideView { .. })
    ));
    assert!(matches!(
        c.check(&looking_at(v(0.0, 0.99), v(0.0, 0.0)), 0),
        Err(Failure::TooWide { .. })
    ));
}

#[test]
fn full_circle_camera_covers_whatever_its_heading() {
    let mut s = basic(vec![]);
    s.camera.aov = TAU;
    let c = Coverage::new(&s);
    for k in 0..16 {
        let pose = CameraPose {
            position: v(0.5, 0.3),
            heading: k as f64 * 0.4,
        };
        assert_eq!(c.check(&pose, 0), Ok(()));
    }
}

#[test]
fn wide_angle_camera_misses_a_target_in_its_blind_gap() {
    let mut s = basic(vec![]);
    s.camera.aov = 270f64.to_radians();
    let c = Coverage::new(&s);
    // The target is seen from (0, 3) between −108° and −72°: inside the sector −135°…135° of
    // heading 0, inside the blind gap −135°…−45° of heading 90°.
    assert_eq!(
        c.check(
            &CameraPose {
                position: v(0.0, 3.0),
                heading: 0.0
            },
            0
        ),
        Ok(())
    );
    let gap = CameraPose {
        position: v(0.0, 3.0),
        heading: std::f64::consts::FRAC_PI_2,
    };
    assert!(matches!(c.check(&gap, 0), Err(Failure::OutsideView { .. })));
}

#[test]
fn camera_on_the_target_line_does_not_cover() {
    let mut s = basic(vec![]);
    s.camera.aov = TAU;
    let c = Coverage::new(&s);
    assert!(matches!(
        c.check(&looking_at(v(3.0, 0.0), v(0.0, 0.0)), 0),
        Err(Failure::Facing { .. })
    ));
    assert!(matches!(
        c.check(&looking_at(v(0.0, -3.0), v(0.0, 0.0)), 0),
        Err(Failure::Facing { .. })
    ));
}

#[test]
fn max_view_angle_limits_oblique_views() {
    let mut s = basic(vec![]);
    s.camera.max_view_angle = 45f64.to_radians();
    let c = Coverage::new(&s);
    // 40° off the pose: fine; 50°: refused.
    let p40 = DVec2::from_angle(50f64.to_radians()) * 5.0;
    let p50 = DVec2::from_angle(40f64.to_radians()) * 5.0;
    assert_eq!(c.check(&looking_at(p40, DVec2::ZERO), 0), Ok(()));
    assert!(matches!(
        c.check(&looking_at(p50, DVec2::ZERO), 0),
        Err(Failure::Facing { .. })
    ));
}

#[test]
fn r_min_applies_to_the_nearest_point() {
    let mut s = basic(vec![]);
    s.camera.r_min = 2.0;
    let c = Coverage::new(&s);
    assert!(matches!(
        c.check(&looking_at(v(0.0, 1.9), v(0.0, 0.0)), 0),
        Err(Failure::TooClose { .. })
    ));
    assert_eq!(c.check(&looking_at(v(0.0, 2.0), v(0.0, 0.0)), 0), Ok(()));
}

#[test]
fn occluder_through_the_camera_blocks() {
    let s = basic(vec![wall("w", &[(-1.0, 3.0), (1.0, 3.0)], false)]);
    let c = Coverage::new(&s);
    assert_eq!(
        c.check(&looking_at(v(0.0, 3.0), v(0.0, 0.0)), 0),
        Err(Failure::Occluded {
            by: Occluder::Obstacle(0)
        })
    );
}

#[test]
fn occluder_along_the_target_does_not_block() {
    // A box behind the target face: its front edge runs along the target and beyond.
    let s = basic(vec![wall(
        "box",
        &[(-1.5, 0.0), (1.5, 0.0), (1.5, -1.0), (-1.5, -1.0)],
        true,
    )]);
    let c = Coverage::new(&s);
    assert_eq!(c.check(&looking_at(v(0.0, 3.0), v(0.0, 0.0)), 0), Ok(()));
}

#[test]
fn neighbour_sharing_an_end_point_does_not_block() {
    let s = scene(
        Camera::new_deg(120.0, 10.0),
        vec![
            Target::facing_left("t1", v(-1.0, 0.0), v(1.0, 0.0)),
            Target::facing_left("t2", v(1.0, 0.0), v(1.0, -2.0)),
            Target::facing_left("t3", v(-3.0, 0.0), v(-1.0, 0.0)),
        ],
        vec![],
    );
    let c = Coverage::new(&s);
    assert_eq!(c.check(&looking_at(v(0.0, 3.0), v(0.0, 0.0)), 0), Ok(()));
}

#[test]
fn neighbour_sharing_an_end_point_but_reaching_forward_blocks() {
    let s = scene(
        Camera::new_deg(120.0, 10.0),
        vec![
            Target::facing_left("t1", v(-1.0, 0.0), v(1.0, 0.0)),
            Target::facing_left("t2", v(1.0, 0.0), v(0.5, 1.0)),
        ],
        vec![],
    );
    let c = Coverage::new(&s);
    assert_eq!(
        c.check(&looking_at(v(0.0, 3.0), v(0.0, 0.0)), 0),
        Err(Failure::Occluded {
            by: Occluder::Target(1)
        })
    );
}

#[test]
fn occluder_touching_a_sightline_at_one_point_blocks() {
    // The sightline from (0, 4) to (1, 0) passes (0.5, 2); a wall ends exactly there.
    let s = basic(vec![wall("w", &[(0.5, 2.0), (3.0, 2.0)], false)]);
    let c = Coverage::new(&s);
    assert_eq!(
        c.check(&looking_at(v(0.0, 4.0), v(0.0, 0.0)), 0),
        Err(Failure::Occluded {
            by: Occluder::Obstacle(0)
        })
    );
    // A hair to the right it does not.
    let s = basic(vec![wall("w", &[(0.5 + 1e-12, 2.0), (3.0, 2.0)], false)]);
    assert_eq!(
        Coverage::new(&s).check(&looking_at(v(0.0, 4.0), v(0.0, 0.0)), 0),
        Ok(())
    );
}

#[test]
fn occluder_touching_only_the_base_corner_does_not_block() {
    // A wall leaving the target's end point sideways, outside the triangle.
    let s = basic(vec![wall("w", &[(1.0, 0.0), (3.0, 0.5)], false)]);
    let c = Coverage::new(&s);
    assert_eq!(c.check(&looking_at(v(0.0, 4.0), v(0.0, 0.0)), 0), Ok(()));
}

#[test]
fn collinear_occluder_on_a_side_edge_blocks() {
    // Along the sightline from (0, 4) to (1, 0), stopping short of the target.
    let s = basic(vec![wall("w", &[(0.25, 3.0), (0.75, 1.0)], false)]);
    let c = Coverage::new(&s);
    assert_eq!(
        c.check(&looking_at(v(0.0, 4.0), v(0.0, 0.0)), 0),
        Err(Failure::Occluded {
            by: Occluder::Obstacle(0)
        })
    );
}

#[test]
fn camera_inside_a_closed_obstacle_covers_nothing() {
    let s = basic(vec![wall(
        "house",
        &[(-2.0, 2.0), (2.0, 2.0), (2.0, 6.0), (-2.0, 6.0)],
        true,
    )]);
    let c = Coverage::new(&s);
    assert_eq!(
        c.check(&looking_at(v(0.0, 4.0), v(0.0, 0.0)), 0),
        Err(Failure::InsideObstacle { obstacle: 0 })
    );
}

#[test]
fn occluder_over_the_non_feature_part_does_not_block() {
    let mut t = Target::facing_left("t1", v(-1.0, 0.0), v(1.0, 0.0));
    t.feature_width = Some(0.5);
    // A post just in front of the right end, outside the triangle to the feature.
    let s = scene(
        Camera::new_deg(90.0, 10.0),
        vec![t],
        vec![wall("post", &[(0.9, 0.05), (0.9, 0.3)], false)],
    );
    let c = Coverage::new(&s);
    assert_eq!(c.check(&looking_at(v(0.0, 3.0), v(0.0, 0.0)), 0), Ok(()));
}

// ---------------------------------------------------------------------------------------------
// Floating-point brute force: dense sightlines.

#[derive(Debug, PartialEq, Clone, Copy)]
enum Brute {
    Covered,
    NotCovered,
    Ambiguous,
}

const MARGIN: f64 = 1e-7;

fn brute_float(s: &Scenario, pose: &CameraPose, t: usize) -> Brute {
    let cam = &s.camera;
    let target = &s.targets[t];
    let f = target.feature();
    let p = pose.position;
    let mut ambiguous = false;
    let mut near = |x: f64, limit: f64| {
        if (x - limit).abs() < MARGIN * limit.abs().max(1.0) {
            ambiguous = true;
        }
    };
    const K: usize = 400;
    let qs: Vec<DVec2> = (0..=K)
        .map(|i| f.a + (f.b - f.a) * (i as f64 / K as f64))
        .collect();
    let mut ok = true;
    // Facing.
    let sight = p - target.midpoint();
    let cosang = target.pose.dot(sight) / sight.length();
    let ang = cosang.clamp(-1.0, 1.0).acos();
    near(ang, cam.max_view_angle.min(std::f64::consts::FRAC_PI_2));
    near(cosang, 0.0);
    if !(cosang > 0.0 && ang <= cam.max_view_angle) {
        ok = false;
    }
    for q in &qs {
        let d = p.distance(*q);
        near(d, cam.r_max);
        if cam.r_min > 0.0 {
            near(d, cam.r_min);
        }
        if d > cam.r_max || d < cam.r_min {
            ok = false;
        }
        if cam.aov < TAU {
            let dev = normalize_signed(polar(*q - p) - pose.heading).abs();
            near(dev, cam.aov / 2.0);
            if dev > cam.aov / 2.0 {
                ok = false;
            }
        }
    }
    // Occluders.
    let mut occ: Vec<Segment> = s
        .targets
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != t)
        .map(|(_, o)| o.segment())
        .collect();
    for o in &s.obstacles {
        occ.extend(o.edges());
    }
    for o in &occ {
        for q in &qs {
            // p + s (q − p) = o.a + u (o.b − o.a)
            let r = *q - p;
            let e = o.b - o.a;
            let den = r.perp_dot(e);
            if den.abs() < 1e-12 * r.length() * e.length() {
                continue; // parallel: other sightlines decide
            }
            let w = o.a - p;
            let sp = w.perp_dot(e) / den;
            let u = w.perp_dot(r) / den;
            for x in [sp, u] {
                near(x, 0.0);
                near(x, 1.0);
            }
            if (0.0..1.0).contains(&sp) && (0.0..=1.0).contains(&u) {
                ok = false;
            }
        }
        // End points strictly inside the triangle (barycentric).
        for x in [o.a, o.b] {
            let (a, b) = (f.a, f.b);
            let area = (a - p).perp_dot(b - p);
            let l1 = (a - x).perp_dot(b - x) / area;
            let l2 = (b - x).perp_dot(p - x) / area;
            let l3 = (p - x).perp_dot(a - x) / area;
            for l in [l1, l2, l3] {
                near(l, 0.0);
            }
            if l1 > 0.0 && l2 > 0.0 && l3 > 0.0 {
                ok = false;
            }
        }
    }
    for o in s.obstacles.iter().filter(|o| o.closed) {
        let inside = winding_float(&o.points, p);
        if inside {
            ok = false;
        }
    }
    if ambiguous {
        Brute::Ambiguous
    } else if ok {
        Brute::Covered
    } else {
        Brute::NotCovered
    }
}

fn winding_float(pts: &[DVec2], p: DVec2) -> bool {
    let mut inside = false;
    let n = pts.len();
    for i in 0..n {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

fn random_segment(rng: &mut ChaCha8Rng, lo: f64, hi: f64, area: f64) -> (DVec2, DVec2) {
    let m = DVec2::new(rng.random::<f64>() * area, rng.random::<f64>() * area);
    let len = rng.random_range(lo..hi);
    let d = DVec2::from_angle(rng.random::<f64>() * TAU) * (len / 2.0);
    (m - d, m + d)
}

#[test]
fn predicate_agrees_with_dense_sightlines_on_random_scenes() {
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let (mut agree, mut covered, mut ambiguous) = (0, 0, 0);
    let cases = 4000;
    for case in 0..cases {
        let aov_deg = match rng.random_range(0..10) {
            0 => 360.0,
            _ => rng.random_range(30.0..350.0),
        };
        let camera = Camera {
            aov: f64::to_radians(aov_deg),
            r_min: if rng.random_bool(0.3) {
                rng.random_range(0.0..2.0)
            } else {
                0.0
            },
            r_max: rng.random_range(3.0..15.0),
            max_view_angle: if rng.random_bool(0.5) {
                std::f64::consts::FRAC_PI_2
            } else {
                rng.random_range(0.3..1.5)
            },
            ..Camera::new_deg(aov_deg, 1.0)
        };
        let (a, b) = random_segment(&mut rng, 0.3, 3.0, 10.0);
        let mut target = Target::facing_left("t0", a, b);
        if rng.random_bool(0.3) {
            target.feature_width = Some(target.width() * rng.random_range(0.2..1.0));
        }
        let mut targets = vec![target];
        let mut obstacles = Vec::new();
        for k in 0..rng.random_range(0..7) {
            let (c, d) = random_segment(&mut rng, 0.5, 4.0, 10.0);
            let seg = Segment::new(c, d);
            let crosses = crate::geometry::segments_intersect(&seg, &targets[0].segment());
            if k % 2 == 0 && !crosses {
                targets.push(Target::facing_left(format!("t{}", k + 1), c, d));
            } else {
                obstacles.push(Obstacle {
                    id: format!("o{k}"),
                    points: vec![c, d],
                    closed: false,
                    height: None,
                });
            }
        }
        if rng.random_bool(0.15) {
            let c = DVec2::new(rng.random::<f64>() * 10.0, rng.random::<f64>() * 10.0);
            obstacles.push(wall(
                "box",
                &[
                    (c.x, c.y),
                    (c.x + 1.5, c.y),
                    (c.x + 1.5, c.y + 1.0),
                    (c.x, c.y + 1.0),
                ],
                true,
            ));
        }
        let s = scene(camera, targets, obstacles);
        // Camera mostly in front of the target, looking roughly at it.
        let t0 = &s.targets[0];
        let dist = rng.random_range(0.2..1.3) * s.camera.r_max;
        let dir = DVec2::from_angle(rng.random_range(-1.7..1.7)).rotate(t0.pose);
        let p = t0.midpoint() + dir * dist;
        let heading = polar(t0.midpoint() - p) + rng.random_range(-0.6..0.6);
        let pose = CameraPose {
            position: p,
            heading,
        };
        let got = Coverage::new(&s).check(&pose, 0);
        match brute_float(&s, &pose, 0) {
            Brute::Ambiguous => ambiguous += 1,
            Brute::Covered => {
                assert_eq!(
                    got,
                    Ok(()),
                    "case {case}: brute force says covered: {s:?} {pose:?}"
                );
                covered += 1;
                agree += 1;
            }
            Brute::NotCovered => {
                assert!(
                    got.is_err(),
                    "case {case}: brute force says not covered: {s:?} {pose:?}"
                );
                agree += 1;
            }
        }
    }
    assert!(ambiguous * 100 < cases, "{ambiguous} ambiguous of {cases}");
    assert!(
        covered * 10 > cases,
        "only {covered} covered of {cases}: too few positives"
    );
    assert_eq!(agree + ambiguous, cases);
}

// ---------------------------------------------------------------------------------------------
// Exact brute force on an integer grid: sightlines to the target's end points and to the
// projections of every occluder end point, in rational arithmetic.

/// A point `(x / w, y / w)` with `w > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct H {
    x: i128,
    y: i128,
    w: i128,
}

impl H {
    fn int(p: DVec2) -> H {
        H {
            x: p.x as i128,
            y: p.y as i128,
            w: 1,
        }
    }
}

fn horient(a: H, b: H, c: H) -> i128 {
    let det = a.x * (b.y * c.w - c.y * b.w) - a.y * (b.x * c.w - c.x * b.w)
        + a.w * (b.x * c.y - c.x * b.y);
    det.signum()
}

/// Whether the sightline `[p, q]` meets `[c, d]` at a point other than `q`.
fn sightline_blocked(p: H, q: H, c: H, d: H) -> bool {
    let (o1, o2) = (horient(c, d, p), horient(c, d, q));
    let (o3, o4) = (horient(p, q, c), horient(p, q, d));
    if o1 == 0 && o2 == 0 {
        // Collinear: compare along the dominant axis of q − p (cross-multiplied rationals).
        let dx = (q.x * p.w - p.x * q.w).abs();
        let dy = (q.y * p.w - p.y * q.w).abs();
        let key = |h: H| if dx >= dy { (h.x, h.w) } else { (h.y, h.w) };
        let lt = |a: (i128, i128), b: (i128, i128)| a.0 * b.1 < b.0 * a.1;
        let eq = |a: (i128, i128), b: (i128, i128)| a.0 * b.1 == b.0 * a.1;
        let (mut s0, mut s1) = (key(p), key(q));
        if lt(s1, s0) {
            std::mem::swap(&mut s0, &mut s1);
        }
        let (mut t0, mut t1) = (key(c), key(d));
        if lt(t1, t0) {
            std::mem::swap(&mut t0, &mut t1);
        }
        let lo = if lt(s0, t0) { t0 } else { s0 };
        let hi = if lt(s1, t1) { s1 } else { t1 };
        if lt(hi, lo) {
            return false;
        }
        return !(eq(lo, hi) && eq(lo, key(q)));
    }
    o1 * o2 <= 0 && o3 * o4 <= 0 && o2 != 0
}

#[test]
fn predicate_agrees_with_exact_sightlines_on_integer_grids() {
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let mut blocked_cases = 0;
    let mut clear_cases = 0;
    let grid = |rng: &mut ChaCha8Rng| {
        DVec2::new(rng.random_range(0..7) as f64, rng.random_range(0..7) as f64)
    };
    for case in 0..6000 {
        let (a, mut b) = (grid(&mut rng), grid(&mut rng));
        while b == a {
            b = grid(&mut rng);
        }
        let target = Target::facing_left("t0", a, b);
        let mut obstacles = Vec::new();
        for k in 0..rng.random_range(1..5) {
            let (c, mut d) = (grid(&mut rng), grid(&mut rng));
            while d == c {
                d = grid(&mut rng);
            }
            obstacles.push(Obstacle {
                id: format!("o{k}"),
                points: vec![c, d],
                closed: false,
                height: None,
            });
        }
        let mut camera = Camera::new_deg(360.0, 100.0);
        camera.aov = TAU;
        let s = scene(camera, vec![target.clone()], obstacles);
        let p = grid(&mut rng);
        let got = Coverage::new(&s).check(
            &CameraPose {
                position: p,
                heading: 0.0,
            },
            0,
        );

        // Exact expectation.
        let cross = (b - a).perp_dot(p - a);
        let facing = cross > 0.0;
        let (hp, ha, hb) = (H::int(p), H::int(a), H::int(b));
        let mut qs = vec![ha, hb];
        if facing {
            for o in &s.obstacles {
                for x in &o.points {
                    // Ray p → x meets line a b at p + λ (x − p), λ = cross(a − p, b − a) / cross(x − p, b − a).
                    let xm = *x - p;
                    let den = (xm.x * (b - a).y - xm.y * (b - a).x) as i128;
                    let num = ((a - p).x * (b - a).y - (a - p).y * (b - a).x) as i128;
                    if den == 0 || num * den <= 0 {
                        continue;
                    }
                    let (num, den) = if den < 0 { (-num, -den) } else { (num, den) };
                    let q = H {
                        x: hp.x * den + xm.x as i128 * num,
                        y: hp.y * den + xm.y as i128 * num,
                        w: den,
                    };
                    // Keep q only if it lies within [a, b].
                    let on = |u: H, v: H, w: H| {
                        let k = |h: H| (h.x, h.y, h.w);
                        let (ux, uy, uw) = k(u);
                        let (vx, vy, vw) = k(v);
                        let (wx, wy, ww) = k(w);
                        let between = |u: i128, uw: i128, v: i128, vw: i128, w: i128, ww: i128| {
                            let (u, v, w) = (u * vw * ww, v * uw * ww, w * uw * vw);
                            (u <= v && v <= w) || (w <= v && v <= u)
                        };
                        between(ux, uw, vx, vw, wx, ww) && between(uy, uw, vy, vw, wy, ww)
                    };
                    if on(ha, q, hb) {
                        qs.push(q);
                    }
                }
            }
        }
        let blocked = facing
            && qs.iter().any(|&q| {
                s.obstacles
                    .iter()
                    .any(|o| sightline_blocked(hp, q, H::int(o.points[0]), H::int(o.points[1])))
            });
        let expected = facing && !blocked;
        assert_eq!(
            got.is_ok(),
            expected,
            "case {case}: {s:?} camera {p} → {got:?}"
        );
        if facing {
            if blocked {
                blocked_cases += 1;
            } else {
                clear_cases += 1;
            }
        }
    }
    assert!(
        blocked_cases > 500 && clear_cases > 500,
        "{blocked_cases} blocked, {clear_cases} clear"
    );
}
