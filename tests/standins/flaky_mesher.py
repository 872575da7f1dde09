#!/usr/bin/env python3
"""A stand-in meshing tool for testing hexproof fuzz.

    flaky_mesher.py IN OUT

IN is a Medit hex mesh (.mesh) or a closed triangle surface (.off). For a hex mesh it copies
the mesh (an "improvement" that changes nothing); for a surface it writes a 2x2x2 grid of hexes
filling the surface's bounding box. Then, on every input whose bytes hash to an odd number, it
swaps two vertex ids (corners 0 and 1) of the first hex, which inverts that hex: the validator
must catch it. The hash is stable (CRC-32), so a given input always gets the same treatment.
"""
import sys
import zlib


def read_points_off(text):
    tokens = [t for line in text.splitlines() for t in line.split("#")[0].split()]
    assert tokens[0] == "OFF"
    nv = int(tokens[1])
    coords = [float(x) for x in tokens[4:4 + 3 * nv]]
    return [coords[3 * i:3 * i + 3] for i in range(nv)]


def grid_in_box(points, n=2):
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    verts = []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                verts.append([lo[0] + (hi[0] - lo[0]) * i / n, lo[1] + (hi[1] - lo[1]) * j / n,
                              lo[2] + (hi[2] - lo[2]) * k / n])
    vid = lambda i, j, k: 1 + i + (n + 1) * (j + (n + 1) * k)
    hexes = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                hexes.append([vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k),
                              vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1)])
    return verts, hexes


def read_medit(text):
    tokens = text.split()
    verts, hexes, i = [], [], 0
    while i < len(tokens):
        t = tokens[i]
        if t == "Vertices":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                verts.append([float(x) for x in tokens[i:i + 3]])
                i += 4
        elif t == "Hexahedra":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                hexes.append([int(x) for x in tokens[i:i + 8]])
                i += 9
        else:
            i += 1
    return verts, hexes


def main():
    src, dst = sys.argv[1], sys.argv[2]
    data = open(src, "rb").read()
    text = data.decode()
    if src.endswith(".off"):
        verts, hexes = grid_in_box(read_points_off(text))
    else:
        verts, hexes = read_medit(text)
    if zlib.crc32(data) % 2 == 1:
        hexes[0][0], hexes[0][1] = hexes[0][1], hexes[0][0]
    with open(dst, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(verts))
        for v in verts:
            f.write("%.17g %.17g %.17g 0\n" % tuple(v))
        f.write("Hexahedra\n%d\n" % len(hexes))
        for h in hexes:
            f.write(" ".join(str(x) for x in h) + " 0\n")
        f.write("End\n")


main()
