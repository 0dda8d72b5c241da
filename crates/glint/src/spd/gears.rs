//! gears (spd-generators.md §3.2): an n × n × n array of 36-tooth gears,
//! some glass, some opaque, each made of a concave 144-vertex top and bottom
//! face and 144 side quadrilaterals, above a ground square.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::Census;

const GROUND: Surface = Surface {
    color: [1.0, 0.85, 0.7],
    kd: 0.3,
    ks: 0.6,
    highlight_deg: 37.0,
    kt: 0.0,
    ior: 0.0,
};

const TEETH: usize = 36;
/// Four outline points per tooth.
const OUTLINE: usize = 4 * TEETH;

/// The gear's colour: pseudo-random from its cell, brightest channel 1.
fn gear_color(ix: u32, iy: u32, iz: u32) -> [f64; 3] {
    let frac = |x: f64| x - x.floor();
    let (x, y, z) = (ix as f64, iy as f64, iz as f64);
    let c = [
        0.01 + frac((3.0 * x + 2.0 * y + z + 1.0) * 5.0 / 7.0),
        0.01 + frac((3.0 * y + 2.0 * z + x + 1.0) * 3.0 / 7.0),
        0.01 + frac((3.0 * z + 2.0 * x + y + 1.0) * 2.0 / 7.0),
    ];
    let max = c[0].max(c[1]).max(c[2]);
    c.map(|v| v / max)
}

fn gear_surface(ix: u32, iy: u32, iz: u32) -> Surface {
    let color = gear_color(ix, iy, iz);
    if (4 * ix + 2 * iy + iz) % 5 == 0 {
        Surface {
            color,
            kd: 0.2,
            ks: 0.0,
            highlight_deg: 0.0,
            kt: 0.8,
            ior: 1.1,
        }
    } else {
        Surface {
            color,
            kd: 1.0,
            ks: 0.0,
            highlight_deg: 0.0,
            kt: 0.0,
            ior: 0.0,
        }
    }
}

struct Gear {
    center: DVec3,
    /// Rotation of the teeth, so that neighbouring gears mesh.
    offset: f64,
    tip: f64,
    root: f64,
    thickness: f64,
}

impl Gear {
    fn emit(&self, e: &mut Emitter) {
        let tooth = 2.0 * PI / TEETH as f64;
        let at = |r: f64, a: f64, z: f64| self.center + DVec3::new(r * a.cos(), r * a.sin(), z);
        let mut top = [DVec3::ZERO; OUTLINE];
        for m in 0..TEETH {
            let g = self.offset + 2.0 * PI * m as f64 / TEETH as f64;
            top[4 * m] = at(self.tip, g - 0.19 * tooth, 0.0);
            top[4 * m + 1] = at(self.tip, g + 0.19 * tooth, 0.0);
            top[4 * m + 2] = at(self.root, g + 0.3 * tooth, 0.0);
            top[4 * m + 3] = at(self.root, g + 0.7 * tooth, 0.0);
        }
        e.polygon(&top);
        let down = DVec3::new(0.0, 0.0, self.thickness);
        for k in 0..OUTLINE {
            let next = (k + 1) % OUTLINE;
            e.polygon(&[top[k], top[k] - down, top[next] - down, top[next]]);
        }
        // The bottom runs the other way round, so that it faces down.
        let mut bottom = [DVec3::ZERO; OUTLINE];
        let z = -self.thickness;
        for m in 0..TEETH {
            let g = self.offset - 2.0 * PI * m as f64 / TEETH as f64;
            bottom[4 * m] = at(self.tip, g + 0.19 * tooth, z);
            bottom[4 * m + 1] = at(self.tip, g - 0.19 * tooth, z);
            bottom[4 * m + 2] = at(self.root, g - 0.3 * tooth, z);
            bottom[4 * m + 3] = at(self.root, g - 0.7 * tooth, z);
        }
        e.polygon(&bottom);
    }
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(-1.1, -2.1, 2.6),
        at: DVec3::ZERO,
        up: DVec3::Z,
        angle: 45.0,
        hither: 1.0,
        resolution: 512,
    });
    for light in [
        (2.0, 4.0, 4.0),
        (-2.0, 4.0, 3.0),
        (2.0, -2.5, 2.5),
        (-1.0, -4.0, 2.0),
        (-1.111, -2.121, 2.626),
    ] {
        e.light(light.into());
    }
    e.surface(&GROUND);
    e.polygon(&[
        DVec3::new(2.0, 2.0, 0.0),
        DVec3::new(-2.0, 2.0, 0.0),
        DVec3::new(-2.0, -2.0, 0.0),
        DVec3::new(2.0, -2.0, 0.0),
    ]);

    let n = size as f64;
    // Cells overlap by 5 % so that the teeth of neighbours interlock.
    let cell = 1.0 / (n - (n - 1.0) * 0.05);
    let (x0, y0) = (-1.0 + cell, -1.0 + cell);
    let step = 1.9 * cell;
    let dz = -1.0 / n;
    for iz in 0..size {
        for iy in 0..size {
            for ix in 0..size {
                e.surface(&gear_surface(ix, iy, iz));
                Gear {
                    center: DVec3::new(
                        x0 + ix as f64 * step,
                        y0 + iy as f64 * step,
                        1.0 + iz as f64 * dz,
                    ),
                    offset: PI * ((ix + iy + iz) % 2) as f64 / 36.0,
                    tip: 0.995 * cell,
                    root: 0.9 * cell,
                    thickness: 0.1f64.min(1.0 / (2.0 * n)),
                }
                .emit(e);
            }
        }
    }
}

pub(crate) fn census(size: u32) -> Census {
    let n = u64::from(size);
    Census {
        polygons: 1 + (2 + OUTLINE as u64) * n * n * n,
        ..Census::default()
    }
}
