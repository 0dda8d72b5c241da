"""glint from Python gives the command line's images, statistics and
errors, and lets other Python threads run while it renders."""

import json
import sys
import threading
import time

import numpy as np
import pytest

import glint
from conftest import read_ppm


@pytest.mark.parametrize(
    "scene, options",
    [
        ("spd:tetra", ["--spd"]),
        ("spd:balls", ["--spd"]),
        ("spd:gears", ["--spd", "--accel", "grid", "--shadow-cache", "voxel"]),
        ("spd:teapot", ["--two-sided", "--samples", "4", "--seed", "3"]),
        ("glint:showcase", ["--contrast", "0.1,0.1,0.1", "--filter", "gauss:1.5"]),
        ("glint:showcase", ["--contrast", "off", "--samples", "4", "--no-jitter"]),
        ("glint:showcase", ["--rayshade-sampling", "--samples", "4"]),
        ("glint:showcase", ["--aperture", "0.2", "--focal-distance", "9"]),
    ],
)
def test_images_are_the_command_lines(cli, tmp_path, scene, options):
    out = tmp_path / "cli.ppm"
    cli("render", scene, *options, "--width", 48, "--height", 40, "-q", "-o", out)
    width, height, pixels = read_ppm(out)
    kwargs = {"width": 48, "height": 40}
    args = iter(options)
    for flag in args:
        name = flag[2:].replace("-", "_")
        if name == "no_jitter":
            kwargs["jitter"] = False
            continue
        flags = ("spd", "two_sided", "rayshade_sampling")
        kwargs[name] = True if name in flags else next(args)
    for key in ("samples", "seed"):
        if key in kwargs:
            kwargs[key] = int(kwargs[key])
    for key in ("aperture", "focal_distance"):
        if key in kwargs:
            kwargs[key] = float(kwargs[key])
    if kwargs.get("contrast", "off") != "off":
        kwargs["contrast"] = tuple(float(c) for c in kwargs["contrast"].split(","))
    img = glint.render(scene, **kwargs)
    assert img.shape == (height, width, 3) and img.dtype == np.float32
    assert glint.to_uint8(img).tobytes() == pixels
    # Something was drawn: not a flat image.
    assert len(set(pixels)) > 10


def test_stats_are_the_command_lines(cli, tmp_path):
    out = tmp_path / "stats.json"
    cli("render", "spd:tetra", "--spd", "--width", 32, "--height", 32, "-q",
        "-o", tmp_path / "x.ppm", "--stats-json", out)
    want = json.loads(out.read_text())
    img, stats = glint.render("spd:tetra", spd=True, width=32, height=32, stats=True)
    assert img.shape == (32, 32, 3)
    for key in ("rays", "tests", "hits", "primitives", "settings", "bvh"):
        assert stats[key] == want[key], key
    assert stats["width"] == 32 and stats["time_s"]["trace"] > 0


def test_a_window_is_that_part_of_the_image():
    full = glint.render("spd:balls", width=40, height=30, spd=True)
    part = glint.render("spd:balls", width=40, height=30, spd=True, window=(8, 4, 33, 20))
    assert part.shape == (16, 25, 3)
    assert np.array_equal(part, full[4:20, 8:33])


def test_images_are_the_same_for_any_thread_count():
    one = glint.render("spd:mount", width=32, height=32, threads=1)
    two = glint.render("spd:mount", width=32, height=32, threads=2)
    assert np.array_equal(one, two)


def test_progress_is_told_every_tile():
    seen = []
    glint.render("spd:tetra", width=64, height=64, progress=lambda d, t: seen.append((d, t)))
    total = seen[0][1]
    assert total == 16  # 16 × 16 pixel tiles
    assert seen[0] == (0, total) and seen[-1] == (total, total)
    # One call a tile, in order, whichever thread finished it.
    assert [d for d, _ in seen] == list(range(total + 1))


def test_an_exception_in_progress_is_raised():
    def fail(done, total):
        raise KeyError("stop")

    with pytest.raises(KeyError):
        glint.render("spd:tetra", width=16, height=16, progress=fail)


def test_other_threads_run_while_it_renders():
    # This thread counts while another renders; the renderer reads the
    # count just before and just after the render. Holding the GIL through
    # the render would leave this thread one switch interval (1 ms here)
    # of counting, at the call's edge; released, it counts throughout.
    scene = glint.load("spd:balls")
    old_interval = sys.getswitchinterval()
    sys.setswitchinterval(0.001)
    try:
        per_ms = spins_per_ms()
        state = {"spins": 0}

        def work():
            before = state["spins"]
            state["img"] = glint.render(scene, width=240, height=240)
            state["during"] = state["spins"] - before

        worker = threading.Thread(target=work)
        worker.start()
        while worker.is_alive():
            state["spins"] += 1
        worker.join()
    finally:
        sys.setswitchinterval(old_interval)
    assert state["img"].shape == (240, 240, 3)
    assert state["during"] > 20 * per_ms, (state["during"], per_ms)


def spins_per_ms():
    """How far the counting loop gets in a millisecond on this machine."""
    state, start = {"spins": 0}, time.perf_counter()
    while time.perf_counter() - start < 0.05:
        state["spins"] += 1
    return state["spins"] / 50


def test_a_malformed_scene_is_a_scene_error_with_its_place(cli, tmp_path):
    bad = tmp_path / "bad.nff"
    bad.write_text("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 8 8\ns 0 0 zero 1\n")
    want = cli("render", bad, "-o", tmp_path / "x.ppm", check=False)
    assert want.returncode == 2
    with pytest.raises(glint.SceneError) as caught:
        glint.render(str(bad))
    e = caught.value
    assert (e.file, e.line, e.column) == (str(bad), 8, 7)
    assert str(e) in want.stderr
    assert isinstance(e, ValueError)
    with pytest.raises(glint.SceneError):
        glint.load(bad)


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as caught:
        glint.render(str(tmp_path / "nowhere.nff"))
    assert "nowhere.nff" in str(caught.value)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"accel": "octree"}, "accel"),
        ({"width": 0}, "width"),
        ({"samples": 5000}, "samples"),
        ({"shadow_cache": "voxel"}, "shadow_cache"),
        ({"grid_res": 0, "accel": "grid"}, "grid_res"),
        ({"grid_res": 8}, "grid_res"),
        ({"polygons": "fan"}, "polygons"),
        ({"window": (0, 0, 99, 4), "width": 8, "height": 8}, "window"),
        ({"contrast": "on"}, "contrast"),
        ({"contrast": (1, 2)}, "contrast"),
        ({"contrast": -1}, "contrast"),
        ({"filter": "tent"}, "filter"),
        ({"filter": ("gauss", 0)}, "filter"),
        ({"aperture": -1.0}, "aperture"),
        ({"focal_distance": float("nan")}, "focal_distance"),
    ],
)
def test_bad_values_are_value_errors_naming_the_option(kwargs, name):
    with pytest.raises(ValueError, match=name):
        glint.render("spd:tetra", **kwargs)


@pytest.mark.parametrize(
    "kwargs, name",
    [({"width": "wide"}, "width"), ({"progress": 3}, "progress"), ({"grid_res": "x"}, "grid_res")],
)
def test_bad_types_are_type_errors_naming_the_option(kwargs, name):
    with pytest.raises(TypeError, match=name):
        glint.render("spd:tetra", **kwargs)


def test_a_loaded_scene_describes_itself_as_glint_info_does(cli):
    scene = glint.load("spd:gears")
    assert scene.info() == cli("info", "spd:gears").stdout
    assert scene.name == "spd:gears" and scene.resolution == (512, 512)
    # Rendered twice from the one reading, the same image as from its name.
    a = glint.render(scene, width=24, height=24)
    assert np.array_equal(a, glint.render(scene, width=24, height=24))
    assert np.array_equal(a, glint.render("spd:gears", width=24, height=24))


def test_to_uint8_rounds_and_clamps_as_the_writers_do():
    img = np.array([[[-1.0, 0.0, 0.5], [1.0 / 255 * 0.49, 0.999, 7.0]]], dtype=np.float32)
    assert glint.to_uint8(img).tolist() == [[[0, 0, 128], [0, 255, 255]]]
    assert glint.to_uint8(img.astype(np.float64)).dtype == np.uint8


@pytest.mark.parametrize("ext, extra", [
    ("png", []), ("ppm", []), ("pgm", []), ("pfm", []), ("exr", []), ("rle", []),
    ("png", ["--bit-depth", "16"]), ("png", ["--grey"]),
])
def test_written_images_are_the_command_lines_bytes(cli, tmp_path, ext, extra):
    options = dict(width=40, height=30, spd=True)
    ours, theirs = tmp_path / f"py.{ext}", tmp_path / f"cli.{ext}"
    image = glint.render("spd:gears", **options)
    keywords = {}
    if "--bit-depth" in extra:
        keywords["bit_depth"] = 16
    if "--grey" in extra:
        keywords["grey"] = True
    glint.write_image(str(ours), image, **keywords)
    cli("render", "spd:gears", "--spd", "--width", "40", "--height", "30", "-q", *extra,
        "-o", theirs)
    assert ours.read_bytes() == theirs.read_bytes()
    back = glint.read_image(str(ours))
    assert back.shape == (30, 40, 3) and back.dtype == np.float32
    if ext in ("pfm", "exr"):
        assert np.array_equal(back, image), "float formats keep the values"


def test_write_image_refuses_what_is_not_an_image(tmp_path):
    with pytest.raises(ValueError, match="height x width x 3"):
        glint.write_image(str(tmp_path / "x.png"), np.zeros((4, 4)))
    with pytest.raises(ValueError, match="bit_depth"):
        glint.write_image(str(tmp_path / "x.png"), np.zeros((4, 4, 3)), bit_depth=12)
    with pytest.raises(ValueError):
        glint.write_image(str(tmp_path / "x.gif"), np.zeros((4, 4, 3)))
    assert list(tmp_path.iterdir()) == []


def test_a_prepared_scene_renders_what_render_renders():
    options = dict(spd=True, width=48, height=36, samples=2)
    prepared = glint.prepare("spd:gears", **options)
    assert prepared.resolution == (48, 36)
    whole = glint.render("spd:gears", **options)
    assert np.array_equal(prepared.render(), whole)
    part = prepared.render(window=(5, 7, 30, 20))
    assert np.array_equal(part, glint.render("spd:gears", window=(5, 7, 30, 20), **options))
    assert np.array_equal(part, whole[7:20, 5:30])
    image, stats = prepared.render(stats=True)
    assert np.array_equal(image, whole)
    again = glint.render("spd:gears", stats=True, **options)[1]
    for key in ("rays", "tests", "hits", "primitives"):
        assert stats[key] == again[key], key
    with pytest.raises(TypeError, match="progress"):
        prepared.render(progress=3)
    with pytest.raises(TypeError):
        glint.prepare("spd:gears", window=(0, 0, 1, 1))


@pytest.mark.parametrize("mode", ["no-shadows", "quick", "hidden-line", "wireframe"])
def test_render_modes_are_the_command_lines(cli, tmp_path, mode):
    ours = glint.render("spd:gears:1", mode=mode, width=48, height=40)
    path = tmp_path / "cli.ppm"
    cli("render", "spd:gears:1", "--mode", mode, "--width", "48", "--height", "40", "-q",
        "-o", path)
    _, _, pixels = read_ppm(path)
    assert glint.to_uint8(ours).tobytes() == pixels
    assert not np.array_equal(ours, glint.render("spd:gears:1", width=48, height=40))
    with pytest.raises(ValueError, match="mode"):
        glint.render("spd:tetra", mode="sketchy")


@pytest.mark.parametrize("kwargs, args", [
    (dict(camera="4,3,6:0,0,0:0,0,1:30"), ["--camera", "4,3,6:0,0,0:0,0,1:30"]),
    (dict(eye="left", eye_separation=0.5), ["--eye", "left", "--eye-separation", "0.5"]),
    (dict(eye="right", eye_separation=0.5, camera="4,3,6:0,0,0"),
     ["--eye", "right", "--eye-separation", "0.5", "--camera", "4,3,6:0,0,0"]),
])
def test_views_are_the_command_lines(cli, tmp_path, kwargs, args):
    ours = glint.render("spd:tetra:2", width=40, height=30, **kwargs)
    path = tmp_path / "cli.ppm"
    cli("render", "spd:tetra:2", "--width", "40", "--height", "30", "-q", *args, "-o", path)
    _, _, pixels = read_ppm(path)
    assert glint.to_uint8(ours).tobytes() == pixels
    assert not np.array_equal(ours, glint.render("spd:tetra:2", width=40, height=30))


@pytest.mark.parametrize("kwargs, words", [
    (dict(camera="1,2"), "camera"),
    (dict(eye="up", eye_separation=1), "eye"),
    (dict(eye="left"), "eye separation"),
    (dict(eye_separation=1.0), "eye_separation"),
    (dict(eye="left", eye_separation=-1.0), "eye_separation"),
])
def test_bad_views_are_value_errors(kwargs, words):
    with pytest.raises(ValueError, match=words):
        glint.render("spd:tetra:1", width=8, height=8, **kwargs)
