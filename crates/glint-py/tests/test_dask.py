"""Tiles rendered on a Dask cluster of two worker processes come together
into exactly the local image, even when a worker dies while it renders."""

import os
import signal

import numpy as np
import pytest

import glint
import glint.dask

try:
    import distributed
except ImportError as e:  # a failure that says what to install, not a skip
    raise ImportError("the Dask tests need Dask: pip install 'dask[distributed]'") from e


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_tiles_cover_the_image_once():
    for width, height, tiles in [(512, 512, 16), (37, 5, 7), (3, 100, 50), (1, 1, 9)]:
        cover = np.zeros((height, width), dtype=int)
        for x0, y0, x1, y1 in glint.dask.tile_windows(width, height, tiles):
            cover[y0:y1, x0:x1] += 1
        assert (cover == 1).all(), (width, height, tiles)
    assert len(glint.dask.tile_windows(512, 512, 16)) == 16
    with pytest.raises(ValueError, match="tiles"):
        glint.dask.tile_windows(8, 8, 0)


def test_tiles_on_two_workers_make_the_local_image(client):
    local = glint.render("spd:gears", spd=True, width=96, height=80)
    remote = glint.dask.render("spd:gears", client, tiles=12, spd=True, width=96, height=80)
    assert remote.dtype == np.float32
    assert np.array_equal(local, remote)
    # At the scene's own size too (read by a worker to find it).
    small = glint.dask.render("spd:tetra", client, tiles=5)
    assert np.array_equal(small, glint.render("spd:tetra"))


def test_a_files_window_and_crop_render_that_part_on_the_workers(client, tmp_path):
    scene = tmp_path / "cropped.ray"
    scene.write_text(
        "screen 40 30 eyep 0 -6 2 lookp 0 0 0 up 0 0 1 fov 40 sample 2\n"
        "light 1 point 3 -4 5\nplane 0 0 -1 0 0 1\nsphere 1 0 0 0\n"
        "window 4 35 2 27\ncrop 0.1 0.9 0.2 1\n"
    )
    # x from 4 + ⌊0.1·31⌋ = 7 to 4 + ⌊0.9·31⌋ = 31; rows from the bottom
    # 2 + ⌊0.2·25⌋ = 7 to 27, which are rows 2 to 22 from the top.
    assert glint.load(str(scene)).region() == (7, 2, 32, 23)
    local = glint.render(str(scene))
    assert local.shape == (21, 25, 3)
    remote = glint.dask.render(str(scene), client, tiles=6)
    assert np.array_equal(local, remote)
    # The part is of the same picture: the whole one holds it.
    whole = glint.render(str(scene), contrast="off")
    part = glint.render(str(scene), contrast="off", window=(0, 0, 40, 30))
    assert part.shape == (30, 40, 3)
    assert np.array_equal(whole, part[2:23, 7:32])
    with pytest.raises(ValueError, match="cannot be cut into tiles"):
        glint.dask.render(str(scene), client, rayshade_sampling=True)


def test_a_worker_killed_while_it_renders_costs_only_its_tiles(client):
    options = dict(width=192, height=192, samples=4)
    local = glint.render("spd:balls", **options)
    shape, parts = glint.dask.submit("spd:balls", client, tiles=48, **options)
    # Once the first tile is back, kill the worker process holding the
    # most unfinished tiles; its nanny starts a new one.
    parts[0][1].result()
    processing = client.processing()
    victim = max(processing, key=lambda w: len(processing[w]))
    assert processing[victim], "no tile left in flight to lose"
    pid = client.run(os.getpid, workers=[victim])[victim]
    os.kill(pid, signal.SIGKILL)
    remote = glint.dask.assemble(shape, parts)
    assert np.array_equal(local, remote)


def test_an_unreachable_scheduler_is_an_error_not_a_hang():
    with pytest.raises(OSError):
        glint.dask.render("spd:tetra", "tcp://127.0.0.1:9", tiles=2)


def test_a_scene_built_in_python_renders_on_the_workers(client):
    from test_build import every_kind

    built = every_kind()
    local = glint.render(built, threads=1)
    remote = glint.dask.render(built, client, tiles=6)
    assert np.array_equal(local, remote)
    loaded = glint.load("spd:tetra")
    options = dict(spd=True, width=40, height=30)
    assert np.array_equal(glint.dask.render(loaded, client, tiles=4, **options),
                          glint.render(loaded, **options))


def test_what_is_not_a_scene_is_refused_with_a_reason(client):
    with pytest.raises(TypeError, match="scene: expected a path"):
        glint.dask.render(42, client)


@pytest.fixture
def dask_cli(cli, monkeypatch):
    """The command line, with --dask running this interpreter's glint."""
    import sys

    monkeypatch.setenv("GLINT_PYTHON", sys.executable)
    return cli


def test_the_command_line_renders_on_the_cluster_byte_for_byte(client, dask_cli, tmp_path):
    address = client.scheduler.address
    size = ["--width", "96", "--height", "80"]
    local, remote = tmp_path / "local.png", tmp_path / "remote.png"
    dask_cli("render", "spd:gears", "--spd", *size, "-q", "-o", local)
    run = dask_cli("render", "spd:gears", "--spd", *size, "--dask", address, "--tiles", "12",
                   "-o", remote)
    assert run.returncode == 0, run.stderr
    assert remote.read_bytes() == local.read_bytes()
    # A Rayshade file, 16-bit: the options reach the workers.
    ray = tmp_path / "s.ray"
    ray.write_text("screen 40 30\nsurface r diffuse .8 .2 .2\nsphere r 1 0 0 0\n")
    dask_cli("render", ray, "--bit-depth", "16", "-q", "-o", local)
    dask_cli("render", ray, "--bit-depth", "16", "--dask", address, "-o", remote)
    assert remote.read_bytes() == local.read_bytes()
    # Adaptive sampling, the filter and the lens reach them too.
    sampling = ["--contrast", "0.05", "--filter", "gauss", "--aperture", "0.1", "--no-jitter"]
    dask_cli("render", ray, *sampling, "-q", "-o", local)
    run = dask_cli("render", ray, *sampling, "--dask", address, "--tiles", "5", "-o", remote)
    assert run.returncode == 0, run.stderr
    assert remote.read_bytes() == local.read_bytes()


def test_the_command_line_names_what_goes_wrong_on_the_cluster(client, dask_cli, tmp_path):
    out = tmp_path / "x.png"
    bad = tmp_path / "bad.ray"
    bad.write_text("sphere 1 0 0\n")
    run = dask_cli("render", bad, "--dask", client.scheduler.address, "-o", out, check=False)
    assert run.returncode == 2, run.stderr
    assert "bad.ray:2:1" in run.stderr or "bad.ray:1:" in run.stderr, run.stderr
    run = dask_cli("render", "spd:tetra", "--dask", "tcp://127.0.0.1:9", "-o", out, check=False)
    assert run.returncode == 1, run.stderr
    assert "127.0.0.1:9" in run.stderr, run.stderr
    run = dask_cli("render", "spd:tetra", "--dask", "tcp://127.0.0.1:9", "--stereo", "-o", out,
                   check=False)
    assert run.returncode == 2 and "--stereo cannot be combined with --dask" in run.stderr
    run = dask_cli("render", "spd:tetra", "--dask", "tcp://127.0.0.1:9", "--rayshade-sampling",
                   "-o", out, check=False)
    assert run.returncode == 2
    assert "--rayshade-sampling cannot be combined with --dask" in run.stderr
    assert not out.exists()


MOVING = """screen 32 24
eyep 0 -10 0 lookp 0 0 0 up 0 0 1
frames 3 starttime 0.5 framelength 2
light 1 point 0 -10 10
surface r diffuse .8 .2 .2
sphere r 1 0 0 0 translate (time - 2.5) 0 (frame * 0.5)
"""


def test_frames_of_an_animation_render_on_the_workers(client, tmp_path):
    path = tmp_path / "moving.ray"
    path.write_text(MOVING)
    scene = glint.load(str(path))
    assert scene.frames == 3
    local = [glint.render(scene, frame=f) for f in range(3)]
    assert not np.array_equal(local[0], local[1]), "the sphere moves"
    assert np.array_equal(glint.render(scene), local[0]), "frame 0 unless asked"
    remote = glint.dask.render_frames(str(path), client, range(3))
    assert all(np.array_equal(a, b) for a, b in zip(local, remote))
    # Its animated transforms are code, not text: such a scene travels by
    # its path, and pickling it says why not.
    with pytest.raises(TypeError, match="animated transform"):
        glint.dask.render_frames(scene, client, range(3))
    # A built scene travels itself.
    from test_build import issue_example

    built = issue_example()
    assert np.array_equal(glint.dask.render_frames(built, client, [0])[0], glint.render(built))
    # One frame in tiles is that frame too.
    tiled = glint.dask.render(str(path), client, tiles=4, frame=2)
    assert np.array_equal(tiled, local[2])
    with pytest.raises(ValueError, match="frames"):
        glint.dask.render_frames(scene, client, [-1])
    with pytest.raises(ValueError, match="frame: 3 is past the frames"):
        glint.render(scene, frame=3)


def test_the_command_line_renders_frames_on_the_cluster(client, dask_cli, tmp_path):
    path = tmp_path / "moving.ray"
    path.write_text(MOVING)
    dask_cli("render", path, "--frames", "0..2", "-q", "-o", tmp_path / "local.png")
    run = dask_cli("render", path, "--frames", "0..2", "--dask", client.scheduler.address,
                   "-o", tmp_path / "remote.png")
    assert run.returncode == 0, run.stderr
    for f in range(3):
        assert (tmp_path / f"remote-00{f}.png").read_bytes() == \
            (tmp_path / f"local-00{f}.png").read_bytes()
    dask_cli("render", path, "--frame", "1", "--dask", client.scheduler.address,
             "-o", tmp_path / "one.png")
    assert (tmp_path / "one.png").read_bytes() == (tmp_path / "local-001.png").read_bytes()
    dask_cli("render", path, "--mode", "wireframe", "-q", "-o", tmp_path / "wl.png")
    dask_cli("render", path, "--mode", "wireframe", "--dask", client.scheduler.address,
             "-o", tmp_path / "wr.png")
    assert (tmp_path / "wl.png").read_bytes() == (tmp_path / "wr.png").read_bytes()
