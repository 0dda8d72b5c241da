//! The NFF entities that set up the scene: the view `v` and its six
//! sub-keywords, the background `b`, lights `l` and materials `f`, and the
//! rules on the order of entities. There is one view, and at most one
//! background: a second `v` or `b` is an error rather than silently
//! overriding the first, since the file is then ambiguous. Lights come after
//! the view and before any object; objects after the view.

use glam::DVec3;

use super::numbers::What;
use super::{quote, show, Reader, Result};
use crate::formats::nff_tokens::Token;
use crate::math::Color;
use crate::scene::{Camera, Light, Material, SceneSink};

const VIEW_ORDER: [&str; 6] = ["from", "at", "up", "angle", "hither", "resolution"];

impl<'a> Reader<'a> {
    /// `v` and its six sub-keywords, each required, in nff.md's order.
    pub(super) fn view(&mut self, keyword: &Token<'a>) -> Result<()> {
        if let Some(line) = self.view_line {
            let message =
                format!("expected one view, found a second 'v' (the first is on line {line})");
            return Err(self.error_at(keyword, message));
        }
        self.view_line = Some(self.line_of(keyword));

        self.sub_keyword("from")?;
        let from = self.vec3("view from")?;
        let at_keyword = self.sub_keyword("at")?;
        let at = self.vec3("view at")?;
        // Checked in f64, where no difference or product of finite f32s
        // overflows or underflows.
        let direction = at.as_dvec3() - from.as_dvec3();
        if direction == DVec3::ZERO {
            let message = format!(
                "expected an 'at' point apart from 'from', found both at {}",
                show(at)
            );
            return Err(self.error_at(&at_keyword, message));
        }
        let up_keyword = self.sub_keyword("up")?;
        let up = self.vec3("view up")?;
        let up64 = up.as_dvec3();
        // A sine below 1e-6 leaves nothing to orthogonalise against; this
        // also catches a zero `up`.
        if up64.cross(direction).length() <= 1e-6 * up64.length() * direction.length() {
            let message = format!(
                "expected an 'up' vector not parallel to the view direction {}, found {}",
                show(direction.as_vec3()),
                show(up)
            );
            return Err(self.error_at(&up_keyword, message));
        }
        self.sub_keyword("angle")?;
        let (angle, angle_token) = self.number_token(What::Named("view angle"))?;
        if !(angle > 0.0 && angle < 180.0) {
            let message = format!(
                "expected a view angle between 0 and 180 degrees (both excluded), found {}",
                quote(angle_token.text)
            );
            return Err(self.error_at(&angle_token, message));
        }
        self.sub_keyword("hither")?;
        let hither = self.number(What::Named("view hither"))?;
        self.sub_keyword("resolution")?;
        let width = self.resolution("width")?;
        let height = self.resolution("height")?;
        self.builder.view(&Camera {
            from,
            at,
            up,
            angle,
            hither,
            width,
            height,
            ..Camera::default()
        });
        Ok(())
    }

    fn sub_keyword(&mut self, word: &'static str) -> Result<Token<'a>> {
        match self.lexer.next_token() {
            Some(token) if token.text == word => Ok(token),
            Some(token) => {
                let hint = if VIEW_ORDER.contains(&token.text) {
                    " (they come in the order from, at, up, angle, hither, resolution)"
                } else {
                    ""
                };
                let message = format!(
                    "expected '{word}' (view), found {}{hint}",
                    quote(token.text)
                );
                Err(self.error_at(&token, message))
            }
            None => Err(self.error_at_end(format!("expected '{word}' (view), found end of file"))),
        }
    }

    pub(super) fn background(&mut self, keyword: &Token<'a>) -> Result<()> {
        if let Some(line) = self.background_line {
            let message = format!(
                "expected one background, found a second 'b' (the first is on line {line})"
            );
            return Err(self.error_at(keyword, message));
        }
        self.background_line = Some(self.line_of(keyword));
        let color = self.color("background")?;
        self.builder.background(color);
        Ok(())
    }

    /// `l x y z [r g b]`: the colour is there when the next token is a number.
    pub(super) fn light(&mut self, keyword: &Token<'a>) -> Result<()> {
        if self.view_line.is_none() {
            return Err(self.error_at(
                keyword,
                "expected the view 'v' before any light, found 'l'".into(),
            ));
        }
        if let Some(line) = self.first_object_line {
            let message = format!(
                "expected lights before objects, found 'l' after the first object (line {line})"
            );
            return Err(self.error_at(keyword, message));
        }
        let position = self.vec3("light position")?;
        let color = if self.lexer.peek_token().is_some_and(|t| t.looks_numeric()) {
            self.color("light colour")?
        } else {
            Color::ONE
        };
        self.builder.light(&Light::point(position, color));
        Ok(())
    }

    /// `f r g b Kd Ks Shine T ior`: a new material for what follows.
    pub(super) fn surface(&mut self) -> Result<()> {
        let color = self.color("surface colour")?;
        let kd = self.number(What::Named("surface Kd"))?;
        let ks = self.number(What::Named("surface Ks"))?;
        let shine = self.number(What::Named("surface Shine"))?;
        let transmittance = self.number(What::Named("surface T"))?;
        let (ior, ior_token) = self.number_token(What::Named("surface ior"))?;
        // Snell's law divides by the index; an opaque surface never uses it
        // (the SPD files write 0 there).
        if transmittance > 0.0 && ior <= 0.0 {
            let message = format!(
                "expected a positive index of refraction for a transmitting surface (T = {transmittance}), found {}",
                quote(ior_token.text)
            );
            return Err(self.error_at(&ior_token, message));
        }
        if self.materials >= u32::MAX as u64 {
            return Err(self.error_at(
                &ior_token,
                "expected at most 2^32 materials, found more".into(),
            ));
        }
        self.materials += 1;
        self.builder.material(&Material {
            color,
            kd,
            ks,
            shine,
            transmittance,
            ior,
        });
        Ok(())
    }

    pub(super) fn check_object_order(&mut self, keyword: &Token<'a>) -> Result<()> {
        if self.view_line.is_none() {
            let message = format!(
                "expected the view 'v' before any object, found {}",
                quote(keyword.text)
            );
            return Err(self.error_at(keyword, message));
        }
        if self.first_object_line.is_none() {
            self.first_object_line = Some(self.line_of(keyword));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::formats::nff::tests::{assert_fails, fail, read, scene, view_with, VIEW};
    use crate::math::{Color, Vec3};
    use crate::scene::{Light, Material};

    // --- good input -------------------------------------------------------

    #[test]
    fn view_background_and_name() {
        let s = read(&format!("b 0.078 0.361 0.753\n{VIEW}")).scene;
        assert_eq!(s.name, "t.nff");
        assert_eq!(s.background, Vec3::new(0.078, 0.361, 0.753));
        let c = s.camera;
        assert_eq!(
            (c.from, c.at, c.up),
            (Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y)
        );
        assert_eq!((c.angle, c.hither, c.width, c.height), (45.0, 1.0, 64, 48));
    }

    #[test]
    fn coloured_and_white_lights() {
        let s = scene("l 1 2 3\nl 4 5 6 0.5 0.25 1\nl 7 8 9\n");
        assert_eq!(s.lights.len(), 3);
        assert_eq!(
            s.lights[0],
            Light::point(Vec3::new(1.0, 2.0, 3.0), Color::ONE)
        );
        assert_eq!(s.lights[1].color, Vec3::new(0.5, 0.25, 1.0));
        assert_eq!(s.lights[2].color, Color::ONE);
        // The colour may sit on the next line, and a light may end the file.
        let s = scene("l 1 2 3\n0.5 0.5 0.5\nl 0 0 0");
        assert_eq!(s.lights[0].color, Vec3::splat(0.5));
        assert_eq!(s.lights[1].color, Color::ONE);
    }

    #[test]
    fn materials_follow_f_and_default_comes_first() {
        let s = scene("s 0 0 0 1\nf 1 0 0 1 0 0 0 0\ns 1 0 0 1\ns 2 0 0 1\nf 0 1 0 1 0 0 0 0\nf 0 0 1 0.5 0.5 10 0.5 1.5\np 3 0 0 0 1 0 0 0 1 0\n");
        assert_eq!(s.materials.len(), 4);
        assert_eq!(s.materials[0], Material::default());
        assert_eq!(s.materials[1].color, Vec3::X);
        let last = s.materials[3];
        assert_eq!(
            (last.kd, last.ks, last.shine, last.transmittance, last.ior),
            (0.5, 0.5, 10.0, 0.5, 1.5)
        );
        let used: Vec<u32> = s
            .flat_primitives()
            .into_iter()
            .map(|o| o.material())
            .collect();
        assert_eq!(used, [0, 1, 1, 3]);
        // No default when the first object already has an `f`.
        let s = scene("f 1 1 1 1 0 0 0 0\ns 0 0 0 1\n");
        assert_eq!(
            (s.materials.len(), s.flat_primitives()[0].material()),
            (1, 0)
        );
    }

    #[test]
    fn f_and_b_may_come_before_the_view() {
        let s = read(&format!("b 1 1 1\nf 1 0 0 1 0 0 0 0\n{VIEW}s 0 0 0 1\n")).scene;
        assert_eq!(s.background, Color::ONE);
        assert_eq!(s.flat_primitives()[0].material(), 0);
        assert_eq!(s.materials[0].color, Vec3::X);
    }

    #[test]
    fn opaque_surfaces_may_have_ior_zero() {
        let s = scene("f 1 0.2 0.2 1 0 100000 0 0\n");
        assert_eq!(s.materials[0].ior, 0.0);
    }

    // --- bad input: one test per rule -------------------------------------

    #[test]
    fn object_before_the_view() {
        let (line, column, message) = fail("s 0 0 0 1\nv\n");
        assert_eq!((line, column), (1, 1));
        assert_eq!(
            message,
            "expected the view 'v' before any object, found 's'"
        );
        let (line, column, message) = fail("b 0 0 0\n  pp 3\n");
        assert_eq!((line, column), (2, 3));
        assert_eq!(
            message,
            "expected the view 'v' before any object, found 'pp'"
        );
    }

    #[test]
    fn light_before_the_view() {
        let (line, column, message) = fail("l 0 0 0\n");
        assert_eq!((line, column), (1, 1));
        assert_eq!(message, "expected the view 'v' before any light, found 'l'");
    }

    #[test]
    fn light_after_an_object() {
        assert_fails(
            "l 1 1 1\ns 0 0 0 1\nf 1 1 1 1 0 0 0 0\n l 2 2 2\n",
            11,
            2,
            &["expected lights before objects, found 'l' after the first object (line 9)"],
        );
    }

    #[test]
    fn a_second_view_or_background() {
        assert_fails(
            "v\n",
            8,
            1,
            &["expected one view, found a second 'v' (the first is on line 1)"],
        );
        let (line, column, message) = fail(&format!("b 0 0 0\n{VIEW}b 1 1 1\n"));
        assert_eq!((line, column), (9, 1));
        assert_eq!(
            message,
            "expected one background, found a second 'b' (the first is on line 1)"
        );
    }

    #[test]
    fn missing_or_misordered_view_sub_keyword() {
        let cases = [
            (
                "v\nat 0 0 0\n",
                2,
                1,
                "expected 'from' (view), found 'at' (they come in the order",
            ),
            (
                "v from 0 0 5 at 0 0 0 angle 45\n",
                1,
                23,
                "expected 'up' (view), found 'angle'",
            ),
            (
                "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 resolution 4 4",
                1,
                41,
                "expected 'hither' (view), found 'resolution'",
            ),
            (
                "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1\ns 0 0 0 1",
                2,
                1,
                "expected 'resolution' (view), found 's'",
            ),
            (
                "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 ",
                1,
                50,
                "expected 'resolution' (view), found end of file",
            ),
            (
                "v\nfrom 0 0 5\nfrom 0 0 0\n",
                3,
                1,
                "expected 'at' (view), found 'from'",
            ),
            (
                "v FROM 0 0 5\n",
                1,
                3,
                "expected 'from' (view), found 'FROM'",
            ),
        ];
        for (text, line, column, expected) in cases {
            let (l, c, message) = fail(text);
            assert_eq!((l, c), (line, column), "{text:?}: {message}");
            assert!(message.starts_with(expected), "{message:?}");
        }
    }

    #[test]
    fn resolution_not_a_positive_integer() {
        for (resolution, column, found) in [
            ("0 512", 12, "'0'"),
            ("512 -5", 16, "'-5'"),
            ("512.5 512", 12, "'512.5'"),
            ("512 1e3", 16, "'1e3'"),
            ("99999999999 1", 12, "'99999999999'"),
        ] {
            let (line, c, message) = fail(&view_with(resolution, "45", "0 0 5", "0 1 0"));
            assert_eq!((line, c), (7, column), "{message}");
            assert!(
                message.starts_with("expected a positive whole number (view resolution "),
                "{message}"
            );
            assert!(message.ends_with(&format!("found {found}")), "{message}");
        }
        let (line, column, message) =
            fail("v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 resolution 64");
        assert_eq!((line, column), (1, 63));
        assert_eq!(
            message,
            "expected a positive whole number (view resolution height), found end of file"
        );
    }

    #[test]
    fn angle_outside_0_to_180() {
        for angle in ["0", "180", "-45", "200"] {
            let (line, column, message) = fail(&view_with("4 4", angle, "0 0 5", "0 1 0"));
            assert_eq!((line, column), (5, 7));
            assert_eq!(message, format!("expected a view angle between 0 and 180 degrees (both excluded), found '{angle}'"));
        }
        // Just inside is fine.
        read(&view_with("4 4", "179.9", "0 0 5", "0 1 0"));
    }

    #[test]
    fn from_equal_to_at() {
        let (line, column, message) = fail(&view_with("4 4", "45", "0 0 0", "0 1 0"));
        assert_eq!((line, column), (3, 1));
        assert_eq!(
            message,
            "expected an 'at' point apart from 'from', found both at (0 0 0)"
        );
    }

    #[test]
    fn up_parallel_to_the_view_direction() {
        for up in ["0 0 1", "0 0 -3", "0 0 0"] {
            let (line, column, message) = fail(&view_with("4 4", "45", "0 0 5", up));
            assert_eq!((line, column), (4, 1), "{message}");
            assert!(
                message.starts_with(
                    "expected an 'up' vector not parallel to the view direction (0 0 -5), found ("
                ),
                "{message}"
            );
        }
        // Skew but not parallel is fine: the renderer orthogonalises it.
        read(&view_with("4 4", "45", "0 0 5", "0 1 1"));
    }

    #[test]
    fn transmitting_surface_without_a_positive_ior() {
        for ior in ["0", "-1.5"] {
            assert_fails(
                &format!("f 1 1 1 0.5 0.5 10 0.5 {ior}\n"),
                8,
                24,
                &[&format!("expected a positive index of refraction for a transmitting surface (T = 0.5), found '{ior}'")],
            );
        }
    }
}
