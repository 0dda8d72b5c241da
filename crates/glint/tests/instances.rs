//! Instances and CSG through the scene tree: every scheme against the list
//! on random rays through nested instances, instances against the same
//! geometry placed by hand, surfaces bound bottom-up, and CSG crossings
//! worked out by hand.

mod common;

use glam::{DAffine3, DVec3};
use glint::accel::{AccelKind, AccelOptions, Scratch};
use glint::geometry::SceneHit;
use glint::math::{Ray, Vec3};
use glint::scene::{
    Csg, CsgOp, Instance, Node, ObjectId, SceneBuilder, ShadingRules, Surface, Transform,
    TreeBuilder,
};
use glint::shapes::{AxisBox, Polygon, Shape, Sphere};
use glint::{PreparedScene, Scene};

fn sphere(c: Vec3, r: f32) -> Shape {
    Shape::Sphere(Sphere::new(c, r, false))
}

fn instance(object: ObjectId, m: DAffine3, surface: Option<u32>) -> Node {
    Node::Instance(Box::new(Instance {
        object,
        transform: Transform::from_matrix(m).unwrap(),
        surface,
        textures: Vec::new(),
    }))
}

/// A small cloud of spheres and triangles.
fn cluster(b: &mut TreeBuilder, n: u32, seed: u32) -> Node {
    let mut children = Vec::new();
    for i in 0..n {
        let (u, v) = glint::render::random_pair(seed as u64, i, 0, 0);
        let (w, z) = glint::render::random_pair(seed as u64, i, 1, 0);
        let c = Vec3::new(u * 4.0 - 2.0, v * 4.0 - 2.0, w * 4.0 - 2.0);
        if i % 3 == 0 {
            children.push(Node::primitive(
                Shape::Polygon(Polygon::new(vec![
                    c,
                    c + Vec3::new(0.6, 0.1, 0.0),
                    c + Vec3::new(0.0, 0.5, 0.3 * z),
                ])),
                None,
            ));
        } else {
            children.push(Node::primitive(sphere(c, 0.1 + 0.3 * z), None));
        }
    }
    let _ = b;
    Node::list(children)
}

/// Three levels: a cluster, a ring of four transformed clusters, and the
/// world holding three rotated and scaled rings plus loose spheres.
fn nested_scene() -> Scene {
    let mut b = TreeBuilder::new("nested");
    b.rules(ShadingRules::Rayshade);
    let red = b.surface(Surface {
        diffuse: Vec3::X,
        ..Surface::fresh()
    });
    let leaf = cluster(&mut b, 40, 7);
    let leaf = b.define(Some("cluster"), leaf);
    let ring: Vec<Node> = (0..4)
        .map(|k| {
            let m = DAffine3::from_rotation_z(k as f64 * 1.3)
                * DAffine3::from_translation(DVec3::new(6.0, 0.0, 0.0))
                * DAffine3::from_scale(DVec3::new(1.0, 0.5 + 0.25 * k as f64, 1.0));
            instance(leaf, m, if k == 1 { Some(red) } else { None })
        })
        .collect();
    let ring = b.define(Some("ring"), Node::list(ring));
    for k in 0..3 {
        let m = DAffine3::from_translation(DVec3::new(0.0, 0.0, k as f64 * 5.0 - 5.0))
            * DAffine3::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 0.4 * k as f64)
            * DAffine3::from_scale(DVec3::splat(0.7 + 0.2 * k as f64));
        b.add(instance(ring, m, None));
    }
    b.add(Node::primitive(sphere(Vec3::new(0.0, 0.0, 0.0), 1.5), None));
    b.finish()
}

fn rays(n: u32) -> Vec<Ray> {
    (0..n)
        .map(|i| {
            let (u, v) = glint::render::random_pair(3, i, 0, 0);
            let (w, z) = glint::render::random_pair(3, i, 1, 0);
            let origin = Vec3::new(u * 30.0 - 15.0, v * 30.0 - 15.0, 20.0 * (w - 0.5));
            let target = Vec3::new(z * 10.0 - 5.0, (u + w) * 5.0 - 5.0, (v - 0.5) * 12.0);
            Ray::new(origin, target - origin)
        })
        .collect()
}

fn nearest(p: &PreparedScene, ray: &Ray, s: &mut Scratch) -> Option<SceneHit> {
    p.root().nearest(ray, f32::INFINITY, s)
}

#[test]
fn every_scheme_agrees_with_the_list_through_three_levels_of_instances() {
    let scene = nested_scene();
    let counts = scene.tree_counts();
    // 40 primitives stored once; 4 + 3 instances.
    assert_eq!((counts.primitives.total, counts.instances), (41, 7));
    let list = PreparedScene::from_scene(
        &scene,
        AccelKind::List,
        glint::CompileOptions::default(),
        &AccelOptions::default(),
    )
    .unwrap();
    assert_eq!(list.compiled.objects, 3);
    let rays = rays(4000);
    let mut hits = 0;
    for kind in [AccelKind::Bvh, AccelKind::Grid, AccelKind::Slabs] {
        let p = PreparedScene::from_scene(
            &scene,
            kind,
            glint::CompileOptions::default(),
            &AccelOptions::default(),
        )
        .unwrap();
        let (mut s, mut t) = (Scratch::new(), Scratch::new());
        for (i, ray) in rays.iter().enumerate() {
            let want = nearest(&list, ray, &mut s);
            let got = nearest(&p, ray, &mut t);
            match (want, got) {
                (None, None) => {}
                (Some(a), Some(b)) => {
                    assert!(
                        (a.hit.t - b.hit.t).abs() <= 1e-4 * a.hit.t.max(1.0),
                        "{kind} ray {i}"
                    );
                    let sa = list.root().geometry.surface(&a, ray);
                    let sb = p.root().geometry.surface(&b, ray);
                    assert_eq!(sa.surface, sb.surface, "{kind} ray {i}");
                    assert!((sa.point - sb.point).length() < 1e-3, "{kind} ray {i}");
                    hits += 1;
                }
                _ => panic!("{kind} ray {i}: list {want:?}, scheme {got:?}"),
            }
            let blocked = p.root().blocker(ray, 12.0, &mut t).is_some();
            let want_blocked = want.is_some_and(|h| h.hit.t < 12.0);
            assert_eq!(blocked, want_blocked, "{kind} ray {i} shadow");
        }
    }
    assert!(hits > 3000, "the rays should hit often: {hits}");
}

#[test]
fn an_instance_hits_where_the_same_geometry_placed_by_hand_does() {
    // Translations and uniform scales map spheres to spheres exactly.
    let place =
        |c: DVec3, s: f64| DAffine3::from_translation(c) * DAffine3::from_scale(DVec3::splat(s));
    let placements = [
        place(DVec3::new(3.0, 0.0, 0.0), 2.0),
        place(DVec3::new(-4.0, 1.0, 2.0), 0.5),
        place(DVec3::new(0.0, -5.0, -1.0), 1.25),
    ];
    let balls = [
        (Vec3::new(0.0, 0.0, 0.0), 1.0),
        (Vec3::new(0.5, 1.0, 0.0), 0.4),
    ];
    let mut a = TreeBuilder::new("instanced");
    let object = a.define(
        None,
        Node::list(
            balls
                .iter()
                .map(|&(c, r)| Node::primitive(sphere(c, r), None))
                .collect(),
        ),
    );
    let mut b = TreeBuilder::new("by hand");
    for m in placements {
        a.add(instance(object, m, None));
        for &(c, r) in &balls {
            let p = m.transform_point3(DVec3::new(c.x as f64, c.y as f64, c.z as f64));
            let s = m.matrix3.x_axis.length();
            let c = Vec3::new(p.x as f32, p.y as f32, p.z as f32);
            b.add(Node::primitive(sphere(c, r * s as f32), None));
        }
    }
    let (a, b) = (a.finish(), b.finish());
    let pa = PreparedScene::with_defaults(a).unwrap();
    let pb = PreparedScene::with_defaults(b).unwrap();
    let mut s = Scratch::new();
    let mut hits = 0;
    for (i, ray) in rays(3000).iter().enumerate() {
        let (ha, hb) = (nearest(&pa, ray, &mut s), nearest(&pb, ray, &mut s));
        assert_eq!(ha.is_some(), hb.is_some(), "ray {i}");
        if let (Some(ha), Some(hb)) = (ha, hb) {
            assert!(
                (ha.hit.t - hb.hit.t).abs() < 1e-4 * ha.hit.t,
                "ray {i}: {} vs {}",
                ha.hit.t,
                hb.hit.t
            );
            let na = pa.root().geometry.surface(&ha, ray).geometric_normal;
            let nb = pb.root().geometry.surface(&hb, ray).geometric_normal;
            assert!((na - nb).length() < 1e-3, "ray {i}: {na} vs {nb}");
            assert!((na.length() - 1.0).abs() < 1e-5);
            hits += 1;
        }
    }
    assert!(hits > 100, "{hits}");
}

#[test]
fn surfaces_bind_from_the_primitive_outwards() {
    let mut b = TreeBuilder::new("binding");
    b.rules(ShadingRules::Rayshade);
    let (own, held, outer) = (
        b.surface(Surface::fresh()),
        b.surface(Surface::fresh()),
        b.surface(Surface::fresh()),
    );
    // An object of one bound and one unbound sphere, in a list that binds
    // `held`; instanced with `outer`.
    let object = b.define(
        None,
        Node::list(vec![
            Node::primitive(sphere(Vec3::new(-2.0, 0.0, 0.0), 1.0), own),
            Node::primitive(sphere(Vec3::new(2.0, 0.0, 0.0), 1.0), None),
        ]),
    );
    b.add(instance(object, DAffine3::IDENTITY, Some(outer)));
    let inner = b.define(None, Node::primitive(sphere(Vec3::ZERO, 1.0), None));
    let mut list = Node::list(vec![instance(
        inner,
        DAffine3::from_translation(DVec3::new(0.0, 0.0, 5.0)),
        None,
    )]);
    list.set_surface(Some(held));
    b.add(list);
    b.add(Node::primitive(
        sphere(Vec3::new(0.0, 0.0, -5.0), 1.0),
        None,
    ));
    let p = PreparedScene::with_defaults(b.finish()).unwrap();
    let mut s = Scratch::new();
    let look = |from: Vec3, at: Vec3| {
        let ray = Ray::new(from, at - from);
        let mut s2 = Scratch::new();
        let h = p.root().nearest(&ray, f32::INFINITY, &mut s2).unwrap();
        p.root().geometry.surface(&h, &ray).surface
    };
    let _ = &mut s;
    let look_down = |x: f32, z: f32| look(Vec3::new(x, 10.0, z), Vec3::new(x, 0.0, z));
    assert_eq!(look_down(-2.0, 0.0), Some(own));
    assert_eq!(look_down(2.0, 0.0), Some(outer));
    assert_eq!(look_down(0.0, 5.0), Some(held));
    assert_eq!(look_down(0.0, -5.0), None);
}

/// A CSG scene of one operation on nodes `a` and `b`.
fn csg(op: CsgOp, a: Node, b: Node) -> PreparedScene {
    let mut t = TreeBuilder::new("csg");
    t.add(Node::Csg(Box::new(Csg {
        op,
        operands: [a, b],
        surface: None,
    })));
    PreparedScene::with_defaults(t.finish()).unwrap()
}

fn hit_along(p: &PreparedScene, from: Vec3, dir: Vec3) -> Option<(f32, Vec3, Option<bool>)> {
    let ray = Ray::new(from, dir);
    let mut s = Scratch::new();
    let h = p.root().nearest(&ray, f32::INFINITY, &mut s)?;
    let sp = p.root().geometry.surface(&h, &ray);
    Some((h.hit.t, sp.geometric_normal, sp.csg_entering))
}

fn close(a: f32, b: f32) -> bool {
    (a - b).abs() < 1e-4
}

#[test]
fn difference_shows_the_cut_face_with_the_entering_flag() {
    let ball = Node::primitive(sphere(Vec3::ZERO, 1.0), None);
    let half = Node::primitive(
        Shape::AxisBox(AxisBox::new(Vec3::new(0.0, -2.0, -2.0), Vec3::new(2.0, 2.0, 2.0)).unwrap()),
        None,
    );
    let p = csg(CsgOp::Difference, ball, half);
    // From −x: the sphere's own surface.
    let (t, n, e) = hit_along(&p, Vec3::new(-5.0, 0.0, 0.0), Vec3::X).unwrap();
    assert!(close(t, 4.0) && (n - -Vec3::X).length() < 1e-5 && e == Some(true));
    // From +x: through the removed half to the cut face at x = 0, whose
    // box normal points −x (away from the ray) but which the ray enters.
    let (t, n, e) = hit_along(&p, Vec3::new(5.0, 0.0, 0.0), -Vec3::X).unwrap();
    assert!(close(t, 5.0), "{t}");
    assert!(
        (n - -Vec3::X).length() < 1e-5 && e == Some(true),
        "{n} {e:?}"
    );
    // Past the sphere's side in the removed half: nothing.
    assert!(hit_along(&p, Vec3::new(0.5, 5.0, 0.0), -Vec3::Y).is_none());
    // From inside the remaining half, towards the cut: leaving there.
    let (t, _, e) = hit_along(&p, Vec3::new(-0.5, 0.0, 0.0), Vec3::X).unwrap();
    assert!(close(t, 0.5) && e == Some(false), "{t} {e:?}");
}

#[test]
fn union_hides_inner_surfaces_and_intersection_keeps_the_lens() {
    let a = || Node::primitive(sphere(Vec3::new(-0.5, 0.0, 0.0), 1.0), None);
    let b = || Node::primitive(sphere(Vec3::new(0.5, 0.0, 0.0), 1.0), None);
    let union = csg(CsgOp::Union, a(), b());
    // From inside A only (x = −1), heading +x: A's far side at x = 0.5 is
    // inside B, so the first surface is B's far side at x = 1.5.
    let (t, _, e) = hit_along(&union, Vec3::new(-1.0, 0.0, 0.0), Vec3::X).unwrap();
    assert!(close(t, 2.5) && e == Some(false), "{t}");
    let (t, _, _) = hit_along(&union, Vec3::new(-5.0, 0.0, 0.0), Vec3::X).unwrap();
    assert!(close(t, 3.5), "{t}");
    let lens = csg(CsgOp::Intersection, a(), b());
    // The lens spans x from −0.5 to 0.5.
    let (t, _, e) = hit_along(&lens, Vec3::new(-5.0, 0.0, 0.0), Vec3::X).unwrap();
    assert!(close(t, 4.5) && e == Some(true), "{t}");
    let (t, _, _) = hit_along(&lens, Vec3::new(5.0, 0.0, 0.0), -Vec3::X).unwrap();
    assert!(close(t, 4.5), "{t}");
    // Above the lens (|y| > sqrt(0.75) at x = 0): nothing.
    assert!(hit_along(&lens, Vec3::new(0.0, 0.9, -5.0), Vec3::Z).is_none());
}

/// Nine small balls along the x axis, at x = −1.6, −1.2, …, 1.6.
fn beads() -> Node {
    Node::list(
        (0..9)
            .map(|i| {
                let x = -1.6 + 0.4 * i as f32;
                Node::primitive(sphere(Vec3::new(x, 0.0, 0.0), 0.1), None)
            })
            .collect(),
    )
}

/// The crossings a CSG walk asks its operands for, and the hit it finds,
/// for a ray from x = −5 along +x.
fn crossings_along_x(p: &PreparedScene) -> (u64, f32) {
    let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
    let mut s = Scratch::new();
    let h = p.root().nearest(&ray, f32::INFINITY, &mut s).unwrap();
    (s.counters.csg_crossings, h.hit.t)
}

#[test]
fn csg_walks_skip_crossings_that_cannot_be_surfaces() {
    // Beads ∩ a ball around the last bead: outside the ball, no bead's
    // crossing can be a surface, so the beads are asked again from where
    // the ray enters the ball (x = 1.35), not bead by bead. Four queries,
    // as in Rayshade: the beads (x = −1.7), the ball (1.35), the beads past
    // it (1.5, entering the last bead), the ball past that (leaving, 1.85).
    let ball = Node::primitive(sphere(Vec3::new(1.6, 0.0, 0.0), 0.25), None);
    let (n, t) = crossings_along_x(&csg(CsgOp::Intersection, beads(), ball));
    assert!(close(t, 6.5), "{t}");
    assert_eq!(n, 4, "stepping bead by bead would ask 19 times");
    // Beads − a box over all but the last: inside the box no bead's
    // crossing is a surface, so the beads are asked again from where the
    // ray leaves it (x = 1.4). Five queries: the beads (−1.7), the box
    // (entering at −3), the box past the first bead (leaving at 1.4), the
    // beads past that (1.5), the box past that (none).
    let cover = Node::primitive(
        Shape::AxisBox(
            AxisBox::new(Vec3::new(-3.0, -1.0, -1.0), Vec3::new(1.4, 1.0, 1.0)).unwrap(),
        ),
        None,
    );
    let (n, t) = crossings_along_x(&csg(CsgOp::Difference, beads(), cover));
    assert!(close(t, 6.5), "{t}");
    assert_eq!(n, 5, "stepping bead by bead would ask 20 times");
}

#[test]
fn csg_operands_may_be_instances_and_other_csg_operations() {
    let mut t = TreeBuilder::new("nested csg");
    let unit = t.define(None, Node::primitive(sphere(Vec3::ZERO, 1.0), None));
    // (ball scaled by 2) − (unit ball), then ∪ a ball at x = 4.
    let shell = Node::Csg(Box::new(Csg {
        op: CsgOp::Difference,
        operands: [
            instance(unit, DAffine3::from_scale(DVec3::splat(2.0)), None),
            instance(unit, DAffine3::IDENTITY, None),
        ],
        surface: None,
    }));
    t.add(Node::Csg(Box::new(Csg {
        op: CsgOp::Union,
        operands: [
            shell,
            Node::primitive(sphere(Vec3::new(4.0, 0.0, 0.0), 1.0), None),
        ],
        surface: None,
    })));
    let p = PreparedScene::with_defaults(t.finish()).unwrap();
    // From the centre (inside the hollow): the inner wall at 1, entering
    // the shell's solid.
    let (t1, _, e) = hit_along(&p, Vec3::ZERO, Vec3::Y).unwrap();
    assert!(close(t1, 1.0) && e == Some(true), "{t1} {e:?}");
    // From −x outside: the outer wall at distance 3.
    let (t2, n, _) = hit_along(&p, Vec3::new(-5.0, 0.0, 0.0), Vec3::X).unwrap();
    assert!(close(t2, 3.0) && (n - -Vec3::X).length() < 1e-4, "{t2} {n}");
    // From the far right: the separate ball.
    let (t3, _, _) = hit_along(&p, Vec3::new(10.0, 0.0, 0.0), -Vec3::X).unwrap();
    assert!(close(t3, 5.0), "{t3}");
    assert_eq!(p.counts.csg, 2);
}

#[test]
fn an_object_that_contains_itself_is_refused() {
    let mut scene = Scene::default();
    scene.objects.push(glint::scene::ObjectDef {
        name: Some("loop".into()),
        root: instance(ObjectId(0), DAffine3::IDENTITY, None),
    });
    scene
        .world
        .push(instance(ObjectId(0), DAffine3::IDENTITY, None));
    let err = PreparedScene::with_defaults(scene)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("'loop' contains itself"), "{err}");
}
