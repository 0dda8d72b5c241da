//! Textures and mappings as the Rayshade language writes them (spec 13,
//! 14), and glint's Real3d projections, kept in the scene tree with their
//! parameters and transforms; `crate::texture` renders them.

use std::path::PathBuf;

use glam::DVec3;

use super::node::SurfaceId;
use super::transform::Transform;

#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    pub kind: TextureKind,
    /// Moves the pattern as it would move an object (13.1).
    pub transform: Transform,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TextureKind {
    Checker {
        surface: SurfaceId,
    },
    Blotch {
        mix: f64,
        surface: SurfaceId,
    },
    Bump {
        scale: f64,
    },
    Marble {
        colormap: Option<PathBuf>,
    },
    Fbm {
        offset: f64,
        scale: f64,
        h: f64,
        lambda: f64,
        octaves: i32,
        threshold: f64,
        colormap: Option<PathBuf>,
    },
    FbmBump {
        offset: f64,
        scale: f64,
        h: f64,
        lambda: f64,
        octaves: i32,
    },
    Wood,
    Gloss {
        glossiness: f64,
    },
    Cloud {
        scale: f64,
        h: f64,
        lambda: f64,
        octaves: i32,
        cthresh: f64,
        lthresh: f64,
        transcale: f64,
    },
    Sky {
        scale: f64,
        h: f64,
        lambda: f64,
        octaves: i32,
        cthresh: f64,
        lthresh: f64,
    },
    Stripe {
        surface: SurfaceId,
        width: f64,
        bump: f64,
        mapping: Mapping,
    },
    Windy {
        scale: f64,
        windscale: f64,
        chaoscale: f64,
        bumpscale: f64,
        octaves: i32,
        tscale: f64,
        hscale: f64,
        offset: f64,
    },
    Mount {
        colormap: PathBuf,
        turbulence: f64,
        slope: f64,
    },
    Image(ImageTexture),
}

impl TextureKind {
    /// The keyword, for messages ("ignoring the texture marble").
    pub fn name(&self) -> &'static str {
        match self {
            TextureKind::Checker { .. } => "checker",
            TextureKind::Blotch { .. } => "blotch",
            TextureKind::Bump { .. } => "bump",
            TextureKind::Marble { .. } => "marble",
            TextureKind::Fbm { .. } => "fbm",
            TextureKind::FbmBump { .. } => "fbmbump",
            TextureKind::Wood => "wood",
            TextureKind::Gloss { .. } => "gloss",
            TextureKind::Cloud { .. } => "cloud",
            TextureKind::Sky { .. } => "sky",
            TextureKind::Stripe { .. } => "stripe",
            TextureKind::Windy { .. } => "windy",
            TextureKind::Mount { .. } => "mount",
            TextureKind::Image(_) => "image",
        }
    }
}

/// Which attribute an image texture modifies (13.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageComponent {
    Ambient,
    Diffuse,
    Specular,
    Body,
    Reflect,
    Transp,
    Specpow,
    Index,
    Bump,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ImageTexture {
    /// Resolved against the working directory, then the scene file's.
    pub file: PathBuf,
    /// `None`: all colours (the default).
    pub component: Option<ImageComponent>,
    /// `range high low`.
    pub range: (f64, f64),
    pub smooth: bool,
    pub textsurf: Option<SurfaceId>,
    pub tile: (f64, f64),
    pub mapping: Mapping,
}

/// How a point becomes (u, v) (14).
#[derive(Clone, Debug, PartialEq)]
pub enum Mapping {
    /// The hit primitive's own uv.
    Uv,
    /// Origin, v axis, u axis (in the written order), or none given.
    Planar(Option<[DVec3; 3]>),
    /// Origin, axis, u axis.
    Cylindrical(Option<[DVec3; 3]>),
    Spherical(Option<[DVec3; 3]>),
    /// glint's Real3d projections (`texture::projection`): origin, axis,
    /// u axis, or none given.
    Projection(Projection, Option<[DVec3; 3]>),
}

/// Real3d's ways of placing a picture, beyond Rayshade's mappings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    Parallel,
    Cylinder,
    Ball,
    Spiral,
    Cube,
    Disc,
}

impl Projection {
    pub const ALL: [Projection; 6] = [
        Projection::Parallel,
        Projection::Cylinder,
        Projection::Ball,
        Projection::Spiral,
        Projection::Cube,
        Projection::Disc,
    ];

    /// The word after `map`.
    pub fn name(self) -> &'static str {
        match self {
            Projection::Parallel => "parallel",
            Projection::Cylinder => "cylinder",
            Projection::Ball => "ball",
            Projection::Spiral => "spiral",
            Projection::Cube => "cube",
            Projection::Disc => "disc",
        }
    }
}
