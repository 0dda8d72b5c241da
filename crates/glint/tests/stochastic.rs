//! Stochastic ray tracing converges to what it estimates, and stays a
//! function of the pixel: the penumbra of a square area light and of an
//! extended light over a plane, and the blur of an edge out of focus,
//! against their values worked out from the spec's geometry (5.3, 7.6,
//! 7.7) by fine quadrature; and the same image for any threads, tiles or
//! window, with every effect on at once.

use std::path::Path;

use glint::accel::{AccelKind, AccelOptions};
use glint::formats::load::LoadOptions;
use glint::formats::rayshade::read_text;
use glint::render::{EyeRays, NoProgress};
use glint::{CompileOptions, Image, PreparedScene, RenderSettings, Vec3, Window};

fn prepare(text: &str) -> PreparedScene {
    let read = read_text(text, "t.ray", Path::new("."), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(read.warnings.is_empty(), "{:?}", read.warnings);
    PreparedScene::new(
        read.scene,
        AccelKind::Bvh,
        CompileOptions::default(),
        &AccelOptions::default(),
    )
    .unwrap()
}

/// The scene's own settings, every pixel fully sampled.
fn full_sampling(p: &PreparedScene) -> RenderSettings {
    RenderSettings {
        contrast: None,
        ..RenderSettings::for_scene(&p.scene)
    }
}

fn render(p: &PreparedScene, settings: &RenderSettings, window: Option<Window>) -> Image {
    p.render(settings, window, &NoProgress).unwrap().image
}

/// A plane z = 0 lit only by `light`, below an opaque sheet at height 2
/// over x < 0, seen from (3, 0, 1): the camera is under the sheet, so
/// only shadow rays meet it, and each image row is a line of constant x
/// on the ground (the view has no roll).
fn penumbra_scene(light: &str) -> String {
    format!(
        "eyep 3 0 1 lookp 0 0 0 up 0 0 1 fov 30 screen 64 64 sample 8\n\
         surface ground ambient 0 0 0 diffuse 1 1 1 specular 0 0 0\n\
         light 0 ambient\n{light}\n\
         plane ground 0 0 0 0 0 1\n\
         box ground -20 -20 1.99 0 20 2\n"
    )
}

/// Where pixel (x, y)'s centre ray meets the ground.
fn ground_point(eye: &EyeRays, x: u32, y: u32) -> Vec3 {
    let r = eye.ray(x as f32 + 0.5, y as f32 + 0.5);
    r.origin + r.dir * (-r.origin.z / r.dir.z)
}

/// Whether the segment from ground point `g` to light point `l` passes
/// the sheet (z = 2, x < 0).
fn blocked(g: Vec3, l: Vec3) -> bool {
    let t = (2.0 - g.z) / (l.z - g.z);
    g.x + (l.x - g.x) * t < 0.0
}

/// Compares each row's mean with the mean of `expected` over the row's
/// ground points; returns the largest difference.
fn worst_row(p: &PreparedScene, expected: impl Fn(Vec3) -> f64) -> f64 {
    let settings = full_sampling(p);
    let image = render(p, &settings, None);
    let eye = EyeRays::new(&p.scene.camera, settings.width, settings.height);
    let mut worst = 0.0f64;
    let mut ramp = 0;
    for y in 0..image.height {
        let (mut got, mut want) = (0.0, 0.0);
        for x in 0..image.width {
            got += image.get(x, y).x as f64;
            want += expected(ground_point(&eye, x, y));
        }
        let n = image.width as f64;
        let (got, want) = (got / n, want / n);
        if want > 0.05 && want < 0.9 {
            ramp += 1;
        }
        worst = worst.max((got - want).abs());
    }
    // The penumbra crosses a good part of the picture.
    assert!(ramp >= 6, "only {ramp} rows in the penumbra");
    worst
}

#[test]
fn an_area_lights_penumbra_converges_to_its_integral() {
    // A unit square at height 4 over the origin, in 4 × 4 cells: each
    // shading point sees it at cos θ towards a uniform point (7.7), and
    // the light of 1 is spread over it.
    let p = prepare(&penumbra_scene(
        "light 1 area -0.5 -0.5 4  0.5 -0.5 4 4  -0.5 0.5 4 4",
    ));
    let k = 100;
    let expected = |g: Vec3| {
        let mut sum = 0.0;
        for i in 0..k {
            for j in 0..k {
                let l = Vec3::new(
                    -0.5 + (i as f32 + 0.5) / k as f32,
                    -0.5 + (j as f32 + 0.5) / k as f32,
                    4.0,
                );
                if !blocked(g, l) {
                    sum += ((l - g).normalize().z) as f64;
                }
            }
        }
        sum / (k * k) as f64
    };
    let worst = worst_row(&p, expected);
    assert!(
        worst < 0.02,
        "rows differ from the integral by up to {worst}"
    );
}

#[test]
fn an_extended_lights_penumbra_converges_to_its_square() {
    // Radius 0.5 at (0, 0, 4): shaded from the centre, its shadow rays go
    // to a square of side 1 across the direction to it (7.6).
    let p = prepare(&penumbra_scene("light 1 extended 0.5 0 0 4"));
    let c = Vec3::new(0.0, 0.0, 4.0);
    let k = 100;
    let expected = |g: Vec3| {
        let l = c - g;
        let a = Vec3::new(-l.y, l.x, 0.0);
        let a = if a == Vec3::ZERO {
            Vec3::new(l.z, 0.0, -l.x)
        } else {
            a
        }
        .normalize();
        let b = l.cross(a).normalize();
        let mut seen = 0;
        for i in 0..k {
            for j in 0..k {
                let (u, v) = (
                    -0.5 + (i as f32 + 0.5) / k as f32,
                    -0.5 + (j as f32 + 0.5) / k as f32,
                );
                seen += !blocked(g, c + a * u + b * v) as u32;
            }
        }
        l.normalize().z as f64 * seen as f64 / (k * k) as f64
    };
    let worst = worst_row(&p, expected);
    assert!(
        worst < 0.02,
        "rows differ from the square's share by up to {worst}"
    );
}

#[test]
fn an_edge_out_of_focus_blurs_as_wide_as_the_lens_predicts() {
    // Looking straight down from 10 at a white half-plane x < 0 (ambient
    // only) on black, focused at 5 with a lens of half-width 0.5: a ray
    // from lens point o meets the plane o·(1 − 10/(5 cos α)) away from
    // the pinhole ray's point, so the edge becomes a ramp 2·0.5·|1 −
    // 2/cos α| ≈ 1 wide: 12 pixels across the 4-unit-wide picture.
    let p = prepare(
        "eyep 0 0 10 lookp 0 0 0 up 0 1 0 fov 22.62 screen 48 16 sample 8\n\
         aperture 0.5 focaldist 5\n\
         surface white ambient 1 1 1 diffuse 0 0 0 specular 0 0 0\n\
         light 1 directional 0 0 1\n\
         polygon white -10 -10 0  0 -10 0  0 10 0  -10 10 0\n",
    );
    let settings = full_sampling(&p);
    let image = render(&p, &settings, None);
    let eye = EyeRays::new(&p.scene.camera, settings.width, settings.height);
    let mut profile = Vec::new();
    let mut worst = 0.0f64;
    for x in 0..image.width {
        let (mut got, mut want) = (0.0, 0.0);
        for y in 0..image.height {
            got += image.get(x, y).x as f64;
            let r = eye.ray(x as f32 + 0.5, y as f32 + 0.5);
            let cos = -r.dir.z as f64;
            let width = (1.0 - 2.0 / cos).abs(); // 2a·|1 − D/(f cos α)|, a = 0.5
            let xp = (r.origin + r.dir * (10.0 / -r.dir.z)).x as f64;
            want += (0.5 - xp / width).clamp(0.0, 1.0);
        }
        let n = image.height as f64;
        profile.push(got / n);
        worst = worst.max((got / n - want / n).abs());
    }
    assert!(
        worst < 0.02,
        "columns differ from the ramp by up to {worst}"
    );
    // The 90 % and 10 % points, interpolated: 0.8 of the ramp's width.
    let crossing = |level: f64| {
        let i = profile.iter().position(|v| *v < level).unwrap();
        let (a, b) = (profile[i - 1], profile[i]);
        (i - 1) as f64 + (a - level) / (a - b)
    };
    let pixels_per_unit = 48.0 / (2.0 * 10.0 * (22.62f64.to_radians() / 2.0).tan());
    let measured = (crossing(0.1) - crossing(0.9)) / pixels_per_unit;
    let want = 0.8 * (1.0 - 2.0f64).abs();
    assert!(
        (measured - want).abs() / want < 0.02,
        "10–90 % width {measured}, want {want}"
    );
}

/// Every stochastic effect at once, sampled adaptively.
const EVERYTHING: &str = "eyep 0 -8 3 lookp 0 0 0 up 0 0 1 fov 35 screen 40 30 sample 3\n\
    aperture 0.1 focaldist 8 filter gauss\n\
    surface shiny ambient 0.1 0.1 0.1 diffuse 0.6 0.5 0.4 specular 0.5 0.5 0.5 specpow 20 reflect 0.5\n\
    light 0.6 area -2 -2 6  2 -2 6 3  -2 2 6 3\n\
    light 0.5 extended 0.5 4 -3 5\n\
    atmosphere fog 0.5 0.5 0.6 30 30 30\n\
    plane shiny 0 0 -1 0 0 1 texture gloss 0.8\n\
    sphere shiny 1 0 0 0\n\
    box shiny -2.5 -0.5 -1 -1.5 0.5 0.5\n";

#[test]
fn stochastic_images_are_the_same_for_any_threads_tiles_and_window() {
    let p = prepare(EVERYTHING);
    let base = RenderSettings {
        threads: 1,
        ..RenderSettings::for_scene(&p.scene)
    };
    let one = render(&p, &base, None);
    let two = render(
        &p,
        &RenderSettings {
            threads: 2,
            tile_size: 7,
            ..base.clone()
        },
        None,
    );
    assert!(
        one.pixels == two.pixels,
        "threads or tiles changed the image"
    );
    let w = Window {
        x0: 9,
        y0: 4,
        x1: 31,
        y1: 23,
    };
    let part = render(&p, &base, Some(w));
    for y in w.y0..w.y1 {
        for x in w.x0..w.x1 {
            assert_eq!(part.get(x - w.x0, y - w.y0), one.get(x, y), "pixel {x} {y}");
        }
    }
    // Another seed gives another picture; adaptive sampling saved rays.
    let other = render(
        &p,
        &RenderSettings {
            seed: 1,
            ..base.clone()
        },
        None,
    );
    assert!(other.pixels != one.pixels);
    let adaptive = p.render(&base, None, &NoProgress).unwrap().counters.eye;
    let full = p
        .render(
            &RenderSettings {
                contrast: None,
                ..base
            },
            None,
            &NoProgress,
        )
        .unwrap()
        .counters
        .eye;
    assert!(adaptive < full && full == 40 * 30 * 9, "{adaptive} {full}");
}

#[test]
fn a_moving_sphere_smears_over_its_path_while_the_shutter_is_open() {
    // A sphere of radius 0.5 moving from x = 0 to x = 2 while the shutter
    // is open (time 0 to 1), seen from far above: a pixel shows it for
    // the share of the shutter that the sphere covers its ray.
    let p = prepare(
        "eyep 1 0 20 lookp 1 0 0 up 0 1 0 fov 12 screen 64 8 sample 8\n\
         shutter 1\n\
         surface white ambient 1 1 1 diffuse 0 0 0 specular 0 0 0\n\
         light 1 directional 0 0 1\n\
         sphere white 0.5 0 0 0 translate (2 * time) 0 0\n",
    );
    let settings = full_sampling(&p);
    let image = render(&p, &settings, None);
    let eye = EyeRays::new(&p.scene.camera, settings.width, settings.height);
    let covered = |x: u32, y: u32| {
        let r = eye.ray(x as f32 + 0.5, y as f32 + 0.5);
        let steps = 2000;
        (0..steps)
            .filter(|k| {
                let t = (*k as f32 + 0.5) / steps as f32;
                let to_centre = Vec3::new(2.0 * t, 0.0, 0.0) - r.origin;
                (to_centre - r.dir * to_centre.dot(r.dir)).length() < 0.5
            })
            .count() as f64
            / steps as f64
    };
    let (mut worst, mut smeared) = (0.0f64, 0);
    for y in 3..5 {
        for x in 0..image.width {
            let want = covered(x, y);
            worst = worst.max((image.get(x, y).x as f64 - want).abs());
            smeared += (want > 0.3 && want < 0.7) as u32;
        }
    }
    // Most of the path shows the sphere about half the time.
    assert!(smeared > 20, "{smeared}");
    assert!(
        worst < 0.05,
        "pixels differ from the sphere's share of the shutter by {worst}"
    );
    // A frame without a shutter shows the sphere at the frame's start.
    let mut still = read_text(
        "eyep 1 0 20 lookp 1 0 0 up 0 1 0 fov 12 screen 64 8 sample 1\n\
         surface white ambient 1 1 1 diffuse 0 0 0 specular 0 0 0\n\
         sphere white 0.5 0 0 0 translate (2 * time) 0 0\n",
        "t.ray",
        Path::new("."),
        &LoadOptions::default(),
    )
    .unwrap()
    .scene;
    still = still.at_frame(0).unwrap();
    let p = PreparedScene::new(
        still,
        AccelKind::Bvh,
        CompileOptions::default(),
        &AccelOptions::default(),
    )
    .unwrap();
    let image = render(&p, &full_sampling(&p), None);
    let lit: Vec<u32> = (0..64).filter(|x| image.get(*x, 4).x > 0.5).collect();
    // x from −0.5 to 0.5: columns 9.1 to 24.3 of a picture from x = −1.1
    // (4.2 units over 64 columns).
    assert!(lit.len() == 15 && lit[0] == 10 && lit[14] == 24, "{lit:?}");
}
