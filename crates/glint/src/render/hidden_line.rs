//! Hidden-line rendering with eye rays: one ray through each pixel centre
//! finds what is visible there (no shading, no secondary rays), and a
//! pixel becomes a line where what it sees differs from a 4-neighbour's:
//! another object (the primitive and the instances and CSG operands on its
//! path, or its surface), background beside an object, a crease (normals
//! more than `CREASE_DEGREES` apart) or a step in depth (the neighbour's
//! point off this pixel's tangent plane). Of the two pixels of a differing
//! pair the nearer one is drawn, so outlines sit on the object in front and
//! are one pixel wide. Lines are white on black.
//!
//! Pieces of one polygon (ear-clipped triangles) and of one smooth mesh
//! share an identity on purpose: their shared edges are not edges of the
//! model, and only a crease or a depth step may draw them.
//!
//! A pixel's line depends on its neighbours, so the window is traced with
//! a border of one pixel (inside the image): a crop draws exactly the
//! pixels of the full image.

use rayon::prelude::*;

use super::fnv::Fnv;
use super::{EyeRays, RenderOutput, RenderSettings, Window};
use crate::accel::Scratch;
use crate::geometry::{CompiledObject, PrimKind};
use crate::math::{Color, Vec3};
use crate::scene::Scene;
use crate::stats::Counters;

/// Normals turning by more than this between neighbours draw a crease.
const CREASE_DEGREES: f32 = 30.0;

/// A neighbour's point farther than this fraction of the distance from
/// this pixel's tangent plane is a depth step (a silhouette over the same
/// object or one of the same identity).
const DEPTH_STEP: f32 = 0.01;

/// What one eye ray saw.
#[derive(Clone, Copy)]
struct Seen {
    identity: u64,
    t: f32,
    point: Vec3,
    /// Facing the eye.
    normal: Vec3,
}

pub(crate) fn render(
    scene: &Scene,
    root: &CompiledObject,
    settings: &RenderSettings,
    window: Window,
) -> RenderOutput {
    let eye = EyeRays::new(&scene.camera, settings.width, settings.height);
    let traced = Window {
        x0: window.x0.saturating_sub(1),
        y0: window.y0.saturating_sub(1),
        x1: (window.x1 + 1).min(settings.width),
        y1: (window.y1 + 1).min(settings.height),
    };
    let rows: Vec<(Vec<Option<Seen>>, Counters)> = (traced.y0..traced.y1)
        .into_par_iter()
        .map_init(Scratch::new, |scratch, y| {
            let row = (traced.x0..traced.x1)
                .map(|x| see(root, &eye, x, y, scratch))
                .collect();
            (row, std::mem::take(&mut scratch.counters))
        })
        .collect();
    let mut counters = Counters::default();
    let mut seen = Vec::with_capacity(traced.width() as usize * traced.height() as usize);
    for (row, c) in rows {
        counters += c;
        seen.extend(row);
    }
    let at = |x: u32, y: u32| seen[((y - traced.y0) * traced.width() + (x - traced.x0)) as usize];
    let cos_crease = CREASE_DEGREES.to_radians().cos();
    let mut image = super::Image::new(window.width(), window.height());
    for y in window.y0..window.y1 {
        for x in window.x0..window.x1 {
            let here = at(x, y);
            // (neighbour, whether this pixel comes first in the pair).
            let neighbours = [
                (x.checked_sub(1).map(|nx| (nx, y)), false),
                (y.checked_sub(1).map(|ny| (x, ny)), false),
                ((x + 1 < traced.x1).then_some((x + 1, y)), true),
                ((y + 1 < traced.y1).then_some((x, y + 1)), true),
            ];
            let line = neighbours.iter().any(|&(n, first)| {
                n.filter(|&(nx, ny)| nx >= traced.x0 && ny >= traced.y0)
                    .is_some_and(|(nx, ny)| drawn(here, at(nx, ny), first, cos_crease))
            });
            if line {
                counters.line_pixels += 1;
                image.pixels[((y - window.y0) * window.width() + (x - window.x0)) as usize] =
                    Color::ONE;
            }
        }
    }
    RenderOutput {
        image,
        counters,
        tiles: 0,
        tiles_resumed: 0,
    }
}

/// The visible surface at pixel `(x, y)`'s centre.
fn see(root: &CompiledObject, eye: &EyeRays, x: u32, y: u32, s: &mut Scratch) -> Option<Seen> {
    let ray = eye.ray(x as f32 + 0.5, y as f32 + 0.5);
    s.counters.eye += 1;
    let hit = root.nearest(&ray, f32::INFINITY, s)?;
    s.counters.eye_hit += 1;
    let surface = root.geometry.surface(&hit, &ray);
    let mut identity = Fnv::new();
    for step in hit.path.outer_to_inner() {
        let operand = step.csg_operand().map_or(0, |b| 1 + b as u64);
        identity = identity.word(step.index() as u64 | operand << 40);
    }
    let kind = hit.hit.prim.kind();
    let pieces = matches!(
        kind,
        PrimKind::Triangle
            | PrimKind::PatchTriangle
            | PrimKind::MollerTriangle
            | PrimKind::MollerPatch
            | PrimKind::SnyderBarrTriangle
            | PrimKind::SnyderBarrPatch
            | PrimKind::Polygon
    );
    let identity = identity
        .word(if pieces {
            u64::MAX
        } else {
            hit.hit.prim.index() as u64
        })
        .word(kind as u64)
        .word(surface.surface.map_or(u64::MAX, u64::from));
    let mut normal = surface.shading_normal;
    if normal.dot(ray.dir) > 0.0 {
        normal = -normal;
    }
    Some(Seen {
        identity: identity.0,
        t: hit.hit.t,
        point: surface.point,
        normal,
    })
}

/// Whether `here` is drawn for its pair with `there`: they differ, and
/// `here` is the nearer (the pair's first on a tie; background is never
/// drawn).
fn drawn(here: Option<Seen>, there: Option<Seen>, first: bool, cos_crease: f32) -> bool {
    let Some(a) = here else { return false };
    let Some(b) = there else { return true };
    let differ = a.identity != b.identity
        || a.normal.dot(b.normal) < cos_crease
        || a.normal.dot(b.point - a.point).abs() > DEPTH_STEP * a.t
        || b.normal.dot(a.point - b.point).abs() > DEPTH_STEP * b.t;
    differ && (a.t < b.t || (a.t == b.t && first))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seen(identity: u64, t: f32, point: Vec3, normal: Vec3) -> Option<Seen> {
        Some(Seen {
            identity,
            t,
            point,
            normal: normal.normalize(),
        })
    }

    #[test]
    fn the_nearer_of_two_differing_pixels_is_drawn() {
        let cos = CREASE_DEGREES.to_radians().cos();
        let n = -Vec3::Z;
        let a = seen(1, 10.0, Vec3::new(0.0, 0.0, 10.0), n);
        let b = seen(2, 12.0, Vec3::new(0.1, 0.0, 12.0), n);
        assert!(drawn(a, b, false, cos) && !drawn(b, a, true, cos));
        // The same surface, no crease, no step: no line.
        let a2 = seen(1, 10.0, Vec3::new(0.1, 0.0, 10.0), n);
        assert!(!drawn(a, a2, true, cos) && !drawn(a2, a, true, cos));
        // A tie goes to the pair's first.
        let b2 = seen(2, 10.0, Vec3::new(0.1, 0.0, 10.0), n);
        assert!(drawn(a, b2, true, cos) && !drawn(a, b2, false, cos));
        // Background is never drawn; an object beside it is.
        assert!(drawn(a, None, false, cos) && !drawn(None, a, true, cos));
    }

    #[test]
    fn creases_and_depth_steps_on_one_surface_are_drawn() {
        let cos = CREASE_DEGREES.to_radians().cos();
        let here = Vec3::new(0.0, 0.0, 10.0);
        let a = seen(7, 10.0, here, -Vec3::Z);
        // Normals 40 degrees apart: a crease; 20 degrees: none.
        let turned = |deg: f32| {
            let r = deg.to_radians();
            Vec3::new(r.sin(), 0.0, -r.cos())
        };
        let there = Vec3::new(0.0, 0.01, 10.0);
        assert!(drawn(a, seen(7, 10.5, there, turned(40.0)), false, cos));
        assert!(!drawn(a, seen(7, 10.5, there, turned(20.0)), false, cos));
        // A step seen from this pixel's plane: the neighbour 0.5 behind it.
        let behind = Vec3::new(0.1, 0.0, 10.5);
        assert!(drawn(a, seen(7, 10.5, behind, -Vec3::Z), false, cos));
        // A step seen only from the neighbour's plane: its point lies in
        // this pixel's tangent plane, but this pixel's point is 0.17 off
        // the neighbour's (tilted 10 degrees, within the crease angle).
        let beside = Vec3::new(1.0, 0.0, 10.0);
        let b = seen(7, 10.5, beside, turned(10.0));
        assert_eq!(a.unwrap().normal.dot(beside - here), 0.0);
        assert!(drawn(a, b, false, cos));
    }
}
