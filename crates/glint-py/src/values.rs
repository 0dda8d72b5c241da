//! Numbers, points and colours from Python arguments: any sequence of
//! numbers (a tuple, a list, a numpy array), checked finite, each error a
//! `TypeError` or `ValueError` naming the argument.

use glint::{Color, Vec3};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// A finite real number.
pub fn real(name: &str, value: f64) -> PyResult<f32> {
    if !value.is_finite() {
        return Err(PyValueError::new_err(format!(
            "{name}: {value} is not a finite number"
        )));
    }
    Ok(value as f32)
}

/// Three finite numbers.
pub fn vec3(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec3> {
    let [x, y, z] = numbers::<3>(name, value)?;
    Ok(Vec3::new(x as f32, y as f32, z as f32))
}

/// A colour: three numbers, or one for a grey.
pub fn color(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Color> {
    if let Ok(v) = value.extract::<f64>() {
        return Ok(Color::splat(real(name, v)?));
    }
    vec3(name, value)
}

/// Exactly `N` finite numbers.
pub fn numbers<const N: usize>(name: &str, value: &Bound<'_, PyAny>) -> PyResult<[f64; N]> {
    let v: Vec<f64> = value
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{name}: expected a sequence of {N} numbers")))?;
    let Ok(a) = <[f64; N]>::try_from(v.as_slice()) else {
        return Err(PyValueError::new_err(format!(
            "{name}: expected {N} numbers, got {}",
            v.len()
        )));
    };
    if let Some(bad) = a.iter().find(|x| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name}: {bad} is not a finite number"
        )));
    }
    Ok(a)
}

/// A list of points: any sequence of 3-number sequences (an N × 3 array).
pub fn points(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<Vec3>> {
    let items: Vec<Bound<'_, PyAny>> = value
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{name}: expected a sequence of points")))?;
    items
        .iter()
        .enumerate()
        .map(|(i, p)| vec3(&format!("{name}[{i}]"), p))
        .collect()
}
