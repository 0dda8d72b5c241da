//! Analytic cases every ray/triangle test must pass, shared by the unit
//! tests of the three tests (Badouel, Möller–Trumbore, Snyder–Barr). Each
//! is run on the unit triangle (0,0,0), (1,0,0), (0,1,0), front side +z,
//! through a function that intersects it.

use crate::math::{Ray, Vec3};

/// Intersects the unit triangle: (t, β, γ) as the tests return them.
pub type UnitTest<'a> = &'a dyn Fn(&Ray, f32) -> Option<(f32, f32, f32)>;

/// Every case below.
pub fn all(hit: UnitTest) {
    hit_distance_and_barycentrics(hit);
    misses(hit);
    back_side_is_hit(hit);
}

/// Distance and barycentric coordinates of a hit from the front.
pub fn hit_distance_and_barycentrics(hit: UnitTest) {
    let r = Ray::new(Vec3::new(0.25, 0.5, 2.0), -Vec3::Z);
    let (t, b, g) = hit(&r, f32::INFINITY).unwrap();
    assert!((t - 2.0).abs() < 1e-6);
    assert!((b - 0.25).abs() < 1e-6 && (g - 0.5).abs() < 1e-6);
}

/// Outside each edge, behind the origin, beyond `t_max`, in the plane.
pub fn misses(hit: UnitTest) {
    for (x, y) in [(-0.1, 0.5), (0.5, -0.1), (0.6, 0.6)] {
        let r = Ray::new(Vec3::new(x, y, 1.0), -Vec3::Z);
        assert_eq!(hit(&r, f32::INFINITY), None, "{x} {y}");
    }
    let behind = Ray::new(Vec3::new(0.2, 0.2, 1.0), Vec3::Z);
    assert_eq!(hit(&behind, f32::INFINITY), None);
    let short = Ray::new(Vec3::new(0.2, 0.2, 1.0), -Vec3::Z);
    assert_eq!(hit(&short, 0.5), None);
    let in_plane = Ray::new(Vec3::new(-1.0, 0.2, 0.0), Vec3::X);
    assert_eq!(hit(&in_plane, f32::INFINITY), None);
    // Starting on the triangle itself: distances are open at 0, so a ray
    // leaving a surface does not meet its own start, either way.
    for dir in [Vec3::Z, -Vec3::Z, Vec3::new(0.3, 0.2, 1.0)] {
        let from_on = Ray::new(Vec3::new(0.25, 0.25, 0.0), dir);
        assert_eq!(hit(&from_on, f32::INFINITY), None, "{dir}");
    }
}

/// Triangles are hit from behind too (one-sidedness is shading's business).
pub fn back_side_is_hit(hit: UnitTest) {
    let from_below = Ray::new(Vec3::new(0.2, 0.3, -1.0), Vec3::Z);
    let (t, b, g) = hit(&from_below, f32::INFINITY).unwrap();
    assert!((t - 1.0).abs() < 1e-6 && (b - 0.2).abs() < 1e-6 && (g - 0.3).abs() < 1e-6);
}
