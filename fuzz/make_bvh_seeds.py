#!/usr/bin/env python3
"""Writes a few seeds for fuzz-bvh-build into the folder given as argument.

The byte layout is described at the top of bvh_build_fuzzer.cpp: per triangle a kind byte
(bits 0-1: 0 grid of signed bytes / 8, 1 float, 2 double; bit 2: share the previous
triangle's last edge), then its corners. Each seed is a small scene a ray can hit, written
in one of the encodings, so that the fuzzer starts from every kind of coordinate."""
import pathlib
import struct
import sys

GRID, FLOAT, DOUBLE, SHARES_EDGE = 0, 1, 2, 4
FLOAT_MAX = 3.4028234663852886e38


def grid(*corners):
    return bytes([GRID]) + struct.pack(f"{len(corners)}b", *corners)


def floats(*corners, kind=FLOAT):
    return bytes([kind]) + struct.pack(f"<{len(corners)}f", *corners)


def doubles(*corners, kind=DOUBLE):
    return bytes([kind]) + struct.pack(f"<{len(corners)}d", *corners)


def scaled(s, corners):
    return [s * c for c in corners]


# A square of two triangles sharing an edge, and a triangle above it (so that the centre of
# the scene's box is off both planes and the fuzzer's rays from there hit them).
SQUARE = [-1, -1, 0, 1, -1, 0, 1, 1, 0]
SECOND_CORNER = [-1, 1, 0]
ABOVE = [-1, -1, 2, 1, -1, 2, 0, 1, 2]

seeds = {
    "grid-square": grid(*[8 * c for c in SQUARE])
    + bytes([GRID | SHARES_EDGE]) + struct.pack("3b", *[8 * c for c in SECOND_CORNER])
    + grid(*[8 * c for c in ABOVE]),
    "float-square": floats(*SQUARE) + floats(*SECOND_CORNER, kind=FLOAT | SHARES_EDGE) + floats(*ABOVE),
    "near-float-max": floats(*scaled(FLOAT_MAX / 2, SQUARE)) + floats(*scaled(FLOAT_MAX / 2, ABOVE)),
    "beyond-float": doubles(*scaled(1e300, SQUARE)) + doubles(*scaled(1e300, ABOVE)),
    "denormal": doubles(*scaled(5e-324, SQUARE)) + doubles(*scaled(1e-310, ABOVE)),
    "mixed-scales": grid(*[8 * c for c in SQUARE]) + doubles(*scaled(1e40, ABOVE))
    + floats(*scaled(1e-40, ABOVE)),
}

folder = pathlib.Path(sys.argv[1])
folder.mkdir(parents=True, exist_ok=True)
for name, data in seeds.items():
    (folder / name).write_bytes(data)
