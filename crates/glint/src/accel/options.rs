//! Build options of the acceleration schemes: the knobs a researcher turns
//! to compare a scheme against itself. Every field is optional and `None`
//! means "the scheme's own heuristic", so `AccelOptions::default()` is what
//! a plain `--accel NAME` builds. Options that do not apply to the chosen
//! scheme are ignored by the library; the CLI refuses them.

/// Options for `Accel::build`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AccelOptions {
    /// Uniform grid: cells along x, y and z, instead of the heuristic.
    pub grid_resolution: Option<[u32; 3]>,
    /// Uniform grid: cells per primitive that the heuristic aims for
    /// (Klimaszewski's λ; see `grid/mod.rs`).
    pub grid_density: Option<f32>,
}

impl AccelOptions {
    /// Refuses values no scheme can build with: a zero resolution, or a
    /// density that is not a positive finite number.
    pub fn validate(&self) -> crate::Result<()> {
        if let Some(r) = self.grid_resolution {
            if r.contains(&0) {
                return Err(crate::Error::Invalid(format!(
                    "grid resolution {},{},{} has a zero axis (each must be at least 1)",
                    r[0], r[1], r[2]
                )));
            }
        }
        if let Some(d) = self.grid_density {
            if !(d.is_finite() && d > 0.0) {
                return Err(crate::Error::Invalid(format!(
                    "grid density {d} is not a positive number"
                )));
            }
        }
        Ok(())
    }

    /// Whether any grid option is set (the CLI refuses them for other
    /// schemes).
    pub fn has_grid_options(&self) -> bool {
        self.grid_resolution.is_some() || self.grid_density.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_axes_and_bad_densities_are_refused() {
        assert!(AccelOptions::default().validate().is_ok());
        let res = |r| AccelOptions {
            grid_resolution: Some(r),
            ..AccelOptions::default()
        };
        assert!(res([4, 5, 6]).validate().is_ok());
        assert!(res([4, 0, 6]).validate().is_err());
        for d in [0.0, -1.0, f32::NAN, f32::INFINITY] {
            let o = AccelOptions {
                grid_density: Some(d),
                ..AccelOptions::default()
            };
            assert!(o.validate().is_err(), "{d}");
        }
    }
}
