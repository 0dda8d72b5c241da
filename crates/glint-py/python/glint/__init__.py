"""glint from Python: render NFF, SPD and Rayshade scenes into numpy arrays.

>>> import glint
>>> img = glint.render("spd:balls", spd=True, width=64, height=64)
>>> img.shape, img.dtype
((64, 64, 3), dtype('float32'))
>>> png_pixels = glint.to_uint8(img)   # what `glint render` writes

``render`` takes every option of the command line's ``glint render`` as a
keyword argument (``spd``, ``threads``, ``width``, ``height``, ``samples``,
``max_depth``, ``seed``, ``accel``, ``shadow_cache``, ``grid_res``,
``grid_density``, ``two_sided``, ``polygons``, ``triangle_test``, and for
reading ``defines``, ``include``, ``strict``, ``lenient``), plus
``window=(x0, y0, x1, y1)`` for a rectangle of the image, ``progress``, a
callable given ``(tiles_done, tiles_total)`` from the render's threads, and
``stats=True`` to return ``(image, stats)`` with the statistics as a dict
(the JSON schema of ``glint render --stats-json``). The GIL is released
while rendering.

A scene that cannot be read raises ``glint.SceneError`` (a ``ValueError``)
with ``file``, ``line`` and ``column``; a bad option raises ``ValueError``
or ``TypeError`` naming it.
"""

import numpy as _np

from . import _native
from ._native import Scene, SceneError, load, render

__all__ = ["Scene", "SceneError", "load", "render", "to_uint8"]


def to_uint8(image):
    """The 8-bit pixels glint's PNG and PPM writers store for ``image``
    (any float array): each value clamped to [0, 1] and rounded from
    255·v, no gamma curve."""
    return _native.to_uint8(_np.ascontiguousarray(image, dtype=_np.float32))
