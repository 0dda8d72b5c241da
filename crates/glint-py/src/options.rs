//! The keyword arguments of `glint.render`, checked and turned into what
//! the library takes: the same options as the command line's `render`,
//! with the same defaults and limits, each error a `ValueError` naming
//! its option.

use glint::accel::AccelOptions;
use glint::formats::load::{parse_define, LoadOptions};
use glint::formats::nff::NffOptions;
use glint::render::{SettingsOverrides, ShadowCacheMode};
use glint::{AccelKind, CompileOptions, PolygonMode, RenderSettings, Scene, TriangleTest};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::bad_option;

/// How to trace: everything but where the scene comes from.
pub struct TraceOptions {
    /// Size, sampling, depth, threads, shadow cache: the scene's own unless set.
    pub overrides: SettingsOverrides,
    pub accel: AccelKind,
    pub accel_options: AccelOptions,
    pub compile: CompileOptions,
}

/// An option's value parsed by the library's own names (`"bvh"`, ...).
pub fn named<T>(name: &str, value: &str) -> PyResult<T>
where
    T: std::str::FromStr<Err = glint::Error>,
{
    value.parse().map_err(|e: glint::Error| bad_option(name, e))
}

/// A whole number within `range`, as the command line's limits.
pub fn bounded(
    name: &str,
    value: Option<u32>,
    range: std::ops::RangeInclusive<u32>,
) -> PyResult<Option<u32>> {
    match value {
        Some(v) if !range.contains(&v) => Err(bad_option(
            name,
            format!("{v} is not in {}..={}", range.start(), range.end()),
        )),
        v => Ok(v),
    }
}

/// `grid_res`: N or (X, Y, Z), whole numbers from 1.
pub fn grid_resolution(value: Option<&Bound<'_, PyAny>>) -> PyResult<Option<[u32; 3]>> {
    let Some(v) = value else {
        return Ok(None);
    };
    let res = if let Ok(n) = v.extract::<u32>() {
        [n; 3]
    } else if let Ok(xyz) = v.extract::<[u32; 3]>() {
        xyz
    } else {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "grid_res: expected an int or a tuple of three ints",
        ));
    };
    if res.contains(&0) {
        return Err(bad_option("grid_res", "cells per axis start at 1"));
    }
    Ok(Some(res))
}

impl TraceOptions {
    /// Checks the combination, as the command line does, before any work.
    pub fn check(&self) -> PyResult<()> {
        self.accel_options
            .validate()
            .map_err(|e| bad_option("grid_res/grid_density", e))?;
        if self.accel != AccelKind::Grid {
            if self.accel_options.has_grid_options() {
                return Err(bad_option(
                    "grid_res/grid_density",
                    format!("apply to accel='grid', not '{}'", self.accel),
                ));
            }
            if self.overrides.shadow_cache == ShadowCacheMode::Voxel {
                return Err(bad_option(
                    "shadow_cache",
                    format!(
                        "'voxel' needs accel='grid' (not '{}'); use 'object'",
                        self.accel
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The render settings for `scene`: its own, then these options.
    pub fn settings(&self, scene: &Scene) -> RenderSettings {
        RenderSettings::for_scene_with(scene, &self.overrides)
    }
}

/// How to read a scene file: `defines`, `include`, `strict`, `lenient`.
pub fn load_options(
    defines: Option<&Bound<'_, PyAny>>,
    include: Option<Vec<std::path::PathBuf>>,
    strict: bool,
    lenient: bool,
) -> PyResult<LoadOptions> {
    let defines = match defines {
        None => Vec::new(),
        Some(d) => {
            if let Ok(map) = d.cast::<pyo3::types::PyDict>() {
                let mut out = Vec::new();
                for (k, v) in map.iter() {
                    let name: String = k.extract().map_err(|_| {
                        pyo3::exceptions::PyTypeError::new_err("defines: names must be str")
                    })?;
                    out.push((name, v.str()?.to_string()));
                }
                out
            } else {
                let names: Vec<String> = d.extract().map_err(|_| {
                    pyo3::exceptions::PyTypeError::new_err(
                        "defines: expected a dict of NAME: value or a list of NAME or NAME=VALUE strings",
                    )
                })?;
                names.iter().map(|n| parse_define(n)).collect()
            }
        }
    };
    Ok(LoadOptions {
        nff: NffOptions { lenient, strict },
        defines,
        include_dirs: include.unwrap_or_default(),
        strict,
        ..LoadOptions::default()
    })
}

/// `polygons` and `triangle_test`.
pub fn compile_options(polygons: &str, triangle_test: &str) -> PyResult<CompileOptions> {
    Ok(CompileOptions {
        polygons: named::<PolygonMode>("polygons", polygons)?,
        triangle_test: named::<TriangleTest>("triangle_test", triangle_test)?,
    })
}

/// A distance keyword: finite and 0 or more.
pub fn length(name: &str, v: Option<f32>) -> PyResult<Option<f32>> {
    match v {
        Some(d) if !(d.is_finite() && d >= 0.0) => Err(PyValueError::new_err(format!(
            "{name}: {d} is not a distance of 0 or more"
        ))),
        _ => Ok(v),
    }
}

/// `contrast=`: "off", one threshold, or three (r, g, b), each 0 or more.
pub fn contrast_of(v: &Bound<'_, PyAny>) -> PyResult<Option<glint::Color>> {
    let bad =
        || PyValueError::new_err("contrast: expected 'off', a number or (r, g, b), each 0 or more");
    if let Ok(s) = v.extract::<String>() {
        return if s == "off" { Ok(None) } else { Err(bad()) };
    }
    let c = if let Ok(x) = v.extract::<f32>() {
        glint::Color::splat(x)
    } else {
        match v.extract::<Vec<f32>>().map_err(|_| bad())?.as_slice() {
            [r, g, b] => glint::Color::new(*r, *g, *b),
            _ => return Err(bad()),
        }
    };
    if !(c.is_finite() && c.min_element() >= 0.0) {
        return Err(bad());
    }
    Ok(Some(c))
}

/// `filter=`: "box" or "gauss", "KIND:WIDTH", or (kind, width in pixels).
pub fn filter_of(v: &Bound<'_, PyAny>) -> PyResult<glint::render::PixelFilter> {
    let text = match v.extract::<String>() {
        Ok(text) => text,
        Err(_) => {
            let (kind, width) = v.extract::<(String, f64)>().map_err(|_| {
                PyValueError::new_err("filter: expected 'box', 'gauss' or (kind, width)")
            })?;
            format!("{kind}:{width}")
        }
    };
    glint::render::PixelFilter::parse(&text)
        .map_err(|e| PyValueError::new_err(format!("filter: {e}")))
}
