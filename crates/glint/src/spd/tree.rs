//! tree (spd-generators.md §3.7): a binary tree of cone branches with a
//! sphere at each joint, standing on a green field. Every branch carries two
//! smaller branches, placed by two fixed affine maps (branch angle,
//! divergence around the parent, contraction), after the tree models of
//! Aono and Kunii ("Botanical Tree Image Generation", IEEE CG&A 1984).

use glam::{DAffine3, DVec3};

use super::common::{Emitter, Surface, View, SKY_BLUE};
use super::Census;

const FIELD: Surface = Surface {
    color: [0.2, 0.7, 0.2],
    kd: 1.0,
    ks: 0.0,
    highlight_deg: 0.0,
    kt: 0.0,
    ior: 0.0,
};

const WOOD: Surface = Surface {
    color: [0.55, 0.4, 0.2],
    ..FIELD
};

/// Radii shrink by this per level, while lengths shrink by each child's
/// contraction.
const TAPER: f64 = 0.67;

/// The map from a child branch's coordinates to its parent's: tilt about X
/// by the branch angle, turn about Z by the divergence, scale, and move to
/// the parent's tip.
fn child_map(branch_deg: f64, divergence_deg: f64, contraction: f64) -> DAffine3 {
    DAffine3::from_translation(DVec3::Z)
        * DAffine3::from_scale(DVec3::splat(contraction))
        * DAffine3::from_rotation_z(divergence_deg.to_radians())
        * DAffine3::from_rotation_x(branch_deg.to_radians())
}

fn branch(e: &mut Emitter, children: &[DAffine3; 2], world: DAffine3, scale: f64, depth: u32) {
    let base = world.transform_point3(DVec3::ZERO);
    let apex = world.transform_point3(DVec3::Z);
    let base_radius = 0.15 * scale;
    let apex_radius = TAPER * base_radius;
    e.cone(base, base_radius, apex, apex_radius);
    e.sphere(apex, apex_radius);
    if depth > 0 {
        for child in children {
            branch(e, children, world * *child, TAPER * scale, depth - 1);
        }
    }
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(4.5, 0.4, 2.0),
        at: DVec3::new(0.0, 0.0, 1.5),
        up: DVec3::Z,
        angle: 45.0,
        hither: 1.0,
        resolution: 512,
    });
    for light in [
        (-5.0, 5.0, 50.0),
        (30.0, -30.0, 30.0),
        (-40.0, -30.0, 20.0),
        (10.0, 30.0, 40.0),
        (-30.0, 40.0, 10.0),
        (50.0, 25.0, 20.0),
        (-10.0, -60.0, 30.0),
    ] {
        e.light(light.into());
    }
    e.surface(&FIELD);
    e.polygon(&[
        DVec3::new(50.0, 50.0, 0.0),
        DVec3::new(-50.0, 50.0, 0.0),
        DVec3::new(-50.0, -50.0, 0.0),
        DVec3::new(50.0, -50.0, 0.0),
    ]);
    e.surface(&WOOD);
    let children = [
        child_map(40.0, 90.0, 0.65),
        child_map(25.0, 140.0 + 90.0, 0.70),
    ];
    branch(e, &children, DAffine3::IDENTITY, 1.0, size);
}

pub(crate) fn census(size: u32) -> Census {
    let branches = (1u64 << (size + 1)) - 1;
    Census {
        spheres: branches,
        cones: branches,
        polygons: 1,
        ..Census::default()
    }
}
