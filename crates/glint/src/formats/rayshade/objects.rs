//! Instances, aggregates, CSG and named objects (spec 11.1, 11.3–11.5) and
//! the binding of surfaces to them (8.6). An instance is an object
//! followed by transformations and then textures. An untransformed,
//! untextured object is its node itself; otherwise the node becomes an
//! anonymous definition and the instance a `Node::Instance` carrying the
//! transform, the node's surface and the textures. `object Name` is always
//! an instance of the definition the name has at that point.
//!
//! Aggregates take, at their `end`, the current surface of the enclosing
//! block. Empty aggregates draw a warning and are dropped (Rayshade
//! crashes on them); CSG needs exactly two instances (else an error naming
//! the count) and advises once per read against open primitive operands.

use super::lexer::{Kw, Tok};
use super::parser::{Block, BlockKind, Item, PResult, Parser, MAX_NESTING};
use crate::scene::{Aggregate, AggregateKind, Csg, CsgOp, Instance, Node, SurfaceId, Texture};

/// The most voxels a `grid` may ask for.
pub const MAX_GRID_CELLS: i64 = 1 << 24;

/// An object before its transformations and textures.
enum Spec {
    Node(Item),
    Reference {
        object: crate::scene::ObjectId,
        surface: Option<SurfaceId>,
        depth: u32,
    },
}

impl Parser<'_> {
    /// An instance (11.1); `None` when its object was dropped.
    pub fn instance(&mut self) -> PResult<Option<Item>> {
        let at = self.offset();
        let spec = self.object_spec()?;
        let transformed = self.at_transform();
        let transform = self.transforms()?;
        let mut textures: Vec<Texture> = Vec::new();
        while self.peek_kw() == Some(Kw::Texture) {
            textures.push(self.texture()?);
        }
        let item = match spec {
            None => return Ok(None),
            Some(Spec::Reference {
                object,
                surface,
                depth,
            }) => Item {
                node: Node::Instance(Box::new(Instance {
                    object,
                    transform,
                    surface,
                    textures,
                })),
                depth: depth + 1,
                open: false,
            },
            Some(Spec::Node(item)) if !transformed && textures.is_empty() => item,
            Some(Spec::Node(mut item)) => {
                let surface = item.node.surface();
                item.node.set_surface(None);
                let object = self.b.define(None, item.node);
                Item {
                    node: Node::Instance(Box::new(Instance {
                        object,
                        transform,
                        surface,
                        textures,
                    })),
                    depth: item.depth + 1,
                    open: item.open,
                }
            }
        };
        if item.depth > MAX_NESTING {
            return Err(self.error_at(at, format!("objects nested more than {MAX_NESTING} deep")));
        }
        Ok(Some(item))
    }

    fn object_spec(&mut self) -> PResult<Option<Spec>> {
        let at = self.offset();
        let k = match self.peek() {
            Tok::Kw(k) => *k,
            _ => return self.primitive(None).map(|p| p.map(Spec::Node)),
        };
        match k {
            Kw::Object => self.reference().map(Some),
            Kw::List | Kw::Grid => self.aggregate(k, at).map(|a| a.map(Spec::Node)),
            Kw::Union | Kw::Intersect | Kw::Difference => {
                self.csg(k, at).map(|c| c.map(Spec::Node))
            }
            _ => self.primitive(Some(k)).map(|p| p.map(Spec::Node)),
        }
    }

    /// The items of a block up to its `end`, and the offset of the `end`.
    fn block(&mut self, kind: BlockKind, at: usize) -> PResult<(Vec<Item>, usize)> {
        if self.blocks.len() > MAX_NESTING as usize {
            return Err(self.error_at(at, format!("blocks nested more than {MAX_NESTING} deep")));
        }
        self.blocks.push(Block {
            kind,
            children: Vec::new(),
            current: None,
        });
        loop {
            match self.peek() {
                Tok::Kw(Kw::End) => break,
                Tok::Eof => return Err(self.unexpected("'end' to close the block")),
                _ => self.block_item()?,
            }
        }
        let end = self.offset();
        self.bump();
        let children = self.blocks.pop().map_or_else(Vec::new, |b| b.children);
        Ok((children, end))
    }

    fn aggregate(&mut self, k: Kw, at: usize) -> PResult<Option<Item>> {
        self.bump();
        let kind = if k == Kw::Grid {
            let mut n = [0i64; 3];
            for (i, what) in ["grid nx", "grid ny", "grid nz"].iter().enumerate() {
                let o = self.offset();
                n[i] = self.int(what)?;
                if n[i] < 1 {
                    return Err(
                        self.error_at(o, format!("{what} must be at least 1, not {}", n[i]))
                    );
                }
            }
            let cells = n[0].saturating_mul(n[1]).saturating_mul(n[2]);
            if cells > MAX_GRID_CELLS {
                return Err(self.error_at(
                    at,
                    format!(
                        "a grid of {} x {} x {} voxels is more than {MAX_GRID_CELLS}",
                        n[0], n[1], n[2]
                    ),
                ));
            }
            AggregateKind::Grid(n.map(|x| x as u32))
        } else {
            AggregateKind::List
        };
        let (children, _) = self.block(BlockKind::Aggregate, at)?;
        if children.is_empty() {
            self.warn_at(
                at,
                format!("null object defined: an empty {} is dropped", k.name()),
            );
            return Ok(None);
        }
        let depth = 1 + children.iter().map(|c| c.depth).max().unwrap_or(0);
        let node = Node::Aggregate(Box::new(Aggregate {
            kind,
            children: children.into_iter().map(|c| c.node).collect(),
            surface: self.current_surface(),
        }));
        Ok(Some(Item {
            node,
            depth,
            open: false,
        }))
    }

    fn csg(&mut self, k: Kw, at: usize) -> PResult<Option<Item>> {
        self.bump();
        let op = match k {
            Kw::Union => CsgOp::Union,
            Kw::Intersect => CsgOp::Intersection,
            _ => CsgOp::Difference,
        };
        let (children, end) = self.block(BlockKind::Csg, at)?;
        let n = children.len();
        let mut operands = children.into_iter();
        let (Some(a), Some(b), None) = (operands.next(), operands.next(), operands.next()) else {
            let s = if n == 1 { "" } else { "s" };
            return Err(self.error_at(
                end,
                format!(
                    "{} needs exactly two objects, found {n} object{s}",
                    k.name()
                ),
            ));
        };
        if a.open || b.open {
            self.advise_once("csg-open", at, format!("{} with an open primitive as an operand (plane, disc, cylinder, cone, triangle, polygon, heightfield or hyperboloid): the result may be wrong", k.name()));
        }
        let depth = 1 + a.depth.max(b.depth);
        let node = Node::Csg(Box::new(Csg {
            op,
            operands: [a.node, b.node],
            surface: self.current_surface(),
        }));
        Ok(Some(Item {
            node,
            depth,
            open: false,
        }))
    }

    /// `object [surface] Name` (11.5, first-token rule of 8.7).
    fn reference(&mut self) -> PResult<Spec> {
        self.bump();
        let has_surface = match (self.peek(), self.peek_at(1)) {
            // The extension word starts the next statement, not a name.
            (Tok::Ident(_), Tok::Ident(n)) => n != "hyperboloid",
            (Tok::Ident(_), Tok::Kw(_)) => {
                self.pos += 1;
                let attr = self.at_attribute();
                self.pos -= 1;
                attr
            }
            (Tok::Ident(_), _) => false,
            _ => self.at_surface(),
        };
        let explicit = if has_surface {
            Some(self.surface_spec("after object")?.id)
        } else {
            None
        };
        let at = self.offset();
        let Tok::Ident(name) = self.peek().clone() else {
            return Err(self.unexpected("an object name"));
        };
        self.bump();
        let Some(&(object, depth)) = self.objects.get(&name) else {
            return Err(self.error_at(at, format!("undefined object '{name}'")));
        };
        let surface = explicit.or_else(|| self.current_surface());
        Ok(Spec::Reference {
            object,
            surface,
            depth,
        })
    }

    /// `name Name instance` (11.5).
    pub(super) fn name_statement(&mut self) -> PResult<()> {
        self.bump();
        let at = self.offset();
        let Tok::Ident(name) = self.peek().clone() else {
            return Err(self.unexpected("an object name after 'name'"));
        };
        self.bump();
        if !self.at_object() {
            return Err(self.unexpected(&format!("an object to name '{name}'")));
        }
        match self.instance()? {
            Some(item) => {
                let id = self.b.define(Some(&name), item.node);
                self.objects.insert(name, (id, item.depth));
            }
            None => {
                self.warn_at(at, format!("'{name}' names nothing (its object was dropped); the name is left undefined"));
                self.objects.remove(&name);
            }
        }
        Ok(())
    }
}
