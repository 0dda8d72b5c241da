//! Micro-benchmarks of the intersection kernels: one primitive against a
//! fixed batch of rays, about half of which hit.
//!
//! Run: `cargo bench -p glint --bench kernels`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use glint::shapes::{Cone, FlatPolygon, Polygon, Sphere, Triangle};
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

criterion_group!(benches, kernels);
criterion_main!(benches);
