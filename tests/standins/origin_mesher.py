#!/usr/bin/env python3
"""A stand-in "mesh-improvement tool" with the faults Gmsh showed (hexproof fuzz --input hex).

    origin_mesher.py IN OUT

Copies the Medit hex mesh IN to OUT, but writes the far corner (corner 6) of every hex at the
position of its corner 0, as a tool that forgot to compute new vertex positions would: those
hexes come out inverted or flat, the moved vertices sit where other vertex ids already are, and
some boundary vertices leave the input's boundary. The validator must say inverted, and name
the coincident vertices and the moved boundary as the likely causes.
"""
import sys

src, dst = sys.argv[1:3]
tokens = open(src).read().split()
verts, hexes, i = [], [], 0
while i < len(tokens):
    if tokens[i] == "Vertices":
        n = int(tokens[i + 1])
        verts = [tokens[i + 2 + 4 * k:i + 6 + 4 * k] for k in range(n)]
        i += 2 + 4 * n
    elif tokens[i] == "Hexahedra":
        n = int(tokens[i + 1])
        hexes = [tokens[i + 2 + 9 * k:i + 11 + 9 * k] for k in range(n)]
        i += 2 + 9 * n
    else:
        i += 1
for h in hexes:
    verts[int(h[6]) - 1][:3] = verts[int(h[0]) - 1][:3]
with open(dst, "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(verts))
    f.writelines(" ".join(v) + "\n" for v in verts)
    f.write("Hexahedra\n%d\n" % len(hexes))
    f.writelines(" ".join(h) + "\n" for h in hexes)
    f.write("End\n")
