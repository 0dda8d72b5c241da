//! The image texture (spec 13.6): a picture read once, row 0 at the bottom,
//! looked up at a mapping's (u, v) after the tile rule, nearest pixel or
//! bilinear with wrap-around, and applied to all colours or one component,
//! with `range`, `textsurf` and the bump component (glint's rule: the
//! difference to the neighbouring pixel times (high − low)). Files come
//! through `formats::image::read_image` (PNG, PPM/PGM, PFM, EXR, Utah RLE)
//! and `formats::jpeg` (JPEG).
//! A PNG's alpha channel follows 13.6's rule (glint's note): nothing
//! changes where alpha < 0.001, the modified surface is blended with the
//! unmodified one below 0.999, and replaces it above; other files count as
//! opaque (PPM, PGM and JPEG have no alpha; the RLE and EXR readers drop it).

use std::path::Path;

use glam::DVec3;

use super::mapping::{bump_from_slopes, Mapped, PreparedMapping};
use crate::scene::texture::{ImageComponent, ImageTexture};
use crate::scene::Surface;

/// A decoded picture: channel values in [0, 1], rows from the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureImage {
    pub width: usize,
    pub height: usize,
    /// One channel (grey) or three.
    pub grey: bool,
    pub pixels: Vec<DVec3>,
    /// Per pixel, in the same order, when the file has an alpha channel.
    pub alpha: Option<Vec<f64>>,
}

impl TextureImage {
    pub fn read(path: &Path) -> crate::Result<TextureImage> {
        let image = if crate::formats::jpeg::is_jpeg(path) {
            crate::formats::jpeg::read(path)?
        } else {
            crate::formats::image::read_image(path)?
        };
        let mut t = TextureImage::from_image(&image).ok_or_else(|| crate::Error::Image {
            path: path.to_path_buf(),
            message: "the image has no pixels".into(),
        })?;
        let png = crate::formats::image::ImageFormat::from_path(path)
            .is_ok_and(|f| f == crate::formats::image::ImageFormat::Png);
        if png {
            let bytes = std::fs::read(path).map_err(|e| crate::Error::io(path, e))?;
            if let Some(alpha) = crate::formats::png::decode_alpha(&bytes, path)? {
                t.set_alpha(&alpha);
            }
        }
        Ok(t)
    }

    /// Alpha values in the file's order (rows from the top), flipped as
    /// the pixels are; ignored unless one per pixel.
    pub fn set_alpha(&mut self, top_first: &[f32]) {
        if top_first.len() != self.width * self.height {
            return;
        }
        let w = self.width;
        let mut alpha = Vec::with_capacity(top_first.len());
        for row in (0..self.height).rev() {
            alpha.extend(top_first[row * w..(row + 1) * w].iter().map(|&a| {
                let b = a as f64 * 255.0;
                if (b - b.round()).abs() < 1e-3 {
                    b.round() / 255.0
                } else {
                    a as f64
                }
            }));
        }
        self.alpha = Some(alpha);
    }

    /// The alpha at (ix, iy), blended as `value` blends colours; 1 without
    /// an alpha channel.
    pub fn alpha_value(&self, ix: usize, iy: usize, fx: f64, fy: f64, smooth: bool) -> f64 {
        let Some(alpha) = &self.alpha else {
            return 1.0;
        };
        let at = |x: usize, y: usize| alpha[(y % self.height) * self.width + (x % self.width)];
        if !smooth {
            return at(ix, iy);
        }
        let (x1, y1) = (ix + 1, iy + 1);
        at(ix, iy) * ((1.0 - fx) * (1.0 - fy))
            + at(x1, iy) * (fx * (1.0 - fy))
            + at(ix, y1) * ((1.0 - fx) * fy)
            + at(x1, y1) * (fx * fy)
    }

    /// Flips the rows (images are stored top first) and recovers each
    /// 8-bit value as byte/255 in double precision, as Rayshade divides.
    pub fn from_image(image: &crate::render::Image) -> Option<TextureImage> {
        let (w, h) = (image.width as usize, image.height as usize);
        if w == 0 || h == 0 || image.pixels.len() != w * h {
            return None;
        }
        let exact = |v: f32| {
            let b = v as f64 * 255.0;
            if (b - b.round()).abs() < 1e-3 {
                b.round() / 255.0
            } else {
                v as f64
            }
        };
        let mut pixels = Vec::with_capacity(w * h);
        for row in (0..h).rev() {
            for p in &image.pixels[row * w..(row + 1) * w] {
                pixels.push(DVec3::new(exact(p.x), exact(p.y), exact(p.z)));
            }
        }
        let grey = pixels.iter().all(|p| p.x == p.y && p.y == p.z);
        Some(TextureImage {
            width: w,
            height: h,
            grey,
            pixels,
            alpha: None,
        })
    }

    fn at(&self, x: usize, y: usize) -> DVec3 {
        self.pixels[(y % self.height) * self.width + (x % self.width)]
    }

    /// The value at pixel (ix, iy) with the subpixel position (fx, fy):
    /// the pixel itself, or the blend with its right and upper neighbours.
    pub fn value(&self, ix: usize, iy: usize, fx: f64, fy: f64, smooth: bool) -> DVec3 {
        if !smooth {
            return self.at(ix, iy);
        }
        let (x1, y1) = (ix + 1, iy + 1);
        self.at(ix, iy) * ((1.0 - fx) * (1.0 - fy))
            + self.at(x1, iy) * (fx * (1.0 - fy))
            + self.at(ix, y1) * ((1.0 - fx) * fy)
            + self.at(x1, y1) * (fx * fy)
    }

    /// The pixel and subpixel position of (u, v), reduced to [0, 1).
    pub fn locate(&self, u: f64, v: f64) -> (usize, usize, f64, f64) {
        let (u, v) = (u - u.floor(), v - v.floor());
        let (x, y) = (u * self.width as f64, v * self.height as f64);
        // `as` saturates NaN to 0; the modulo keeps rounding at 1 inside.
        let (ix, iy) = (x as usize % self.width, y as usize % self.height);
        (ix, iy, x - ix as f64, y - iy as f64)
    }
}

/// The tile rule of 13.6: whether the texture is skipped at (u, v).
pub fn tile_skips(tile: (f64, f64), u: f64, v: f64) -> bool {
    let sign = |x: f64| {
        if x > 0.001 {
            1
        } else if x < -0.001 {
            -1
        } else {
            0
        }
    };
    let (su, sv) = (sign(tile.0), sign(tile.1));
    let (un, vn) = tile;
    if su == 0 && sv == 0 {
        return false;
    }
    let inside = (0.0..=-un).contains(&u) && (0.0..=-vn).contains(&v);
    if su < 0 && sv < 0 && !inside {
        return false;
    }
    (su > 0 && !(0.0..=un).contains(&u))
        || (sv > 0 && !(0.0..=vn).contains(&v))
        || (su < 0 && 0.0 < u && u < -un)
        || (sv < 0 && 0.0 < v && v < -vn)
}

/// An image texture ready to apply.
#[derive(Clone, Debug)]
pub struct PreparedImage {
    pub image: std::sync::Arc<TextureImage>,
    pub component: Option<ImageComponent>,
    pub range: (f64, f64),
    pub smooth: bool,
    pub textsurf: Option<Surface>,
    pub tile: (f64, f64),
    pub mapping: PreparedMapping,
}

impl PreparedImage {
    /// Fails when a one-channel component is given a colour image.
    pub fn new(
        t: &ImageTexture,
        image: std::sync::Arc<TextureImage>,
        textsurf: Option<Surface>,
    ) -> Result<PreparedImage, String> {
        use ImageComponent::*;
        if matches!(t.component, Some(Reflect | Transp | Specpow | Index | Bump)) && !image.grey {
            return Err(format!(
                "image file '{}': a one-channel component needs a grey image",
                t.file.display()
            ));
        }
        Ok(PreparedImage {
            image,
            component: t.component,
            range: t.range,
            smooth: t.smooth,
            textsurf,
            tile: t.tile,
            mapping: PreparedMapping::new(&t.mapping),
        })
    }

    fn range(&self, val: f64) -> f64 {
        let (high, low) = self.range;
        low + val * (high - low)
    }

    /// Applies the texture at the mapped point `m` (its uv already moved
    /// by the texture's transformations).
    pub fn apply(&self, m: &Mapped, normal: &mut DVec3, surf: &mut Surface) {
        if tile_skips(self.tile, m.uv.x, m.uv.y) {
            return;
        }
        let img = &*self.image;
        let (ix, iy, fx, fy) = img.locate(m.uv.x, m.uv.y);
        let val = img.value(ix, iy, fx, fy, self.smooth);
        let scale3 = |c: &mut crate::math::Color, k: DVec3| {
            *c *= crate::math::Color::new(k.x as f32, k.y as f32, k.z as f32)
        };
        let r3 = DVec3::new(self.range(val.x), self.range(val.y), self.range(val.z));
        let r1 = self.range(val.x) as f32;
        let alpha = img.alpha_value(ix, iy, fx, fy, self.smooth);
        if alpha < 0.001 {
            return;
        }
        // The modified copy; committed by the alpha rule at the end.
        let own = surf.clone();
        match self.component {
            None => {
                if let Some(t) = &self.textsurf {
                    *surf = t.clone();
                }
                scale3(&mut surf.specular, val);
                scale3(&mut surf.diffuse, val);
                scale3(&mut surf.ambient, val);
            }
            Some(ImageComponent::Ambient) => scale3(&mut surf.ambient, r3),
            Some(ImageComponent::Diffuse) => scale3(&mut surf.diffuse, r3),
            Some(ImageComponent::Specular) => scale3(&mut surf.specular, r3),
            Some(ImageComponent::Body) => scale3(&mut surf.body, r3),
            Some(ImageComponent::Reflect) => surf.reflect *= r1,
            Some(ImageComponent::Transp) => surf.transp *= r1,
            Some(ImageComponent::Specpow) => surf.specpow *= r1,
            Some(ImageComponent::Index) => surf.index *= r1,
            Some(ImageComponent::Bump) => {
                let right = img.value(ix + 1, iy, fx, fy, self.smooth).x;
                let above = img.value(ix, iy + 1, fx, fy, self.smooth).x;
                let k = self.range.0 - self.range.1;
                *normal = bump_from_slopes(*normal, m, k * (right - val.x), k * (above - val.x));
                return;
            }
        }
        if alpha < 0.999 {
            let modified = std::mem::replace(surf, own);
            super::blend(surf, &modified, alpha);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Color;

    #[test]
    fn a_png_with_alpha_keeps_it_and_others_are_opaque() {
        use ::image::codecs::png::PngEncoder;
        use ::image::{ExtendedColorType, ImageEncoder};
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.png");
        // 1 × 2: top pixel alpha 255, bottom alpha 51.
        let mut bytes = Vec::new();
        PngEncoder::new(&mut bytes)
            .write_image(
                &[10, 20, 30, 255, 40, 50, 60, 51],
                1,
                2,
                ExtendedColorType::Rgba8,
            )
            .unwrap();
        std::fs::write(&path, bytes).unwrap();
        let t = TextureImage::read(&path).unwrap();
        assert_eq!(t.alpha, Some(vec![51.0 / 255.0, 1.0]));
        assert_eq!(t.pixels[0], DVec3::new(40.0, 50.0, 60.0) / 255.0);
        assert_eq!(
            t.alpha_value(0, 0, 0.0, 0.5, true),
            0.5 * (51.0 / 255.0) + 0.5
        );
        let opaque = tiny();
        assert_eq!(opaque.alpha_value(1, 1, 0.5, 0.5, true), 1.0);
    }

    #[test]
    fn alpha_leaves_blends_or_replaces() {
        let own = Surface::default_surface();
        let mut t = prepared(Some(ImageComponent::Diffuse), (0.0, 0.0));
        // Alpha per pixel (file order, top row first): 0, 0.5 / 1, 0.0005.
        let mut image = tiny();
        image.set_alpha(&[0.0, 0.5, 1.0, 0.0005]);
        t.image = std::sync::Arc::new(image);
        let at = |t: &PreparedImage, u: f64, v: f64| {
            let mut s = own.clone();
            let mut n = DVec3::Z;
            t.apply(&mapped(u, v), &mut n, &mut s);
            s
        };
        // Range 0 0 makes the diffuse colour black where applied.
        assert_eq!(at(&t, 0.25, 0.25).diffuse, Color::ZERO); // alpha 1
        assert_eq!(at(&t, 0.75, 0.25), own); // alpha 0.0005
        assert_eq!(at(&t, 0.25, 0.75), own); // alpha 0
                                             // Alpha 0.5: own·(1 − 0.5) + black·0.5.
        let half = at(&t, 0.75, 0.75).diffuse;
        assert!(
            (half - own.diffuse * 0.5).abs().max_element() < 1e-6,
            "{half}"
        );
    }

    /// 2 × 2, stored top row first: top 0.8 0.6, bottom 0.2 0.4 (grey).
    fn tiny() -> TextureImage {
        let top = [Color::splat(0.8), Color::splat(0.6)];
        let bottom = [Color::splat(0.2), Color::splat(0.4)];
        let image = crate::render::Image {
            width: 2,
            height: 2,
            pixels: [top, bottom].concat(),
        };
        TextureImage::from_image(&image).unwrap()
    }

    #[test]
    fn row_zero_is_the_bottom_and_values_are_bytes_over_255() {
        let t = tiny();
        assert!(t.grey);
        assert_eq!(t.at(0, 0).x, 51.0 / 255.0);
        assert_eq!(t.at(1, 1).x, 153.0 / 255.0);
        // u 0.75, v 0.25: pixel (1, 0), the bottom right.
        let (ix, iy, fx, fy) = t.locate(0.75, 0.25);
        assert_eq!((ix, iy, fx, fy), (1, 0, 0.5, 0.5));
        assert_eq!(t.value(ix, iy, fx, fy, false).x, 102.0 / 255.0);
        // u and v are reduced to their fractional parts.
        assert_eq!(t.locate(-0.25, 3.25), (1, 0, 0.5, 0.5));
    }

    #[test]
    fn smooth_blends_with_the_right_and_upper_pixels_wrapping() {
        let t = tiny();
        let (b0, b1, t0, t1) = (51.0 / 255.0, 102.0 / 255.0, 204.0 / 255.0, 153.0 / 255.0);
        // At the lower-left corner of pixel (0, 0) the value is its own.
        assert_eq!(t.value(0, 0, 0.0, 0.0, true).x, b0);
        let mid = t.value(0, 0, 0.5, 0.5, true).x;
        assert!((mid - (b0 + b1 + t0 + t1) / 4.0).abs() < 1e-15);
        // Pixel (1, 1) blends with (0, 1), (1, 0) and (0, 0).
        let wrap = t.value(1, 1, 0.25, 0.0, true).x;
        assert!((wrap - (0.75 * t1 + 0.25 * t0)).abs() < 1e-15);
    }

    #[test]
    fn the_tile_rule_follows_the_four_cases() {
        assert!(!tile_skips((0.0, 0.0), 5.0, -3.0));
        // Positive: that many copies from the origin.
        assert!(!tile_skips((2.0, 1.0), 1.5, 0.5));
        assert!(tile_skips((2.0, 1.0), 2.5, 0.5));
        assert!(tile_skips((2.0, 1.0), 1.5, -0.5));
        // One negative: a gap of that many copies.
        assert!(tile_skips((0.0, -1.0), 7.0, 0.5));
        assert!(!tile_skips((0.0, -1.0), 7.0, 1.5));
        // Both negative: a rectangular hole.
        assert!(tile_skips((-2.0, -1.0), 1.0, 0.5));
        assert!(!tile_skips((-2.0, -1.0), 3.0, 0.5));
        assert!(!tile_skips((-2.0, -1.0), 1.0, 1.5));
        // Mixed: limited along u, a gap along v.
        assert!(tile_skips((2.0, -1.0), 1.0, 0.5));
        assert!(!tile_skips((2.0, -1.0), 1.0, 1.5));
        assert!(tile_skips((2.0, -1.0), 3.0, 1.5));
        assert!(!tile_skips((1.5, 0.0), 1.4, 9.0));
    }

    fn prepared(component: Option<ImageComponent>, range: (f64, f64)) -> PreparedImage {
        PreparedImage {
            image: std::sync::Arc::new(tiny()),
            component,
            range,
            smooth: false,
            textsurf: None,
            tile: (0.0, 0.0),
            mapping: PreparedMapping::Uv,
        }
    }

    fn mapped(u: f64, v: f64) -> Mapped {
        Mapped {
            uv: glam::DVec2::new(u, v),
            pu: DVec3::X,
            pv: DVec3::Y,
        }
    }

    #[test]
    fn components_ranges_and_textsurf_apply_as_the_spec_says() {
        let own = Surface::default_surface();
        let mut red = Surface::fresh();
        red.ambient = Color::new(1.0, 0.0, 0.0);
        red.diffuse = Color::new(1.0, 0.0, 0.0);
        let val = (51.0 / 255.0) as f32; // pixel (0, 0)
        let mut n = DVec3::Z;
        // Default: all colours, range ignored, textsurf replaces.
        let mut s = own.clone();
        let mut t = prepared(None, (2.0, 1.0));
        t.apply(&mapped(0.25, 0.25), &mut n, &mut s);
        assert_eq!(s.diffuse, own.diffuse * val);
        assert_eq!(s.specular, own.specular * val);
        t.textsurf = Some(red.clone());
        let mut s = own.clone();
        t.apply(&mapped(0.25, 0.25), &mut n, &mut s);
        assert_eq!(s.ambient, red.ambient * val);
        // A component: range maps 1 to high, 0 to low; textsurf ignored.
        let mut t = prepared(Some(ImageComponent::Diffuse), (2.0, 1.0));
        t.textsurf = Some(red);
        let mut s = own.clone();
        t.apply(&mapped(0.25, 0.25), &mut n, &mut s);
        let r = (1.0 + 51.0 / 255.0) as f32;
        assert_eq!(s.diffuse, own.diffuse * r);
        assert_eq!(s.ambient, own.ambient);
        let mut s = own.clone();
        prepared(Some(ImageComponent::Reflect), (1.0, 0.0)).apply(
            &mapped(0.25, 0.75),
            &mut n,
            &mut s,
        );
        assert_eq!(s.reflect, own.reflect * (204.0f64 / 255.0) as f32);
        // Skipped where the tile rule says.
        let mut t = prepared(Some(ImageComponent::Diffuse), (2.0, 1.0));
        t.tile = (1.0, 1.0);
        let mut s = own.clone();
        t.apply(&mapped(1.25, 0.25), &mut n, &mut s);
        assert_eq!(s, own);
    }

    #[test]
    fn the_bump_component_tilts_by_the_differences_to_the_neighbours() {
        let mut s = Surface::default_surface();
        let mut n = DVec3::Z;
        // Pixel (0, 0) = 51: right 102, above 204; range 1 0.
        prepared(Some(ImageComponent::Bump), (1.0, 0.0)).apply(&mapped(0.25, 0.25), &mut n, &mut s);
        let (fu, fv) = (51.0 / 255.0, 153.0 / 255.0);
        let want = (DVec3::Z + DVec3::new(-fu, 0.0, 0.0) - DVec3::new(0.0, fv, 0.0)).normalize();
        assert!((n - want).length() < 1e-12);
        // A uniform image with range 1 0.5 does not tilt (glint's rule).
        let mut t = prepared(Some(ImageComponent::Bump), (1.0, 0.5));
        t.image = std::sync::Arc::new(TextureImage {
            width: 1,
            height: 1,
            grey: true,
            pixels: vec![DVec3::splat(0.5)],
            alpha: None,
        });
        let mut n = DVec3::Z;
        t.apply(&mapped(0.5, 0.5), &mut n, &mut s);
        assert_eq!(n, DVec3::Z);
    }
}
