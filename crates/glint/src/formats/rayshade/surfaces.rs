//! Surfaces (spec 8): attribute lists starting from the fresh surface
//! (8.2 b), named surfaces and modified copies of them, `cursurf` (the
//! current surface of the innermost block, or the default surface 8.2 a),
//! `surface Name [surface]` definitions and `applysurf`. Every attribute
//! list and every `surface` statement registers one surface with the
//! builder; a bare name or `cursurf` refers to an existing one (the
//! default surface is registered the first time `cursurf` needs it).

use std::collections::HashMap;

use super::lexer::{Kw, Tok};
use super::parser::{PResult, Parser};
use crate::scene::{Surface, SurfaceId, EPS};

/// A surface as a node will carry it, with its attributes (kept for
/// modified copies).
#[derive(Clone, Debug, PartialEq)]
pub struct SurfRef {
    pub id: SurfaceId,
    pub surface: Surface,
}

#[derive(Default)]
pub struct SurfaceTable {
    names: HashMap<String, SurfRef>,
    default: Option<SurfaceId>,
}

impl SurfaceTable {
    pub fn get(&self, name: &str) -> Option<&SurfRef> {
        self.names.get(name)
    }
}

fn is_attribute(k: Kw) -> bool {
    matches!(
        k,
        Kw::Ambient
            | Kw::Diffuse
            | Kw::Specular
            | Kw::Specpow
            | Kw::Body
            | Kw::Extinct
            | Kw::Reflect
            | Kw::Transp
            | Kw::Index
            | Kw::Translu
            | Kw::Noshadow
    )
}

impl Parser<'_> {
    pub fn at_attribute(&self) -> bool {
        self.peek_kw().is_some_and(is_attribute)
    }

    /// Whether a surface specification starts here (8.3).
    pub fn at_surface(&self) -> bool {
        self.at_attribute()
            || self.peek_kw() == Some(Kw::Cursurf)
            || matches!(self.peek(), Tok::Ident(_))
    }

    /// Attributes into `s`, as long as they come.
    fn attributes(&mut self, s: &mut Surface) -> PResult<()> {
        while let Some(k) = self.peek_kw().filter(|&k| is_attribute(k)) {
            self.bump();
            match k {
                Kw::Ambient => s.ambient = self.colour("ambient colour")?,
                Kw::Diffuse => s.diffuse = self.colour("diffuse colour")?,
                Kw::Specular => s.specular = self.colour("specular colour")?,
                Kw::Specpow => s.specpow = self.real32("specpow")?,
                Kw::Body => s.body = self.colour("body colour")?,
                Kw::Extinct => s.extinct = self.real32("extinct")?,
                Kw::Reflect => s.reflect = self.real32("reflect")?,
                Kw::Transp => s.transp = self.real32("transp")?,
                Kw::Index => s.index = self.real32("index")?,
                Kw::Translu => {
                    s.translucency = self.real32("translucency")?;
                    s.translucent_color = self.colour("translucent colour")?;
                    s.translucent_power = self.real32("translucent highlight exponent")?;
                }
                _ => s.noshadow = true,
            }
        }
        Ok(())
    }

    fn register(&mut self, surface: Surface) -> SurfRef {
        SurfRef {
            id: self.b.surface(surface.clone()),
            surface,
        }
    }

    /// The current surface of the innermost block, else the default
    /// surface (8.5: enclosing blocks are not consulted).
    fn cursurf(&mut self) -> SurfRef {
        if let Some(s) = self.blocks.last().and_then(|b| b.current.clone()) {
            return s;
        }
        let surface = Surface::default_surface();
        let id = match self.surfaces.default {
            Some(id) => id,
            None => {
                let id = self.b.surface(surface.clone());
                self.surfaces.default = Some(id);
                id
            }
        };
        SurfRef { id, surface }
    }

    /// A surface specification (8.3); `what` names where it is expected.
    pub fn surface_spec(&mut self, what: &str) -> PResult<SurfRef> {
        match self.surface_value(what)? {
            (Some(r), _) => Ok(r),
            (None, s) => Ok(self.register(s)),
        }
    }

    /// A surface specification's value, and the surface it is when it is
    /// an existing one (a name or `cursurf` without attributes); new
    /// attribute lists are left for the caller to register.
    fn surface_value(&mut self, what: &str) -> PResult<(Option<SurfRef>, Surface)> {
        let base = match self.peek().clone() {
            _ if self.at_attribute() => {
                let mut s = Surface::fresh();
                self.attributes(&mut s)?;
                return Ok((None, s));
            }
            Tok::Kw(Kw::Cursurf) => {
                self.bump();
                self.cursurf()
            }
            Tok::Ident(name) => {
                let at = self.offset();
                self.bump();
                match self.surfaces.get(&name) {
                    Some(s) => s.clone(),
                    None => return Err(self.error_at(at, format!("undefined surface '{name}'"))),
                }
            }
            _ => {
                return Err(self.unexpected(&format!(
                    "a surface ({what}: attributes, a surface name or cursurf)"
                )))
            }
        };
        if !self.at_attribute() {
            let s = base.surface.clone();
            return Ok((Some(base), s));
        }
        let mut s = base.surface;
        self.attributes(&mut s)?;
        Ok((None, s))
    }

    /// The optional surface after a primitive keyword: absent when the
    /// numbers start at once (8.7).
    pub fn optional_surface(&mut self, what: &str) -> PResult<Option<SurfRef>> {
        if self.at_real() {
            return Ok(None);
        }
        if !self.at_surface() {
            return Err(self.unexpected(&format!("the {what}'s numbers or its surface")));
        }
        self.surface_spec(what).map(Some)
    }

    /// `surface Name [surface]` (8.4).
    pub(super) fn surface_statement(&mut self) -> PResult<()> {
        self.bump();
        let at = self.offset();
        let Tok::Ident(name) = self.peek().clone() else {
            return Err(self.unexpected("a surface name after 'surface'"));
        };
        self.bump();
        let spec_follows = match self.peek() {
            Tok::Ident(s) => s != "hyperboloid" || self.surfaces.get(s).is_some(),
            _ => self.at_surface(),
        };
        let surface = if spec_follows {
            self.surface_value("the definition")?.1
        } else {
            Surface::fresh()
        };
        if surface.transp > EPS && surface.index <= 0.0 {
            return Err(self.error_at(
                at,
                format!(
                    "surface '{name}' is transparent with index {} (it must be positive)",
                    surface.index
                ),
            ));
        }
        if self.surfaces.get(&name).is_some() {
            self.warn_at(at, format!("surface '{name}' redefined"));
        }
        let r = self.register(surface);
        self.surfaces.names.insert(name, r);
        Ok(())
    }

    /// `applysurf surface` (8.5): the current surface of this block.
    pub(super) fn applysurf_statement(&mut self) -> PResult<()> {
        self.bump();
        let s = self.surface_spec("after applysurf")?;
        if let Some(b) = self.blocks.last_mut() {
            b.current = Some(s);
        }
        Ok(())
    }

    /// The surface an object without its own gets: its block's current one.
    pub fn current_surface(&self) -> Option<SurfaceId> {
        self.blocks
            .last()
            .and_then(|b| b.current.as_ref())
            .map(|s| s.id)
    }
}
