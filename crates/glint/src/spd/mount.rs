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
    let dimension = 2.2;
    let ratio = 2.0 / (2f64.ln() / (dimension - 1.0)).exp();
    let mountain = Mountain {
        size,
        cells: 1 << size,
        roughness: (ratio * ratio - 1.0).sqrt(),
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
    fn roughness_matches_the_fractal_dimension() {
        let ratio = 2.0 / (2f64.ln() / 1.2).exp();
        assert!(((ratio * ratio - 1.0f64).sqrt() - 0.509824528534).abs() < 1e-12);
    }

    #[test]
    fn hash_keeps_sixteen_bits() {
        assert_eq!(hash(1, 0, 1), ((1 << 22) + (1 << 6)) & 0xFFFF);
        assert!(hash(65535, 65535, 1) <= 0xFFFF);
        assert_eq!(hash(3, 5, 9), ((3 << 14) + (5 << 6)) & 0xFFFF);
    }
}
