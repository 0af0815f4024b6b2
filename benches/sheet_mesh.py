#!/usr/bin/env python3
"""A closed 100k-triangle solid for the `trazo sheet` speed figure (README, "Drawing sheets").

A block whose top is the height field z = 30 + 10 sin(r^2)/r^2 (r^2 = x^2 + y^2 on [-3, 3]^2,
scaled to 180 x 180 mm) on a grid of N x N cells, two triangles a cell, with four walls and a
flat bottom, every face a triangle: 2 N^2 + 12 N triangles (N = 224: 103,040).
Written as OBJ (counter-clockwise seen from outside), so that trazo draws its feature edges
(creases, silhouettes, boundaries), as for any triangle mesh from a CAD export.

usage: benches/sheet_mesh.py [N] OUT.obj
"""
import math
import sys


def main():
    args = sys.argv[1:]
    n = int(args[0]) if len(args) == 2 else 224
    out = args[-1]
    step = 6.0 / n
    verts = []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -3.0 + i * step, -3.0 + j * step
            r2 = x * x + y * y
            z = 30.0 + 10.0 * (math.sin(r2) / r2 if r2 > 1e-12 else 1.0)
            verts.append((30.0 * x, 30.0 * y, z))
    top = lambda i, j: j * (n + 1) + i
    base0 = len(verts)
    ring = [(i, 0) for i in range(n)] + [(n, j) for j in range(n)] + \
           [(i, n) for i in range(n, 0, -1)] + [(0, j) for j in range(n, 0, -1)]
    for (i, j) in ring:
        x, y, _ = verts[top(i, j)]
        verts.append((x, y, 0.0))
    faces = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1)
            # Counter-clockwise seen from above (+z, outside).
            faces.append((a, b, c))
            faces.append((a, c, d))
    m = len(ring)
    for k in range(m):
        t0, t1 = top(*ring[k]), top(*ring[(k + 1) % m])
        b0, b1 = base0 + k, base0 + (k + 1) % m
        # The ring runs counter-clockwise seen from above, so (b0, b1, t1, t0) is
        # counter-clockwise seen from outside.
        faces.append((b0, b1, t1))
        faces.append((b0, t1, t0))
    # The bottom, seen from below (clockwise from above): a fan round its centre.
    centre = len(verts)
    verts.append((0.0, 0.0, 0.0))
    for k in range(m):
        faces.append((centre, base0 + (k + 1) % m, base0 + k))
    with open(out, "w") as f:
        f.write("# benches/sheet_mesh.py %d\n" % n)
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % v)
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


if __name__ == "__main__":
    main()
