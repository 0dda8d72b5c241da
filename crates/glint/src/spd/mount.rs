//! mount, the fractal mountain (spd-generators.md §3.3): a square subdivided
//! by midpoint displacement (Fournier, Fussell and Carpenter, "Computer
//! Rendering of Stochastic Models", CACM 1982), with a pyramid of four glass
//! spheres floating above it.
//!
//! Every displacement comes from a Gaussian deviate seeded by a hash of the
//! grid position, so that shared edge midpoints get the same height from both
//! neighbouring squares and the mountain is the same on every machine. The
//! hash is the original's default one, repetitions and all: the benchmark
//! depends on it.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::{normalize, rotate_about, rotate_z, Emitter, Surface, View, SKY_BLUE};
use super::Census;

const CRYSTAL: Surface = Surface {
    color: [1.0, 1.0, 1.0],
    kd: 0.1,
    ks: 0.1,
    highlight_deg: 6.7,
    kt: 0.9,
    ior: 1.5,
};

const MOUNTAIN: Surface = Surface {
    color: [0.5, 0.45, 0.35],
    kd: 1.0,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 0.0,
};

/// The original's position hash. For sizes above 7 its third shift count
/// is negative; the reference x86-64 build then gets nothing from that term
/// in the 16 bits kept, so it is left out there.
fn hash(a: u64, b: u64, size: u32) -> u64 {
    let mut h = (a << (23 - size)).wrapping_add(b << (15 - size));
    if size <= 7 {
        h = h.wrapping_add(a << (7 - size));
    }
    h & 0xFFFF
}

/// A standard normal deviate by the polar method, from a small linear
/// congruential generator seeded with `seed` (the original's constants).
fn gaussian(seed: i64) -> f64 {
    const M: i64 = 134456;
    const A: i64 = 8121;
    const C: i64 = 28411;
    let mut x2 = seed;
    loop {
        let x1 = (C + A * x2) % M;
        x2 = (C + A * x1) % M;
        let v1 = 2.0 * x1 as f64 / M as f64 - 1.0;
        let v2 = 2.0 * x2 as f64 / M as f64 - 1.0;
        let rho = v1 * v1 + v2 * v2;
        if rho < 1.0 {
            return v1 * (-2.0 * rho.ln() / rho).sqrt();
        }
    }
}

/// The original's √2 for the centre displacement, to 8 digits.
#[allow(clippy::approx_constant)]
const CENTRE_FACTOR: f64 = 1.4142136;

/// The mountain's fractal dimension (spd-generators.md §3.3).
const FRACTAL_DIMENSION: f64 = 2.2;

/// Displacement per unit of square width for a surface of fractal
/// `dimension`: ratio = 2 / exp(ln 2 / (D − 1)), roughness = √(ratio² − 1).
fn roughness(dimension: f64) -> f64 {
    let ratio = 2.0 / (2f64.ln() / (dimension - 1.0)).exp();
    (ratio * ratio - 1.0).sqrt()
}

struct Mountain {
    size: u32,
    /// Cells per side, 2^size.
    cells: u64,
    /// Displacement per unit of square width, from the fractal dimension.
    roughness: f64,
}

/// The heights at a square's corners: lower left, lower right, upper
/// right, upper left.
type Corners = [f64; 4];

impl Mountain {
    fn coordinate(&self, i: u64) -> f64 {
        -1.0 + i as f64 * 2.0 / self.cells as f64
    }

    fn deviate(&self, a: u64, b: u64) -> f64 {
        gaussian(21 + hash(a, b, self.size) as i64)
    }

    fn square(&self, e: &mut Emitter, i0: u64, j0: u64, width: u64, z: Corners) {
        if width == 1 {
            let (x0, x1) = (self.coordinate(i0), self.coordinate(i0 + 1));
            let (y0, y1) = (self.coordinate(j0), self.coordinate(j0 + 1));
            let ll = DVec3::new(x0, y0, z[0]);
            let lr = DVec3::new(x1, y0, z[1]);
            let ur = DVec3::new(x1, y1, z[2]);
            let ul = DVec3::new(x0, y1, z[3]);
            e.polygon(&[ll, lr, ur]);
            e.polygon(&[ur, ul, ll]);
            return;
        }
        let h = width / 2;
        let s = h as f64 * 2.0 / self.cells as f64;
        let scale = s * self.roughness;
        let [ll, lr, ur, ul] = z;
        let lower = (ll + lr) / 2.0 + scale * self.deviate(i0 + h, j0);
        let right = (lr + ur) / 2.0 + scale * self.deviate(i0 + width, j0 + h);
        let upper = (ur + ul) / 2.0 + scale * self.deviate(i0 + h, j0 + width);
        let left = (ul + ll) / 2.0 + scale * self.deviate(i0, j0 + h);
        // The centre is displaced by (almost) √2 more: it lies √2 further
        // from its neighbours than the edge midpoints do.
        let middle =
            (ll + lr + ur + ul) / 4.0 + CENTRE_FACTOR * scale * self.deviate(i0 + h, j0 + h);
        self.square(e, i0, j0, h, [ll, lower, middle, left]);
        self.square(e, i0 + h, j0, h, [lower, lr, right, middle]);
        self.square(e, i0 + h, j0 + h, h, [middle, right, ur, upper]);
        self.square(e, i0, j0 + h, h, [left, middle, upper, ul]);
    }
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(-1.6, 1.6, 1.7),
        at: DVec3::ZERO,
        up: DVec3::Z,
        angle: 45.0,
        hither: 0.01,
        resolution: 512,
    });
    e.light(DVec3::new(-100.0, -100.0, 100.0));

    // Four touching spheres stacked as a tetrahedron: one on top, three
    // below it at the tetrahedral angle.
    e.surface(&CRYSTAL);
    let center = DVec3::new(-0.8, 0.8, 1.0);
    let radius = 0.17;
    let top = DVec3::new(0.0, 0.0, radius * 1.5f64.sqrt());
    e.sphere(center + top, radius);
    let below = rotate_about(
        top,
        normalize(DVec3::new(1.0, 1.0, 0.0)),
        (-1.0f64 / 3.0).acos(),
    );
    for k in 0..3 {
        e.sphere(center + rotate_z(below, 2.0 * PI * k as f64 / 3.0), radius);
    }

    e.surface(&MOUNTAIN);
    let mountain = Mountain {
        size,
        cells: 1 << size,
        roughness: roughness(FRACTAL_DIMENSION),
    };
    mountain.square(e, 0, 0, mountain.cells, [0.0; 4]);
}

pub(crate) fn census(size: u32) -> Census {
    Census {
        spheres: 4,
        polygons: 2 * 4u64.pow(size),
        ..Census::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roughness_is_the_one_of_spd_generators_for_the_mountains_dimension() {
        // spd-generators.md §3.3 gives roughness ≈ 0.509824528534 for D = 2.2.
        assert!((roughness(FRACTAL_DIMENSION) - 0.509824528534).abs() < 1e-12);
    }

    #[test]
    fn the_first_subdivision_displaces_the_centre_by_the_roughness() {
        // Size 1: one square of width 2 split once, h = 1, s = 1·2/2 = 1,
        // e = roughness. The corners are at height 0, so the centre (shared
        // by all four triangles' corners at (0, 0)) is at
        // 1.4142136 (CENTRE_FACTOR) · roughness · g(1, 1), an edge midpoint at
        // roughness · g(its cell), with g the seeded Gaussian.
        let options = crate::spd::GenOptions {
            size: 1,
            ..Default::default()
        };
        let scene = crate::spd::find("mount")
            .unwrap()
            .generate(&options)
            .unwrap();
        let text = crate::formats::nff_write::to_string(&scene);
        let centre = CENTRE_FACTOR * 0.509824528534 * gaussian(21 + hash(1, 1, 1) as i64);
        let lower = 0.509824528534 * gaussian(21 + hash(1, 0, 1) as i64);
        let heights_at = |x: f64, y: f64| -> Vec<f64> {
            text.lines()
                .filter_map(|l| {
                    // A vertex line is three numbers and nothing else.
                    let v: Vec<f64> = l
                        .split_whitespace()
                        .map(|w| w.parse().ok())
                        .collect::<Option<_>>()?;
                    (v.len() == 3 && (v[0] - x).abs() < 1e-9 && (v[1] - y).abs() < 1e-9)
                        .then(|| v[2])
                })
                .collect()
        };
        let at_centre = heights_at(0.0, 0.0);
        assert!(!at_centre.is_empty(), "{text}");
        assert!(
            at_centre.iter().all(|z| (z - centre).abs() < 1e-5),
            "{at_centre:?} vs {centre}"
        );
        let at_lower = heights_at(0.0, -1.0);
        assert!(!at_lower.is_empty(), "{text}");
        assert!(
            at_lower.iter().all(|z| (z - lower).abs() < 1e-5),
            "{at_lower:?} vs {lower}"
        );
    }

    #[test]
    fn hash_keeps_sixteen_bits() {
        assert_eq!(hash(1, 0, 1), ((1 << 22) + (1 << 6)) & 0xFFFF);
        assert!(hash(65535, 65535, 1) <= 0xFFFF);
        assert_eq!(hash(3, 5, 9), ((3 << 14) + (5 << 6)) & 0xFFFF);
    }
}
