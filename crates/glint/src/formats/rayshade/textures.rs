//! Texture and mapping syntax (spec 13.1, 13.5, 13.6, 14) into the scene
//! model's `Texture`, and the file names they (and heightfields) use. A
//! file name is an identifier, a path name or a quoted string; it is looked
//! up as given (relative to the working directory), then relative to the
//! directory of the file that contains the reference (13.1), and a missing
//! file is an error naming it, and so is one that cannot be read as a
//! colormap or an image (checked here, where the reference's line and
//! column are known; `crate::texture` reads them again to render).

use std::path::{Path, PathBuf};

use super::lexer::{Kw, Tok};
use super::parser::{PResult, Parser};
use crate::scene::texture::{ImageComponent, ImageTexture, Mapping, Projection, TextureKind};
use crate::scene::Texture;

impl Parser<'_> {
    /// A file name token's text.
    pub fn file_name(&mut self, what: &str) -> PResult<String> {
        match self.peek().clone() {
            Tok::Ident(s) | Tok::Path(s) => {
                let at = self.offset();
                if self.src.text.as_bytes().get(at) == Some(&b'"') {
                    self.extension(at, "quoted file names are")?;
                }
                self.bump();
                Ok(s)
            }
            _ => Err(self.unexpected(&format!("a file name ({what})"))),
        }
    }

    /// Whether an optional file name follows (an identifier or path; the
    /// extension primitive's word is left to the next statement).
    pub fn at_file_name(&self) -> bool {
        match self.peek() {
            Tok::Ident(s) => s != "hyperboloid",
            Tok::Path(_) => true,
            _ => false,
        }
    }

    /// A file name, found as given or beside the file that names it.
    pub fn existing_file(&mut self, what: &str) -> PResult<PathBuf> {
        let at = self.offset();
        let name = self.file_name(what)?;
        let given = PathBuf::from(&name);
        if given.is_file() && self.src.may_open(&given) {
            return Ok(given);
        }
        let dir = self
            .src
            .file_of(at)
            .parent()
            .unwrap_or(Path::new(""))
            .to_path_buf();
        let beside = dir.join(&name);
        if given.is_relative() && beside.is_file() && self.src.may_open(&beside) {
            return Ok(beside);
        }
        let tried = if given.is_relative() && dir != Path::new("") {
            format!(
                " (looked in the working directory and in {})",
                dir.display()
            )
        } else {
            String::new()
        };
        Err(self.error_at(at, format!("cannot open {what} '{name}': not found{tried}")))
    }

    /// An octave count: Rayshade would loop about 2³² times on a negative
    /// one (noise spec §10), so it is refused.
    fn octaves(&mut self, what: &str) -> PResult<i32> {
        let at = self.offset();
        let n = self.int(what)?;
        if n < 0 {
            return Err(self.error_at(at, format!("{what} must not be negative (got {n})")));
        }
        Ok(n.min(i32::MAX as i64) as i32)
    }

    fn optional_colormap(&mut self) -> PResult<Option<PathBuf>> {
        if self.at_file_name() {
            return self.colormap_file().map(Some);
        }
        Ok(None)
    }

    /// A colormap file that exists and reads as one (13.4).
    fn colormap_file(&mut self) -> PResult<PathBuf> {
        let at = self.offset();
        let path = self.existing_file("colormap file")?;
        if let Err(e) = crate::texture::colormap::Colormap::read(&path) {
            return Err(self.error_at(at, format!("cannot read colormap file: {e}")));
        }
        Ok(path)
    }

    /// `texture kind parameters {transform}` (the `texture` keyword next).
    pub fn texture(&mut self) -> PResult<Texture> {
        self.bump();
        let at = self.offset();
        let Some(k) = self.peek_kw() else {
            return Err(self.unexpected("a texture kind"));
        };
        self.bump();
        let kind = match k {
            Kw::Checker => TextureKind::Checker {
                surface: self.surface_spec("checker")?.id,
            },
            Kw::Blotch => TextureKind::Blotch {
                mix: self.real("blotch mix")?,
                surface: self.surface_spec("blotch")?.id,
            },
            Kw::Bump => TextureKind::Bump {
                scale: self.real("bump scale")?,
            },
            Kw::Marble => TextureKind::Marble {
                colormap: self.optional_colormap()?,
            },
            Kw::Fbm => TextureKind::Fbm {
                offset: self.real("fbm offset")?,
                scale: self.real("fbm scale")?,
                h: self.real("fbm H")?,
                lambda: self.real("fbm lambda")?,
                octaves: self.octaves("fbm octaves")?,
                threshold: self.real("fbm threshold")?,
                colormap: self.optional_colormap()?,
            },
            Kw::Fbmbump => TextureKind::FbmBump {
                offset: self.real("fbmbump offset")?,
                scale: self.real("fbmbump scale")?,
                h: self.real("fbmbump H")?,
                lambda: self.real("fbmbump lambda")?,
                octaves: self.octaves("fbmbump octaves")?,
            },
            Kw::Wood => TextureKind::Wood,
            Kw::Gloss => TextureKind::Gloss {
                glossiness: self.real("glossiness")?,
            },
            Kw::Cloud => TextureKind::Cloud {
                scale: self.real("cloud scale")?,
                h: self.real("cloud H")?,
                lambda: self.real("cloud lambda")?,
                octaves: self.octaves("cloud octaves")?,
                cthresh: self.real("cloud cthresh")?,
                lthresh: self.real("cloud lthresh")?,
                transcale: self.real("cloud transcale")?,
            },
            Kw::Sky => TextureKind::Sky {
                scale: self.real("sky scale")?,
                h: self.real("sky H")?,
                lambda: self.real("sky lambda")?,
                octaves: self.octaves("sky octaves")?,
                cthresh: self.real("sky cthresh")?,
                lthresh: self.real("sky lthresh")?,
            },
            Kw::Stripe => {
                let surface = self.surface_spec("stripe")?.id;
                let width = self.real("stripe width")?;
                let bump = self.real("stripe bump")?;
                let mapping = if self.peek_kw() == Some(Kw::Map) {
                    self.mapping()?
                } else {
                    Mapping::Uv
                };
                TextureKind::Stripe {
                    surface,
                    width,
                    bump,
                    mapping,
                }
            }
            Kw::Windy => TextureKind::Windy {
                scale: self.real("windy scale")?,
                windscale: self.real("windy windscale")?,
                chaoscale: self.real("windy chaoscale")?,
                bumpscale: self.real("windy bumpscale")?,
                octaves: self.octaves("windy octaves")?,
                tscale: self.real("windy tscale")?,
                hscale: self.real("windy hscale")?,
                offset: self.real("windy offset")?,
            },
            Kw::Mount => TextureKind::Mount {
                colormap: self.colormap_file()?,
                turbulence: self.real("mount turbulence")?,
                slope: self.real("mount slope")?,
            },
            Kw::Image => TextureKind::Image(self.image_texture()?),
            _ => {
                self.pos -= 1;
                return Err(self.unexpected("a texture kind"));
            }
        };
        if let TextureKind::Image(im) = &kind {
            self.check_image(at, im)?;
        }
        let transform = self.transforms()?;
        Ok(Texture { kind, transform })
    }

    /// The image must decode, and be grey for a one-channel component.
    fn check_image(&mut self, at: usize, im: &ImageTexture) -> PResult<()> {
        let why = match crate::texture::image_texture::TextureImage::read(&im.file) {
            Err(e) => format!("cannot read image file: {e}"),
            Ok(image) => {
                let one = matches!(
                    im.component,
                    Some(
                        ImageComponent::Reflect
                            | ImageComponent::Transp
                            | ImageComponent::Specpow
                            | ImageComponent::Index
                            | ImageComponent::Bump
                    )
                );
                if !one || image.grey {
                    return Ok(());
                }
                format!(
                    "image file '{}' has colour, and this component takes a one-channel (grey) image",
                    im.file.display()
                )
            }
        };
        Err(self.error_at(at, why))
    }

    fn image_texture(&mut self) -> PResult<ImageTexture> {
        let file = self.existing_file("image file")?;
        let mut t = ImageTexture {
            file,
            component: None,
            range: (1.0, 0.0),
            smooth: false,
            textsurf: None,
            tile: (0.0, 0.0),
            mapping: Mapping::Uv,
        };
        loop {
            match self.peek_kw() {
                Some(Kw::Component) => {
                    self.bump();
                    let c = match self.peek_kw() {
                        Some(Kw::Ambient) => ImageComponent::Ambient,
                        Some(Kw::Diffuse) => ImageComponent::Diffuse,
                        Some(Kw::Specular) => ImageComponent::Specular,
                        Some(Kw::Body) => ImageComponent::Body,
                        Some(Kw::Reflect) => ImageComponent::Reflect,
                        Some(Kw::Transp) => ImageComponent::Transp,
                        Some(Kw::Specpow) => ImageComponent::Specpow,
                        Some(Kw::Index) => ImageComponent::Index,
                        Some(Kw::Bump) => ImageComponent::Bump,
                        _ => return Err(self.unexpected("an image component (ambient, diffuse, specular, body, reflect, transp, specpow, index or bump)")),
                    };
                    self.bump();
                    t.component = Some(c);
                }
                Some(Kw::Range) => {
                    self.bump();
                    t.range = (self.real("range high")?, self.real("range low")?);
                }
                Some(Kw::Smooth) => {
                    self.bump();
                    t.smooth = true;
                }
                Some(Kw::Textsurf) => {
                    self.bump();
                    t.textsurf = Some(self.surface_spec("textsurf")?.id);
                }
                Some(Kw::Tile) => {
                    self.bump();
                    t.tile = (self.real("tile u")?, self.real("tile v")?);
                }
                Some(Kw::Map) => t.mapping = self.mapping()?,
                _ => return Ok(t),
            }
        }
    }

    /// `map uv | planar | cylindrical | spherical [V V V]` (14), and
    /// glint's `map surface` (uv) and Real3d projections `map parallel |
    /// cylinder | ball | spiral | cube | disc [V V V]`.
    fn mapping(&mut self) -> PResult<Mapping> {
        let at = self.offset();
        self.bump();
        // `cylinder`, `disc` and `surface` are keywords elsewhere.
        let word = match (self.peek().clone(), self.peek_kw()) {
            (_, Some(Kw::Surface)) => Some("surface".to_string()),
            (_, Some(Kw::Cylinder)) => Some("cylinder".to_string()),
            (_, Some(Kw::Disc)) => Some("disc".to_string()),
            (Tok::Ident(w), _) => Some(w),
            _ => None,
        };
        if let Some(word) = word {
            let word_at = self.offset();
            if word == "surface" {
                self.extension(word_at, "map surface is")?;
                self.bump();
                return Ok(Mapping::Uv);
            }
            if let Some(p) = Projection::ALL.into_iter().find(|p| p.name() == word) {
                self.extension(word_at, &format!("the {word} projection is"))?;
                self.bump();
                let frame = if self.at_real() {
                    let origin = self.dvec(&format!("{word} projection origin"))?;
                    let axis = self.dvec(&format!("{word} projection axis"))?;
                    let uaxis = self.dvec(&format!("{word} projection u axis"))?;
                    if axis.cross(uaxis).length() == 0.0 {
                        return Err(self.error_at(
                            at,
                            format!("the {word} projection's axes must not be zero or parallel"),
                        ));
                    }
                    Some([origin, axis, uaxis])
                } else {
                    None
                };
                return Ok(Mapping::Projection(p, frame));
            }
        }
        let k = self.peek_kw();
        let what = match k {
            Some(Kw::Uv) => {
                self.bump();
                return Ok(Mapping::Uv);
            }
            Some(Kw::Planar) => "planar",
            Some(Kw::Cylindrical) => "cylindrical",
            Some(Kw::Spherical) => "spherical",
            _ => return Err(self.unexpected("a mapping (uv, planar, cylindrical, spherical; glint: surface, parallel, cylinder, ball, spiral, cube, disc)")),
        };
        self.bump();
        let axes = if self.at_real() {
            let origin = self.dvec(&format!("{what} mapping origin"))?;
            let second = if k == Some(Kw::Planar) {
                "v axis"
            } else {
                "axis"
            };
            let axis = self.dvec(&format!("{what} mapping {second}"))?;
            let uaxis = self.dvec(&format!("{what} mapping u axis"))?;
            if axis.cross(uaxis).length() == 0.0 {
                return Err(self.error_at(
                    at,
                    format!("the {what} mapping's axes must not be zero or parallel"),
                ));
            }
            Some([origin, axis, uaxis])
        } else {
            None
        };
        Ok(match k {
            Some(Kw::Planar) => Mapping::Planar(axes),
            Some(Kw::Cylindrical) => Mapping::Cylindrical(axes),
            _ => Mapping::Spherical(axes),
        })
    }
}
