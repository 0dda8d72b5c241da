//! The scene's shapes compiled for intersection. Each kind of primitive is
//! kept in its own dense array (a sphere costs 24 bytes with its material,
//! a triangle 44), and accelerators refer to primitives by `PrimId`: the kind
//! in the top 3 bits, the index in the rest. Polygons become Badouel
//! triangles by ear clipping, or crossing-test polygons (`PolygonMode`);
//! patches become triangles with vertex normals.

use crate::math::{Aabb, Ray, Vec3};
use crate::scene::Scene;
use crate::shapes::{
    interpolate_normal, triangle_bounds, Cone, Extent, FlatPolygon, Polygon, Shape, Sphere,
    Triangle,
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

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PrimKind {
    Sphere = 0,
    Triangle = 1,
    PatchTriangle = 2,
    Cone = 3,
    Polygon = 4,
}

/// A primitive's kind and its index in that kind's array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PrimId(u32);

impl PrimId {
    const SHIFT: u32 = 29;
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
            _ => PrimKind::Polygon,
        }
    }

    #[inline]
    pub fn index(self) -> usize {
        (self.0 & Self::MAX_INDEX) as usize
    }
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
    spheres: Vec<Sphere>,
    sphere_material: Vec<u32>,
    triangles: Vec<Triangle>,
    triangle_material: Vec<u32>,
    patches: Vec<Triangle>,
    patch_normals: Vec<[Vec3; 3]>,
    patch_material: Vec<u32>,
    cones: Vec<Cone>,
    cone_material: Vec<u32>,
    polygons: Vec<FlatPolygon>,
    polygon_points: Vec<[f32; 2]>,
    polygon_material: Vec<u32>,
}

impl Geometry {
    /// Compiles the scene's objects, returning the geometry and the boxes of
    /// its primitives for the accelerator build.
    pub fn compile(scene: &Scene, mode: PolygonMode) -> (Geometry, Vec<PrimBox>) {
        let (g, boxes, _) = Geometry::compile_along(scene, mode, &[]);
        (g, boxes)
    }

    /// As `compile`, and also each primitive's extent along each unit
    /// vector of `normals`, in the order of the boxes: primitive `i` along
    /// `normals[j]` is `extents[i * normals.len() + j]`. Bounding volumes
    /// tighter than boxes (slabs) need them from here: compiled triangles
    /// no longer know their vertices.
    pub fn compile_along(
        scene: &Scene,
        mode: PolygonMode,
        normals: &[Vec3],
    ) -> (Geometry, Vec<PrimBox>, Vec<Extent>) {
        let mut g = Geometry::default();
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
                    let crossing = mode == PolygonMode::Crossing || v.len() > MAX_EAR_CLIPPED;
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
                        let (a, b, c) = (v[i as usize], v[j as usize], v[k as usize]);
                        if let Some(t) = Triangle::with_normal(a, b, c, normal) {
                            boxes.push(PrimBox {
                                id: PrimId::new(PrimKind::Triangle, g.triangles.len() as u32),
                                bounds: triangle_bounds(a, b, c),
                            });
                            along(&|n| Extent::of_points(&[a, b, c], n));
                            g.triangles.push(t);
                            g.triangle_material.push(m);
                        }
                    }
                }
                Shape::Patch(p) => {
                    let v = &p.vertices;
                    let normal = Polygon::corner_normal(v);
                    for [i, j, k] in Polygon::triangulate(v) {
                        let (a, b, c) = (v[i as usize], v[j as usize], v[k as usize]);
                        if let Some(t) = Triangle::with_normal(a, b, c, normal) {
                            boxes.push(PrimBox {
                                id: PrimId::new(PrimKind::PatchTriangle, g.patches.len() as u32),
                                bounds: triangle_bounds(a, b, c),
                            });
                            along(&|n| Extent::of_points(&[a, b, c], n));
                            g.patches.push(t);
                            g.patch_normals
                                .push([i, j, k].map(|n| p.normals[n as usize]));
                            g.patch_material.push(m);
                        }
                    }
                }
            }
        }
        (g, boxes, extents)
    }

    /// Number of compiled primitives of all kinds.
    pub fn len(&self) -> usize {
        self.spheres.len()
            + self.triangles.len()
            + self.patches.len()
            + self.cones.len()
            + self.polygons.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A dense index of the primitive among all kinds, `0..len()`: the
    /// slot of its ray-id mailbox.
    #[inline(always)]
    pub fn slot(&self, id: PrimId) -> usize {
        let before = match id.kind() {
            PrimKind::Sphere => 0,
            PrimKind::Triangle => self.spheres.len(),
            PrimKind::PatchTriangle => self.spheres.len() + self.triangles.len(),
            PrimKind::Cone => self.spheres.len() + self.triangles.len() + self.patches.len(),
            PrimKind::Polygon => {
                self.spheres.len() + self.triangles.len() + self.patches.len() + self.cones.len()
            }
        };
        before + id.index()
    }

    /// The material index of a primitive (0 for an id not in this geometry).
    #[inline]
    pub fn material(&self, id: PrimId) -> u32 {
        let i = id.index();
        let table = match id.kind() {
            PrimKind::Sphere => &self.sphere_material,
            PrimKind::Triangle => &self.triangle_material,
            PrimKind::PatchTriangle => &self.patch_material,
            PrimKind::Cone => &self.cone_material,
            PrimKind::Polygon => &self.polygon_material,
        };
        table.get(i).copied().unwrap_or(0)
    }

    /// Bytes held by the compiled primitives (for memory reports).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.spheres.capacity() * size_of::<Sphere>()
            + self.triangles.capacity() * size_of::<Triangle>()
            + self.patches.capacity() * size_of::<Triangle>()
            + self.patch_normals.capacity() * size_of::<[Vec3; 3]>()
            + self.cones.capacity() * size_of::<Cone>()
            + self.polygons.capacity() * size_of::<FlatPolygon>()
            + self.polygon_points.capacity() * size_of::<[f32; 2]>()
            + (self.sphere_material.capacity()
                + self.triangle_material.capacity()
                + self.patch_material.capacity()
                + self.cone_material.capacity()
                + self.polygon_material.capacity())
                * size_of::<u32>()
    }

    /// Tests one primitive against the ray, counting the test.
    #[inline(always)]
    pub fn intersect(&self, id: PrimId, ray: &Ray, t_max: f32, c: &mut Counters) -> Option<Hit> {
        let i = id.index();
        let found = match id.kind() {
            PrimKind::Sphere => {
                c.sphere_tests += 1;
                let t = self.spheres[i].intersect(ray, t_max)?;
                c.sphere_hits += 1;
                (t, 0.0, 0.0)
            }
            PrimKind::Triangle => {
                c.triangle_tests += 1;
                let h = self.triangles[i].intersect(ray, t_max)?;
                c.triangle_hits += 1;
                h
            }
            PrimKind::PatchTriangle => {
                c.triangle_tests += 1;
                let h = self.patches[i].intersect(ray, t_max)?;
                c.triangle_hits += 1;
                h
            }
            PrimKind::Cone => {
                c.cone_tests += 1;
                let t = self.cones[i].intersect(ray, t_max)?;
                c.cone_hits += 1;
                (t, 0.0, 0.0)
            }
            PrimKind::Polygon => {
                c.polygon_tests += 1;
                let t = self.polygons[i].intersect(ray, t_max, &self.polygon_points)?;
                c.polygon_hits += 1;
                (t, 0.0, 0.0)
            }
        };
        Some(Hit {
            t: found.0,
            prim: id,
            beta: found.1,
            gamma: found.2,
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
            PrimKind::PatchTriangle => {
                let n = self.patches[i].normal();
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
    use crate::shapes::Patch;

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
        ]);
        let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let mut slots: Vec<usize> = boxes.iter().map(|b| g.slot(b.id)).collect();
        slots.sort_unstable();
        assert_eq!(slots, (0..g.len()).collect::<Vec<_>>());
        let materials: Vec<u32> = boxes.iter().map(|b| g.material(b.id)).collect();
        assert_eq!(materials, [0, 0, 1, 2, 3]);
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
}
