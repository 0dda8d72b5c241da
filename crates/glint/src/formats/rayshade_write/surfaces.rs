//! Surfaces (spec 8.4): one `surface sK` statement per entry of the table,
//! in order, so the reader registers them under the same ids. Each writes
//! the attributes that differ from the fresh attribute list (8.2 b) the
//! reader starts from; `translu` sets its three values together.

use super::names::surface_name;
use super::numbers::{real32, triple};
use crate::math::Color;
use crate::scene::{Surface, EPS};

/// The `surface` statement of surface `k`.
pub(super) fn surface_statement(k: usize, s: &Surface) -> Result<String, String> {
    if s.transp > EPS && s.index <= 0.0 {
        return Err(format!(
            "it is transparent with index {} (the reader needs a positive index)",
            s.index
        ));
    }
    let fresh = Surface::fresh();
    let mut text = format!("surface {}", surface_name(k));
    // Compared by bits, so that −0 and NaN are written (and NaN refused).
    let bits = |c: Color| c.to_array().map(f32::to_bits);
    let colour = |word: &str, c: Color, f: Color| {
        if bits(c) == bits(f) {
            return Ok(String::new());
        }
        triple(c, word).map(|t| format!(" {word} {t}"))
    };
    text += &colour("ambient", s.ambient, fresh.ambient)?;
    text += &colour("diffuse", s.diffuse, fresh.diffuse)?;
    text += &colour("specular", s.specular, fresh.specular)?;
    text += &colour("body", s.body, fresh.body)?;
    let scalars = [
        ("specpow", s.specpow, fresh.specpow),
        ("reflect", s.reflect, fresh.reflect),
        ("transp", s.transp, fresh.transp),
        ("extinct", s.extinct, fresh.extinct),
        ("index", s.index, fresh.index),
    ];
    for (word, v, f) in scalars {
        if v.to_bits() != f.to_bits() {
            text += &format!(" {word} {}", real32(v, word)?);
        }
    }
    let translucent = |s: &Surface| {
        (
            s.translucency.to_bits(),
            bits(s.translucent_color),
            s.translucent_power.to_bits(),
        )
    };
    if translucent(s) != translucent(&fresh) {
        text += &format!(
            " translu {} {} {}",
            real32(s.translucency, "translucency")?,
            triple(s.translucent_color, "translucent colour")?,
            real32(s.translucent_power, "translucent exponent")?
        );
    }
    if s.noshadow {
        text += " noshadow";
    }
    Ok(text)
}
