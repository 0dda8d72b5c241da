//! The preprocessing step every front-end runs between reading a scene and
//! rendering it, timed as the SPD procedure asks (item 12): compile the
//! shapes and build the acceleration structure.

use std::time::Instant;

use crate::accel::{Accel, AccelKind, AccelOptions};
use crate::geometry::{CompileOptions, Geometry};
use crate::scene::Scene;

/// A scene ready to be traced.
pub struct Prepared {
    pub geometry: Geometry,
    pub accel: Accel,
    /// Seconds spent compiling shapes and building `accel`.
    pub build_seconds: f64,
}

/// `compile` is a `CompileOptions`, or a bare `PolygonMode` for the
/// default triangle test; the schemes build with their default options.
pub fn prepare(scene: &Scene, accel: AccelKind, compile: impl Into<CompileOptions>) -> Prepared {
    prepare_with(scene, accel, compile, &AccelOptions::default())
}

/// As `prepare`, with the schemes' build options (`--grid-res`, ...).
pub fn prepare_with(
    scene: &Scene,
    accel: AccelKind,
    compile: impl Into<CompileOptions>,
    options: &AccelOptions,
) -> Prepared {
    let start = Instant::now();
    let (geometry, boxes, extents) =
        Geometry::compile_along(scene, compile, accel.extent_normals());
    build(geometry, boxes, &extents, accel, options, start)
}

/// As `prepare_with`, but empties `scene.objects` once they are compiled:
/// the renderer needs only the compiled geometry, and a big scene's object
/// list would otherwise double the memory while the structure is built.
pub fn prepare_releasing_objects(
    scene: &mut Scene,
    accel: AccelKind,
    compile: impl Into<CompileOptions>,
    options: &AccelOptions,
) -> Prepared {
    let start = Instant::now();
    let (geometry, boxes, extents) =
        Geometry::compile_along(scene, compile, accel.extent_normals());
    scene.objects = Vec::new();
    build(geometry, boxes, &extents, accel, options, start)
}

fn build(
    geometry: Geometry,
    boxes: Vec<crate::geometry::PrimBox>,
    extents: &[crate::shapes::Extent],
    accel: AccelKind,
    options: &AccelOptions,
    start: Instant,
) -> Prepared {
    let accel = Accel::build_with(accel, boxes, extents, options);
    Prepared {
        geometry,
        accel,
        build_seconds: start.elapsed().as_secs_f64(),
    }
}
