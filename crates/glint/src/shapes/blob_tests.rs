//! Tests of `blob.rs`.

use super::*;

fn ball(strength: f32, radius: f32, centre: Vec3) -> Metaball {
    Metaball {
        strength,
        radius,
        centre,
    }
}

/// Two unit balls 1.2 apart on the x axis, joined by a neck.
fn pair() -> Blob {
    Blob::new(
        0.4,
        vec![
            ball(1.0, 1.0, Vec3::new(-0.6, 0.0, 0.0)),
            ball(1.0, 1.0, Vec3::new(0.6, 0.0, 0.0)),
        ],
    )
    .unwrap()
}

/// The density written out again, independently of the blob's code.
fn density(balls: &[Metaball], p: DVec3) -> f64 {
    balls
        .iter()
        .map(|b| {
            let r2 = (p - b.centre.as_dvec3()).length_squared();
            let rr = (b.radius as f64).powi(2);
            if r2 < rr {
                b.strength as f64 * (1.0 - r2 / rr).powi(2)
            } else {
                0.0
            }
        })
        .sum()
}

/// The first crossing of the threshold along the ray in (0, t_max):
/// sampled every 1e-3, then bisected. A reference for rays that do not
/// graze (a touch shorter than a sample is not seen).
fn reference(blob: &Blob, r: &Ray, t_max: f64) -> Option<f64> {
    reference_between(blob, r, 0.0, t_max)
}

/// The same from `t_min` on.
fn reference_between(blob: &Blob, r: &Ray, t_min: f64, t_max: f64) -> Option<f64> {
    let o = r.origin.as_dvec3();
    let d = r.dir.as_dvec3();
    let above = |t: f64| density(blob.balls(), o + d * t) > blob.threshold() as f64;
    let start = above(t_min + 1e-9);
    let step = 1e-3;
    let mut t = t_min;
    while t < t_max {
        let next = (t + step).min(t_max);
        if above(next) != start {
            let (mut lo, mut hi) = (t, next);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if above(mid) == start {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        t = next;
    }
    None
}

fn check_against_reference(blob: &Blob, r: &Ray, tol: f64) -> Option<f32> {
    let got = blob.intersect(r, f32::INFINITY).map(|h| h.t);
    let want = reference(blob, r, 50.0);
    match (got, want) {
        (Some(g), Some(w)) => assert!((g as f64 - w).abs() < tol, "{r:?}: {g} vs {w}"),
        (None, None) => {}
        _ => panic!("{r:?}: {got:?} vs {want:?}"),
    }
    got
}

#[test]
fn degenerate_blobs_are_refused() {
    let ok = ball(1.0, 1.0, Vec3::ZERO);
    assert!(Blob::new(0.5, vec![]).is_none());
    assert!(Blob::new(0.5, vec![ok, ball(1e-6, 1.0, Vec3::X)]).is_none());
    assert!(Blob::new(0.5, vec![ok, ball(-1.0, 1.0, Vec3::X)]).is_none());
    assert!(Blob::new(0.5, vec![ball(1.0, 1e-6, Vec3::X)]).is_none());
    assert!(Blob::new(0.5, vec![ball(f32::NAN, 1.0, Vec3::X)]).is_none());
    assert!(Blob::new(0.5, vec![ball(1.0, f32::INFINITY, Vec3::X)]).is_none());
    assert!(Blob::new(0.5, vec![ball(1.0, 1.0, Vec3::new(0.0, f32::NAN, 0.0))]).is_none());
    assert!(Blob::new(f32::NAN, vec![ok]).is_none());
    let b = Blob::new(0.5, vec![ok]).unwrap();
    assert!(b.is_closed() && b.inside_test() == InsideTest::Normal);
}

/// One ball of strength 2 and radius 1.5 at threshold 0.5: the blob, its
/// centre, and the radius R of its surface, where s(1 − R²/r²)² = T, so
/// R = r·sqrt(1 − sqrt(T/s)).
fn one_ball() -> (Blob, Vec3, f64) {
    let (s, r, thr) = (2.0f32, 1.5f32, 0.5f32);
    let c = Vec3::new(1.0, -2.0, 0.5);
    let b = Blob::new(thr, vec![ball(s, r, c)]).unwrap();
    let big_r = r as f64 * (1.0 - (thr as f64 / s as f64).sqrt()).sqrt();
    (b, c, big_r)
}

#[test]
fn a_single_ball_is_a_sphere_of_the_predicted_radius() {
    let (b, c, big_r) = one_ball();
    let ray = Ray::new(c - Vec3::X * 5.0, Vec3::X);
    let h = b.intersect(&ray, f32::INFINITY).unwrap();
    assert!((h.t as f64 - (5.0 - big_r)).abs() < 1e-5, "{}", h.t);
    let n = b.surface(&ray, &h).geometric_normal;
    assert!((n + Vec3::X).length() < 1e-5, "{n:?}");
    // Off centre by 0.5: the chord's near end.
    let ray = Ray::new(c + Vec3::new(-5.0, 0.5, 0.0), Vec3::X);
    let h = b.intersect(&ray, f32::INFINITY).unwrap();
    let want = 5.0 - (big_r * big_r - 0.25).sqrt();
    assert!((h.t as f64 - want).abs() < 1e-5, "{} vs {want}", h.t);
    // Past the iso-sphere but inside the ball's reach: no hit.
    let ray = Ray::new(c + Vec3::new(-5.0, big_r as f32 + 0.01, 0.0), Vec3::X);
    assert!(b.intersect(&ray, f32::INFINITY).is_none());
}

#[test]
fn a_threshold_above_the_strength_has_no_surface() {
    let c = Vec3::new(0.0, 0.0, 3.0);
    let b = Blob::new(1.5, vec![ball(1.0, 1.0, c)]).unwrap();
    for r in [
        Ray::new(c - Vec3::X * 5.0, Vec3::X),
        Ray::new(c, Vec3::Y),
        Ray::new(c + Vec3::new(0.1, 0.2, -4.0), Vec3::Z),
    ] {
        assert!(b.intersect(&r, f32::INFINITY).is_none(), "{r:?}");
    }
    // Two such balls overlapping reach it where they meet.
    let b = Blob::new(
        1.5,
        vec![
            ball(1.0, 1.0, Vec3::ZERO),
            ball(1.0, 1.0, Vec3::new(0.2, 0.0, 0.0)),
        ],
    )
    .unwrap();
    assert!(b
        .intersect(&Ray::new(Vec3::new(0.1, -5.0, 0.0), Vec3::Y), f32::INFINITY)
        .is_some());
}

#[test]
fn two_overlapping_balls_agree_with_bisection() {
    let b = pair();
    // Along the line of centres: the blob's outer ends.
    let along = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
    let t = check_against_reference(&b, &along, 1e-6).unwrap();
    // 1 − R² = sqrt(0.4) from the left ball alone (the right one does
    // not reach x < −0.4).
    let want = 5.0 - 0.6 - (1.0 - 0.4f64.sqrt()).sqrt();
    assert!((t as f64 - want).abs() < 1e-5, "{t} vs {want}");
    // Parallel to it, across the neck, and slanting.
    for y in [0.1f32, 0.3, 0.5, 0.55] {
        check_against_reference(&b, &Ray::new(Vec3::new(-5.0, y, 0.0), Vec3::X), 1e-6);
    }
    for x in [0.0f32, 0.2, 0.45, 0.7] {
        check_against_reference(&b, &Ray::new(Vec3::new(x, -5.0, 0.1), Vec3::Y), 1e-6);
    }
    check_against_reference(
        &b,
        &Ray::new(Vec3::new(-3.0, 2.0, 1.0), Vec3::new(3.0, -2.2, -1.0)),
        1e-6,
    );
    // Through the dip between the balls, from inside the first.
    let b = Blob::new(
        0.3,
        vec![
            ball(1.0, 1.0, Vec3::new(-0.9, 0.0, 0.0)),
            ball(1.0, 1.0, Vec3::new(0.9, 0.0, 0.0)),
        ],
    )
    .unwrap();
    let t = check_against_reference(&b, &Ray::new(Vec3::new(-0.9, 0.0, 0.0), Vec3::X), 1e-6);
    assert!(t.is_some());
}

#[test]
fn from_inside_the_leaving_surface_faces_along_the_ray() {
    let c = Vec3::new(2.0, 1.0, 0.0);
    let b = Blob::new(0.25, vec![ball(1.0, 1.0, c)]).unwrap();
    let dir = Vec3::new(0.0, 0.6, 0.8);
    let r = Ray::new(c, dir);
    let h = b.intersect(&r, f32::INFINITY).unwrap();
    // R = sqrt(1 − sqrt(0.25)) = sqrt(0.5).
    assert!((h.t - 0.5f32.sqrt()).abs() < 1e-5, "{}", h.t);
    let n = b.surface(&r, &h).geometric_normal;
    assert!((n - dir).length() < 1e-5, "{n:?}");
    let b = pair();
    let r = Ray::new(Vec3::ZERO, Vec3::Y);
    let h = b.intersect(&r, f32::INFINITY).unwrap();
    assert!(b.surface(&r, &h).geometric_normal.dot(r.dir) > 0.99);
    check_against_reference(&b, &r, 1e-6);
}

#[test]
fn normals_are_unit_and_outward() {
    let b = Blob::new(
        0.5,
        vec![
            ball(1.0, 1.2, Vec3::new(0.0, 0.0, 0.0)),
            ball(0.8, 0.9, Vec3::new(1.0, 0.3, 0.0)),
            ball(1.5, 0.7, Vec3::new(0.2, 1.0, 0.4)),
            ball(0.6, 1.0, Vec3::new(-0.5, -0.4, 0.9)),
        ],
    )
    .unwrap();
    let mut state = 777u32;
    let mut next = move || {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (state >> 8) as f32 / (1u32 << 24) as f32
    };
    let mut hits = 0;
    for _ in 0..200 {
        let o = (Vec3::new(next(), next(), next()) - 0.5) * 8.0;
        let aim = (Vec3::new(next(), next(), next()) - 0.5) * 2.0;
        let r = Ray::new(o, aim - o);
        let Some(h) = b.intersect(&r, f32::INFINITY) else {
            continue;
        };
        let s = b.surface(&r, &h);
        let n = s.geometric_normal;
        assert!((n.length() - 1.0).abs() < 1e-6);
        let p = s.point.as_dvec3();
        let nd = n.as_dvec3();
        let thr = b.threshold() as f64;
        assert!(density(b.balls(), p + nd * 1e-3) < thr, "{r:?}");
        assert!(density(b.balls(), p - nd * 1e-3) > thr, "{r:?}");
        assert!((density(b.balls(), p) - thr).abs() < 1e-5);
        // Coming from outside: entering, against the normal.
        if density(b.balls(), r.origin.as_dvec3()) < thr {
            assert!(n.dot(r.dir) < 0.0);
        }
        hits += 1;
    }
    assert!(hits > 40, "{hits}");
}

#[test]
fn t_max_is_respected() {
    let b = pair();
    let r = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
    let t = b.intersect(&r, f32::INFINITY).unwrap().t;
    assert!(b.intersect(&r, t - 1e-4).is_none());
    assert_eq!(b.intersect(&r, t + 1e-4).map(|h| h.t), Some(t));
    assert!(b.intersect(&r, 0.0).is_none());
    assert!(b.intersect(&r, f32::NAN).is_none());
    // From inside, the exit is beyond a short t_max.
    let r = Ray::new(Vec3::new(-0.6, 0.0, 0.0), Vec3::Y);
    assert!(b.intersect(&r, 0.1).is_none());
    assert!(b.intersect(&r, 2.0).is_some());
}

#[test]
fn many_balls_take_the_heap_path() {
    // A chain of 40 balls (more than fit in the stack buffer).
    let balls: Vec<_> = (0..40)
        .map(|i| {
            let x = i as f32 * 0.5;
            ball(1.0, 0.6, Vec3::new(x, 0.2 * (x * 0.7).sin(), 0.0))
        })
        .collect();
    let b = Blob::new(0.6, balls).unwrap();
    let mut hits = 0;
    for i in 0..20 {
        let x = i as f32 * 1.03 + 0.1;
        let r = Ray::new(Vec3::new(x, -3.0, 0.15), Vec3::new(0.1, 1.0, 0.0));
        hits += check_against_reference(&b, &r, 1e-6).is_some() as usize;
    }
    let r = Ray::new(Vec3::new(-3.0, 0.0, 0.0), Vec3::X);
    hits += check_against_reference(&b, &r, 1e-6).is_some() as usize;
    assert!(hits > 15, "{hits}");
}

#[test]
fn a_ray_from_far_away_keeps_its_digits() {
    let b = pair();
    let aim = Vec3::new(0.3, 0.2, 0.1);
    for from in [Vec3::new(1e4, 2e3, -3e3), Vec3::new(-5e3, 5e3, 5e3)] {
        let r = Ray::new(from, aim - from);
        let h = b.intersect(&r, f32::INFINITY).unwrap();
        let t = h.t as f64;
        // The reference along the same ray in f64, searched near the
        // hit (the blob is 3.2 across).
        let want = reference_between(&b, &r, t - 4.0, t + 1.0).unwrap();
        assert!((t - want).abs() < 1e-7 * want, "{t} vs {want}");
        // f32 keeps t only to ~5e-4 here: the surface point is put back
        // onto the surface.
        let p = b.surface(&r, &h).point.as_dvec3();
        let thr = b.threshold() as f64;
        assert!((density(b.balls(), p) - thr).abs() < 1e-5, "{p:?}");
    }
}

#[test]
fn a_tiny_ball_far_from_a_big_one_is_exact() {
    // Expanded about a point of the ray far away in its own units, the
    // small ball's quartic would cancel to nothing.
    let small = Vec3::new(9.0, 0.0, 0.0);
    let b = Blob::new(
        0.25,
        vec![ball(1.0, 5.0, Vec3::ZERO), ball(1.0, 1e-3, small)],
    )
    .unwrap();
    let big_r = 1e-3 * 0.5f64.sqrt();
    for (from, dir) in [
        (small - Vec3::X * 0.01, Vec3::X),
        (
            small + Vec3::new(0.003, 0.004, 0.0),
            -Vec3::new(0.6, 0.8, 0.0),
        ),
    ] {
        let r = Ray::new(from, dir);
        let h = b.intersect(&r, f32::INFINITY).unwrap();
        let want = (from - small).length() as f64 - big_r;
        assert!((h.t as f64 - want).abs() < 1e-8, "{} vs {want}", h.t);
        // Radial from the small ball's centre (which the f32 origin
        // misses by its rounding, a visible angle at this size).
        let s = b.surface(&r, &h);
        let radial = (s.point.as_dvec3() - small.as_dvec3()).normalize();
        assert!((s.geometric_normal.as_dvec3() - radial).length() < 1e-4);
        assert!((s.geometric_normal + r.dir).length() < 3e-3);
    }
    // Both balls in one ray: the big one first, then (from inside the
    // gap) the small one.
    let r = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X);
    let want = 10.0 - 5.0 * 0.5f64.sqrt();
    assert!((b.intersect(&r, f32::INFINITY).unwrap().t as f64 - want).abs() < 1e-5);
    let r = Ray::new(Vec3::new(5.0, 0.0, 0.0), Vec3::X);
    let want = 4.0 - big_r;
    assert!((b.intersect(&r, f32::INFINITY).unwrap().t as f64 - want).abs() < 1e-6);
}

#[test]
fn bounds_hold_every_ball() {
    let b = pair();
    assert_eq!(b.bounds().min, Vec3::new(-1.6, -1.0, -1.0));
    assert_eq!(b.bounds().max, Vec3::new(1.6, 1.0, 1.0));
}

#[test]
fn odd_rays_miss_without_panicking() {
    let b = pair();
    let nan = Ray {
        origin: Vec3::new(f32::NAN, 0.0, 0.0),
        dir: Vec3::X,
    };
    assert!(b.intersect(&nan, f32::INFINITY).is_none());
    let zero = Ray {
        origin: Vec3::new(-5.0, 0.0, 0.0),
        dir: Vec3::ZERO,
    };
    assert!(b.intersect(&zero, f32::INFINITY).is_none());
    // A threshold of zero or below: everything is inside, no surface.
    let all = Blob::new(0.0, vec![ball(1.0, 1.0, Vec3::ZERO)]).unwrap();
    assert!(all
        .intersect(&Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X), f32::INFINITY)
        .is_none());
}

#[test]
fn at_a_point_of_no_slope_the_normal_faces_the_ray() {
    // Midway between two equal balls their slopes cancel exactly.
    let b = Blob::new(
        0.2,
        vec![
            ball(1.0, 1.5, Vec3::new(-1.0, 0.0, 0.0)),
            ball(1.0, 1.5, Vec3::new(1.0, 0.0, 0.0)),
        ],
    )
    .unwrap();
    let r = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    let s = b.surface(&r, &PrimHit::at(5.0));
    assert_eq!(s.point, Vec3::ZERO);
    assert_eq!(s.geometric_normal, -Vec3::Z);
}

#[test]
fn grazing_rays_find_the_surface_to_f32_precision() {
    // Rays that barely touch one ball: the interval's quartic has a near
    // double root there, the worst case for its digits.
    let b = Blob::new(0.5, vec![ball(1.0, 1.0, Vec3::ZERO)]).unwrap();
    // The surface is the sphere of radius sqrt(1 - sqrt(0.5)).
    let radius = (1.0 - 0.5f64.sqrt()).sqrt();
    for k in 1..8 {
        let y = radius * (1.0 - 10f64.powi(-k));
        let r = Ray::new(Vec3::new(-3.0, y as f32, 0.0), Vec3::X);
        let Some(h) = b.intersect(&r, f32::INFINITY) else {
            continue;
        };
        let y = r.origin.y as f64;
        let want = 3.0 - (radius * radius - y * y).sqrt();
        let err = (h.t as f64 - want).abs();
        assert!(
            err < 4e-7 * want,
            "offset 1e-{k}: {} vs {want} ({err:e})",
            h.t
        );
    }
}

#[test]
fn a_balls_largest_density_over_an_interval_bounds_it_everywhere_there() {
    // The bound that lets an interval go unsolved: never below the ball's
    // density anywhere in the interval, and reached where the ray comes
    // nearest the centre within it (at the centre's foot, or an end).
    let blob = pair();
    let ball = blob.balls()[1];
    let mut reached = [0; 3];
    for i in 0..200 {
        let a = i as f64 * 0.37;
        let base = DVec3::new(-3.0, a.sin() * 0.8, a.cos() * 0.5);
        let dir = (DVec3::new(1.0, (a * 1.3).cos() * 0.3, 0.1)).normalize();
        let Some((m, enter, leave)) = blob.meet(&ball, base, dir) else {
            continue;
        };
        // A piece of the ball's span: before the foot, around it, after.
        let span = leave - enter;
        let (from, to) = match i % 3 {
            0 => (enter, enter + span * 0.3),
            1 => (enter + span * 0.2, leave - span * 0.2),
            _ => (leave - span * 0.3, leave),
        };
        let most = m.density_at_most_within(from, to);
        let mut highest = 0.0f64;
        for k in 0..=100 {
            let tau = from + (to - from) * k as f64 / 100.0;
            let here = m.density_from(tau)[0];
            assert!(
                here <= most * (1.0 + 1e-12) + 1e-15,
                "{i}: {here} above {most}"
            );
            highest = highest.max(here);
        }
        let foot = m.mid.clamp(from, to);
        assert!((m.density_from(foot)[0] - most).abs() < 1e-12, "{i}");
        assert!(
            most - highest < 0.05 * most + 1e-12,
            "{i}: {most} far above {highest}"
        );
        reached[i % 3] += 1;
    }
    assert!(reached.iter().all(|&n| n > 20), "{reached:?}");
}

#[test]
fn the_final_newton_steps_settle_on_the_root_from_near_it() {
    // One ball (size 1.5): along base + τ·1.5·x̂ from 5 before its centre
    // the surface lies at τ = (5 − R) / 1.5. Started 10⁻³ off, on either
    // side, the polish lands on it to the last digits.
    let (b, c, big_r) = one_ball();
    let base = c.as_dvec3() - DVec3::X * 5.0;
    let root = (5.0 - big_r) / 1.5;
    for off in [1e-3, -1e-3] {
        let x = b.polish(base, DVec3::X, root + off, 0.0, 10.0);
        assert!((x - root).abs() < 1e-9, "{off}: {x} vs {root}");
    }
}
