"""Scenes saved as text and pickled: read back, they are the same scene
and render the same pixels."""

import pickle
import warnings

import numpy as np
import pytest

import glint
from test_build import every_kind, issue_example


def loaded(path):
    with warnings.catch_warnings():
        # Reading a saved scene warns of nothing.
        warnings.simplefilter("error")
        return glint.load(str(path))


@pytest.mark.parametrize("build", [issue_example, every_kind])
def test_a_saved_scene_reads_back_equal_and_renders_the_same(tmp_path, build):
    built = build()
    path = tmp_path / "x.ray"
    built.save(str(path))
    read = loaded(path)
    assert read == built, "the saved scene reads back as a different tree"
    a = glint.render(built, threads=2)
    b = glint.render(read, threads=2)
    assert a.tobytes() == b.tobytes()
    # The text saved is the text to_rayshade gives.
    assert path.read_text() == built.to_rayshade()


def test_the_issue_line_saves_and_renders_the_same(tmp_path):
    s = issue_example()
    img = glint.render(s)
    s.save(str(tmp_path / "x.ray"))
    same = glint.render(glint.load(str(tmp_path / "x.ray")))
    assert np.array_equal(img, same)


@pytest.mark.parametrize("build", [issue_example, every_kind])
def test_a_pickled_scene_is_the_same_scene(build):
    built = build()
    back = pickle.loads(pickle.dumps(built))
    assert back == built
    assert back.name == built.name
    assert glint.render(back).tobytes() == glint.render(built).tobytes()


def test_an_nff_scene_pickles_and_saves_as_nff(tmp_path):
    s = glint.load("spd:tetra:1")
    back = pickle.loads(pickle.dumps(s))
    assert back == s
    assert glint.render(back, spd=True).tobytes() == glint.render(s, spd=True).tobytes()
    s.save(str(tmp_path / "t.nff"))
    assert glint.load(str(tmp_path / "t.nff")) == s


def test_a_scene_is_saved_only_in_its_own_language(tmp_path):
    with pytest.raises(ValueError, match=r"an NFF scene is saved as \.nff"):
        glint.load("spd:tetra:1").save(str(tmp_path / "t.ray"))
    with pytest.raises(ValueError, match=r"a Rayshade scene is saved as \.ray"):
        issue_example().save(str(tmp_path / "t.nff"))
    with pytest.raises(ValueError, match=r"\.ray \(Rayshade\) or \.nff"):
        issue_example().save(str(tmp_path / "t.obj"))
    assert list(tmp_path.iterdir()) == [], "nothing is written when refused"


def test_a_directory_that_does_not_exist_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        issue_example().save(str(tmp_path / "missing" / "x.ray"))


def test_a_heightfield_is_saved_beside_the_scene_but_not_pickled(tmp_path):
    s = glint.Scene()
    s.camera(eye=(0.5, -3, 3), look=(0.5, 0.5, 0), up=(0, 0, 1), width=32, height=24)
    heights = np.array([0, 0.2, 0, 0.1, 0.5, 0.1, 0, 0.3, 0], dtype="<f4")
    source = tmp_path / "in.hf"
    source.write_bytes(np.int32(3).astype("<i4").tobytes() + heights.tobytes())
    s.heightfield(None, str(source))
    s.save(str(tmp_path / "hf.ray"))
    assert (tmp_path / "hf-0.hf").exists()
    read = glint.load(str(tmp_path / "hf.ray"))
    assert read == s
    with pytest.raises(TypeError, match="heightfield"):
        pickle.dumps(s)


def test_fog_mist_and_render_options_are_kept_saved_and_rendered(tmp_path):
    s = issue_example()
    plain, before = glint.render(s, stats=True)
    s.fog((0.5, 0.6, 0.7), (4, 4, 4))
    s.mist((1, 1, 1), (9, 9, 9), zero=0.5, scale=2)
    s.options(sample=2, jitter=False, contrast=(0.1, 0.1, 0.1), filter="gauss",
              filter_width=1.2, maxdepth=3)
    foggy, after = glint.render(s, stats=True)
    assert not np.array_equal(foggy, plain)
    assert after["settings"]["samples"] == 4 and after["settings"]["max_depth"] == 4
    text = s.to_rayshade()
    for words in ("fog 0.5 0.6 0.7", "mist", "sample 2 nojitter", "filter gauss 1.2",
                  "contrast 0.1 0.1 0.1", "maxdepth 3"):
        assert words in text, words
    path = tmp_path / "fog.ray"
    s.save(str(path))
    read = loaded(path)
    assert read == s
    assert glint.render(read).tobytes() == foggy.tobytes()


@pytest.mark.parametrize("call, name", [
    (lambda s: s.mist((1, 1, 1), (1, 1, 1), scale=0), "scale"),
    (lambda s: s.options(sample=9), "sample"),
    (lambda s: s.options(filter="tent"), "filter"),
    (lambda s: s.options(filter_width=2), "filter_width"),
    (lambda s: s.fog((1, 1), (1, 1, 1)), "color"),
])
def test_bad_atmosphere_and_options_are_value_errors_naming_them(call, name):
    with pytest.raises((ValueError, TypeError), match=name):
        call(glint.Scene())
