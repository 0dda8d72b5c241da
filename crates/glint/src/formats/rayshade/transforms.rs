//! Transformations (spec 12): `translate`, `scale`, `rotate` and
//! `transform`, applied in the order written (T1 first, so the matrix is
//! Tn·…·T1), with Animated real parameters. A zero `scale` and a singular
//! `transform` are errors at their keyword; a zero rotation axis is a
//! warning (the rotation is left out).
//!
//! A list with a time-varying parameter becomes an `Animated` value that
//! re-evaluates the whole list at (time, frame) (12.3); its stored matrix
//! is the list at the parser's `time0` (the file's start time), frame 0.
//! Consecutive constant steps are merged, as Rayshade does.

use std::sync::Arc;

use glam::{DAffine3, DVec3};

use super::expr::{Expr, ExprError};
use super::lexer::Kw;
use super::parser::{PResult, Parser};
use crate::scene::transform::{self, Animated, TransformError};
use crate::scene::Transform;

/// One written transformation, or a run of constant ones already composed.
#[derive(Debug)]
enum Step {
    Fixed(DAffine3),
    Translate([Expr; 3]),
    Scale([Expr; 3]),
    Rotate([Expr; 4]),
    General(Box<[Expr; 12]>),
}

/// Why a step has no usable matrix.
enum StepError {
    Expr(ExprError),
    Matrix(TransformError),
}

impl Step {
    fn matrix(&self, t: f64, f: f64, check: bool) -> Result<DAffine3, StepError> {
        let ev = |e: &Expr| -> Result<f64, StepError> {
            if check {
                e.eval_checked(t, f).map_err(StepError::Expr)
            } else {
                Ok(e.eval(t, f))
            }
        };
        let v3 = |e: &[Expr]| -> Result<DVec3, StepError> {
            Ok(DVec3::new(ev(&e[0])?, ev(&e[1])?, ev(&e[2])?))
        };
        let m = match self {
            Step::Fixed(m) => *m,
            Step::Translate(d) => transform::translate(v3(d)?),
            Step::Scale(s) => transform::scale(v3(s)?).map_err(StepError::Matrix)?,
            Step::Rotate(r) => transform::rotate(v3(&r[..3])?, ev(&r[3])?),
            Step::General(g) => {
                let mut rows = [0.0; 9];
                for (k, e) in g[..9].iter().enumerate() {
                    rows[k] = ev(e)?;
                }
                transform::general(rows, v3(&g[9..])?)
            }
        };
        transform::check(&m).map_err(StepError::Matrix)?;
        Ok(m)
    }
}

/// A transformation list with time-varying parameters.
#[derive(Debug)]
struct Steps {
    steps: Vec<Step>,
}

impl Animated for Steps {
    fn at(&self, time: f64, frame: u32) -> Result<DAffine3, TransformError> {
        let mut m = DAffine3::IDENTITY;
        for s in &self.steps {
            match s.matrix(time, frame as f64, false) {
                Ok(x) => m = x * m,
                Err(StepError::Matrix(e)) => return Err(e),
                // Unchecked evaluation gives numbers, never an error.
                Err(StepError::Expr(_)) => return Err(TransformError::NotFinite),
            }
        }
        transform::check(&m)?;
        Ok(m)
    }
}

impl Parser<'_> {
    pub fn at_transform(&self) -> bool {
        matches!(
            self.peek_kw(),
            Some(Kw::Translate | Kw::Scale | Kw::Rotate | Kw::Transform)
        )
    }

    fn areals<const N: usize>(&mut self, what: &str, parts: [&str; N]) -> PResult<[Expr; N]> {
        let mut out = std::array::from_fn(|_| Expr::Num(0.0));
        for (k, part) in parts.iter().enumerate() {
            out[k] = self.areal(&format!("{what} {part}"))?.0;
        }
        Ok(out)
    }

    /// The transformations that follow, composed (identity if none).
    pub fn transforms(&mut self) -> PResult<Transform> {
        let mut steps: Vec<Step> = Vec::new();
        let mut varies = false;
        let mut total = DAffine3::IDENTITY;
        let first = self.offset();
        while let Some(k) = self.peek_kw().filter(|_| self.at_transform()) {
            let at = self.offset();
            self.bump();
            let step = match k {
                Kw::Translate => Step::Translate(self.areals("translate", ["x", "y", "z"])?),
                Kw::Scale => Step::Scale(self.areals("scale", ["x", "y", "z"])?),
                Kw::Rotate => {
                    Step::Rotate(self.areals("rotate", ["axis x", "axis y", "axis z", "angle"])?)
                }
                _ => {
                    let mut g: [Expr; 12] = std::array::from_fn(|_| Expr::Num(0.0));
                    let names = [
                        "a", "b", "c", "d", "e", "f", "g", "h", "i", "tx", "ty", "tz",
                    ];
                    for (n, name) in names.iter().enumerate() {
                        if n == 9 && !self.at_real() {
                            break;
                        }
                        g[n] = self.areal(&format!("transform {name}"))?.0;
                    }
                    Step::General(Box::new(g))
                }
            };
            let step_varies = match &step {
                Step::Translate(e) | Step::Scale(e) => e.iter().any(Expr::varies),
                Step::Rotate(e) => e.iter().any(Expr::varies),
                Step::General(e) => e.iter().any(Expr::varies),
                Step::Fixed(_) => false,
            };
            let m = step.matrix(self.time0, 0.0, true).map_err(|e| match e {
                StepError::Expr(e) => self.error_at(e.offset, e.message),
                StepError::Matrix(TransformError::DegenerateScale) => {
                    self.error_at(at, "a scale factor of zero (within 1e-5) is not allowed")
                }
                StepError::Matrix(e) => {
                    self.error_at(at, format!("{} is not allowed: {e}", k.name()))
                }
            })?;
            if let (Kw::Rotate, Step::Rotate(r)) = (k, &step) {
                let axis = DVec3::new(
                    r[0].eval(self.time0, 0.0),
                    r[1].eval(self.time0, 0.0),
                    r[2].eval(self.time0, 0.0),
                );
                if !step_varies && axis.length() == 0.0 {
                    self.warn_at(at, "rotation about a zero axis is ignored");
                }
            }
            total = m * total;
            if step_varies {
                varies = true;
                steps.push(step);
            } else if let Some(Step::Fixed(prev)) = steps.last_mut() {
                *prev = m * *prev;
            } else {
                steps.push(Step::Fixed(m));
            }
        }
        if let Err(e) = transform::check(&total) {
            return Err(self.error_at(first, format!("these transformations compose to {e}")));
        }
        if !varies {
            return Ok(Transform {
                matrix: total,
                animated: None,
            });
        }
        self.animated = true;
        Ok(Transform {
            matrix: total,
            animated: Some(Arc::new(Steps { steps }) as Arc<dyn Animated>),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_animated_list_is_re_evaluated_in_order() {
        let steps = Steps {
            steps: vec![
                Step::Fixed(DAffine3::from_scale(DVec3::new(2.0, 1.0, 1.0))),
                Step::Translate([Expr::Time, Expr::Num(0.0), Expr::Frame]),
            ],
        };
        let p = steps.at(3.0, 2).unwrap().transform_point3(DVec3::X);
        assert_eq!(p, DVec3::new(5.0, 0.0, 2.0));
        // A zero scale at some time is an error there (the frame that
        // needs it is refused), not a silent stand-in.
        let zero = Steps {
            steps: vec![Step::Scale([Expr::Time, Expr::Num(1.0), Expr::Num(1.0)])],
        };
        assert_eq!(zero.at(0.0, 0), Err(TransformError::DegenerateScale));
        assert_eq!(
            zero.at(2.0, 0).unwrap().transform_point3(DVec3::X),
            DVec3::new(2.0, 0.0, 0.0)
        );
    }
}
