//! The scene's shapes compiled for intersection. Each kind of primitive is
//! kept in its own dense array (a sphere costs 24 bytes with its surface, a
//! triangle 44 to 52), and accelerators refer to primitives by `PrimId`.
//! Polygons become triangles by ear clipping, or crossing-test polygons
//! (`PolygonMode`); patches become triangles with vertex normals; polyhedra
//! become ranges of a shared plane pool; the primitives of
//! `simple_primitives!` are stored as they are (`simple.rs`); instances and
//! CSG operations refer to other compiled objects (`instance.rs`,
//! `csg.rs`), which is how a scene tree becomes two (or more) levels of
//! acceleration (`object.rs`, `compile.rs`).
//!
//! Triangles are prepared for one of three tests (`TriangleTest`), chosen
//! here, once, for the whole scene: each test has its own array and its own
//! `PrimKind`, so the choice costs nothing per ray beyond the `match` on the
//! kind that every test already goes through.

mod compile;
mod csg;
mod hit;
mod instance;
mod object;
mod options;
mod prim_id;
mod simple;
mod surface;

/// The normal a piece of a polygon is intersected with: the polygon's
/// (its first corner's), so that the pieces of a flat polygon are one
/// flat surface; but a piece whose corners lie off the plane that normal
/// gives (a polygon that is not flat, as made-up or mangled input can
/// be) keeps its own, so that its hits lie on it and inside its bounds.
/// Off by more than a millionth of the piece's size: the digits SPD files
/// print keep a flat polygon within that.
fn planar_normal([a, b, c]: [Vec3; 3], normal: Vec3) -> Vec3 {
    let n = normal.normalize_or_zero();
    let size = (b - a).abs().max((c - a).abs()).max_element();
    let off = n.dot(b - a).abs().max(n.dot(c - a).abs());
    if off <= 1e-6 * size {
        return normal;
    }
    let own = (b - a).cross(c - a);
    if own.dot(normal) < 0.0 {
        -own
    } else {
        own
    }
}

#[cfg(test)]
mod tests;

pub use compile::{compile_scene, compile_scene_releasing, CompiledScene};
pub use csg::CsgPrim;
pub use hit::{Hit, HitPath, PathArena, PathRef, PathStep, SceneHit, SurfacePoint, MAX_NESTING};
pub use instance::InstancePrim;
pub use object::CompiledObject;
pub use options::{CompileOptions, PolygonMode, TriangleTest, MAX_EAR_CLIPPED};
pub use prim_id::{PrimId, PrimKind};
pub use simple::{SimpleKind, SimplePrims};

use crate::accel::Scratch;
use crate::math::{Aabb, Ray, Vec3};
use crate::scene::{Scene, SurfaceId};
use crate::shapes::{
    triangle_bounds, Cone, Extent, FlatPolygon, MollerTriangle, Plane, PlaneSet, Polygon, Shape,
    SnyderBarrTriangle, Sphere, Triangle,
};
use glam::Vec2;
use rayon::prelude::*;

/// A primitive with no surface of its own (it takes its holder's).
pub const NO_SURFACE: u32 = u32::MAX;

/// Counts one test, and a hit if `found` is one.
#[inline(always)]
fn counted<T>(tests: &mut u64, hits: &mut u64, found: Option<T>) -> Option<T> {
    *tests += 1;
    *hits += found.is_some() as u64;
    found
}

/// A primitive and its box: the input of every accelerator's build.
#[derive(Clone, Copy, Debug)]
pub struct PrimBox {
    pub id: PrimId,
    pub bounds: Aabb,
}

impl PrimBox {
    /// Lists of at least this many boxes are looked through on every core.
    const PARALLEL_MIN: usize = 1 << 16;

    /// The box around all of `prims`' boxes, over every core for many.
    pub fn union_of(prims: &[PrimBox]) -> Aabb {
        let fold = |b: Aabb, p: &PrimBox| b.union(&p.bounds);
        if prims.len() >= Self::PARALLEL_MIN {
            prims
                .par_chunks(1 << 14)
                .map(|chunk| chunk.iter().fold(Aabb::EMPTY, fold))
                .reduce(|| Aabb::EMPTY, |a, b| a.union(&b))
        } else {
            prims.iter().fold(Aabb::EMPTY, fold)
        }
    }

    /// Whether any of `prims` is unbounded, over every core for many.
    pub fn any_unbounded(prims: &[PrimBox]) -> bool {
        let unbounded = |p: &PrimBox| crate::shapes::is_unbounded(&p.bounds);
        if prims.len() >= Self::PARALLEL_MIN {
            prims.par_iter().any(unbounded)
        } else {
            prims.iter().any(unbounded)
        }
    }
}

#[derive(Clone, Debug, Default)]
pub struct Geometry {
    options: CompileOptions,
    /// The mailbox slot of this geometry's first primitive: every compiled
    /// object of a scene numbers its primitives after the previous ones, so
    /// one per-thread mailbox serves them all.
    slot_base: usize,
    spheres: Vec<Sphere>,
    sphere_surface: Vec<u32>,
    /// Flat triangles, in the array of the selected test (the other two stay
    /// empty); `triangle_surface` is indexed alike whichever it is.
    triangles: Vec<Triangle>,
    moller_triangles: Vec<MollerTriangle>,
    snyder_barr_triangles: Vec<SnyderBarrTriangle>,
    triangle_surface: Vec<u32>,
    /// Patch triangles, likewise.
    patches: Vec<Triangle>,
    moller_patches: Vec<MollerTriangle>,
    snyder_barr_patches: Vec<SnyderBarrTriangle>,
    patch_normals: Vec<[Vec3; 3]>,
    /// Texture coordinates of patch corners (Rayshade's `triangleuv`); empty
    /// unless some patch has them, then one entry per patch.
    patch_uvs: Vec<Option<[Vec2; 3]>>,
    patch_surface: Vec<u32>,
    cones: Vec<Cone>,
    cone_surface: Vec<u32>,
    polygons: Vec<FlatPolygon>,
    polygon_points: Vec<[f32; 2]>,
    polygon_surface: Vec<u32>,
    polyhedra: Vec<PlaneSet>,
    polyhedron_planes: Vec<Plane>,
    polyhedron_surface: Vec<u32>,
    instances: Vec<InstancePrim>,
    csgs: Vec<CsgPrim>,
    simple: SimplePrims,
    /// Per simple kind, per primitive.
    simple_surface: Vec<Vec<u32>>,
    /// Some instance here or below carries textures: hits then take the
    /// textured path (`Geometry::textured_surface`).
    textured: bool,
}

impl Geometry {
    pub(crate) fn new(options: CompileOptions, slot_base: usize) -> Geometry {
        Geometry {
            options,
            slot_base,
            simple_surface: vec![Vec::new(); SimpleKind::ALL.len()],
            ..Geometry::default()
        }
    }

    /// Compiles the primitives of a flat scene (its world's primitives and
    /// aggregates; instances and CSG need `compile_scene`), returning the
    /// geometry and the boxes of its primitives for an accelerator build.
    pub fn compile(scene: &Scene, options: impl Into<CompileOptions>) -> (Geometry, Vec<PrimBox>) {
        let (g, boxes, _) = Geometry::compile_along(scene, options, &[]);
        (g, boxes)
    }

    /// As `compile`, and also each primitive's extent along each unit
    /// vector of `normals`, in the order of the boxes: primitive `i` along
    /// `normals[j]` is `extents[i * normals.len() + j]`. Bounding volumes
    /// tighter than boxes (slabs) need them from here: compiled triangles
    /// no longer know their vertices.
    pub fn compile_along(
        scene: &Scene,
        options: impl Into<CompileOptions>,
        normals: &[Vec3],
    ) -> (Geometry, Vec<PrimBox>, Vec<Extent>) {
        let mut g = Geometry::new(options.into(), 0);
        let mut out = Built::new(normals);
        let mut stack: Vec<(&crate::scene::Node, u32)> =
            scene.world.iter().rev().map(|n| (n, NO_SURFACE)).collect();
        while let Some((node, inherited)) = stack.pop() {
            match node {
                crate::scene::Node::Primitive(p) => {
                    g.add_shape(&p.shape, p.surface.unwrap_or(inherited), &mut out)
                }
                crate::scene::Node::Aggregate(a) => {
                    let s = a.surface.unwrap_or(inherited);
                    stack.extend(a.children.iter().rev().map(|n| (n, s)));
                }
                _ => {}
            }
        }
        (g, out.boxes, out.extents)
    }

    /// Compiles one shape with surface `surface` (`NO_SURFACE`: its
    /// holder's), adding its primitives' boxes and extents to `out`.
    pub(crate) fn add_shape(&mut self, shape: &Shape, surface: u32, out: &mut Built) {
        let m = surface;
        let options = self.options;
        match shape {
            Shape::Sphere(s) => {
                out.push(
                    PrimId::new(PrimKind::Sphere, self.spheres.len() as u32),
                    s.bounds(),
                    &|n| s.extent_along(n),
                );
                self.spheres.push(*s);
                self.sphere_surface.push(m);
            }
            Shape::Cone(c) => {
                out.push(
                    PrimId::new(PrimKind::Cone, self.cones.len() as u32),
                    c.bounds(),
                    &|n| c.extent_along(n),
                );
                self.cones.push(**c);
                self.cone_surface.push(m);
            }
            Shape::Polygon(p) => {
                let v = &p.vertices;
                // Ear clipping is quadratic in the vertex count: huge
                // outlines get the crossing test whatever the mode.
                let crossing =
                    options.polygons == PolygonMode::Crossing || v.len() > MAX_EAR_CLIPPED;
                if crossing && v.len() > 3 {
                    out.push(
                        PrimId::new(PrimKind::Polygon, self.polygons.len() as u32),
                        p.bounds(),
                        &|n| p.extent_along(n),
                    );
                    self.polygons
                        .push(FlatPolygon::new(v, &mut self.polygon_points));
                    self.polygon_surface.push(m);
                    return;
                }
                let normal = Polygon::corner_normal(v);
                for [i, j, k] in Polygon::triangulate(v) {
                    let corners = [i, j, k].map(|n| v[n as usize]);
                    if let Some(b) = self.add_triangle(corners, normal, None, m) {
                        out.push(b.id, b.bounds, &|n| Extent::of_points(&corners, n));
                    }
                }
            }
            Shape::Patch(p) => {
                let v = &p.vertices;
                let normal = Polygon::corner_normal(v);
                for [i, j, k] in Polygon::triangulate(v) {
                    let corners = [i, j, k].map(|n| v[n as usize]);
                    let normals = [i, j, k].map(|n| p.normals[n as usize]);
                    if let Some(b) = self.add_triangle(corners, normal, Some(normals), m) {
                        if let Some(uvs) = &p.uvs {
                            let uv =
                                [i, j, k].map(|n| uvs.get(n as usize).copied().unwrap_or_default());
                            self.set_patch_uvs(b.id.index(), uv);
                        }
                        out.push(b.id, b.bounds, &|n| Extent::of_points(&corners, n));
                    }
                }
            }
            Shape::Polyhedron(p) => {
                out.push(
                    PrimId::new(PrimKind::Polyhedron, self.polyhedra.len() as u32),
                    p.bounds(),
                    &|n| shape.extent_along(n),
                );
                self.polyhedra
                    .push(PlaneSet::new(p, &mut self.polyhedron_planes));
                self.polyhedron_surface.push(m);
            }
            other => {
                if let Some((kind, index, bounds)) = self.simple.push(other) {
                    self.simple_surface[kind as usize].push(m);
                    out.push(PrimId::simple(kind, index as u32), bounds, &|n| {
                        other.extent_along(n)
                    });
                }
            }
        }
    }

    fn set_patch_uvs(&mut self, index: usize, uv: [Vec2; 3]) {
        if self.patch_uvs.len() <= index {
            self.patch_uvs.resize(index + 1, None);
        }
        self.patch_uvs[index] = Some(uv);
    }

    /// Prepares one piece of a polygon (`shading` absent) or patch, facing
    /// along `normal`, for the selected test. A piece is kept exactly when
    /// Badouel's preparation accepts it, and every test is given Badouel's
    /// unit normal for shading, so that the three tests see the same
    /// primitives, the accelerator the same boxes and the shader the same
    /// normals: only the hit computation differs.
    fn add_triangle(
        &mut self,
        [a, b, c]: [Vec3; 3],
        normal: Vec3,
        shading: Option<[Vec3; 3]>,
        surface: u32,
    ) -> Option<PrimBox> {
        let badouel = Triangle::with_normal(a, b, c, planar_normal([a, b, c], normal))?;
        let front = badouel.normal();
        let flat = shading.is_none();
        let index = if flat {
            self.triangle_surface.len()
        } else {
            self.patch_surface.len()
        } as u32;
        let kind = match (self.options.triangle_test, flat) {
            (TriangleTest::Badouel, true) => {
                self.triangles.push(badouel);
                PrimKind::Triangle
            }
            (TriangleTest::Badouel, false) => {
                self.patches.push(badouel);
                PrimKind::PatchTriangle
            }
            (TriangleTest::Moller, _) => {
                let t = MollerTriangle::with_normal(a, b, c, front)?;
                if flat {
                    self.moller_triangles.push(t);
                    PrimKind::MollerTriangle
                } else {
                    self.moller_patches.push(t);
                    PrimKind::MollerPatch
                }
            }
            (TriangleTest::SnyderBarr, _) => {
                let t = SnyderBarrTriangle::with_normal(a, b, c, front)?;
                if flat {
                    self.snyder_barr_triangles.push(t);
                    PrimKind::SnyderBarrTriangle
                } else {
                    self.snyder_barr_patches.push(t);
                    PrimKind::SnyderBarrPatch
                }
            }
        };
        match shading {
            None => self.triangle_surface.push(surface),
            Some(normals) => {
                self.patch_normals.push(normals);
                self.patch_surface.push(surface);
            }
        }
        Some(PrimBox {
            id: PrimId::new(kind, index),
            bounds: triangle_bounds(a, b, c),
        })
    }

    /// Adds an instance or CSG primitive (built by `compile.rs`).
    pub(crate) fn add_instance(&mut self, instance: InstancePrim, out: &mut Built) {
        let b = instance.bounds();
        self.textured |= instance.textures().is_some() || instance.object().geometry.textured;
        out.push(
            PrimId::new(PrimKind::Instance, self.instances.len() as u32),
            b,
            &|n| crate::shapes::box_extent(&b, n),
        );
        self.instances.push(instance);
    }

    pub(crate) fn add_csg(&mut self, csg: CsgPrim, out: &mut Built) {
        let b = csg.bounds();
        self.textured |=
            csg.operand(false).geometry.textured || csg.operand(true).geometry.textured;
        out.push(
            PrimId::new(PrimKind::Csg, self.csgs.len() as u32),
            b,
            &|n| crate::shapes::box_extent(&b, n),
        );
        self.csgs.push(csg);
    }

    /// Whether some hit on this geometry has textures to apply.
    pub fn is_textured(&self) -> bool {
        self.textured
    }

    /// The options the geometry was compiled with.
    pub fn options(&self) -> CompileOptions {
        self.options
    }

    /// Number of compiled primitives of all kinds.
    pub fn len(&self) -> usize {
        self.spheres.len()
            + self.triangle_surface.len()
            + self.patch_surface.len()
            + self.cones.len()
            + self.polygons.len()
            + self.polyhedra.len()
            + self.instances.len()
            + self.csgs.len()
            + self.simple.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// One past the last mailbox slot this geometry uses.
    pub fn slot_end(&self) -> usize {
        self.slot_base + self.len()
    }

    /// A dense index of the primitive among all kinds, `0..len()`, plus the
    /// geometry's `slot_base`: the slot of its ray-id mailbox.
    #[inline(always)]
    pub fn slot(&self, id: PrimId) -> usize {
        // Flat and patch triangles live in the array of one test only, so
        // their surface tables give their counts.
        let spheres = self.spheres.len();
        let triangles = spheres + self.triangle_surface.len();
        let patches = triangles + self.patch_surface.len();
        let cones = patches + self.cones.len();
        let polygons = cones + self.polygons.len();
        let polyhedra = polygons + self.polyhedra.len();
        let before = match id.kind() {
            PrimKind::Sphere => 0,
            PrimKind::Triangle | PrimKind::MollerTriangle | PrimKind::SnyderBarrTriangle => spheres,
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                triangles
            }
            PrimKind::Cone => patches,
            PrimKind::Polygon => cones,
            PrimKind::Polyhedron => polygons,
            PrimKind::Instance => polyhedra,
            PrimKind::Csg => polyhedra + self.instances.len(),
            PrimKind::Simple => {
                let mut before = polyhedra + self.instances.len() + self.csgs.len();
                if let Some(kind) = id.simple_kind() {
                    for k in SimpleKind::ALL.iter().take_while(|&&k| k != kind) {
                        before += self.simple.count(*k);
                    }
                }
                before
            }
        };
        self.slot_base + before + id.index()
    }

    /// The surface of a primitive (`NO_SURFACE` for one that takes its
    /// holder's, for instances, CSG operations and ids not in this
    /// geometry).
    #[inline]
    pub fn material(&self, id: PrimId) -> u32 {
        let i = id.index();
        let table = match id.kind() {
            PrimKind::Sphere => &self.sphere_surface,
            PrimKind::Triangle | PrimKind::MollerTriangle | PrimKind::SnyderBarrTriangle => {
                &self.triangle_surface
            }
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                &self.patch_surface
            }
            PrimKind::Cone => &self.cone_surface,
            PrimKind::Polygon => &self.polygon_surface,
            PrimKind::Polyhedron => &self.polyhedron_surface,
            PrimKind::Instance | PrimKind::Csg => return NO_SURFACE,
            PrimKind::Simple => match id.simple_kind() {
                Some(k) => &self.simple_surface[k as usize],
                None => return NO_SURFACE,
            },
        };
        table.get(i).copied().unwrap_or(NO_SURFACE)
    }

    /// The instances and CSG operations of this geometry (for statistics
    /// and memory reports).
    pub fn instances(&self) -> &[InstancePrim] {
        &self.instances
    }

    pub fn csgs(&self) -> &[CsgPrim] {
        &self.csgs
    }

    /// Bytes held by the compiled primitives (for memory reports), not
    /// counting the objects instances refer to.
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.spheres.capacity() * size_of::<Sphere>()
            + (self.triangles.capacity() + self.patches.capacity()) * size_of::<Triangle>()
            + (self.moller_triangles.capacity() + self.moller_patches.capacity())
                * size_of::<MollerTriangle>()
            + (self.snyder_barr_triangles.capacity() + self.snyder_barr_patches.capacity())
                * size_of::<SnyderBarrTriangle>()
            + self.patch_normals.capacity() * size_of::<[Vec3; 3]>()
            + self.patch_uvs.capacity() * size_of::<Option<[Vec2; 3]>>()
            + self.cones.capacity() * size_of::<Cone>()
            + self.polygons.capacity() * size_of::<FlatPolygon>()
            + self.polygon_points.capacity() * size_of::<[f32; 2]>()
            + self.polyhedra.capacity() * size_of::<PlaneSet>()
            + self.polyhedron_planes.capacity() * size_of::<Plane>()
            + self.instances.capacity() * size_of::<InstancePrim>()
            + self.csgs.capacity() * size_of::<CsgPrim>()
            + self.simple.heap_bytes()
            + (self.sphere_surface.capacity()
                + self.triangle_surface.capacity()
                + self.patch_surface.capacity()
                + self.cone_surface.capacity()
                + self.polygon_surface.capacity()
                + self.polyhedron_surface.capacity()
                + self.simple_surface.iter().map(Vec::capacity).sum::<usize>())
                * size_of::<u32>()
    }

    /// Tests one primitive against the ray, counting the test.
    #[inline(always)]
    pub fn intersect(&self, id: PrimId, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        // `Simple` takes its own index in `intersect_simple`.
        let i = id.index_unless_simple();
        let c = &mut s.counters;
        // (t, β, γ, face), with the test and any hit counted per type.
        let found = match id.kind() {
            PrimKind::Sphere => counted(&mut c.sphere_tests, &mut c.sphere_hits, {
                self.spheres[i]
                    .intersect(ray, t_max)
                    .map(|t| (t, 0.0, 0.0, 0))
            }),
            PrimKind::Cone => counted(&mut c.cone_tests, &mut c.cone_hits, {
                self.cones[i]
                    .intersect(ray, t_max)
                    .map(|t| (t, 0.0, 0.0, 0))
            }),
            PrimKind::Polygon => counted(&mut c.polygon_tests, &mut c.polygon_hits, {
                self.polygons[i]
                    .intersect(ray, t_max, &self.polygon_points)
                    .map(|t| (t, 0.0, 0.0, 0))
            }),
            PrimKind::Polyhedron => counted(&mut c.polyhedron_tests, &mut c.polyhedron_hits, {
                self.polyhedra[i]
                    .intersect(ray, t_max, &self.polyhedron_planes)
                    .map(|(t, face)| (t, 0.0, 0.0, face))
            }),
            PrimKind::Instance => return self.intersect_instance(i, ray, t_max, s),
            PrimKind::Csg => return self.intersect_csg(i, ray, t_max, s),
            PrimKind::Simple => return self.intersect_simple(id, ray, t_max, s),
            kind => {
                let barycentric = match kind {
                    PrimKind::Triangle => self.triangles[i].intersect(ray, t_max),
                    PrimKind::PatchTriangle => self.patches[i].intersect(ray, t_max),
                    PrimKind::MollerTriangle => self.moller_triangles[i].intersect(ray, t_max),
                    PrimKind::MollerPatch => self.moller_patches[i].intersect(ray, t_max),
                    PrimKind::SnyderBarrTriangle => {
                        self.snyder_barr_triangles[i].intersect(ray, t_max)
                    }
                    // The last triangle kind: SnyderBarrPatch.
                    _ => self.snyder_barr_patches[i].intersect(ray, t_max),
                };
                counted(&mut c.triangle_tests, &mut c.triangle_hits, {
                    barycentric.map(|(t, beta, gamma)| (t, beta, gamma, 0))
                })
            }
        }?;
        Some(Hit::new(found.0, id, found.1, found.2, found.3))
    }

    /// `intersect` as a call of its own, for the hierarchy's walks: inlined
    /// there, the test's dispatch had every primitive kind's array loaded
    /// and spilled at the walk's start, some 50 instructions a walk whether
    /// or not a leaf was met (a CSG operand or instanced object is walked
    /// at every crossing).
    #[inline(never)]
    pub fn intersect_out_of_line(
        &self,
        id: PrimId,
        ray: &Ray,
        t_max: f32,
        s: &mut Scratch,
    ) -> Option<Hit> {
        self.intersect(id, ray, t_max, s)
    }

    /// Kept out of line so that the primitive loop stays small.
    #[inline(never)]
    fn intersect_instance(&self, i: usize, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        self.instances.get(i)?.intersect(i as u32, ray, t_max, s)
    }

    /// The primitives of `simple_primitives!`, also out of line.
    #[inline(never)]
    fn intersect_simple(&self, id: PrimId, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        let kind = id.simple_kind()?;
        let k = kind as usize;
        let c = &mut s.counters;
        let h = counted(
            &mut c.simple_tests[k],
            &mut c.simple_hits[k],
            self.simple.intersect(kind, id.index(), ray, t_max),
        )?;
        Some(Hit::new(h.t, id, h.u, h.v, h.face))
    }

    #[inline(never)]
    fn intersect_csg(&self, i: usize, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        self.csgs.get(i)?.intersect(i as u32, ray, t_max, s)
    }
}

/// Boxes (and, for schemes that want them, extents) of the primitives
/// compiled so far: what an accelerator is built from.
pub(crate) struct Built<'n> {
    pub boxes: Vec<PrimBox>,
    pub extents: Vec<Extent>,
    pub normals: &'n [Vec3],
}

impl<'n> Built<'n> {
    pub fn new(normals: &'n [Vec3]) -> Built<'n> {
        Built {
            boxes: Vec::new(),
            extents: Vec::new(),
            normals,
        }
    }

    fn push(&mut self, id: PrimId, bounds: Aabb, along: &dyn Fn(Vec3) -> Extent) {
        self.boxes.push(PrimBox { id, bounds });
        self.extents.extend(self.normals.iter().map(|&n| along(n)));
    }
}

/// `Some(surface)` unless it is `NO_SURFACE`.
pub(crate) fn bound_surface(s: u32) -> Option<SurfaceId> {
    (s != NO_SURFACE).then_some(s)
}
