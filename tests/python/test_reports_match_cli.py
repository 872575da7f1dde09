"""The module's reports equal the command line's JSON (same keys, numbers and ids) on every file
of the shared and the shipped corpus, and on generated meshes.

The large octree meshes of the shared corpus (2024_Tong_HybridOctreeHex) take seconds each;
to keep the run short the smallest is compared in full and the others on their validation
report (hexproof validate --json) unless HEXPROOF_PYTHON_FULL_CORPUS=1 is set."""
import os
import subprocess

import pytest

import hexproof
from conftest import SHARED_CORPUS, SOURCE_DIR, cli_json, corpus_meshes, finish_cli, start_cli

FULL = os.environ.get("HEXPROOF_PYTHON_FULL_CORPUS") == "1"
OCTREE_FOLDER = "2024_Tong_HybridOctreeHex"
OCTREE_FULL = "toy2.vtk"  # the smallest of them, compared in full anyway

SHARED = corpus_meshes(SHARED_CORPUS)
SHIPPED = corpus_meshes(SOURCE_DIR / "corpus")


def full_comparison(path):
    return FULL or path.parent.name != OCTREE_FOLDER or path.name == OCTREE_FULL


def module_report(path, lists):
    mesh = hexproof.read(path)
    try:
        return hexproof.analyze(mesh, lists=lists)
    except hexproof.InvalidMeshError as e:  # the CLI writes the refusal's report too (exit 3)
        assert e.report is not None
        return e.report


def test_corpora_are_listed():
    assert SHIPPED, "the shipped corpus has no mesh"
    if os.environ.get("HEXPROOF_REQUIRE_SHARED_CORPUS"):  # set by CI, which has it
        assert SHARED_CORPUS.joinpath("MANIFEST.tsv").exists(), SHARED_CORPUS
    if SHARED_CORPUS.joinpath("MANIFEST.tsv").exists():
        assert len(SHARED) >= 60, SHARED


@pytest.mark.parametrize("path", SHARED + SHIPPED, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_report_equals_cli(path, cli):
    if full_comparison(path):
        # Lists on the small meshes (every id compared), counts on the larger ones.
        lists = path.stat().st_size < 400_000
        proc = start_cli("analyze", path, "--json", "-", *([] if lists else ["--no-lists"]))
        mine = module_report(path, lists)
        assert dict(mine) == finish_cli(proc)
    else:
        proc = start_cli("validate", path, "--json", "-")
        mine = hexproof.validate(hexproof.read(path))
        assert mine == finish_cli(proc)


# Each generator kind as the module calls it and as the command line does.
GENERATED = [
    ("grid", lambda: hexproof.generate.grid(4, 3, 2), ["grid", 4, 3, 2]),
    ("grid-smooth", lambda: hexproof.generate.grid(3, 3, 3, warp="smooth"), ["grid", 3, 3, 3, "--warp", "smooth"]),
    ("polycube-pad", lambda: hexproof.generate.polycube([(0, 0, 0), (1, 0, 0), (1, 1, 0)], subdiv=2, pad=True),
     ["polycube", "--voxels", "0,0,0;1,0,0;1,1,0", "--subdiv", 2, "--pad"]),
    ("polycube-random", lambda: hexproof.generate.polycube(random=6, seed=7), ["polycube", "--random", 6, "--seed", 7]),
    ("tetsplit", lambda: hexproof.generate.tetsplit("sphere"), ["tetsplit", "--shape", "sphere"]),
    ("octree", lambda: hexproof.generate.octree("torus", levels=1, resolution=3),
     ["octree", "--shape", "torus", "--levels", 1, "--resolution", 3]),
    ("sweep-square", lambda: hexproof.generate.sweep(cross_section=2, steps=8, quarter_turns=2),
     ["sweep", "--cross-section", 2, "--steps", 8, "--quarter-turns", 2]),
    ("sweep-disk", lambda: hexproof.generate.sweep(base="disk", size=2, layers=3, twist=10),
     ["sweep", "--base", "disk", "--size", 2, "--layers", 3, "--twist", 10]),
    ("sweep-revolve", lambda: hexproof.generate.sweep(base="annulus", size=1, revolve_steps=6, angle=180),
     ["sweep", "--base", "annulus", "--size", 1, "--revolve-steps", 6, "--angle", 180]),
    ("sweep-fan", lambda: hexproof.generate.sweep(fan=5, layers=2), ["sweep", "--fan", 5, "--layers", 2]),
]
# Operations on the grid 3 x 3 x 2 (written to grid.vtu for the command line).
OPERATIONS = [
    ("pillow-all", lambda g: hexproof.generate.pillow(g, all=True), ["pillow", "--all"]),
    ("pillow-box", lambda g: hexproof.generate.pillow(g, box=(0, 0, 0, 2, 2, 1), smooth=1),
     ["pillow", "--box", "0,0,0,2,2,1", "--smooth", 1]),
    ("graft", lambda g: hexproof.generate.graft(g, sphere=(1.5, 1.5, 2, 1)), ["graft", "--sphere", "1.5,1.5,2,1"]),
    ("dice-edge", lambda g: hexproof.generate.dice(g, edge=(0, 1), times=3), ["dice", "--edge", "0,1", "--times", 3]),
    ("dice-all", lambda g: hexproof.generate.dice(g, all=True), ["dice", "--all"]),
    ("extract", lambda g: hexproof.generate.extract(g, (0, 1)), ["extract", "--edge", "0,1"]),
    ("relabel", lambda g: hexproof.generate.relabel(g, seed=3), ["relabel", "--seed", 3]),
    ("perturb", lambda g: hexproof.generate.perturb(g, amplitude=0.3, seed=4),
     ["perturb", "--amplitude", 0.3, "--seed", 4]),
    ("mirror", lambda g: hexproof.generate.mirror(g, axis="y"), ["mirror", "--axis", "y"]),
]


@pytest.mark.parametrize("name,make,args", GENERATED, ids=[g[0] for g in GENERATED])
def test_generated_mesh_report_equals_cli(tmp_path, cli, name, make, args):
    check_generated(tmp_path, cli, make(), ["generate", *args])


@pytest.mark.parametrize("name,operate,args", OPERATIONS, ids=[o[0] for o in OPERATIONS])
def test_operation_report_equals_cli(tmp_path, cli, name, operate, args):
    grid = hexproof.generate.grid(3, 3, 2)
    source = tmp_path / "grid.vtu"
    hexproof.write(grid, source)
    check_generated(tmp_path, cli, operate(grid), ["generate", args[0], source, *args[1:]])


def check_generated(tmp_path, cli, mesh, generate_args):
    out = tmp_path / "cli.vtu"
    done = subprocess.run([str(cli), *map(str, generate_args), "-o", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert hexproof.read(out) == mesh, "the module and the command line generate different meshes"
    mine = tmp_path / "module.vtu"
    hexproof.write(mesh, mine)
    assert dict(hexproof.analyze(mesh)) == cli_json("analyze", mine, "--json", "-")
