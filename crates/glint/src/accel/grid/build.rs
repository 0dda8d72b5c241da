//! Building the uniform grid: primitives without a finite box, and a few
//! outsized ones (`take_outsized`), are kept out of the cells and tested by
//! every ray; the rest are binned over the padded box of their union in two
//! passes (count, then fill), at the resolution of `auto_resolution` or the
//! one asked for, capped by `MAX_CELLS` and coarsened until the references
//! fit in `MAX_REFERENCES`.

use super::{
    auto_resolution, cell_count, fit_cells, UniformGrid, DEFAULT_DENSITY, MAX_CELLS, MAX_REFERENCES,
};
use crate::accel::AccelOptions;
use crate::geometry::{PrimBox, PrimId, PrimKind};
use crate::math::{Aabb, Vec3};

/// Primitive boxes are widened by this fraction of a cell before they are
/// binned, so that a surface lying on a cell boundary is listed on both
/// sides and rounding in the walk cannot step past it.
const BOUNDARY_SLACK: f32 = 1e-4;

/// An object is outsized when its box spans at least this fraction of the
/// scene box along two axes (a floor, a wall)...
const OUTSIZED_SPAN: f32 = 0.5;
/// ...and outsized objects are kept out of the grid only when there are at
/// most this many (each costs a test on every ray)...
const MAX_OUTSIZED: usize = 16;
/// ...and the box of the others is at most this fraction of the scene box
/// (the product of the ratios of the extents).
const OUTSIZED_SHRINK: f32 = 0.125;

/// Removes from `prims` and returns the few outsized objects under which
/// the rest of the scene sits in a small part of the box: the floor under
/// the SPD sphereflake or tree. Voxelising their box would spend nearly all
/// cells on empty floor and pack the model into a handful of crowded cells
/// (Haines's "teapot in a stadium"); testing them on every ray instead, as
/// Rayshade does with its unbounded objects, costs a few tests per ray and
/// gives the grid the model's own box. A room around a field of objects
/// (the jittered polygons) is left alone: the field fills the room, so the
/// box would hardly shrink.
fn take_outsized(prims: &mut Vec<PrimBox>) -> Vec<PrimId> {
    let extent = PrimBox::union_of(prims).extent();
    let spans = |b: &Aabb| {
        let e = b.extent();
        (0..3)
            .filter(|&a| extent[a] > 0.0 && e[a] >= OUTSIZED_SPAN * extent[a])
            .count()
            >= 2
    };
    let count = prims.iter().filter(|p| spans(&p.bounds)).count();
    if count == 0 || count > MAX_OUTSIZED || count == prims.len() {
        return Vec::new();
    }
    let core = prims
        .iter()
        .filter(|p| !spans(&p.bounds))
        .fold(Aabb::EMPTY, |b, p| b.union(&p.bounds))
        .extent();
    let shrink: f32 = (0..3)
        .filter(|&a| extent[a] > 0.0)
        .map(|a| core[a] / extent[a])
        .product();
    if shrink > OUTSIZED_SHRINK {
        return Vec::new();
    }
    let (out, keep): (Vec<PrimBox>, Vec<PrimBox>) = prims.iter().partition(|p| spans(&p.bounds));
    *prims = keep;
    out.into_iter().map(|p| p.id).collect()
}

/// Whether a box can be binned: finite and not inverted.
fn is_finite_box(b: &Aabb) -> bool {
    b.min.is_finite() && b.max.is_finite() && !b.is_empty()
}

impl UniformGrid {
    pub fn build(prims: Vec<PrimBox>, options: &AccelOptions) -> UniformGrid {
        let (mut bounded, unbounded): (Vec<PrimBox>, Vec<PrimBox>) =
            prims.into_iter().partition(|p| is_finite_box(&p.bounds));
        let mut outside: Vec<PrimId> = unbounded.into_iter().map(|p| p.id).collect();
        outside.extend(take_outsized(&mut bounded));
        let scene = PrimBox::union_of(&bounded);
        if bounded.is_empty() {
            return UniformGrid {
                bounds: Aabb::EMPTY,
                resolution: [1, 1, 1],
                cell_size: Vec3::ZERO,
                inv_cell_size: Vec3::ZERO,
                offsets: vec![0, 0],
                refs: Vec::new(),
                outside,
                empty_cells: 1,
            };
        }
        let bounds = padded(&scene);
        let density = options.grid_density.unwrap_or(DEFAULT_DENSITY);
        let wanted = match options.grid_resolution {
            Some(r) => r.map(|x| x.max(1)),
            None => auto_resolution(scene.extent(), bounded.len(), density),
        };
        let mut resolution = fit_cells(wanted, MAX_CELLS);
        let mut grid = UniformGrid::empty_frame(bounds, resolution, outside);
        // Coarsen until the references fit (only pathological inputs: many
        // large overlapping objects on a fine grid).
        while grid.reference_count(&bounded) > MAX_REFERENCES && cell_count(resolution) > 1 {
            resolution = resolution.map(|x| (x / 2).max(1));
            grid = UniformGrid::empty_frame(bounds, resolution, std::mem::take(&mut grid.outside));
        }
        grid.bin(&bounded);
        grid
    }

    /// A grid over `bounds` with no references yet.
    fn empty_frame(bounds: Aabb, resolution: [u32; 3], outside: Vec<PrimId>) -> UniformGrid {
        let cells = Vec3::new(
            resolution[0] as f32,
            resolution[1] as f32,
            resolution[2] as f32,
        );
        let cell_size = bounds.extent() / cells;
        UniformGrid {
            bounds,
            resolution,
            cell_size,
            inv_cell_size: cell_size.recip(),
            offsets: Vec::new(),
            refs: Vec::new(),
            outside,
            empty_cells: 0,
        }
    }

    /// The cells a box overlaps, inclusive, clamped to the grid.
    fn cell_range(&self, b: &Aabb) -> ([u32; 3], [u32; 3]) {
        let slack = self.cell_size * BOUNDARY_SLACK;
        let lo = (b.min - slack - self.bounds.min) * self.inv_cell_size;
        let hi = (b.max + slack - self.bounds.min) * self.inv_cell_size;
        let clamp = |x: f32, a: usize| -> u32 {
            // Float-to-int casts saturate (NaN gives 0), so this never panics.
            (x.floor() as i64).clamp(0, self.resolution[a] as i64 - 1) as u32
        };
        (
            [0, 1, 2].map(|a| clamp(lo[a], a)),
            [0, 1, 2].map(|a| clamp(hi[a], a)),
        )
    }

    fn reference_count(&self, prims: &[PrimBox]) -> u64 {
        prims
            .iter()
            .map(|p| {
                let (lo, hi) = self.cell_range(&p.bounds);
                (0..3).map(|a| (hi[a] - lo[a] + 1) as u64).product::<u64>()
            })
            .sum()
    }

    /// Fills `offsets` and `refs`: count per cell, prefix sums, then place.
    fn bin(&mut self, prims: &[PrimBox]) {
        let cells = cell_count(self.resolution) as usize;
        let ranges: Vec<_> = prims.iter().map(|p| self.cell_range(&p.bounds)).collect();
        let mut offsets = vec![0u32; cells + 1];
        let each_cell = |(lo, hi): &([u32; 3], [u32; 3]), f: &mut dyn FnMut(usize)| {
            for z in lo[2]..=hi[2] {
                for y in lo[1]..=hi[1] {
                    for x in lo[0]..=hi[0] {
                        f(self.cell_index(x, y, z));
                    }
                }
            }
        };
        for r in &ranges {
            each_cell(r, &mut |c| offsets[c + 1] += 1);
        }
        let empty_cells = offsets[1..].iter().filter(|&&n| n == 0).count();
        for c in 0..cells {
            offsets[c + 1] += offsets[c];
        }
        // Every slot is overwritten below; the placeholder is never read.
        let mut refs = vec![PrimId::new(PrimKind::Sphere, 0); offsets[cells] as usize];
        let mut cursor = offsets[..cells].to_vec();
        for (p, r) in prims.iter().zip(&ranges) {
            each_cell(r, &mut |c| {
                refs[cursor[c] as usize] = p.id;
                cursor[c] += 1;
            });
        }
        self.offsets = offsets;
        self.refs = refs;
        self.empty_cells = empty_cells;
    }
}

/// The grid box around `scene`, padded so that surfaces on its faces lie
/// inside and a flat axis still has a cell of nonzero width.
fn padded(scene: &Aabb) -> Aabb {
    let extent = scene.extent();
    let magnitude = scene.min.abs().max(scene.max.abs()).max_element();
    let largest = extent.max_element();
    let pad = if largest > 0.0 {
        largest * 1e-5 + magnitude * 1e-6
    } else {
        // Everything at one point: any small box around it will do.
        magnitude * 1e-6 + 1e-6
    };
    // A flat axis gets a width of a thousandth of the scene.
    let flat = largest.max(1e-3) * 1e-3;
    let half = Vec3::select(
        extent.cmplt(Vec3::splat(flat)),
        Vec3::splat(flat * 0.5),
        Vec3::ZERO,
    );
    Aabb::new(scene.min - half - pad, scene.max + half + pad)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::grid::tests::{
        assert_agrees_with_list, clutter, numbers, rays, scene_of, triangle, with_res,
    };
    use crate::accel::{Accelerator, Scratch};
    use crate::geometry::{Geometry, PolygonMode};
    use crate::scene::Node;
    use crate::shapes::{Polygon, Shape, Sphere};

    #[test]
    fn an_empty_scene_has_one_empty_cell_and_no_hits() {
        for grid in [
            UniformGrid::build(Vec::new(), &AccelOptions::default()),
            UniformGrid::build(Vec::new(), &with_res([4, 4, 4])),
        ] {
            assert_eq!(
                (grid.cells(), grid.empty_cells(), grid.references()),
                (1, 1, 0)
            );
            let mut s = Scratch::new();
            let geom = Geometry::default();
            for ray in rays(20, 1) {
                assert!(grid.nearest(&geom, &ray, f32::INFINITY, &mut s).is_none());
                assert!(!grid.blocked(&geom, &ray, f32::INFINITY, &mut s));
            }
            assert_eq!(s.counters.cells_visited, 0);
        }
    }

    #[test]
    fn an_override_is_built_as_asked_within_the_cap() {
        let (_, boxes) = Geometry::compile(&clutter(50, 2), PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes.clone(), &with_res([8, 4, 2]));
        assert_eq!(grid.resolution(), [8, 4, 2]);
        assert_eq!(grid.cells(), 64);
        let zero = UniformGrid::build(boxes.clone(), &with_res([0, 3, 0]));
        assert_eq!(zero.resolution(), [1, 3, 1]);
        let huge = UniformGrid::build(boxes.clone(), &with_res([100_000, 100_000, 10]));
        assert!(grid_cells_within_cap(&huge));
        let r = huge.resolution();
        assert!(r[0] > 100 * r[2] && r[0] == r[1], "proportions kept: {r:?}");
        let dense = AccelOptions {
            grid_density: Some(32.0),
            ..AccelOptions::default()
        };
        let sparse = AccelOptions {
            grid_density: Some(1.0),
            ..AccelOptions::default()
        };
        let (a, b) = (
            UniformGrid::build(boxes.clone(), &dense),
            UniformGrid::build(boxes, &sparse),
        );
        assert!(a.cells() > 16 * b.cells() && a.cells() < 48 * b.cells());
    }

    fn grid_cells_within_cap(g: &UniformGrid) -> bool {
        g.cells() as u64 <= MAX_CELLS && cell_count(g.resolution()) == g.cells() as u64
    }

    #[test]
    fn storage_is_one_offset_per_cell_and_one_reference_per_overlap() {
        // Two spheres, each inside one cell of a 4 x 1 x 1 grid, and a long
        // triangle across all four.
        let scene = scene_of(vec![
            Shape::Sphere(Sphere::new(Vec3::new(0.5, 0.5, 0.5), 0.2, false)),
            Shape::Sphere(Sphere::new(Vec3::new(3.5, 0.5, 0.5), 0.2, false)),
            triangle(
                Vec3::ZERO,
                Vec3::new(4.0, 0.0, 0.0),
                Vec3::new(4.0, 1.0, 1.0),
            ),
        ]);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &with_res([4, 1, 1]));
        assert_eq!(grid.offsets.len(), 5);
        assert_eq!(grid.references(), 6);
        assert_eq!(grid.empty_cells(), 0);
        let counts: Vec<usize> = (0..4).map(|c| grid.cell_refs(c).len()).collect();
        assert_eq!(counts, [2, 1, 1, 2]);
    }

    #[test]
    fn a_floor_under_a_small_model_is_kept_out_of_the_grid() {
        let mut r = numbers(8);
        let mut shapes: Vec<Shape> = (0..200)
            .map(|_| {
                Shape::Sphere(Sphere::new(
                    Vec3::new(r(), r(), r() + 0.2) * 2.0,
                    0.05,
                    false,
                ))
            })
            .collect();
        shapes.push(Shape::Polygon(Polygon::new(vec![
            Vec3::new(-50.0, -50.0, 0.0),
            Vec3::new(50.0, -50.0, 0.0),
            Vec3::new(50.0, 50.0, 0.0),
            Vec3::new(-50.0, 50.0, 0.0),
        ])));
        let scene = scene_of(shapes);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        // The floor's two triangles are outside; the cells cover the model.
        assert_eq!(grid.outside(), 2);
        assert!(grid.bounds.extent().max_element() < 3.0);
        assert_agrees_with_list(&scene, &AccelOptions::default(), "floor");
        // A room around a field that fills it stays in the grid.
        let mut field = clutter(300, 9);
        for z in [-1.0, 11.0] {
            field.world.push(Node::primitive(
                Shape::Polygon(Polygon::new(vec![
                    Vec3::new(-1.0, -1.0, z),
                    Vec3::new(11.0, -1.0, z),
                    Vec3::new(11.0, 11.0, z),
                    Vec3::new(-1.0, 11.0, z),
                ])),
                0,
            ));
        }
        let (_, boxes) = Geometry::compile(&field, PolygonMode::Triangulate);
        assert_eq!(
            UniformGrid::build(boxes, &AccelOptions::default()).outside(),
            0
        );
    }
}
