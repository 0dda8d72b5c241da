//! The surface at a hit: the primitive's point, normals and texture
//! coordinates in its own space, brought to the space of the query through
//! the hit's path of instances, with the surface bound by the nearest node
//! on that path that carries one (Rayshade 8.6: the primitive's own, else
//! its innermost holder's). Texture coordinates cost a few transcendental
//! functions, so they are worked out only when asked for.

use super::hit::{Hit, PathArena, PathStep, SceneHit, SurfacePoint, MAX_NESTING};
use super::instance::InstancePrim;
use super::prim_id::PrimKind;
use super::{bound_surface, Geometry, NO_SURFACE};
use glam::{DAffine3, DVec2, DVec3};

use crate::math::{Ray, Vec3};
use crate::scene::Surface;
use crate::shapes::{interpolate_normal, uv, InsideTest, PrimHit, SurfaceInteraction};
use crate::texture::{TextureHit, TextureList};

impl Geometry {
    /// Point, normals and surface of a hit found along `ray` (in the space
    /// of this geometry), without texture coordinates.
    #[inline]
    pub fn surface(&self, hit: &SceneHit, ray: &Ray) -> SurfacePoint {
        if hit.path.is_empty() {
            return self.flat_surface(&hit.hit, ray);
        }
        self.surface_at(&hit.hit, hit.path.outer_to_inner(), ray, false, hit.time)
    }

    /// `surface` for a hit on a primitive of this geometry itself, the
    /// case of every NFF scene: its point, normals and surface only.
    #[inline(always)]
    fn flat_surface(&self, hit: &Hit, ray: &Ray) -> SurfacePoint {
        match self.classic_surface(hit, ray.at(hit.t)) {
            Some((s, surface)) => point_of(
                s,
                s.point,
                bound_surface(surface),
                hit.csg_entering,
                s.is_smooth(),
            ),
            None => self.surface_at(hit, std::iter::empty(), ray, false, 0.0),
        }
    }

    /// Point, normals and surface binding of a hit on one of the classic
    /// kinds at `p` (no uv); `None` for the other kinds.
    #[inline(always)]
    fn classic_surface(&self, hit: &Hit, p: Vec3) -> Option<(SurfaceInteraction, u32)> {
        let i = hit.prim.index();
        let flat = SurfaceInteraction::flat;
        Some(match hit.prim.kind() {
            PrimKind::Sphere => {
                let (q, n) = self.spheres[i].surface(p);
                (flat(q, n), self.sphere_surface[i])
            }
            PrimKind::Triangle => (
                flat(p, self.triangles[i].normal()),
                self.triangle_surface[i],
            ),
            PrimKind::MollerTriangle => (
                flat(p, self.moller_triangles[i].normal()),
                self.triangle_surface[i],
            ),
            PrimKind::SnyderBarrTriangle => (
                flat(p, self.snyder_barr_triangles[i].normal()),
                self.triangle_surface[i],
            ),
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                let n = match hit.prim.kind() {
                    PrimKind::MollerPatch => self.moller_patches[i].normal(),
                    PrimKind::SnyderBarrPatch => self.snyder_barr_patches[i].normal(),
                    _ => self.patches[i].normal(),
                };
                let shading = interpolate_normal(&self.patch_normals[i], hit.beta, hit.gamma);
                let mut s = flat(p, n);
                if shading != Vec3::ZERO {
                    s.shading_normal = shading;
                }
                (s, self.patch_surface[i])
            }
            PrimKind::Cone => (flat(p, self.cones[i].normal(p)), self.cone_surface[i]),
            PrimKind::Polygon => (flat(p, self.polygons[i].normal), self.polygon_surface[i]),
            PrimKind::Polyhedron => (
                flat(
                    p,
                    self.polyhedra[i].normal(hit.face, &self.polyhedron_planes),
                ),
                self.polyhedron_surface[i],
            ),
            PrimKind::Simple | PrimKind::Instance | PrimKind::Csg => return None,
        })
    }

    /// Rayshade's uv (11.2) of a hit on a classic kind, and its directions.
    fn classic_uv(&self, hit: &Hit, s: &mut SurfaceInteraction) {
        let i = hit.prim.index();
        let b = [1.0 - hit.beta - hit.gamma, hit.beta, hit.gamma];
        match hit.prim.kind() {
            PrimKind::Sphere => {
                let sphere = &self.spheres[i];
                (s.uv, s.dpdu, s.dpdv) = uv::sphere_uv(sphere.center, sphere.radius, s.point);
            }
            // Rayshade's barycentric rule, or a triangleuv's own corners.
            PrimKind::Triangle | PrimKind::MollerTriangle | PrimKind::SnyderBarrTriangle => {
                s.uv = uv::triangle_uv(b[0], b[1], b[2]);
            }
            PrimKind::PatchTriangle | PrimKind::MollerPatch | PrimKind::SnyderBarrPatch => {
                s.uv = match self.patch_uvs.get(i) {
                    Some(Some(corners)) => uv::interpolated_uv(b, *corners),
                    _ => uv::triangle_uv(b[0], b[1], b[2]),
                };
            }
            PrimKind::Cone => (s.uv, s.dpdu, s.dpdv) = self.cones[i].uv(s.point),
            PrimKind::Polygon => {
                s.uv = uv::polygon_uv(s.point);
                (s.dpdu, s.dpdv) = (Vec3::X, Vec3::Y);
            }
            _ => {}
        }
    }

    /// As `surface`, with the primitive's uv and its directions.
    pub fn surface_with_uv(&self, hit: &SceneHit, ray: &Ray) -> SurfacePoint {
        self.surface_at(&hit.hit, hit.path.outer_to_inner(), ray, true, hit.time)
    }

    /// Whether some texture applies to a hit: an instance on its path
    /// carries one. Cheap (no ray is moved), so that `textured_surface`,
    /// which copies the surface, is called only for hits it changes.
    pub fn textures_on_path(&self, hit: &SceneHit) -> bool {
        let mut geometry = self;
        for step in hit.path.outer_to_inner() {
            match step.csg_operand() {
                None => {
                    let Some(instance) = geometry.instances.get(step.index()) else {
                        return false;
                    };
                    if instance.textures().is_some() {
                        return true;
                    }
                    geometry = &instance.object().geometry;
                }
                Some(b) => {
                    let Some(csg) = geometry.csgs.get(step.index()) else {
                        return false;
                    };
                    geometry = &csg.operand(b).geometry;
                }
            }
        }
        false
    }

    /// As `surface_with_uv`, with the textures on the hit's path applied
    /// (13.2): the surface bound to the hit (from `surfaces`, else
    /// `default`) is copied and each instance's textures change it and the
    /// shading normal, from the primitive outwards, each with the point in
    /// its holder's space. The flag says whether the primitive's own
    /// shading normal differs from its geometric one (before textures).
    /// `gloss` gives a gloss texture its point, asked once per gloss
    /// texture applied (it may draw random numbers).
    pub fn textured_surface(
        &self,
        hit: &SceneHit,
        ray: &Ray,
        surfaces: &[Surface],
        default: &Surface,
        gloss: &mut dyn FnMut() -> (f32, f32),
    ) -> (SurfacePoint, Surface, bool) {
        let leaf = self.descend(&hit.hit, hit.path.outer_to_inner(), ray, hit.time);
        // Most hits of a textured scene have no texture on their path (the
        // glass in `glass.ray`, every shadow crossing of it) and few
        // textures read uv: its transcendentals are paid only for those.
        let lists = || leaf.frames.inner_to_outer().filter_map(|i| i.textures());
        let textured = lists().next().is_some();
        let want_uv = lists().any(TextureList::reads_uv);
        let (mut s, surface) = leaf
            .geometry
            .leaf_surface(&hit.hit, &leaf.ray, leaf.t, want_uv);
        let smooth = s.is_smooth();
        // Textures see the normal already turned to face the ray, as in
        // Rayshade (its sign is the same in every space); it is turned
        // back to the outward side for the caller.
        let side = if leaf.ray.dir.dot(s.geometric_normal) < 0.0 {
            1.0
        } else {
            -1.0
        };
        s.shading_normal *= side;
        let object_point = s.point;
        let bound = bound_surface(surface).or(leaf.bound);
        let mut surf = bound
            .and_then(|id| surfaces.get(id as usize))
            .unwrap_or(default)
            .clone();
        if !textured {
            for instance in leaf.frames.inner_to_outer() {
                s = instance.surface_to_outer(&s, hit.time);
            }
            s.shading_normal *= side;
            return (
                point_of(s, object_point, bound, hit.hit.csg_entering, smooth),
                surf,
                smooth,
            );
        }
        let wide = |v: Vec3| DVec3::new(v.x as f64, v.y as f64, v.z as f64);
        let mut th = TextureHit {
            point: wide(s.point),
            normal: wide(s.shading_normal),
            uv: DVec2::new(s.uv.x as f64, s.uv.y as f64),
            dpdu: wide(s.dpdu),
            dpdv: wide(s.dpdv),
            ray_origin: wide(leaf.ray.origin),
            ray_dir: wide(leaf.ray.dir),
            prim_to_model: DAffine3::IDENTITY,
        };
        for instance in leaf.frames.inner_to_outer() {
            s = instance.surface_to_outer(&s, hit.time);
            th.prim_to_model = instance.transform_at(hit.time) * th.prim_to_model;
            if let Some(list) = instance.textures() {
                th.point = wide(s.point);
                th.normal = wide(s.shading_normal);
                th.dpdu = wide(s.dpdu);
                th.dpdv = wide(s.dpdv);
                let mut gloss_point = || {
                    let (x, y) = gloss();
                    DVec2::new(x as f64, y as f64)
                };
                list.apply(&mut th, &mut surf, &mut gloss_point);
                s.shading_normal = th.normal.as_vec3();
            }
        }
        s.shading_normal *= side;
        (
            point_of(s, object_point, bound, hit.hit.csg_entering, smooth),
            surf,
            smooth,
        )
    }

    /// The surface of a hit whose path has the steps `path` (outermost
    /// first).
    fn surface_at(
        &self,
        hit: &Hit,
        mut path: impl Iterator<Item = PathStep>,
        ray: &Ray,
        want_uv: bool,
        time: f32,
    ) -> SurfacePoint {
        let Some(outermost) = path.next() else {
            let (s, surface) = self.leaf_surface(hit, ray, hit.t, want_uv);
            return point_of(
                s,
                s.point,
                bound_surface(surface),
                hit.csg_entering,
                s.is_smooth(),
            );
        };
        let leaf = self.descend(hit, std::iter::once(outermost).chain(path), ray, time);
        let (geometry, ray, t, bound, frames) =
            (leaf.geometry, leaf.ray, leaf.t, leaf.bound, leaf.frames);
        let (s, surface) = geometry.leaf_surface(hit, &ray, t, want_uv);
        let (object_point, smooth) = (s.point, s.is_smooth());
        let mut s = s;
        // Back out, innermost first.
        for instance in frames.inner_to_outer() {
            s = instance.surface_to_outer(&s, time);
        }
        point_of(
            s,
            object_point,
            bound_surface(surface).or(bound),
            hit.csg_entering,
            smooth,
        )
    }

    /// Follows a hit's path down to the geometry of its primitive, moving
    /// the ray (of time `time`) and the hit's distance into each level.
    fn descend<'g>(
        &'g self,
        hit: &Hit,
        path: impl Iterator<Item = PathStep>,
        ray: &Ray,
        time: f32,
    ) -> Leaf<'g> {
        let mut leaf = Leaf {
            geometry: self,
            ray: *ray,
            t: hit.t,
            bound: None,
            frames: Frames::default(),
        };
        for step in path {
            let geometry = leaf.geometry;
            match step.csg_operand() {
                None => {
                    let Some(instance) = geometry.instances.get(step.index()) else {
                        break;
                    };
                    leaf.bound = bound_surface(instance.surface()).or(leaf.bound);
                    if let Some((inner, scale)) = instance.ray_to_object(&leaf.ray, time) {
                        leaf.ray = inner;
                        leaf.t *= scale;
                    }
                    leaf.frames.push(instance);
                    leaf.geometry = &instance.object().geometry;
                }
                Some(b) => {
                    let Some(csg) = geometry.csgs.get(step.index()) else {
                        break;
                    };
                    leaf.bound = bound_surface(csg.surface()).or(leaf.bound);
                    leaf.geometry = &csg.operand(b).geometry;
                }
            }
        }
        leaf
    }

    /// Whether `ray` enters the solid of the primitive it hit (for CSG,
    /// Rayshade 11.4): spheres and boxes ask whether the ray starts outside
    /// them, every other primitive answers by the sign of the direction
    /// against its geometric normal (a sign no transform changes).
    pub(crate) fn enters(&self, hit: &Hit, ray: &Ray, paths: &PathArena, time: f32) -> bool {
        if let Some(e) = hit.csg_entering {
            return e;
        }
        let leaf = self.descend(hit, paths.outer_to_inner(hit.path), ray, time);
        let g = leaf.geometry;
        let i = hit.prim.index();
        match hit.prim.kind() {
            PrimKind::Sphere => {
                let sphere = &g.spheres[i];
                return (leaf.ray.origin - sphere.center).length_squared()
                    >= sphere.radius * sphere.radius;
            }
            PrimKind::Simple => {
                if let Some(p) = hit.prim.simple_kind().and_then(|k| g.simple.get(k, i)) {
                    if p.inside_test() == InsideTest::Point {
                        return !p.contains(leaf.ray.origin);
                    }
                }
            }
            _ => {}
        }
        let (s, _) = g.leaf_surface(hit, &leaf.ray, leaf.t, false);
        leaf.ray.dir.dot(s.geometric_normal) < 0.0
    }

    /// The surface of the hit primitive in this geometry's own space, and
    /// its own surface binding; `t` is the hit's distance along `ray`.
    fn leaf_surface(
        &self,
        hit: &Hit,
        ray: &Ray,
        t: f32,
        want_uv: bool,
    ) -> (SurfaceInteraction, u32) {
        let i = hit.prim.index();
        let p = ray.at(t);
        if let Some((mut s, surface)) = self.classic_surface(hit, p) {
            if want_uv {
                self.classic_uv(hit, &mut s);
            }
            return (s, surface);
        }
        let flat = SurfaceInteraction::flat;
        match hit.prim.kind() {
            PrimKind::Simple => {
                let prim = hit
                    .prim
                    .simple_kind()
                    .and_then(|k| self.simple.get(k, i).map(|p| (k, p)));
                match prim {
                    Some((kind, prim)) => {
                        let h = PrimHit {
                            t,
                            u: hit.beta,
                            v: hit.gamma,
                            face: hit.face,
                        };
                        let surface = self.simple_surface[kind as usize]
                            .get(i)
                            .copied()
                            .unwrap_or(NO_SURFACE);
                        let s = if want_uv {
                            prim.surface(ray, &h)
                        } else {
                            prim.surface_without_uv(ray, &h)
                        };
                        (s, surface)
                    }
                    None => (flat(p, -ray.dir), NO_SURFACE),
                }
            }
            // A hit names its innermost primitive, never an instance or a
            // CSG operation; answer something sane all the same.
            _ => (flat(p, -ray.dir), NO_SURFACE),
        }
    }
}

fn point_of(
    s: SurfaceInteraction,
    object_point: Vec3,
    surface: Option<u32>,
    csg_entering: Option<bool>,
    smooth: bool,
) -> SurfacePoint {
    SurfacePoint {
        smooth,
        point: s.point,
        geometric_normal: s.geometric_normal,
        shading_normal: s.shading_normal,
        surface,
        material: surface.unwrap_or(0),
        uv: s.uv,
        dpdu: s.dpdu,
        dpdv: s.dpdv,
        object_point,
        csg_entering,
    }
}

/// Where `descend` arrives: the primitive's geometry, the ray and distance
/// in its space, the surface bound on the way, and the instances passed.
struct Leaf<'g> {
    geometry: &'g Geometry,
    ray: Ray,
    t: f32,
    bound: Option<u32>,
    frames: Frames<'g>,
}

/// The instances on a hit's path, outermost first, kept in place: a path
/// holds at most `MAX_NESTING` steps, and a heap list here cost a
/// `malloc` and a `free` per CSG crossing and per shaded hit.
#[derive(Default)]
struct Frames<'g> {
    len: usize,
    at: [Option<&'g InstancePrim>; MAX_NESTING],
}

impl<'g> Frames<'g> {
    fn push(&mut self, instance: &'g InstancePrim) {
        // `descend` takes at most `MAX_NESTING` steps.
        if let Some(slot) = self.at.get_mut(self.len) {
            *slot = Some(instance);
            self.len += 1;
        }
    }

    /// Innermost first.
    fn inner_to_outer(&self) -> impl Iterator<Item = &'g InstancePrim> + '_ {
        self.at[..self.len].iter().rev().flatten().copied()
    }
}
