//! Image files from Python: `glint.write_image` writes a float array in
//! any format the command line writes, with the same bytes, and
//! `glint.read_image` reads one back as float32.

use std::path::PathBuf;

use glint::formats::image::{read_image as read_file, write_image_with, BitDepth, WriteOptions};
use glint::math::Color;
use glint::Image;
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::to_py;

/// Writes `image` (height × width × 3, any float type, linear) to `path`
/// in the format its extension names (.png, .ppm, .pgm, .pfm, .exr,
/// .rle), as `glint render -o path` writes it; `grey` for luminance only,
/// `bit_depth` 16 for PNG and PPM. Written atomically: a failure leaves no
/// file.
#[pyfunction]
#[pyo3(signature = (path, image, *, grey = false, bit_depth = 8))]
pub fn write_image(
    py: Python<'_>,
    path: PathBuf,
    image: PyReadonlyArrayDyn<'_, f32>,
    grey: bool,
    bit_depth: u32,
) -> PyResult<()> {
    let bit_depth = match bit_depth {
        8 => BitDepth::Eight,
        16 => BitDepth::Sixteen,
        other => {
            return Err(PyValueError::new_err(format!(
                "bit_depth: {other} is not 8 or 16"
            )))
        }
    };
    let shape = image.shape().to_vec();
    let [height, width, 3] = shape[..] else {
        return Err(PyValueError::new_err(format!(
            "image: expected an array of height x width x 3, not of shape {shape:?}"
        )));
    };
    if width == 0 || height == 0 || width > 65536 || height > 65536 {
        return Err(PyValueError::new_err(format!(
            "image: {width} x {height} is not an image size glint writes (1 to 65536 a side)"
        )));
    }
    let values: Vec<f32> = image.as_array().iter().copied().collect();
    let pixels = values
        .chunks_exact(3)
        .map(|c| Color::new(c[0], c[1], c[2]))
        .collect();
    let image = Image {
        width: width as u32,
        height: height as u32,
        pixels,
    };
    let options = WriteOptions { grey, bit_depth };
    py.detach(|| write_image_with(&image, &path, &options))
        .map_err(|e| to_py(py, e))
}

/// Reads an image file of any format glint writes as a float32 array of
/// height × width × 3 (grey files give equal channels).
#[pyfunction]
pub fn read_image<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let image = py.detach(|| read_file(&path)).map_err(|e| to_py(py, e))?;
    crate::image_array(py, &image)
}
