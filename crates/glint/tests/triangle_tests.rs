//! The three ray/triangle tests (`--triangle-test`): Badouel, Möller–Trumbore
//! and Snyder–Barr must find the same hits — the same distance and the same
//! barycentric coordinates, up to rounding — on random triangles and rays,
//! on edges, vertices and parallel rays, and so give the same ray counts on
//! a whole SPD render.

use glint::accel::AccelKind;
use glint::accel::AccelOptions;
use glint::geometry::{CompileOptions, TriangleTest};
use glint::render::{quantize, NoProgress, RenderSettings};
use glint::shapes::{MollerTriangle, SnyderBarrTriangle, Triangle};
use glint::PreparedScene;
use glint::{spd, Counters, Ray, Scene, Vec3};

type Found = Option<(f32, f32, f32)>;

/// The three tests of triangle `a b c` (front side as wound).
struct Three {
    badouel: Triangle,
    moller: MollerTriangle,
    snyder_barr: SnyderBarrTriangle,
}

impl Three {
    fn new(a: Vec3, b: Vec3, c: Vec3) -> Option<Three> {
        let badouel = Triangle::new(a, b, c)?;
        let front = badouel.normal();
        Some(Three {
            badouel,
            moller: MollerTriangle::with_normal(a, b, c, front)?,
            snyder_barr: SnyderBarrTriangle::with_normal(a, b, c, front)?,
        })
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> [Found; 3] {
        [
            self.badouel.intersect(ray, t_max),
            self.moller.intersect(ray, t_max),
            self.snyder_barr.intersect(ray, t_max),
        ]
    }
}

const NAMES: [&str; 3] = ["badouel", "moller", "snyder-barr"];

/// SplitMix64, for reproducible random cases without a dependency.
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn in_cube(&mut self, half: f64) -> Vec3 {
        Vec3::new(
            ((self.next() * 2.0 - 1.0) * half) as f32,
            ((self.next() * 2.0 - 1.0) * half) as f32,
            ((self.next() * 2.0 - 1.0) * half) as f32,
        )
    }
}

/// The exact answer in f64: (t, β, γ) of the ray against the triangle's
/// plane, and the cosine between the ray and the plane.
fn reference(a: Vec3, b: Vec3, c: Vec3, ray: &Ray) -> (f64, f64, f64, f64) {
    let (a, e1, e2) = (a.as_dvec3(), (b - a).as_dvec3(), (c - a).as_dvec3());
    let (o, d) = (ray.origin.as_dvec3(), ray.dir.as_dvec3());
    let p = d.cross(e2);
    let det = e1.dot(p);
    let s = o - a;
    let q = s.cross(e1);
    let n = e1.cross(e2);
    let cosine = (n.dot(d) / n.length()).abs();
    (e2.dot(q) / det, s.dot(p) / det, d.dot(q) / det, cosine)
}

#[test]
fn all_three_agree_on_random_triangles_and_rays() {
    let mut rng = Random(0x5eed);
    let (mut hits, mut misses, mut compared) = (0, 0, 0);
    for case in 0..4000 {
        let (a, b, c) = (rng.in_cube(1.0), rng.in_cube(1.0), rng.in_cube(1.0));
        let Some(three) = Three::new(a, b, c) else {
            continue;
        };
        // Slivers make every test's barycentrics ill-conditioned in f32;
        // keep triangles of some height for their longest edge.
        let longest = [b - a, c - b, a - c].map(|e| e.length_squared());
        let area = (b - a).cross(c - a).length() * 0.5;
        if area < 0.05 * longest.into_iter().fold(0.0, f32::max) {
            continue;
        }
        // Aim near the triangle (inside and outside it) from anywhere.
        let (wb, wc) = (rng.next() * 1.2 - 0.2, rng.next() * 1.2 - 0.2);
        let target = a + (b - a) * wb as f32 + (c - a) * wc as f32;
        let origin = rng.in_cube(4.0);
        let ray = Ray::new(origin, target - origin);
        // Half the rays stop short of their target, or about there.
        let t_max = if case % 2 == 0 {
            f32::INFINITY
        } else {
            (target - origin).length() * (0.5 + rng.next() as f32)
        };
        let (t, beta, gamma, cosine) = reference(a, b, c, &ray);
        let margin = beta.min(gamma).min(1.0 - beta - gamma);
        // Where rounding may decide (near an edge, a grazing ray, a hit at
        // the ends of the segment) the tests may differ; elsewhere not.
        let t_max64 = t_max as f64;
        if margin.abs() < 1e-4
            || cosine < 1e-2
            || t.abs() < 1e-4
            || (t - t_max64).abs() < 1e-4 * t_max64.min(1e6)
        {
            continue;
        }
        compared += 1;
        let expect_hit = margin > 0.0 && t > 0.0 && t < t_max64;
        for (name, found) in NAMES.iter().zip(three.intersect(&ray, t_max)) {
            assert_eq!(found.is_some(), expect_hit, "{name}, case {case}");
            if let Some((ft, fb, fg)) = found {
                let tol = |x: f64| 2e-4 * (1.0 + x.abs());
                assert!((ft as f64 - t).abs() < tol(t), "{name} t {ft} vs {t}");
                assert!((fb as f64 - beta).abs() < 2e-4, "{name} β {fb} vs {beta}");
                assert!((fg as f64 - gamma).abs() < 2e-4, "{name} γ {fg} vs {gamma}");
            }
        }
        if expect_hit {
            hits += 1;
        } else {
            misses += 1;
        }
    }
    // Both outcomes are well represented.
    assert!(compared > 2500, "{compared}");
    assert!(hits > 600 && misses > 600, "{hits} hits, {misses} misses");
}

fn unit_right_triangle() -> Three {
    Three::new(Vec3::ZERO, Vec3::X, Vec3::Y).unwrap()
}

fn down_at(x: f32, y: f32) -> Ray {
    Ray::new(Vec3::new(x, y, 1.0), -Vec3::Z)
}

#[test]
fn edges_and_vertices_are_hit_by_all_three_with_the_same_barycentrics() {
    let tri = unit_right_triangle();
    // (x, y) = (β, γ) here: vertices, edge midpoints, the hypotenuse.
    for (x, y) in [
        (0.0, 0.0),
        (1.0, 0.0),
        (0.0, 1.0),
        (0.5, 0.0),
        (0.0, 0.5),
        (0.5, 0.5),
        (0.25, 0.75),
    ] {
        for (name, found) in NAMES
            .iter()
            .zip(tri.intersect(&down_at(x, y), f32::INFINITY))
        {
            assert_eq!(found, Some((1.0, x, y)), "{name} at {x} {y}");
        }
    }
}

#[test]
fn just_outside_each_edge_all_three_miss() {
    let tri = unit_right_triangle();
    let e = 1e-5;
    for (x, y) in [
        (0.5, -e),
        (-e, 0.5),
        (0.5 + e, 0.5 + e),
        (1.0 + e, 0.0),
        (-e, -e),
    ] {
        for (name, found) in NAMES
            .iter()
            .zip(tri.intersect(&down_at(x, y), f32::INFINITY))
        {
            assert_eq!(found, None, "{name} at {x} {y}");
        }
    }
}

#[test]
fn parallel_rays_miss_in_and_above_the_plane() {
    let tri = unit_right_triangle();
    for origin in [Vec3::new(-1.0, 0.25, 0.0), Vec3::new(-1.0, 0.25, 0.5)] {
        for dir in [Vec3::X, Vec3::new(1.0, 1.0, 0.0), -Vec3::Y] {
            let ray = Ray::new(origin, dir);
            for (name, found) in NAMES.iter().zip(tri.intersect(&ray, f32::INFINITY)) {
                assert_eq!(found, None, "{name} from {origin} along {dir}");
            }
        }
    }
}

#[test]
fn back_faces_and_segment_ends_agree() {
    let tri = unit_right_triangle();
    let up = Ray::new(Vec3::new(0.2, 0.3, -2.0), Vec3::Z);
    for (name, found) in NAMES.iter().zip(tri.intersect(&up, f32::INFINITY)) {
        let (t, b, g) = found.unwrap_or_else(|| panic!("{name} missed the back"));
        assert!((t - 2.0).abs() < 1e-6 && (b - 0.2).abs() < 1e-6 && (g - 0.3).abs() < 1e-6);
    }
    for (name, found) in NAMES.iter().zip(tri.intersect(&up, 2.0)) {
        assert_eq!(found, None, "{name}: t_max is excluded");
    }
    let away = Ray::new(Vec3::new(0.2, 0.3, -2.0), -Vec3::Z);
    for (name, found) in NAMES.iter().zip(tri.intersect(&away, f32::INFINITY)) {
        assert_eq!(found, None, "{name}: behind the origin");
    }
}

fn spd_render(scene: &Scene, triangle_test: TriangleTest) -> (Counters, Vec<[u8; 3]>) {
    let settings = RenderSettings {
        spd: true,
        ..RenderSettings::for_scene(scene)
    };
    let options = CompileOptions {
        triangle_test,
        ..CompileOptions::default()
    };
    let p = PreparedScene::from_scene(scene, AccelKind::Bvh, options, &AccelOptions::default())
        .unwrap();
    assert_eq!(p.root().geometry.options().triangle_test, triangle_test);
    let out = p.render(&settings, None, &NoProgress).unwrap();
    let pixels = out
        .image
        .pixels
        .iter()
        .map(|c| c.to_array().map(quantize))
        .collect();
    (out.counters, pixels)
}

/// The counts the SPD procedure compares, as a tuple.
fn rays(c: &Counters) -> [u64; 6] {
    [
        c.eye,
        c.eye_hit,
        c.shadow,
        c.shadow_blocked,
        c.reflect,
        c.refract,
    ]
}

/// Rays that meet an edge or vertex shared by several triangles are where
/// the tests differ: each rounds its own way, so one may hit the face on
/// one side of the edge, another the face on the other side, and one may
/// slip through between them (none of the three is watertight). On tetra
/// that happens for one ray in 263 169, and changes one shadow ray; all
/// other counts are identical.
#[test]
fn tetra_spd_ray_counts_are_identical_for_the_three_tests_but_at_shared_edges() {
    let g = spd::find("tetra").unwrap();
    let scene = g.generate(&g.default_options()).unwrap();
    let (want, want_pixels) = spd_render(&scene, TriangleTest::Badouel);
    assert_eq!(want.eye, 513 * 513);
    assert!(want.eye_hit > 40_000 && want.shadow > 40_000);
    for test in [TriangleTest::Moller, TriangleTest::SnyderBarr] {
        let (got, pixels) = spd_render(&scene, test);
        eprintln!("tetra: badouel {:?}, {test} {:?}", rays(&want), rays(&got));
        let (w, g) = (rays(&want), rays(&got));
        // Eye rays and their hits, reflection and refraction: identical.
        assert_eq!([g[0], g[1], g[4], g[5]], [w[0], w[1], w[4], w[5]], "{test}");
        // Shadow rays and blocked ones: at most 1 in 10 000 apart.
        for k in [2, 3] {
            assert!(
                w[k].abs_diff(g[k]) <= 1 + w[k] / 10_000,
                "{test}: {w:?} vs {g:?}"
            );
        }
        let worst = pixels
            .iter()
            .zip(&want_pixels)
            .flat_map(|(p, q)| p.iter().zip(q).map(|(&a, &b)| a.abs_diff(b)))
            .max()
            .unwrap_or(0);
        // The one corner ray that differs is averaged with three others.
        assert!(worst <= 64, "{test}: a pixel differs by {worst} levels");
        let far = pixels
            .iter()
            .zip(&want_pixels)
            .filter(|(p, q)| p.iter().zip(q.iter()).any(|(&a, &b)| a.abs_diff(b) > 1))
            .count();
        assert!(far <= 4, "{test}: {far} pixels differ by more than 1 level");
    }
}

#[test]
fn smooth_patches_shade_alike_for_the_three_tests() {
    // Teapot at size 2: 240 patches, whose normals are interpolated with
    // the barycentrics each test returns.
    let g = spd::find("teapot").unwrap();
    let scene = g
        .generate(&spd::GenOptions {
            size: 2,
            ..g.default_options()
        })
        .unwrap();
    let (want, want_pixels) = spd_render(&scene, TriangleTest::Badouel);
    for test in [TriangleTest::Moller, TriangleTest::SnyderBarr] {
        let (got, pixels) = spd_render(&scene, test);
        // Rounding of hit points may turn a grazing shadow ray; allow a
        // few in a thousand.
        for (w, g) in rays(&want).iter().zip(rays(&got)) {
            assert!(w.abs_diff(g) * 1000 <= *w.max(&1) * 3, "{test}: {w} vs {g}");
        }
        let far = pixels
            .iter()
            .zip(&want_pixels)
            .filter(|(p, q)| p.iter().zip(q.iter()).any(|(&a, &b)| a.abs_diff(b) > 1))
            .count();
        assert!(far * 1000 <= pixels.len(), "{test}: {far} pixels differ");
    }
}
