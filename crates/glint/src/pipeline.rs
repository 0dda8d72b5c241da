//! The preprocessing step every front-end runs between reading a scene and
//! rendering it, timed as the SPD procedure asks (item 12): compile the
//! shapes and build the acceleration structure.

use std::time::Instant;

use crate::accel::{Accel, AccelKind, AccelOptions};
use crate::geometry::{Geometry, PolygonMode};
use crate::scene::Scene;

/// A scene ready to be traced.
pub struct Prepared {
    pub geometry: Geometry,
    pub accel: Accel,
    /// Seconds spent compiling shapes and building `accel`.
    pub build_seconds: f64,
}

/// `prepare_with` the schemes' default options.
pub fn prepare(scene: &Scene, accel: AccelKind, polygons: PolygonMode) -> Prepared {
    prepare_with(scene, accel, polygons, &AccelOptions::default())
}

pub fn prepare_with(
    scene: &Scene,
    accel: AccelKind,
    polygons: PolygonMode,
    options: &AccelOptions,
) -> Prepared {
    let start = Instant::now();
    let (geometry, boxes) = Geometry::compile(scene, polygons);
    let accel = Accel::build(accel, boxes, options);
    Prepared {
        geometry,
        accel,
        build_seconds: start.elapsed().as_secs_f64(),
    }
}
