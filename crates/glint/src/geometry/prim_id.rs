//! How accelerators name a primitive: its kind and its index in that kind's
//! array, packed into 32 bits (the kind in the top 4, the index in the
//! rest). The primitives of the classic scenes (spheres, the three
//! triangle tests, cones, polygons, polyhedra) have kinds of their own, so
//! the intersection loop reaches them with one `match`; instances and CSG
//! operations have theirs; every other primitive shares the kind `Simple`,
//! with its own kind in the next 4 bits and 24 bits of index.

use super::simple::SimpleKind;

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
    /// A transformed reference to a compiled object.
    Instance = 10,
    /// A CSG operation on two compiled objects.
    Csg = 11,
    /// One of the primitives of `shapes::simple_primitives!`.
    Simple = 12,
}

/// A primitive's kind and its index in that kind's array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PrimId(u32);

impl PrimId {
    const SHIFT: u32 = 28;
    const SIMPLE_SHIFT: u32 = 24;
    pub const MAX_INDEX: u32 = (1 << Self::SHIFT) - 1;
    pub const MAX_SIMPLE_INDEX: u32 = (1 << Self::SIMPLE_SHIFT) - 1;

    #[inline]
    pub fn new(kind: PrimKind, index: u32) -> PrimId {
        debug_assert!(index <= Self::MAX_INDEX);
        PrimId(((kind as u32) << Self::SHIFT) | index)
    }

    #[inline]
    pub fn simple(kind: SimpleKind, index: u32) -> PrimId {
        debug_assert!(index <= Self::MAX_SIMPLE_INDEX);
        PrimId(
            ((PrimKind::Simple as u32) << Self::SHIFT)
                | ((kind as u32) << Self::SIMPLE_SHIFT)
                | index,
        )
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
            9 => PrimKind::Polyhedron,
            10 => PrimKind::Instance,
            11 => PrimKind::Csg,
            _ => PrimKind::Simple,
        }
    }

    /// The index in its kind's array (for `Simple`, in its simple kind's).
    #[inline]
    pub fn index(self) -> usize {
        if self.kind() == PrimKind::Simple {
            (self.0 & Self::MAX_SIMPLE_INDEX) as usize
        } else {
            (self.0 & Self::MAX_INDEX) as usize
        }
    }

    /// `index` for a primitive known not to be `Simple`, without asking:
    /// the primitive loop decodes the kind once, in its `match`. (For a
    /// `Simple` one this includes its simple kind's bits.)
    #[inline(always)]
    pub fn index_unless_simple(self) -> usize {
        (self.0 & Self::MAX_INDEX) as usize
    }

    /// The simple kind of a `Simple` primitive.
    #[inline]
    pub fn simple_kind(self) -> Option<SimpleKind> {
        SimpleKind::from_index(((self.0 >> Self::SIMPLE_SHIFT) & 0xF) as usize)
    }
}
