"""Shared helpers of the Python module's tests: where the CLI and the corpora are, and the
CLI's JSON reports to compare the module with. Run by ctest (python_module, label python),
which sets PYTHONPATH to build/python and the paths below."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("HEXPROOF_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("HEXPROOF_BINARY", SOURCE_DIR / "build" / "hexproof"))
SHARED_CORPUS = pathlib.Path(os.environ.get("HEXPROOF_SHARED_CORPUS", SOURCE_DIR.parent / "shared" / "corpus"))
MESH_SUFFIXES = (".mesh", ".vtk", ".vtu", ".ovm")


def corpus_meshes(folder):
    """Every mesh file below `folder`, sorted (as tests/support/test_meshes.cpp lists them)."""
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.rglob("*") if p.is_file() and p.suffix in MESH_SUFFIXES)


def start_cli(*args):
    """Starts `hexproof ARGS` (JSON on stdout); finish_cli collects it. Started before the
    module's own run so that both work at the same time."""
    return subprocess.Popen([str(BINARY), *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)


# 0 valid, 1 invalid, 3 refused (cli/exit_codes.h): each still writes its JSON report.
def finish_cli(proc, allowed=(0, 1, 3)):
    out, err = proc.communicate(timeout=300)
    assert proc.returncode in allowed, f"{proc.args}: exit {proc.returncode}: {err.decode()}"
    doc = json.loads(out)
    doc.pop("file", None)
    doc.pop("format", None)
    return doc


def cli_json(*args, allowed=(0, 1, 3)):
    return finish_cli(start_cli(*args), allowed)


@pytest.fixture(scope="session")
def cli():
    if not BINARY.exists():
        pytest.fail(f"the hexproof binary {BINARY} is missing (build the hexproof target)")
    return BINARY
