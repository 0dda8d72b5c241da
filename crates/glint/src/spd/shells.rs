//! shells (spd-generators.md §3.8): a seashell, a logarithmic spiral of
//! spheres growing along it, after Pickover's seashell formula (IEEE CG&A,
//! November 1989) as Thierry Leconte's NFF generator implemented it (Ray
//! Tracing News 3(4), October 1990); the size sets the number of steps.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::Census;

const SHELL: Surface = Surface {
    color: [1.0, 0.8, 0.4],
    kd: 0.8,
    ks: 0.2,
    highlight_deg: 10.0,
    kt: 0.0,
    ior: 1.0,
};

/// The original's defaults for its `-g`, `-a`, `-b` and `-e` options, and
/// its fixed scale k.
const GAMMA: f64 = 1.0;
const ALPHA: f64 = 0.0;
const BETA: f64 = -2.0;
const EXPONENT: f64 = 0.15;
const K: f64 = 1.0;

fn steps(size: u32) -> i64 {
    (180.0 * 2f64.powi(size as i32)) as i64
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(-6.0, -60.0, 35.0),
        at: DVec3::new(0.0, 8.0, -15.0),
        up: DVec3::Z,
        angle: 45.0,
        hither: 0.5,
        resolution: 512,
    });
    e.light(DVec3::new(-100.0, -100.0, 100.0));
    e.surface(&SHELL);
    let n = steps(size);
    // Nine turns, two thirds of them inside the starting point.
    for i in (-2 * n / 3)..=(n / 3) {
        let theta = 18.0 * PI * i as f64 / n as f64;
        let r = K * (EXPONENT * theta).exp();
        let z = if ALPHA > 0.0 { ALPHA * theta } else { BETA * r };
        e.sphere(DVec3::new(r * theta.sin(), r * theta.cos(), z), r / GAMMA);
    }
}

pub(crate) fn census(size: u32) -> Census {
    Census {
        spheres: steps(size) as u64 + 1,
        ..Census::default()
    }
}
