//! The statements a file may put in any order (spec 5, 6, 7.2, 9): the
//! view, render options, background, ambient light and atmosphere. Each is
//! written only as the reader would keep it: values it would refuse or
//! change (a `-1` that means "unset", a crop it would sort, a window off
//! the screen) are refused here instead.

use super::numbers::{real, real32, triple, triple64};
use crate::formats::rayshade::statements::{crop_as_read, MAX_SCREEN};
use crate::scene::{Atmosphere, AtmosphereEffect, Camera, Projection, Scene};

/// Lines for the camera (5.1), and `Err` with what cannot be written.
pub(super) fn camera_lines(c: &Camera, window: Option<[u32; 4]>) -> Result<Vec<String>, String> {
    let Projection::Rayshade { vertical } = c.projection else {
        return Err("the camera has NFF's projection (write the scene as NFF)".into());
    };
    if c.hither.to_bits() != 0 {
        return Err(format!(
            "the camera's near distance {} has no Rayshade statement",
            c.hither
        ));
    }
    let d = c.at - c.from;
    if d.length() < 1e-5 {
        return Err("eyep and lookp are the same point".into());
    }
    if d.normalize().cross(c.up).length() < 1e-5 {
        return Err("the up vector is zero or parallel to the viewing direction".into());
    }
    let mut lines = vec![
        format!("eyep {}", triple(c.from, "eyep")?),
        format!("lookp {}", triple(c.at, "lookp")?),
        format!("up {}", triple(c.up, "up")?),
    ];
    let in_range = |a: f32| a > 0.0 && a < 180.0;
    if !in_range(c.angle) {
        return Err(format!(
            "the field of view {} is not between 0 and 180",
            c.angle
        ));
    }
    lines.push(match vertical {
        None => format!("fov {}", real32(c.angle, "fov")?),
        Some(v) if in_range(v) => format!("fov {} {}", real32(c.angle, "fov")?, real32(v, "fov")?),
        Some(v) => {
            return Err(format!(
                "the vertical field of view {v} is not between 0 and 180"
            ))
        }
    });
    let size = 1..=MAX_SCREEN as u32;
    if !(size.contains(&c.width) && size.contains(&c.height)) {
        return Err(format!(
            "the screen {} x {} is not 1 to {MAX_SCREEN} pixels a side",
            c.width, c.height
        ));
    }
    lines.push(format!("screen {} {}", c.width, c.height));
    if c.aperture.to_bits() != 0 {
        if c.aperture < 0.0 {
            return Err(format!("the aperture {} is negative", c.aperture));
        }
        lines.push(format!("aperture {}", real32(c.aperture, "aperture")?));
    }
    if let Some(f) = c.focal_distance {
        if f.is_nan() || f <= 0.0 {
            return Err(format!("the focal distance {f} is not positive"));
        }
        lines.push(format!("focaldist {}", real32(f, "focaldist")?));
    }
    if let Some(s) = c.eye_separation {
        if s == -1.0 {
            return Err("an eye separation of -1 reads back as none".into());
        }
        lines.push(format!("eyesep {}", real32(s, "eyesep")?));
    }
    if let Some(w) = window {
        if w[0] > w[1] || w[2] > w[3] || w[1] >= c.width || w[3] >= c.height {
            return Err(format!(
                "the window {w:?} is not ordered or lies outside the {} x {} screen",
                c.width, c.height
            ));
        }
        lines.push(format!("window {} {} {} {}", w[0], w[1], w[2], w[3]));
    }
    Ok(lines)
}

/// Lines for the render options (6) other than the window, and the
/// background.
pub(super) fn option_lines(scene: &Scene) -> Result<Vec<String>, String> {
    let o = &scene.options;
    let mut lines = vec![format!(
        "background {}",
        triple(scene.background, "background")?
    )];
    if o.samples.is_some() || o.jitter.is_some() {
        let n = match o.samples {
            Some(n) if (1..=8).contains(&n) => n.to_string(),
            Some(n) => return Err(format!("sample {n} is not 1 to 8")),
            // -1 leaves the count unset (6.1).
            None => "-1".to_string(),
        };
        let jitter = match o.jitter {
            Some(true) => " jitter",
            Some(false) => " nojitter",
            None => "",
        };
        lines.push(format!("sample {n}{jitter}"));
    }
    if let Some((kind, width)) = o.filter {
        let kind = kind.name();
        lines.push(match width {
            None => format!("filter {kind}"),
            Some(w) if w > 0.0 => format!("filter {kind} {}", real(w, "filter width")?),
            Some(w) => return Err(format!("the filter width {w} is not positive")),
        });
    }
    for (word, c) in [("contrast", o.contrast), ("cutoff", o.cutoff)] {
        if let Some(c) = c {
            if c.x == -1.0 {
                return Err(format!("a {word} whose red is -1 reads back as none"));
            }
            lines.push(format!("{word} {}", triple(c, word)?));
        }
    }
    if let Some(n) = o.max_depth {
        lines.push(format!("maxdepth {n}"));
    }
    if let Some(f) = &o.outfile {
        lines.push(format!("outfile {}", super::names::file_name(f)?));
    }
    match (o.report_verbose, o.report_quiet) {
        (true, true) => lines.push("report verbose quiet".into()),
        (true, false) => lines.push("report verbose".into()),
        (false, true) => lines.push("report quiet".into()),
        (false, false) => {}
    }
    if o.shadow_transp_toggles > MAX_TOGGLES {
        return Err(format!(
            "{} shadowtransp toggles are more than {MAX_TOGGLES} lines (only their parity matters)",
            o.shadow_transp_toggles
        ));
    }
    for _ in 0..o.shadow_transp_toggles {
        lines.push("shadowtransp".into());
    }
    if let Some(n) = o.frames {
        if n == 0 {
            return Err("frames 0 (the reader needs at least 1)".into());
        }
        lines.push(format!("frames {n}"));
    }
    let times = [
        ("starttime", o.start_time),
        ("framelength", o.frame_length),
        ("shutter", o.shutter),
    ];
    for (word, t) in times {
        if let Some(t) = t {
            lines.push(format!("{word} {}", real(t, word)?));
        }
    }
    if let Some(c) = o.crop {
        if crop_as_read(c) != c || c.iter().any(|x| x.is_nan()) {
            return Err(format!(
                "the crop {c:?} is not sorted within 0..1 as the reader keeps it"
            ));
        }
        let [l, r, b, t] = c;
        lines.push(format!(
            "crop {} {} {} {}",
            real(l, "crop")?,
            real(r, "crop")?,
            real(b, "crop")?,
            real(t, "crop")?
        ));
    }
    lines.push(format!(
        "light {} ambient",
        triple(scene.ambient, "ambient light")?
    ));
    Ok(lines)
}

/// More `shadowtransp` toggles than this are refused rather than written
/// one a line.
const MAX_TOGGLES: u32 = 1024;

/// The `atmosphere` statement, if the scene's differs from the default.
pub(super) fn atmosphere_line(a: &Atmosphere) -> Result<Option<String>, String> {
    if *a == Atmosphere::default() {
        return Ok(None);
    }
    if a.index.is_nan() || a.index <= 0.0 {
        return Err(format!("the atmosphere index {} is not positive", a.index));
    }
    let mut text = format!("atmosphere {}", real(a.index, "atmosphere index")?);
    for e in &a.effects {
        text += &match e {
            AtmosphereEffect::Fog { color, thinness } => format!(
                " fog {} {}",
                triple(*color, "fog colour")?,
                triple(*thinness, "fog thinness")?
            ),
            AtmosphereEffect::Mist {
                color,
                thinness,
                zero,
                scale,
            } => format!(
                " mist {} {} {} {}",
                triple(*color, "mist colour")?,
                triple(*thinness, "mist thinness")?,
                real(*zero, "mist zero")?,
                real(*scale, "mist scale")?
            ),
            AtmosphereEffect::FogDeck {
                altitude,
                offset,
                scale,
                chaoscale,
                octaves,
                color,
                thinness,
            } => format!(
                " fogdeck {} {} {} {} {octaves} {} {}",
                real(*altitude, "fogdeck altitude")?,
                real(*offset, "fogdeck offset")?,
                triple64(*scale, "fogdeck scale")?,
                real(*chaoscale, "fogdeck chaoscale")?,
                triple(*color, "fogdeck colour")?,
                triple(*thinness, "fogdeck thinness")?
            ),
        };
    }
    Ok(Some(text))
}
