#!/usr/bin/env python3
"""Splits every triangle of an OBJ mesh into six (its centroid joined to its corners and to the
midpoints of its edges), for the speed suite's large-mesh rows: car_sports' 97k triangles become
582k. Midpoints are shared by the two triangles of an edge, so a closed mesh stays closed and the
shape stays the same. Polygons are fanned into triangles first; only v and f lines are read.
Usage: tools/subdivide_mesh.py IN.obj OUT.obj"""
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    vertices, faces = [], []
    with open(sys.argv[1]) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append(tuple(float(x) for x in parts[1:4]))
            elif parts[0] == "f":
                ids = [int(p.split("/")[0]) for p in parts[1:]]
                ids = [i - 1 if i > 0 else len(vertices) + i for i in ids]
                for k in range(1, len(ids) - 1):
                    faces.append((ids[0], ids[k], ids[k + 1]))
    midpoint = {}

    def point(p):
        vertices.append(p)
        return len(vertices) - 1

    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in midpoint:
            pa, pb = vertices[a], vertices[b]
            midpoint[key] = point(tuple(0.5 * (x + y) for x, y in zip(pa, pb)))
        return midpoint[key]

    out = []
    for a, b, c in faces:
        centre = point(tuple((x + y + z) / 3 for x, y, z in zip(vertices[a], vertices[b], vertices[c])))
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        # Same winding as the triangle: each corner, then the midpoint after it, around the centroid.
        for p, q in ((a, ab), (ab, b), (b, bc), (bc, c), (c, ca), (ca, a)):
            out.append((p, q, centre))
    with open(sys.argv[2], "w") as f:
        f.write("# %s subdivided 1:6 by tools/subdivide_mesh.py\n" % sys.argv[1])
        for v in vertices:
            f.write("v %.6f %.6f %.6f\n" % v)
        for t in out:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
    print("%d triangles -> %d" % (len(faces), len(out)), file=sys.stderr)


if __name__ == "__main__":
    main()
