"""Scenes built in Python: the same tree as their Rayshade files, rendered
to the same pixels; every mistake a clear ValueError or TypeError."""

import numpy as np
import pytest

import glint


def issue_example():
    s = glint.Scene()
    s.camera(eye=(0, -10, 4), look=(0, 0, 0), up=(0, 0, 1), fov=45, width=64, height=48)
    s.light("point", position=(5, -5, 8), color=(1, 1, 1))
    red = s.surface("red", ambient=(.1, 0, 0), diffuse=(.8, .1, .1),
                    specular=(.5, .5, .5), specpow=20)
    s.plane(red, point=(0, 0, -1), normal=(0, 0, 1))
    s.difference(s.box(red, (-1, -1, -1), (1, 1, 1)), s.sphere(red, 1.3, (0, 0, 0)))
    ball = s.define("ball", s.sphere(red, 0.1, (0, 0, 0)))
    s.instance(ball, translate=(1, 2, 0), rotate=((0, 0, 1), 30), scale=(1, 1, 2))
    return s


ISSUE_EXAMPLE_RAY = """
eyep 0 -10 4  lookp 0 0 0  up 0 0 1  fov 45  screen 64 48
light 1 1 1 point 5 -5 8
surface red ambient .1 0 0 diffuse .8 .1 .1 specular .5 .5 .5 specpow 20
plane red 0 0 -1 0 0 1
difference box red -1 -1 -1 1 1 1 sphere red 1.3 0 0 0 end
name ball sphere red 0.1 0 0 0
object ball scale 1 1 2 rotate 0 0 1 30 translate 1 2 0
"""


def every_kind():
    """One of each primitive, CSG operation, aggregate and light kind,
    nested instances with odd turns and uneven scales."""
    s = glint.Scene("every kind")
    s.camera(eye=(3, -12, 6), look=(0, 0, 0.5), up=(0, 0, 1), fov=50, vfov=40,
             width=56, height=40)
    s.background((0.1, 0.2, 0.3))
    s.ambient(0.3)
    s.light("point", position=(5, -5, 8), color=(0.6, 0.6, 0.5))
    s.light("directional", direction=(-1, -2, 3), color=0.3)
    s.light("spot", position=(0, -6, 6), at=(0, 0, 0), exponent=4, inner=20, outer=30,
            color=(0.5, 0.4, 0.3))
    s.light("extended", position=(-6, -2, 7), radius=0.5, color=0.2, shadows=False)
    s.light("area", corners=((-2, -8, 9), (2, -8, 9), (-2, -6, 9)), cells=(2, 3), color=0.4)
    matte = s.surface("matte", ambient=0.05, diffuse=(0.2, 0.6, 0.3))
    shiny = s.surface("shiny", ambient=(0.02, 0.02, 0.05), diffuse=0.3, specular=0.8,
                      specpow=40, reflect=0.4)
    glass = s.surface("glass", ambient=0, diffuse=0.05, specular=0.9, specpow=80,
                      transp=0.8, index=1.5, body=(0.9, 1, 0.9), extinct=0.5,
                      translucency=(0.2, (1, 0.5, 0.5), 10), shadows=False)
    s.plane(matte, (0, 0, -1), (0, 0, 1))
    s.sphere(shiny, 0.7, (-2, 0, 0))
    s.disc(matte, 0.8, (2, 2, -0.9), (0, 0.3, 1))
    s.cylinder(shiny, 0.3, (2, -1, -1), (2, -1, 1), capped=True)
    s.cone(glass, 0.6, (-1, 2, -1), 0.1, (-1, 2, 1))
    s.hyperboloid(shiny, 0.5, (1, 3, -1), 0.4, (1, 3, 1), 0.2)
    s.torus(matte, 0.6, 0.15, (0, -2, 0), (0.2, 0.3, 1))
    s.blob(shiny, 0.5, [(1.0, 0.6, (3, 0, 0)), (1.0, 0.6, (3.5, 0.3, 0.2))])
    s.triangle(matte, (-3, -3, -1), (-2, -3, -1), (-3, -2, 0))
    s.triangle(shiny, (-3, 3, -1), (-2, 3, -1), (-3, 4, 0),
               normals=((0, 0, 1), (0.2, 0, 1), (0, 0.2, 1)))
    s.triangle(None, (3, 3, -1), (4, 3, -1), (3, 4, 0),
               normals=((0, 0, 1), (0, 0, 1), (0, 0, 1)),
               uvs=((0, 0), (1, 0), (0, 1)))
    s.polygon(glass, [(0, 4, -1), (1, 4, -1), (1.5, 4.5, 0), (0.5, 5, 0.5), (-0.5, 4.5, 0)])
    s.union(s.sphere(matte, 0.4, (0, 0, 2)), s.box(shiny, (-0.3, -0.3, 1.7), (0.3, 0.3, 2.4)))
    s.intersect(s.sphere(None, 0.6, (0, 1, 0)), s.box(None, (-0.4, 0.6, -0.4), (0.4, 1.4, 0.4)),
                surface=glass)
    s.list(s.sphere(None, 0.2, (1, -3, 0)), s.sphere(shiny, 0.2, (1.5, -3, 0)), surface=matte)
    s.grid((2, 2, 1), s.sphere(None, 0.2, (-1, -3, 0)), s.sphere(None, 0.2, (-1.5, -3, 0)),
           surface=shiny)
    leg = s.define("leg", s.cylinder(None, 0.05, (0, 0, 0), (0, 0, 1)))
    stool = s.define("stool", s.list(
        s.disc(shiny, 0.4, (0, 0, 1), (0, 0, 1)),
        s.instance(leg, translate=(0.25, 0, 0)),
        s.instance(leg, transform=[("rotate", ((0, 0, 1), 120)), ("translate", (-0.12, 0.2, 0))]),
        s.instance(leg, transform=[("matrix", [[1, 0, 0, -0.12], [0, 1, 0, -0.2], [0, 0, 1, 0]])]),
    ))
    s.instance(stool, surface=glass, translate=(1.5, -0.5, -1),
               rotate=[((1, 0.2, 0), 17.5), ((0, 0, 1), -33)], scale=(1, 1.5, 0.75))
    s.instance(s.sphere(shiny, 0.3, (0, 0, 0)), translate=(-0.5, -1, 1.5), scale=(2, 1, 1))
    return s


EVERY_KIND_RAY = """
eyep 3 -12 6  lookp 0 0 0.5  up 0 0 1  fov 50 40  screen 56 40
background 0.1 0.2 0.3
light 0.3 ambient
light 0.6 0.6 0.5 point 5 -5 8
light 0.3 directional -1 -2 3
light 0.5 0.4 0.3 spot 0 -6 6  0 0 0  4 20 30
light 0.2 extended 0.5 -6 -2 7 noshadow
light 0.4 area -2 -8 9  2 -8 9 2  -2 -6 9 3
surface matte ambient 0.05 0.05 0.05 diffuse 0.2 0.6 0.3
surface shiny ambient 0.02 0.02 0.05 diffuse 0.3 0.3 0.3 specular 0.8 0.8 0.8
    specpow 40 reflect 0.4
surface glass ambient 0 0 0 diffuse 0.05 0.05 0.05 specular 0.9 0.9 0.9 specpow 80
    transp 0.8 index 1.5 body 0.9 1 0.9 extinct 0.5 translu 0.2 1 0.5 0.5 10 noshadow
plane matte 0 0 -1 0 0 1
sphere shiny 0.7 -2 0 0
disc matte 0.8 2 2 -0.9 0 0.3 1
cylinder shiny 0.3 2 -1 -1 2 -1 1 capped
cone glass 0.6 -1 2 -1 0.1 -1 2 1
hyperboloid shiny 0.5 1 3 -1 0.4 1 3 1 0.2
torus matte 0.6 0.15 0 -2 0 0.2 0.3 1
blob shiny 0.5 1.0 0.6 3 0 0  1.0 0.6 3.5 0.3 0.2
triangle matte -3 -3 -1 -2 -3 -1 -3 -2 0
triangle shiny -3 3 -1 0 0 1  -2 3 -1 0.2 0 1  -3 4 0 0 0.2 1
triangleuv 3 3 -1 0 0 1 0 0  4 3 -1 0 0 1 1 0  3 4 0 0 0 1 0 1
poly glass 0 4 -1 1 4 -1 1.5 4.5 0 0.5 5 0.5 -0.5 4.5 0
union sphere matte 0.4 0 0 2 box shiny -0.3 -0.3 1.7 0.3 0.3 2.4 end
intersect applysurf glass sphere 0.6 0 1 0 box -0.4 0.6 -0.4 0.4 1.4 0.4 end
list applysurf matte sphere 0.2 1 -3 0 sphere shiny 0.2 1.5 -3 0 end
grid 2 2 1 applysurf shiny sphere 0.2 -1 -3 0 sphere 0.2 -1.5 -3 0 end
name leg cylinder 0.05 0 0 0 0 0 1
name stool list
    disc shiny 0.4 0 0 1 0 0 1
    object leg translate 0.25 0 0
    object leg rotate 0 0 1 120 translate -0.12 0.2 0
    object leg transform 1 0 0 0 1 0 0 0 1 -0.12 -0.2 0
end
object glass stool scale 1 1.5 0.75 rotate 1 0.2 0 17.5 rotate 0 0 1 -33 translate 1.5 -0.5 -1
sphere shiny 0.3 0 0 0 scale 2 1 1 translate -0.5 -1 1.5
"""


def file_form(tmp_path, text, name="scene.ray"):
    path = tmp_path / name
    path.write_text(text)
    return glint.load(str(path))


@pytest.mark.parametrize("build, text", [
    (issue_example, ISSUE_EXAMPLE_RAY),
    (every_kind, EVERY_KIND_RAY),
])
def test_a_built_scene_is_its_file_form(tmp_path, build, text):
    built = build()
    read = file_form(tmp_path, text)
    assert built == read
    a = glint.render(built, threads=2)
    b = glint.render(read, threads=2)
    assert a.tobytes() == b.tobytes()
    assert a.std() > 0.01, "something was drawn"


def test_the_issue_example_holds_what_it_says():
    info = issue_example().info()
    # The CSG's operands and the definition's sphere are not in the world
    # by themselves: plane, CSG, instance.
    assert "1 definitions, 1 instances, 1 CSG operations" in info
    assert "4 total: 2 spheres" in info


def test_a_changed_scene_is_no_longer_its_file_form(tmp_path):
    built = issue_example()
    built.sphere(None, 0.5, (0, 0, 3))
    assert built != file_form(tmp_path, ISSUE_EXAMPLE_RAY)
    other = issue_example()
    other.light("point", position=(0, 0, 9))
    assert other != issue_example()


def test_keyword_transforms_apply_scale_then_rotate_then_translate():
    def scene(**kw):
        s = glint.Scene()
        s.camera(width=24, height=24)
        ball = s.define("b", s.box(None, (0, 0, 0), (1, 0.2, 0.2)))
        s.instance(ball, **kw)
        return s

    keywords = scene(translate=(1, 0, 0), rotate=((0, 0, 1), 90), scale=(2, 1, 1))
    explicit = scene(transform=[("scale", (2, 1, 1)), ("rotate", ((0, 0, 1), 90)),
                                ("translate", (1, 0, 0))])
    other_order = scene(transform=[("translate", (1, 0, 0)), ("rotate", ((0, 0, 1), 90)),
                                   ("scale", (2, 1, 1))])
    assert keywords == explicit
    assert keywords != other_order


def test_a_node_used_as_an_operand_leaves_the_world():
    s = glint.Scene()
    a = s.sphere(None, 1, (0, 0, 0))
    b = s.sphere(None, 1, (0.5, 0, 0))
    assert "2 total" in s.info()
    s.union(a, b)
    assert "1 CSG operations" in s.info()
    t = glint.Scene()
    t.union(t.sphere(None, 1, (0, 0, 0)), t.sphere(None, 1, (0.5, 0, 0)))
    assert s == t


def test_many_instances_from_a_loop():
    s = glint.Scene()
    s.camera(eye=(50, -150, 120), look=(50, 50, 0), width=40, height=30)
    ball = s.define("ball", s.sphere(None, 0.4, (0, 0, 0)))
    for i in range(100):
        for j in range(100):
            s.instance(ball, translate=(i, j, 0))
    assert "10000 instances" in s.info()
    img = glint.render(s, threads=2)
    assert img.std() > 0.01


@pytest.mark.parametrize("call, error, words", [
    (lambda s: s.sphere(None, 0, (0, 0, 0)), ValueError, "sphere: degenerate"),
    (lambda s: s.sphere(None, 1, (0, 0)), ValueError, "centre: expected 3 numbers"),
    (lambda s: s.sphere(None, 1, "abc"), TypeError, "centre"),
    (lambda s: s.sphere(None, float("nan"), (0, 0, 0)), ValueError, "radius"),
    (lambda s: s.box(None, (0, 0, 0), (1, 1, 0)), ValueError, "box: degenerate"),
    (lambda s: s.cone(None, -1, (0, 0, 0), 1, (0, 0, 1)), ValueError, "cone: degenerate"),
    (lambda s: s.polygon(None, [(0, 0, 0), (1, 0, 0)]), ValueError, "at least 3"),
    (lambda s: s.triangle(None, (0, 0, 0), (1, 0, 0), (2, 0, 0)), ValueError, "zero area"),
    (lambda s: s.union(s.sphere(None, 1, (0, 0, 0))), ValueError, "at least two"),
    (lambda s: s.union(s.sphere(None, 1, (0, 0, 0)), 3), TypeError, "argument 2"),
    (lambda s: s.list(), ValueError, "at least one"),
    (lambda s: s.grid((0, 1, 1), s.sphere(None, 1, (0, 0, 0))), ValueError, "resolution"),
    (lambda s: s.define("2x", s.sphere(None, 1, (0, 0, 0))), ValueError, "identifier"),
    (lambda s: s.instance(s.sphere(None, 1, (0, 0, 0)), scale=(1, 0, 1)), ValueError, "scale"),
    (lambda s: s.instance(s.sphere(None, 1, (0, 0, 0)), rotate=((0, 0, 0), 9)), ValueError,
     "zero axis"),
    (lambda s: s.instance(s.sphere(None, 1, (0, 0, 0)), translate=(1, 0, 0),
                          transform=[("scale", 2)]), TypeError, "not both"),
    (lambda s: s.instance(s.sphere(None, 1, (0, 0, 0)), transform=[("shear", 2)]), ValueError,
     "shear"),
    (lambda s: s.instance("ball"), TypeError, "glint.Object"),
    (lambda s: s.camera(eye=(0, 0, 0), look=(0, 0, 0)), ValueError, "same point"),
    (lambda s: s.camera(up=(0, 1, 0)), ValueError, "up"),
    (lambda s: s.camera(fov=190), ValueError, "fov"),
    (lambda s: s.camera(width=0), ValueError, "width"),
    (lambda s: s.light("laser", position=(0, 0, 0)), ValueError, "laser"),
    (lambda s: s.light("point"), TypeError, "position"),
    (lambda s: s.light("directional", direction=(0, 0, 0)), ValueError, "direction"),
    (lambda s: s.light("area", corners=((0, 0, 0), (1, 0, 0), (2, 0, 0))), ValueError,
     "parallel"),
    (lambda s: s.surface("x", transp=0.5, index=0), ValueError, "index"),
])
def test_mistakes_are_clear_errors(call, error, words):
    s = glint.Scene()
    with pytest.raises(error, match=words):
        call(s)


def test_handles_belong_to_their_scene():
    a, b = glint.Scene(), glint.Scene()
    red = a.surface("red", diffuse=1)
    node = a.sphere(red, 1, (0, 0, 0))
    ball = a.define("ball", a.sphere(None, 1, (0, 0, 0)))
    with pytest.raises(ValueError, match="another glint.Scene"):
        b.sphere(red, 1, (0, 0, 0))
    with pytest.raises(ValueError, match="another glint.Scene"):
        b.union(node, b.sphere(None, 1, (0, 0, 0)))
    with pytest.raises(ValueError, match="another glint.Scene"):
        b.instance(ball)


def test_an_nff_scene_is_not_built_on():
    s = glint.load("spd:tetra:1")
    with pytest.raises(ValueError, match="NFF"):
        s.sphere(None, 1, (0, 0, 0))


def test_a_loaded_rayshade_scene_can_grow(tmp_path):
    s = file_form(tmp_path, ISSUE_EXAMPLE_RAY)
    before = glint.render(s)
    s.sphere(None, 0.5, (0, 0, 2))
    after = glint.render(s)
    assert not np.array_equal(before, after)
