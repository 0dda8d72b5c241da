//! The compiled tables of the primitives of `shapes::simple_primitives!`:
//! one array per kind, each primitive stored as its `Shape` holds it, and
//! the dispatch from a `SimpleKind` to the kind's `Primitive` methods. All
//! of it is generated from the list, so a new primitive needs nothing here.

use crate::math::{Aabb, Ray};
#[allow(unused_imports)]
use crate::shapes::*;

macro_rules! simple_tables {
    ($($variant:ident($ty:ty) = $name:literal),* $(,)?) => {
        /// The kinds of the simple primitives, in list order.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum SimpleKind {
            $($variant,)*
        }

        impl SimpleKind {
            pub const ALL: &'static [SimpleKind] = &[$(SimpleKind::$variant,)*];

            pub fn name(self) -> &'static str {
                match self {
                    $(SimpleKind::$variant => $name,)*
                }
            }

            #[inline]
            pub fn from_index(i: usize) -> Option<SimpleKind> {
                SimpleKind::ALL.get(i).copied()
            }
        }

        /// One array per simple kind.
        #[allow(non_snake_case)]
        #[derive(Clone, Debug, Default)]
        pub struct SimplePrims {
            $($variant: Vec<$ty>,)*
        }

        impl SimplePrims {
            /// Stores `shape` if it is a simple primitive: its kind, index
            /// and box.
            #[allow(unused_variables)]
            pub fn push(&mut self, shape: &Shape) -> Option<(SimpleKind, usize, Aabb)> {
                match shape {
                    $(Shape::$variant(p) => {
                        self.$variant.push(p.clone());
                        Some((SimpleKind::$variant, self.$variant.len() - 1, Primitive::bounds(p)))
                    })*
                    #[allow(unreachable_patterns)]
                    _ => None,
                }
            }

            /// The primitive `index` of `kind`, behind its interface.
            #[inline]
            #[allow(unused_variables)]
            pub fn get(&self, kind: SimpleKind, index: usize) -> Option<&dyn Primitive> {
                match kind {
                    $(SimpleKind::$variant => self.$variant.get(index).map(|p| p as &dyn Primitive),)*
                }
            }

            /// The nearest hit of primitive `index` of `kind` (statically
            /// dispatched, so each kind's test is inlined here).
            #[inline]
            #[allow(unused_variables)]
            pub fn intersect(&self, kind: SimpleKind, index: usize, ray: &Ray, t_max: f32) -> Option<PrimHit> {
                match kind {
                    $(SimpleKind::$variant => self.$variant.get(index)?.intersect(ray, t_max),)*
                }
            }

            pub fn count(&self, kind: SimpleKind) -> usize {
                match kind {
                    $(SimpleKind::$variant => self.$variant.len(),)*
                }
            }

            pub fn len(&self) -> usize {
                0 $(+ self.$variant.len())*
            }

            pub fn is_empty(&self) -> bool {
                self.len() == 0
            }

            pub fn heap_bytes(&self) -> usize {
                0 $(+ self.$variant.capacity() * std::mem::size_of::<$ty>())*
            }
        }
    };
}

crate::simple_primitives!(simple_tables);

/// Most kinds a list can hold (4 bits of a `PrimId`).
pub const MAX_SIMPLE_KINDS: usize = 16;
const _: () = assert!(SimpleKind::ALL.len() <= MAX_SIMPLE_KINDS);
