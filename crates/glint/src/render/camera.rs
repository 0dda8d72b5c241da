//! Eye rays from the view. Image coordinates are continuous: `(x, y)` with
//! `x` in `[0, width]` to the right and `y` in `[0, height]` downwards;
//! pixel `(i, j)` has its centre at `(i + ½, j + ½)` and its corners at
//! integer coordinates.
//!
//! NFF (nff.md): the field of view spans the centres of the top and bottom
//! pixel rows, so one pixel subtends `2 tan(angle/2) / (height − 1)` on the
//! image plane at unit distance, the same horizontally (square pixels).
//!
//! Rayshade (spec 5.2): the image plane lies through the look point, the
//! horizontal field of view spans `W = 2L tan(hfov/2)` and the vertical
//! `H = 2L tan(vfov/2)` with vfov = hfov·yres/xres unless given (a ratio of
//! angles, not tangents), and pixel `(i, j)`, rows counted from the bottom,
//! is centred on screen point `(i, j)`, the view axis passing through screen
//! point `(xres/2, yres/2)`: half a pixel off a symmetric frustum, kept so
//! that pictures compare pixel for pixel with Rayshade's.

use crate::math::{Ray, Vec3};
use crate::scene::{Camera, Projection};

#[derive(Clone, Copy, Debug)]
pub struct EyeRays {
    origin: Vec3,
    forward: Vec3,
    right: Vec3,
    up: Vec3,
    half_width: f32,
    half_height: f32,
    /// Added to `(x, y)` before centring: `(−½, −½)` for Rayshade's pixel
    /// centres on integer screen points, 0 for NFF.
    shift_x: f32,
    shift_y: f32,
    /// Depth of field (5.3): the lens's half-width along the unit right
    /// and up vectors, and the focal distance; `None` for a pinhole.
    lens: Option<Lens>,
}

#[derive(Clone, Copy, Debug)]
struct Lens {
    right: Vec3,
    up: Vec3,
    focal_distance: f32,
}

impl Lens {
    fn of(camera: &Camera, right: Vec3, up: Vec3) -> Option<Lens> {
        (camera.aperture > 0.0).then(|| Lens {
            right: right.normalize() * camera.aperture,
            up: up.normalize() * camera.aperture,
            focal_distance: camera
                .focal_distance
                .unwrap_or_else(|| (camera.at - camera.from).length()),
        })
    }
}

impl EyeRays {
    /// Eye rays for an image of `width × height` pixels seen by `camera`.
    pub fn new(camera: &Camera, width: u32, height: u32) -> EyeRays {
        if let Projection::Rayshade { vertical } = camera.projection {
            return EyeRays::rayshade(camera, vertical, width, height);
        }
        let forward = (camera.at - camera.from).normalize();
        let right = forward.cross(camera.up).normalize();
        let up = right.cross(forward);
        let span = 2.0 * (camera.angle.to_radians() * 0.5).tan();
        let pixel = span / (height.max(2) - 1) as f32;
        EyeRays {
            origin: camera.from,
            forward,
            right: right * pixel,
            up: up * pixel,
            half_width: width as f32 * 0.5,
            half_height: height as f32 * 0.5,
            shift_x: 0.0,
            shift_y: 0.0,
            lens: Lens::of(camera, right, up),
        }
    }

    /// Rayshade's mapping (5.2), in f64 and rounded once.
    fn rayshade(camera: &Camera, vertical: Option<f32>, width: u32, height: u32) -> EyeRays {
        let f = |v: Vec3| glam::DVec3::new(v.x as f64, v.y as f64, v.z as f64);
        let d = f(camera.at) - f(camera.from);
        let l = d.length();
        let dir = d / l;
        let right = dir.cross(f(camera.up)).normalize();
        let up = right.cross(dir).normalize();
        let (w, h) = (width.max(1) as f64, height.max(1) as f64);
        let hfov = camera.angle as f64;
        let vfov = vertical.map_or(hfov * h / w, |v| v as f64);
        let screen_w = 2.0 * l * (hfov.to_radians() * 0.5).tan();
        let screen_h = 2.0 * l * (vfov.to_radians() * 0.5).tan();
        let g = |v: glam::DVec3| Vec3::new(v.x as f32, v.y as f32, v.z as f32);
        let lens = Lens::of(camera, g(right), g(up));
        EyeRays {
            origin: camera.from,
            forward: g(d),
            right: g(right * (screen_w / w)),
            up: g(up * (screen_h / h)),
            half_width: (w * 0.5) as f32,
            half_height: (h * 0.5) as f32,
            shift_x: -0.5,
            shift_y: 0.5,
            lens,
        }
    }

    /// The eye ray through image point `(x, y)`.
    #[inline]
    pub fn ray(&self, x: f32, y: f32) -> Ray {
        // Rayshade's screen point of image point (x, y) is (x − ½, H − ½ − y)
        // (rows from the bottom); the shifts are 0 for NFF.
        let dir = self.forward
            + self.right * (x + self.shift_x - self.half_width)
            + self.up * (self.half_height - y - self.shift_y);
        Ray::new(self.origin, dir)
    }

    /// Whether the camera has a lens (an aperture above 0).
    pub fn has_lens(&self) -> bool {
        self.lens.is_some()
    }

    /// The eye ray through image point `(x, y)` from lens point `(ξ, η)`
    /// of `[−1, 1]²` (5.3): it starts that far across the square lens and
    /// passes through the point at the focal distance along the pinhole
    /// ray, so what lies there stays sharp. A pinhole camera ignores the
    /// lens point.
    #[inline]
    pub fn ray_through_lens(&self, x: f32, y: f32, (xi, eta): (f32, f32)) -> Ray {
        let pinhole = self.ray(x, y);
        let Some(lens) = self.lens else {
            return pinhole;
        };
        let focus = pinhole.origin + pinhole.dir * lens.focal_distance;
        let origin = pinhole.origin + lens.right * xi + lens.up * eta;
        Ray::new(origin, focus - origin)
    }

    /// How far in front of the eye `p` lies, in units of the distance to
    /// the image plane: positive in front, 0 in the eye's plane.
    #[inline]
    pub fn depth(&self, p: Vec3) -> f32 {
        (p - self.origin).dot(self.forward) / self.forward.length_squared()
    }

    /// The image point `(x, y)` where `p` appears: the inverse of `ray`,
    /// for a `p` in front of the eye (`depth(p) > 0`). The basis vectors
    /// are orthogonal, so each coordinate is one projection.
    #[inline]
    pub fn project(&self, p: Vec3) -> (f32, f32) {
        let v = (p - self.origin) / self.depth(p);
        let a = v.dot(self.right) / self.right.length_squared();
        let b = v.dot(self.up) / self.up.length_squared();
        (
            a - self.shift_x + self.half_width,
            self.half_height - self.shift_y - b,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera() -> Camera {
        Camera {
            from: Vec3::new(0.0, 0.0, 10.0),
            at: Vec3::ZERO,
            up: Vec3::new(0.0, 3.0, 1.0), // not perpendicular, not unit
            angle: 90.0,
            hither: 1.0,
            width: 101,
            height: 101,
            ..Camera::default()
        }
    }

    #[test]
    fn centre_looks_at_the_target_and_rows_span_the_angle() {
        let eye = EyeRays::new(&camera(), 101, 101);
        let centre = eye.ray(50.5, 50.5);
        assert!((centre.dir - -Vec3::Z).length() < 1e-6);
        // Centre of the top row: 45° up; of the bottom row: 45° down.
        let top = eye.ray(50.5, 0.5);
        assert!((top.dir - Vec3::new(0.0, 1.0, -1.0).normalize()).length() < 1e-6);
        let bottom = eye.ray(50.5, 100.5);
        assert!((bottom.dir - Vec3::new(0.0, -1.0, -1.0).normalize()).length() < 1e-6);
        // Right of the image is +x when looking down -z with y up.
        assert!(eye.ray(100.5, 50.5).dir.x > 0.0);
    }

    #[test]
    fn projection_inverts_the_eye_rays() {
        let mut rayshade = camera();
        rayshade.projection = Projection::Rayshade { vertical: None };
        for cam in [camera(), rayshade] {
            let eye = EyeRays::new(&cam, 120, 90);
            for (x, y) in [(0.0, 0.0), (60.0, 45.0), (119.5, 3.25), (7.0, 89.0)] {
                let ray = eye.ray(x, y);
                let p = ray.origin + ray.dir * 13.0;
                assert!(eye.depth(p) > 0.0);
                let (px, py) = eye.project(p);
                assert!((px - x).abs() < 1e-3 && (py - y).abs() < 1e-3, "{px} {py}");
            }
            assert!(eye.depth(cam.from - (cam.at - cam.from)) < 0.0);
        }
    }

    #[test]
    fn lens_rays_meet_at_the_focal_distance() {
        let mut cam = camera();
        cam.aperture = 0.5;
        cam.focal_distance = Some(4.0);
        let eye = EyeRays::new(&cam, 101, 101);
        assert!(eye.has_lens() && !EyeRays::new(&camera(), 101, 101).has_lens());
        let pinhole = eye.ray(30.0, 70.0);
        let focus = pinhole.origin + pinhole.dir * 4.0;
        for lens in [(-1.0, -1.0), (1.0, 0.0), (0.3, 0.9)] {
            let r = eye.ray_through_lens(30.0, 70.0, lens);
            // From the lens square, of half-width 0.5, in the eye's plane …
            let off = r.origin - cam.from;
            assert!(off.z.abs() < 1e-6 && off.x.abs() <= 0.5 + 1e-6 && off.length() > 0.1);
            // … through the focus point.
            let t = (focus - r.origin).dot(r.dir);
            assert!((r.origin + r.dir * t - focus).length() < 1e-4);
        }
        // Without a focal distance: the distance to the look point (10).
        cam.focal_distance = None;
        let eye = EyeRays::new(&cam, 101, 101);
        let centre = eye.ray_through_lens(50.5, 50.5, (1.0, 1.0));
        let t = -centre.origin.z / centre.dir.z;
        assert!((centre.origin + centre.dir * t).length() < 1e-4);
    }

    #[test]
    fn wide_images_keep_square_pixels() {
        let eye = EyeRays::new(&camera(), 201, 101);
        let r = eye.ray(200.5, 100.5 * 0.5);
        // 100 pixels right of centre, each 2/100 wide at unit distance.
        assert!((r.dir.x / -r.dir.z - 2.0).abs() < 1e-5);
    }
}
