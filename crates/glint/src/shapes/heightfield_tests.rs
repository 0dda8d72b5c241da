//! Tests of `heightfield.rs`.

use super::*;
use crate::formats::heightfield::parse_heightfield;

fn field(n: u32, height: impl Fn(f32, f32) -> f32) -> Heightfield {
    let s = (n - 1) as f32;
    let heights = (0..n * n)
        .map(|k| height((k % n) as f32 / s, (k / n) as f32 / s))
        .collect();
    Heightfield::new(HeightSamples { size: n, heights }).unwrap()
}

fn close(a: Vec3, b: Vec3, eps: f32) -> bool {
    (a - b).length() < eps
}

/// Fixed-seed xorshift, 0..1.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

/// Every drawn triangle tested, in f64 with a hair of tolerance on the
/// barycentrics (Möller–Trumbore): the reference the walk must agree
/// with.
fn brute_force(f: &Heightfield, ray: &Ray) -> Option<f64> {
    let n = f.cells as f64;
    let o = ray.origin.as_dvec3();
    let d = ray.dir.as_dvec3();
    let mut best: Option<f64> = None;
    for cj in 0..f.cells {
        for ci in 0..f.cells {
            let h = f.corners(ci, cj);
            let (lower, upper) = present(&h);
            let p = |i: usize, j: usize, z: f64| {
                glam::DVec3::new((ci + i) as f64 / n, (cj + j) as f64 / n, z)
            };
            let [h00, h10, h01, h11] = h;
            let tris = [
                (lower, [p(0, 0, h00), p(1, 0, h10), p(0, 1, h01)]),
                (upper, [p(1, 0, h10), p(1, 1, h11), p(0, 1, h01)]),
            ];
            for (drawn, [a, b, c]) in tris {
                if !drawn {
                    continue;
                }
                let (e1, e2) = (b - a, c - a);
                let pv = d.cross(e2);
                let det = e1.dot(pv);
                if det.abs() < 1e-300 {
                    continue;
                }
                let tv = o - a;
                let u = tv.dot(pv) / det;
                let qv = tv.cross(e1);
                let v = d.dot(qv) / det;
                let t = e2.dot(qv) / det;
                let tol = 1e-9;
                if u >= -tol && v >= -tol && u + v <= 1.0 + tol && t > 0.0 {
                    best = Some(best.map_or(t, |b: f64| b.min(t)));
                }
            }
        }
    }
    best
}

#[test]
fn flat_field_from_above_at_the_exact_distance() {
    let f = field(9, |_, _| 0.5);
    for (origin, dir) in [
        (Vec3::new(0.3, 0.6, 2.0), -Vec3::Z),
        (Vec3::new(0.0, 0.0, 2.0), -Vec3::Z),
        (Vec3::new(1.0, 1.0, 2.0), -Vec3::Z),
        (Vec3::new(0.1, 0.2, 1.5), Vec3::new(0.3, 0.4, -1.0)),
    ] {
        let r = Ray::new(origin, dir);
        let hit = f.intersect(&r, f32::INFINITY).unwrap();
        let expected = (origin.z - 0.5) / -r.dir.z;
        assert!((hit.t - expected).abs() < 1e-6, "{origin:?}: {}", hit.t);
        let s = f.surface(&r, &hit);
        assert_eq!(s.geometric_normal, Vec3::Z);
        assert_eq!(s.shading_normal, Vec3::Z);
        let p = r.at(hit.t);
        assert!(close(s.point, p, 1e-6), "{:?} {p:?}", s.point);
        assert!((s.uv - Vec2::new(p.x, p.y)).length() < 1e-6);
        assert!(close(s.dpdu, Vec3::X, 1e-6) && close(s.dpdv, Vec3::Y, 1e-6));
    }
    assert_eq!(
        f.bounds(),
        Aabb::new(Vec3::new(0.0, 0.0, 0.5), Vec3::new(1.0, 1.0, 0.5))
    );
    assert!(!f.is_closed());
    // Beyond t_max and behind the origin: nothing.
    let r = Ray::new(Vec3::new(0.3, 0.6, 2.0), -Vec3::Z);
    assert!(f.intersect(&r, 1.5).is_none());
    assert!(f.intersect(&r, 1.500_1).is_some());
    let up = Ray::new(Vec3::new(0.3, 0.6, 2.0), Vec3::Z);
    assert!(f.intersect(&up, f32::INFINITY).is_none());
    // A flat field at height 0 has a box of no thickness at all: still met,
    // straight down and slanting.
    let ground = field(9, |_, _| 0.0);
    for (origin, dir) in [
        (Vec3::new(0.3, 0.6, 2.0), -Vec3::Z),
        (Vec3::new(0.1, 0.2, 1.5), Vec3::new(0.3, 0.4, -1.0)),
    ] {
        let r = Ray::new(origin, dir);
        let hit = ground.intersect(&r, f32::INFINITY);
        let expected = origin.z / -r.dir.z;
        assert!(
            hit.is_some_and(|h| (h.t - expected).abs() < 1e-6),
            "{origin:?}: {hit:?}"
        );
    }
}

#[test]
fn tilted_field_has_the_tilted_normal() {
    // z = x: normal (−1, 0, 1)/√2 on both triangles of every cell.
    let f = field(5, |x, _| x);
    for (x, y) in [(0.3, 0.7), (0.6, 0.1), (0.125, 0.875), (0.9, 0.95)] {
        let r = Ray::new(Vec3::new(x, y, 3.0), -Vec3::Z);
        let hit = f.intersect(&r, f32::INFINITY).unwrap();
        assert!((hit.t - (3.0 - x)).abs() < 1e-6, "{x} {y}: {}", hit.t);
        let s = f.surface(&r, &hit);
        let n = Vec3::new(-1.0, 0.0, 1.0).normalize();
        assert!(
            close(s.geometric_normal, n, 1e-6),
            "{:?}",
            s.geometric_normal
        );
        assert!(close(s.dpdu, Vec3::new(1.0, 0.0, 1.0), 1e-5));
        assert!(close(s.dpdv, Vec3::Y, 1e-5));
        assert!(close(s.point, Vec3::new(x, y, x), 1e-6));
    }
    // Obliquely, the distance is where the ray meets the plane z = x.
    let r = Ray::new(Vec3::new(0.0, 0.5, 1.0), Vec3::new(1.0, 0.0, -1.0));
    let t = f.intersect(&r, f32::INFINITY).unwrap().t;
    assert!((t - 0.5 * 2f32.sqrt()).abs() < 1e-6, "{t}");
}

#[test]
fn holes_let_rays_through() {
    // A hole at sample (1, 1), the middle of a 3 × 3 field: every
    // triangle touches it but the lower one of cell (0, 0) (x + y ≤ ½)
    // and the upper one of cell (1, 1) (x + y ≥ 3/2).
    let mut heights = vec![0.0f32; 9];
    heights[4] = -1000.0;
    let f = Heightfield::new(HeightSamples { size: 3, heights }).unwrap();
    let down = |x: f32, y: f32| Ray::new(Vec3::new(x, y, 1.0), -Vec3::Z);
    assert!(f.intersect(&down(0.1, 0.1), f32::INFINITY).is_some());
    assert!(f.intersect(&down(0.9, 0.9), f32::INFINITY).is_some());
    for (x, y) in [(0.4, 0.4), (0.6, 0.4), (0.4, 0.6), (0.6, 0.6), (0.5, 0.5)] {
        assert!(f.intersect(&down(x, y), f32::INFINITY).is_none(), "{x} {y}");
    }
    // A slanting ray over the hole reaches the far triangle.
    let r = Ray::new(Vec3::new(0.3, 0.3, 0.5), Vec3::new(1.0, 1.0, -1.0));
    let hit = f.intersect(&r, f32::INFINITY).unwrap();
    let p = r.at(hit.t);
    assert!(p.x + p.y > 1.5 && p.z.abs() < 1e-6, "{p:?}");
    // NaN read from a file is a hole as well; all holes: no field.
    let mut file = vec![0.0f32; 4];
    file[0] = f32::NAN;
    let bytes = crate::formats::heightfield::write_heightfield(
        &HeightSamples {
            size: 2,
            heights: file,
        },
        true,
    );
    let f = Heightfield::new(parse_heightfield(&bytes, "nan.hf").unwrap()).unwrap();
    assert!(f.intersect(&down(0.1, 0.1), f32::INFINITY).is_none());
    assert!(f.intersect(&down(0.9, 0.9), f32::INFINITY).is_some());
    let all = HeightSamples {
        size: 2,
        heights: vec![-1000.0, 0.0, 0.0, -2000.0],
    };
    assert!(Heightfield::new(all).is_none());
    let odd = HeightSamples {
        size: 3,
        heights: vec![0.0; 8],
    };
    assert!(Heightfield::new(odd).is_none());
    let tiny = HeightSamples {
        size: 1,
        heights: vec![0.0],
    };
    assert!(Heightfield::new(tiny).is_none());
}

#[test]
fn rays_along_edges_and_diagonals_do_not_leak() {
    // 17 × 17 random heights in 0.1..0.9. Each ray runs from z = 2 to
    // z = 0 between two points of the square, so it must cross the
    // surface; the points lie on a 1/64 grid (4 to a cell), so many rays
    // run exactly along cell edges or the split diagonals, or through
    // corners.
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let n = 17u32;
    let heights = (0..n * n).map(|_| 0.1 + 0.8 * rng.next()).collect();
    let f = Heightfield::new(HeightSamples { size: n, heights }).unwrap();
    let toward_middle = |a: f32, step: f32| if a < 0.5 { a + step } else { a - step };
    let mut rays = 0;
    for a in 0..=64 {
        for b in 0..=64 {
            let (x, y) = (a as f32 / 64.0, b as f32 / 64.0);
            // The split diagonals run along (1, −1): go that way or back,
            // whichever has more room in the square (none at the corners
            // (0, 0) and (1, 1), where the ray is vertical).
            let (ahead, back) = ((1.0 - x).min(y), x.min(1.0 - y));
            let anti = if ahead >= back {
                ahead.min(0.25)
            } else {
                -back.min(0.25)
            };
            let ends = [
                (x, y),
                (toward_middle(x, 0.25), y),
                (x, toward_middle(y, 0.25)),
                (x + anti, y - anti),
                (toward_middle(x, 0.25), toward_middle(y, 0.25)),
                (toward_middle(x, 0.15), toward_middle(y, 0.2)),
            ];
            for (ex, ey) in ends {
                let from = Vec3::new(x, y, 2.0);
                let to = Vec3::new(ex, ey, 0.0);
                let r = Ray::new(from, to - from);
                let hit = f.intersect(&r, f32::INFINITY);
                let Some(hit) = hit else {
                    panic!("leak: {from:?} -> {to:?}");
                };
                let reference = brute_force(&f, &r).expect("reference hit");
                assert!(
                    (hit.t as f64 - reference).abs() < 1e-5,
                    "{from:?} -> {to:?}: {} vs {reference}",
                    hit.t
                );
                let s = f.surface(&r, &hit);
                assert!(close(s.point, r.at(hit.t), 1e-5));
                assert!(s.geometric_normal.z > 0.0);
                rays += 1;
            }
        }
    }
    assert!(rays >= 10_000);
    // The same along the exact lines, but every 1/64 in between too,
    // for vertical rays: all hit.
    for a in 0..=256 {
        let x = a as f32 / 256.0;
        for y in [0.0, 0.5, 1.0, 1.0 - x, x] {
            let r = Ray::new(Vec3::new(x, y, 2.0), -Vec3::Z);
            assert!(f.intersect(&r, f32::INFINITY).is_some(), "{x} {y}");
        }
    }
}

#[test]
fn grazing_rays() {
    // Nearly parallel to a flat field: meets it at x = 0.5.
    let f = field(9, |_, _| 0.5);
    let dir = Vec3::new(1.0, 0.0, -1e-3);
    let r = Ray::new(Vec3::new(-0.5, 0.37, 0.5 + 1e-3), dir);
    let hit = f.intersect(&r, f32::INFINITY).unwrap();
    let p = r.at(hit.t);
    assert!(
        (p.x - 0.5).abs() < 1e-4 && (p.z - 0.5).abs() < 1e-6,
        "{p:?}"
    );
    // Just above and parallel: no hit; exactly in the surface: no panic.
    let above = Ray::new(Vec3::new(-0.5, 0.37, 0.5 + 1e-5), Vec3::X);
    assert!(f.intersect(&above, f32::INFINITY).is_none());
    let inside = Ray::new(Vec3::new(-0.5, 0.37, 0.5), Vec3::X);
    let _ = f.intersect(&inside, f32::INFINITY);
    // Over random terrain at a shallow angle, agreeing with every
    // triangle tested.
    let mut rng = Rng(12345);
    let n = 33u32;
    let heights = (0..n * n).map(|_| 0.3 * rng.next()).collect();
    let f = Heightfield::new(HeightSamples { size: n, heights }).unwrap();
    for i in 0..200 {
        let y = rng.next();
        let slope = -0.002 - 0.05 * rng.next();
        let o = Vec3::new(-0.2, y, 0.3 + 0.2 * rng.next());
        let r = Ray::new(o, Vec3::new(1.0, 0.1 * rng.next() - 0.05, slope));
        let hit = f.intersect(&r, f32::INFINITY).map(|h| h.t as f64);
        let reference = brute_force(&f, &r);
        match (hit, reference) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 1e-4, "{i}: {a} vs {b}"),
            (a, b) => assert_eq!(a.is_some(), b.is_some(), "{i}: {a:?} vs {b:?}"),
        }
    }
}

#[test]
fn from_below_the_normal_still_points_up() {
    let f = field(4, |_, _| 0.5);
    let r = Ray::new(Vec3::new(0.3, 0.4, -1.0), Vec3::Z);
    let hit = f.intersect(&r, f32::INFINITY).unwrap();
    assert!((hit.t - 1.5).abs() < 1e-6);
    let s = f.surface(&r, &hit);
    assert_eq!(s.geometric_normal, Vec3::Z);
    assert!(s.geometric_normal.dot(r.dir) > 0.0);
}

#[test]
fn outside_the_square_misses() {
    let f = field(5, |x, y| x * y);
    for (x, y) in [(1.5, 0.5), (-0.01, 0.5), (0.5, 1.001), (0.5, -3.0)] {
        let r = Ray::new(Vec3::new(x, y, 2.0), -Vec3::Z);
        assert!(f.intersect(&r, f32::INFINITY).is_none(), "{x} {y}");
    }
    // Passing beside the square, and away from it.
    let beside = Ray::new(Vec3::new(-1.0, 1.5, 0.5), Vec3::X);
    assert!(f.intersect(&beside, f32::INFINITY).is_none());
    let away = Ray::new(Vec3::new(-1.0, 0.5, 0.5), -Vec3::X);
    assert!(f.intersect(&away, f32::INFINITY).is_none());
    // Non-finite rays and limits: no hit, no panic.
    let bad = Ray {
        origin: Vec3::new(f32::NAN, 0.5, 1.0),
        dir: -Vec3::Z,
    };
    assert!(f.intersect(&bad, f32::INFINITY).is_none());
    let r = Ray::new(Vec3::new(0.5, 0.5, 2.0), -Vec3::Z);
    assert!(f.intersect(&r, f32::NAN).is_none());
    assert!(f.intersect(&r, 0.0).is_none());
}

#[test]
fn a_big_field_is_walked_not_searched() {
    // 1025 × 1025 smooth terrain with a little noise.
    let n = 1025u32;
    let mut rng = Rng(7);
    let s = (n - 1) as f32;
    let heights = (0..n * n)
        .map(|k| {
            let (x, y) = ((k % n) as f32 / s, (k / n) as f32 / s);
            0.5 + 0.2 * (7.0 * x).sin() * (5.0 * y).cos() + 0.001 * rng.next()
        })
        .collect();
    let f = Heightfield::new(HeightSamples { size: n, heights }).unwrap();
    let per_sample = f.heap_bytes() as f64 / (n as f64 * n as f64);
    // The heights alone are 4 bytes a sample; the pyramid adds a little.
    assert!(
        per_sample > 4.0 && per_sample < 4.2,
        "{per_sample} bytes a sample"
    );
    // The height under (x, y), straight from the samples: the check of
    // each hit, O(1) a ray.
    let surface_at = |x: f32, y: f32| -> f64 {
        let (gx, gy) = (x as f64 * 1024.0, y as f64 * 1024.0);
        let (ci, cj) = (
            (gx.floor() as usize).min(1023),
            (gy.floor() as usize).min(1023),
        );
        let (fx, fy) = (gx - ci as f64, gy - cj as f64);
        plane_height(&f.corners(ci, cj), fx + fy > 1.0, fx, fy)
    };
    let mut steep_cells = 0;
    for i in 0..2000 {
        let steep = i % 2 == 0;
        let o = Vec3::new(rng.next(), rng.next(), 1.0 + rng.next());
        let a = rng.next() * std::f32::consts::TAU;
        let slope = if steep {
            -3.0
        } else {
            -0.05 - 0.3 * rng.next()
        };
        let r = Ray::new(o, Vec3::new(a.cos(), a.sin(), slope));
        let (hit, cells) = f.walk(&r, f32::INFINITY);
        // Never more cells than the path crosses (about 2·1024 for the
        // longest), never all of them.
        assert!(cells <= 3 * 1024, "{i}: {cells} cells");
        if steep {
            steep_cells += cells;
        }
        if let Some(hit) = hit {
            let p = r.at(hit.t);
            let z = surface_at(p.x, p.y);
            assert!((p.z as f64 - z).abs() < 1e-4, "{i}: {p:?} vs {z}");
            assert!(f.surface(&r, &hit).geometric_normal.z > 0.0);
        }
        // Steep rays start above every height and come down inside or
        // near the square: they hit unless they leave it first.
        if steep {
            let down = r.at((o.z - 0.29) / -r.dir.z);
            let inside = (0.0..=1.0).contains(&down.x) && (0.0..=1.0).contains(&down.y);
            assert!(!inside || hit.is_some(), "{i}: missed");
        }
    }
    // Between the field's lowest and highest heights a steep ray's path
    // crosses some 190 cells in xy; the walk looks at a few of them near
    // the hit, stepping over whole blocks elsewhere.
    let mean = steep_cells as f64 / 1000.0;
    assert!(mean < 16.0, "{mean} cells a steep ray");
}

#[test]
fn odd_input_never_panics() {
    // Extreme and non-finite heights, holes scattered, rays from
    // anywhere (inside the box too), tiny and huge limits, and hits
    // made up rather than found.
    let mut rng = Rng(99);
    for size in [2u32, 3, 9, 10, 65] {
        let heights = (0..size * size)
            .map(|_| match (rng.next() * 8.0) as u32 {
                0 => -1000.0,
                1 => f32::NAN,
                2 => f32::INFINITY,
                3 => 1e38,
                4 => -1e38,
                _ => rng.next(),
            })
            .collect();
        let Some(f) = Heightfield::new(HeightSamples { size, heights }) else {
            continue;
        };
        let b = f.bounds();
        assert!(b.min.is_finite() && b.max.is_finite());
        for _ in 0..2000 {
            let o = Vec3::new(rng.next(), rng.next(), rng.next()) * 3.0 - 1.0;
            let d = Vec3::new(rng.next(), rng.next(), rng.next()) * 2.0 - 1.0;
            if d.length() < 1e-3 {
                continue;
            }
            let r = Ray::new(o, d);
            for t_max in [f32::INFINITY, 1e-7, 0.5] {
                if let Some(hit) = f.intersect(&r, t_max) {
                    assert!(hit.t > 0.0 && hit.t < t_max);
                    let s = f.surface(&r, &hit);
                    assert!((s.geometric_normal.length() - 1.0).abs() < 1e-5);
                }
            }
        }
        for face in [0, 1, u32::MAX, size * size * 3] {
            let hit = PrimHit {
                t: 1.0,
                u: f32::NAN,
                v: 2.0,
                face,
            };
            let _ = f.surface(&Ray::new(Vec3::ZERO, Vec3::Z), &hit);
        }
    }
    // Random bytes as a file: an error or samples, never a panic.
    for len in [0usize, 3, 4, 8, 19, 20, 21, 40] {
        let bytes: Vec<u8> = (0..len).map(|_| (rng.next() * 256.0) as u8).collect();
        let _ = parse_heightfield(&bytes, "noise.hf");
    }
}

#[test]
fn a_hit_on_a_hole_cell_is_shaded_flat_not_with_a_slope_of_holes() {
    // surface() is only given hits the walk found, never on a hole; if it
    // were (rounding at a hole's edge, a hit from elsewhere), the cell's
    // missing corners must not tilt the normal: flat, facing up.
    // Hole heights that differ, so that a plane through them would slope.
    let f = field(4, |x, y| {
        if x < 0.4 && y < 0.4 {
            -2000.0 - 900.0 * x - 300.0 * y
        } else {
            0.25
        }
    });
    let ray = Ray::new(Vec3::new(0.1, 0.1, 2.0), -Vec3::Z);
    let hit = PrimHit {
        t: 2.0,
        u: 0.3,
        v: 0.3,
        face: 0,
    };
    let s = f.surface(&ray, &hit);
    assert_eq!(s.geometric_normal, Vec3::Z);
    assert!(s.point.is_finite());
    // The walk itself does not stop there.
    assert!(f.intersect(&ray, f32::INFINITY).is_none());
}

#[test]
fn a_flat_field_big_enough_for_blocks_is_met_through_them() {
    // 128 × 128 cells: three levels of blocks above the cells (16², 2²,
    // 1), each block's range one height (lo = hi), which the walk must
    // enter.
    let f = field(129, |_, _| 0.5);
    assert_eq!(f.levels.len(), 3);
    for (origin, dir) in [
        (Vec3::new(0.3, 0.6, 2.0), -Vec3::Z),
        (Vec3::new(0.1, 0.2, 1.5), Vec3::new(0.3, 0.4, -1.0)),
    ] {
        let r = Ray::new(origin, dir);
        let hit = f.intersect(&r, f32::INFINITY);
        let expected = (origin.z - 0.5) / -r.dir.z;
        assert!(
            hit.is_some_and(|h| (h.t - expected).abs() < 1e-6),
            "{origin:?}: {hit:?}"
        );
    }
}

#[test]
fn heap_bytes_counts_the_heights_and_the_blocks() {
    let f = field(129, |x, y| x * y);
    let heights = 129 * 129 * std::mem::size_of::<f32>();
    // Blocks: 16 × 16, 2 × 2 and 1 ranges of two f32 each.
    let blocks = (16 * 16 + 2 * 2 + 1) * 2 * std::mem::size_of::<f32>();
    assert!(f.heap_bytes() >= heights + blocks, "{}", f.heap_bytes());
    assert!(
        f.heap_bytes() < (heights + blocks) * 2,
        "{}",
        f.heap_bytes()
    );
}
