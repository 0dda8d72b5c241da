//! Viewing (spec 5.1), render options (6), `print` (6.13), `define` (3.3)
//! and `atmosphere` (9), and the end of the parse: the camera checks of
//! 5.1, the default light of 7.8, lights handed over in Rayshade's reverse
//! order (7.1), and the warnings for what glint keeps but does not render
//! yet. Rayshade's −1 for "not set" (5.1) is honoured wherever it has it.

use super::lexer::{Kw, Tok};
use super::parser::{PResult, Parser};
use crate::math::{Color, Vec3};
use crate::scene::{Atmosphere, AtmosphereEffect, Camera, Filter, Light, Projection};

/// The largest `screen` size accepted (checked before anything is sized
/// from it).
pub const MAX_SCREEN: i64 = 65536;

/// Viewing statements, last one wins (`window`: first one), each with the
/// offset of its statement for the checks at the end.
#[derive(Default)]
pub struct View {
    eyep: Option<(Vec3, usize)>,
    lookp: Option<(Vec3, usize)>,
    up: Option<(Vec3, usize)>,
    fov: Option<(f32, Option<f32>)>,
    aperture: Option<(f32, usize)>,
    focaldist: Option<f32>,
    eyesep: Option<f32>,
    screen: Option<(u32, u32)>,
    window: Option<([i64; 4], usize)>,
    background: Option<Color>,
    frames: Option<(u32, usize)>,
}

/// `crop` as kept: clamped to 0..1 and each pair sorted, as Rayshade does
/// (5.5).
pub(crate) fn crop_as_read(c: [f64; 4]) -> [f64; 4] {
    let c = c.map(|x| x.clamp(0.0, 1.0));
    [
        c[0].min(c[1]),
        c[0].max(c[1]),
        c[2].min(c[3]),
        c[2].max(c[3]),
    ]
}

impl Parser<'_> {
    pub(super) fn view_statement(&mut self, k: Kw) -> PResult<()> {
        let at = self.offset();
        self.bump();
        match k {
            Kw::Eyep => {
                let p = self.vec3("eyep")?;
                self.view.eyep = Some((p, at));
                let t_at = self.offset();
                if self.at_transform() {
                    // The grammar allows them; Rayshade ignores them (5.1).
                    self.transforms()?;
                    self.warn_at(
                        t_at,
                        "transformations after eyep are ignored (as in Rayshade)",
                    );
                }
            }
            Kw::Lookp => self.view.lookp = Some((self.vec3("lookp")?, at)),
            Kw::Up => self.view.up = Some((self.vec3("up")?, at)),
            Kw::Fov => {
                let h_at = self.offset();
                let h = self.real32("horizontal field of view")?;
                if !(h > 0.0 && h < 180.0) {
                    return Err(self.error_at(
                        h_at,
                        format!("the field of view must be between 0 and 180 degrees, not {h}"),
                    ));
                }
                let mut v = None;
                if self.at_real() {
                    let v_at = self.offset();
                    let x = self.real32("vertical field of view")?;
                    if x != -1.0 {
                        if !(x > 0.0 && x < 180.0) {
                            return Err(self.error_at(v_at, format!("the vertical field of view must be between 0 and 180 degrees, not {x}")));
                        }
                        v = Some(x);
                    }
                }
                self.view.fov = Some((h, v));
            }
            Kw::Aperture => {
                let a = self.real32("aperture")?;
                if a < 0.0 {
                    return Err(
                        self.error_at(at, format!("the aperture must not be negative, not {a}"))
                    );
                }
                self.view.aperture = Some((a, at));
            }
            Kw::Focaldist => {
                let f = self.real32("focal distance")?;
                self.view.focaldist = match f {
                    -1.0 => None,
                    f if f > 0.0 => Some(f),
                    _ => {
                        return Err(self
                            .error_at(at, format!("the focal distance must be positive, not {f}")))
                    }
                };
            }
            Kw::Eyesep => {
                let s = self.real32("eye separation")?;
                self.view.eyesep = if s == -1.0 { None } else { Some(s) };
            }
            Kw::Screen => {
                let x_at = self.offset();
                let x = self.int("screen width")?;
                let y_at = self.offset();
                let y = self.int("screen height")?;
                for (v, o, what) in [(x, x_at, "width"), (y, y_at, "height")] {
                    if v != -1 && !(1..=MAX_SCREEN).contains(&v) {
                        return Err(self.error_at(
                            o,
                            format!("the screen {what} must be 1 to {MAX_SCREEN} pixels, not {v}"),
                        ));
                    }
                }
                if x != -1 && y != -1 {
                    self.view.screen = Some((x as u32, y as u32));
                }
            }
            Kw::Window => {
                let mut w = [0; 4];
                for (i, what) in ["window xmin", "window xmax", "window ymin", "window ymax"]
                    .iter()
                    .enumerate()
                {
                    w[i] = self.int(what)?;
                }
                if w.iter().any(|&v| v < 0) || w[0] > w[1] || w[2] > w[3] {
                    return Err(self.error_at(
                        at,
                        "the window must have 0 <= xmin <= xmax and 0 <= ymin <= ymax",
                    ));
                }
                // Only the first window counts (5.1).
                self.view.window.get_or_insert((w, at));
            }
            Kw::Crop => {
                let mut c = [0.0; 4];
                for (i, what) in ["crop left", "crop right", "crop bottom", "crop top"]
                    .iter()
                    .enumerate()
                {
                    c[i] = self.real(what)?;
                }
                let c = crop_as_read(c);
                self.b.options().crop = Some(c);
            }
            _ => {}
        }
        Ok(())
    }

    pub(super) fn option_statement(&mut self, k: Kw) -> PResult<()> {
        let at = self.offset();
        self.bump();
        match k {
            Kw::Sample => {
                let n = self.int("samples per side")?;
                if n != -1 {
                    if !(1..=8).contains(&n) {
                        return Err(self.error_at(at, format!("sample must be 1 to 8, not {n}")));
                    }
                    self.b.options().samples = Some(n as u32);
                }
                if self.eat(Kw::Jitter) {
                    self.b.options().jitter = Some(true);
                } else if self.eat(Kw::Nojitter) {
                    self.b.options().jitter = Some(false);
                }
            }
            Kw::Filter => {
                let kind = if self.eat(Kw::Box) {
                    Filter::Box
                } else if self.eat(Kw::Gauss) {
                    Filter::Gauss
                } else {
                    return Err(self.unexpected("'box' or 'gauss' after filter"));
                };
                let mut width = None;
                if self.at_real() {
                    let w_at = self.offset();
                    let w = self.real("filter width")?;
                    if w != -1.0 {
                        if w.is_nan() || w <= 0.0 {
                            return Err(self.error_at(
                                w_at,
                                format!("the filter width must be positive, not {w}"),
                            ));
                        }
                        width = Some(w);
                    }
                }
                self.b.options().filter = Some((kind, width));
            }
            Kw::Contrast => {
                let c = self.colour("contrast")?;
                if c.x != -1.0 {
                    self.b.options().contrast = Some(c);
                }
            }
            Kw::Cutoff => {
                let c = self.intensity("cutoff")?;
                if c.x != -1.0 {
                    self.b.options().cutoff = Some(c);
                }
            }
            Kw::Maxdepth => {
                let n = self.int("maxdepth")?;
                self.b.options().max_depth = Some(n.clamp(0, u32::MAX as i64) as u32);
            }
            Kw::Background => self.view.background = Some(self.colour("background")?),
            Kw::Outfile => {
                let f_at = self.offset();
                let name = self.file_name("output file name")?;
                if self.b.options().outfile.is_some() {
                    self.warn_at(
                        f_at,
                        format!(
                            "outfile '{name}' ignored: an earlier outfile already set the name"
                        ),
                    );
                } else {
                    self.b.options().outfile = Some(name.into());
                }
            }
            Kw::Report => {
                if self.eat(Kw::Verbose) {
                    self.b.options().report_verbose = true;
                }
                if self.eat(Kw::Quiet) {
                    self.b.options().report_quiet = true;
                }
                if self.at_real() {
                    self.int("report frequency")?;
                }
                if self.at_file_name() {
                    // The statistics file: glint's reports go elsewhere.
                    self.file_name("statistics file name")?;
                }
            }
            Kw::Shadowtransp => self.b.options().shadow_transp_toggles += 1,
            Kw::Frames => {
                let n = self.int("frames")?;
                if !(1..=u32::MAX as i64).contains(&n) {
                    return Err(self.error_at(at, format!("frames must be at least 1, not {n}")));
                }
                self.b.options().frames = Some(n as u32);
                self.view.frames = Some((n as u32, at));
            }
            Kw::Starttime => {
                let t = self.real("start time")?;
                self.b.options().start_time = Some(t);
                self.start_time = t;
            }
            Kw::Framelength => self.b.options().frame_length = Some(self.real("frame length")?),
            Kw::Shutter => {
                let s = self.real("shutter")?;
                self.b.options().shutter = Some(s);
            }
            _ => {}
        }
        Ok(())
    }

    pub(super) fn print_statement(&mut self) -> PResult<()> {
        self.bump();
        let v = self.real("the value to print")?;
        self.messages.push(format!("{v:.6}"));
        Ok(())
    }

    pub(super) fn define_statement(&mut self) -> PResult<()> {
        self.bump();
        let at = self.offset();
        let Tok::Ident(name) = self.peek().clone() else {
            return Err(self.unexpected("a variable name after define"));
        };
        self.bump();
        let (e, _) = self.areal(&format!("the value of {name}"))?;
        self.vars
            .define(&name, e, at)
            .map_err(|e| self.error_at(e.offset, e.message))
    }

    pub(super) fn atmosphere_statement(&mut self) -> PResult<()> {
        self.bump();
        let mut index = self.atmosphere.as_ref().map_or(1.0, |a| a.index);
        if self.at_real() {
            let i_at = self.offset();
            index = self.real("atmosphere index")?;
            if index.is_nan() || index <= 0.0 {
                return Err(self.error_at(
                    i_at,
                    format!("the atmosphere index must be positive, not {index}"),
                ));
            }
            if index.fract() != 0.0 {
                self.warn_at(i_at, format!("Rayshade reads the atmosphere index as an integer ({}); glint uses {index}", index.trunc()));
            }
        }
        let mut effects = Vec::new();
        loop {
            let effect = match self.peek_kw() {
                Some(Kw::Fog) => {
                    self.bump();
                    AtmosphereEffect::Fog {
                        color: self.colour("fog colour")?,
                        thinness: self.colour("fog thinness")?,
                    }
                }
                Some(Kw::Mist) => {
                    self.bump();
                    AtmosphereEffect::Mist {
                        color: self.colour("mist colour")?,
                        thinness: self.colour("mist thinness")?,
                        zero: self.real("mist zero")?,
                        scale: self.real("mist scale")?,
                    }
                }
                Some(Kw::Fogdeck) => {
                    self.bump();
                    AtmosphereEffect::FogDeck {
                        altitude: self.real("fogdeck altitude")?,
                        offset: self.real("fogdeck offset")?,
                        scale: self.dvec("fogdeck scale")?.to_array(),
                        chaoscale: self.real("fogdeck chaoscale")?,
                        octaves: self
                            .int("fogdeck octaves")?
                            .clamp(i32::MIN as i64, i32::MAX as i64)
                            as i32,
                        color: self.colour("fogdeck colour")?,
                        thinness: self.colour("fogdeck thinness")?,
                    }
                }
                _ => break,
            };
            effects.push(effect);
        }
        self.atmosphere = Some(Atmosphere { index, effects });
        Ok(())
    }

    /// Hands what the file set in any order to the builder.
    pub(super) fn finish(&mut self) -> PResult<()> {
        let end = self.offset();
        let v = std::mem::take(&mut self.view);
        let mut camera = Camera::rayshade_default();
        if let Some((p, _)) = v.eyep {
            camera.from = p;
        }
        if let Some((p, _)) = v.lookp {
            camera.at = p;
        }
        if let Some((u, _)) = v.up {
            camera.up = u;
        }
        if let Some((h, vert)) = v.fov {
            camera.angle = h;
            camera.projection = Projection::Rayshade { vertical: vert };
        }
        if let Some((w, h)) = v.screen {
            camera.width = w;
            camera.height = h;
        }
        camera.aperture = v.aperture.map_or(0.0, |a| a.0);
        camera.focal_distance = v.focaldist;
        camera.eye_separation = v.eyesep;
        let at_of = |x: Option<(Vec3, usize)>| x.map(|(_, o)| o);
        let d = camera.at - camera.from;
        if d.length() < 1e-5 {
            let o = at_of(v.eyep).max(at_of(v.lookp)).unwrap_or(end);
            return Err(self.error_at(o, "eyep and lookp are the same point"));
        }
        if d.normalize().cross(camera.up).length() < 1e-5 {
            let o = at_of(v.up)
                .or(at_of(v.eyep).max(at_of(v.lookp)))
                .unwrap_or(end);
            return Err(self.error_at(
                o,
                "the up vector is zero or parallel to the viewing direction",
            ));
        }
        if let Some((w, o)) = v.window {
            if w[1] >= camera.width as i64 || w[3] >= camera.height as i64 {
                return Err(self.error_at(
                    o,
                    format!(
                        "the window lies outside the {} x {} screen",
                        camera.width, camera.height
                    ),
                ));
            }
            self.b.options().window = Some(w.map(|x| x as u32));
        }
        let background = v.background.unwrap_or(Color::ZERO);
        self.b.view(&camera);
        self.b.background(background);
        if self.lights.is_empty() {
            // 7.8: the ambient light does not count.
            self.lights.push(Light::rayshade_default());
        }
        for light in self.lights.iter().rev() {
            self.b.light(light);
        }
        if let Some(a) = self.atmosphere.take() {
            self.b.atmosphere(a);
        }
        Ok(())
    }
}
