//! sombrero (spd-generators.md §3.11): a height field of a damped cosine
//! ripple, cos(2πρ)·e^(−ρ), written as triangles.
//!
//! The quirks of the original are reproduced because the numbers depend on
//! them: π is the truncated 3.14159265358, heights are stored in single
//! precision, the samples are spaced 8/w apart while the mesh spreads them
//! 8/(w − 1) apart, and the surface varies along Y although `up` is +Z.

use glam::DVec3;

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::Census;

const SURFACE: Surface = Surface {
    color: [1.0, 0.1, 0.1],
    kd: 0.8,
    ks: 0.0,
    highlight_deg: 40.0,
    kt: 0.0,
    ior: 1.0,
};

/// The original's value of π.
#[allow(clippy::approx_constant)]
const PI_TRUNCATED: f64 = 3.14159265358;

fn samples(size: u32) -> usize {
    32 << (size - 1)
}

/// Row `i` of the height field, `w` samples.
fn heights(i: usize, w: usize, row: &mut Vec<f32>) {
    let spacing = 8.0 / w as f64;
    let y = -4.0 + i as f64 * spacing;
    row.clear();
    row.extend((0..w).map(|j| {
        let x = -4.0 + j as f64 * spacing;
        let rho = (x * x + y * y).sqrt();
        (((3.0 * ((2.0 * PI_TRUNCATED) * rho).cos()) * (-rho).exp()) / 3.0) as f32
    }));
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(0.0, 5.0, -8.0),
        at: DVec3::ZERO,
        up: DVec3::Z,
        angle: 40.0,
        hither: 0.01,
        resolution: 512,
    });
    e.light(DVec3::new(10.0, 10.0, -10.0));
    e.surface(&SURFACE);

    let w = samples(size);
    let delta = 8.0 / (w - 1) as f64;
    let vertex = |i: usize, j: usize, h: f32| {
        DVec3::new(
            -4.0 + j as f64 * delta,
            -3.0 + f64::from(h),
            -4.0 + i as f64 * delta,
        )
    };
    // Two rows at a time, so that large sizes need little memory.
    let (mut this_row, mut next_row) = (Vec::with_capacity(w), Vec::with_capacity(w));
    heights(0, w, &mut this_row);
    for i in 0..w - 1 {
        heights(i + 1, w, &mut next_row);
        for j in 0..w - 1 {
            let v00 = vertex(i, j, this_row[j]);
            let v01 = vertex(i, j + 1, this_row[j + 1]);
            let v10 = vertex(i + 1, j, next_row[j]);
            let v11 = vertex(i + 1, j + 1, next_row[j + 1]);
            e.polygon(&[v00, v11, v01]);
            e.polygon(&[v00, v10, v11]);
        }
        std::mem::swap(&mut this_row, &mut next_row);
    }
}

pub(crate) fn census(size: u32) -> Census {
    let cells = samples(size) as u64 - 1;
    Census {
        polygons: 2 * cells * cells,
        ..Census::default()
    }
}
