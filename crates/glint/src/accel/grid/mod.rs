//! Uniform grid (`--accel grid`): the scene box cut into equal voxels, each
//! listing the primitives whose boxes overlap it, walked along the ray with
//! the 3D-DDA of Amanatides & Woo ("A Fast Voxel Traversal Algorithm for
//! Ray Tracing", Eurographics 1987), the scheme of the source text's shadow
//! cache and ray-id articles. This file holds the structure, its resolution
//! heuristic and its accessors; the grid is built in `build` and walked in
//! `traverse`.
//!
//! Storage is compact: one offset per cell into a single flat array of
//! references (cell `c` owns `refs[offsets[c]..offsets[c + 1]]`), built in
//! two passes (count, then fill), so a cell costs four bytes and a reference
//! four more, with no per-cell allocation.
//!
//! Resolution follows Klimaszewski's heuristic ("Faster Ray Tracing Using
//! Adaptive Grids", IEEE CG&A 1997, after Cleary & Wyvill): with N
//! primitives in a box of extents d and volume V, axis i gets
//! `d_i · ∛(λN / V)` cells, so cells are as near cubic as the box allows and
//! there are about λ cells per primitive. We chose it over Woo's rule (a
//! fixed number of cells per axis from the object count) because the SPD
//! scenes are far from cubic (a flat floor under a tree, a field of gears):
//! cubic cells keep the DDA's steps along each axis of equal worth and the
//! expected number of objects per cell alike, whatever the aspect ratio. An
//! axis that would get less than one cell (a flat scene) gets one, and the
//! others share λN among themselves. The total is capped (`MAX_CELLS`, and
//! `MAX_REFERENCES` for the references) so memory stays bounded whatever the
//! scene or the `--grid-res` asked for; the resolution actually built is the
//! one `resolution()` and the statistics report.

mod build;
mod traverse;

use crate::geometry::PrimId;
use crate::math::{Aabb, Vec3};

/// Cells per primitive the heuristic aims for (λ) unless `--grid-density`
/// says otherwise. Measured (CPU time, one thread, `--spd`) on balls,
/// gears, mount, rings and tree: λ = 2 and 4 took the same total time
/// within 1 %, 1 and 8 some 4 to 8 % more; per scene the best lay between
/// 1 (balls, mount) and 4 (rings).
pub const DEFAULT_DENSITY: f32 = 4.0;
/// At most this many cells (64 MiB of offsets).
pub const MAX_CELLS: u64 = 1 << 24;
/// At most this many references (256 MiB); a finer grid that would need
/// more is coarsened until it fits.
pub const MAX_REFERENCES: u64 = 1 << 26;

#[derive(Clone, Debug)]
pub struct UniformGrid {
    /// The voxelised box: the scene's box, slightly padded; empty when no
    /// primitive has a finite box.
    bounds: Aabb,
    resolution: [u32; 3],
    cell_size: Vec3,
    inv_cell_size: Vec3,
    /// `cells + 1` offsets into `refs`.
    offsets: Vec<u32>,
    refs: Vec<PrimId>,
    /// Primitives kept out of the cells and tested by every ray: those
    /// without a finite box (so no input, however odd, is dropped) and a few
    /// outsized ones (`take_outsized`).
    outside: Vec<PrimId>,
    empty_cells: usize,
}

/// Klimaszewski's resolution for `prims` primitives in a box of `extent`
/// with `density` cells per primitive (see the file header), before caps.
pub fn auto_resolution(extent: Vec3, prims: usize, density: f32) -> [u32; 3] {
    let density = if density.is_finite() && density > 0.0 {
        density as f64
    } else {
        DEFAULT_DENSITY as f64
    };
    let target = (density * prims as f64).clamp(1.0, MAX_CELLS as f64);
    let e = extent.to_array().map(|x| x as f64);
    // Axes that get a single cell: degenerate ones, and then any that would
    // get less than one cell at the density of the others.
    let mut flat = e.map(|x| !(x.is_finite() && x > 0.0));
    loop {
        let live: Vec<usize> = (0..3).filter(|&a| !flat[a]).collect();
        if live.is_empty() {
            return [1, 1, 1];
        }
        let volume: f64 = live.iter().map(|&a| e[a]).product();
        let per_unit = (target / volume).powf(1.0 / live.len() as f64);
        let thinnest = live
            .iter()
            .copied()
            .filter(|&a| e[a] * per_unit < 1.0)
            .min_by(|&a, &b| e[a].total_cmp(&e[b]));
        match thinnest {
            Some(a) => flat[a] = true,
            None => {
                let mut res = [1u32; 3];
                for &a in &live {
                    res[a] = (e[a] * per_unit).round().clamp(1.0, MAX_CELLS as f64) as u32;
                }
                return res;
            }
        }
    }
}

/// Product of the axes, without overflow.
fn cell_count(r: [u32; 3]) -> u64 {
    r.iter().map(|&x| x as u64).product()
}

/// `r` scaled down, keeping its proportions as far as whole cells allow,
/// until it has at most `max` cells.
fn fit_cells(mut r: [u32; 3], max: u64) -> [u32; 3] {
    while cell_count(r) > max {
        let f = (max as f64 / cell_count(r) as f64).cbrt();
        // `floor(x·f) < x` for any x > 1, so each round shrinks some axis.
        r = r.map(|x| ((x as f64 * f).floor() as u32).max(1));
    }
    r
}

impl UniformGrid {
    #[inline(always)]
    fn cell_index(&self, x: u32, y: u32, z: u32) -> usize {
        let [rx, ry, _] = self.resolution;
        x as usize + rx as usize * (y as usize + ry as usize * z as usize)
    }

    /// Cells along x, y and z.
    pub fn resolution(&self) -> [u32; 3] {
        self.resolution
    }

    pub fn cells(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    pub fn empty_cells(&self) -> usize {
        self.empty_cells
    }

    /// Primitives tested by every ray instead of being binned.
    pub fn outside(&self) -> usize {
        self.outside.len()
    }

    /// References from cells to primitives (a primitive counts once per
    /// cell it overlaps).
    pub fn references(&self) -> usize {
        self.refs.len()
    }

    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.offsets.capacity() * size_of::<u32>()
            + (self.refs.capacity() + self.outside.capacity()) * size_of::<PrimId>()
    }

    /// The primitives listed in `cell` (none for an index out of range).
    #[inline(always)]
    fn cell_refs(&self, cell: usize) -> &[PrimId] {
        match (self.offsets.get(cell), self.offsets.get(cell + 1)) {
            (Some(&a), Some(&b)) => self.refs.get(a as usize..b as usize).unwrap_or(&[]),
            _ => &[],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::{AccelOptions, Accelerator, ListAccel, Scratch};
    use crate::geometry::{Geometry, PolygonMode};
    use crate::math::Ray;
    use crate::scene::{Node, Scene};
    use crate::shapes::{Polygon, Shape, Sphere};

    /// A deterministic generator of numbers in [0, 1).
    pub(super) fn numbers(seed: u32) -> impl FnMut() -> f32 {
        let mut state = seed;
        move || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        }
    }

    pub(super) fn scene_of(shapes: Vec<Shape>) -> Scene {
        Scene {
            world: shapes
                .into_iter()
                .map(|shape| Node::primitive(shape, 0))
                .collect(),
            ..Scene::default()
        }
    }

    pub(super) fn triangle(a: Vec3, b: Vec3, c: Vec3) -> Shape {
        Shape::Polygon(Polygon::new(vec![a, b, c]))
    }

    /// Spheres and triangles of mixed sizes in a 10-unit box.
    pub(super) fn clutter(n: usize, seed: u32) -> Scene {
        let mut r = numbers(seed);
        let shapes = (0..n)
            .map(|i| {
                let p = Vec3::new(r(), r(), r()) * 10.0;
                if i % 3 == 0 {
                    let q = p + Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5) * 4.0;
                    let s = p + Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5) * 4.0;
                    triangle(p, q, s)
                } else {
                    Shape::Sphere(Sphere::new(p, 0.05 + 0.4 * r() * r(), false))
                }
            })
            .collect();
        scene_of(shapes)
    }

    pub(super) fn with_res(r: [u32; 3]) -> AccelOptions {
        AccelOptions {
            grid_resolution: Some(r),
            ..AccelOptions::default()
        }
    }

    /// Rays from around and inside the box toward random points in it.
    pub(super) fn rays(n: usize, seed: u32) -> Vec<Ray> {
        let mut r = numbers(seed);
        (0..n)
            .map(|i| {
                let origin = if i % 4 == 0 {
                    Vec3::new(r(), r(), r()) * 10.0
                } else {
                    Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5) * 40.0 + Vec3::splat(5.0)
                };
                let target = Vec3::new(r(), r(), r()) * 10.0;
                Ray::new(origin, target - origin)
            })
            .collect()
    }

    pub(super) fn assert_agrees_with_list(
        scene: &Scene,
        options: &AccelOptions,
        what: &str,
    ) -> usize {
        let (geom, boxes) = Geometry::compile(scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes.clone(), options);
        let list = ListAccel::build(boxes);
        let mut s = Scratch::new();
        let mut hits = 0;
        for (i, ray) in rays(1500, 99).iter().enumerate() {
            let want = list.nearest(&geom, ray, f32::INFINITY, &mut s);
            let got = grid.nearest(&geom, ray, f32::INFINITY, &mut s);
            assert_eq!(
                want.map(|h| (h.prim, h.t)),
                got.map(|h| (h.prim, h.t)),
                "{what}, ray {i}"
            );
            hits += want.is_some() as usize;
            for t_max in [0.5, 3.0, 12.0] {
                assert_eq!(
                    list.blocked(&geom, ray, t_max, &mut s),
                    grid.blocked(&geom, ray, t_max, &mut s),
                    "{what}, ray {i}, t_max {t_max}"
                );
            }
        }
        hits
    }

    #[test]
    fn resolution_follows_the_density_and_the_shape_of_the_box() {
        // A cube: λN cells, the same on each axis.
        let r = auto_resolution(Vec3::splat(10.0), 1000, 4.0);
        assert_eq!(r, [16, 16, 16]);
        // A 4 x 2 x 1 box, 1000 objects at 8 cells each: 10 cells per unit.
        assert_eq!(
            auto_resolution(Vec3::new(4.0, 2.0, 1.0), 1000, 8.0),
            [40, 20, 10]
        );
        // More density, more cells.
        let coarse = cell_count(auto_resolution(Vec3::splat(1.0), 500, 1.0));
        let fine = cell_count(auto_resolution(Vec3::splat(1.0), 500, 8.0));
        assert!((400..=600).contains(&coarse), "{coarse}");
        assert!((3400..=4600).contains(&fine), "{fine}");
        // A bad density falls back to the default.
        assert_eq!(
            auto_resolution(Vec3::splat(10.0), 1000, f32::NAN),
            auto_resolution(Vec3::splat(10.0), 1000, DEFAULT_DENSITY)
        );
    }

    #[test]
    fn flat_and_thin_boxes_give_their_cells_to_the_other_axes() {
        // Flat: the 400 cells go to x and y.
        assert_eq!(
            auto_resolution(Vec3::new(10.0, 10.0, 0.0), 100, 4.0),
            [20, 20, 1]
        );
        // Thin but not flat: less than one cell's worth along z.
        assert_eq!(
            auto_resolution(Vec3::new(10.0, 10.0, 0.01), 100, 4.0),
            [20, 20, 1]
        );
        // A line of objects.
        assert_eq!(
            auto_resolution(Vec3::new(0.0, 50.0, 0.0), 25, 2.0),
            [1, 50, 1]
        );
        assert_eq!(auto_resolution(Vec3::ZERO, 10, 4.0), [1, 1, 1]);
        assert_eq!(auto_resolution(Vec3::splat(f32::NAN), 10, 4.0), [1, 1, 1]);
    }

    #[test]
    fn a_flat_scene_is_traced_like_the_list() {
        let mut r = numbers(5);
        let shapes = (0..300)
            .map(|_| {
                let p = Vec3::new(r() * 10.0, r() * 10.0, 0.0);
                triangle(
                    p,
                    p + Vec3::new(0.7, 0.1, 0.0),
                    p + Vec3::new(0.2, 0.6, 0.0),
                )
            })
            .collect();
        let scene = scene_of(shapes);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        assert_eq!(grid.resolution()[2], 1);
        assert!(grid.resolution()[0] > 10 && grid.resolution()[1] > 10);
        let hits = assert_agrees_with_list(&scene, &AccelOptions::default(), "flat");
        assert!(hits > 100, "{hits}");
        // And forced cells across the flat axis.
        assert_agrees_with_list(&scene, &with_res([8, 8, 8]), "flat, 8^3");
    }
}
