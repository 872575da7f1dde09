#!/usr/bin/python3
"""Interoperability with an independent reader and writer: Debian's python3-meshio.

    python3 meshio_interop.py PATH_TO_hexproof PATH_TO_corpus_dir

1. hexproof converts corpus meshes (the .mesh / .vtk files of the corpus folder, or a small grid
   written here when there are none) to .vtk, .vtu and .mesh; meshio reads each result and its
   points and hexahedra must equal meshio's reading of the source.
2. meshio writes the same meshes as legacy VTK (5.1 binary, 4.2 binary and ASCII), VTU (zlib,
   uncompressed binary, ASCII) and Medit; hexproof converts each back to .vtu and .mesh and
   meshio must find the same points and hexahedra.

Prints one line per check and a final "N passed, M failed" line; exits 1 on any failure.
"""
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import meshio  # noqa: E402

MAX_SOURCES = 4
MAX_SOURCE_BYTES = 2_000_000

passed = 0
failed = 0


def report(ok, what, detail=""):
    global passed, failed
    if ok:
        passed += 1
        print(f"PASS {what}")
    else:
        failed += 1
        print(f"FAIL {what}: {detail}")


def hexes_of(mesh):
    blocks = [c.data for c in mesh.cells if c.type == "hexahedron"]
    if not blocks:
        return np.zeros((0, 8), dtype=np.int64)
    return np.concatenate(blocks).astype(np.int64)


def same_mesh(expected_points, expected_hexes, got, rtol=0.0):
    points = np.asarray(got.points, dtype=np.float64)
    if expected_points.dtype == np.float32:
        # meshio reads single-precision sources (Medit version 1, VTK "float") as float32, while
        # hexproof keeps every digit of the text: equal once rounded to float32.
        points = points.astype(np.float32)
    if points.shape != expected_points.shape:
        return False, f"points shape {points.shape} != {expected_points.shape}"
    if not (np.array_equal(points, expected_points) if rtol == 0.0 else np.allclose(points, expected_points, rtol=rtol, atol=0.0)):
        worst = np.max(np.abs(points - expected_points)) if points.size else 0.0
        return False, f"coordinates differ (max |difference| {worst})"
    hexes = hexes_of(got)
    if hexes.shape != expected_hexes.shape:
        return False, f"hexahedra shape {hexes.shape} != {expected_hexes.shape}"
    if not np.array_equal(hexes, expected_hexes):
        return False, "hexahedron connectivity differs"
    others = [c.type for c in got.cells if c.type != "hexahedron" and len(c.data)]
    if others:
        return False, f"unexpected cells {others}"
    return True, ""


def convert(hexproof, src, dst):
    run = subprocess.run([hexproof, "convert", src, dst], capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        return f"hexproof convert exited {run.returncode}: {run.stderr.strip() or run.stdout.strip()}"
    return ""


def grid_medit(path, nx=3, ny=2, nz=2):
    """A small structured grid written as Medit text, with one vertex at an awkward coordinate."""
    vid = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    lines = ["MeshVersionFormatted 2", "Dimension 3", "Vertices", str((nx + 1) * (ny + 1) * (nz + 1))]
    for k in range(nz + 1):
        for j in range(ny + 1):
            for i in range(nx + 1):
                x = 0.1 * i if (i, j, k) != (1, 1, 1) else 1.0 / 3.0
                lines.append(f"{x!r} {0.7 * j!r} {1e-3 * k!r} 0")
    lines += ["Hexahedra", str(nx * ny * nz)]
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                v = [vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k),
                     vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1)]
                lines.append(" ".join(str(x + 1) for x in v) + " 0")
    lines.append("End")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def sources(corpus, tmp):
    """The two smallest .mesh and two smallest .vtk files under the corpus folder, and a grid."""
    by_ext = {".mesh": [], ".vtk": []}
    if os.path.isdir(corpus):
        for root, _, names in os.walk(corpus):
            for name in names:
                path = os.path.join(root, name)
                ext = os.path.splitext(name)[1]
                if ext in by_ext and os.path.getsize(path) <= MAX_SOURCE_BYTES:
                    by_ext[ext].append(path)
    found = []
    for paths in by_ext.values():
        found += sorted(paths, key=lambda p: (os.path.getsize(p), p))[: MAX_SOURCES // 2]
    if not found:
        print(f"note: no .mesh or .vtk file in {corpus}; using a generated grid")
    generated = os.path.join(tmp, "generated_grid.mesh")
    grid_medit(generated)
    return found + [generated]


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    hexproof, corpus = sys.argv[1], sys.argv[2]
    if not os.access(hexproof, os.X_OK):
        print(f"FAIL hexproof binary not found or not executable: {hexproof}")
        print("0 passed, 1 failed")
        return 1
    with tempfile.TemporaryDirectory(prefix="hexproof_interop_") as tmp:
        for src in sources(corpus, tmp):
            base = os.path.splitext(os.path.basename(src))[0]
            try:
                reference = meshio.read(src)
            except Exception as e:  # meshio cannot read it: nothing to compare against
                report(False, f"meshio reads {base}", repr(e))
                continue
            points = np.asarray(reference.points)
            if points.dtype != np.float32:
                points = points.astype(np.float64)
            hexes = hexes_of(reference)

            # hexproof writes, meshio reads.
            for ext in (".vtk", ".vtu", ".mesh"):
                out = os.path.join(tmp, f"{base}.hexproof{ext}")
                error = convert(hexproof, src, out)
                if error:
                    report(False, f"hexproof {base} -> {ext}", error)
                    continue
                try:
                    ok, detail = same_mesh(points, hexes, meshio.read(out))
                except Exception as e:
                    ok, detail = False, f"meshio cannot read it: {e!r}"
                report(ok, f"hexproof {base} -> {ext}, read by meshio", detail)

            # meshio writes, hexproof reads (and writes again for meshio to check).
            if len(hexes) == 0:
                report(False, f"{base} has hexahedra", "meshio found none")
                continue
            hex_only = meshio.Mesh(points, [("hexahedron", hexes)])
            with_quads = meshio.Mesh(points, [("hexahedron", hexes), ("quad", hexes[:, :4])])
            # meshio's ASCII VTU writer keeps 12 significant digits and its reader does not return
            # exactly what the text says, so that variant is compared to 1e-10 relative.
            variants = [
                ("vtk51-binary.vtk", lambda p: meshio.vtk.write(p, hex_only, binary=True)),
                ("vtk42-binary.vtk", lambda p: meshio.vtk.write(p, hex_only, fmt_version="4.2", binary=True)),
                ("vtk42-ascii.vtk", lambda p: meshio.vtk.write(p, hex_only, fmt_version="4.2", binary=False)),
                ("zlib.vtu", lambda p: meshio.vtu.write(p, hex_only, binary=True, compression="zlib")),
                ("raw.vtu", lambda p: meshio.vtu.write(p, hex_only, binary=True, compression=None)),
                ("ascii.vtu", lambda p: meshio.vtu.write(p, hex_only, binary=False)),
                ("meshio.mesh", lambda p: meshio.medit.write(p, hex_only)),
                ("quads.mesh", lambda p: meshio.medit.write(p, with_quads)),
            ]
            for suffix, write in variants:
                written = os.path.join(tmp, f"{base}.{suffix}")
                try:
                    write(written)
                except Exception as e:
                    report(False, f"meshio writes {base}.{suffix}", repr(e))
                    continue
                # What the file holds as meshio itself reads it (its ASCII writers round).
                written_mesh = meshio.read(written)
                expected_points = np.asarray(written_mesh.points, dtype=np.float64)
                expected_hexes = hexes_of(written_mesh)
                for ext in (".vtu", ".mesh"):
                    back = os.path.join(tmp, f"{base}.{suffix}.back{ext}")
                    error = convert(hexproof, written, back)
                    if error:
                        report(False, f"hexproof reads meshio's {base}.{suffix}", error)
                        continue
                    try:
                        rtol = 1e-10 if suffix == "ascii.vtu" else 0.0
                        ok, detail = same_mesh(expected_points, expected_hexes, meshio.read(back), rtol)
                    except Exception as e:
                        ok, detail = False, f"meshio cannot read hexproof's {ext}: {e!r}"
                    report(ok, f"meshio {base}.{suffix} -> hexproof -> {ext}", detail)

            # hexproof refuses what is not a hex mesh, with exit code 2.
            if base == "generated_grid":
                tets = os.path.join(tmp, "tets.vtu")
                meshio.vtu.write(tets, meshio.Mesh(points[:4], [("tetra", np.array([[0, 1, 2, 3]]))]))
                run = subprocess.run([hexproof, "convert", tets, os.path.join(tmp, "tets.mesh")],
                                     capture_output=True, text=True, timeout=60)
                report(run.returncode == 2 and "tetra" in (run.stderr + run.stdout),
                       "hexproof refuses meshio's tetra .vtu with exit code 2",
                       f"exit {run.returncode}: {run.stderr.strip()}")

    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
