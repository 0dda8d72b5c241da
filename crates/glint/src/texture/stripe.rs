//! `stripe` (spec 13.5): a raised or sunken square grid in uv space. The
//! fractional (u, v) falls on the flat top, in the groove (the stripe
//! surface) or on one of four bevels, each with its uv slope for 14.5.

/// Where a point of the unit uv square lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StripePart {
    Top,
    Groove,
    /// A bevel and its slopes (fu, fv).
    Bevel(f64, f64),
}

pub fn stripe_part(u: f64, v: f64, width: f64, bump: f64) -> StripePart {
    let (u, v) = (u - u.floor(), v - v.floor());
    let w = width;
    if u > 2.0 * w && v > 2.0 * w && u <= 1.0 - w && v <= 1.0 - w {
        return StripePart::Top;
    }
    if u < w || v < w {
        return StripePart::Groove;
    }
    let u = (u - w) / (1.0 - w);
    let v = (v - w) / (1.0 - w);
    let (fu, fv) = if v < u {
        if v < 1.0 - u {
            (0.0, -bump)
        } else {
            (bump, 0.0)
        }
    } else if v < 1.0 - u {
        (-bump, 0.0)
    } else {
        (0.0, bump)
    };
    StripePart::Bevel(fu, fv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_square_splits_into_top_groove_and_four_bevels() {
        let (w, b) = (0.1, 0.5);
        assert_eq!(stripe_part(0.5, 0.5, w, b), StripePart::Top);
        assert_eq!(stripe_part(0.05, 0.5, w, b), StripePart::Groove);
        assert_eq!(stripe_part(0.5, 1.05, w, b), StripePart::Groove);
        // Between w and 2w below: the bottom bevel, slope (0, −bump).
        assert_eq!(stripe_part(0.5, 0.15, w, b), StripePart::Bevel(0.0, -0.5));
        assert_eq!(stripe_part(0.95, 0.5, w, b), StripePart::Bevel(0.5, 0.0));
        assert_eq!(stripe_part(0.15, 0.5, w, b), StripePart::Bevel(-0.5, 0.0));
        assert_eq!(stripe_part(0.5, 0.95, w, b), StripePart::Bevel(0.0, 0.5));
    }
}
