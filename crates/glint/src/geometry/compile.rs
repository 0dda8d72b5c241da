//! From scene tree to compiled objects. The world becomes one object; each
//! definition that instances refer to becomes one object, compiled once and
//! shared; every CSG operand becomes an object of its own. Aggregates
//! (`list`, `grid`) are flattened into the object that holds them, so each
//! object gets one structure of the chosen scheme over all its primitives,
//! instances and CSG operations: the two levels (or more) of acceleration.
//!
//! Surfaces are resolved here as far as they can be: a primitive without a
//! surface takes the nearest enclosing aggregate's within the same object;
//! what is still unbound is decided at hit time by the instances and CSG
//! operations on the hit's path (`surface.rs`).

use std::sync::Arc;

use super::csg::CsgPrim;
use super::hit::MAX_NESTING;
use super::instance::InstancePrim;
use super::object::CompiledObject;
use super::{Built, CompileOptions, Geometry, PrimBox, NO_SURFACE};
use crate::accel::{Accel, AccelKind, AccelOptions};
use crate::scene::{Node, ObjectId, Scene};
use crate::shapes::is_unbounded;
use crate::texture::{TextureFiles, TextureList};

/// A scene compiled for tracing.
#[derive(Clone, Debug)]
pub struct CompiledScene {
    pub root: Arc<CompiledObject>,
    /// Compiled objects in all (the world, definitions, CSG operands).
    pub objects: usize,
    /// Mailbox slots over all objects.
    pub slots: usize,
}

/// Compiles the scene's world and everything it refers to. Fails on a
/// tree nested deeper than hits can record, or on an instance of a
/// definition that does not exist.
pub fn compile_scene(
    scene: &Scene,
    options: CompileOptions,
    accel: AccelKind,
    accel_options: &AccelOptions,
) -> crate::Result<CompiledScene> {
    let mut c = Compiler::new(scene, options, accel, accel_options);
    let (root, height) = c.object(&scene.world, 0)?;
    if height > MAX_NESTING {
        return Err(too_deep());
    }
    Ok(CompiledScene {
        root: Arc::new(root),
        objects: c.objects,
        slots: c.slots,
    })
}

/// As `compile_scene`, releasing the scene's world and definitions once
/// their shapes are compiled and before the world's structure is built:
/// the tree of a big scene (72 bytes a node) is then never held beside
/// the structure's build.
pub fn compile_scene_releasing(
    scene: &mut Scene,
    options: CompileOptions,
    accel: AccelKind,
    accel_options: &AccelOptions,
) -> crate::Result<CompiledScene> {
    let world = std::mem::take(&mut scene.world);
    let (root, objects, slots) = {
        let mut c = Compiler::new(scene, options, accel, accel_options);
        let root = c.collect_owned(world, 0)?;
        (root, c.objects, c.slots)
    };
    if root.height > MAX_NESTING {
        return Err(too_deep());
    }
    scene.objects = Vec::new();
    Ok(CompiledScene {
        root: Arc::new(finish(accel, accel_options, root.geometry, root.built)),
        objects,
        slots,
    })
}

struct Compiler<'a> {
    scene: &'a Scene,
    options: CompileOptions,
    accel: AccelKind,
    accel_options: &'a AccelOptions,
    /// Definitions compiled so far, with their height (instances and CSG
    /// operations nested inside them).
    definitions: Vec<Definition>,
    slots: usize,
    objects: usize,
    /// Colormaps and images, read once however many textures use them.
    files: TextureFiles,
}

impl<'a> Compiler<'a> {
    fn new(
        scene: &'a Scene,
        options: CompileOptions,
        accel: AccelKind,
        accel_options: &'a AccelOptions,
    ) -> Compiler<'a> {
        Compiler {
            scene,
            options,
            accel,
            accel_options,
            definitions: vec![Definition::NotYet; scene.objects.len()],
            slots: 0,
            objects: 0,
            files: TextureFiles::default(),
        }
    }

    /// One object from `nodes`, at nesting `depth` below the world, and
    /// its height.
    fn object(&mut self, nodes: &[Node], depth: usize) -> crate::Result<(CompiledObject, usize)> {
        let c = self.collect(nodes, depth)?;
        Ok((
            finish(self.accel, self.accel_options, c.geometry, c.built),
            c.height,
        ))
    }

    /// The compiled shapes of one object from `nodes` (its mailbox slots
    /// and number counted), the boxes its structure is to be built from,
    /// and its height.
    fn collect(&mut self, nodes: &[Node], depth: usize) -> crate::Result<Collected> {
        let mut c = self.open(nodes.len(), depth)?;
        for node in nodes {
            self.add_tree(&mut c, node, depth)?;
        }
        Ok(self.close(c))
    }

    /// As `collect`, consuming `nodes`: each is freed once compiled, and
    /// the list gives its memory back as it empties, so that a big flat
    /// scene's tree and its compiled form are never both held whole.
    fn collect_owned(&mut self, mut nodes: Vec<Node>, depth: usize) -> crate::Result<Collected> {
        let mut c = self.open(nodes.len(), depth)?;
        // Taken from the back, in the original order.
        nodes.reverse();
        while let Some(node) = nodes.pop() {
            self.add_tree(&mut c, &node, depth)?;
            if nodes.capacity() >= 1 << 16 && nodes.len() < nodes.capacity() / 8 * 7 {
                nodes.shrink_to_fit();
            }
        }
        Ok(self.close(c))
    }

    /// An object to be compiled from `count` nodes at `depth`.
    fn open(&self, count: usize, depth: usize) -> crate::Result<Collected> {
        if depth > MAX_NESTING {
            return Err(too_deep());
        }
        let normals = self.accel.extent_normals();
        let mut built = Built::new(normals);
        built.boxes.reserve(count);
        built.extents.reserve(count * normals.len());
        Ok(Collected {
            geometry: Geometry::new(self.options, 0),
            built,
            height: 0,
        })
    }

    /// The object, its mailbox slots numbered after those before it.
    fn close(&mut self, mut c: Collected) -> Collected {
        c.geometry.slot_base = self.slots;
        self.slots += c.geometry.len();
        self.objects += 1;
        c
    }

    /// Compiles `node` and what it holds into `c`, at `depth`.
    fn add_tree(&mut self, c: &mut Collected, node: &Node, depth: usize) -> crate::Result<()> {
        let Collected {
            geometry,
            built,
            height,
        } = c;
        let built = &mut *built;
        // Most nodes of a big scene are primitives of the world itself
        // (5.4 million in balls:7): no stack allocated for them.
        if let Node::Primitive(p) = node {
            geometry.add_shape(&p.shape, p.surface.unwrap_or(NO_SURFACE), built);
            return Ok(());
        }
        // Explicit stack: aggregates nest to any depth without recursion.
        let mut stack: Vec<(&Node, u32)> = vec![(node, NO_SURFACE)];
        while let Some((node, inherited)) = stack.pop() {
            match node {
                Node::Primitive(p) => {
                    geometry.add_shape(&p.shape, p.surface.unwrap_or(inherited), built)
                }
                Node::Aggregate(a) => {
                    let s = a.surface.unwrap_or(inherited);
                    stack.extend(a.children.iter().rev().map(|n| (n, s)));
                }
                Node::Instance(i) => {
                    let (object, inner) = self.definition(i.object, depth)?;
                    *height = (*height).max(inner + 1);
                    let surface = i.surface.unwrap_or(inherited);
                    let textures =
                        TextureList::prepare(&i.textures, &self.scene.surfaces, &mut self.files)?;
                    let instance = match (&i.transform.animated, self.scene.shutter_interval()) {
                        (Some(animated), Some(shutter)) => {
                            let frame = self.scene.options.frame;
                            InstancePrim::moving(object, animated.clone(), frame, shutter, surface)
                                .map_err(|(time, e)| {
                                    crate::Error::Invalid(format!(
                                        "frame {frame} (time {time}, while the shutter is open): {e}"
                                    ))
                                })?
                        }
                        _ => InstancePrim::new(object, &i.transform.matrix, surface),
                    };
                    geometry.add_instance(instance.with_textures(textures), built);
                }
                Node::Csg(g) => {
                    let (a, ha) = self.object(std::slice::from_ref(&g.operands[0]), depth + 1)?;
                    let (b, hb) = self.object(std::slice::from_ref(&g.operands[1]), depth + 1)?;
                    *height = (*height).max(ha.max(hb) + 1);
                    let (a, b) = (Arc::new(a), Arc::new(b));
                    let surface = g.surface.unwrap_or(inherited);
                    geometry.add_csg(CsgPrim::new(g.op, a, b, surface), built);
                }
            }
        }
        Ok(())
    }

    /// The compiled object of definition `id`, compiled on first use, and
    /// its height.
    fn definition(
        &mut self,
        id: ObjectId,
        depth: usize,
    ) -> crate::Result<(Arc<CompiledObject>, usize)> {
        let k = id.0 as usize;
        match self.definitions.get(k) {
            Some(Definition::Done(object, height)) => return Ok((object.clone(), *height)),
            Some(Definition::InProgress) => {
                return Err(crate::Error::Invalid(format!(
                    "object definition {} contains itself",
                    self.name(k)
                )))
            }
            Some(Definition::NotYet) => {}
            None => {
                return Err(crate::Error::Invalid(format!(
                    "an instance refers to object definition {k}, and the scene has {}",
                    self.scene.objects.len()
                )))
            }
        }
        self.definitions[k] = Definition::InProgress;
        let root = &self.scene.objects[k].root;
        let (object, height) = self.object(std::slice::from_ref(root), depth + 1)?;
        let object = Arc::new(object);
        self.definitions[k] = Definition::Done(object.clone(), height);
        Ok((object, height))
    }

    fn name(&self, k: usize) -> String {
        match self.scene.objects.get(k).and_then(|o| o.name.as_deref()) {
            Some(name) => format!("'{name}'"),
            None => k.to_string(),
        }
    }
}

/// The object of `geometry`, with its structure built from `built`.
fn finish(
    accel: AccelKind,
    accel_options: &AccelOptions,
    geometry: Geometry,
    built: Built,
) -> CompiledObject {
    let Built { boxes, extents, .. } = built;
    let per = accel.extent_normals().len();
    let (mut boxes, mut extents) = (boxes, extents);
    let mut unbounded = Vec::new();
    // Rare (Rayshade's planes): split the unbounded out, keeping order.
    if PrimBox::any_unbounded(&boxes) {
        let mut kept = Vec::with_capacity(boxes.len());
        let mut kept_extents = Vec::with_capacity(extents.len());
        for (i, b) in boxes.into_iter().enumerate() {
            if is_unbounded(&b.bounds) {
                unbounded.push(b.id);
            } else {
                kept.push(b);
                if per > 0 {
                    kept_extents.extend_from_slice(&extents[i * per..(i + 1) * per]);
                }
            }
        }
        boxes = kept;
        extents = kept_extents;
    }
    let bounds = if unbounded.is_empty() {
        PrimBox::union_of(&boxes)
    } else {
        crate::shapes::UNBOUNDED
    };
    let (bounded, bounded_extents) = (boxes, extents);
    let accel = Accel::build_with(accel, bounded, &bounded_extents, accel_options);
    CompiledObject {
        geometry,
        accel,
        unbounded,
        bounds,
    }
}

/// An object being compiled: its shapes, the boxes its structure is to
/// be built from, and its height (instances and CSG operations nested in
/// it).
struct Collected {
    geometry: Geometry,
    built: Built<'static>,
    height: usize,
}

#[derive(Clone, Debug)]
enum Definition {
    NotYet,
    InProgress,
    Done(Arc<CompiledObject>, usize),
}

fn too_deep() -> crate::Error {
    crate::Error::Invalid(format!(
        "the scene nests instances and CSG operations more than {MAX_NESTING} deep"
    ))
}
