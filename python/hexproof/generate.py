"""Synthetic meshes and sheet operations: every kind of ``hexproof generate`` as a function with
the same parameters and defaults (see ``hexproof generate KIND --help`` and docs/python.md).

Generators: ``grid(nx, ny, nz, warp="none")``, ``polycube(voxels, *, random, seed, subdiv, pad)``,
``tetsplit(shape, *, surface, max_volume, quality)``, ``octree(shape, *, surface, levels,
resolution, margin)``, ``sweep(*, base, quads, size, fan, layers, height, direction,
revolve_steps, angle, twist, radius, cross_section, steps, quarter_turns)``.

Operations on a mesh: ``pillow(mesh, *, all, hexes, box, sphere, inset, smooth)``,
``graft(mesh, *, box, sphere, inset, smooth)``, ``cut(mesh, surface, *, layers, smooth, inset)``,
``dice(mesh, *, times, edge, all)``, ``extract(mesh, edge)``, ``relabel(mesh, *, seed)``,
``perturb(mesh, *, amplitude, seed)``, ``mirror(mesh, *, axis)``.

Bad parameters raise ValueError; operations whose result would not be a valid mesh raise
hexproof.InvalidMeshError with the failed checks.
"""

from ._hexproof import _generate as _g

grid, polycube, tetsplit, octree, sweep = _g.grid, _g.polycube, _g.tetsplit, _g.octree, _g.sweep
pillow, graft, cut, dice, extract = _g.pillow, _g.graft, _g.cut, _g.dice, _g.extract
relabel, perturb, mirror = _g.relabel, _g.perturb, _g.mirror

__all__ = ["grid", "polycube", "tetsplit", "octree", "sweep", "pillow", "graft", "cut", "dice", "extract",
           "relabel", "perturb", "mirror"]
