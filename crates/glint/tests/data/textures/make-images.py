#!/usr/bin/env python3
"""Writes the image textures the reference scenes here and the projection
pictures in docs/ use, so that they can be made again exactly:

- img.ppm (16 x 12): red rising along x, green down the rows, blue in a
  4 x 3 checker, so that every texel differs from its neighbours;
- ../../../../../docs/projections/picture.ppm (64 x 32): hue bands along
  x, a white grid every 8 pixels and a black mark in the top-left cell,
  so that a projection's orientation and seams show.
"""

import colorsys
import pathlib

here = pathlib.Path(__file__).resolve().parent


def write_ppm(path, width, height, pixel):
    data = bytearray()
    for y in range(height):
        for x in range(width):
            data += bytes(pixel(x, y))
    path.write_bytes(b"P6\n%d %d\n255\n" % (width, height) + bytes(data))


write_ppm(here / "img.ppm", 16, 12,
          lambda x, y: (x * 16 + 8, 255 - y * 21, 255 * ((x // 4 + y // 3) % 2)))


def picture(x, y):
    if x % 8 == 0 or y % 8 == 0:
        return (255, 255, 255)
    if x < 8 and y < 8:
        return (0, 0, 0)
    r, g, b = colorsys.hsv_to_rgb(x / 64, 0.8, 0.5 + 0.5 * y / 32)
    return (round(r * 255), round(g * 255), round(b * 255))


write_ppm(here.parents[4] / "docs" / "projections" / "picture.ppm", 64, 32, picture)
