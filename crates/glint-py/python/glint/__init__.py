"""glint from Python: render NFF, SPD and Rayshade scenes into numpy arrays.

>>> import glint
>>> img = glint.render("spd:balls", spd=True, width=64, height=64)
>>> img.shape, img.dtype
((64, 64, 3), dtype('float32'))
>>> png_pixels = glint.to_uint8(img)   # what `glint render` writes

``render`` takes every option of the command line's ``glint render`` as a
keyword argument (``spd``, ``threads``, ``width``, ``height``, ``samples``,
``max_depth``, ``seed``, ``accel``, ``shadow_cache``, ``grid_res``,
``grid_density``, ``two_sided``, ``polygons``, ``triangle_test``, ``mode``, ``frame``,
``camera`` (``"EYE:LOOK[:UP[:FOV]]"``), ``eye``, ``eye_separation``, ``contrast``
(``"off"``, a number or ``(r, g, b)``), ``filter`` (``"box"``, ``"gauss"``,
``("gauss", 2.0)``), ``jitter``, ``aperture``, ``focal_distance`` and
``rayshade_sampling``, and for
reading ``defines``, ``include``, ``strict``, ``lenient``), plus
``window=(x0, y0, x1, y1)`` for a rectangle of the image, ``progress``, a
callable given ``(tiles_done, tiles_total)`` from the render's threads, and
``stats=True`` to return ``(image, stats)`` with the statistics as a dict
(the JSON schema of ``glint render --stats-json``). The GIL is released
while rendering.

``prepare(scene, **options)`` takes the options of ``render`` but the
window, progress and stats, reads the scene and builds its accelerator
once, and returns a ``Prepared`` whose ``render(window=, progress=,
stats=)`` traces it as often as wanted (what ``glint.dask`` workers do for
the tiles of a frame).

``Scene`` builds a scene in Python, named after the Rayshade language, the
same tree the readers fill (``help(glint.Scene)`` lists every method):

>>> s = glint.Scene()
>>> s.camera(eye=(0, -10, 4), look=(0, 0, 0), up=(0, 0, 1), fov=45, width=160, height=120)
>>> s.light("point", position=(5, -5, 8), color=(1, 1, 1))
>>> red = s.surface("red", diffuse=(.8, .1, .1), specular=(.5, .5, .5), specpow=20)
>>> s.difference(s.box(red, (-1, -1, -1), (1, 1, 1)), s.sphere(red, 1.3, (0, 0, 0)))
>>> ball = s.define("ball", s.sphere(red, 0.1, (0, 0, 0)))
>>> s.instance(ball, translate=(1, 2, 0), rotate=((0, 0, 1), 30))
>>> s.fog((.6, .7, .9), (30, 30, 30))     # also s.mist(...)
>>> s.options(sample=3, filter="gauss")   # sample, jitter, contrast, filter, maxdepth, cutoff
>>> img = glint.render(s)
>>> s.save("x.ray")            # Rayshade text that glint.load reads back equal

A node made while building is in the scene unless it is used as an operand,
a member or a definition. Scenes compare equal when they hold the same tree
(names aside), pickle through their text (so ``glint.dask`` can send them),
and ``scene.info()`` is what ``glint info`` prints. ``Node``, ``Surface``
and ``Object`` are the handles the builder returns.

``write_image(path, img, grey=False, bit_depth=8)`` writes an image file
by its extension (.png, .ppm, .pgm, .pfm, .exr, .rle) with the bytes
``glint render -o path`` writes; ``read_image(path)`` reads one back.

A scene that cannot be read raises ``glint.SceneError`` (a ``ValueError``)
with ``file``, ``line`` and ``column``; a bad option raises ``ValueError``
or ``TypeError`` naming it.
"""

import numpy as _np

from . import _native
from ._native import (
    Node,
    Object,
    Prepared,
    Scene,
    SceneError,
    Surface,
    load,
    prepare,
    read_image,
    render,
)

__all__ = [
    "Node", "Object", "Prepared", "Scene", "SceneError", "Surface",
    "load", "prepare", "read_image", "render", "to_uint8", "write_image",
]


def to_uint8(image):
    """The 8-bit pixels glint's PNG and PPM writers store for ``image``
    (any float array): each value clamped to [0, 1] and rounded from
    255·v, no gamma curve."""
    return _native.to_uint8(_np.ascontiguousarray(image, dtype=_np.float32))


def write_image(path, image, *, grey=False, bit_depth=8):
    """Writes ``image`` (height × width × 3, any float array, linear) to
    ``path`` in the format its extension names (.png, .ppm, .pgm, .pfm,
    .exr, .rle) with the bytes ``glint render -o path`` writes: ``grey``
    for luminance only, ``bit_depth=16`` for PNG and PPM. Written
    atomically: a failure leaves no file."""
    _native.write_image(
        path, _np.ascontiguousarray(image, dtype=_np.float32), grey=grey, bit_depth=bit_depth
    )
