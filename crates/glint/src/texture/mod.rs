//! Rayshade's textures (spec 13) and mappings (14), prepared once from the
//! scene model (files read, ω and frames worked out, transforms inverted)
//! and evaluated at hit time only. A list of textures belongs to the node
//! that carries it; `apply` runs it in order on a per-hit copy of the
//! surface and on the shading normal, with the point in that node's space
//! (13.2: textures see the hit after their object's own transforms). The
//! geometry calls it level by level from the primitive outwards.
//!
//! Files: `noise` and `sums` are Rayshade's noise bit for bit; `solid`,
//! `bumps`, `sky` and `stripe` the texture formulas; `mapping` the (u, v)
//! mappings; `projection` glint's Real3d projections; `image_texture`
//! image lookups; `colormap` colormap files.

pub mod bumps;
pub mod colormap;
pub mod image_texture;
pub mod mapping;
pub mod noise;
pub mod projection;
pub mod sky;
pub mod solid;
pub mod stripe;
pub mod sums;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DAffine3, DVec2, DVec3};

use self::colormap::Colormap;
use self::image_texture::{PreparedImage, TextureImage};
use self::mapping::{bump_from_slopes, MapInput, Mapped, PreparedMapping};
use self::sky::{CloudParams, SkyParams};
use self::solid::FbmParams;
use self::stripe::StripePart;
use self::sums::{omega, WindyParams};
use crate::math::Color;
use crate::scene::texture::TextureKind;
use crate::scene::{Surface, Texture};

/// What a texture sees of a hit, in the space of the node it belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureHit {
    pub point: DVec3,
    /// The outward shading normal (unit); bump textures change it.
    pub normal: DVec3,
    /// The primitive's own uv (its untransformed space) and directions.
    pub uv: DVec2,
    pub dpdu: DVec3,
    pub dpdv: DVec3,
    /// The ray in the primitive's space (for `cloud`), and the transform
    /// from the primitive's space to this node's.
    pub ray_origin: DVec3,
    pub ray_dir: DVec3,
    pub prim_to_model: DAffine3,
}

/// Where `gloss` takes its point of [−1, 1]² from: the stratified,
/// jittered point of the sample being traced (13.5, 6.1), drawn only when
/// a gloss texture is applied, as Rayshade draws it.
pub type GlossPoint<'a> = &'a mut dyn FnMut() -> DVec2;

/// The textures of one node, ready to evaluate.
#[derive(Clone, Debug)]
pub struct TextureList {
    textures: Vec<PreparedTexture>,
}

#[derive(Clone, Debug)]
struct PreparedTexture {
    kind: Kind,
    /// The inverse of the texture's transformations (13.1), and they.
    to_texture: DAffine3,
    from_texture: DAffine3,
}

#[derive(Clone, Debug)]
enum Kind {
    Checker(Surface),
    Blotch {
        mix: f64,
        surface: Surface,
    },
    Bump {
        scale: f64,
    },
    Marble(Option<Arc<Colormap>>),
    Fbm(FbmParams, Option<Arc<Colormap>>),
    FbmBump {
        offset: f64,
        scale: f64,
        omega: f64,
        lambda: f64,
        octaves: u32,
    },
    Wood,
    Gloss {
        glossiness: f64,
    },
    Cloud(CloudParams),
    Sky(SkyParams),
    Stripe {
        surface: Surface,
        width: f64,
        bump: f64,
        mapping: PreparedMapping,
    },
    Windy {
        scale: f64,
        params: WindyParams,
    },
    Mount {
        colormap: Arc<Colormap>,
        turbulence: f64,
        slope: f64,
    },
    Image(PreparedImage),
}

/// Files read for textures, each once per scene.
#[derive(Default, Debug)]
pub struct TextureFiles {
    colormaps: HashMap<PathBuf, Arc<Colormap>>,
    images: HashMap<PathBuf, Arc<TextureImage>>,
}

impl TextureFiles {
    pub fn colormap(&mut self, path: &Path) -> crate::Result<Arc<Colormap>> {
        if let Some(c) = self.colormaps.get(path) {
            return Ok(c.clone());
        }
        let c = Arc::new(Colormap::read(path)?);
        self.colormaps.insert(path.to_path_buf(), c.clone());
        Ok(c)
    }

    pub fn image(&mut self, path: &Path) -> crate::Result<Arc<TextureImage>> {
        if let Some(c) = self.images.get(path) {
            return Ok(c.clone());
        }
        let c = Arc::new(TextureImage::read(path)?);
        self.images.insert(path.to_path_buf(), c.clone());
        Ok(c)
    }
}

/// Octave counts below zero count as none (the reader refuses them).
fn octaves(n: i32) -> u32 {
    n.max(0) as u32
}

impl TextureList {
    /// `None` for no textures. `surfaces` is the scene's table.
    pub fn prepare(
        textures: &[Texture],
        surfaces: &[Surface],
        files: &mut TextureFiles,
    ) -> crate::Result<Option<TextureList>> {
        if textures.is_empty() {
            return Ok(None);
        }
        let surface = |id: u32| -> crate::Result<Surface> {
            surfaces.get(id as usize).cloned().ok_or_else(|| {
                crate::Error::Invalid(format!(
                    "a texture names surface {id}, which does not exist"
                ))
            })
        };
        let mut out = Vec::with_capacity(textures.len());
        for t in textures {
            let kind = match &t.kind {
                TextureKind::Checker { surface: s } => Kind::Checker(surface(*s)?),
                TextureKind::Blotch { mix, surface: s } => Kind::Blotch {
                    mix: *mix,
                    surface: surface(*s)?,
                },
                TextureKind::Bump { scale } => Kind::Bump { scale: *scale },
                TextureKind::Marble { colormap } => Kind::Marble(match colormap {
                    Some(c) => Some(files.colormap(c)?),
                    None => None,
                }),
                TextureKind::Fbm {
                    offset,
                    scale,
                    h,
                    lambda,
                    octaves: n,
                    threshold,
                    colormap,
                } => Kind::Fbm(
                    FbmParams {
                        offset: *offset,
                        scale: *scale,
                        omega: omega(*h, *lambda).1,
                        lambda: *lambda,
                        octaves: octaves(*n),
                        threshold: *threshold,
                    },
                    match colormap {
                        Some(c) => Some(files.colormap(c)?),
                        None => None,
                    },
                ),
                TextureKind::FbmBump {
                    offset,
                    scale,
                    h,
                    lambda,
                    octaves: n,
                } => Kind::FbmBump {
                    offset: *offset,
                    scale: *scale,
                    omega: omega(*h, *lambda).1,
                    lambda: *lambda,
                    octaves: octaves(*n),
                },
                TextureKind::Wood => Kind::Wood,
                TextureKind::Gloss { glossiness } => Kind::Gloss {
                    glossiness: *glossiness,
                },
                TextureKind::Cloud {
                    scale,
                    h,
                    lambda,
                    octaves: n,
                    cthresh,
                    lthresh,
                    transcale,
                } => {
                    let (beta, omega) = omega(*h, *lambda);
                    Kind::Cloud(CloudParams {
                        scale: *scale,
                        omega,
                        lambda: *lambda,
                        octaves: octaves(*n),
                        maxval: 1.0 / (1.0 - beta),
                        cthresh: *cthresh,
                        lthresh: *lthresh,
                        transcale: *transcale,
                    })
                }
                TextureKind::Sky {
                    scale,
                    h,
                    lambda,
                    octaves: n,
                    cthresh,
                    lthresh,
                } => Kind::Sky(SkyParams {
                    scale: *scale,
                    omega: omega(*h, *lambda).1,
                    lambda: *lambda,
                    octaves: octaves(*n),
                    cthresh: *cthresh,
                    lthresh: *lthresh,
                }),
                TextureKind::Stripe {
                    surface: s,
                    width,
                    bump,
                    mapping,
                } => Kind::Stripe {
                    surface: surface(*s)?,
                    width: *width,
                    bump: *bump,
                    mapping: PreparedMapping::new(mapping),
                },
                TextureKind::Windy {
                    scale,
                    windscale,
                    chaoscale,
                    bumpscale,
                    octaves: n,
                    tscale,
                    hscale,
                    offset,
                } => Kind::Windy {
                    scale: *scale,
                    params: WindyParams {
                        windscale: *windscale,
                        chaoscale: *chaoscale,
                        bumpscale: *bumpscale,
                        octaves: octaves(*n),
                        tscale: *tscale,
                        hscale: *hscale,
                        offset: *offset,
                    },
                },
                TextureKind::Mount {
                    colormap,
                    turbulence,
                    slope,
                } => Kind::Mount {
                    colormap: files.colormap(colormap)?,
                    turbulence: *turbulence,
                    slope: *slope,
                },
                TextureKind::Image(im) => {
                    let image = files.image(&im.file)?;
                    let textsurf = match im.textsurf {
                        Some(s) => Some(surface(s)?),
                        None => None,
                    };
                    Kind::Image(
                        PreparedImage::new(im, image, textsurf).map_err(crate::Error::Invalid)?,
                    )
                }
            };
            out.push(PreparedTexture {
                kind,
                to_texture: t.transform.matrix.inverse(),
                from_texture: t.transform.matrix,
            });
        }
        Ok(Some(TextureList { textures: out }))
    }

    /// Whether some texture here reads the hit's uv or its directions
    /// (the mapped ones); the others see only the point, the normal and
    /// the ray.
    pub fn reads_uv(&self) -> bool {
        self.textures
            .iter()
            .any(|t| matches!(t.kind, Kind::Stripe { .. } | Kind::Image(_)))
    }

    /// Applies every texture in order to `surf` and `hit.normal`.
    pub fn apply(&self, hit: &mut TextureHit, surf: &mut Surface, gloss: GlossPoint) {
        for t in &self.textures {
            t.apply(hit, surf, gloss);
        }
    }
}

fn scale_colours(surf: &mut Surface, x: f64) {
    surf.ambient *= x as f32;
    surf.diffuse *= x as f32;
}

fn colour(c: DVec3) -> Color {
    Color::new(c.x as f32, c.y as f32, c.z as f32)
}

/// `blotch`'s blend: own·(1 − w) + given·w for every value (13.5).
pub(crate) fn blend(own: &mut Surface, given: &Surface, w: f64) {
    let w = w as f32;
    let k = 1.0 - w;
    let c = |a: Color, b: Color| a * k + b * w;
    let x = |a: f32, b: f32| a * k + b * w;
    own.ambient = c(own.ambient, given.ambient);
    own.diffuse = c(own.diffuse, given.diffuse);
    own.specular = c(own.specular, given.specular);
    own.body = c(own.body, given.body);
    own.translucent_color = c(own.translucent_color, given.translucent_color);
    own.specpow = x(own.specpow, given.specpow);
    own.translucent_power = x(own.translucent_power, given.translucent_power);
    own.reflect = x(own.reflect, given.reflect);
    own.transp = x(own.transp, given.transp);
    own.translucency = x(own.translucency, given.translucency);
    own.extinct = x(own.extinct, given.extinct);
    own.index = x(own.index, given.index);
    own.noshadow = if k < crate::scene::EPS {
        given.noshadow
    } else {
        own.noshadow && given.noshadow
    };
}

impl PreparedTexture {
    /// (u, v) of the hit by `mapping`, moved by the texture's
    /// transformations (14.1: the inverse maps (u, v, 0)).
    fn map(&self, mapping: &PreparedMapping, hit: &TextureHit) -> Mapped {
        let mut m = mapping.map(&MapInput {
            point: hit.point,
            uv: hit.uv,
            dpdu: hit.dpdu,
            dpdv: hit.dpdv,
        });
        let q = self
            .to_texture
            .transform_point3(DVec3::new(m.uv.x, m.uv.y, 0.0));
        m.uv = DVec2::new(q.x, q.y);
        m
    }

    fn apply(&self, hit: &mut TextureHit, surf: &mut Surface, gloss: GlossPoint) {
        let p = self.to_texture.transform_point3(hit.point);
        match &self.kind {
            Kind::Checker(s) => {
                if solid::checker_odd(p) {
                    *surf = s.clone();
                }
            }
            Kind::Blotch { mix, surface } => {
                if let Some(w) = solid::blotch_weight(noise::noise(p), *mix) {
                    blend(surf, surface, w);
                }
            }
            Kind::Bump { scale } => hit.normal = bumps::bump(hit.normal, p, *scale),
            Kind::Marble(map) => {
                let (m, k) = solid::marble_value(p);
                match map {
                    None => scale_colours(surf, m),
                    Some(c) => {
                        surf.ambient *= c.entry(k);
                        surf.diffuse *= c.entry(k);
                    }
                }
            }
            Kind::Fbm(f, map) => {
                let (v, k) = solid::fbm_value(p, f);
                match map {
                    None => scale_colours(surf, v),
                    Some(c) => {
                        surf.ambient *= c.entry(k);
                        surf.diffuse *= c.entry(k);
                    }
                }
            }
            Kind::FbmBump {
                offset,
                scale,
                omega,
                lambda,
                octaves,
            } => {
                hit.normal =
                    bumps::fbm_bump(hit.normal, p, *offset, *scale, *omega, *lambda, *octaves)
            }
            Kind::Wood => {
                let w = colour(solid::wood(p));
                surf.ambient *= w;
                surf.diffuse *= w;
            }
            Kind::Gloss { glossiness } => {
                let g = gloss();
                hit.normal = bumps::gloss(hit.normal, *glossiness, g.x, g.y);
            }
            Kind::Cloud(c) => {
                // Rayshade's ray "in primitive space": the model-space ray
                // moved by the texture's transformations, then into the
                // primitive's space.
                let a = hit.prim_to_model;
                let back = a.inverse() * self.from_texture;
                let origin = back.transform_point3(a.transform_point3(hit.ray_origin));
                let dir = back
                    .transform_vector3(a.transform_vector3(hit.ray_dir))
                    .normalize_or_zero();
                let (transp, diff, amb) = sky::cloud(p, origin, dir, c);
                surf.transp = transp as f32;
                surf.diffuse *= diff as f32;
                surf.ambient *= amb as f32;
            }
            Kind::Sky(s) => {
                let i = sky::sky(p, s);
                surf.transp = (1.0 - i) as f32;
                scale_colours(surf, i);
            }
            Kind::Stripe {
                surface,
                width,
                bump,
                mapping,
            } => {
                let m = self.map(mapping, hit);
                match stripe::stripe_part(m.uv.x, m.uv.y, *width, *bump) {
                    StripePart::Top => {}
                    StripePart::Groove => *surf = surface.clone(),
                    StripePart::Bevel(fu, fv) => {
                        hit.normal = bump_from_slopes(hit.normal, &m, fu, fv)
                    }
                }
            }
            Kind::Windy { scale, params } => {
                hit.normal = bumps::windy_bump(hit.normal, p, *scale, params)
            }
            Kind::Mount {
                colormap,
                turbulence,
                slope,
            } => {
                let k = solid::mount_index(p, hit.normal.z, *turbulence, *slope);
                let c = colormap.entry(k);
                surf.ambient *= c;
                surf.diffuse *= c;
                surf.specular *= c;
            }
            Kind::Image(im) => {
                let m = self.map(&im.mapping, hit);
                im.apply(&m, &mut hit.normal, surf);
            }
        }
    }
}
