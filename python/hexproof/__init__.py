"""hexproof: the structure of hexahedral meshes, from Python.

The same C++ pipeline as the ``hexproof`` command line: read or build a mesh, analyse it
(singularities, base complex, sheets, relations, matrix, main sheets, dual surfaces, chords,
constraints) and get the report ``hexproof analyze --json`` writes, as Python objects, with the
per-element results as NumPy arrays.

>>> import hexproof
>>> m = hexproof.generate.grid(4, 3, 2)
>>> r = hexproof.analyze(m)
>>> r["base_complex"]["components"]
1

See docs/python.md for the whole API.
"""

from __future__ import annotations

import os
from typing import Any, Callable, Dict, Mapping, Optional, Tuple, Union

import numpy as np

from . import _hexproof
from ._hexproof import Error, InvalidMeshError, Mesh, ParseError
from . import generate

__all__ = [
    "Mesh", "Report", "Error", "ParseError", "InvalidMeshError",
    "read", "write", "analyze", "validate", "generate", "from_meshio", "to_meshio",
]

PathLike = Union[str, "os.PathLike[str]"]


class Report(dict):
    """The JSON report of ``hexproof analyze --json`` (without ``file`` and ``format``) as a dict.

    Besides the keys of the report it has:

    - ``arrays``: per-element results as NumPy arrays (computed on first use), see
      docs/python.md: ``hex_component``, ``hex_sheet``, ``hex_chord``, ``hex_edge_sheet``,
      ``edges``, ``hex_edges``, ``edge_valence``, ``edge_curve``, ``edge_link``,
      ``edge_sheet``, ``vertex_singular``, ``vertex_corner``. Ids are int64, -1 meaning none.
    - ``summary``: the text ``hexproof analyze`` prints after its ``file:`` line.
    - ``analysis``: the underlying C++ analysis object.
    """

    def __init__(self, analysis: Any, lists: bool) -> None:
        super().__init__(analysis.report(lists))
        self.analysis = analysis
        self._arrays: Optional[Dict[str, np.ndarray]] = None

    @property
    def arrays(self) -> Dict[str, np.ndarray]:
        if self._arrays is None:
            a = dict(self.analysis.arrays())
            if "edge_sheet" in a:
                a["hex_edge_sheet"] = a["edge_sheet"][a["hex_edges"]]
            self._arrays = a
        return self._arrays

    @property
    def summary(self) -> str:
        return self.analysis.summary()


def read(path: PathLike, with_info: bool = False) -> Union[Mesh, Tuple[Mesh, Dict[str, Any]]]:
    """Read a mesh file (.mesh, .vtk, .vtu, .ovm, optionally .gz) with hexproof's readers.

    With ``with_info`` returns ``(mesh, info)`` where info has ``format`` (as in the JSON
    report), ``gzipped`` and ``skipped`` (sections the reader skipped). Raises
    :class:`ParseError` (with ``path``, ``line`` or ``offset``, ``message``) when the file
    cannot be read. Feature tags of Medit files are kept for :func:`analyze`.
    """
    mesh, info = _hexproof._read(os.fspath(path))
    return (mesh, info) if with_info else mesh


def write(mesh: Mesh, path: PathLike, point_data: Optional[Mapping[str, Any]] = None,
          cell_data: Optional[Mapping[str, Any]] = None) -> None:
    """Write a mesh; the format comes from the extension (.mesh, .vtk, .vtu, + .gz).

    ``point_data`` / ``cell_data`` map names to arrays of one value (or one row) per vertex /
    hex, written to .vtu and .vtk files (integers as Int64, the rest as Float64). Raises
    ParseError for an unknown extension and ValueError for fields of the wrong length.
    """
    _hexproof._write(mesh, os.fspath(path), dict(point_data or {}), dict(cell_data or {}))


def analyze(mesh: Mesh, *, lists: bool = True, profile: str = "paper", last_stage: str = "constraints",
            angle: float = 30.0, use_feature_tags: bool = True, threads: int = 0,
            progress: Optional[Callable[[str, bool], None]] = None) -> Report:
    """Run hexproof's whole pipeline on ``mesh`` and return its :class:`Report`.

    The report has the same keys and values as ``hexproof analyze --json`` (minus ``file``
    and ``format``); ``lists=False`` is ``--no-lists`` (counts and per-sheet summaries only).

    - ``profile``: ``"paper"`` or ``"xu2018-code"`` (definition profile of the matrix).
    - ``last_stage``: stop after ``"validation"``, ``"structure"``, ``"sheets"``,
      ``"dual_surfaces"`` or ``"constraints"`` (everything, the default).
    - ``angle``: feature angle of the constraints, in degrees; ``use_feature_tags=False`` is
      ``--no-tags``.
    - ``threads``: worker threads (0: every core); results never depend on it.
    - ``progress``: called as ``progress(stage, done)`` when a stage starts and ends.

    The GIL is released while the stages run; Ctrl-C interrupts between stages
    (KeyboardInterrupt). A mesh on which the structure is not defined raises
    :class:`InvalidMeshError`, whose ``checks`` names the failed checks and whose ``report``
    is the (validation) report the command line writes for it. A mesh that is analysable but
    fails a check is analysed: see ``report["validation"]``.
    """
    a = _hexproof._analyze(mesh, profile, last_stage, float(angle), bool(use_feature_tags), int(threads), progress)
    report = Report(a, lists)
    if not a.analysed and a.refusal:
        _hexproof._raise_invalid("cannot analyse the mesh: " + a.refusal, a.failed_checks(), report)
    return report


def validate(mesh: Mesh, geometry: bool = True) -> Dict[str, Any]:
    """Run the validity checks (``hexproof validate --json``): counts, checks with examples,
    Euler characteristics and quality statistics. ``geometry=False`` skips the geometric
    checks. Never raises for a bad mesh: defects are failed checks."""
    return _hexproof._validate(mesh, bool(geometry))


_LOWER_DIMENSIONAL = {"vertex", "line", "line3", "triangle", "triangle6", "quad", "quad8", "quad9", "polygon"}


def from_meshio(mm: Any, cell_data: bool = False) -> Union[Mesh, Tuple[Mesh, Dict[str, np.ndarray]]]:
    """A :class:`Mesh` from a ``meshio.Mesh``: its points and every ``hexahedron`` block.

    Lower-dimensional cells (vertices, lines, triangles, quads) are ignored; other volume
    cells raise ValueError. With ``cell_data`` returns ``(mesh, data)``, ``data`` holding each
    cell-data array restricted to the hex blocks, in hex order.
    """
    hexes = []
    data: Dict[str, list] = {name: [] for name in mm.cell_data}
    for i, block in enumerate(mm.cells):
        if block.type == "hexahedron":
            hexes.append(np.asarray(block.data))
            for name in data:
                data[name].append(np.asarray(mm.cell_data[name][i]))
        elif block.type not in _LOWER_DIMENSIONAL:
            raise ValueError(f"meshio cell block {i} holds {block.type} cells; hexproof reads hexahedra only")
    h = np.concatenate(hexes) if hexes else np.zeros((0, 8), dtype=np.int64)
    mesh = Mesh(np.asarray(mm.points, dtype=np.float64), h)
    if not cell_data:
        return mesh
    return mesh, {name: np.concatenate(parts) for name, parts in data.items() if parts}


def to_meshio(mesh: Mesh, cell_data: Optional[Mapping[str, Any]] = None,
              point_data: Optional[Mapping[str, Any]] = None, report: Optional[Report] = None) -> Any:
    """A ``meshio.Mesh`` with one ``hexahedron`` block. ``cell_data`` / ``point_data`` map
    names to one value per hex / vertex; with ``report`` (from :func:`analyze`) the cell data
    also gets ``component`` (base-complex component of each hex) and ``sheet_x``, ``sheet_y``,
    ``sheet_z`` (the sheet dual to each hex direction) when those stages were run."""
    import meshio

    cells = {name: [np.asarray(values)] for name, values in (cell_data or {}).items()}
    if report is not None:
        arrays = report.arrays
        if "hex_component" in arrays:
            cells.setdefault("component", [arrays["hex_component"]])
        if "hex_sheet" in arrays:
            for axis, name in enumerate(("sheet_x", "sheet_y", "sheet_z")):
                cells.setdefault(name, [np.ascontiguousarray(arrays["hex_sheet"][:, axis])])
    return meshio.Mesh(np.array(mesh.vertices), [("hexahedron", mesh.hexes.astype(np.int64))],
                       point_data={k: np.asarray(v) for k, v in (point_data or {}).items()}, cell_data=cells)
