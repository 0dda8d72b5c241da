//! The scene tree as Rayshade text (spec 8.5, 8.6, 11): definitions as
//! `name` statements in table order (so the reader numbers them the same),
//! the world's nodes, aggregates and CSG as blocks, instances as `object`
//! with one `transform` and their textures.
//!
//! Surfaces bind as the reader binds them: a primitive or instance names
//! its own; an aggregate or CSG block, a node without a surface, takes the
//! current surface of its block (`applysurf`), which starts unset in each
//! block and can be changed but never unset again. So within a block every
//! node that must find no current surface comes before the first
//! `applysurf`; at the top level, where definitions and world nodes share
//! the block, the two sequences are merged to put such nodes first, and a
//! tree no order can write is refused, naming the node.

use super::names::surface_name;
use super::shapes::{capped_statement, primitive_statement, HeightfieldSink};
use super::textures::{texture_text, transform_text};
use crate::formats::rayshade::objects::MAX_GRID_CELLS;
use crate::formats::rayshade::parser::MAX_NESTING;
use crate::scene::{AggregateKind, Node, Scene, SurfaceId};
use crate::shapes::Shape;
use crate::Error;

/// What a node needs of its block's current surface.
#[derive(Clone, Copy, PartialEq)]
enum Needs {
    /// It names its own surface or takes none.
    Any,
    /// It takes the current surface, which must be this.
    Current(Option<SurfaceId>),
}

pub(super) struct TreeWriter<'a, 'h> {
    pub scene: &'a Scene,
    pub names: &'a [String],
    pub heightfields: &'a mut HeightfieldSink<'h>,
    pub out: String,
    /// The item depth (as the reader counts it) of each definition written.
    def_depth: Vec<u32>,
}

pub(super) fn refuse(place: &str, why: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("cannot write as Rayshade: {place}: {why}"))
}

/// The highest definition a node refers to, anywhere below it.
fn highest_reference(node: &Node) -> Option<u32> {
    let mut stack = vec![node];
    let mut highest = None;
    while let Some(n) = stack.pop() {
        match n {
            Node::Primitive(_) => {}
            Node::Aggregate(a) => stack.extend(&a.children),
            Node::Csg(c) => stack.extend(&c.operands),
            Node::Instance(i) => highest = highest.max(Some(i.object.0)),
        }
    }
    highest
}

impl<'a, 'h> TreeWriter<'a, 'h> {
    pub fn new(
        scene: &'a Scene,
        names: &'a [String],
        heightfields: &'a mut HeightfieldSink<'h>,
    ) -> Self {
        TreeWriter {
            scene,
            names,
            heightfields,
            out: String::new(),
            def_depth: Vec::new(),
        }
    }

    fn line(&mut self, indent: usize, text: &str) {
        for _ in 0..indent {
            self.out.push_str("    ");
        }
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn surface(&self, id: Option<SurfaceId>) -> Result<Option<String>, String> {
        match id {
            None => Ok(None),
            Some(k) if (k as usize) < self.scene.surfaces.len() => {
                Ok(Some(surface_name(k as usize)))
            }
            Some(k) => Err(format!("surface {k} does not exist")),
        }
    }

    fn needs(&self, node: &Node) -> Needs {
        let own = |s: Option<SurfaceId>| match s {
            Some(_) => Needs::Any,
            None => Needs::Current(None),
        };
        match node {
            Node::Primitive(p) if matches!(p.shape, Shape::Heightfield(_)) => Needs::Any,
            Node::Primitive(p) => own(p.surface),
            Node::Aggregate(a)
                if a.kind == AggregateKind::List
                    && capped_statement(&a.children, None).is_some() =>
            {
                own(a.surface)
            }
            Node::Aggregate(a) => Needs::Current(a.surface),
            Node::Csg(c) => Needs::Current(c.surface),
            Node::Instance(i) => own(i.surface),
        }
    }

    /// Writes `applysurf` where `node` needs it; `current` is its block's.
    fn bind(
        &mut self,
        node: &Node,
        current: &mut Option<SurfaceId>,
        indent: usize,
        place: &str,
    ) -> Result<(), Error> {
        match self.needs(node) {
            Needs::Current(want) if want == *current => Ok(()),
            Needs::Any => Ok(()),
            Needs::Current(Some(s)) => {
                let name = self.surface(Some(s)).map_err(|m| refuse(place, m))?;
                self.line(indent, &format!("applysurf {}", name.unwrap_or_default()));
                *current = Some(s);
                Ok(())
            }
            Needs::Current(None) => Err(refuse(
                place,
                "it has no surface, but an earlier node of its block needed `applysurf`, which cannot be unset: no order of statements reads back as this tree",
            )),
        }
    }

    /// The members of a block, each after the `applysurf` it needs; the
    /// deepest member's depth.
    fn block(
        &mut self,
        children: &[Node],
        labels: &dyn Fn(usize) -> String,
        indent: usize,
        level: u32,
        place: &str,
    ) -> Result<u32, Error> {
        let mut current = None;
        let mut depth = 0;
        for (j, child) in children.iter().enumerate() {
            let place = format!("{place}, {}", labels(j));
            self.bind(child, &mut current, indent, &place)?;
            depth = depth.max(self.item(child, "", indent, level, &place)?);
        }
        Ok(depth)
    }

    /// `head`, the members of its block, `end`; the depth of it all. `at`:
    /// the indent, nesting level and place of the head.
    fn block_statement(
        &mut self,
        head: &str,
        members: &[Node],
        labels: &dyn Fn(usize) -> String,
        (indent, level, place): (usize, u32, &str),
    ) -> Result<u32, Error> {
        self.line(indent, head);
        let d = self.block(members, labels, indent + 1, level + 1, place)?;
        self.line(indent, "end");
        Ok(1 + d)
    }

    /// Writes one node (after `prefix` on its first line); its depth as the
    /// reader counts it.
    fn item(
        &mut self,
        node: &Node,
        prefix: &str,
        indent: usize,
        level: u32,
        place: &str,
    ) -> Result<u32, Error> {
        if level > MAX_NESTING {
            return Err(refuse(
                place,
                format!("objects nested more than {MAX_NESTING} deep"),
            ));
        }
        let fail = |m: String| refuse(place, m);
        let depth = match node {
            Node::Primitive(p) => {
                let s = self.surface(p.surface).map_err(fail)?;
                let text =
                    primitive_statement(&p.shape, s.as_deref(), self.heightfields).map_err(fail)?;
                self.line(indent, &format!("{prefix}{text}"));
                1
            }
            Node::Aggregate(a) => {
                if a.children.is_empty() {
                    return Err(fail("an empty aggregate (the reader drops it)".into()));
                }
                let s = self.surface(a.surface).map_err(fail)?;
                let capped = match a.kind {
                    AggregateKind::List => capped_statement(&a.children, s.as_deref()),
                    AggregateKind::Grid(_) => None,
                };
                if let Some(text) = capped {
                    self.line(indent, &format!("{prefix}{text}"));
                    2
                } else {
                    let head = match a.kind {
                        AggregateKind::List => "list".to_string(),
                        AggregateKind::Grid([x, y, z]) => {
                            let cells = x as i64 * y as i64 * z as i64;
                            if x.min(y).min(z) < 1 || cells > MAX_GRID_CELLS {
                                return Err(fail(format!(
                                    "a grid of {x} x {y} x {z} voxels (the reader takes 1 to {MAX_GRID_CELLS})"
                                )));
                            }
                            format!("grid {x} {y} {z}")
                        }
                    };
                    let head = format!("{prefix}{head}");
                    let at = (indent, level, place);
                    self.block_statement(&head, &a.children, &|j| format!("child {j}"), at)?
                }
            }
            Node::Csg(c) => {
                let head = format!("{prefix}{}", c.op.name());
                let label = |j: usize| format!("operand {}", ["A", "B"][j.min(1)]);
                self.block_statement(&head, &c.operands, &label, (indent, level, place))?
            }
            Node::Instance(i) => {
                let k = i.object.0 as usize;
                let Some(&inner) = self.def_depth.get(k) else {
                    return Err(fail(format!(
                        "it refers to definition {k}, which {}",
                        if k < self.scene.objects.len() {
                            "is defined only later (a definition may refer only to earlier ones)"
                        } else {
                            "does not exist"
                        }
                    )));
                };
                let s = self.surface(i.surface).map_err(fail)?;
                let s = s.map(|s| format!(" {s}")).unwrap_or_default();
                let transform = transform_text(&i.transform).map_err(fail)?;
                let textures =
                    texture_text(&i.textures, self.scene.surfaces.len()).map_err(fail)?;
                let name = &self.names[k];
                self.line(
                    indent,
                    &format!("{prefix}object{s} {name}{transform}{textures}"),
                );
                inner + 1
            }
        };
        if depth > MAX_NESTING {
            return Err(fail(format!("objects nested more than {MAX_NESTING} deep")));
        }
        Ok(depth)
    }

    fn definition(&mut self, k: usize, current: &mut Option<SurfaceId>) -> Result<(), Error> {
        let name = &self.names[k];
        let place = format!("object '{name}' (definition {k})");
        let root = &self.scene.objects[k].root;
        self.bind(root, current, 0, &place)?;
        let depth = self.item(root, &format!("name {name} "), 0, 1, &place)?;
        self.def_depth.push(depth);
        Ok(())
    }

    fn world_node(&mut self, w: usize, current: &mut Option<SurfaceId>) -> Result<(), Error> {
        let place = format!("world node {w}");
        let node = &self.scene.world[w];
        self.bind(node, current, 0, &place)?;
        self.item(node, "", 0, 1, &place)?;
        Ok(())
    }

    /// Definitions and world nodes, merged (see the module text).
    pub fn top_level(&mut self) -> Result<(), Error> {
        let (defs, world) = (self.scene.objects.len(), self.scene.world.len());
        let refs: Vec<Option<u32>> = self.scene.world.iter().map(highest_reference).collect();
        let (mut d, mut w) = (0, 0);
        let mut current = None;
        loop {
            let free = |n: &Node| !matches!(self.needs(n), Needs::Current(Some(_)));
            if d < defs && free(&self.scene.objects[d].root) {
                self.definition(d, &mut current)?;
                d += 1;
            } else if w < world
                && refs[w].is_none_or(|r| (r as usize) < d)
                && free(&self.scene.world[w])
            {
                self.world_node(w, &mut current)?;
                w += 1;
            } else {
                break;
            }
        }
        while d < defs {
            self.definition(d, &mut current)?;
            d += 1;
        }
        while w < world {
            self.world_node(w, &mut current)?;
            w += 1;
        }
        Ok(())
    }
}
