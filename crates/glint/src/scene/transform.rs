//! Affine transforms of the scene tree (Rayshade 12): composed in f64 in
//! the order written (T1 first: the matrix is Tn·…·T1), converted to f32
//! once, when the scene is prepared. A transform that varies with time
//! keeps, besides its value at the start of the frame, what evaluates it at
//! another time (`Animated`), supplied by the reader that parsed it.

use std::fmt;
use std::sync::Arc;

use glam::{DAffine3, DMat3, DVec3};

/// Evaluates an animated transform at a time and frame; a value that
/// cannot transform rays there (a scale reaching zero) is an error.
pub trait Animated: Send + Sync + fmt::Debug {
    fn at(&self, time: f64, frame: u32) -> Result<DAffine3, TransformError>;
}

#[derive(Clone, Debug)]
pub struct Transform {
    /// The value at the scene's start time (frame 0).
    pub matrix: DAffine3,
    /// Present when the transform varies with time.
    pub animated: Option<Arc<dyn Animated>>,
}

impl PartialEq for Transform {
    fn eq(&self, o: &Transform) -> bool {
        self.matrix == o.matrix && self.animated.is_none() == o.animated.is_none()
    }
}

impl Default for Transform {
    fn default() -> Transform {
        Transform::IDENTITY
    }
}

/// Why a transform cannot be used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TransformError {
    /// A scale factor within Rayshade's EPS of zero.
    DegenerateScale,
    /// A matrix with no inverse (determinant near zero).
    Singular,
    /// An infinite or NaN entry.
    NotFinite,
}

impl fmt::Display for TransformError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            TransformError::DegenerateScale => "a scale factor of zero (within 1e-5)",
            TransformError::Singular => "a singular transform (it has no inverse)",
            TransformError::NotFinite => "a transform with an infinite or undefined entry",
        })
    }
}

impl Transform {
    pub const IDENTITY: Transform = Transform {
        matrix: DAffine3::IDENTITY,
        animated: None,
    };

    pub fn is_identity(&self) -> bool {
        self.animated.is_none() && self.matrix == DAffine3::IDENTITY
    }

    pub fn from_matrix(matrix: DAffine3) -> Result<Transform, TransformError> {
        check(&matrix)?;
        Ok(Transform {
            matrix,
            animated: None,
        })
    }

    /// `self` followed by `then` (applied after it).
    pub fn then(&self, then: &Transform) -> Transform {
        let animated = match (&self.animated, &then.animated) {
            (None, None) => None,
            (a, b) => Some(Arc::new(Chain {
                first: (self.matrix, a.clone()),
                second: (then.matrix, b.clone()),
            }) as Arc<dyn Animated>),
        };
        Transform {
            matrix: then.matrix * self.matrix,
            animated,
        }
    }

    /// The value at `time` and `frame`.
    pub fn at(&self, time: f64, frame: u32) -> Result<DAffine3, TransformError> {
        match &self.animated {
            Some(a) => a.at(time, frame),
            None => Ok(self.matrix),
        }
    }
}

/// Checks that a matrix can transform rays: finite and invertible.
pub fn check(m: &DAffine3) -> Result<(), TransformError> {
    let finite =
        m.matrix3.to_cols_array().iter().all(|x| x.is_finite()) && m.translation.is_finite();
    if !finite {
        return Err(TransformError::NotFinite);
    }
    let det = m.matrix3.determinant();
    // Relative to the scale of the matrix, so a uniformly tiny but valid
    // scale is not refused.
    let scale = m
        .matrix3
        .to_cols_array()
        .iter()
        .fold(0f64, |s, x| s.max(x.abs()));
    if det == 0.0 || det.abs() < 1e-12 * scale.powi(3) || !det.is_finite() {
        return Err(TransformError::Singular);
    }
    Ok(())
}

pub fn translate(d: DVec3) -> DAffine3 {
    DAffine3::from_translation(d)
}

/// Scale about the origin; a factor within EPS of zero is refused.
pub fn scale(s: DVec3) -> Result<DAffine3, TransformError> {
    if s.abs().min_element() < 1e-5 {
        return Err(TransformError::DegenerateScale);
    }
    Ok(DAffine3::from_scale(s))
}

/// Right-handed rotation by `degrees` about `axis` through the origin; a
/// zero axis gives the identity (Rayshade warns).
pub fn rotate(axis: DVec3, degrees: f64) -> DAffine3 {
    let len = axis.length();
    if len == 0.0 || !len.is_finite() {
        return DAffine3::IDENTITY;
    }
    DAffine3::from_axis_angle(axis / len, degrees.to_radians())
}

/// Rayshade's `transform a b c d e f g h i [tx ty tz]`: the three triples
/// are the images of the x, y and z axes.
pub fn general(rows: [f64; 9], t: DVec3) -> DAffine3 {
    let [a, b, c, d, e, f, g, h, i] = rows;
    DAffine3 {
        matrix3: DMat3::from_cols(
            DVec3::new(a, b, c),
            DVec3::new(d, e, f),
            DVec3::new(g, h, i),
        ),
        translation: t,
    }
}

/// Two transforms, at least one animated, applied one after the other.
#[derive(Debug)]
struct Chain {
    first: (DAffine3, Option<Arc<dyn Animated>>),
    second: (DAffine3, Option<Arc<dyn Animated>>),
}

impl Animated for Chain {
    fn at(&self, time: f64, frame: u32) -> Result<DAffine3, TransformError> {
        let eval = |(m, a): &(DAffine3, Option<Arc<dyn Animated>>)| match a {
            Some(a) => a.at(time, frame),
            None => Ok(*m),
        };
        let m = eval(&self.second)? * eval(&self.first)?;
        check(&m)?;
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transforms_apply_in_the_order_written() {
        // Rayshade 12.2: box scale 3 1 1 rotate 0 0 1 30 stretches, then turns.
        let s = Transform::from_matrix(scale(DVec3::new(3.0, 1.0, 1.0)).unwrap()).unwrap();
        let r = Transform::from_matrix(rotate(DVec3::Z, 90.0)).unwrap();
        let m = s.then(&r).matrix;
        let p = m.transform_point3(DVec3::X);
        assert!((p - DVec3::new(0.0, 3.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn rotations_are_right_handed_as_checked_against_rayshade() {
        let close = |a: DVec3, b: DVec3| (a - b).length() < 1e-12;
        assert!(close(
            rotate(DVec3::Z, 90.0).transform_vector3(DVec3::X),
            DVec3::Y
        ));
        assert!(close(
            rotate(DVec3::X, 90.0).transform_vector3(DVec3::Y),
            DVec3::Z
        ));
        assert!(close(
            rotate(DVec3::Y, 90.0).transform_vector3(DVec3::Z),
            DVec3::X
        ));
        let d = rotate(DVec3::new(1.0, 1.0, 1.0), 120.0).transform_vector3(DVec3::X);
        assert!(close(d, DVec3::Y));
        let d = rotate(DVec3::new(1.0, 1.0, 0.0), 90.0).transform_vector3(DVec3::Z);
        assert!(close(d, DVec3::new(1.0, -1.0, 0.0) / 2f64.sqrt()));
    }

    #[test]
    fn general_transform_rows_are_the_images_of_the_axes() {
        let m = general(
            [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 2.0],
            DVec3::new(1.0, 2.0, 3.0),
        );
        assert_eq!(m.transform_vector3(DVec3::X), DVec3::Y);
        assert_eq!(m.transform_vector3(DVec3::Z), DVec3::new(0.0, 0.0, 2.0));
        assert_eq!(m.transform_point3(DVec3::ZERO), DVec3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn singular_and_degenerate_transforms_are_refused() {
        assert_eq!(
            scale(DVec3::new(1.0, 0.0, 1.0)),
            Err(TransformError::DegenerateScale)
        );
        let flat = general([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0], DVec3::ZERO);
        assert_eq!(Transform::from_matrix(flat), Err(TransformError::Singular));
        let tiny = DAffine3::from_scale(DVec3::splat(1e-4));
        assert!(Transform::from_matrix(tiny).is_ok());
        let nan = DAffine3::from_translation(DVec3::new(f64::NAN, 0.0, 0.0));
        assert_eq!(Transform::from_matrix(nan), Err(TransformError::NotFinite));
    }
}
