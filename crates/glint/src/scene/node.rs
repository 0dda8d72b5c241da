//! The scene tree (after Rayshade's object model, and Real3d's "directories
//! inside directories"): a node is a primitive with its surface, an
//! aggregate of nodes, a CSG operation on two nodes, or an instance of an
//! object definition with a transform and a surface override. Definitions
//! live in one table (`Scene::objects`) and instances refer to them by id,
//! so an object placed a million times is stored once.
//!
//! Surfaces bind bottom-up (Rayshade 8.6): a hit is shaded with the surface
//! of the nearest node on its path, from the primitive upwards, that carries
//! one; `None` means "whatever an enclosing node says".

use super::texture::Texture;
use super::transform::Transform;
use crate::shapes::Shape;

/// Index into `Scene::surfaces` (or, for NFF scenes, `Scene::materials`).
pub type SurfaceId = u32;

/// Index into `Scene::objects`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObjectId(pub u32);

#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    Primitive(PrimitiveNode),
    Aggregate(Box<Aggregate>),
    Csg(Box<Csg>),
    Instance(Box<Instance>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct PrimitiveNode {
    pub shape: Shape,
    pub surface: Option<SurfaceId>,
}

/// How an aggregate's members are meant to be searched. Both are requests:
/// glint builds its own structure (the `--accel` scheme) for every object,
/// with identical images (Rayshade 11.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AggregateKind {
    List,
    /// A uniform grid of this many voxels per axis.
    Grid([u32; 3]),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Aggregate {
    pub kind: AggregateKind,
    pub children: Vec<Node>,
    pub surface: Option<SurfaceId>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    Union,
    Intersection,
    /// A − B.
    Difference,
}

impl CsgOp {
    pub fn name(self) -> &'static str {
        match self {
            CsgOp::Union => "union",
            CsgOp::Intersection => "intersect",
            CsgOp::Difference => "difference",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Csg {
    pub op: CsgOp,
    /// Operands A and B.
    pub operands: [Node; 2],
    pub surface: Option<SurfaceId>,
}

/// A reference to a definition: its geometry is shared, never copied.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    pub object: ObjectId,
    /// From the object's space to the space of the node that holds the
    /// instance.
    pub transform: Transform,
    pub surface: Option<SurfaceId>,
    /// Applied in the holder's space, in order (kept for the texture
    /// renderer; parsed today).
    pub textures: Vec<Texture>,
}

/// An entry of the definition table: named (`name` in Rayshade) or made by
/// a reader for a transformed or textured piece of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectDef {
    pub name: Option<String>,
    pub root: Node,
}

impl PrimitiveNode {
    /// NFF's material index: the surface, 0 when unset (an NFF reader
    /// always sets it).
    pub fn material(&self) -> u32 {
        self.surface.unwrap_or(0)
    }
}

impl Node {
    pub fn primitive(shape: Shape, surface: impl Into<Option<SurfaceId>>) -> Node {
        Node::Primitive(PrimitiveNode {
            shape,
            surface: surface.into(),
        })
    }

    pub fn list(children: Vec<Node>) -> Node {
        Node::Aggregate(Box::new(Aggregate {
            kind: AggregateKind::List,
            children,
            surface: None,
        }))
    }

    /// The surface this node itself carries.
    pub fn surface(&self) -> Option<SurfaceId> {
        match self {
            Node::Primitive(p) => p.surface,
            Node::Aggregate(a) => a.surface,
            Node::Csg(c) => c.surface,
            Node::Instance(i) => i.surface,
        }
    }

    /// Sets the surface the node carries (an aggregate's `applysurf` at its
    /// end, `object red Name`).
    pub fn set_surface(&mut self, surface: Option<SurfaceId>) {
        match self {
            Node::Primitive(p) => p.surface = surface,
            Node::Aggregate(a) => a.surface = surface,
            Node::Csg(c) => c.surface = surface,
            Node::Instance(i) => i.surface = surface,
        }
    }
}
