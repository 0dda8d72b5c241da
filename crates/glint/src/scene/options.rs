//! Render settings a scene file may carry (Rayshade 6, 16): sampling,
//! depth, cutoff, the output name, animation. Every field is optional: what
//! the file does not say, the renderer's defaults or the command line
//! decide, and the command line overrides the file.

use std::path::PathBuf;

use crate::math::Color;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    Box,
    Gauss,
}

impl Filter {
    /// Its name in Rayshade's language and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Filter::Box => "box",
            Filter::Gauss => "gauss",
        }
    }

    pub fn named(name: &str) -> Option<Filter> {
        [Filter::Box, Filter::Gauss]
            .into_iter()
            .find(|f| f.name() == name)
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneOptions {
    /// `sample n`: n × n samples per pixel.
    pub samples: Option<u32>,
    pub jitter: Option<bool>,
    pub filter: Option<(Filter, Option<f64>)>,
    pub contrast: Option<Color>,
    pub cutoff: Option<Color>,
    /// Rayshade's maxdepth: eye rays are depth 0, so n allows n bounces.
    pub max_depth: Option<u32>,
    pub outfile: Option<PathBuf>,
    pub report_verbose: bool,
    pub report_quiet: bool,
    /// Number of `shadowtransp` toggles: odd means opaque shadows.
    pub shadow_transp_toggles: u32,
    pub frames: Option<u32>,
    pub start_time: Option<f64>,
    pub frame_length: Option<f64>,
    pub shutter: Option<f64>,
    /// The frame this scene shows (`Scene::at_frame` sets it; 0 else): its
    /// shutter opens at that frame's start time.
    pub frame: u32,
    /// Rayshade's `window xmin xmax ymin ymax` (rows from the bottom).
    pub window: Option<[u32; 4]>,
    /// `crop left right bottom top`.
    pub crop: Option<[f64; 4]>,
}

impl SceneOptions {
    /// Whether shadow rays pass through transparent surfaces (the default).
    pub fn transparent_shadows(&self) -> bool {
        self.shadow_transp_toggles % 2 == 0
    }
}
