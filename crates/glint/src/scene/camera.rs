//! The view: eye, look-at point, up vector, image size, and how a pixel
//! becomes a ray. NFF's rule (nff.md) spans the vertical field of view
//! between the centres of the top and bottom rows with square pixels;
//! Rayshade's (spec 5.2) gives the horizontal field of view, derives the
//! vertical one as hfov·yres/xres unless given, and puts pixel centres at
//! integer screen coordinates counted from the bottom-left (a half-pixel
//! offset from a symmetric frustum, kept for pixel-for-pixel comparisons).

use crate::math::Vec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// NFF: `angle` is the vertical field of view between row centres.
    Nff,
    /// Rayshade: `angle` is the horizontal field of view, `vertical` the
    /// vertical one when given.
    Rayshade { vertical: Option<f32> },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub from: Vec3,
    pub at: Vec3,
    /// Not necessarily perpendicular to the view direction nor unit length.
    pub up: Vec3,
    /// Field of view in degrees, as `projection` reads it.
    pub angle: f32,
    /// Near clipping distance; ignored for eye rays, as the SPD counts assume.
    pub hither: f32,
    pub width: u32,
    pub height: u32,
    pub projection: Projection,
    /// Lens half-width for depth of field (0: a pinhole), focal distance
    /// (`None`: the distance to `at`), eye separation for stereo.
    pub aperture: f32,
    pub focal_distance: Option<f32>,
    pub eye_separation: Option<f32>,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            from: Vec3::new(0.0, 0.0, 5.0),
            at: Vec3::ZERO,
            up: Vec3::Y,
            angle: 45.0,
            hither: 0.0,
            width: 512,
            height: 512,
            projection: Projection::Nff,
            aperture: 0.0,
            focal_distance: None,
            eye_separation: None,
        }
    }
}

impl Camera {
    /// Rayshade's default view (5.1): from (0, −10, 0) at the origin, z up,
    /// 45° across, 512 × 512.
    pub fn rayshade_default() -> Camera {
        Camera {
            from: Vec3::new(0.0, -10.0, 0.0),
            at: Vec3::ZERO,
            up: Vec3::Z,
            angle: 45.0,
            projection: Projection::Rayshade { vertical: None },
            ..Camera::default()
        }
    }
}

/// A view given on the command line (`--camera EYE:LOOK[:UP[:FOV]]`),
/// replacing the scene's own: eye and look-at point, and optionally the up
/// vector and the field of view in degrees, as the scene's camera reads
/// it (vertical for NFF and meshes, horizontal for Rayshade).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraOverride {
    pub from: Vec3,
    pub at: Vec3,
    pub up: Option<Vec3>,
    pub angle: Option<f32>,
}

impl CameraOverride {
    /// Parses `X,Y,Z:X,Y,Z[:X,Y,Z[:DEGREES]]`.
    pub fn parse(text: &str) -> Result<CameraOverride, String> {
        let parts: Vec<&str> = text.split(':').collect();
        if !(2..=4).contains(&parts.len()) {
            return Err(format!(
                "expected EYE:LOOK[:UP[:FOV]] with points as X,Y,Z, found {} part{}",
                parts.len(),
                if parts.len() == 1 { "" } else { "s" }
            ));
        }
        let triple = |what: &str, s: &str| -> Result<Vec3, String> {
            let v: Vec<f32> = s
                .split(',')
                .map(|x| x.trim().parse::<f32>().ok().filter(|v| v.is_finite()))
                .collect::<Option<_>>()
                .ok_or_else(|| format!("{what} '{s}' is not three numbers X,Y,Z"))?;
            match v.as_slice() {
                [x, y, z] => Ok(Vec3::new(*x, *y, *z)),
                _ => Err(format!("{what} '{s}' is not three numbers X,Y,Z")),
            }
        };
        let from = triple("the eye", parts[0])?;
        let at = triple("the look-at point", parts[1])?;
        if from == at {
            return Err("the eye and the look-at point are the same".into());
        }
        let up = parts
            .get(2)
            .map(|s| triple("the up vector", s))
            .transpose()?;
        if let Some(u) = up {
            if u.cross(at - from).length() == 0.0 {
                return Err("the up vector is zero or along the view direction".into());
            }
        }
        let angle = match parts.get(3) {
            None => None,
            Some(s) => match s.trim().parse::<f32>() {
                Ok(a) if a > 0.0 && a < 180.0 => Some(a),
                _ => {
                    return Err(format!(
                        "the field of view '{s}' is not a number of degrees between 0 and 180"
                    ))
                }
            },
        };
        Ok(CameraOverride {
            from,
            at,
            up,
            angle,
        })
    }

    pub fn apply(&self, camera: &mut Camera) {
        camera.from = self.from;
        camera.at = self.at;
        if let Some(up) = self.up {
            camera.up = up;
        }
        if let Some(angle) = self.angle {
            camera.angle = angle;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_overrides_parse_and_refuse_what_makes_no_view() {
        let c = CameraOverride::parse("1,2,3:0,0,0:0,0,1:30").unwrap();
        assert_eq!(
            (c.from, c.at, c.up, c.angle),
            (
                Vec3::new(1.0, 2.0, 3.0),
                Vec3::ZERO,
                Some(Vec3::Z),
                Some(30.0)
            )
        );
        let mut cam = Camera::default();
        CameraOverride::parse("0,0,9:0,0,0")
            .unwrap()
            .apply(&mut cam);
        assert_eq!(
            (cam.from, cam.up, cam.angle),
            (Vec3::new(0.0, 0.0, 9.0), Vec3::Y, 45.0)
        );
        for bad in [
            "1,2,3",
            "1,2:0,0,0",
            "1,2,3:1,2,3",
            "0,0,1:0,0,0:0,0,5",
            "0,0,1:0,0,0:0,1,0:200",
            "a,b,c:0,0,0",
            "1,2,3:0,0,0:0,1,0:30:x",
        ] {
            assert!(CameraOverride::parse(bad).is_err(), "{bad}");
        }
    }
}
