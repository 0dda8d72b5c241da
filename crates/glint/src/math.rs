//! Small geometric vocabulary shared by every module: vectors (glam's `Vec3`),
//! rays, axis-aligned boxes, and the robust origin offset used when a ray is
//! spawned from a surface.
//!
//! Geometry is `f32` throughout (DESIGN.md); instead of double precision,
//! secondary rays start from a point pushed off the surface by a few ulps
//! along the geometric normal ("A Fast and Robust Method for Avoiding
//! Self-Intersection", Wächter & Binder, Ray Tracing Gems, ch. 6).

pub use glam::Vec3;

/// Linear RGB, nominally 0..1 per channel.
pub type Color = Vec3;

/// A ray with a unit-length direction, so that `t` is a distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3,
    pub dir: Vec3,
}

impl Ray {
    /// A ray from `origin` along `dir`, which is normalised here.
    #[inline]
    pub fn new(origin: Vec3, dir: Vec3) -> Ray {
        Ray {
            origin,
            dir: dir.normalize(),
        }
    }

    #[inline]
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.dir * t
    }
}

/// An axis-aligned bounding box; `Aabb::EMPTY` contains nothing and is the
/// identity of `union`.
/// Laid out as six `f32`s in order (`accel/simd.rs` loads four at a time).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::splat(f32::INFINITY),
        max: Vec3::splat(f32::NEG_INFINITY),
    };

    #[inline]
    pub fn new(min: Vec3, max: Vec3) -> Aabb {
        Aabb { min, max }
    }

    /// The smallest box holding all `points`.
    pub fn from_points<'a>(points: impl IntoIterator<Item = &'a Vec3>) -> Aabb {
        points
            .into_iter()
            .fold(Aabb::EMPTY, |b, &p| b.grow_point(p))
    }

    #[inline]
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    #[inline]
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.min(o.min),
            max: self.max.max(o.max),
        }
    }

    #[inline]
    pub fn grow_point(&self, p: Vec3) -> Aabb {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    #[inline]
    pub fn centroid(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    #[inline]
    pub fn extent(&self) -> Vec3 {
        self.max - self.min
    }

    /// Surface area, 0 for an empty box (the SAH weights children by it).
    #[inline]
    pub fn surface_area(&self) -> f32 {
        if self.is_empty() {
            return 0.0;
        }
        let e = self.extent();
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }

    /// Slab test: the entry distance if the ray meets the box within
    /// `[0, t_max]`. `inv_dir` is `1 / ray.dir` (infinities allowed).
    #[inline(always)]
    pub fn entry(&self, origin: Vec3, inv_dir: Vec3, t_max: f32) -> Option<f32> {
        let t0 = (self.min - origin) * inv_dir;
        let t1 = (self.max - origin) * inv_dir;
        // A ray lying exactly in a slab plane gives 0 * inf = NaN there and
        // misses; only zero-area hits are lost that way.
        let near = t0.min(t1).max_element().max(0.0);
        let far = t0.max(t1).min_element().min(t_max);
        (near <= far).then_some(near)
    }
}

/// Pushes `p`, a point on a surface, off it along `n` (the geometric normal
/// on the side the new ray leaves into) by an amount that scales with the
/// magnitude of `p`'s coordinates, so that the new ray does not find the
/// surface it starts on.
#[inline]
pub fn offset_origin(p: Vec3, n: Vec3) -> Vec3 {
    const ORIGIN: f32 = 1.0 / 32.0;
    const FLOAT_SCALE: f32 = 1.0 / 65536.0;
    const INT_SCALE: f32 = 256.0;
    let step = |x: f32, nx: f32| -> f32 {
        let of_i = (INT_SCALE * nx) as i32;
        let bits = x.to_bits() as i32;
        let moved = f32::from_bits((bits + if x < 0.0 { -of_i } else { of_i }) as u32);
        if x.abs() < ORIGIN {
            x + FLOAT_SCALE * nx
        } else {
            moved
        }
    };
    Vec3::new(step(p.x, n.x), step(p.y, n.y), step(p.z, n.z))
}

/// The origin for a ray leaving a surface point along `dir`: pushed to the
/// side of the geometric normal that `dir` goes into.
#[inline]
pub fn leave(point: Vec3, geometric_normal: Vec3, dir: Vec3) -> Vec3 {
    if dir.dot(geometric_normal) >= 0.0 {
        offset_origin(point, geometric_normal)
    } else {
        offset_origin(point, -geometric_normal)
    }
}

/// Mirror direction of `d` about the unit normal `n`.
#[inline]
pub fn reflect(d: Vec3, n: Vec3) -> Vec3 {
    d - n * (2.0 * d.dot(n))
}

/// Refraction of unit `d` through unit normal `n` (facing against `d`) with
/// relative index `eta = n_from / n_to`; `None` under total internal
/// reflection.
#[inline]
pub fn refract(d: Vec3, n: Vec3, eta: f32) -> Option<Vec3> {
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        None
    } else {
        Some(d * eta + n * (eta * cos_i - k.sqrt()))
    }
}

/// Any unit vector perpendicular to unit `n`.
pub fn perpendicular(n: Vec3) -> Vec3 {
    let a = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    n.cross(a).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_entry_and_miss() {
        let b = Aabb::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let r = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
        assert_eq!(b.entry(r.origin, r.dir.recip(), f32::INFINITY), Some(4.0));
        assert_eq!(b.entry(r.origin, r.dir.recip(), 3.0), None);
        let inside = Ray::new(Vec3::ZERO, Vec3::Y);
        assert_eq!(b.entry(inside.origin, inside.dir.recip(), 10.0), Some(0.0));
        let away = Ray::new(Vec3::new(-5.0, 0.0, 0.0), -Vec3::X);
        assert_eq!(b.entry(away.origin, away.dir.recip(), f32::INFINITY), None);
    }

    #[test]
    fn flat_box_of_a_planar_polygon_is_hit() {
        // Boxes of axis-aligned polygons have zero thickness.
        let b = Aabb::new(Vec3::new(0.0, 0.0, 1.0), Vec3::new(1.0, 1.0, 1.0));
        let r = Ray::new(Vec3::new(0.5, 0.5, 3.0), -Vec3::Z);
        assert_eq!(b.entry(r.origin, r.dir.recip(), 10.0), Some(2.0));
        let oblique = Ray::new(Vec3::new(0.5, -1.0, 3.0), Vec3::new(0.0, 1.0, -1.0));
        assert!(b.entry(oblique.origin, oblique.dir.recip(), 10.0).is_some());
    }

    #[test]
    fn surface_area_and_union() {
        let a = Aabb::new(Vec3::ZERO, Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(a.surface_area(), 22.0);
        assert_eq!(Aabb::EMPTY.surface_area(), 0.0);
        assert_eq!(Aabb::EMPTY.union(&a), a);
    }

    #[test]
    fn offset_moves_to_the_normal_side() {
        for p in [Vec3::ZERO, Vec3::new(1000.0, -3.0, 0.01), Vec3::splat(-7.5)] {
            let n = Vec3::new(0.3, -0.5, 0.8).normalize();
            let q = offset_origin(p, n);
            assert!((q - p).dot(n) > 0.0, "{p:?} -> {q:?}");
            assert!((q - p).length() < 1e-3 * (1.0 + p.length()));
        }
    }

    #[test]
    fn refraction_obeys_snell_and_total_internal_reflection() {
        let n = Vec3::Y;
        let d = Vec3::new(0.6, -0.8, 0.0);
        let t = refract(d, n, 1.0 / 1.5).unwrap();
        assert!((t.length() - 1.0).abs() < 1e-6);
        let sin_i = 0.6;
        let sin_t = t.x;
        assert!((sin_i - 1.5 * sin_t).abs() < 1e-6);
        // From glass to air at a steep angle: total internal reflection.
        assert!(refract(Vec3::new(0.8, -0.6, 0.0), n, 1.5).is_none());
        assert_eq!(reflect(d, n), Vec3::new(0.6, 0.8, 0.0));
    }
}
