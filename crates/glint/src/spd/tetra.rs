//! tetra (spd-generators.md §3.6): a Sierpinski tetrahedron. A tetrahedron
//! inscribed in a cube is replaced by the four half-size tetrahedra at its
//! corners, to the depth given by the size; the leaves are written as four
//! triangles each.

use glam::DVec3;

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::Census;

const TETRA: Surface = Surface {
    color: [1.0, 0.2, 0.2],
    kd: 1.0,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 0.0,
};

/// The cube corners with an even number of minus signs (their product is
/// +1), in the order −1 before +1 with X outermost.
const CORNERS: [DVec3; 4] = [
    DVec3::new(-1.0, -1.0, 1.0),
    DVec3::new(-1.0, 1.0, -1.0),
    DVec3::new(1.0, -1.0, -1.0),
    DVec3::new(1.0, 1.0, 1.0),
];

fn tetrahedron(e: &mut Emitter, center: DVec3, half: f64, depth: u32) {
    if depth <= 1 {
        let q = CORNERS.map(|k| center + k * half);
        for [a, b, c] in [[0, 1, 2], [3, 2, 1], [2, 3, 0], [1, 0, 3]] {
            e.polygon(&[q[a], q[b], q[c]]);
        }
        return;
    }
    let half = half / 2.0;
    for k in CORNERS {
        tetrahedron(e, center + k * half, half, depth - 1);
    }
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(1.022846, -3.177154, -2.174512),
        at: DVec3::new(-0.004103, -0.004103, 0.216539),
        up: DVec3::new(-0.816497, -0.816497, 0.816497),
        angle: 45.0,
        hither: 1.0,
        resolution: 512,
    });
    e.light(DVec3::new(2.0, -18.0, -5.0));
    e.surface(&TETRA);
    tetrahedron(e, DVec3::ZERO, 1.0, size);
}

pub(crate) fn census(size: u32) -> Census {
    Census {
        polygons: 4u64.pow(size),
        ..Census::default()
    }
}
