//! The one way into a scene (pbrt-v4's `ParserTarget` is the model): every
//! reader and generator describes what it finds to a builder, and the
//! builder decides what to keep.
//!
//! Two levels. `SceneSink` is the entity stream of an NFF file, in file
//! order (background, view, lights, then materials and primitives
//! interleaved): what the NFF reader and the SPD generators produce, and
//! what a streaming NFF writer can print as it arrives, so databases far
//! larger than memory pass through (balls at size 7 has 5.4 million
//! spheres). `SceneBuilder` adds the tree: surfaces, object definitions,
//! nodes of any kind, the ambient light, render options and atmosphere —
//! what the Rayshade reader (and later mesh readers) produce.
//! `TreeBuilder` implements both and collects a `Scene`.

use super::{
    Atmosphere, Camera, Light, Material, Node, ObjectDef, ObjectId, Scene, SceneOptions,
    ShadingRules, Surface, SurfaceId,
};
use crate::math::{Color, Vec3};
use crate::shapes::Shape;

/// Receives a database's entities in the order an NFF file lists them.
pub trait SceneSink {
    /// NFF `b`.
    fn background(&mut self, color: Vec3);
    /// NFF `v`.
    fn view(&mut self, camera: &Camera);
    /// NFF `l`.
    fn light(&mut self, light: &Light);
    /// NFF `f`: sent every time a generator selects a material, even when it
    /// equals the current one (the SPD programs never de-duplicate).
    fn material(&mut self, material: &Material);
    /// A primitive, made of the most recent material.
    fn object(&mut self, shape: Shape);
}

/// Receives a scene tree (Rayshade and richer formats).
pub trait SceneBuilder: SceneSink {
    /// Which shading model the scene is written for.
    fn rules(&mut self, rules: ShadingRules);
    /// The global ambient light.
    fn ambient(&mut self, color: Color);
    /// A surface; the id is what nodes refer to it by.
    fn surface(&mut self, surface: Surface) -> SurfaceId;
    /// An object definition, not itself in the world; `name` is for
    /// reports. Definitions may refer only to earlier ones.
    fn define(&mut self, name: Option<&str>, root: Node) -> ObjectId;
    /// A node of the world.
    fn add(&mut self, node: Node);
    /// Render settings from the scene file.
    fn options(&mut self) -> &mut SceneOptions;
    fn atmosphere(&mut self, atmosphere: Atmosphere);
}

/// Collects what it is told into a `Scene`. NFF materials are kept one
/// entry per `material()` call, so that the table mirrors the file's
/// sequence of `f` lines.
#[derive(Debug, Default)]
pub struct TreeBuilder {
    scene: Scene,
}

impl TreeBuilder {
    pub fn new(name: impl Into<String>) -> TreeBuilder {
        TreeBuilder {
            scene: Scene {
                name: name.into(),
                ..Scene::default()
            },
        }
    }

    /// Room for `objects` primitives up front, so that building a large
    /// database does not keep reallocating the world.
    pub fn reserve(&mut self, objects: usize) {
        self.scene.world.reserve(objects);
    }

    /// The scene so far (readers look up what they defined).
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    pub fn finish(self) -> Scene {
        self.scene
    }
}

impl SceneSink for TreeBuilder {
    fn background(&mut self, color: Vec3) {
        self.scene.background = color;
    }

    fn view(&mut self, camera: &Camera) {
        self.scene.camera = *camera;
    }

    fn light(&mut self, light: &Light) {
        self.scene.lights.push(*light);
    }

    fn material(&mut self, material: &Material) {
        self.scene.materials.push(*material);
    }

    fn object(&mut self, shape: Shape) {
        // An object before any `f` gets the NFF default surface, as a reader
        // would give it.
        if self.scene.materials.is_empty() {
            self.scene.materials.push(Material::default());
        }
        let material = (self.scene.materials.len() - 1) as u32;
        self.scene.world.push(Node::primitive(shape, material));
    }
}

impl SceneBuilder for TreeBuilder {
    fn rules(&mut self, rules: ShadingRules) {
        self.scene.rules = rules;
    }

    fn ambient(&mut self, color: Color) {
        self.scene.ambient = color;
    }

    fn surface(&mut self, surface: Surface) -> SurfaceId {
        self.scene.surfaces.push(surface);
        (self.scene.surfaces.len() - 1) as SurfaceId
    }

    fn define(&mut self, name: Option<&str>, root: Node) -> ObjectId {
        self.scene.objects.push(ObjectDef {
            name: name.map(str::to_string),
            root,
        });
        ObjectId((self.scene.objects.len() - 1) as u32)
    }

    fn add(&mut self, node: Node) {
        self.scene.world.push(node);
    }

    fn options(&mut self) -> &mut SceneOptions {
        &mut self.scene.options
    }

    fn atmosphere(&mut self, atmosphere: Atmosphere) {
        self.scene.atmosphere = atmosphere;
    }
}

/// NFF lights carry a position only; their colour is white (nff.md).
pub(crate) fn white_light(position: Vec3) -> Light {
    Light::point(position, Color::ONE)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::Sphere;

    #[test]
    fn objects_take_the_latest_material_and_repeats_are_kept() {
        let mut b = TreeBuilder::new("t");
        let red = Material {
            color: Color::X,
            ..Material::default()
        };
        b.material(&red);
        b.object(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)));
        b.material(&red);
        b.object(Shape::Sphere(Sphere::new(Vec3::X, 1.0, false)));
        let s = b.finish();
        assert_eq!(s.materials.len(), 2);
        assert_eq!(s.world[0].surface(), Some(0));
        assert_eq!(s.world[1].surface(), Some(1));
    }

    #[test]
    fn an_object_before_any_material_gets_the_default() {
        let mut b = TreeBuilder::new("t");
        b.object(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)));
        let s = b.finish();
        assert_eq!(s.materials, vec![Material::default()]);
        assert_eq!(s.world[0].surface(), Some(0));
    }

    #[test]
    fn definitions_are_numbered_in_order_and_stay_out_of_the_world() {
        let mut b = TreeBuilder::new("t");
        let ball = Node::primitive(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)), None);
        assert_eq!(b.define(Some("a"), ball.clone()), ObjectId(0));
        assert_eq!(b.define(None, ball), ObjectId(1));
        let s = b.finish();
        assert!(s.world.is_empty());
        assert_eq!(s.objects[0].name.as_deref(), Some("a"));
        assert_eq!(s.tree_counts().primitives.sphere, 2);
    }
}
