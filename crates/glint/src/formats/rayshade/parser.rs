//! The parser's core (spec 4, 21): the token cursor, messages with their
//! positions, the three kinds of numbers of 3.1 (Real, Integer, Animated
//! real), vectors and colours, and the statement loops of the top level and
//! of aggregate blocks. Each statement family lives in its own file
//! (`statements`, `lights`, `surfaces`, `objects`, `primitives`,
//! `transforms`, `textures`), as more `impl Parser` blocks.
//!
//! Everything the file sets in any order (camera, options, lights,
//! atmosphere) is collected and handed to the builder at the end, after the
//! checks that need the whole file (7.8 default light, 5.1 camera rules).

use std::collections::{HashMap, HashSet};

use glam::DVec3;

use super::expr::{self, Expr, Variables};
use super::lexer::{Kw, Tok, Token};
use super::preprocess::Preprocessed;
use super::statements::View;
use super::surfaces::{SurfRef, SurfaceTable};
use crate::error::Error;
use crate::math::{Color, Vec3};
use crate::scene::{Atmosphere, Light, Node, ObjectId, SceneBuilder, ShadingRules};

pub type PResult<T> = Result<T, Error>;

/// Deepest path of nodes from the world to a primitive (Rayshade stops at
/// 32); also keeps the recursive block parser off the end of the stack.
pub const MAX_NESTING: u32 = 64;

/// An object as parsed: its node, how deep its tree is, whether it is an
/// open primitive (for the CSG advisory of 11.4), and where it starts.
pub struct Item {
    pub node: Node,
    pub depth: u32,
    pub open: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlockKind {
    World,
    Aggregate,
    Csg,
}

/// A block being defined: its members so far and its current surface
/// (8.5), which starts empty in every block.
pub struct Block {
    pub kind: BlockKind,
    pub children: Vec<Item>,
    pub current: Option<SurfRef>,
}

/// What a parse leaves besides the scene in the builder.
pub struct Outcome {
    pub warnings: Vec<String>,
    pub messages: Vec<String>,
    /// The file's start time, and whether any transform varies with time
    /// (then the transforms were evaluated at `time0` and must be again if
    /// the two differ).
    pub start_time: f64,
    pub animated: bool,
}

pub struct Parser<'a> {
    pub toks: Vec<Token>,
    pub pos: usize,
    pub src: &'a Preprocessed,
    pub b: &'a mut dyn SceneBuilder,
    pub strict: bool,
    /// The time at which time-varying transforms take their stored value.
    pub time0: f64,
    pub vars: Variables,
    /// Warnings, each marked when it is an advisory (`report quiet`
    /// suppresses those, 20).
    warnings: Vec<(String, bool)>,
    once: HashSet<&'static str>,
    pub messages: Vec<String>,
    pub surfaces: SurfaceTable,
    pub objects: HashMap<String, (ObjectId, u32)>,
    pub blocks: Vec<Block>,
    /// In the order written (reversed when handed over, 7.1).
    pub lights: Vec<Light>,
    pub view: View,
    pub atmosphere: Option<Atmosphere>,
    pub start_time: f64,
    pub animated: bool,
}

impl<'a> Parser<'a> {
    pub fn new(
        src: &'a Preprocessed,
        b: &'a mut dyn SceneBuilder,
        strict: bool,
        time0: f64,
    ) -> Parser<'a> {
        Parser {
            toks: super::lexer::tokenize(&src.text),
            pos: 0,
            src,
            b,
            strict,
            time0,
            vars: Variables::default(),
            warnings: Vec::new(),
            once: HashSet::new(),
            messages: Vec::new(),
            surfaces: SurfaceTable::default(),
            objects: HashMap::new(),
            blocks: vec![Block {
                kind: BlockKind::World,
                children: Vec::new(),
                current: None,
            }],
            lights: Vec::new(),
            view: View::default(),
            atmosphere: None,
            start_time: 0.0,
            animated: false,
        }
    }

    /// Parses the whole scene into the builder.
    pub fn run(mut self) -> PResult<Outcome> {
        self.b.rules(ShadingRules::Rayshade);
        for w in self.src.warnings() {
            self.warnings.push((w.clone(), false));
        }
        while *self.peek() != Tok::Eof {
            self.statement()?;
        }
        self.finish()?;
        let quiet = self.b.options().report_quiet;
        Ok(Outcome {
            warnings: self
                .warnings
                .into_iter()
                .filter(|(_, advisory)| !(quiet && *advisory))
                .map(|(w, _)| w)
                .collect(),
            messages: self.messages,
            start_time: self.start_time,
            animated: self.animated,
        })
    }

    // ---- the cursor ----

    pub fn peek(&self) -> &Tok {
        self.peek_at(0)
    }

    pub fn peek_at(&self, k: usize) -> &Tok {
        self.toks.get(self.pos + k).map_or(&Tok::Eof, |t| &t.tok)
    }

    /// The offset of the current token (the end of the text at the end).
    pub fn offset(&self) -> usize {
        self.toks
            .get(self.pos)
            .or(self.toks.last())
            .map_or(0, |t| t.start)
    }

    pub fn bump(&mut self) {
        if self.pos + 1 < self.toks.len() {
            self.pos += 1;
        }
    }

    pub fn peek_kw(&self) -> Option<Kw> {
        match self.peek() {
            Tok::Kw(k) => Some(*k),
            _ => None,
        }
    }

    /// Takes keyword `k` if it is next.
    pub fn eat(&mut self, k: Kw) -> bool {
        if self.peek_kw() == Some(k) {
            self.bump();
            true
        } else {
            false
        }
    }

    /// Whether a Real starts here: a number, a sign or `(` (8.7).
    pub fn at_real(&self) -> bool {
        matches!(
            self.peek(),
            Tok::Num(_) | Tok::Plus | Tok::Minus | Tok::LParen
        )
    }

    // ---- messages ----

    pub fn error_at(&self, offset: usize, message: impl Into<String>) -> Error {
        let l = self.src.locate(offset);
        Error::Parse {
            file: l.file,
            line: l.line,
            column: l.column,
            message: message.into(),
        }
    }

    fn found(&self) -> String {
        match self.peek() {
            Tok::Eof => "end of input".to_string(),
            Tok::Kw(k) => format!("keyword '{}'", k.name()),
            Tok::Num(_) => format!("the number {}", self.token_text()),
            Tok::Ident(s) => format!("'{s}'"),
            Tok::Path(s) => format!("file name '{s}'"),
            _ => format!("'{}'", self.token_text()),
        }
    }

    fn token_text(&self) -> &str {
        let t = &self.toks[self.pos.min(self.toks.len() - 1)];
        self.src.text.get(t.start..t.end).unwrap_or("?")
    }

    /// "expected X, found Y" at the current token (or the lexer's own
    /// message when the token could not be read).
    pub fn unexpected(&self, expected: &str) -> Error {
        match self.peek() {
            Tok::Error(m) => self.error_at(self.offset(), m.clone()),
            _ => self.error_at(
                self.offset(),
                format!("expected {expected}, found {}", self.found()),
            ),
        }
    }

    pub fn warn_at(&mut self, offset: usize, message: impl AsRef<str>) {
        let l = self.src.locate(offset);
        let w = format!(
            "{}:{}:{}: warning: {}",
            l.file,
            l.line,
            l.column,
            message.as_ref()
        );
        self.warnings.push((w, false));
    }

    /// An advisory warning (suppressed by `report quiet`).
    pub fn advise_at(&mut self, offset: usize, message: impl AsRef<str>) {
        self.warn_at(offset, message);
        if let Some(w) = self.warnings.last_mut() {
            w.1 = true;
        }
    }

    /// An advisory given once per read for each `kind`.
    pub fn advise_once(&mut self, kind: &'static str, offset: usize, message: impl AsRef<str>) {
        if self.once.insert(kind) {
            self.advise_at(offset, message);
        }
    }

    /// Refuses a glint extension in strict mode.
    pub fn extension(&self, offset: usize, what: &str) -> PResult<()> {
        if self.strict {
            return Err(self.error_at(
                offset,
                format!("{what} a glint extension, refused in strict mode"),
            ));
        }
        Ok(())
    }

    // ---- numbers (3.1) ----

    /// An Animated real: a signed number or a parenthesised expression,
    /// with the offset where it starts.
    pub fn areal(&mut self, what: &str) -> PResult<(Expr, usize)> {
        let at = self.offset();
        match self.peek().clone() {
            Tok::Num(v) => {
                self.bump();
                Ok((Expr::Num(v), at))
            }
            Tok::Plus | Tok::Minus => {
                let negative = *self.peek() == Tok::Minus;
                self.bump();
                match *self.peek() {
                    Tok::Num(v) => {
                        self.bump();
                        Ok((Expr::Num(if negative { -v } else { v }), at))
                    }
                    _ => Err(self.unexpected(&format!("a number after the sign ({what})"))),
                }
            }
            Tok::LParen => {
                self.bump();
                let mut pos = self.pos;
                let e = expr::parse_paren(&self.toks, &mut pos, &self.vars)
                    .map_err(|e| self.error_at(e.offset, e.message))?;
                self.pos = pos.min(self.toks.len() - 1);
                Ok((e, at))
            }
            _ => Err(self.unexpected(&format!("a number ({what})"))),
        }
    }

    /// A Real: evaluated now; time-varying expressions are refused.
    pub fn real(&mut self, what: &str) -> PResult<f64> {
        let (e, at) = self.areal(what)?;
        if e.varies() {
            return Err(self.error_at(
                at,
                format!("illegal expression use: {what} cannot vary with time (only transformations and define can)"),
            ));
        }
        e.eval_checked(self.time0, 0.0)
            .map_err(|e| self.error_at(e.offset, e.message))
    }

    /// A Real that must also fit the single precision of the scene model.
    pub fn real32(&mut self, what: &str) -> PResult<f32> {
        let at = self.offset();
        let v = self.real(what)?;
        let f = v as f32;
        if !f.is_finite() {
            return Err(self.error_at(at, format!("{what} {v} is out of range")));
        }
        Ok(f)
    }

    /// An Integer: a Real truncated towards zero.
    pub fn int(&mut self, what: &str) -> PResult<i64> {
        Ok(self.real(what)?.trunc() as i64)
    }

    pub fn dvec(&mut self, what: &str) -> PResult<DVec3> {
        let x = self.real(&format!("{what} x"))?;
        let y = self.real(&format!("{what} y"))?;
        let z = self.real(&format!("{what} z"))?;
        Ok(DVec3::new(x, y, z))
    }

    pub fn vec3(&mut self, what: &str) -> PResult<Vec3> {
        let x = self.real32(&format!("{what} x"))?;
        let y = self.real32(&format!("{what} y"))?;
        let z = self.real32(&format!("{what} z"))?;
        Ok(Vec3::new(x, y, z))
    }

    pub fn colour(&mut self, what: &str) -> PResult<Color> {
        let r = self.real32(&format!("{what} red"))?;
        let g = self.real32(&format!("{what} green"))?;
        let b = self.real32(&format!("{what} blue"))?;
        Ok(Color::new(r, g, b))
    }

    /// One Real (a grey) or a colour (3.5).
    pub fn intensity(&mut self, what: &str) -> PResult<Color> {
        let r = self.real32(what)?;
        if !self.at_real() {
            return Ok(Color::splat(r));
        }
        let g = self.real32(&format!("{what} green"))?;
        let b = self.real32(&format!("{what} blue"))?;
        Ok(Color::new(r, g, b))
    }

    // ---- statements ----

    fn statement(&mut self) -> PResult<()> {
        let at = self.offset();
        let Some(k) = self.peek_kw() else {
            if self.at_object() {
                return self.instance_statement();
            }
            return Err(self.unexpected("a statement"));
        };
        match k {
            Kw::Eyep
            | Kw::Lookp
            | Kw::Up
            | Kw::Fov
            | Kw::Aperture
            | Kw::Focaldist
            | Kw::Eyesep
            | Kw::Screen
            | Kw::Window
            | Kw::Crop => self.view_statement(k),
            Kw::Sample
            | Kw::Filter
            | Kw::Contrast
            | Kw::Cutoff
            | Kw::Maxdepth
            | Kw::Background
            | Kw::Outfile
            | Kw::Report
            | Kw::Shadowtransp
            | Kw::Frames
            | Kw::Starttime
            | Kw::Framelength
            | Kw::Shutter => self.option_statement(k),
            Kw::Print => self.print_statement(),
            Kw::Define => self.define_statement(),
            Kw::Light => self.light_statement(),
            Kw::Atmosphere => self.atmosphere_statement(),
            Kw::Surface | Kw::Applysurf | Kw::Name => self.block_item(),
            Kw::End => Err(self.error_at(at, "'end' without a block to end")),
            _ if self.at_object() => self.instance_statement(),
            _ => Err(self.unexpected("a statement")),
        }
    }

    /// An item allowed both at top level and inside blocks (4).
    pub fn block_item(&mut self) -> PResult<()> {
        match self.peek_kw() {
            Some(Kw::Surface) => self.surface_statement(),
            Some(Kw::Applysurf) => self.applysurf_statement(),
            Some(Kw::Name) => self.name_statement(),
            _ if self.at_object() => self.instance_statement(),
            _ => Err(self.unexpected(
                "an object, 'surface', 'applysurf', 'name' or 'end' (only these are allowed inside a block)",
            )),
        }
    }

    /// Parses an instance and adds it to the innermost block.
    fn instance_statement(&mut self) -> PResult<()> {
        if let Some(item) = self.instance()? {
            self.add_item(item);
        }
        Ok(())
    }

    pub fn add_item(&mut self, item: Item) {
        match self.blocks.last_mut() {
            Some(b) if b.kind != BlockKind::World => b.children.push(item),
            _ => self.b.add(item.node),
        }
    }

    /// Whether an object (11.1) starts here.
    pub fn at_object(&self) -> bool {
        match self.peek() {
            Tok::Kw(k) => matches!(
                k,
                Kw::Sphere
                    | Kw::Box
                    | Kw::Plane
                    | Kw::Disc
                    | Kw::Cylinder
                    | Kw::Cone
                    | Kw::Torus
                    | Kw::Poly
                    | Kw::Triangle
                    | Kw::Triangleuv
                    | Kw::Blob
                    | Kw::Heightfield
                    | Kw::List
                    | Kw::Grid
                    | Kw::Union
                    | Kw::Intersect
                    | Kw::Difference
                    | Kw::Object
            ),
            Tok::Ident(s) => s == "hyperboloid",
            _ => false,
        }
    }
}
