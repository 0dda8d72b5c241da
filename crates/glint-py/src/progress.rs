//! A Python callable told about the render's progress, from the render's
//! worker threads: each call takes the GIL for itself (the render runs
//! with it released). An exception in the callable stops further calls
//! and is raised when the render returns; the render itself goes on, as
//! nothing can stop a tile half-way. Calls are made one at a time, in
//! the order of the counts they report.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use pyo3::prelude::*;

pub struct PyProgress {
    callback: Option<Py<PyAny>>,
    total: AtomicUsize,
    done: AtomicUsize,
    failure: Mutex<Option<PyErr>>,
}

impl PyProgress {
    pub fn new(callback: Option<Py<PyAny>>) -> PyProgress {
        PyProgress {
            callback,
            total: AtomicUsize::new(0),
            done: AtomicUsize::new(0),
            failure: Mutex::new(None),
        }
    }

    /// The callable's first exception, if it raised one.
    pub fn take_failure(&self) -> Option<PyErr> {
        self.failure.lock().ok()?.take()
    }

    /// Calls the callable with the count `done` gives, taken under the
    /// lock that orders the calls: so the counts it sees only go up.
    fn call(&self, done: impl FnOnce() -> usize) {
        let Some(callback) = &self.callback else {
            done();
            return;
        };
        let Ok(mut failure) = self.failure.lock() else {
            return;
        };
        let done = done();
        if failure.is_some() {
            return;
        }
        let total = self.total.load(Ordering::SeqCst);
        Python::attach(|py| {
            if let Err(e) = callback.call1(py, (done, total)) {
                *failure = Some(e);
            }
        });
    }
}

impl glint::render::Progress for PyProgress {
    fn start(&self, tiles: usize) {
        self.total.store(tiles, Ordering::SeqCst);
        self.call(|| 0);
    }

    fn tile_done(&self, _rays: u64) {
        self.call(|| self.done.fetch_add(1, Ordering::SeqCst) + 1);
    }
}
