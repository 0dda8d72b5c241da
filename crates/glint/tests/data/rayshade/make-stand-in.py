#!/usr/bin/env python3
"""Writes stand-in.ppm, the 256x256 picture ashtray.ray's IMAGEFILE names in
glint's tests and in the Rayshade reference render (reference/ashtray.png).

Pixel (x, y), y counted from the top: R = x, G = 255 - y, and B = 255 where
(x div 32 + y div 32) is even, else 0. Binary PPM, because both glint and the
Rayshade peer (whose stand-in librle reads PPM/PGM) take it as a texture.

Usage: python3 make-stand-in.py [OUT]   (default: stand-in.ppm beside this file)
"""
import os
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "stand-in.ppm")
pixels = bytearray()
for y in range(256):
    for x in range(256):
        pixels += bytes((x, 255 - y, 255 if (x // 32 + y // 32) % 2 == 0 else 0))
with open(out, "wb") as f:
    f.write(b"P6\n256 256\n255\n" + bytes(pixels))
