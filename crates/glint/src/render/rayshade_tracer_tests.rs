//! Tests of `rayshade_tracer.rs` on small scenes in the Rayshade language:
//! a floor lit straight from above by a directional light of intensity 1,
//! seen from the side under a slab that lies across the light's way, so
//! that every pixel shows the floor at N·L = 1 and its value is exactly
//! the light that reaches it through the slab.

use std::path::Path;

use crate::accel::{AccelKind, AccelOptions};
use crate::formats::load::LoadOptions;
use crate::formats::rayshade::read_text;
use crate::geometry::PolygonMode;
use crate::math::Color;
use crate::prepared::PreparedScene;
use crate::render::{NoProgress, RenderSettings};

/// The floor's value under a slab 1 thick of surface `slab` (its own
/// attributes), the light and the floor taking `light` and `floor`
/// after their definitions (`noshadow`, or nothing).
fn floor_under(slab: &str, light: &str, floor: &str) -> f32 {
    let pixels = render(&format!(
        "screen 4 4 eyep 0 -10 0.5 lookp 0 0 0 up 0 0 1 fov 10 sample 1 nojitter\n\
         light 1 directional 0 0 1 {light}\n\
         surface floor ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 {floor}\n\
         surface slab ambient 0 0 0 diffuse 0 0 0 specular 0 0 0 {slab}\n\
         plane floor 0 0 0 0 0 1\n\
         box slab -100 -100 1 100 100 2\n"
    ));
    let first = pixels[0];
    // Every pixel sees the floor lit alike.
    for p in &pixels {
        assert!((*p - first).abs().max_element() < 1e-6, "{p} {first}");
    }
    first.x
}

/// The pixels of the scene `text`, rendered at its own settings.
fn render(text: &str) -> Vec<crate::math::Color> {
    render_counted(text).0
}

/// `render`, with the render's counters.
fn render_counted(text: &str) -> (Vec<crate::math::Color>, crate::stats::Counters) {
    let scene = read_text(text, "t.ray", Path::new("."), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
        .scene;
    let prepared = PreparedScene::from_scene(
        &scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let settings = RenderSettings::for_scene(&scene);
    let out = prepared.render(&settings, None, &NoProgress).unwrap();
    (out.image.pixels, out.counters)
}

/// One pixel of the floor under a point light at height 3, with `slabs`
/// of surface `slab` (its attributes after the black ones).
fn floor_under_point_light(slab: &str, slabs: &str) -> f32 {
    render(&format!(
        "screen 1 1 eyep 0 -10 0.5 lookp 0 0 0 up 0 0 1 fov 1 sample 1 nojitter\n\
         light 1 point 0 0 3\n\
         surface floor ambient 0 0 0 diffuse 1 1 1 specular 0 0 0\n\
         surface slab ambient 0 0 0 diffuse 0 0 0 specular 0 0 0 {slab}\n\
         plane floor 0 0 0 0 0 1\n\
         {slabs}\n"
    ))[0]
        .x
}

#[test]
fn a_point_light_is_shadowed_only_by_what_lies_between_it_and_the_point() {
    // One pixel of the floor under a point light at height 3: a slab
    // above the light casts no shadow (the floor as lit as with no slab at
    // all); the same slab between light and floor does.
    let floor_with = |slabs: &str| floor_under_point_light("", slabs);
    let open = floor_with("");
    assert!(open > 0.5, "{open}");
    assert_eq!(floor_with("box slab -100 -100 4 100 100 5"), open);
    assert_eq!(floor_with("box slab -100 -100 1.5 100 100 2.5"), 0.0);
}

#[test]
fn an_opaque_slab_shadows_the_floor_unless_light_or_floor_says_noshadow() {
    assert_eq!(floor_under("", "", ""), 0.0);
    assert!((floor_under("", "noshadow", "") - 1.0).abs() < 1e-6);
    assert!((floor_under("", "", "noshadow") - 1.0).abs() < 1e-6);
}

#[test]
fn light_through_a_transparent_slab_fades_by_its_extinction_over_its_thickness() {
    // Body and transparency 1: each crossing passes everything; inside,
    // extinct^distance = 0.5^1.
    let through = floor_under("transp 1 body 1 1 1 extinct 0.5", "", "");
    assert!((through - 0.5).abs() < 1e-5, "{through}");
    // Transparency 0.8 at both crossings, no extinction: 0.8².
    let through = floor_under("transp 0.8 body 1 1 1", "", "");
    assert!((through - 0.64).abs() < 1e-5, "{through}");
}

#[test]
fn a_shadow_ray_through_glass_stops_at_its_point_light() {
    // A point light at height 3 over the floor, a transparent slab below it
    // (z 1 to 1.5) and one above it (z 3.5 to 4): the light passes the
    // lower one only, 0.8 at each of its faces. The ray's remaining way is
    // shortened at each crossing, so the upper slab, 2 beyond the lower
    // one's top face, lies past the light.
    let floor_with = |slabs: &str| floor_under_point_light("transp 0.8 body 1 1 1", slabs);
    let open = floor_with("");
    assert!(open > 0.5, "{open}");
    let lower = floor_with("box slab -100 -100 1 100 100 1.5");
    assert!((lower / open - 0.64).abs() < 1e-5, "{lower} {open}");
    let both = floor_with("box slab -100 -100 1 100 100 1.5 box slab -100 -100 3.5 100 100 4");
    assert_eq!(both, lower);
}

#[test]
fn with_no_transparent_surface_shadow_rays_stop_at_their_first_blocker() {
    // Opaque spheres in a row along the light's way: a shadow ray that
    // walks through every crossing (shadowtransp's default where anything
    // is transparent) tests spheres beyond the first blocker; one that
    // stops at the first blocker (shadowtransp toggled off) does not. With
    // nothing transparent in the scene the default must take the shorter
    // way: the same picture and the same tests as with it toggled off.
    let scene = |extra: &str, slab: &str| {
        format!(
            "screen 8 8 eyep 0 -4 20 lookp 0 0 0 up 0 0 1 fov 8 sample 1 nojitter {extra}\n\
             light 1 directional 0 0 1\n\
             surface floor ambient 0 0 0 diffuse 1 1 1 specular 0 0 0\n\
             surface ball ambient 0 0 0 diffuse 0.5 0.5 0.5\n\
             surface slab {slab}\n\
             plane floor 0 0 0 0 0 1\n\
             sphere ball 0.4 0 0 2 sphere ball 0.4 0 0 3 sphere ball 0.4 0 0 4\n\
             sphere ball 0.4 0.3 0 5 sphere ball 0.4 -0.3 0 6\n\
             box slab 50 50 50 51 51 51\n"
        )
    };
    let (walked_pixels, walked) = render_counted(&scene("", "transp 0.5"));
    let (default_pixels, default) = render_counted(&scene("", "diffuse 1 1 1"));
    let (stopped_pixels, stopped) = render_counted(&scene("shadowtransp", "diffuse 1 1 1"));
    assert!(stopped.shadow_blocked > 0);
    assert_eq!(default_pixels, stopped_pixels);
    assert_eq!(default.shadow_blocked, stopped.shadow_blocked);
    assert_eq!(default.sphere_tests, stopped.sphere_tests);
    // The slab far away changes no pixel, but makes the shadow rays walk.
    assert_eq!(walked_pixels, stopped_pixels);
    assert!(
        walked.sphere_tests > stopped.sphere_tests,
        "{} {}",
        walked.sphere_tests,
        stopped.sphere_tests
    );
}

#[test]
fn light_from_behind_comes_through_by_the_translucency_times_minus_cos() {
    // The floor seen from above, lit only from below at 60° from its
    // normal: cos θ = −0.5, so 1 · 1 · 0.5 · t with t = 0.4 (spec 10.1).
    let pixels = render(
        "screen 2 2 eyep 0 0 10 lookp 0 0 0 up 0 1 0 fov 10 sample 1 nojitter\n\
         light 1 directional 0 0.8660254 -0.5 noshadow\n\
         surface floor ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 translu 0.4 1 1 1 0\n\
         plane floor 0 0 0 0 0 1\n",
    );
    for p in &pixels {
        assert!((*p - Color::splat(0.2)).abs().max_element() < 1e-5, "{p}");
    }
}

#[test]
fn a_smooth_triangle_is_lit_by_its_shading_normal_where_that_faces_the_light() {
    // Flat in z = 0, counter-clockwise from above (geometric normal +z),
    // its vertex normals tilted to (0, 0.6, 0.8); lit straight from
    // above: N·L = 0.8 from the shading normal, not the geometric 1.
    let pixels = render(
        "screen 2 2 eyep 0 0 10 lookp 0 0 0 up 0 1 0 fov 10 sample 1 nojitter\n\
         light 1 directional 0 0 1 noshadow\n\
         surface s ambient 0 0 0 diffuse 1 1 1 specular 0 0 0\n\
         triangle s -10 -10 0 0 0.6 0.8  10 -10 0 0 0.6 0.8  0 10 0 0 0.6 0.8\n",
    );
    for p in &pixels {
        assert!((*p - Color::splat(0.8)).abs().max_element() < 1e-5, "{p}");
    }
}
