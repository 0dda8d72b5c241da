//! Micro-benchmarks of the intersection kernels: one primitive against a
//! fixed batch of rays, about half of which hit; the three ray/triangle
//! tests on the same many triangles; a plane-set polyhedron.
//!
//! Run: `cargo bench -p glint --bench kernels` (one group: add a filter,
//! e.g. `-- "triangle test"`).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use glint::shapes::{
    Cone, FlatPolygon, MollerTriangle, Polygon, Polyhedron, SnyderBarrTriangle, Sphere, Triangle,
};
use glint::{Ray, Vec3};

/// Rays from around (0, 0, 5) toward points of the square [-1, 1]² at z = 0.
fn rays() -> Vec<Ray> {
    (0..1024)
        .map(|i| {
            let (u, v) = ((i % 32) as f32 / 16.0 - 1.0, (i / 32) as f32 / 16.0 - 1.0);
            Ray::new(
                Vec3::new(0.1 * u, 0.1 * v, 5.0),
                Vec3::new(u, v, 0.0) - Vec3::new(0.1 * u, 0.1 * v, 5.0),
            )
        })
        .collect()
}

/// A gear-like outline: `teeth` teeth, 4 vertices each, in the z = 0 plane.
fn gear(teeth: usize) -> Vec<Vec3> {
    let mut v = Vec::new();
    for t in 0..teeth {
        for (k, r) in [(0.0, 0.7), (0.1, 0.7), (0.15, 0.95), (0.35, 0.95)] {
            let a = (t as f32 + k / 0.5) * std::f32::consts::TAU / teeth as f32;
            v.push(Vec3::new(r * a.cos(), r * a.sin(), 0.0));
        }
    }
    v
}

fn kernels(c: &mut Criterion) {
    let rays = rays();
    let sphere = Sphere::new(Vec3::ZERO, 0.7, false);
    c.bench_function("sphere", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| sphere.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });
    let tri = Triangle::new(
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    )
    .unwrap();
    c.bench_function("triangle (Badouel)", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| tri.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });
    let cone = Cone::new(
        Vec3::new(0.0, -1.0, 0.0),
        0.6,
        Vec3::new(0.0, 1.0, 0.0),
        0.3,
        false,
    );
    c.bench_function("cone", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| cone.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });

    // A 144-vertex concave face (as in the SPD gears): one crossing test
    // against the outline, or a test of every ear-clipped triangle. Inside
    // a hierarchy only the triangles near the ray are tested, so the second
    // figure is an upper bound of what triangulation costs per ray.
    let outline = gear(36);
    let mut pool = Vec::new();
    let flat = FlatPolygon::new(&outline, &mut pool);
    c.bench_function("polygon 144 (crossing)", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| flat.intersect(black_box(r), f32::INFINITY, &pool).is_some())
                .count()
        })
    });
    let normal = Polygon::corner_normal(&outline);
    let pieces: Vec<Triangle> = Polygon::triangulate(&outline)
        .into_iter()
        .filter_map(|[i, j, k]| {
            Triangle::with_normal(
                outline[i as usize],
                outline[j as usize],
                outline[k as usize],
                normal,
            )
        })
        .collect();
    c.bench_function("polygon 144 (all ear-clipped triangles)", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| {
                    pieces
                        .iter()
                        .any(|t| t.intersect(black_box(r), f32::INFINITY).is_some())
                })
                .count()
        })
    });
}

/// SplitMix64 in [0, 1): reproducible cases without a dependency.
fn uniform(state: &mut u64) -> f32 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
}

/// 4096 random triangles of about unit size in a 20-unit cube, each with
/// one ray from elsewhere in the cube aimed at a random point of the
/// triangle's plane near it: inside for about 40 % of them, outside for
/// the rest (misses past an edge, early or late in each test).
fn triangle_cases() -> (Vec<[Vec3; 3]>, Vec<Ray>) {
    let mut s = 0x7e57u64;
    let point = |half: f32, s: &mut u64| {
        Vec3::new(
            (uniform(s) * 2.0 - 1.0) * half,
            (uniform(s) * 2.0 - 1.0) * half,
            (uniform(s) * 2.0 - 1.0) * half,
        )
    };
    let mut tris = Vec::new();
    let mut rays = Vec::new();
    while tris.len() < 4096 {
        let a = point(10.0, &mut s);
        let (b, c) = (a + point(1.0, &mut s), a + point(1.0, &mut s));
        if (b - a).cross(c - a).length() < 0.05 {
            continue;
        }
        let (wb, wc) = (uniform(&mut s) * 1.2 - 0.2, uniform(&mut s) * 1.2 - 0.2);
        let target = a + (b - a) * wb + (c - a) * wc;
        let origin = point(10.0, &mut s);
        tris.push([a, b, c]);
        rays.push(Ray::new(origin, target - origin));
    }
    (tris, rays)
}

/// The three triangle tests on the same triangles and rays (ray i against
/// triangle i), each prepared as the geometry prepares it.
fn triangle_tests(c: &mut Criterion) {
    let (tris, rays) = triangle_cases();
    let badouel: Vec<Triangle> = tris
        .iter()
        .map(|&[a, b, c]| Triangle::new(a, b, c).unwrap())
        .collect();
    let moller: Vec<MollerTriangle> = tris
        .iter()
        .zip(&badouel)
        .map(|(&[a, b, c], t)| MollerTriangle::with_normal(a, b, c, t.normal()).unwrap())
        .collect();
    let snyder_barr: Vec<SnyderBarrTriangle> = tris
        .iter()
        .zip(&badouel)
        .map(|(&[a, b, c], t)| SnyderBarrTriangle::with_normal(a, b, c, t.normal()).unwrap())
        .collect();
    let hits = badouel
        .iter()
        .zip(&rays)
        .filter(|(t, r)| t.intersect(r, f32::INFINITY).is_some())
        .count();
    let mut group = c.benchmark_group(format!("triangle test, 4096 rays, {hits} hits"));
    group.throughput(criterion::Throughput::Elements(rays.len() as u64));
    group.bench_function("badouel", |b| {
        b.iter(|| {
            badouel
                .iter()
                .zip(&rays)
                .filter(|(t, r)| t.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });
    group.bench_function("moller", |b| {
        b.iter(|| {
            moller
                .iter()
                .zip(&rays)
                .filter(|(t, r)| t.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });
    group.bench_function("snyder-barr", |b| {
        b.iter(|| {
            snyder_barr
                .iter()
                .zip(&rays)
                .filter(|(t, r)| t.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });
    group.finish();
}

/// A plane-set cube against the kernel rays (about half hit), beside the
/// same box's twelve triangles.
fn polyhedron(c: &mut Criterion) {
    let rays = rays();
    let cube = Polyhedron::cuboid(Vec3::new(-0.7, -0.7, -0.7), Vec3::new(0.7, 0.7, 0.7)).unwrap();
    c.bench_function("polyhedron (6 planes)", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| cube.intersect(black_box(r), f32::INFINITY).is_some())
                .count()
        })
    });
}

criterion_group!(benches, kernels, triangle_tests, polyhedron);
criterion_main!(benches);
