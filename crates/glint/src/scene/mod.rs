//! The scene model: plain data that readers and generators produce (through
//! `SceneBuilder`) and the renderer consumes. It knows nothing of
//! rendering: a camera, lights, surfaces, a table of object definitions and
//! the world, a list of nodes (`node.rs`) that may refer to definitions.

mod animation;
mod atmosphere;
mod builder;
mod camera;
mod describe;
mod light;
mod material;
mod node;
mod options;
pub mod primitive_rules;
mod surface;
pub mod texture;
pub mod transform;

pub use animation::FrameError;
pub use atmosphere::{Atmosphere, AtmosphereEffect};
pub(crate) use builder::white_light;
pub use builder::{SceneBuilder, SceneSink, TreeBuilder};
pub use camera::{Camera, CameraOverride, Projection};
pub use describe::describe;
pub use light::{Light, LightKind};
pub use material::Material;
pub use node::{
    Aggregate, AggregateKind, Csg, CsgOp, Instance, Node, ObjectDef, ObjectId, PrimitiveNode,
    SurfaceId,
};
pub use options::{Filter, SceneOptions};
pub use surface::{Surface, EPS};
pub use texture::Texture;
pub use transform::Transform;

use std::collections::BTreeMap;

use rayon::prelude::*;

use crate::math::{Aabb, Color, Vec3};
use crate::shapes::Shape;

/// Whose shading model a scene was written for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShadingRules {
    /// nff.md and the SPD procedure: `Scene::materials`, SPD light
    /// intensity, one-sided opaque surfaces.
    #[default]
    Nff,
    /// Rayshade 10: `Scene::surfaces`, the ambient light, cutoff, media.
    Rayshade,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// A short name for reports (file name or `spd:NAME`).
    pub name: String,
    pub camera: Camera,
    pub background: Color,
    pub lights: Vec<Light>,
    /// Rayshade's global ambient intensity (7.2); NFF scenes keep 1.
    pub ambient: Color,
    pub rules: ShadingRules,
    /// NFF materials, indexed by `SurfaceId` in NFF scenes.
    pub materials: Vec<Material>,
    /// Surfaces, indexed by `SurfaceId` in Rayshade scenes.
    pub surfaces: Vec<Surface>,
    /// Object definitions, indexed by `ObjectId`.
    pub objects: Vec<ObjectDef>,
    /// The top level (Rayshade's World): what is rendered.
    pub world: Vec<Node>,
    pub options: SceneOptions,
    pub atmosphere: Atmosphere,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            name: String::new(),
            camera: Camera::default(),
            background: Color::ZERO,
            lights: Vec::new(),
            ambient: Color::ONE,
            rules: ShadingRules::Nff,
            materials: Vec::new(),
            surfaces: Vec::new(),
            objects: Vec::new(),
            world: Vec::new(),
            options: SceneOptions::default(),
            atmosphere: Atmosphere::default(),
        }
    }
}

/// How many primitives of each kind a scene holds: the fixed keys of the
/// statistics schema, and any other kind by its name.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct PrimitiveCounts {
    pub sphere: u64,
    pub polygon: u64,
    pub patch: u64,
    pub cone: u64,
    pub polyhedron: u64,
    #[serde(flatten)]
    pub others: BTreeMap<String, u64>,
    pub total: u64,
}

impl PrimitiveCounts {
    pub fn add(&mut self, shape: &Shape, n: u64) {
        match shape {
            Shape::Sphere(_) => self.sphere += n,
            Shape::Polygon(_) => self.polygon += n,
            Shape::Patch(_) => self.patch += n,
            Shape::Cone(_) => self.cone += n,
            Shape::Polyhedron(_) => self.polyhedron += n,
            other => *self.others.entry(other.name().to_string()).or_default() += n,
        }
        self.total += n;
    }

    /// Adds `other`'s counts to these.
    fn merge(&mut self, other: PrimitiveCounts) {
        self.sphere += other.sphere;
        self.polygon += other.polygon;
        self.patch += other.patch;
        self.cone += other.cone;
        self.polyhedron += other.polyhedron;
        for (name, n) in other.others {
            *self.others.entry(name).or_default() += n;
        }
        self.total += other.total;
    }
}

/// What a scene tree holds as written: primitives stored (each definition
/// once), and how many instances, CSG operations and aggregates refer to
/// or group them.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct TreeCounts {
    pub primitives: PrimitiveCounts,
    pub instances: u64,
    pub csg: u64,
    pub aggregates: u64,
    pub definitions: u64,
}

impl TreeCounts {
    /// What `tops` and everything under them hold (no definitions).
    fn of<'a>(tops: impl Iterator<Item = &'a Node>) -> TreeCounts {
        let mut c = TreeCounts::default();
        // The stack holds what aggregates and CSG operations contain, not
        // the top nodes (a flat world of millions of primitives would
        // copy a pointer to each first).
        let mut stack: Vec<&Node> = Vec::new();
        for top in tops {
            stack.push(top);
            while let Some(node) = stack.pop() {
                match node {
                    Node::Primitive(p) => c.primitives.add(&p.shape, 1),
                    Node::Aggregate(a) => {
                        c.aggregates += 1;
                        stack.extend(&a.children);
                    }
                    Node::Csg(g) => {
                        c.csg += 1;
                        stack.extend(&g.operands);
                    }
                    Node::Instance(_) => c.instances += 1,
                }
            }
        }
        c
    }

    /// Both counts added up.
    fn merged(mut self, other: TreeCounts) -> TreeCounts {
        self.primitives.merge(other.primitives);
        self.instances += other.instances;
        self.csg += other.csg;
        self.aggregates += other.aggregates;
        self.definitions += other.definitions;
        self
    }
}

impl Scene {
    /// Primitives as stored: each definition counted once, however often it
    /// is instanced.
    pub fn primitive_counts(&self) -> PrimitiveCounts {
        self.tree_counts().primitives
    }

    pub fn tree_counts(&self) -> TreeCounts {
        // A big world is counted over every core, in pieces.
        let mut c = self
            .world
            .par_chunks(1 << 15)
            .map(|chunk| TreeCounts::of(chunk.iter()))
            .reduce(TreeCounts::default, TreeCounts::merged);
        c = c.merged(TreeCounts::of(self.objects.iter().map(|o| &o.root)));
        c.definitions = self.objects.len() as u64;
        c
    }

    /// The box around the world at its start time, instances transformed
    /// (empty for an empty scene; unbounded primitives are left out).
    pub fn bounds(&self) -> Aabb {
        let mut memo = vec![None; self.objects.len()];
        self.world.iter().fold(Aabb::EMPTY, |b, n| {
            b.union(&self.node_bounds(n, &mut memo, 0))
        })
    }

    fn node_bounds(&self, node: &Node, memo: &mut [Option<Aabb>], depth: u32) -> Aabb {
        match node {
            Node::Primitive(p) => {
                let b = p.shape.bounds();
                if crate::shapes::is_unbounded(&b) {
                    Aabb::EMPTY
                } else {
                    b
                }
            }
            Node::Aggregate(a) => a.children.iter().fold(Aabb::EMPTY, |b, n| {
                b.union(&self.node_bounds(n, memo, depth))
            }),
            Node::Csg(g) => {
                let a = self.node_bounds(&g.operands[0], memo, depth);
                let b = self.node_bounds(&g.operands[1], memo, depth);
                match g.op {
                    CsgOp::Union => a.union(&b),
                    CsgOp::Intersection => Aabb::new(a.min.max(b.min), a.max.min(b.max)),
                    CsgOp::Difference => a,
                }
            }
            Node::Instance(i) => {
                let k = i.object.0 as usize;
                // Definitions refer only to earlier ones, so this ends; the
                // depth guard is for hand-built trees.
                let inner = match memo.get(k).copied().flatten() {
                    Some(b) => b,
                    None if depth < 64 => {
                        let b = self
                            .objects
                            .get(k)
                            .map_or(Aabb::EMPTY, |o| self.node_bounds(&o.root, memo, depth + 1));
                        if let Some(m) = memo.get_mut(k) {
                            *m = Some(b);
                        }
                        b
                    }
                    None => Aabb::EMPTY,
                };
                transform_box(&inner, &i.transform.matrix)
            }
        }
    }

    /// The world's primitives in order, aggregates opened (instances and
    /// CSG operations are not primitives of the world and are left out).
    pub fn flat_primitives(&self) -> Vec<&PrimitiveNode> {
        let mut out = Vec::new();
        let mut stack: Vec<&Node> = self.world.iter().rev().collect();
        while let Some(node) = stack.pop() {
            match node {
                Node::Primitive(p) => out.push(p),
                Node::Aggregate(a) => stack.extend(a.children.iter().rev()),
                _ => {}
            }
        }
        out
    }

    /// The SPD light and ambient intensity `sqrt(L) / (2 L)` for `L` lights
    /// (nff.md); 1 when there is no light, so ambient still shows.
    pub fn light_intensity(&self) -> f32 {
        let l = self.lights.len() as f32;
        if l == 0.0 {
            1.0
        } else {
            l.sqrt() / (2.0 * l)
        }
    }

    /// The surface a `SurfaceId` names, whatever the scene's rules: an NFF
    /// scene's surfaces are its materials, mapped by `Surface::from_nff`.
    pub fn surface(&self, id: SurfaceId) -> Option<Surface> {
        match self.rules {
            ShadingRules::Rayshade => self.surfaces.get(id as usize).cloned(),
            ShadingRules::Nff => self
                .materials
                .get(id as usize)
                .map(|m| Surface::from_nff(m, self.light_intensity())),
        }
    }
}

/// The box around the transformed corners of `b`.
pub fn transform_box(b: &Aabb, m: &glam::DAffine3) -> Aabb {
    if b.is_empty() {
        return *b;
    }
    (0..8).fold(Aabb::EMPTY, |acc, i| {
        let corner = glam::DVec3::new(
            if i & 1 == 0 { b.min.x } else { b.max.x } as f64,
            if i & 2 == 0 { b.min.y } else { b.max.y } as f64,
            if i & 4 == 0 { b.min.z } else { b.max.z } as f64,
        );
        let p = m.transform_point3(corner);
        acc.grow_point(Vec3::new(p.x as f32, p.y as f32, p.z as f32))
    })
}
