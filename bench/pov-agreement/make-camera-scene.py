#!/usr/bin/env python3
"""Writes camera.ray and camera.pov: flat polygons lying in the image plane
of an oblique camera, placed by Rayshade's screen mapping (spec 5.2) so that
every edge falls a quarter pixel from the nearest sample. Each strip is 1.5
pixels wide and covers exactly one column or row when a renderer samples
pixel (i, j) at screen position (i, j); a renderer that samples anywhere
else by half a pixel (a symmetric frustum, or Rayshade's unjittered
lower-left corner) gets every strip two pixels wide, a mirrored image moves
the asymmetric layout, and a wrong vertical field of view shifts the rows
near the top and bottom. Run it again only to change the layout."""

import math
import os

XRES, YRES = 200, 150
HFOV = 50.0
EYE = (4.0, -9.0, 3.0)
LOOK = (0.5, 0.5, 0.2)
UP = (0.1, 0.2, 1.0)  # neither unit length nor perpendicular to the view


def sub(a, b):
    return tuple(p - q for p, q in zip(a, b))


def add(a, b):
    return tuple(p + q for p, q in zip(a, b))


def mul(a, s):
    return tuple(p * s for p in a)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return mul(a, 1.0 / math.sqrt(sum(p * p for p in a)))


D = sub(LOOK, EYE)
L = math.sqrt(sum(p * p for p in D))
R = norm(cross(D, UP))
U = norm(cross(R, D))
VFOV = HFOV * YRES / XRES  # 5.2: a ratio of angles
W = 2 * L * math.tan(math.radians(HFOV / 2))
H = 2 * L * math.tan(math.radians(VFOV / 2))


def screen(sx, sy):
    """The point of the image plane (through lookp) that the ray through
    screen position (sx, sy) meets."""
    return add(LOOK, add(mul(R, (sx - XRES / 2) * W / XRES), mul(U, (sy - YRES / 2) * H / YRES)))


def rect(i0, i1, j0, j1):
    """Corners of the screen rectangle that covers the samples of columns
    i0..i1 and rows j0..j1 with a quarter pixel to spare on every side,
    counter-clockwise as seen from the eye."""
    return [screen(i0 - 0.75, j0 - 0.75), screen(i1 + 0.75, j0 - 0.75),
            screen(i1 + 0.75, j1 + 0.75), screen(i0 - 0.75, j1 + 0.75)]


# (name, colour, corners); columns and rows as Rayshade counts them, rows
# from the bottom. Vertical strips in the upper part, horizontal ones in the
# lower part, so that no two polygons overlap.
objects = []
colours = [(1, 1, 1), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1),
           (1, 0.5, 0), (0.5, 0, 1), (0, 1, 0.5), (1, 0.5, 0.5), (0.5, 1, 0.5)]
for col in (0, 37, 100, 163, 199):  # 100 = xres/2: the column of the view axis
    objects.append((f"column {col}", rect(col, col, 80, YRES - 1)))
for row in (0, 25, 50, 75):  # 75 = yres/2: the row of the view axis
    objects.append((f"row {row}", rect(40, XRES - 1, row, row)))
objects.append(("block", rect(11, 30, 101, 139)))
# An L, concave, as one polygon: columns 2..35, rows 5..60, the notch
# taking columns 12..35 of rows 15..60.
objects.append(("L", [screen(2 - 0.75, 5 - 0.75), screen(35 + 0.75, 5 - 0.75),
                      screen(35 + 0.75, 14 + 0.75), screen(11 + 0.75, 14 + 0.75),
                      screen(11 + 0.75, 60 + 0.75), screen(2 - 0.75, 60 + 0.75)]))
# A block reaching the top row, between the last two vertical strips.
objects.append(("corner", rect(170, 195, 140, YRES - 1)))


def num(v):
    # POV-Ray drops a polygon (silently) whose points are off its plane by
    # more than 1e-10, so the coordinates keep 15 digits.
    return f"{v:.15g}"


def vec_ray(p):
    return " ".join(num(v) for v in p)


def vec_pov(p):
    return "<" + ", ".join(num(v) for v in p) + ">"


here = os.path.dirname(os.path.abspath(__file__))
head = ("Written by make-camera-scene.py: polygons in the image plane whose edges lie a\n"
        "quarter pixel from the nearest sample position (spec 5.2); each strip covers\n"
        "exactly one column or row.")
with open(os.path.join(here, "camera.ray"), "w") as f:
    f.write("/*\n * " + head.replace("\n", "\n * ") + "\n */\n")
    f.write(f"screen {XRES} {YRES}\nfov {num(HFOV)}\n")
    f.write(f"eyep {vec_ray(EYE)}\nlookp {vec_ray(LOOK)}\nup {vec_ray(UP)}\n")
    f.write("sample 1 nojitter\nbackground 0 0 0\nlight 1 ambient\n\n")
    for k, (name, _) in enumerate(objects):
        c = colours[k]
        f.write(f"surface c{k} ambient {' '.join(num(v) for v in c)}\n")
    f.write("\n")
    for k, (name, pts) in enumerate(objects):
        f.write(f"/* {name} */\npoly c{k}\n")
        for p in pts:
            f.write(f"    {vec_ray(p)}\n")
with open(os.path.join(here, "camera.pov"), "w") as f:
    f.write("// " + head.replace("\n", "\n// ") + "\n")
    f.write('#version 3.7;\n#include "rayshade.inc"\n\n')
    f.write(f"RayshadeCamera({vec_pov(EYE)}, {vec_pov(LOOK)}, {vec_pov(UP)}, "
            f"{num(HFOV)}, 0, {XRES}, {YRES})\n\n")
    for k, (name, pts) in enumerate(objects):
        c = colours[k]
        # POV-Ray closes a polygon by repeating its first point.
        f.write(f"// {name}\npolygon {{\n  {len(pts) + 1},\n")
        for p in pts + pts[:1]:
            f.write(f"  {vec_pov(p)}\n")
        f.write(f"  Flat(<{', '.join(num(v) for v in c)}>)\n}}\n")
