//! Where a generator's entities go. The SPD programs write their databases
//! as a stream (background, view, lights, then materials and primitives
//! interleaved), so a generator talks to a `SceneSink` in exactly that file
//! order, and the receiver decides what to keep: `SceneBuilder` collects a
//! `Scene`, a streaming writer can print each entity as it arrives and so
//! handle databases far larger than memory (balls at size 7 has 5.4 million
//! spheres).

use crate::math::{Color, Vec3};
use crate::scene::{Camera, Light, Material, Object, Scene};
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

/// Collects the entities into a `Scene`. The material table keeps one entry
/// per `material()` call, so that it mirrors the sequence of `f` lines.
#[derive(Debug, Default)]
pub struct SceneBuilder {
    scene: Scene,
}

impl SceneBuilder {
    pub fn new(name: impl Into<String>) -> SceneBuilder {
        SceneBuilder {
            scene: Scene {
                name: name.into(),
                ..Scene::default()
            },
        }
    }

    /// Room for `objects` primitives up front, so that building a large
    /// database does not keep reallocating the object list.
    pub fn reserve(&mut self, objects: usize) {
        self.scene.objects.reserve(objects);
    }

    pub fn finish(self) -> Scene {
        self.scene
    }
}

impl SceneSink for SceneBuilder {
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
        self.scene.objects.push(Object { shape, material });
    }
}

/// NFF lights carry a position only; their colour is white (nff.md).
pub(crate) fn white_light(position: Vec3) -> Light {
    Light {
        position,
        color: Color::ONE,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::Sphere;

    #[test]
    fn objects_take_the_latest_material_and_repeats_are_kept() {
        let mut b = SceneBuilder::new("t");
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
        assert_eq!(s.objects[0].material, 0);
        assert_eq!(s.objects[1].material, 1);
    }

    #[test]
    fn an_object_before_any_material_gets_the_default() {
        let mut b = SceneBuilder::new("t");
        b.object(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)));
        let s = b.finish();
        assert_eq!(s.materials, vec![Material::default()]);
        assert_eq!(s.objects[0].material, 0);
    }
}
