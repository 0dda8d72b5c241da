//! Convex polyhedra as sets of planes (the source text, after Kay &
//! Kajiya's slabs): a solid is the intersection of N half-spaces
//! `n·x ≤ d`, each given by an outward unit normal `n` and offset `d`. A ray
//! is tested by clipping its interval `[0, t_max]` against each plane in
//! turn — a plane the ray crosses going in raises the near end, one it
//! crosses going out lowers the far end, and a ray parallel to a plane and
//! outside it misses at once — and the solid is hit when the interval is
//! still non-empty at the end. The plane that raised the near end last is
//! where the ray enters, and gives the normal. There are no edges and no
//! inside tests, so there are no special cases at edges either. A ray that
//! starts inside hits the plane where it leaves, whose normal also points
//! out.
//!
//! Bounds come from the vertices, found as the points where three planes
//! meet that lie inside all the others; that costs O(N⁴) at worst, which is
//! why a polyhedron has at most `Polyhedron::MAX_PLANES` planes (the source
//! text: for many planes, polygons in an efficiency scheme do better). A
//! plane set that encloses no volume, or leaves a direction open, is
//! refused: it has no finite box.
//!
//! In NFF this is glint's extension `ph` (docs/nff-extensions.md).

use std::fmt;

use glam::DVec3;

use crate::math::{Aabb, Ray, Vec3};

/// A half-space `normal·x ≤ offset`: the solid lies on the side opposite
/// the normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    pub normal: Vec3,
    pub offset: f32,
}

impl Plane {
    pub fn new(normal: Vec3, offset: f32) -> Plane {
        Plane { normal, offset }
    }
}

/// Why a set of planes is not a polyhedron glint can render.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PolyhedronError {
    /// Fewer than 4 planes, or more than `Polyhedron::MAX_PLANES`.
    PlaneCount(usize),
    /// The normal of plane `index` (0-based) has no direction.
    ZeroNormal(usize),
    /// Plane `index` has a non-finite number, or one that overflows when
    /// its normal is brought to unit length.
    NotFinite(usize),
    /// Some direction leaves the solid: no finite box holds it.
    Unbounded,
    /// The half-spaces have no common interior.
    Empty,
}

impl fmt::Display for PolyhedronError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            PolyhedronError::PlaneCount(n) => write!(
                f,
                "{n} planes, where a polyhedron needs 4 to {}",
                Polyhedron::MAX_PLANES
            ),
            PolyhedronError::ZeroNormal(i) => write!(f, "plane {} has a zero normal", i + 1),
            PolyhedronError::NotFinite(i) => {
                write!(f, "plane {} is not finite at unit normal length", i + 1)
            }
            PolyhedronError::Unbounded => {
                f.write_str("the planes leave the solid open in some direction (unbounded)")
            }
            PolyhedronError::Empty => f.write_str("the planes enclose no volume (empty)"),
        }
    }
}

impl std::error::Error for PolyhedronError {}

/// A bounded convex solid with a non-empty interior, as planes with unit
/// outward normals. Only `new` (and `cuboid`) make one, so every value is
/// valid and knows its box.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyhedron {
    planes: Vec<Plane>,
    bounds: Aabb,
}

/// `n` at unit length and the factor it was divided by; `None` when it has
/// no direction. Vectors already unit-length to within rounding are kept
/// bit for bit (and the offset with them), so that a polyhedron written by
/// `nff_write` reads back identical; the length is taken in `f64`, where no
/// finite `f32` vector overflows or underflows.
fn unit(n: Vec3) -> Option<(Vec3, f64)> {
    if (n.length_squared() - 1.0).abs() <= 8.0 * f32::EPSILON {
        return Some((n, 1.0));
    }
    let length = n.as_dvec3().length();
    (length > 0.0).then(|| ((n.as_dvec3() / length).as_vec3(), length))
}

impl Polyhedron {
    /// The most planes a polyhedron may have (bounds cost O(N⁴) at worst).
    pub const MAX_PLANES: usize = 256;

    /// The solid where every `normal·x ≤ offset` holds. Normals need not be
    /// unit length: each plane is scaled to a unit normal, its offset with
    /// it.
    pub fn new(planes: &[Plane]) -> Result<Polyhedron, PolyhedronError> {
        if !(4..=Polyhedron::MAX_PLANES).contains(&planes.len()) {
            return Err(PolyhedronError::PlaneCount(planes.len()));
        }
        let mut unit_planes = Vec::with_capacity(planes.len());
        for (i, p) in planes.iter().enumerate() {
            if !(p.normal.is_finite() && p.offset.is_finite()) {
                return Err(PolyhedronError::NotFinite(i));
            }
            let (normal, length) = unit(p.normal).ok_or(PolyhedronError::ZeroNormal(i))?;
            let offset = if length == 1.0 {
                p.offset
            } else {
                (p.offset as f64 / length) as f32
            };
            if !(normal.is_finite() && offset.is_finite()) {
                return Err(PolyhedronError::NotFinite(i));
            }
            unit_planes.push(Plane { normal, offset });
        }
        let bounds = solid_bounds(&unit_planes)?;
        Ok(Polyhedron {
            planes: unit_planes,
            bounds,
        })
    }

    /// The axis-aligned box `[min, max]` as six planes (+x, −x, +y, −y, +z,
    /// −z). Fails when the box is empty or flat in some axis.
    pub fn cuboid(min: Vec3, max: Vec3) -> Result<Polyhedron, PolyhedronError> {
        let planes = [
            Plane::new(Vec3::X, max.x),
            Plane::new(-Vec3::X, -min.x),
            Plane::new(Vec3::Y, max.y),
            Plane::new(-Vec3::Y, -min.y),
            Plane::new(Vec3::Z, max.z),
            Plane::new(-Vec3::Z, -min.z),
        ];
        Polyhedron::new(&planes)
    }

    /// The planes, with unit normals, in the order given.
    pub fn planes(&self) -> &[Plane] {
        &self.planes
    }

    /// A box around every vertex.
    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// Distance in `(0, t_max)` and index of the plane hit.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, u32)> {
        intersect_planes(&self.planes, ray, t_max)
    }
}

/// The source text's test on `planes` (unit normals): distance in
/// `(0, t_max)` and index of the plane hit, which is the entering plane, or
/// the leaving one for a ray that starts inside.
#[inline]
pub fn intersect_planes(planes: &[Plane], ray: &Ray, t_max: f32) -> Option<(f32, u32)> {
    // The interval starts as the ray's own segment (the source text's
    // aside), so every plane clips one interval and nothing else is tested.
    let mut t_near = 0.0f32;
    let mut t_far = t_max;
    let mut near_plane = None;
    let mut far_plane = None;
    for (i, p) in planes.iter().enumerate() {
        // How far inside this half-space the origin is, and how fast the
        // ray moves out of it.
        let inside_by = p.offset - p.normal.dot(ray.origin);
        let outward = p.normal.dot(ray.dir);
        if outward == 0.0 {
            if inside_by < 0.0 {
                // Parallel to the plane and outside it: never inside.
                return None;
            }
            continue;
        }
        let t = inside_by / outward;
        if outward < 0.0 {
            if t > t_near {
                t_near = t;
                near_plane = Some(i);
            }
        } else if t < t_far {
            t_far = t;
            far_plane = Some(i);
        }
        if t_near > t_far {
            return None;
        }
    }
    let (t, plane) = match (near_plane, far_plane) {
        (Some(i), _) => (t_near, i),
        // Every entering plane is behind the origin: it starts inside (or
        // on the surface, going in) and leaves through the nearest exit.
        (None, Some(i)) => (t_far, i),
        (None, None) => return None,
    };
    (t > 0.0 && t < t_max).then_some((t, plane as u32))
}

/// A polyhedron's planes, compiled: a range of a plane pool that
/// `Geometry` owns, so that the record stays small and the planes of all
/// polyhedra lie together.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlaneSet {
    pub start: u32,
    pub count: u32,
}

impl PlaneSet {
    /// Appends `polyhedron`'s planes to `pool`.
    pub fn new(polyhedron: &Polyhedron, pool: &mut Vec<Plane>) -> PlaneSet {
        let start = pool.len() as u32;
        pool.extend_from_slice(polyhedron.planes());
        PlaneSet {
            start,
            count: polyhedron.planes().len() as u32,
        }
    }

    #[inline(always)]
    pub fn planes<'a>(&self, pool: &'a [Plane]) -> &'a [Plane] {
        let start = self.start as usize;
        pool.get(start..start + self.count as usize)
            .unwrap_or_default()
    }

    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_max: f32, pool: &[Plane]) -> Option<(f32, u32)> {
        intersect_planes(self.planes(pool), ray, t_max)
    }

    /// The outward unit normal of plane `index`.
    #[inline]
    pub fn normal(&self, index: u32, pool: &[Plane]) -> Vec3 {
        self.planes(pool)
            .get(index as usize)
            .map_or(Vec3::ZERO, |p| p.normal)
    }
}

/// Relative tolerance of the vertex and direction tests, in `f64` on
/// planes read as `f32`: far below `f32` rounding, far above `f64`'s.
const TOLERANCE: f64 = 1e-9;

/// The box around the solid's vertices, or why there is none.
fn solid_bounds(planes: &[Plane]) -> Result<Aabb, PolyhedronError> {
    let p: Vec<(DVec3, f64)> = planes
        .iter()
        .map(|p| (p.normal.as_dvec3(), p.offset as f64))
        .collect();
    if open_direction(&p) {
        return Err(PolyhedronError::Unbounded);
    }
    let scale = p.iter().fold(1.0f64, |s, &(_, d)| s.max(d.abs()));
    let mut min = DVec3::splat(f64::INFINITY);
    let mut max = DVec3::splat(f64::NEG_INFINITY);
    let mut sum = DVec3::ZERO;
    let mut vertices = 0u64;
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            let ij = p[i].0.cross(p[j].0);
            for k in j + 1..p.len() {
                let det = ij.dot(p[k].0);
                // Unit normals: |det| is the sine-volume of the three; near
                // zero they do not meet in one point.
                if det.abs() < 1e-12 {
                    continue;
                }
                let v =
                    (p[j].0.cross(p[k].0) * p[i].1 + p[k].0.cross(p[i].0) * p[j].1 + ij * p[k].1)
                        / det;
                let slack = TOLERANCE * scale.max(v.abs().max_element());
                if p.iter().all(|&(n, d)| n.dot(v) <= d + slack) {
                    min = min.min(v);
                    max = max.max(v);
                    sum += v;
                    vertices += 1;
                }
            }
        }
    }
    if vertices == 0 {
        return Err(PolyhedronError::Empty);
    }
    // The vertices' centroid lies strictly inside a solid with volume, and
    // on some pair of opposite planes of a flat one.
    let centroid = sum / vertices as f64;
    let size = (max - min).max_element();
    let depth = p
        .iter()
        .map(|&(n, d)| d - n.dot(centroid))
        .fold(f64::INFINITY, f64::min);
    if depth.is_nan() || depth <= 1e-6 * size {
        return Err(PolyhedronError::Empty);
    }
    // Out to f32, rounded outward with a margin, so that the box holds any
    // hit the f32 test finds.
    let margin = DVec3::splat(
        1e-6 * size
            .max(min.abs().max_element())
            .max(max.abs().max_element()),
    );
    let lo = (min - margin).as_vec3();
    let hi = (max + margin).as_vec3();
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(PolyhedronError::Unbounded);
    }
    Ok(Aabb::new(lo, hi))
}

/// Whether some direction `y ≠ 0` has `n·y ≤ 0` for every normal (so the
/// solid, if not empty, contains a half-line along it). Such directions
/// form a cone; if the normals span fewer than three dimensions it holds a
/// whole line, else it is pointed and, when not just the origin, has an
/// edge where two of the planes `n·y = 0` meet — along `±(n_i × n_j)`.
fn open_direction(p: &[(DVec3, f64)]) -> bool {
    let spans_space = (0..p.len()).any(|i| {
        (i + 1..p.len()).any(|j| {
            let ij = p[i].0.cross(p[j].0);
            (j + 1..p.len()).any(|k| ij.dot(p[k].0).abs() > 1e-12)
        })
    });
    if !spans_space {
        return true;
    }
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            let Some(y) = p[i].0.cross(p[j].0).try_normalize() else {
                continue;
            };
            for y in [y, -y] {
                if p.iter().all(|&(n, _)| n.dot(y) <= 1e-7) {
                    return true;
                }
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    const INF: f32 = f32::INFINITY;

    fn unit_cube() -> Polyhedron {
        Polyhedron::cuboid(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap()
    }

    /// The tetrahedron with vertices (0,0,0), (1,0,0), (0,1,0), (0,0,1).
    fn corner_tetrahedron() -> Polyhedron {
        Polyhedron::new(&[
            Plane::new(-Vec3::X, 0.0),
            Plane::new(-Vec3::Y, 0.0),
            Plane::new(-Vec3::Z, 0.0),
            Plane::new(Vec3::ONE, 1.0),
        ])
        .unwrap()
    }

    fn hit(p: &Polyhedron, origin: Vec3, dir: Vec3, t_max: f32) -> Option<(f32, Vec3)> {
        let ray = Ray::new(origin, dir);
        p.intersect(&ray, t_max)
            .map(|(t, i)| (t, p.planes()[i as usize].normal))
    }

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-5
    }

    /// `b` holds `[min, max]` with a margin below 10⁻⁴.
    fn tight(b: Aabb, min: Vec3, max: Vec3) -> bool {
        b.min.cmple(min).all()
            && b.max.cmpge(max).all()
            && (b.min - min).abs().max_element() < 1e-4
            && (b.max - max).abs().max_element() < 1e-4
    }

    #[test]
    fn the_entering_plane_gives_distance_and_normal() {
        let cube = unit_cube();
        let (t, n) = hit(&cube, Vec3::new(-5.0, 0.2, 0.3), Vec3::X, INF).unwrap();
        assert_eq!((t, n), (4.0, -Vec3::X));
        // Oblique: it crosses x = −1 at t = 1·√2, before y = −1 at 2·√2,
        // so y's plane, the later entry, is the face hit.
        let (t, n) = hit(
            &cube,
            Vec3::new(-2.0, -3.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            INF,
        )
        .unwrap();
        assert!((t - 2.0 * 2f32.sqrt()).abs() < 1e-5, "{t}");
        assert_eq!(n, -Vec3::Y);
        // From above, straight down.
        let (t, n) = hit(&cube, Vec3::new(0.5, 0.5, 3.0), -Vec3::Z, INF).unwrap();
        assert_eq!((t, n), (2.0, Vec3::Z));
    }

    #[test]
    fn leaving_before_entering_misses() {
        let cube = unit_cube();
        // Passes beside the cube: leaves the slab of y before entering x's.
        assert_eq!(
            hit(
                &cube,
                Vec3::new(-3.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                INF
            ),
            None
        );
        // Pointing away.
        assert_eq!(hit(&cube, Vec3::new(-5.0, 0.0, 0.0), -Vec3::X, INF), None);
        // The segment ends before the entry.
        assert_eq!(hit(&cube, Vec3::new(-5.0, 0.0, 0.0), Vec3::X, 3.9), None);
        assert!(hit(&cube, Vec3::new(-5.0, 0.0, 0.0), Vec3::X, 4.1).is_some());
    }

    #[test]
    fn parallel_rays_outside_a_slab_miss_and_inside_it_are_clipped_by_the_others() {
        let cube = unit_cube();
        // Parallel to the planes x = ±1 and outside that slab: misses at once,
        // wherever it points.
        for dir in [Vec3::Y, -Vec3::Y, Vec3::Z, Vec3::new(0.0, 1.0, 1.0)] {
            assert_eq!(hit(&cube, Vec3::new(1.5, -5.0, -5.0), dir, INF), None);
        }
        // Parallel to x's planes but inside the slab: the y planes decide.
        let (t, n) = hit(&cube, Vec3::new(0.9, -5.0, 0.0), Vec3::Y, INF).unwrap();
        assert_eq!((t, n), (4.0, -Vec3::Y));
        // Exactly in a face plane: inside the closed slab, so still a hit.
        assert!(hit(&cube, Vec3::new(1.0, -5.0, 0.0), Vec3::Y, INF).is_some());
    }

    #[test]
    fn a_ray_starting_inside_hits_the_leaving_plane_pointing_out() {
        let cube = unit_cube();
        let (t, n) = hit(&cube, Vec3::ZERO, Vec3::X, INF).unwrap();
        assert_eq!((t, n), (1.0, Vec3::X));
        let (t, n) = hit(
            &cube,
            Vec3::new(0.0, 0.5, 0.0),
            Vec3::new(0.0, 1.0, 1.0),
            INF,
        )
        .unwrap();
        assert!((t - 0.5 * 2f32.sqrt()).abs() < 1e-6);
        assert_eq!(n, Vec3::Y);
        // Not when the exit is beyond the segment.
        assert_eq!(hit(&cube, Vec3::ZERO, Vec3::X, 0.5), None);
    }

    #[test]
    fn tetrahedron_distances_and_normals() {
        let tet = corner_tetrahedron();
        let slanted = Vec3::ONE.normalize();
        // Along the diagonal from outside: the slanted face at x+y+z = 1.
        let (t, n) = hit(&tet, Vec3::splat(2.0), -Vec3::ONE, INF).unwrap();
        assert!((t - (6.0 - 1.0) / 3f32.sqrt()).abs() < 1e-5, "{t}");
        assert!(close(n, slanted));
        // From below through the base z = 0.
        let (t, n) = hit(&tet, Vec3::new(0.2, 0.2, -1.0), Vec3::Z, INF).unwrap();
        assert!((t - 1.0).abs() < 1e-6 && n == -Vec3::Z);
        // From inside toward −x: out through x = 0.
        let (t, n) = hit(&tet, Vec3::splat(0.2), -Vec3::X, INF).unwrap();
        assert!((t - 0.2).abs() < 1e-6 && n == -Vec3::X);
        // From inside upward: out through the slanted face at z = 0.6.
        let (t, n) = hit(&tet, Vec3::splat(0.2), Vec3::Z, INF).unwrap();
        assert!((t - 0.4).abs() < 1e-6 && close(n, slanted));
        // Past the slanted face's edge: in the slabs of x, y, z but not the
        // fourth plane.
        assert_eq!(hit(&tet, Vec3::new(0.8, 0.8, -1.0), Vec3::Z, INF), None);
        assert!(tight(tet.bounds(), Vec3::ZERO, Vec3::ONE));
    }

    #[test]
    fn bounds_are_tight_for_boxes_and_rotated_solids() {
        let b = Polyhedron::cuboid(Vec3::new(-1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.5)).unwrap();
        assert!(tight(
            b.bounds(),
            Vec3::new(-1.0, 2.0, 3.0),
            Vec3::new(4.0, 5.0, 6.5)
        ));
        // An octahedron |x| + |y| + |z| ≤ 2 (four planes through each vertex).
        let mut planes = Vec::new();
        for sx in [-1.0, 1.0] {
            for sy in [-1.0, 1.0] {
                for sz in [-1.0, 1.0] {
                    planes.push(Plane::new(Vec3::new(sx, sy, sz), 2.0));
                }
            }
        }
        let oct = Polyhedron::new(&planes).unwrap();
        assert!(tight(oct.bounds(), Vec3::splat(-2.0), Vec3::splat(2.0)));
        // Unnormalised normals were scaled with their offsets.
        let p = oct.planes()[0];
        assert!((p.normal.length() - 1.0).abs() < 1e-6);
        assert!((p.offset - 2.0 / 3f32.sqrt()).abs() < 1e-6);
        let (t, _) = oct
            .intersect(&Ray::new(Vec3::new(5.0, 0.0, 0.0), -Vec3::X), INF)
            .unwrap();
        assert!((t - 3.0).abs() < 1e-5);
    }

    #[test]
    fn unit_normals_are_kept_bit_for_bit() {
        let n = Vec3::new(0.6, 0.8, 0.0);
        let planes = [
            Plane::new(n, 1.25),
            Plane::new(-Vec3::X, 1.0),
            Plane::new(-Vec3::Y, 1.0),
            Plane::new(Vec3::Z, 1.0),
            Plane::new(-Vec3::Z, 1.0),
        ];
        let p = Polyhedron::new(&planes).unwrap();
        assert_eq!(p.planes()[0], planes[0]);
    }

    #[test]
    fn bad_plane_sets_are_refused() {
        let cube = unit_cube().planes().to_vec();
        // Too few and too many.
        assert_eq!(
            Polyhedron::new(&cube[..3]),
            Err(PolyhedronError::PlaneCount(3))
        );
        let many = vec![cube[0]; Polyhedron::MAX_PLANES + 1];
        assert_eq!(
            Polyhedron::new(&many),
            Err(PolyhedronError::PlaneCount(Polyhedron::MAX_PLANES + 1))
        );
        // An open side: drop +x.
        assert_eq!(Polyhedron::new(&cube[1..]), Err(PolyhedronError::Unbounded));
        // A square prism without caps: the normals span only a plane.
        assert_eq!(Polyhedron::new(&cube[..4]), Err(PolyhedronError::Unbounded));
        // A wedge open along a diagonal direction.
        let wedge = [
            Plane::new(Vec3::new(1.0, -1.0, 0.0), 0.0),
            Plane::new(Vec3::new(-1.0, -1.0, 0.0), 0.0),
            Plane::new(Vec3::Z, 1.0),
            Plane::new(-Vec3::Z, 1.0),
        ];
        assert_eq!(Polyhedron::new(&wedge), Err(PolyhedronError::Unbounded));
        // Empty: x ≤ −1 and x ≥ 1.
        let mut empty = cube.clone();
        empty[0] = Plane::new(Vec3::X, -1.0);
        empty[1] = Plane::new(-Vec3::X, -1.0);
        assert_eq!(Polyhedron::new(&empty), Err(PolyhedronError::Empty));
        // Flat: x ≤ 0 and x ≥ 0.
        let mut flat = cube.clone();
        flat[0] = Plane::new(Vec3::X, 0.0);
        flat[1] = Plane::new(-Vec3::X, 0.0);
        assert_eq!(Polyhedron::new(&flat), Err(PolyhedronError::Empty));
        assert_eq!(
            Polyhedron::cuboid(Vec3::ONE, Vec3::ZERO),
            Err(PolyhedronError::Empty)
        );
        // Zero and non-finite planes.
        let mut zero = cube.clone();
        zero[2] = Plane::new(Vec3::ZERO, 1.0);
        assert_eq!(Polyhedron::new(&zero), Err(PolyhedronError::ZeroNormal(2)));
        let mut nan = cube.clone();
        nan[4].offset = f32::NAN;
        assert_eq!(Polyhedron::new(&nan), Err(PolyhedronError::NotFinite(4)));
        // A tiny normal whose offset overflows once scaled.
        let mut tiny = cube;
        tiny[5] = Plane::new(Vec3::new(0.0, 0.0, -1e-30), 1e30);
        assert_eq!(Polyhedron::new(&tiny), Err(PolyhedronError::NotFinite(5)));
    }

    #[test]
    fn redundant_planes_do_not_change_the_solid() {
        let mut planes = unit_cube().planes().to_vec();
        planes.push(Plane::new(Vec3::new(1.0, 1.0, 0.0), 10.0));
        let p = Polyhedron::new(&planes).unwrap();
        assert!(tight(p.bounds(), -Vec3::ONE, Vec3::ONE));
        let (t, n) = hit(&p, Vec3::new(5.0, 5.0, 0.0), -Vec3::new(1.0, 1.0, 0.0), INF).unwrap();
        assert!((t - 4.0 * 2f32.sqrt()).abs() < 1e-5);
        // At the edge x = y = 1 either face may be hit; both point out.
        assert!(n == Vec3::X || n == Vec3::Y);
    }

    #[test]
    fn compiled_plane_sets_share_a_pool() {
        let mut pool = Vec::new();
        let a = PlaneSet::new(&unit_cube(), &mut pool);
        let b = PlaneSet::new(&corner_tetrahedron(), &mut pool);
        assert_eq!((a.start, a.count, b.start, b.count), (0, 6, 6, 4));
        let ray = Ray::new(Vec3::new(0.2, 0.2, -1.0), Vec3::Z);
        let (t, i) = b.intersect(&ray, INF, &pool).unwrap();
        assert_eq!((t, b.normal(i, &pool)), (1.0, -Vec3::Z));
        let (t, i) = a.intersect(&ray, INF, &pool).unwrap();
        // It starts on the cube's face z = −1, going in: that counts as
        // inside, so the hit is where it leaves.
        assert_eq!((t, a.normal(i, &pool)), (2.0, Vec3::Z));
    }
}
