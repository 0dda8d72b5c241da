"""Rendering across machines with Dask: a frame cut into tiles, each tile
rendered by ``glint.render(scene, window=...)`` on a worker of a
``distributed.Client``, the tiles put back together here.

Each pixel depends only on its position, the scene and the options, so the
assembled image is bit for bit the image of one local render, however the
tiles are cut and whichever workers render them; a worker that dies takes
only its tasks with it, which Dask runs again elsewhere.

The scene is a path (or ``spd:NAME[:SIZE]``) that every worker can read —
workers read it themselves, so nothing but the name travels — or a
``glint.Scene`` (built in Python or loaded), which is sent to every worker
once, pickled as its Rayshade or NFF text, and read back there into the
same scene.

>>> from distributed import Client
>>> import glint.dask
>>> img = glint.dask.render("spd:gears", Client("tcp://scheduler:8786"), tiles=32, spd=True)
"""

import math
import pickle
import uuid

import numpy as np

import glint

__all__ = ["render", "render_frames", "submit", "assemble", "tile_windows"]


def tile_windows(width, height, tiles):
    """About ``tiles`` rectangles ``(x0, y0, x1, y1)`` covering a width ×
    height image: a grid as square as the image allows, row by row."""
    if tiles < 1:
        raise ValueError(f"tiles: {tiles} is not a positive number of tiles")
    columns = max(1, min(width, round(math.sqrt(tiles * width / height))))
    rows = max(1, min(height, math.ceil(tiles / columns)))
    xs = [width * i // columns for i in range(columns + 1)]
    ys = [height * j // rows for j in range(rows + 1)]
    return [
        (xs[i], ys[j], xs[i + 1], ys[j + 1])
        for j in range(rows)
        for i in range(columns)
        if xs[i] < xs[i + 1] and ys[j] < ys[j + 1]
    ]


def _region(scene, options):
    """The rectangle ``(x0, y0, x1, y1)`` of the image that a render of
    ``scene`` with ``options`` gives: all of it, or the part its file's
    ``window`` and ``crop`` select."""
    if not isinstance(scene, glint.Scene):
        reading = {k: options[k] for k in ("defines", "include", "strict", "lenient") if k in options}
        scene = glint.load(scene, **reading)
    return scene.region(options.get("width"), options.get("height"))


# Each worker keeps the scene it prepared (read, compiled, the accelerator
# built) for the last few renders it took part in, so that the tiles of one
# frame that land on it pay for that once. Entries are per render (a fresh
# id each), so a scene file edited between two renders is read again.
_PREPARED = []
_KEEP = 2


def _prepared(job, scene, options):
    for entry in _PREPARED:
        if entry[0] == job:
            return entry[1]
    prepared = glint.prepare(scene, **options)
    _PREPARED.insert(0, (job, prepared))
    del _PREPARED[_KEEP:]
    return prepared


def _render_tile(job, scene, window, options):
    return _prepared(job, scene, options).render(window=window)


def _send(client, scene):
    """``scene`` held by every worker: a ``glint.Scene`` sent once (pickled
    as its text; one that has no text form, such as a loaded scene with
    animated transforms, raises TypeError saying why), a path as itself."""
    if not isinstance(scene, glint.Scene):
        return str(scene)
    pickle.dumps(scene)  # the reason, rather than Dask's "could not serialize"
    return client.scatter(scene, broadcast=True)


def _connect(client):
    if isinstance(client, str):
        from distributed import Client

        # A scheduler that cannot be reached fails after the timeout
        # (OSError), instead of waiting for ever.
        return Client(client, timeout="10s")
    return client


def submit(scene, client, tiles=16, **options):
    """Starts the render: returns the image's ``(height, width)`` and a list
    of ``(window, future)``, one per tile, for ``assemble``."""
    if not isinstance(scene, (str, glint.Scene)) and not hasattr(scene, "__fspath__"):
        raise TypeError("scene: expected a path, 'spd:NAME[:SIZE]' or a glint.Scene")
    if "window" in options or "progress" in options or "stats" in options:
        raise TypeError("window, progress and stats are not options of glint.dask.render")
    if options.get("rayshade_sampling"):
        raise ValueError(
            "rayshade_sampling draws one stream of random numbers over the whole picture "
            "on one thread: it cannot be cut into tiles"
        )
    client = _connect(client)
    job = uuid.uuid4().hex
    held = _send(client, scene)
    if isinstance(scene, glint.Scene):
        x0, y0, x1, y1 = _region(scene, options)
    else:
        x0, y0, x1, y1 = client.submit(_region, held, options, pure=False).result()
    parts = []
    for wx0, wy0, wx1, wy1 in tile_windows(x1 - x0, y1 - y0, tiles):
        window = (x0 + wx0, y0 + wy0, x0 + wx1, y0 + wy1)
        future = client.submit(
            _render_tile, job, held, window, options, key=f"glint-tile-{job}-{window}"
        )
        parts.append((window, future))
    return (y1 - y0, x1 - x0), parts


def assemble(shape, parts):
    """Waits for every tile and puts the image together (the tiles cover
    it once; their windows are of the whole image, the part rendered
    starting where the first tile does)."""
    height, width = shape
    image = np.empty((height, width, 3), dtype=np.float32)
    ox = min(window[0] for window, _ in parts)
    oy = min(window[1] for window, _ in parts)
    for (x0, y0, x1, y1), future in parts:
        image[y0 - oy : y1 - oy, x0 - ox : x1 - ox] = future.result()
    return image


def render(scene, client, tiles=16, **options):
    """Renders ``scene`` on the workers of ``client`` (a
    ``distributed.Client`` or a scheduler address) in about ``tiles``
    tiles, with the options of ``glint.render``; returns the float32 image,
    identical to ``glint.render(scene, **options)``."""
    return assemble(*submit(scene, client, tiles, **options))


# `glint render --dask ADDRESS` runs ``python3 -m glint.dask`` with the job
# as JSON on standard input (the command line parses the options); errors
# go to stderr as one line the command line picks out by this prefix.
_ERROR_PREFIX = "glint-dask-error "


def _render_frame(scene, frame, options):
    return glint.render(scene, frame=frame, **options)


def render_frames(scene, client, frames, **options):
    """Renders the animation frames ``frames`` (an iterable of frame
    numbers, e.g. ``range(scene.frames)``) of ``scene`` on the workers of
    ``client``, one task a frame, with the options of ``glint.render``;
    returns the float32 images in the order of ``frames``, each identical
    to ``glint.render(scene, frame=f, **options)``."""
    if not isinstance(scene, (str, glint.Scene)) and not hasattr(scene, "__fspath__"):
        raise TypeError("scene: expected a path, 'spd:NAME[:SIZE]' or a glint.Scene")
    if "window" in options or "progress" in options or "stats" in options or "frame" in options:
        raise TypeError("window, progress, stats and frame are not options of render_frames")
    frames = [int(f) for f in frames]
    if any(f < 0 for f in frames):
        raise ValueError(f"frames: {min(frames)} is not a frame number (they count from 0)")
    client = _connect(client)
    held = _send(client, scene)
    job = uuid.uuid4().hex
    futures = [
        client.submit(_render_frame, held, f, options, key=f"glint-frame-{job}-{f}")
        for f in frames
    ]
    return [f.result() for f in futures]


def _main():
    import json
    import sys

    # Run as ``-m glint.dask``, this file is __main__: work through the
    # package's module, so that what the workers are sent names it.
    from glint import dask as tiles

    def fail(message, code):
        print(_ERROR_PREFIX + message.replace("\n", " "), file=sys.stderr)
        sys.exit(code)

    try:
        job = json.load(sys.stdin)
        options = {k: v for k, v in job["options"].items() if v is not None}
        if options.get("grid_res") is not None:
            options["grid_res"] = tuple(options["grid_res"])
        if "frames" in job:
            images = tiles.render_frames(job["scene"], job["scheduler"], job["frames"], **options)
            for image, path in zip(images, job["outputs"]):
                glint.write_image(path, image, **job["image"])
        else:
            image = tiles.render(job["scene"], job["scheduler"], tiles=job["tiles"], **options)
            glint.write_image(job["output"], image, **job["image"])
    except glint.SceneError as e:
        fail(str(e), 2)
    except (ValueError, TypeError, KeyError) as e:
        fail(f"{e}", 2)
    except OSError as e:
        fail(str(e), 1)
    except Exception as e:  # a cluster's own failure, reported, not a traceback
        fail(f"--dask: {type(e).__name__}: {e}", 1)


if __name__ == "__main__":
    _main()
