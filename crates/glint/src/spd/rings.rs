//! rings (spd-generators.md §3.4): a pyramid of objects, each six coloured
//! pentagonal rings of cylinders with spheres at the joints, threaded through
//! the 30 edge midpoints of a dodecahedron, in front of a white wall.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::{rotate_x, rotate_z, Emitter, Surface, View, SKY_BLUE};
use super::Census;

/// Radius of every cylinder and sphere.
const RADIUS: f64 = 0.07412;

const WALL: Surface = Surface {
    color: [1.0, 1.0, 1.0],
    kd: 1.0,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 0.0,
};

const RING_COLORS: [[f64; 3]; 6] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
];

fn ring_surface(color: [f64; 3]) -> Surface {
    Surface {
        color,
        kd: 0.5,
        ks: 0.2,
        highlight_deg: 37.0,
        kt: 0.0,
        ior: 0.0,
    }
}

/// The dodecahedron's edge midpoints, scaled so that the tubes fit inside
/// the unit sphere: a pentagon in the XY plane, and five copies of it
/// tilted up by the dihedral angle and turned around Z.
fn ring_points() -> [DVec3; 30] {
    let s = 1.0 / (1.0 + RADIUS);
    let mut p = [DVec3::ZERO; 30];
    for (k, point) in p.iter_mut().take(5).enumerate() {
        let a = 2.0 * PI * k as f64 / 5.0;
        *point = DVec3::new(a.cos(), a.sin(), 0.0) * s;
    }
    let tilt = 2.0 * ((PI / 3.0).cos() / (PI / 5.0).sin()).acos();
    for ring in 1..6 {
        let turn = PI * (2 * (ring - 1) + 1) as f64 / 5.0;
        for k in 0..5 {
            p[5 * ring + k] = rotate_z(rotate_x(p[k], tilt), turn);
        }
    }
    p
}

/// The distance between layers of the pyramid, 1/sin(π/8).
fn spread() -> f64 {
    1.0 / (PI / 8.0).sin()
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    let spread = spread();
    let eye = DVec3::new(-1.0, -spread, 0.5);
    e.background(SKY_BLUE);
    e.view(&View {
        from: eye,
        at: eye + DVec3::Y,
        up: DVec3::Z,
        angle: 45.0,
        hither: 1.0,
        resolution: 512,
    });
    for light in [
        (3.0, -spread, 3.0),
        (-4.0, -spread, 1.0),
        (2.0, -spread, -4.0),
    ] {
        e.light(light.into());
    }

    // The wall behind the last layer just fills the 45° view.
    e.surface(&WALL);
    let wall_y = spread * (size as f64 + 1.0);
    let w = 1.01 * (wall_y - eye.y) * (PI / 8.0).tan();
    e.polygon(&[
        DVec3::new(eye.x + w, wall_y, eye.z + w),
        DVec3::new(eye.x - w, wall_y, eye.z + w),
        DVec3::new(eye.x - w, wall_y, eye.z - w),
        DVec3::new(eye.x + w, wall_y, eye.z - w),
    ]);

    let points = ring_points();
    for layer in 0..size {
        let y = spread * (layer as f64 + 1.0);
        for a in 0..=layer {
            let z = (2 * a) as f64 - layer as f64;
            for b in 0..=layer {
                let x = (2 * b) as f64 - layer as f64;
                ring_object(e, &points, DVec3::new(x, y, z));
            }
        }
    }
}

/// Six rings of five tubes; each tube runs from its point back to the
/// previous point of its ring, closing the ring at its first point.
fn ring_object(e: &mut Emitter, points: &[DVec3; 30], offset: DVec3) {
    for (i, &p) in points.iter().enumerate() {
        let previous = if i % 5 == 0 {
            e.surface(&ring_surface(RING_COLORS[i / 5]));
            points[i + 4]
        } else {
            points[i - 1]
        };
        e.cone(p + offset, RADIUS, previous + offset, RADIUS);
        e.sphere(p + offset, RADIUS);
    }
}

pub(crate) fn census(size: u32) -> Census {
    let n = u64::from(size);
    let objects = n * (n + 1) * (2 * n + 1) / 6;
    Census {
        spheres: 30 * objects,
        cones: 30 * objects,
        polygons: 1,
        ..Census::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_points_match_the_check_values() {
        let p = ring_points();
        let expect = [
            (0, (0.930995, 0.0, 0.0)),
            (1, (0.287693, 0.885429, 0.0)),
            (5, (0.753191, 0.547225, 0.0)),
            (6, (0.0, 0.489453, 0.791951)),
            (7, (-0.753191, -0.244726, 0.489453)),
            (29, (0.0, -0.489453, -0.791951)),
        ];
        for (i, want) in expect {
            assert!(
                (p[i] - DVec3::from(want)).length() < 1e-6,
                "{i}: {:?}",
                p[i]
            );
        }
        assert!((spread() - 2.6131259298).abs() < 1e-9);
    }
}
