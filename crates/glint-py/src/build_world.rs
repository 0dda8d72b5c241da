//! Building a scene's surroundings from Python, named after the Rayshade
//! statements they stand for: `camera` (eyep, lookp, up, fov, screen,
//! aperture, focaldist, eyesep), `light`, `surface`, `background`,
//! `ambient`. Each checks what the Rayshade reader checks, with the
//! argument's name in the error.

use glint::scene::{LightKind, Projection, Surface, EPS};
use glint::Light;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::handles::PySurface;
use crate::scene::PyScene;
use crate::values::{color, real, vec3};

/// The reader's limit on an area light's cells.
const MAX_AREA_CELLS: u32 = glint::formats::rayshade::MAX_AREA_CELLS as u32;

fn bad(message: String) -> PyErr {
    PyValueError::new_err(message)
}

#[pymethods]
impl PyScene {
    /// Sets the camera; what is not given keeps its value. `fov` is the
    /// horizontal field of view in degrees, `vfov` the vertical one
    /// (Rayshade's `fov H V`; without it the pixels are square).
    #[pyo3(signature = (*, eye = None, look = None, up = None, fov = None, vfov = None,
        width = None, height = None, aperture = None, focaldist = None, eyesep = None))]
    #[allow(clippy::too_many_arguments)]
    fn camera(
        &mut self,
        eye: Option<&Bound<'_, PyAny>>,
        look: Option<&Bound<'_, PyAny>>,
        up: Option<&Bound<'_, PyAny>>,
        fov: Option<f64>,
        vfov: Option<f64>,
        width: Option<u32>,
        height: Option<u32>,
        aperture: Option<f64>,
        focaldist: Option<f64>,
        eyesep: Option<f64>,
    ) -> PyResult<()> {
        self.building()?;
        let mut c = self.base.camera;
        if let Some(v) = eye {
            c.from = vec3("eye", v)?;
        }
        if let Some(v) = look {
            c.at = vec3("look", v)?;
        }
        if let Some(v) = up {
            c.up = vec3("up", v)?;
        }
        if fov.is_some() || vfov.is_some() {
            let h = real("fov", fov.unwrap_or(c.angle as f64))?;
            if !(h > 0.0 && h < 180.0) {
                return Err(bad(format!("fov: {h} is not between 0 and 180 degrees")));
            }
            let v = vfov.map(|v| real("vfov", v)).transpose()?;
            if let Some(v) = v.filter(|v| !(*v > 0.0 && *v < 180.0)) {
                return Err(bad(format!("vfov: {v} is not between 0 and 180 degrees")));
            }
            c.angle = h;
            c.projection = Projection::Rayshade { vertical: v };
        }
        for (name, v) in [("width", width), ("height", height)] {
            if let Some(v) = v.filter(|v| !(1..=65536).contains(v)) {
                return Err(bad(format!("{name}: {v} is not in 1..=65536")));
            }
        }
        c.width = width.unwrap_or(c.width);
        c.height = height.unwrap_or(c.height);
        if let Some(a) = aperture {
            c.aperture = real("aperture", a)?;
        }
        if let Some(f) = focaldist {
            c.focal_distance = Some(real("focaldist", f)?);
        }
        if let Some(e) = eyesep {
            c.eye_separation = Some(real("eyesep", e)?);
        }
        let d = c.at - c.from;
        if d.length() < 1e-5 {
            return Err(bad("eye and look are the same point".into()));
        }
        if d.normalize().cross(c.up).length() < 1e-5 {
            return Err(bad("up: zero or parallel to the viewing direction".into()));
        }
        self.base.camera = c;
        Ok(())
    }

    /// A light (Rayshade 7): `"point"` with `position`, `"directional"`
    /// with `direction` (towards the light), `"spot"` with `position`,
    /// `at`, `exponent` and optionally `inner`/`outer` angles,
    /// `"extended"` with `position` and `radius`, `"area"` with
    /// `corners=(p1, p2, p3)` and `cells=(nu, nv)`. `shadows=False` is
    /// Rayshade's `noshadow`.
    #[pyo3(signature = (kind, *, color = None, position = None, direction = None, at = None,
        exponent = 1.0, inner = None, outer = None, radius = None, corners = None,
        cells = None, shadows = true))]
    #[allow(clippy::too_many_arguments)]
    fn light(
        &mut self,
        kind: &str,
        color: Option<&Bound<'_, PyAny>>,
        position: Option<&Bound<'_, PyAny>>,
        direction: Option<&Bound<'_, PyAny>>,
        at: Option<&Bound<'_, PyAny>>,
        exponent: f64,
        inner: Option<f64>,
        outer: Option<f64>,
        radius: Option<f64>,
        corners: Option<(Bound<'_, PyAny>, Bound<'_, PyAny>, Bound<'_, PyAny>)>,
        cells: Option<(u32, u32)>,
        shadows: bool,
    ) -> PyResult<()> {
        self.building()?;
        let light_color = match color {
            Some(c) => crate::values::color("color", c)?,
            None => glint::Color::ONE,
        };
        let need = |name: &str, v: Option<&Bound<'_, PyAny>>| -> PyResult<glint::Vec3> {
            match v {
                Some(v) => vec3(name, v),
                None => Err(PyTypeError::new_err(format!(
                    "light('{kind}') needs {name}="
                ))),
            }
        };
        let kind = match kind {
            "point" => LightKind::Point {
                position: need("position", position)?,
            },
            "directional" => {
                let d = need("direction", direction)?;
                let Some(direction) = d.try_normalize() else {
                    return Err(bad("direction: must not be zero".into()));
                };
                LightKind::Directional { direction }
            }
            "extended" => LightKind::Extended {
                position: need("position", position)?,
                radius: real(
                    "radius",
                    radius
                        .ok_or_else(|| PyTypeError::new_err("light('extended') needs radius="))?,
                )?,
            },
            "spot" => {
                let position = need("position", position)?;
                let target = need("at", at)?;
                let inner = real("inner", inner.unwrap_or(180.0))?;
                let outer = real("outer", outer.unwrap_or(180.0))?;
                if inner > outer {
                    return Err(bad(format!(
                        "inner: {inner} exceeds the outer angle {outer}"
                    )));
                }
                if (target - position).length() == 0.0 {
                    return Err(bad("at: a spotlight's target equals its position".into()));
                }
                LightKind::Spot {
                    position,
                    at: target,
                    alpha: real("exponent", exponent)?,
                    inner,
                    outer,
                }
            }
            "area" => {
                let Some((p1, p2, p3)) = corners else {
                    return Err(PyTypeError::new_err(
                        "light('area') needs corners=(p1, p2, p3)",
                    ));
                };
                let (p1, p2, p3) = (
                    vec3("corners[0]", &p1)?,
                    vec3("corners[1]", &p2)?,
                    vec3("corners[2]", &p3)?,
                );
                let (nu, nv) = cells.unwrap_or((1, 1));
                if nu < 1 || nv < 1 || nu.saturating_mul(nv) > MAX_AREA_CELLS {
                    return Err(bad(format!(
                        "cells: ({nu}, {nv}) must be at least 1 each and at most {MAX_AREA_CELLS} in all"
                    )));
                }
                if (p2 - p1).cross(p3 - p1).length() == 0.0 {
                    return Err(bad(
                        "corners: the area light's edges are zero or parallel".into()
                    ));
                }
                self.lights.extend(Light::area_cells(
                    p1,
                    p2,
                    p3,
                    (nu, nv),
                    light_color,
                    shadows,
                ));
                return Ok(());
            }
            other => {
                return Err(bad(format!(
                    "kind: '{other}' is not point, directional, spot, extended or area"
                )))
            }
        };
        self.lights.push(Light {
            kind,
            color: light_color,
            casts_shadows: shadows,
        });
        Ok(())
    }

    /// A surface (Rayshade 8): every attribute starts as Rayshade's
    /// `surface NAME` leaves it (black, specpow 15, index 1, body white).
    /// `translucency=(amount, color, power)`; `shadows=False` is
    /// `noshadow`.
    #[pyo3(signature = (name, *, ambient = None, diffuse = None, specular = None,
        specpow = None, reflect = None, transp = None, body = None, extinct = None,
        index = None, translucency = None, shadows = true))]
    #[allow(clippy::too_many_arguments)]
    fn surface(
        &mut self,
        name: &str,
        ambient: Option<&Bound<'_, PyAny>>,
        diffuse: Option<&Bound<'_, PyAny>>,
        specular: Option<&Bound<'_, PyAny>>,
        specpow: Option<f64>,
        reflect: Option<f64>,
        transp: Option<f64>,
        body: Option<&Bound<'_, PyAny>>,
        extinct: Option<f64>,
        index: Option<f64>,
        translucency: Option<(f64, Bound<'_, PyAny>, f64)>,
        shadows: bool,
    ) -> PyResult<PySurface> {
        self.building()?;
        let mut s = Surface::fresh();
        for (slot, label, v) in [
            (&mut s.ambient, "ambient", ambient),
            (&mut s.diffuse, "diffuse", diffuse),
            (&mut s.specular, "specular", specular),
            (&mut s.body, "body", body),
        ] {
            if let Some(v) = v {
                *slot = color(label, v)?;
            }
        }
        for (slot, label, v) in [
            (&mut s.specpow, "specpow", specpow),
            (&mut s.reflect, "reflect", reflect),
            (&mut s.transp, "transp", transp),
            (&mut s.extinct, "extinct", extinct),
            (&mut s.index, "index", index),
        ] {
            if let Some(v) = v {
                *slot = real(label, v)?;
            }
        }
        if let Some((amount, c, power)) = translucency {
            s.translucency = real("translucency", amount)?;
            s.translucent_color = color("translucency colour", &c)?;
            s.translucent_power = real("translucency power", power)?;
        }
        s.noshadow = !shadows;
        if s.transp > EPS && s.index <= 0.0 {
            return Err(bad(format!(
                "index: surface '{name}' is transparent with index {} (it must be positive)",
                s.index
            )));
        }
        self.base.surfaces.push(s);
        Ok(PySurface {
            scene: self.serial,
            id: (self.base.surfaces.len() - 1) as u32,
            name: name.to_string(),
        })
    }

    /// The colour of rays that hit nothing.
    fn background(&mut self, color: &Bound<'_, PyAny>) -> PyResult<()> {
        self.building()?;
        self.base.background = crate::values::color("color", color)?;
        Ok(())
    }

    /// The global ambient light (Rayshade's `light COLOR ambient`).
    fn ambient(&mut self, color: &Bound<'_, PyAny>) -> PyResult<()> {
        self.building()?;
        self.base.ambient = crate::values::color("color", color)?;
        Ok(())
    }

    /// Fog in the air around everything (Rayshade's `atmosphere fog`): a
    /// ray's colour blends towards `color` with the distance it travels
    /// outside every object, half of it gone at `thinness` (per channel).
    fn fog(&mut self, color: &Bound<'_, PyAny>, thinness: &Bound<'_, PyAny>) -> PyResult<()> {
        self.building()?;
        let effect = glint::scene::AtmosphereEffect::Fog {
            color: crate::values::color("color", color)?,
            thinness: crate::values::color("thinness", thinness)?,
        };
        self.base.atmosphere.effects.push(effect);
        Ok(())
    }

    /// Mist (Rayshade's `atmosphere mist`): fog whose density is
    /// e^(zero − z/scale) at height z.
    #[pyo3(signature = (color, thinness, zero = 0.0, scale = 1.0))]
    fn mist(
        &mut self,
        color: &Bound<'_, PyAny>,
        thinness: &Bound<'_, PyAny>,
        zero: f64,
        scale: f64,
    ) -> PyResult<()> {
        self.building()?;
        crate::values::real("zero", zero)?;
        if !(scale.is_finite() && scale != 0.0) {
            return Err(PyValueError::new_err(format!(
                "scale: {scale} is not a finite height other than 0"
            )));
        }
        let effect = glint::scene::AtmosphereEffect::Mist {
            color: crate::values::color("color", color)?,
            thinness: crate::values::color("thinness", thinness)?,
            zero,
            scale,
        };
        self.base.atmosphere.effects.push(effect);
        Ok(())
    }

    /// What the scene asks of a render (Rayshade's `sample n [jitter]`,
    /// `contrast`, `filter`, `maxdepth`, `cutoff`); what is not given keeps
    /// its value. A render's keywords override them.
    #[pyo3(signature = (*, sample = None, jitter = None, contrast = None, filter = None,
        filter_width = None, maxdepth = None, cutoff = None))]
    #[allow(clippy::too_many_arguments)]
    fn options(
        &mut self,
        sample: Option<u32>,
        jitter: Option<bool>,
        contrast: Option<&Bound<'_, PyAny>>,
        filter: Option<&str>,
        filter_width: Option<f64>,
        maxdepth: Option<u32>,
        cutoff: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        self.building()?;
        if let Some(n) = sample {
            if !(1..=8).contains(&n) {
                return Err(PyValueError::new_err(format!(
                    "sample: {n} is not between 1 and 8 (n × n samples a pixel)"
                )));
            }
        }
        let filter = match filter {
            None => None,
            Some(name) => Some(glint::scene::Filter::named(name).ok_or_else(|| {
                PyValueError::new_err(format!("filter: {name:?} is not 'box' or 'gauss'"))
            })?),
        };
        if let Some(w) = filter_width.filter(|w| !(*w > 0.0 && w.is_finite())) {
            return Err(PyValueError::new_err(format!(
                "filter_width: {w} is not a positive number of pixels"
            )));
        }
        if filter_width.is_some() && filter.is_none() && self.base.options.filter.is_none() {
            return Err(PyValueError::new_err("filter_width: give the filter too"));
        }
        let o = &mut self.base.options;
        o.samples = sample.or(o.samples);
        o.jitter = jitter.or(o.jitter);
        if let Some(c) = contrast {
            o.contrast = Some(crate::values::color("contrast", c)?);
        }
        if let Some(kind) = filter.or(o.filter.map(|f| f.0)) {
            let width = filter_width.or(if filter.is_some() {
                None
            } else {
                o.filter.and_then(|f| f.1)
            });
            o.filter = Some((kind, width));
        }
        o.max_depth = maxdepth.or(o.max_depth);
        if let Some(c) = cutoff {
            o.cutoff = Some(crate::values::color("cutoff", c)?);
        }
        Ok(())
    }
}
