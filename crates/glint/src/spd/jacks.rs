//! jacks (spd-generators.md §3.10): a jack (three crossed cylinders with
//! spheres at the six ends), and recursively a half-size jack in each of the
//! eight octants of every jack, all turned to an oblique view.
//!
//! This is the one generator that uses the SPD library's current
//! transformation (§2.9): the geometry is given in each jack's own
//! coordinates and mapped on the way out.

use glam::{DAffine3, DVec3};

use super::common::{Emitter, Surface, View};
use super::Census;

const JACK: Surface = Surface {
    color: [0.737, 0.561, 0.561],
    kd: 0.7,
    ks: 0.7,
    highlight_deg: 20.0,
    kt: 0.0,
    ior: 1.0,
};

fn jack(e: &mut Emitter, world: DAffine3, level: u32, levels: u32) {
    e.set_transform(Some(world * DAffine3::from_scale(DVec3::splat(0.75))));
    for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
        e.cone(-axis, 0.1, axis, 0.1);
    }
    for end in [
        DVec3::X,
        DVec3::Y,
        DVec3::Z,
        -DVec3::X,
        -DVec3::Y,
        -DVec3::Z,
    ] {
        e.sphere(end, 0.2);
    }
    if level < levels {
        for i in [-0.5, 0.5] {
            for j in [-0.5, 0.5] {
                for k in [-0.5, 0.5] {
                    let octant = DAffine3::from_translation(DVec3::new(i, j, k))
                        * DAffine3::from_scale(DVec3::splat(0.5));
                    jack(e, world * octant, level + 1, levels);
                }
            }
        }
    }
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background([0.2, 0.05, 0.2]);
    e.view(&View {
        from: DVec3::new(0.0, 0.0, -8.0),
        at: DVec3::ZERO,
        up: DVec3::Y,
        angle: 25.0,
        hither: 0.001,
        resolution: 256,
    });
    // Before any transformation, so the light stays where it is given.
    e.light(DVec3::new(-10.0, 3.0, -20.0));
    e.surface(&JACK);
    let world = DAffine3::from_rotation_x((-30f64).to_radians())
        * DAffine3::from_rotation_y((-20f64).to_radians());
    jack(e, world, 1, size);
    e.set_transform(None);
}

pub(crate) fn census(size: u32) -> Census {
    let jacks = (8u64.pow(size) - 1) / 7;
    Census {
        spheres: 6 * jacks,
        cones: 3 * jacks,
        ..Census::default()
    }
}
