//! glint's errors as Python exceptions: a malformed scene is a
//! `glint.SceneError` (a `ValueError`) carrying `file`, `line`, `column`
//! and `message`; a file that cannot be read is an `OSError`
//! (`FileNotFoundError` when it is missing); a request that makes no sense
//! is a `ValueError`.

use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    _native,
    SceneError,
    PyValueError,
    "A scene that cannot be read: `file`, `line` and `column` (1-based) say where, `message` what."
);

/// The Python exception for a glint error.
pub fn to_py(py: Python<'_>, e: glint::Error) -> PyErr {
    let text = e.to_string();
    match e {
        glint::Error::Parse {
            file,
            line,
            column,
            message,
        } => {
            let err = SceneError::new_err(text);
            let value = err.value(py);
            // Setting attributes on a fresh exception object cannot fail
            // short of memory exhaustion; the message alone still says it all.
            let _ = value.setattr("file", file);
            let _ = value.setattr("line", line);
            let _ = value.setattr("column", column);
            let _ = value.setattr("message", message);
            err
        }
        glint::Error::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(text)
        }
        glint::Error::Io { .. } | glint::Error::Image { .. } => PyOSError::new_err(text),
        glint::Error::Invalid(_) => PyValueError::new_err(text),
    }
}

/// A `ValueError` naming the option at fault.
pub fn bad_option(name: &str, problem: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{name}: {problem}"))
}
