//! The scene's shapes compiled for intersection. Each kind of primitive is
//! kept in its own dense array (a sphere costs 24 bytes with its material,
//! a triangle 44 to 52), and accelerators refer to primitives by `PrimId`:
//! the kind in the top 4 bits, the index in the rest. Polygons become
//! triangles by ear clipping, or crossing-test polygons (`PolygonMode`);
//! patches become triangles with vertex normals; polyhedra become ranges of
//! a shared plane pool.
//!
//! Triangles are prepared for one of three tests (`TriangleTest`), chosen
//! here, once, for the whole scene: each test has its own array and its own
//! `PrimKind`, so the choice costs nothing per ray beyond the `match` on the
//! kind that every test already goes through.

use std::fmt;
use std::str::FromStr;

use crate::math::{Aabb, Ray, Vec3};
use crate::scene::Scene;
use crate::shapes::{
    interpolate_normal, triangle_bounds, Cone, Extent, FlatPolygon, MollerTriangle, Plane,
    PlaneSet, Polygon, Shape, SnyderBarrTriangle, Sphere, Triangle,
};
use crate::stats::Counters;

/// How NFF polygons with more than three vertices are intersected.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PolygonMode {
    /// Ear-clipped into triangles at load (measured faster; see
    /// docs/performance.md).
    #[default]
    Triangulate,
    /// One primitive per polygon: plane test then 2D crossing test.
    Crossing,
}

impl PolygonMode {
    pub fn name(self) -> &'static str {
        match self {
            PolygonMode::Triangulate => "triangulate",
            PolygonMode::Crossing => "crossing",
        }
    }
}

/// Polygons with more vertices than this are never triangulated.
pub const MAX_EAR_CLIPPED: usize = 1024;

/// Which ray/triangle test every triangle (polygon pieces and patches) is
/// prepared for. All three return the same distance and barycentric
/// coordinates up to rounding.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TriangleTest {
    /// Badouel (Graphics Gems, 1990): plane, then 2D barycentrics in the
    /// projection that drops the dominant normal axis.
    #[default]
    Badouel,
    /// Möller–Trumbore (1997): Cramer's rule on the edges, no plane stored.
    Moller,
    /// Snyder–Barr (1987): plane, then 3D barycentrics from cross products.
    SnyderBarr,
}

impl TriangleTest {
    pub const ALL: [TriangleTest; 3] = [
        TriangleTest::Badouel,
        TriangleTest::Moller,
        TriangleTest::SnyderBarr,
    ];

    pub fn name(self) -> &'static str {
        match self {
            TriangleTest::Badouel => "badouel",
            TriangleTest::Moller => "moller",
            TriangleTest::SnyderBarr => "snyder-barr",
        }
    }
}

impl fmt::Display for TriangleTest {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TriangleTest {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<TriangleTest> {
        TriangleTest::ALL
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or_else(|| {
                crate::Error::Invalid(format!(
                    "unknown triangle test '{s}' (expected badouel, moller or snyder-barr)"
                ))
            })
    }
}

/// How shapes are compiled. A bare `PolygonMode` converts into one with the
/// default triangle test, so `Geometry::compile(&scene, PolygonMode::...)`
/// keeps working.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CompileOptions {
    pub polygons: PolygonMode,
    pub triangle_test: TriangleTest,
}

impl From<PolygonMode> for CompileOptions {
    fn from(polygons: PolygonMode) -> CompileOptions {
        CompileOptions {
            polygons,
            ..CompileOptions::default()
        }
    }
}

impl From<TriangleTest> for CompileOptions {
    fn from(triangle_test: TriangleTest) -> CompileOptions {
        CompileOptions {
            triangle_test,
            ..CompileOptions::default()
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PrimKind {
    Sphere = 0,
    /// A flat triangle prepared for Badouel's test.
    Triangle = 1,
    /// A smooth-shaded triangle prepared for Badouel's test.
    PatchTriangle = 2,
    Cone = 3,
    Polygon = 4,
    MollerTriangle = 5,
    MollerPatch = 6,
    SnyderBarrTriangle = 7,
    SnyderBarrPatch = 8,
    Polyhedron = 9,
}

/// A primitive's kind and its index in that kind's array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PrimId(u32);

impl PrimId {
    const SHIFT: u32 = 28;
    pub const MAX_INDEX: u32 = (1 << Self::SHIFT) - 1;

    #[inline]
    pub fn new(kind: PrimKind, index: u32) -> PrimId {
        debug_assert!(index <= Self::MAX_INDEX);
        PrimId(((kind as u32) << Self::SHIFT) | index)
    }

    #[inline]
    pub fn kind(self) -> PrimKind {
        match self.0 >> Self::SHIFT {
            0 => PrimKind::Sphere,
            1 => PrimKind::Triangle,
            2 => PrimKind::PatchTriangle,
            3 => PrimKind::Cone,
            4 => PrimKind::Polygon,
            5 => PrimKind::MollerTriangle,
            6 => PrimKind::MollerPatch,
            7 => PrimKind::SnyderBarrTriangle,
            8 => PrimKind::SnyderBarrPatch,
            _ => PrimKind::Polyhedron,
        }
    }

    #[inline]
    pub fn index(self) -> usize {
        (self.0 & Self::MAX_INDEX) as usize
    }
}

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

/// The nearest intersection found so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub t: f32,
    pub prim: PrimId,
    /// Barycentric coordinates of the second and third vertex (triangles).
    pub beta: f32,
    pub gamma: f32,
    /// Which face was hit: a polyhedron's plane index; 0 for the others.
    pub face: u32,
}

/// What shading needs to know about a hit.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    pub point: Vec3,
    /// Front-side (outward) normal of the surface itself.
    pub geometric_normal: Vec3,
    /// Normal for lighting: the interpolated one on patches, else geometric.
    pub shading_normal: Vec3,
    pub material: u32,
}

#[derive(Clone, Debug, Default)]
pub struct Geometry {
    options: CompileOptions,
    spheres: Vec<Sphere>,
    sphere_material: Vec<u32>,
    /// Flat triangles, in the array of the selected test (the other two stay
    /// empty); `triangle_material` is indexed alike whichever it is.
    triangles: Vec<Triangle>,
    moller_triangles: Vec<MollerTriangle>,
    snyder_barr_triangles: Vec<SnyderBarrTriangle>,
    triangle_material: Vec<u32>,
    /// Patch triangles, likewise.
    patches: Vec<Triangle>,
    moller_patches: Vec<MollerTriangle>,
    snyder_barr_patches: Vec<SnyderBarrTriangle>,
    patch_normals: Vec<[Vec3; 3]>,
    patch_material: Vec<u32>,
    cones: Vec<Cone>,
    cone_material: Vec<u32>,
    polygons: Vec<FlatPolygon>,
    polygon_points: Vec<[f32; 2]>,
    polygon_material: Vec<u32>,
    polyhedra: Vec<PlaneSet>,
    polyhedron_planes: Vec<Plane>,
    polyhedron_material: Vec<u32>,
}

impl Geometry {
    /// Compiles the scene's objects, returning the geometry and the boxes of
    /// its primitives for the accelerator build.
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
        let options = options.into();
        let mut g = Geometry {
            options,
            ..Geometry::default()
        };
        let mut boxes = Vec::with_capacity(scene.objects.len());
        let mut extents = Vec::with_capacity(scene.objects.len() * normals.len());
        let mut along = |f: &dyn Fn(Vec3) -> Extent| extents.extend(normals.iter().map(|&n| f(n)));
        for object in &scene.objects {
            let m = object.material;
            match &object.shape {
                Shape::Sphere(s) => {
                    boxes.push(PrimBox {
                        id: PrimId::new(PrimKind::Sphere, g.spheres.len() as u32),
                        bounds: s.bounds(),
                    });
                    along(&|n| s.extent_along(n));
                    g.spheres.push(*s);
                    g.sphere_material.push(m);
                }
                Shape::Cone(c) => {
                    boxes.push(PrimBox {
                        id: PrimId::new(PrimKind::Cone, g.cones.len() as u32),
                        bounds: c.bounds(),
                    });
                    along(&|n| c.extent_along(n));
                    g.cones.push(*c);
                    g.cone_material.push(m);
                }
                Shape::Polygon(p) => {
                    let v = &p.vertices;
                    // Ear clipping is quadratic in the vertex count: huge
                    // outlines get the crossing test whatever the mode.
                    let crossing =
                        options.polygons == PolygonMode::Crossing || v.len() > MAX_EAR_CLIPPED;
                    if crossing && v.len() > 3 {
                        boxes.push(PrimBox {
                            id: PrimId::new(PrimKind::Polygon, g.polygons.len() as u32),
                            bounds: p.bounds(),
                        });
                        along(&|n| p.extent_along(n));
                        g.polygons.push(FlatPolygon::new(v, &mut g.polygon_points));
                        g.polygon_material.push(m);
                        continue;
                    }
                    let normal = Polygon::corner_normal(v);
                    for [i, j, k] in Polygon::triangulate(v) {
                        let corners = [i, j, k].map(|n| v[n as usize]);
                        if let Some(b) = g.add_triangle(corners, normal, None, m) {
                            boxes.push(b);
                            along(&|n| Extent::of_points(&corners, n));
                        }
                    }
                }
                Shape::Patch(p) => {
                    let v = &p.vertices;
                    let normal = Polygon::corner_normal(v);
                    for [i, j, k] in Polygon::triangulate(v) {
                        let corners = [i, j, k].map(|n| v[n as usize]);
                        let normals = [i, j, k].map(|n| p.normals[n as usize]);
                        if let Some(b) = g.add_triangle(corners, normal, Some(normals), m) {
                            boxes.push(b);
                            along(&|n| Extent::of_points(&corners, n));
                        }
                    }
                }
                Shape::Polyhedron(p) => {
                    boxes.push(PrimBox {
                        id: PrimId::new(PrimKind::Polyhedron, g.polyhedra.len() as u32),
                        bounds: p.bounds(),
                    });
                    along(&|n| object.shape.extent_along(n));
                    g.polyhedra.push(PlaneSet::new(p, &mut g.polyhedron_planes));
                    g.polyhedron_material.push(m);
                }
            }
        }
        (g, boxes, extents)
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
        material: u32,
    ) -> Option<PrimBox> {
        let badouel = Triangle::with_normal(a, b, c, normal)?;
        let front = badouel.normal();
        let flat = shading.is_none();
        let index = if flat {
            self.triangle_material.len()
        } else {
            self.patch_material.len()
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
            None => self.triangle_material.push(material),
            Some(normals) => {
                self.patch_normals.push(normals);
                self.patch_material.push(material);
            }
        }
        Some(PrimBox {
            id: PrimId::new(kind, index),
            bounds: triangle_bounds(a, b, c),
        })
    }

    /// The options the geometry was compiled with.
    pub fn options(&self) -> CompileOptions {
        self.options
    }

    /// Number of compiled primitives of all kinds.
    pub fn len(&self) -> usize {
        self.spheres.len()
            + self.triangle_material.len()
            + self.patch_material.len()
            + self.cones.len()
            + self.polygons.len()
            + self.polyhedra.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A dense index of the primitive among all kinds, `0..len()`: the
    /// slot of its ray-id mailbox.
    #[inline(always)]
    pub fn slot(&self, id: PrimId) -> usize {
        // Flat and patch triangles live in the array of one test only, so
        // their material tables give their counts.
        let spheres = self.spheres.len();
        let triangles = spheres + self.triangle_material.len();
        let patches = triangles + self.patch_material.len();
        let cones = patches + self.cones.len();
        let polygons = cones + self.polygons.len();
        let before = match id.kind() {
            PrimKind::Sphere => 0,
            PrimKind::Triangle | PrimKind::MollerTriangle | PrimKind::SnyderBarrTriangle => spheres,
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                triangles
            }
            PrimKind::Cone => patches,
            PrimKind::Polygon => cones,
            PrimKind::Polyhedron => polygons,
        };
        before + id.index()
    }

    /// The material index of a primitive (0 for an id not in this geometry).
    #[inline]
    pub fn material(&self, id: PrimId) -> u32 {
        let i = id.index();
        let table = match id.kind() {
            PrimKind::Sphere => &self.sphere_material,
            PrimKind::Triangle | PrimKind::MollerTriangle | PrimKind::SnyderBarrTriangle => {
                &self.triangle_material
            }
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                &self.patch_material
            }
            PrimKind::Cone => &self.cone_material,
            PrimKind::Polygon => &self.polygon_material,
            PrimKind::Polyhedron => &self.polyhedron_material,
        };
        table.get(i).copied().unwrap_or(0)
    }

    /// Bytes held by the compiled primitives (for memory reports).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.spheres.capacity() * size_of::<Sphere>()
            + (self.triangles.capacity() + self.patches.capacity()) * size_of::<Triangle>()
            + (self.moller_triangles.capacity() + self.moller_patches.capacity())
                * size_of::<MollerTriangle>()
            + (self.snyder_barr_triangles.capacity() + self.snyder_barr_patches.capacity())
                * size_of::<SnyderBarrTriangle>()
            + self.patch_normals.capacity() * size_of::<[Vec3; 3]>()
            + self.cones.capacity() * size_of::<Cone>()
            + self.polygons.capacity() * size_of::<FlatPolygon>()
            + self.polygon_points.capacity() * size_of::<[f32; 2]>()
            + self.polyhedra.capacity() * size_of::<PlaneSet>()
            + self.polyhedron_planes.capacity() * size_of::<Plane>()
            + (self.sphere_material.capacity()
                + self.triangle_material.capacity()
                + self.patch_material.capacity()
                + self.cone_material.capacity()
                + self.polygon_material.capacity()
                + self.polyhedron_material.capacity())
                * size_of::<u32>()
    }

    /// Tests one primitive against the ray, counting the test.
    #[inline(always)]
    pub fn intersect(&self, id: PrimId, ray: &Ray, t_max: f32, c: &mut Counters) -> Option<Hit> {
        let i = id.index();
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
        Some(Hit {
            t: found.0,
            prim: id,
            beta: found.1,
            gamma: found.2,
            face: found.3,
        })
    }

    /// Point, normals and material of a hit found along `ray`.
    pub fn surface(&self, hit: &Hit, ray: &Ray) -> SurfacePoint {
        let i = hit.prim.index();
        let p = ray.at(hit.t);
        let (point, geometric_normal, shading_normal, material) = match hit.prim.kind() {
            PrimKind::Sphere => {
                let (q, n) = self.spheres[i].surface(p);
                (q, n, n, self.sphere_material[i])
            }
            PrimKind::Triangle => {
                let n = self.triangles[i].normal();
                (p, n, n, self.triangle_material[i])
            }
            PrimKind::MollerTriangle => {
                let n = self.moller_triangles[i].normal();
                (p, n, n, self.triangle_material[i])
            }
            PrimKind::SnyderBarrTriangle => {
                let n = self.snyder_barr_triangles[i].normal();
                (p, n, n, self.triangle_material[i])
            }
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                let n = match hit.prim.kind() {
                    PrimKind::MollerPatch => self.moller_patches[i].normal(),
                    PrimKind::SnyderBarrPatch => self.snyder_barr_patches[i].normal(),
                    _ => self.patches[i].normal(),
                };
                let s = interpolate_normal(&self.patch_normals[i], hit.beta, hit.gamma);
                let s = if s == Vec3::ZERO { n } else { s };
                (p, n, s, self.patch_material[i])
            }
            PrimKind::Cone => {
                let n = self.cones[i].normal(p);
                (p, n, n, self.cone_material[i])
            }
            PrimKind::Polygon => {
                let n = self.polygons[i].normal;
                (p, n, n, self.polygon_material[i])
            }
            PrimKind::Polyhedron => {
                let n = self.polyhedra[i].normal(hit.face, &self.polyhedron_planes);
                (p, n, n, self.polyhedron_material[i])
            }
        };
        SurfacePoint {
            point,
            geometric_normal,
            shading_normal,
            material,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Object;
    use crate::shapes::{Patch, Polyhedron};

    fn scene_with(shapes: Vec<Shape>) -> Scene {
        Scene {
            objects: shapes
                .into_iter()
                .enumerate()
                .map(|(i, shape)| Object {
                    shape,
                    material: i as u32,
                })
                .collect(),
            ..Scene::default()
        }
    }

    #[test]
    fn prim_id_round_trips_kind_and_index() {
        for kind in [
            PrimKind::Sphere,
            PrimKind::Triangle,
            PrimKind::PatchTriangle,
            PrimKind::Cone,
            PrimKind::Polygon,
            PrimKind::MollerTriangle,
            PrimKind::MollerPatch,
            PrimKind::SnyderBarrTriangle,
            PrimKind::SnyderBarrPatch,
            PrimKind::Polyhedron,
        ] {
            for index in [0, 1, 12345, PrimId::MAX_INDEX] {
                let id = PrimId::new(kind, index);
                assert_eq!((id.kind(), id.index()), (kind, index as usize));
            }
        }
    }

    #[test]
    fn polygons_become_triangles_or_one_crossing_polygon() {
        let square = Shape::Polygon(Polygon::new(vec![
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::Y,
        ]));
        let scene = scene_with(vec![square]);
        let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        assert_eq!((g.triangles.len(), boxes.len()), (2, 2));
        let (g, boxes) = Geometry::compile(&scene, PolygonMode::Crossing);
        assert_eq!((g.polygons.len(), boxes.len()), (1, 1));
    }

    #[test]
    fn huge_polygons_use_the_crossing_test() {
        let n = MAX_EAR_CLIPPED + 1;
        let circle: Vec<Vec3> = (0..n)
            .map(|i| {
                let a = i as f32 * std::f32::consts::TAU / n as f32;
                Vec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        let scene = scene_with(vec![Shape::Polygon(Polygon::new(circle))]);
        let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        assert_eq!(
            (g.polygons.len(), g.triangles.len(), boxes.len()),
            (1, 0, 1)
        );
    }

    #[test]
    fn patch_hit_interpolates_the_shading_normal() {
        let n0 = Vec3::new(-1.0, 0.0, 1.0).normalize();
        let patch = Shape::Patch(Patch::new(
            vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            vec![n0, Vec3::Z, Vec3::Z],
        ));
        let (g, boxes) = Geometry::compile(&scene_with(vec![patch]), PolygonMode::Triangulate);
        let ray = Ray::new(Vec3::new(0.0, 0.0, 1.0), -Vec3::Z);
        let mut c = Counters::default();
        let hit = g
            .intersect(boxes[0].id, &ray, f32::INFINITY, &mut c)
            .unwrap();
        let s = g.surface(&hit, &ray);
        assert_eq!(s.geometric_normal, Vec3::Z);
        assert!((s.shading_normal - n0).length() < 1e-5);
        assert_eq!((c.triangle_tests, c.triangle_hits), (1, 1));
    }

    #[test]
    fn slots_number_every_primitive_once_and_materials_follow() {
        let scene = scene_with(vec![
            Shape::Polygon(Polygon::new(vec![
                Vec3::ZERO,
                Vec3::X,
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::Y,
            ])),
            Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)),
            Shape::Patch(Patch::new(
                vec![Vec3::ZERO, Vec3::X, Vec3::Y],
                vec![Vec3::Z; 3],
            )),
            Shape::Sphere(Sphere::new(Vec3::X, 1.0, false)),
            Shape::Polyhedron(
                crate::shapes::Polyhedron::new(
                    &[Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z]
                        .map(|n| crate::shapes::Plane::new(n, 1.0)),
                )
                .unwrap(),
            ),
        ]);
        for test in TriangleTest::ALL {
            let (g, boxes) = Geometry::compile(&scene, test);
            let mut slots: Vec<usize> = boxes.iter().map(|b| g.slot(b.id)).collect();
            slots.sort_unstable();
            assert_eq!(slots, (0..g.len()).collect::<Vec<_>>(), "{test:?}");
            let materials: Vec<u32> = boxes.iter().map(|b| g.material(b.id)).collect();
            assert_eq!(materials, [0, 0, 1, 2, 3, 4], "{test:?}");
        }
    }

    #[test]
    fn materials_follow_their_primitives() {
        let scene = scene_with(vec![
            Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0, false)),
            Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, 5.0), 1.0, false)),
        ]);
        let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let ray = Ray::new(Vec3::ZERO, Vec3::Z);
        let hit = g
            .intersect(boxes[1].id, &ray, f32::INFINITY, &mut Counters::default())
            .unwrap();
        assert_eq!(g.surface(&hit, &ray).material, 1);
    }

    fn with_test(triangle_test: TriangleTest) -> CompileOptions {
        CompileOptions {
            triangle_test,
            ..CompileOptions::default()
        }
    }

    #[test]
    fn each_triangle_test_has_its_own_kinds_and_the_same_boxes() {
        let scene = scene_with(vec![
            Shape::Polygon(Polygon::new(vec![
                Vec3::ZERO,
                Vec3::X,
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::Y,
            ])),
            Shape::Patch(Patch::new(
                vec![Vec3::Z, Vec3::new(1.0, 0.0, 1.0), Vec3::new(0.0, 1.0, 1.0)],
                vec![Vec3::Z; 3],
            )),
        ]);
        let kinds = |test| {
            let (g, boxes) = Geometry::compile(&scene, with_test(test));
            assert_eq!((g.len(), g.options().triangle_test), (3, test));
            let bounds: Vec<_> = boxes.iter().map(|b| b.bounds).collect();
            (
                boxes.iter().map(|b| b.id.kind()).collect::<Vec<_>>(),
                bounds,
            )
        };
        let (badouel, bounds) = kinds(TriangleTest::Badouel);
        assert_eq!(
            badouel,
            [
                PrimKind::Triangle,
                PrimKind::Triangle,
                PrimKind::PatchTriangle
            ]
        );
        let (moller, moller_bounds) = kinds(TriangleTest::Moller);
        assert_eq!(
            moller,
            [
                PrimKind::MollerTriangle,
                PrimKind::MollerTriangle,
                PrimKind::MollerPatch
            ]
        );
        let (snyder_barr, snyder_barr_bounds) = kinds(TriangleTest::SnyderBarr);
        assert_eq!(
            snyder_barr,
            [
                PrimKind::SnyderBarrTriangle,
                PrimKind::SnyderBarrTriangle,
                PrimKind::SnyderBarrPatch
            ]
        );
        assert_eq!((&moller_bounds, &snyder_barr_bounds), (&bounds, &bounds));
        // A bare polygon mode still compiles, with Badouel's test.
        let (g, _) = Geometry::compile(&scene, PolygonMode::Crossing);
        assert_eq!(g.options().triangle_test, TriangleTest::Badouel);
    }

    #[test]
    fn every_test_hits_and_shades_a_patch_the_same() {
        let n0 = Vec3::new(-1.0, 0.0, 1.0).normalize();
        let patch = Shape::Patch(Patch::new(
            vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            vec![n0, Vec3::Z, Vec3::Z],
        ));
        let flat = Shape::Polygon(Polygon::new(vec![
            Vec3::new(0.0, 0.0, -1.0),
            Vec3::new(0.0, 1.0, -1.0),
            Vec3::new(1.0, 0.0, -1.0),
        ]));
        let scene = scene_with(vec![patch, flat]);
        let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
        for test in TriangleTest::ALL {
            let (g, boxes) = Geometry::compile(&scene, with_test(test));
            let mut c = Counters::default();
            let hit = g
                .intersect(boxes[0].id, &ray, f32::INFINITY, &mut c)
                .unwrap();
            assert!((hit.t - 1.0).abs() < 1e-6, "{test}");
            assert!((hit.beta - 0.25).abs() < 1e-6 && (hit.gamma - 0.25).abs() < 1e-6);
            let s = g.surface(&hit, &ray);
            assert_eq!((s.geometric_normal, s.material), (Vec3::Z, 0), "{test}");
            let want = (n0 * 0.5 + Vec3::Z * 0.5).normalize();
            assert!((s.shading_normal - want).length() < 1e-5, "{test}");
            // The flat triangle below faces down, as wound.
            let hit = g
                .intersect(boxes[1].id, &ray, f32::INFINITY, &mut c)
                .unwrap();
            let s = g.surface(&hit, &ray);
            assert_eq!((s.geometric_normal, s.material), (-Vec3::Z, 1), "{test}");
            assert_eq!((c.triangle_tests, c.triangle_hits), (2, 2), "{test}");
        }
    }

    #[test]
    fn triangle_tests_parse_by_name() {
        for test in TriangleTest::ALL {
            assert_eq!(test.name().parse::<TriangleTest>().unwrap(), test);
        }
        assert!("moeller".parse::<TriangleTest>().is_err());
        assert_eq!(TriangleTest::default(), TriangleTest::Badouel);
    }

    #[test]
    fn polyhedra_compile_to_plane_ranges_with_counted_tests_and_face_normals() {
        let cube = Polyhedron::cuboid(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
        let scene = scene_with(vec![
            Shape::Polyhedron(cube.clone()),
            Shape::Sphere(Sphere::new(Vec3::new(5.0, 0.0, 0.0), 1.0, false)),
            Shape::Polyhedron(cube.clone()),
        ]);
        let (g, boxes) = Geometry::compile(&scene, CompileOptions::default());
        assert_eq!(g.len(), 3);
        assert_eq!(g.polyhedron_planes.len(), 12);
        assert_eq!(boxes[2].id, PrimId::new(PrimKind::Polyhedron, 1));
        assert_eq!(boxes[0].bounds, cube.bounds());
        let mut c = Counters::default();
        let from_above = Ray::new(Vec3::new(0.5, 0.5, 4.0), -Vec3::Z);
        let hit = g
            .intersect(boxes[2].id, &from_above, f32::INFINITY, &mut c)
            .unwrap();
        assert_eq!(hit.t, 3.0);
        let s = g.surface(&hit, &from_above);
        assert_eq!((s.geometric_normal, s.shading_normal), (Vec3::Z, Vec3::Z));
        assert_eq!(s.material, 2);
        // From inside: the far face, its normal pointing out.
        let inside = Ray::new(Vec3::ZERO, -Vec3::Y);
        let hit = g
            .intersect(boxes[0].id, &inside, f32::INFINITY, &mut c)
            .unwrap();
        assert_eq!(g.surface(&hit, &inside).geometric_normal, -Vec3::Y);
        let past = Ray::new(Vec3::new(3.0, 3.0, 3.0), Vec3::X);
        assert!(g
            .intersect(boxes[0].id, &past, f32::INFINITY, &mut c)
            .is_none());
        assert_eq!((c.polyhedron_tests, c.polyhedron_hits), (3, 2));
        assert_eq!(scene.primitive_counts().polyhedron, 2);
    }
}
