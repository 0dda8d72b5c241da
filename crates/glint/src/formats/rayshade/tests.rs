//! Tests of the parser as a whole: the surface binding cases of 8.6,
//! transform order (12.2), lights (area split, spot defaults, the default
//! light, order), the triangle normal rule, named objects, view and
//! options, textures, animation, extensions. The diagnostics are in
//! `tests_diagnostics.rs`; the helpers here serve both.

use std::path::Path;

use glam::DVec3;

use super::{read_text, RayshadeScene};
use crate::formats::load::LoadOptions;
use crate::math::{Color, Vec3};
use crate::scene::texture::{Mapping, TextureKind};
use crate::scene::{AggregateKind, LightKind, Node, Projection, Scene, Surface};
use crate::shapes::Shape;

pub(super) fn read(text: &str) -> crate::Result<RayshadeScene> {
    read_text(text, "t.ray", Path::new("."), &LoadOptions::default())
}

pub(super) fn scene(text: &str) -> Scene {
    match read(text) {
        Ok(r) => r.scene,
        Err(e) => panic!("{text}: {e}"),
    }
}

pub(super) fn warnings(text: &str) -> Vec<String> {
    read(text)
        .unwrap_or_else(|e| panic!("{text}: {e}"))
        .warnings
}

/// The error message, with its position.
pub(super) fn error(text: &str) -> String {
    match read(text) {
        Ok(_) => panic!("{text}: no error"),
        Err(e) => e.to_string(),
    }
}

pub(super) fn strict_error(text: &str) -> String {
    let options = LoadOptions {
        strict: true,
        ..LoadOptions::default()
    };
    match read_text(text, "t.ray", Path::new("."), &options) {
        Ok(_) => panic!("{text}: no error"),
        Err(e) => e.to_string(),
    }
}

/// The surface a node carries, by value.
fn surface_of(s: &Scene, n: &Node) -> Option<Surface> {
    n.surface().map(|id| s.surfaces[id as usize].clone())
}

fn children(n: &Node) -> &[Node] {
    match n {
        Node::Aggregate(a) => &a.children,
        _ => panic!("not an aggregate: {n:?}"),
    }
}

fn instance(n: &Node) -> &crate::scene::Instance {
    match n {
        Node::Instance(i) => i,
        _ => panic!("not an instance: {n:?}"),
    }
}

#[test]
fn surfaces_bind_as_in_8_6() {
    let s = scene(
        "surface red diffuse 1 0 0\n\
         applysurf red\n\
         sphere 1 0 0 0\n\
         list sphere 1 0 0 0 applysurf diffuse 0 1 0 sphere 1 0 0 0 list sphere 1 0 0 0 end end\n\
         sphere cursurf 1 0 0 0\n\
         sphere cursurf specpow 3 1 0 0 0\n\
         list sphere cursurf 1 0 0 0 end\n\
         sphere red ambient 0 0 1 1 0 0 0\n",
    );
    let red = Surface {
        diffuse: Color::X,
        ..Surface::fresh()
    };
    assert_eq!(surface_of(&s, &s.world[0]), Some(red.clone()));
    // The list takes the enclosing current surface at its end; inside, the
    // first sphere has none, the second the list's applysurf, and the
    // nested list starts without one.
    let list = &s.world[1];
    assert_eq!(surface_of(&s, list), Some(red.clone()));
    let inner = children(list);
    assert_eq!(inner[0].surface(), None);
    assert_eq!(
        surface_of(&s, &inner[1]),
        Some(Surface {
            diffuse: Color::Y,
            ..Surface::fresh()
        })
    );
    assert_eq!(inner[2].surface(), inner[1].surface());
    assert_eq!(children(&inner[2])[0].surface(), None);
    assert_eq!(surface_of(&s, &s.world[2]), Some(red.clone()));
    assert_eq!(
        surface_of(&s, &s.world[3]),
        Some(Surface {
            specpow: 3.0,
            ..red.clone()
        })
    );
    // cursurf does not look into enclosing blocks: the default surface.
    assert_eq!(
        surface_of(&s, &children(&s.world[4])[0]),
        Some(Surface::default_surface())
    );
    assert_eq!(
        surface_of(&s, &s.world[5]),
        Some(Surface {
            ambient: Color::Z,
            ..red
        })
    );
    // Named copies are copies: redefining keeps what was bound.
    let s =
        scene("surface a diffuse 1 1 1 sphere a 1 0 0 0 surface a diffuse 0 0 0 sphere a 1 0 0 0");
    assert_ne!(s.world[0].surface(), s.world[1].surface());
}

#[test]
fn objects_and_heightfields_take_surfaces_by_the_first_token_rules() {
    let dir = tempfile::tempdir().unwrap();
    let mut bytes = 2i32.to_le_bytes().to_vec();
    for h in [0f32, 1.0, 0.5, 0.25] {
        bytes.extend(h.to_le_bytes());
    }
    std::fs::write(dir.path().join("hf.bin"), bytes).unwrap();
    let text = "surface glass transp 1 index 1.5\n\
        surface red diffuse 1 0 0\n\
        name glass sphere 1 0 0 0\n\
        applysurf red\n\
        object glass glass\n\
        object glass\n\
        object red diffuse 0 1 0 glass\n\
        heightfield hf.bin\n\
        heightfield glass hf.bin\n";
    let r = read_text(text, "t.ray", dir.path(), &LoadOptions::default()).unwrap();
    let s = r.scene;
    let glass = Surface {
        transp: 1.0,
        index: 1.5,
        ..Surface::fresh()
    };
    let red = Surface {
        diffuse: Color::X,
        ..Surface::fresh()
    };
    // The named sphere picked up nothing (no applysurf yet).
    assert_eq!(s.objects[0].root.surface(), None);
    assert_eq!(surface_of(&s, &s.world[0]), Some(glass.clone()));
    assert_eq!(surface_of(&s, &s.world[1]), Some(red.clone()));
    assert_eq!(
        surface_of(&s, &s.world[2]),
        Some(Surface {
            diffuse: Color::Y,
            ..red
        })
    );
    // The heightfield quirk: no applysurf.
    assert_eq!(s.world[3].surface(), None);
    assert_eq!(surface_of(&s, &s.world[4]), Some(glass));
    assert!(matches!(&s.world[4], Node::Primitive(p) if matches!(p.shape, Shape::Heightfield(_))));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    assert_eq!(
        error("surface g transp 1 index 0"),
        "t.ray:1:9: surface 'g' is transparent with index 0 (it must be positive)"
    );
    assert_eq!(
        warnings("surface a surface a")[0],
        "t.ray:1:19: warning: surface 'a' redefined"
    );
}

#[test]
fn transforms_compose_in_the_order_written() {
    let s = scene("box -1 -1 -1 1 1 1 scale 3 1 1 rotate 0 0 1 90\nsphere 1 0 0 0 rotate 0 0 1 90 translate 1 0 0");
    let i = instance(&s.world[0]);
    let p = i.transform.matrix.transform_point3(DVec3::X);
    assert!((p - DVec3::new(0.0, 3.0, 0.0)).length() < 1e-12, "{p}");
    let p = instance(&s.world[1])
        .transform
        .matrix
        .transform_point3(DVec3::X);
    assert!((p - DVec3::new(1.0, 1.0, 0.0)).length() < 1e-12, "{p}");
    // The primitive is defined once, untransformed, and its surface moves
    // to the instance.
    let s = scene("surface r diffuse 1 0 0 sphere r 1 0 0 0 translate 1 2 3");
    assert_eq!(s.objects[0].root.surface(), None);
    assert_eq!(instance(&s.world[0]).surface, Some(0));
    // transform: the rows are the images of the axes; optional translation.
    let s = scene("sphere 1 0 0 0 transform 0 1 0  -1 0 0  0 0 2  5 6 7");
    let m = instance(&s.world[0]).transform.matrix;
    assert_eq!(m.transform_point3(DVec3::X), DVec3::new(5.0, 7.0, 7.0));
    // A reference's transforms come after the named object's.
    let s = scene("name a sphere 1 0 0 0 translate 1 0 0\nobject a rotate 0 0 1 90");
    let inner = instance(&s.objects[1].root).transform.matrix;
    let outer = instance(&s.world[0]).transform.matrix;
    let p = (outer * inner).transform_point3(DVec3::ZERO);
    assert!((p - DVec3::new(0.0, 1.0, 0.0)).length() < 1e-12, "{p}");
    // eyep's transforms are parsed and ignored.
    let r = read("eyep 0 -5 0 translate 1 0 0").unwrap();
    assert_eq!(r.scene.camera.from, Vec3::new(0.0, -5.0, 0.0));
    assert_eq!(
        r.warnings,
        vec!["t.ray:1:13: warning: transformations after eyep are ignored (as in Rayshade)"]
    );
}

#[test]
fn time_varying_transforms_are_animated() {
    let r = read(
        "starttime 0.5 define x (2 * time)\nsphere 1 0 0 0 translate (x) 0 (frame) scale 2 2 2",
    )
    .unwrap();
    let t = &instance(&r.scene.world[0]).transform;
    let a = t.animated.as_ref().expect("animated");
    assert_eq!(
        t.matrix.transform_point3(DVec3::ZERO),
        DVec3::new(2.0, 0.0, 0.0)
    );
    assert_eq!(
        a.at(3.0, 2).unwrap().transform_point3(DVec3::ZERO),
        DVec3::new(12.0, 0.0, 4.0)
    );
    // Rendered frame by frame (Scene::at_frame): nothing to warn of.
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    // The stored matrix is at the start time, even when it comes later.
    let s = scene("sphere 1 0 0 0 translate (linear(0, 0, 10, 10)) 0 0\nstarttime 4");
    assert_eq!(
        instance(&s.world[0]).transform.matrix.translation,
        DVec3::new(4.0, 0.0, 0.0)
    );
    assert!(warnings("frames 3 frames 2").is_empty());
    // Motion blur renders: no warning.
    assert!(warnings("frames 3 shutter 0.5 frames 2 shutter 0.25").is_empty());
}

#[test]
fn named_objects_refer_to_the_definition_current_at_the_reference() {
    let s = scene("name a sphere 1 0 0 0\nobject a\nname a box 0 0 0 1 1 1\nobject a\nobject a");
    let ids: Vec<u32> = s.world.iter().map(|n| instance(n).object.0).collect();
    assert_eq!(ids, vec![0, 1, 1]);
    assert_eq!(s.objects[1].name.as_deref(), Some("a"));
    let r = read("name a list end\nobject a").unwrap_err().to_string();
    assert_eq!(r, "t.ray:2:8: undefined object 'a'");
}

#[test]
fn lights_area_split_spot_defaults_and_the_default_light() {
    let s = scene("light 0.5 ambient light 1 point 0 0 5\nlight 1 0 0 spot 0 0 5 0 0 0 2\nlight 0.8 area 0 0 0 2 0 0 2 0 1 0 1 noshadow");
    assert_eq!(s.ambient, Color::splat(0.5));
    assert_eq!(s.lights.len(), 4);
    // Reversed: the area light's last cell first, the point light last.
    assert_eq!(
        s.lights[3].kind,
        LightKind::Point {
            position: Vec3::new(0.0, 0.0, 5.0)
        }
    );
    assert_eq!(
        s.lights[2].kind,
        LightKind::Spot {
            position: Vec3::new(0.0, 0.0, 5.0),
            at: Vec3::ZERO,
            alpha: 2.0,
            inner: 180.0,
            outer: 180.0
        }
    );
    assert_eq!(s.lights[2].color, Color::X);
    for (k, l) in s.lights[..2].iter().enumerate() {
        assert_eq!(l.color, Color::splat(0.4));
        assert!(!l.casts_shadows);
        let corner = Vec3::new(1.0 - k as f32, 0.0, 0.0);
        assert_eq!(
            l.kind,
            LightKind::AreaCell {
                corner,
                u: Vec3::X,
                v: Vec3::Y
            }
        );
    }
    // Only an ambient light: the default directional light is added.
    let s = scene("light 0.3 ambient sphere 1 0 0 0");
    assert_eq!(s.lights.len(), 1);
    assert_eq!(
        s.lights[0].kind,
        LightKind::Directional {
            direction: Vec3::new(1.0, -1.0, 1.0).normalize()
        }
    );
    assert_eq!(s.lights[0].color, Color::ONE);
    assert_eq!(
        error("light 1 spot 0 0 5 0 0 0 2 30 10"),
        "t.ray:1:28: the spotlight's inner angle 30 exceeds its outer angle 10"
    );
    assert_eq!(
        error("light 1 directional 0 0 0"),
        "t.ray:1:9: the direction of a directional light must not be zero"
    );
    assert_eq!(
        error("light 1 area 0 0 0 1 0 0 0 0 1 0 1"),
        "t.ray:1:26: an area light needs at least 1 cell along each edge, not 0"
    );
    assert_eq!(error("light 1 glow"), "t.ray:1:9: expected a light kind (ambient, point, directional, extended, spot or area), found 'glow'");
}

#[test]
fn phong_triangles_trust_their_vertex_normals() {
    // Counter-clockwise seen from +z with normals +z: kept as written.
    let s = scene("triangle 0 0 0 0 0 1  1 0 0 0 0 1  0 1 0 0 0 1\ntriangle 0 0 0 0 0 -1  1 0 0 0 0 -1  0 1 0 0 0 -1");
    let Node::Primitive(p) = &s.world[0] else {
        panic!()
    };
    let Shape::Patch(a) = &p.shape else { panic!() };
    assert_eq!(a.vertices, vec![Vec3::ZERO, Vec3::X, Vec3::Y]);
    assert_eq!(a.uvs, None);
    // Normals −z: the order is reversed so that the geometric normal
    // agrees, and uv stays as written at the vertices.
    let Node::Primitive(p) = &s.world[1] else {
        panic!()
    };
    let Shape::Patch(b) = &p.shape else { panic!() };
    assert_eq!(b.vertices, vec![Vec3::ZERO, Vec3::Y, Vec3::X]);
    assert_eq!(
        b.uvs,
        Some(Box::new(vec![
            glam::Vec2::ZERO,
            glam::Vec2::Y,
            glam::Vec2::X
        ]))
    );
    let r = read("triangleuv 0 0 0 0 0 -1 0.1 0.2  1 0 0 0 0 -1 0.3 0.4  0 1 0 0 0 -1 0.5 0.6")
        .unwrap();
    assert_eq!(r.warnings, vec!["t.ray:1:1: warning: triangle's vertex normals disagree with its vertex order: the order is reversed"]);
    let Node::Primitive(p) = &r.scene.world[0] else {
        panic!()
    };
    let Shape::Patch(c) = &p.shape else { panic!() };
    let uv = |u, v| glam::Vec2::new(u, v);
    assert_eq!(
        c.uvs,
        Some(Box::new(vec![uv(0.1, 0.2), uv(0.5, 0.6), uv(0.3, 0.4)]))
    );
    // Nine numbers: a flat triangle.
    let s = scene("triangle 0 0 0 1 0 0 0 1 0");
    assert!(
        matches!(&s.world[0], Node::Primitive(p) if matches!(&p.shape, Shape::Polygon(q) if q.vertices.len() == 3))
    );
}

#[test]
fn polygons_read_threes_until_the_next_statement() {
    let s = scene("poly 0 0 0 1 0 0 1 1 0 0 1 0 sphere 1 0 0 0");
    assert!(
        matches!(&s.world[0], Node::Primitive(p) if matches!(&p.shape, Shape::Polygon(q) if q.vertices.len() == 4))
    );
    assert_eq!(s.world.len(), 2);
}

#[test]
fn view_and_options_are_kept() {
    let r = read(
        "eyep 1 2 3 lookp 0 0 1 up 0 1 0 fov 50 30 screen 320 200 window 0 100 0 50 window 1 2 3 4\n\
         sample 4 nojitter maxdepth -3 cutoff 0.1 contrast 0.1 0.2 0.3 filter gauss\n\
         background 0.1 0.2 0.3 outfile a.png outfile b.png shadowtransp shadowtransp shadowtransp\n\
         report verbose 5 stats.txt aperture 0.5 focaldist 3 print (2 * pi) atmosphere 1.5 fog 1 1 1 2 2 2",
    )
    .unwrap();
    let s = &r.scene;
    assert_eq!(
        (s.camera.from, s.camera.at, s.camera.up),
        (Vec3::new(1.0, 2.0, 3.0), Vec3::Z, Vec3::Y)
    );
    assert_eq!(
        (s.camera.angle, s.camera.projection),
        (
            50.0,
            Projection::Rayshade {
                vertical: Some(30.0)
            }
        )
    );
    assert_eq!(
        (
            s.camera.width,
            s.camera.height,
            s.camera.aperture,
            s.camera.focal_distance
        ),
        (320, 200, 0.5, Some(3.0))
    );
    let o = &s.options;
    assert_eq!(
        (o.samples, o.jitter, o.max_depth, o.window),
        (Some(4), Some(false), Some(0), Some([0, 100, 0, 50]))
    );
    assert_eq!(
        (o.cutoff, o.filter),
        (
            Some(Color::splat(0.1)),
            Some((crate::scene::Filter::Gauss, None))
        )
    );
    assert_eq!(
        (
            o.outfile.as_deref(),
            o.transparent_shadows(),
            o.report_verbose
        ),
        (Some(Path::new("a.png")), false, true)
    );
    assert_eq!(s.background, Color::new(0.1, 0.2, 0.3));
    assert_eq!(s.atmosphere.index, 1.5);
    assert_eq!(r.messages, vec!["6.283185"]);
    assert_eq!(r.warnings.len(), 2, "{:?}", r.warnings);
    assert_eq!(
        r.warnings[0],
        "t.ray:3:46: warning: outfile 'b.png' ignored: an earlier outfile already set the name"
    );
    assert_eq!(
        error("eyep 0 0 0 lookp 0 0 0"),
        "t.ray:1:12: eyep and lookp are the same point"
    );
    assert_eq!(
        error("up 0 1 0"),
        "t.ray:1:1: the up vector is zero or parallel to the viewing direction"
    );
    assert_eq!(
        error("fov 180"),
        "t.ray:1:5: the field of view must be between 0 and 180 degrees, not 180"
    );
    assert_eq!(
        error("screen 100 100 window 0 100 0 10"),
        "t.ray:1:16: the window lies outside the 100 x 100 screen"
    );
}

#[test]
fn textures_and_mappings_are_parsed_into_the_model() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("c.map"), "0 0 0\n").unwrap();
    std::fs::write(dir.path().join("im.ppm"), "P3 1 1 255 0 0 0\n").unwrap();
    let text = "surface red diffuse 1 0 0\n\
        sphere 1 0 0 0 texture marble c.map scale 2 2 2 texture marble texture checker red\n\
        texture image im.ppm component bump range 2 1 smooth tile 2 -1 textsurf red map cylindrical 0 0 0 0 0 1 1 0 0\n\
        texture stripe diffuse 1 1 1 0.1 -0.2 map planar\n";
    let r = read_text(text, "t.ray", dir.path(), &LoadOptions::default()).unwrap();
    let t = &instance(&r.scene.world[0]).textures;
    assert_eq!(t.len(), 5);
    assert_eq!(
        t[0].kind,
        TextureKind::Marble {
            colormap: Some(dir.path().join("c.map"))
        }
    );
    assert_eq!(
        t[0].transform.matrix.transform_point3(DVec3::ONE),
        DVec3::splat(2.0)
    );
    assert_eq!(t[2].kind, TextureKind::Checker { surface: 0 });
    let TextureKind::Image(im) = &t[3].kind else {
        panic!()
    };
    assert_eq!(
        (im.range, im.smooth, im.tile, im.textsurf),
        ((2.0, 1.0), true, (2.0, -1.0), Some(0))
    );
    assert_eq!(
        im.mapping,
        Mapping::Cylindrical(Some([DVec3::ZERO, DVec3::Z, DVec3::X]))
    );
    assert!(
        matches!(&t[4].kind, TextureKind::Stripe { width, mapping: Mapping::Planar(None), .. } if *width == 0.1)
    );
    // Every kind renders: no warnings.
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let e = read_text(
        "sphere 1 0 0 0 texture image no.png",
        "t.ray",
        dir.path(),
        &LoadOptions::default(),
    );
    let e = e.err().unwrap().to_string();
    assert!(
        e.starts_with("t.ray:1:30: cannot open image file 'no.png': not found"),
        "{e}"
    );
    assert_eq!(
        error("sphere 1 0 0 0 texture image x.png map spherical 0 0 0 0 0 1 0 0 2"),
        "t.ray:1:30: cannot open image file 'x.png': not found (looked in the working directory and in .)"
    );
}

#[test]
fn texture_files_that_do_not_read_and_bad_octaves_are_errors_with_their_place() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.ppm"), "P3 2 2 255 1 2\n").unwrap();
    std::fs::write(dir.path().join("rgb.ppm"), "P3 1 1 255 10 20 30\n").unwrap();
    std::fs::write(dir.path().join("bad.map"), "1 2 3\n4 5\n").unwrap();
    let e = |text: &str| {
        read_text(text, "t.ray", dir.path(), &LoadOptions::default())
            .err()
            .unwrap()
            .to_string()
    };
    let got = e("sphere 1 0 0 0\n  texture image bad.ppm");
    assert!(
        got.starts_with("t.ray:2:11: cannot read image file: "),
        "{got}"
    );
    assert!(got.contains("bad.ppm"), "{got}");
    let got = e("sphere 1 0 0 0 texture image rgb.ppm component reflect");
    assert!(got.starts_with("t.ray:1:24: image file "), "{got}");
    assert!(got.contains("one-channel"), "{got}");
    let got = e("sphere 1 0 0 0 texture marble bad.map");
    assert!(
        got.starts_with("t.ray:1:31: cannot read colormap file: "),
        "{got}"
    );
    assert!(
        got.contains("bad.map:2: colormap line is not three integers"),
        "{got}"
    );
    assert_eq!(
        e("sphere 1 0 0 0 texture fbm 0 1 0.5 2 -3 0"),
        "t.ray:1:38: fbm octaves must not be negative (got -3)"
    );
}

#[test]
fn an_error_in_an_included_file_names_that_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("inc.ray"),
        "sphere 1 0 0 0\n\nbox 0 0 0 1 1 x\n",
    )
    .unwrap();
    let e = read_text(
        "#include \"inc.ray\"\nsphere 1 0 0 0",
        "t.ray",
        dir.path(),
        &LoadOptions::default(),
    );
    let inc = dir.path().join("inc.ray");
    assert_eq!(
        e.err().unwrap().to_string(),
        format!(
            "{}:3:15: expected a number (box opposite corner z), found 'x'",
            inc.display()
        )
    );
}

#[test]
fn extensions_capped_hyperboloid_and_quoted_names() {
    let s = scene("cylinder 1 0 0 0 0 0 2 capped\ncone 0 0 0 0 1 0 0 1 capped\nhyperboloid 1 0 0 0 1 0 0 2 0.5 capped");
    let pieces: Vec<usize> = s.world.iter().map(|n| children(n).len()).collect();
    assert_eq!(pieces, vec![3, 2, 3]);
    let discs: Vec<(Vec3, Vec3)> = children(&s.world[0])
        .iter()
        .filter_map(|n| match n {
            Node::Primitive(p) => match &p.shape {
                Shape::Disc(d) => Some((d.centre(), d.normal())),
                _ => None,
            },
            _ => None,
        })
        .collect();
    assert_eq!(
        discs,
        vec![(Vec3::ZERO, -Vec3::Z), (Vec3::new(0.0, 0.0, 2.0), Vec3::Z)]
    );
    assert!(
        matches!(&children(&s.world[2])[0], Node::Primitive(p) if matches!(p.shape, Shape::Hyperboloid(_)))
    );
    assert!(matches!(&s.world[0], Node::Aggregate(a) if a.kind == AggregateKind::List));
    let s = scene("name b sphere 1 0 0 0\nobject b\nhyperboloid 1 0 0 0 1 0 0 2 0.5");
    assert!(matches!(&s.world[1], Node::Primitive(p) if matches!(p.shape, Shape::Hyperboloid(_))));
    // A capped object is closed: no CSG advisory.
    assert!(warnings("difference cylinder 1 0 0 0 0 0 2 capped sphere 1 0 0 0 end").is_empty());
    assert_eq!(
        strict_error("hyperboloid 1 0 0 0 1 0 0 2 0.5"),
        "t.ray:1:1: hyperboloid is a glint extension, refused in strict mode"
    );
    assert_eq!(
        strict_error("cylinder 1 0 0 0 0 0 2 capped"),
        "t.ray:1:24: capped is a glint extension, refused in strict mode"
    );
    assert_eq!(
        strict_error("outfile \"a b.png\""),
        "t.ray:1:9: quoted file names are a glint extension, refused in strict mode"
    );
    assert_eq!(warnings("hyperboloid 1 0 0 0 1 0 0 2 2")[0], "t.ray:1:1: warning: degenerate hyperboloid dropped: radii 1, 1 and waist 2 need 0 < waist <= both end radii, and the ends must differ");
}

#[test]
fn soft_shadows_fog_and_depth_of_field_read_without_warnings() {
    let w = warnings(
        "light 1 extended 1 0 0 5 light 1 extended 1 0 0 6\n\
         light 1 area 0 0 0 1 0 0 2 0 1 0 2 light 1 area 0 0 0 1 0 0 2 0 1 0 2\n\
         atmosphere fog 1 1 1 1 1 1 atmosphere mist 1 1 1 1 1 1 0 1\n\
         aperture 0.1 sphere 1 0 0 0",
    );
    assert!(w.is_empty(), "{w:?}");
}
