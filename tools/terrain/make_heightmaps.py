#!/usr/bin/python3
"""Writes the built-in scenarios' height maps (host_sim/scenarios/terrain/*.csv).

Format (host_sim/README.md, "Terrain"): no header, row i at y = y0 + i*cell, column j at
x = x0 + j*cell, heights in m. Each map's cell and origin are repeated in its scenario file.
Run from anywhere: /usr/bin/python3 tools/terrain/make_heightmaps.py
"""
import math
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "host_sim", "scenarios", "terrain")


def smoothstep(u):
    u = min(max(u, 0.0), 1.0)
    return u * u * (3.0 - 2.0 * u)


def write(name, cell, x0, y0, nx, ny, z):
    path = os.path.normpath(os.path.join(OUT, name))
    with open(path, "w") as f:
        for i in range(ny):
            y = y0 + i * cell
            f.write(",".join("%.5f" % z(x0 + j * cell, y) for j in range(nx)) + "\n")
    print(path, "%d x %d, cell %.3f m, origin (%.2f, %.2f)" % (ny, nx, cell, x0, y0))


# 8 deg side slope (left side up), banking in over x = 0.5 .. 1.5 m (a twisted transition).
SIDE = math.tan(math.radians(8.0))
write("side_slope.csv", 0.05, -1.0, -1.5, 141, 61, lambda x, y: SIDE * y * smoothstep((x - 0.5) / 1.0))

# The paper's 10 deg ramp (1.42 m along the slope, then a platform) with its fall line at 30 deg
# to the path: the foot line crosses the path 0.8 m ahead.
FALL = math.radians(30.0)
RISE = math.tan(math.radians(10.0))
RUN = 1.42 * math.cos(math.radians(10.0))


def diagonal(x, y):
    d = x * math.cos(FALL) + y * math.sin(FALL) - 0.8 * math.cos(FALL)
    return RISE * min(max(d, 0.0), RUN)


write("diagonal_ramp.csv", 0.05, -1.0, -2.5, 141, 101, diagonal)


# A 5 cm bump under the left wheels' track (y = +0.28 m), centred 1.5 m ahead: a cos^2 hump
# 0.3 m long and 0.2 m wide.
def bump(x, y):
    u, v = (x - 1.5) / 0.15, (y - 0.28) / 0.10
    if abs(u) >= 1.0 or abs(v) >= 1.0:
        return 0.0
    return 0.05 * math.cos(0.5 * math.pi * u) ** 2 * math.cos(0.5 * math.pi * v) ** 2


write("bump.csv", 0.02, 0.5, -0.6, 126, 61, bump)
