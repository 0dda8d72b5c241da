//! jitter: the test scene of Pearce's voxel shadow-cache experiment (the
//! source text, "More results from the voxel/shadow optimization"). Not
//! one of the SPD databases: the article describes it in words only, so
//! this is glint's reading of that description, not a reproduction of a
//! program's output.
//!
//! What the article says, and how it is read here:
//! - "40x40x40 arrays of polygons (each polygon is broken down into 8
//!   triangles)": N × N × N polygons (N is the size, default 40), each a
//!   unit square cut into 8 triangles around its centre (corners and edge
//!   midpoints), written as `p 3`: 8·N³ triangles.
//! - "distributed at unit distances from each other, and then their
//!   orientations are jittered (rotations) and their positions are jittered
//!   (translate of -1. to +1.)": polygon (i, j, k) sits at the lattice point
//!   `(i, j, k) − (N − 1)/2`, turned by a uniformly random rotation (a
//!   random unit quaternion, Shoemake's method) and moved by a uniform
//!   random offset in [−1, 1] on each axis.
//! - "The sparse scene had every polygon scaled by 0.2": the square's side
//!   is the scale F (`GenOptions::scale`; 0.2 sparse, 1 dense); positions
//!   are not scaled.
//! - "inside of a larger box (the room)": six inward-facing squares, the
//!   cube of half-side `R = (N − 1)/2 + 2 + F`, which keeps at least one unit
//!   between any polygon and any wall (the walls overlap a little at the
//!   edges, so that no ray slips between two of them).
//! - "15 shadow casting lights in a 5x3 array just below the ceiling": at
//!   the centres of a 5 × 3 division of the ceiling, half a unit below it.
//! - "645x486 pixels", "145 degree field of view": the view, from half a
//!   unit inside the wall at −y toward the centre, z up (the angle is the
//!   vertical one, as NFF defines it).
//! - "4 supersamples per pixel", "no reflection or refraction rays": render
//!   settings (`glint render --samples 4`); every surface has Ks = 0 and
//!   T = 0, so no reflection or refraction ray is spawned.
//!
//! The randomness is seeded (`GenOptions::seed`): each polygon's rotation
//! and offset come from a hash of the seed and the polygon's index, so the
//! same N, F and seed give the same scene, bit for bit.

use glam::{DQuat, DVec3};

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::{Census, GenOptions};

/// The seed used when none is given.
pub const DEFAULT_SEED: u64 = 1990;

/// The room: a matte light grey.
const ROOM: Surface = Surface {
    color: [0.8, 0.8, 0.8],
    kd: 1.0,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 1.0,
};

/// The polygons: matte, the SPD's tetra red.
const POLYGON: Surface = Surface {
    color: [1.0, 0.2, 0.2],
    kd: 1.0,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 1.0,
};

/// Triangles per polygon, and polygons of the room.
const TRIANGLES: u64 = 8;
const WALLS: u64 = 6;

/// SplitMix64 (Steele, Lea and Flood 2014): a small, well-mixed stream of
/// 64-bit numbers, here one stream per polygon.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), with 53 random bits.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [−1, 1).
    fn signed(&mut self) -> f64 {
        2.0 * self.unit() - 1.0
    }
}

/// The random stream of polygon `index`: the seed and index mixed, so that
/// neighbouring polygons and seeds start far apart.
fn polygon_stream(seed: u64, index: u64) -> SplitMix64 {
    let mut mixer = SplitMix64(seed ^ index.wrapping_mul(0xd1b5_4a32_d192_ed03));
    SplitMix64(mixer.next())
}

/// A uniformly distributed rotation (Shoemake, "Uniform Random
/// Rotations", Graphics Gems III).
fn random_rotation(r: &mut SplitMix64) -> DQuat {
    let (u1, u2, u3) = (r.unit(), r.unit(), r.unit());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    DQuat::from_xyzw(
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
        b * (tau * u3).cos(),
    )
    .normalize()
}

/// The outline of the unit square in its own z = 0 plane, counter-clockwise
/// from a corner: corners and edge midpoints, 8 points.
const OUTLINE: [[f64; 2]; 8] = [
    [-0.5, -0.5],
    [0.0, -0.5],
    [0.5, -0.5],
    [0.5, 0.0],
    [0.5, 0.5],
    [0.0, 0.5],
    [-0.5, 0.5],
    [-0.5, 0.0],
];

/// The half-side of the room.
pub(crate) fn room_half_side(n: u32, scale: f64) -> f64 {
    (n as f64 - 1.0) / 2.0 + 2.0 + scale
}

/// How far each wall reaches past the room's edges, relative to its size.
/// Walls that met exactly would leave a crack along each edge, where a ray
/// can pass between two walls when rounding puts its hit just outside
/// both (the view is symmetric, so rays exactly at 45° to an edge occur).
const WALL_OVERLAP: f64 = 1e-3;

/// The six walls of the room of half-side `half`, each a square
/// counter-clockwise seen from inside so that its front faces the room:
/// floor, ceiling, then −y, +y, −x, +x.
pub(crate) fn room_walls(half: f64) -> [[DVec3; 4]; 6] {
    let (h, r) = (half, half * (1.0 + WALL_OVERLAP));
    [
        [[-r, -r, -h], [r, -r, -h], [r, r, -h], [-r, r, -h]],
        [[-r, -r, h], [-r, r, h], [r, r, h], [r, -r, h]],
        [[-r, -h, -r], [-r, -h, r], [r, -h, r], [r, -h, -r]],
        [[-r, h, -r], [r, h, -r], [r, h, r], [-r, h, r]],
        [[-h, -r, -r], [-h, r, -r], [-h, r, r], [-h, -r, r]],
        [[h, -r, -r], [h, -r, r], [h, r, r], [h, r, -r]],
    ]
    .map(|wall| wall.map(DVec3::from_array))
}

/// The 15 light positions: centres of a 5 × 3 division of the ceiling,
/// half a unit below it.
pub(crate) fn light_positions(half: f64) -> Vec<DVec3> {
    let mut lights = Vec::with_capacity(15);
    for j in 0..3 {
        for i in 0..5 {
            lights.push(DVec3::new(
                -half + (i as f64 + 0.5) * 2.0 * half / 5.0,
                -half + (j as f64 + 0.5) * 2.0 * half / 3.0,
                half - 0.5,
            ));
        }
    }
    lights
}

pub(crate) fn emit(e: &mut Emitter, options: &GenOptions) {
    let n = options.size;
    let scale = options.scale;
    let half = room_half_side(n, scale);
    e.background(SKY_BLUE);
    e.view_sized(
        &View {
            from: DVec3::new(0.0, -(half - 0.5), 0.0),
            at: DVec3::ZERO,
            up: DVec3::Z,
            angle: 145.0,
            hither: 0.1,
            resolution: 645,
        },
        645,
        486,
    );
    for light in light_positions(half) {
        e.light(light);
    }

    e.surface(&ROOM);
    for wall in room_walls(half) {
        e.polygon(&wall);
    }

    e.surface(&POLYGON);
    let offset = (n as f64 - 1.0) / 2.0;
    let mut index = 0u64;
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let mut r = polygon_stream(options.seed, index);
                index += 1;
                let rotation = random_rotation(&mut r);
                let jitter = DVec3::new(r.signed(), r.signed(), r.signed());
                let center = DVec3::new(i as f64, j as f64, k as f64) - offset + jitter;
                let place = |[x, y]: [f64; 2]| center + rotation * DVec3::new(x, y, 0.0) * scale;
                let rim = OUTLINE.map(place);
                for t in 0..OUTLINE.len() {
                    e.polygon(&[center, rim[t], rim[(t + 1) % OUTLINE.len()]]);
                }
            }
        }
    }
}

pub(crate) fn census(size: u32) -> Census {
    Census {
        polygons: TRIANGLES * (size as u64).pow(3) + WALLS,
        ..Census::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_are_proper_and_streams_differ() {
        let mut a = polygon_stream(DEFAULT_SEED, 0);
        let mut b = polygon_stream(DEFAULT_SEED, 1);
        let mut c = polygon_stream(DEFAULT_SEED + 1, 0);
        let (x, y, z) = (a.next(), b.next(), c.next());
        assert!(x != y && y != z && x != z);
        let mut r = polygon_stream(7, 3);
        for _ in 0..100 {
            let q = random_rotation(&mut r);
            assert!((q.length() - 1.0).abs() < 1e-12);
            let m = glam::DMat3::from_quat(q);
            assert!((m.determinant() - 1.0).abs() < 1e-12);
        }
        for _ in 0..1000 {
            let u = r.unit();
            assert!((0.0..1.0).contains(&u));
        }
    }

    #[test]
    fn lights_form_a_five_by_three_array_under_the_ceiling() {
        let half = room_half_side(40, 1.0);
        let lights = light_positions(half);
        assert_eq!(lights.len(), 15);
        let mut xs: Vec<f64> = lights.iter().map(|l| l.x).collect();
        let mut ys: Vec<f64> = lights.iter().map(|l| l.y).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        ys.sort_by(f64::total_cmp);
        ys.dedup();
        assert_eq!((xs.len(), ys.len()), (5, 3));
        assert!(lights.iter().all(|l| l.z == half - 0.5));
    }

    use crate::math::Vec3;
    use crate::scene::Scene;
    use crate::shapes::Shape;
    use crate::spd::find;

    fn jitter(size: u32, scale: f64, seed: u64) -> Scene {
        let g = find("jitter").unwrap();
        g.generate(&GenOptions {
            size,
            scale,
            seed,
            ..g.default_options()
        })
        .unwrap()
    }

    /// The triangles of the polygon field (after the six walls).
    fn triangles(s: &Scene) -> Vec<[Vec3; 3]> {
        s.flat_primitives()[WALLS as usize..]
            .iter()
            .map(|o| match &o.shape {
                Shape::Polygon(p) => [p.vertices[0], p.vertices[1], p.vertices[2]],
                other => panic!("not a triangle: {other:?}"),
            })
            .collect()
    }

    #[test]
    fn counts_view_lights_and_materials() {
        let g = find("jitter").unwrap();
        let d = g.default_options();
        assert_eq!((d.size, d.scale, d.seed), (40, 1.0, DEFAULT_SEED));
        assert_eq!(g.primitive_count(40), 8 * 64_000 + 6);
        let s = jitter(3, 1.0, DEFAULT_SEED);
        let c = s.primitive_counts();
        assert_eq!((c.polygon, c.total), (8 * 27 + 6, 8 * 27 + 6));
        assert_eq!(g.primitive_count(3), c.total);
        assert!(s.flat_primitives()[WALLS as usize..]
            .iter()
            .all(|o| matches!(&o.shape, Shape::Polygon(p) if p.vertices.len() == 3)));
        assert_eq!(s.lights.len(), 15);
        let cam = s.camera;
        assert_eq!((cam.width, cam.height, cam.angle), (645, 486, 145.0));
        // No reflection, no refraction: Ks = 0 and T = 0 everywhere.
        assert_eq!(s.materials.len(), 2);
        assert!(s
            .materials
            .iter()
            .all(|m| m.ks == 0.0 && m.transmittance == 0.0));
        assert_eq!(s.name, "spd:jitter:3");
        assert_eq!(jitter(3, 0.2, DEFAULT_SEED).name, "spd:jitter:3:0.2");
        assert_eq!(jitter(3, 1.0, 7).name, "spd:jitter:3:1:7");
    }

    #[test]
    fn same_size_scale_and_seed_give_the_same_scene() {
        assert_eq!(jitter(4, 0.2, 11), jitter(4, 0.2, 11));
        assert_ne!(
            triangles(&jitter(4, 0.2, 11)),
            triangles(&jitter(4, 0.2, 12))
        );
    }

    #[test]
    fn scale_sets_the_polygon_size_and_not_the_positions() {
        let dense = triangles(&jitter(3, 1.0, DEFAULT_SEED));
        for scale in [0.2, 1.0, 2.5] {
            let tris = triangles(&jitter(3, scale, DEFAULT_SEED));
            for (p, polygon) in tris.chunks(8).enumerate() {
                // Each polygon: eight triangles around a shared centre,
                // from the centre to corners (√2/2 away) and edge midpoints
                // (1/2 away), times the scale.
                let center = polygon[0][0];
                for (t, [c, a, b]) in polygon.iter().enumerate() {
                    assert_eq!(*c, center);
                    let (near, far) = if t % 2 == 0 { (b, a) } else { (a, b) };
                    let r = |v: &Vec3| (*v - center).length() as f64;
                    assert!((r(far) - scale * 0.5f64.sqrt()).abs() < 1e-5 * (1.0 + scale));
                    assert!((r(near) - scale * 0.5).abs() < 1e-5 * (1.0 + scale));
                }
                // The centre is the lattice point moved by at most 1 per axis.
                let (i, j, k) = (p / 9, (p / 3) % 3, p % 3);
                let lattice = Vec3::new(i as f32, j as f32, k as f32) - 1.0;
                assert!((center - lattice).abs().max_element() <= 1.0);
                assert_eq!(dense[p * 8][0], center);
            }
        }
    }

    #[test]
    fn everything_is_inside_the_room_and_the_lights_under_its_ceiling() {
        for (size, scale) in [(2, 0.2), (5, 1.0), (3, 3.0)] {
            let s = jitter(size, scale, 99);
            let half = room_half_side(size, scale) as f32;
            let walls = &s.flat_primitives()[..WALLS as usize];
            let center = Vec3::ZERO;
            for w in walls {
                let Shape::Polygon(p) = &w.shape else {
                    panic!("a wall is not a polygon")
                };
                // In a plane of the cube, reaching a little past its edges.
                let on_plane = |v: &Vec3| v.abs().cmpeq(Vec3::splat(half)).any();
                assert!(p.vertices.iter().all(on_plane));
                let reach = p.vertices.iter().map(|v| v.abs().max_element());
                assert!(reach.fold(0.0, f32::max) < half * 1.01);
                // Facing the inside of the room.
                assert!(p.normal().dot(center - p.vertices[0]) > 0.0);
            }
            let top = triangles(&s)
                .iter()
                .flatten()
                .map(|v| {
                    assert!(v.abs().max_element() < half - 0.5, "{v} outside");
                    v.z
                })
                .fold(f32::NEG_INFINITY, f32::max);
            for l in &s.lights {
                assert!(
                    l.position().unwrap().x.abs() < half && l.position().unwrap().y.abs() < half
                );
                assert!(
                    l.position().unwrap().z < half && l.position().unwrap().z > top,
                    "{l:?}"
                );
            }
            let eye = s.camera.from;
            assert!(eye.abs().max_element() < half);
        }
    }

    #[test]
    fn bad_scales_and_sizes_are_refused() {
        let g = find("jitter").unwrap();
        for scale in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-4, 1e4] {
            let o = GenOptions {
                scale,
                ..g.default_options()
            };
            assert!(g.generate(&o).is_err(), "{scale}");
        }
        for size in [0, g.max_size + 1] {
            let o = GenOptions {
                size,
                ..g.default_options()
            };
            assert!(g.generate(&o).is_err(), "{size}");
        }
        let at_max = census(g.max_size);
        assert!(at_max.polygons <= 1 << 40 && census(g.max_size + 1).polygons > 1 << 40);
    }

    #[test]
    fn renders_without_reflection_or_refraction_rays() {
        use crate::accel::AccelKind;
        use crate::render::{NoProgress, RenderSettings};
        let s = jitter(2, 1.0, DEFAULT_SEED);
        let settings = RenderSettings {
            width: 32,
            height: 24,
            ..RenderSettings::for_scene(&s)
        };
        let p = crate::PreparedScene::new(
            s,
            AccelKind::Bvh,
            crate::PolygonMode::Triangulate,
            &Default::default(),
        )
        .unwrap();
        let c = p.render(&settings, None, &NoProgress).unwrap().counters;
        // Inside a closed room every eye ray hits something.
        assert_eq!((c.eye, c.eye_hit), (32 * 24, 32 * 24));
        assert_eq!((c.reflect, c.refract), (0, 0));
        assert!(c.shadow > 0 && c.shadow_blocked > 0);
    }
}
