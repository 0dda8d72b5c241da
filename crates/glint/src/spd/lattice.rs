//! lattice (spd-generators.md §3.9): an n × n × n cubic lattice, a sphere
//! at every node and red, green and blue cylinders along the X, Y and Z
//! edges, stopping just inside the spheres. Every primitive has its own
//! material line, as in the original.

use glam::DVec3;

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::Census;

const NODE: Surface = Surface {
    color: [0.9, 0.9, 0.9],
    kd: 0.5,
    ks: 0.5,
    highlight_deg: 37.0,
    kt: 0.0,
    ior: 0.0,
};

const fn edge(color: [f64; 3]) -> Surface {
    Surface {
        color,
        kd: 0.99,
        ks: 0.0,
        highlight_deg: 0.0,
        kt: 0.0,
        ior: 0.0,
    }
}

const EDGES: [Surface; 3] = [
    edge([0.9, 0.1, 0.1]),
    edge([0.1, 0.9, 0.1]),
    edge([0.1, 0.1, 0.9]),
];

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    let n = size as f64;
    let sphere_radius = 0.25 / n;
    let cylinder_radius = (1.0 / 16.0) / n;
    // How far a cylinder's end stays from the node: just inside the sphere,
    // where it is still wider than the cylinder.
    let inset = 0.99 * sphere_radius * (1.0 - (cylinder_radius / sphere_radius).sqrt());
    let middle = ((size / 2) as f64 + 0.5) / n;

    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(middle, 1.0, 1.0 - 1.0 / (2.0 * n)),
        at: DVec3::new(middle, -1.0, -1.0 - 1.0 / (2.0 * n)),
        up: DVec3::new(0.2, 1.0, 0.0),
        angle: 60.0,
        hither: 0.0,
        resolution: 512,
    });
    for light in [
        (2.0, 0.5, 0.5),
        (-1.0, 0.5, 0.5),
        (0.5, 2.0, 0.5),
        (0.5, -1.0, 0.5),
        (0.5, 0.5, 2.0),
        (0.5, 0.5, -1.0),
    ] {
        e.light(light.into());
    }

    for x in 0..=size {
        for y in 0..=size {
            for z in 0..=size {
                let p = DVec3::new(x as f64 / n, y as f64 / n, z as f64 / n);
                e.surface(&NODE);
                e.sphere(p, sphere_radius);
                for (axis, i) in [x, y, z].into_iter().enumerate() {
                    if i < size {
                        let (mut near, mut far) = (p, p);
                        near[axis] += inset;
                        far[axis] = (p[axis] + 1.0 / n) - inset;
                        e.surface(&EDGES[axis]);
                        e.cone(near, cylinder_radius, far, cylinder_radius);
                    }
                }
            }
        }
    }
}

pub(crate) fn census(size: u32) -> Census {
    let n = u64::from(size);
    Census {
        spheres: (n + 1).pow(3),
        cones: 3 * n * (n + 1) * (n + 1),
        ..Census::default()
    }
}
