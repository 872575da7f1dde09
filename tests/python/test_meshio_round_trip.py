"""hexproof <-> meshio: vertices, hexes and cell data survive to_meshio, a file written and read
by meshio, and from_meshio."""
import numpy as np
import pytest

import hexproof

meshio = pytest.importorskip("meshio")


def test_round_trip_through_a_meshio_file(tmp_path):
    m = hexproof.generate.perturb(hexproof.generate.polycube([(0, 0, 0), (1, 0, 0), (0, 1, 0)], subdiv=2), seed=5)
    r = hexproof.analyze(m)
    weight = np.linspace(0.0, 1.0, m.hex_count)
    mm = hexproof.to_meshio(m, cell_data={"weight": weight}, point_data={"id": np.arange(m.vertex_count)}, report=r)
    path = tmp_path / "m.vtu"
    meshio.write(path, mm)
    back, data = hexproof.from_meshio(meshio.read(path), cell_data=True)
    assert back == m
    assert np.array_equal(back.vertices, m.vertices) and np.array_equal(back.hexes, m.hexes)
    assert np.array_equal(data["weight"], weight)
    assert np.array_equal(data["component"], r.arrays["hex_component"])
    assert np.array_equal(data["sheet_y"], r.arrays["hex_sheet"][:, 1])
    assert dict(hexproof.analyze(back)) == dict(r)


def test_from_meshio_skips_surface_cells_and_refuses_other_volumes():
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    hexes = np.arange(8).reshape(1, 8)
    mm = meshio.Mesh(points, [("quad", np.array([[0, 1, 2, 3]])), ("hexahedron", hexes)])
    assert hexproof.from_meshio(mm) == hexproof.Mesh(points, hexes)
    with pytest.raises(ValueError, match="block 1 holds tetra cells"):
        hexproof.from_meshio(meshio.Mesh(points, [("hexahedron", hexes), ("tetra", np.array([[0, 1, 3, 4]]))]))


def test_meshio_mesh_with_bad_ids_raises_the_mesh_message():
    points = np.zeros((4, 3))
    with pytest.raises(ValueError, match="hex 0 references vertex 4 but the mesh has 4"):
        hexproof.from_meshio(meshio.Mesh(points, [("hexahedron", np.arange(8).reshape(1, 8) % 5)]))
