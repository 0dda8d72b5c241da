//! Lights (spec 7), written in the reverse of the scene's order because
//! the reader hands them over reversed (7.1). Rayshade splits an area
//! light into nu × nv cells, each with a share of its intensity; the
//! writer finds the runs of cells one area statement makes again, by
//! asking the reader's own `Light::area_cells` whether a candidate statement
//! gives back exactly those cells.

use super::numbers::{nearby, preimage, real32, triple};
use crate::formats::rayshade::{MAX_AREA_CELLS, MAX_LIGHTS};
use crate::math::{Color, Vec3};
use crate::scene::{Light, LightKind};

/// The `light` statements of `lights`, in the order to write them; `Err`
/// names the light (by its index in the scene) and why.
pub(super) fn light_lines(lights: &[Light]) -> Result<Vec<String>, String> {
    if lights.is_empty() {
        return Err(
            "the scene has no lights, and the reader would add Rayshade's default light (7.8)"
                .into(),
        );
    }
    if lights.len() > MAX_LIGHTS {
        return Err(format!("more than {MAX_LIGHTS} lights"));
    }
    let written: Vec<(usize, &Light)> = lights.iter().enumerate().rev().collect();
    let mut lines = Vec::new();
    let mut k = 0;
    while k < written.len() {
        let (index, light) = written[k];
        let place = |m: String| format!("light {index}: {m}");
        let (kind, taken) = match light.kind {
            LightKind::AreaCell { .. } => {
                let run: Vec<&Light> = written[k..].iter().map(|w| w.1).collect();
                area_statement(&run).map_err(place)?
            }
            _ => (single_kind(&light.kind).map_err(place)?, 1),
        };
        let shadow = if light.casts_shadows { "" } else { " noshadow" };
        let colour = if taken == 1 {
            light.color
        } else {
            // The area statement's whole intensity, checked in area_statement.
            area_colour(light.color, taken as u32).map_err(place)?
        };
        lines.push(format!(
            "light {} {kind}{shadow}",
            triple(colour, "light intensity").map_err(place)?
        ));
        k += taken;
    }
    Ok(lines)
}

/// Everything after the intensity, for lights that are one statement each.
fn single_kind(kind: &LightKind) -> Result<String, String> {
    Ok(match *kind {
        LightKind::Point { position } => format!("point {}", triple(position, "position")?),
        LightKind::Directional { direction } => {
            let d = preimage(direction, |v| v.try_normalize() == Some(direction))
                .ok_or("its direction is not a unit vector the reader can make")?;
            format!("directional {}", triple(d, "direction")?)
        }
        LightKind::Spot {
            position,
            at,
            alpha,
            inner,
            outer,
        } => {
            if inner > outer {
                return Err(format!(
                    "the spotlight's inner angle {inner} exceeds its outer angle {outer}"
                ));
            }
            if (at - position).length() == 0.0 {
                return Err("the spotlight's target equals its position".into());
            }
            format!(
                "spot {} {} {} {} {}",
                triple(position, "position")?,
                triple(at, "target")?,
                real32(alpha, "exponent")?,
                real32(inner, "inner angle")?,
                real32(outer, "outer angle")?
            )
        }
        LightKind::Extended { position, radius } => format!(
            "extended {} {}",
            real32(radius, "radius")?,
            triple(position, "position")?
        ),
        // Grouped by the caller.
        LightKind::AreaCell { .. } => return Err("an area light cell on its own".into()),
    })
}

/// An intensity `I` with `I / n` exactly `cell` (the reader divides).
fn area_colour(cell: Color, n: u32) -> Result<Color, String> {
    let d = n as f32;
    let one = |c: f32| -> Option<f32> {
        let guess = c * d;
        nearby(guess, 4).find(|&x| x / d == c && x.is_finite())
    };
    match (one(cell.x), one(cell.y), one(cell.z)) {
        (Some(r), Some(g), Some(b)) => Ok(Color::new(r, g, b)),
        _ => Err(format!(
            "no area light intensity divides into exactly the cells' {cell:?}"
        )),
    }
}

/// One coordinate `x` with `(x - p) / n == cell` exactly, near `p + cell·n`.
fn far_corner(p: f32, cell: f32, n: u32) -> Option<f32> {
    let d = n as f32;
    let guess = p + cell * d;
    nearby(guess, 8).find(|&x| x.is_finite() && (x - p) / d == cell)
}

/// The `area` statement that makes the longest run of cells at the start
/// of `run` (all with the same colour and shadows), and how many it makes.
fn area_statement(run: &[&Light]) -> Result<(String, usize), String> {
    let first = run[0];
    let LightKind::AreaCell { corner, u, v } = first.kind else {
        return Err("not an area light cell".into());
    };
    let same = |l: &&&Light| {
        l.color == first.color
            && l.casts_shadows == first.casts_shadows
            && matches!(l.kind, LightKind::AreaCell { u: a, v: b, .. } if a == u && b == v)
    };
    let len = run.iter().take_while(same).count();
    let corner_of = |l: &Light| match l.kind {
        LightKind::AreaCell { corner, .. } => corner,
        _ => Vec3::NAN,
    };
    // nu: cells of the first row, where the corner moves by u each time.
    let mut nu = 1;
    while nu < len && corner_of(run[nu]) == corner + u * nu as f32 {
        nu += 1;
    }
    let rows = (len / nu).max(1);
    let largest = MAX_AREA_CELLS as usize;
    // Try the most rows first, then fewer: the first that reproduces wins.
    for nv in (1..=rows).rev() {
        if nu * nv > largest {
            continue;
        }
        let (nu32, nv32) = (nu as u32, nv as u32);
        let p2 = (
            far_corner(corner.x, u.x, nu32),
            far_corner(corner.y, u.y, nu32),
            far_corner(corner.z, u.z, nu32),
        );
        let p3 = (
            far_corner(corner.x, v.x, nv32),
            far_corner(corner.y, v.y, nv32),
            far_corner(corner.z, v.z, nv32),
        );
        let ((Some(a), Some(b), Some(c)), (Some(d), Some(e), Some(f))) = (p2, p3) else {
            continue;
        };
        let (p2, p3) = (Vec3::new(a, b, c), Vec3::new(d, e, f));
        if (p2 - corner).cross(p3 - corner).length() == 0.0 {
            continue;
        }
        let cells = Light::area_cells(corner, p2, p3, (nu32, nv32), first.color, true);
        let matches = cells
            .iter()
            .zip(&run[..nu * nv])
            .all(|(c, l)| c.kind == l.kind);
        if !matches {
            continue;
        }
        let text = format!(
            "area {} {} {nu} {} {nv}",
            triple(corner, "corner")?,
            triple(p2, "corner")?,
            triple(p3, "corner")?
        );
        return Ok((text, nu * nv));
    }
    Err("an area light cell that no area statement makes again (the cells are not a whole grid as Rayshade splits one)".into())
}
