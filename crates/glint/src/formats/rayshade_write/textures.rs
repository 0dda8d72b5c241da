//! Textures and mappings (spec 13, 14) after an instance, and the one
//! `transform` statement (12.1) that every transform is written as: the
//! images of the three axes, then the translation, which the reader turns
//! back into the same matrix (`scene::transform::general`).

use super::names::{file_name, surface_name};
use super::numbers::{real, triple64};
use crate::scene::texture::{ImageComponent, Mapping, TextureKind};
use crate::scene::transform::check;
use crate::scene::{SurfaceId, Texture, Transform};

/// The ` transform …` text of `t`, empty for the identity.
pub(super) fn transform_text(t: &Transform) -> Result<String, String> {
    if t.animated.is_some() {
        return Err(
            "an animated transform cannot be written (it is evaluated by code, not kept as text)"
                .into(),
        );
    }
    let m = &t.matrix;
    if *m == glam::DAffine3::IDENTITY {
        return Ok(String::new());
    }
    check(m).map_err(|e| format!("the reader refuses {e}"))?;
    let mut text = " transform".to_string();
    let columns = [
        m.matrix3.x_axis,
        m.matrix3.y_axis,
        m.matrix3.z_axis,
        m.translation,
    ];
    for c in columns {
        text += &format!(" {}", triple64(c.to_array(), "transform entry")?);
    }
    Ok(text)
}

/// The ` texture …` texts of `textures`, in order; `surfaces` is the size
/// of the surface table (every surface a texture names must be in it).
pub(super) fn texture_text(textures: &[Texture], surfaces: usize) -> Result<String, String> {
    let surf = |id: SurfaceId| {
        if (id as usize) < surfaces {
            Ok(surface_name(id as usize))
        } else {
            Err(format!(
                "a texture names surface {id}, which does not exist"
            ))
        }
    };
    let colormap = |c: &Option<std::path::PathBuf>| -> Result<String, String> {
        Ok(match c {
            Some(p) => format!(" {}", file_name(p)?),
            None => String::new(),
        })
    };
    let mut text = String::new();
    for t in textures {
        let r = |v: f64, what: &str| real(v, what);
        let body = match &t.kind {
            TextureKind::Checker { surface } => format!("checker {}", surf(*surface)?),
            TextureKind::Blotch { mix, surface } => {
                format!("blotch {} {}", r(*mix, "mix")?, surf(*surface)?)
            }
            TextureKind::Bump { scale } => format!("bump {}", r(*scale, "scale")?),
            TextureKind::Marble { colormap: c } => format!("marble{}", colormap(c)?),
            TextureKind::Fbm {
                offset,
                scale,
                h,
                lambda,
                octaves,
                threshold,
                colormap: c,
            } => format!(
                "fbm {} {} {} {} {octaves} {}{}",
                r(*offset, "offset")?,
                r(*scale, "scale")?,
                r(*h, "H")?,
                r(*lambda, "lambda")?,
                r(*threshold, "threshold")?,
                colormap(c)?
            ),
            TextureKind::FbmBump {
                offset,
                scale,
                h,
                lambda,
                octaves,
            } => format!(
                "fbmbump {} {} {} {} {octaves}",
                r(*offset, "offset")?,
                r(*scale, "scale")?,
                r(*h, "H")?,
                r(*lambda, "lambda")?
            ),
            TextureKind::Wood => "wood".to_string(),
            TextureKind::Gloss { glossiness } => {
                format!("gloss {}", r(*glossiness, "glossiness")?)
            }
            TextureKind::Cloud {
                scale,
                h,
                lambda,
                octaves,
                cthresh,
                lthresh,
                transcale,
            } => format!(
                "cloud {} {} {} {octaves} {} {} {}",
                r(*scale, "scale")?,
                r(*h, "H")?,
                r(*lambda, "lambda")?,
                r(*cthresh, "cthresh")?,
                r(*lthresh, "lthresh")?,
                r(*transcale, "transcale")?
            ),
            TextureKind::Sky {
                scale,
                h,
                lambda,
                octaves,
                cthresh,
                lthresh,
            } => format!(
                "sky {} {} {} {octaves} {} {}",
                r(*scale, "scale")?,
                r(*h, "H")?,
                r(*lambda, "lambda")?,
                r(*cthresh, "cthresh")?,
                r(*lthresh, "lthresh")?
            ),
            TextureKind::Stripe {
                surface,
                width,
                bump,
                mapping,
            } => format!(
                "stripe {} {} {}{}",
                surf(*surface)?,
                r(*width, "width")?,
                r(*bump, "bump")?,
                mapping_text(mapping)?
            ),
            TextureKind::Windy {
                scale,
                windscale,
                chaoscale,
                bumpscale,
                octaves,
                tscale,
                hscale,
                offset,
            } => format!(
                "windy {} {} {} {} {octaves} {} {} {}",
                r(*scale, "scale")?,
                r(*windscale, "windscale")?,
                r(*chaoscale, "chaoscale")?,
                r(*bumpscale, "bumpscale")?,
                r(*tscale, "tscale")?,
                r(*hscale, "hscale")?,
                r(*offset, "offset")?
            ),
            TextureKind::Mount {
                colormap: c,
                turbulence,
                slope,
            } => format!(
                "mount {} {} {}",
                file_name(c)?,
                r(*turbulence, "turbulence")?,
                r(*slope, "slope")?
            ),
            TextureKind::Image(im) => {
                let mut s = format!("image {}", file_name(&im.file)?);
                if let Some(c) = im.component {
                    s += &format!(" component {}", component_word(c));
                }
                if im.range != (1.0, 0.0) {
                    s += &format!(
                        " range {} {}",
                        r(im.range.0, "range")?,
                        r(im.range.1, "range")?
                    );
                }
                if im.smooth {
                    s += " smooth";
                }
                if let Some(t) = im.textsurf {
                    s += &format!(" textsurf {}", surf(t)?);
                }
                if im.tile != (0.0, 0.0) {
                    s += &format!(" tile {} {}", r(im.tile.0, "tile")?, r(im.tile.1, "tile")?);
                }
                s + &mapping_text(&im.mapping)?
            }
        };
        text += &format!(" texture {body}{}", transform_text(&t.transform)?);
    }
    Ok(text)
}

fn component_word(c: ImageComponent) -> &'static str {
    match c {
        ImageComponent::Ambient => "ambient",
        ImageComponent::Diffuse => "diffuse",
        ImageComponent::Specular => "specular",
        ImageComponent::Body => "body",
        ImageComponent::Reflect => "reflect",
        ImageComponent::Transp => "transp",
        ImageComponent::Specpow => "specpow",
        ImageComponent::Index => "index",
        ImageComponent::Bump => "bump",
    }
}

/// ` map …`, empty for the uv mapping (the default).
fn mapping_text(m: &Mapping) -> Result<String, String> {
    let (word, axes) = match m {
        Mapping::Uv => return Ok(String::new()),
        Mapping::Planar(a) => ("planar", a),
        Mapping::Cylindrical(a) => ("cylindrical", a),
        Mapping::Spherical(a) => ("spherical", a),
        Mapping::Projection(p, a) => (p.name(), a),
    };
    let Some([origin, axis, uaxis]) = axes else {
        return Ok(format!(" map {word}"));
    };
    if axis.cross(*uaxis).length() == 0.0 {
        return Err(format!("the {word} mapping's axes are zero or parallel"));
    }
    Ok(format!(
        " map {word} {} {} {}",
        triple64(origin.to_array(), "mapping origin")?,
        triple64(axis.to_array(), "mapping axis")?,
        triple64(uaxis.to_array(), "mapping u axis")?
    ))
}
