//! A scene ready to render: what the CLI calls, what Python and remote
//! tile workers will call. It owns the scene's settings (camera, lights,
//! surfaces) and its compiled objects, shares nothing mutable, and renders
//! any window of the image from any thread: `render(settings, window,
//! progress)`. Preparing is the SPD procedure's preprocessing (item 12):
//! compiling the shapes and building every acceleration structure, timed.

use std::time::Instant;

use crate::accel::{AccelKind, AccelOptions};
use crate::geometry::{
    compile_scene, compile_scene_releasing, CompileOptions, CompiledObject, CompiledScene,
};
use crate::render::stereo::{eye_camera, Eye};
use crate::render::{CheckpointSpec, Progress, RenderOutput, RenderSettings, Window};
use crate::scene::{PrimitiveCounts, Scene, TreeCounts};
use crate::stats::{Counters, SettingsReport, StatsReport, Times};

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
        // The tree is released as soon as its shapes are compiled, before
        // the world's structure is built.
        let compiled = compile_scene_releasing(&mut scene, compile, accel, options)?;
        Ok(PreparedScene {
            scene,
            compiled,
            counts,
            accel,
            compile,
            build_seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// As `new`, leaving `scene` as it is (for renders of one scene with
    /// several schemes).
    pub fn from_scene(
        scene: &Scene,
        accel: AccelKind,
        compile: impl Into<CompileOptions>,
        options: &AccelOptions,
    ) -> crate::Result<PreparedScene> {
        let compile = compile.into();
        let (compiled, counts, build_seconds) = compiled(scene, accel, compile, options)?;
        Ok(PreparedScene {
            scene: Scene {
                world: Vec::new(),
                objects: Vec::new(),
                name: scene.name.clone(),
                camera: scene.camera,
                background: scene.background,
                lights: scene.lights.clone(),
                ambient: scene.ambient,
                rules: scene.rules,
                materials: scene.materials.clone(),
                surfaces: scene.surfaces.clone(),
                options: scene.options.clone(),
                atmosphere: scene.atmosphere.clone(),
            },
            compiled,
            counts,
            accel,
            compile,
            build_seconds,
        })
    }

    /// As `new`, keeping the scene's tree, which the wireframe mode draws
    /// (the other modes need only the compiled form).
    pub fn new_keeping_tree(
        scene: Scene,
        accel: AccelKind,
        compile: impl Into<CompileOptions>,
        options: &AccelOptions,
    ) -> crate::Result<PreparedScene> {
        let compile = compile.into();
        let (compiled, counts, build_seconds) = compiled(&scene, accel, compile, options)?;
        Ok(PreparedScene {
            scene,
            compiled,
            counts,
            accel,
            compile,
            build_seconds,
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

    /// The statistics of a render of this scene (the report of DESIGN.md,
    /// with the sections of the scheme and the shadow cache).
    pub fn stats_report(
        &self,
        settings: &RenderSettings,
        counters: &Counters,
        times: Times,
    ) -> StatsReport {
        let report_settings = SettingsReport {
            mode: settings.mode.name().to_string(),
            accel: self.accel.name().to_string(),
            spd: settings.spd,
            max_depth: settings.max_depth,
            threads: settings.thread_count(),
            shadow_cache: settings.shadow_cache.name().to_string(),
            samples: settings.samples,
            two_sided: settings.two_sided,
            polygons: self.compile.polygons.name().to_string(),
            triangle_test: self.compile.triangle_test.name().to_string(),
        };
        let mut report = StatsReport::new(
            self.scene.name.clone(),
            (settings.width, settings.height),
            report_settings,
            self.counts.primitives.clone(),
            counters,
            times,
        );
        self.mode_sections(settings, counters, &mut report);
        let (name, section) = self.root().accel.stats_section(counters);
        report.sections.insert(name.to_string(), section);
        if let Some((name, section)) =
            crate::render::shadow_cache::stats_section(settings.shadow_cache, counters)
        {
            report.sections.insert(name.to_string(), section);
        }
        if self.counts.instances + self.counts.csg > 0 {
            report.sections.insert(
                "tree".to_string(),
                serde_json::json!({
                    "objects": self.compiled.objects,
                    "definitions": self.counts.definitions,
                    "instances": self.counts.instances,
                    "csg": self.counts.csg,
                    "aggregates": self.counts.aggregates,
                    "instance_tests": counters.instance_tests,
                    "instance_hits": counters.instance_hits,
                    "csg_tests": counters.csg_tests,
                    "csg_hits": counters.csg_hits,
                    "csg_crossings": counters.csg_crossings,
                }),
            );
        }
        report
    }

    /// Renders `window` of the image (default: all of it).
    pub fn render(
        &self,
        settings: &RenderSettings,
        window: Option<Window>,
        progress: &dyn Progress,
    ) -> crate::Result<RenderOutput> {
        self.render_resuming(settings, window, progress, None)
    }

    /// `render` with a checkpoint: finished tiles are saved as they come,
    /// and those a resumed checkpoint holds are not traced again. The
    /// wireframe mode needs the scene's tree: prepare with
    /// `new_keeping_tree` for it.
    pub fn render_resuming(
        &self,
        settings: &RenderSettings,
        window: Option<Window>,
        progress: &dyn Progress,
        checkpoint: Option<&CheckpointSpec>,
    ) -> crate::Result<RenderOutput> {
        if settings.mode == crate::render::RenderMode::Wireframe
            && self.scene.world.is_empty()
            && self.counts.primitives.total > 0
        {
            return Err(crate::Error::Invalid(
                "the wireframe mode draws the scene tree, which this prepared scene released (prepare it with PreparedScene::new_keeping_tree)".to_string(),
            ));
        }
        crate::render::render_resuming(
            &self.scene,
            self.root(),
            settings,
            window,
            progress,
            checkpoint,
        )
    }

    /// What the wireframe and hidden-line modes drew, and where the tiles
    /// came from, as sections of the statistics.
    fn mode_sections(
        &self,
        settings: &RenderSettings,
        counters: &Counters,
        report: &mut StatsReport,
    ) {
        use crate::render::RenderMode;
        let section = match settings.mode {
            RenderMode::Wireframe => serde_json::json!({
                "segments": counters.segments,
                "line_pixels": counters.line_pixels,
            }),
            RenderMode::HiddenLine => serde_json::json!({
                "line_pixels": counters.line_pixels,
            }),
            _ => return,
        };
        report
            .sections
            .insert(settings.mode.name().replace('-', "_"), section);
    }

    /// Renders both eyes of a stereo pair `separation` apart, left first
    /// (`render::stereo::eye_camera`); the scene's camera is as it was
    /// afterwards.
    pub fn render_stereo(
        &mut self,
        settings: &RenderSettings,
        window: Option<Window>,
        separation: f32,
        progress: &dyn Progress,
    ) -> crate::Result<[RenderOutput; 2]> {
        let centre = self.scene.camera;
        let mut eye = |e| {
            self.scene.camera = eye_camera(&centre, e, separation);
            let out = self.render(settings, window, progress);
            self.scene.camera = centre;
            out
        };
        let left = eye(Eye::Left)?;
        Ok([left, eye(Eye::Right)?])
    }
}

/// The scene compiled, what its tree held, and the seconds compiling took.
fn compiled(
    scene: &Scene,
    accel: AccelKind,
    compile: CompileOptions,
    options: &AccelOptions,
) -> crate::Result<(CompiledScene, TreeCounts, f64)> {
    let counts = scene.tree_counts();
    let start = Instant::now();
    let compiled = compile_scene(scene, compile, accel, options)?;
    Ok((compiled, counts, start.elapsed().as_secs_f64()))
}
