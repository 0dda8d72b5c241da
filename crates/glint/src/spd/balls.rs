//! balls, the sphereflake (spd-generators.md §3.1): a sphere with nine
//! spheres of a third of its radius around it, each with nine of its own, to
//! the depth given by the size, above a floor.
//!
//! The directions are carried through 4 × 4 matrices acting on row vectors,
//! in the original's evaluation order (§2.11), so that even the values that
//! are mathematically zero (printed as ~10⁻¹⁶) come out as the reference
//! files have them.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::{normalize, Emitter, Surface, View, SKY_BLUE};
use super::Census;

const FLOOR: Surface = Surface {
    color: [1.0, 0.75, 0.33],
    kd: 0.8,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 1.0,
};

const SPHERES: Surface = Surface {
    color: [1.0, 0.9, 0.7],
    kd: 0.5,
    ks: 0.5,
    highlight_deg: 37.0,
    kt: 0.0,
    ior: 1.0,
};

/// A transformation matrix applied to row vectors: row k is the image of
/// the k-th unit vector.
type RowMatrix = [[f64; 4]; 4];

const IDENTITY: RowMatrix = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// A direction (fourth component 0) times `m`, summed left to right; the
/// `0·m[3][j]` term is kept because it turns a −0 into +0 as in the original.
fn apply(v: DVec3, m: &RowMatrix) -> DVec3 {
    let p = [v.x, v.y, v.z, 0.0];
    let column = |j: usize| p[0] * m[0][j] + p[1] * m[1][j] + p[2] * m[2][j] + p[3] * m[3][j];
    DVec3::new(column(0), column(1), column(2))
}

fn rotation_y(angle: f64) -> RowMatrix {
    let (s, c) = angle.sin_cos();
    [
        [c, 0.0, -s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn rotation_z(angle: f64) -> RowMatrix {
    let (s, c) = angle.sin_cos();
    [
        [c, s, 0.0, 0.0],
        [-s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// Rotation by `angle` about the unit axis `u`.
fn rotation_about(u: DVec3, angle: f64) -> RowMatrix {
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    let (x, y, z) = (u.x, u.y, u.z);
    [
        [
            x * x + (1.0 - x * x) * c,
            (x * y) * t + z * s,
            (x * z) * t - y * s,
            0.0,
        ],
        [
            (x * y) * t - z * s,
            y * y + (1.0 - y * y) * c,
            (y * z) * t + x * s,
            0.0,
        ],
        [
            (x * z) * t + y * s,
            (y * z) * t - x * s,
            z * z + (1.0 - z * z) * c,
            0.0,
        ],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// The nine child directions around +Z: three in an upper ring, six around
/// the equator, turned so that the children of neighbouring spheres
/// interleave.
fn child_directions() -> [DVec3; 9] {
    let d = 1.0 / 2f64.sqrt();
    let base = [
        DVec3::new(d, d, 0.0),
        DVec3::new(d, 0.0, -d),
        DVec3::new(0.0, d, -d),
    ];
    let tilt = rotation_about(
        normalize(DVec3::new(1.0, -1.0, 0.0)),
        (2.0 / 6f64.sqrt()).asin(),
    );
    let tilted = base.map(|a| apply(a, &tilt));
    let mut out = [DVec3::ZERO; 9];
    for s in 0..3 {
        let turn = rotation_z(2.0 * PI * s as f64 / 3.0);
        for (v, a) in tilted.iter().enumerate() {
            out[3 * s + v] = apply(*a, &turn);
        }
    }
    out
}

/// The rotation that carries +Z to `dir`.
fn rotation_to(dir: DVec3) -> RowMatrix {
    if dir.z >= 0.9999 {
        IDENTITY
    } else if dir.z <= -0.9999 {
        rotation_y(PI)
    } else {
        let axis = normalize(DVec3::Z.cross(dir));
        rotation_about(axis, dir.z.acos())
    }
}

fn flake(
    e: &mut Emitter,
    children: &[DVec3; 9],
    center: DVec3,
    radius: f64,
    dir: DVec3,
    depth: u32,
) {
    e.sphere(center, radius);
    if depth == 0 {
        return;
    }
    let m = rotation_to(dir);
    let spacing = radius * (1.0 + 1.0 / 3.0);
    let child_radius = radius * (1.0 / 3.0);
    for o in children {
        let w = apply(*o, &m);
        let child = w * spacing + center;
        // The child's direction is recovered from its centre, as the
        // original does; it differs from `w` in the last bits.
        let child_dir = (child - center) / spacing;
        flake(e, children, child, child_radius, child_dir, depth - 1);
    }
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(2.1, 1.3, 1.7),
        at: DVec3::ZERO,
        up: DVec3::Z,
        angle: 45.0,
        hither: 0.01,
        resolution: 512,
    });
    for light in [(4.0, 3.0, 2.0), (1.0, -4.0, 4.0), (-3.0, 1.0, 5.0)] {
        e.light(light.into());
    }
    e.surface(&FLOOR);
    e.polygon(&[
        DVec3::new(12.0, 12.0, -0.5),
        DVec3::new(-12.0, 12.0, -0.5),
        DVec3::new(-12.0, -12.0, -0.5),
        DVec3::new(12.0, -12.0, -0.5),
    ]);
    e.surface(&SPHERES);
    flake(e, &child_directions(), DVec3::ZERO, 0.5, DVec3::Z, size);
}

pub(crate) fn census(size: u32) -> Census {
    Census {
        spheres: (9u64.pow(size + 1) - 1) / 8,
        polygons: 1,
        ..Census::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::approx_constant)] // printed check values
    fn child_directions_match_the_check_values() {
        let o = child_directions();
        let expect = [
            (0.408248, 0.408248, 0.816497),
            (0.965926, 0.258819, 0.0),
            (0.258819, 0.965926, 0.0),
            (-0.557678, 0.149429, 0.816497),
            (-0.707107, 0.707107, 0.0),
            (-0.965926, -0.258819, 0.0),
            (0.149429, -0.557678, 0.816497),
            (-0.258819, -0.965926, 0.0),
            (0.707107, -0.707107, 0.0),
        ];
        for (got, want) in o.iter().zip(expect) {
            assert!((*got - DVec3::from(want)).length() < 1e-6, "{got:?}");
        }
    }
}
