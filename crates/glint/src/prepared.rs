//! A scene ready to render: what the CLI calls, what Python and remote
//! tile workers will call. It owns the scene's settings (camera, lights,
//! surfaces) and its compiled objects, shares nothing mutable, and renders
//! any window of the image from any thread: `render(settings, window,
//! progress)`. Preparing is the SPD procedure's preprocessing (item 12):
//! compiling the shapes and building every acceleration structure, timed.

use std::time::Instant;

use crate::accel::{AccelKind, AccelOptions};
use crate::geometry::{compile_scene, CompileOptions, CompiledObject, CompiledScene};
use crate::render::{Progress, RenderOutput, RenderSettings, Window};
use crate::scene::{PrimitiveCounts, Scene, TreeCounts};

pub struct PreparedScene {
    /// Camera, lights, surfaces, options. Its world and definitions are
    /// released once compiled: the renderer needs only the compiled form,
    /// and a big scene's node list would otherwise double the memory.
    pub scene: Scene,
    pub compiled: CompiledScene,
    /// What the tree held, counted before it was released.
    pub counts: TreeCounts,
    pub accel: AccelKind,
    pub compile: CompileOptions,
    /// Seconds spent compiling shapes and building structures.
    pub build_seconds: f64,
}

impl PreparedScene {
    /// Compiles `scene` with the scheme `accel` for every object.
    pub fn new(
        mut scene: Scene,
        accel: AccelKind,
        compile: impl Into<CompileOptions>,
        options: &AccelOptions,
    ) -> crate::Result<PreparedScene> {
        let compile = compile.into();
        let counts = scene.tree_counts();
        let start = Instant::now();
        let compiled = compile_scene(&scene, compile, accel, options)?;
        scene.world = Vec::new();
        scene.objects = Vec::new();
        Ok(PreparedScene {
            scene,
            compiled,
            counts,
            accel,
            compile,
            build_seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// With the default scheme and options.
    pub fn with_defaults(scene: Scene) -> crate::Result<PreparedScene> {
        PreparedScene::new(
            scene,
            AccelKind::default(),
            CompileOptions::default(),
            &AccelOptions::default(),
        )
    }

    /// The top-level object (the world).
    pub fn root(&self) -> &CompiledObject {
        &self.compiled.root
    }

    pub fn primitives(&self) -> &PrimitiveCounts {
        &self.counts.primitives
    }

    /// Renders `window` of the image (default: all of it).
    pub fn render(
        &self,
        settings: &RenderSettings,
        window: Option<Window>,
        progress: &dyn Progress,
    ) -> crate::Result<RenderOutput> {
        crate::render::render(&self.scene, self.root(), settings, window, progress)
    }
}
