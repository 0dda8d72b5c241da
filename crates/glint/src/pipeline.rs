//! The preprocessing step every front-end runs between reading a scene and
//! rendering it, timed as the SPD procedure asks (item 12): compile the
//! shapes and build the acceleration structure.

use std::time::Instant;

use crate::accel::{Accel, AccelKind};
use crate::geometry::{CompileOptions, Geometry};
use crate::scene::Scene;

/// A scene ready to be traced.
pub struct Prepared {
    pub geometry: Geometry,
    pub accel: Accel,
    /// Seconds spent compiling shapes and building `accel`.
    pub build_seconds: f64,
}

/// `options` is a `CompileOptions`, or a bare `PolygonMode` for the default
/// triangle test.
pub fn prepare(scene: &Scene, accel: AccelKind, options: impl Into<CompileOptions>) -> Prepared {
    let start = Instant::now();
    let (geometry, boxes) = Geometry::compile(scene, options);
    let accel = Accel::build(accel, boxes);
    Prepared {
        geometry,
        accel,
        build_seconds: start.elapsed().as_secs_f64(),
    }
}
