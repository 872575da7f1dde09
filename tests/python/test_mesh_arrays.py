"""hexproof.Mesh from NumPy arrays: what it accepts, what it refuses (with hexproof's
messages, never a crash), the cost of construction, and the views it hands back."""
import time

import numpy as np
import pytest

import hexproof

CUBE_VERTICES = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
                         dtype=np.float64)
CUBE_HEX = np.arange(8).reshape(1, 8)


@pytest.mark.parametrize("dtype", [np.int32, np.int64, np.uint32, np.uint64, np.int16, np.uint8])
def test_integer_dtypes_are_accepted(dtype):
    m = hexproof.Mesh(CUBE_VERTICES, CUBE_HEX.astype(dtype))
    assert (m.vertex_count, m.hex_count) == (8, 1)
    assert m.hexes.tolist() == [list(range(8))]
    assert m.vertices.tolist() == CUBE_VERTICES.tolist()


def test_non_contiguous_and_other_float_arrays_are_converted():
    v = np.asfortranarray(CUBE_VERTICES.astype(np.float32))
    h = np.asfortranarray(np.arange(8, dtype=np.int64).reshape(1, 8))
    assert hexproof.Mesh(v, h) == hexproof.Mesh(CUBE_VERTICES, CUBE_HEX)
    assert hexproof.Mesh(CUBE_VERTICES.tolist(), CUBE_HEX.tolist()) == hexproof.Mesh(CUBE_VERTICES, CUBE_HEX)


def test_views_are_read_only_and_share_the_mesh_storage():
    m = hexproof.Mesh(CUBE_VERTICES, CUBE_HEX)
    v1, v2 = m.vertices, m.vertices
    assert np.shares_memory(v1, v2) and np.shares_memory(m.hexes, m.hexes)
    assert v1.dtype == np.float64 and m.hexes.dtype == np.uint32
    with pytest.raises(ValueError):
        v1[0, 0] = 5.0
    del m  # the view keeps the mesh alive
    assert v1[1].tolist() == [1.0, 0.0, 0.0]


@pytest.mark.parametrize("vertices,hexes,message", [
    (np.zeros((8, 2)), CUBE_HEX, r"vertices must be an \(n, 3\) array, got shape \(8, 2\)"),
    (np.zeros(24), CUBE_HEX, r"vertices must be an \(n, 3\) array, got shape \(24,\)"),
    (CUBE_VERTICES, np.arange(8), r"hexes must be an \(n, 8\) array, got shape \(8,\)"),
    (CUBE_VERTICES, CUBE_HEX.reshape(1, 2, 4), r"hexes must be an \(n, 8\) array, got shape \(1, 2, 4\)"),
    (CUBE_VERTICES, CUBE_HEX.astype(np.float64), "hexes must hold integers"),
    (CUBE_VERTICES.astype(np.complex128), CUBE_HEX, "vertices must hold real numbers"),
    (np.array([["a", "b", "c"]] * 8), CUBE_HEX, "vertices must hold real numbers"),
    (CUBE_VERTICES, CUBE_HEX + 1, "hex 0 references vertex 8 but the mesh has 8"),
    (CUBE_VERTICES, CUBE_HEX - 1, "hex 0 references vertex -1 but the mesh has 8"),
    (CUBE_VERTICES, np.full((1, 8), 2**40), "hex 0 references vertex 1099511627776 but the mesh has 8"),
    (CUBE_VERTICES[:0], CUBE_HEX, "hex 0 references vertex 0 but the mesh has 0"),
])
def test_bad_arrays_raise_value_error(vertices, hexes, message):
    with pytest.raises(ValueError, match=message):
        hexproof.Mesh(vertices, hexes)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_coordinates_raise_the_writer_message(bad):
    v = CUBE_VERTICES.copy()
    v[5, 2] = bad
    with pytest.raises(ValueError, match="vertex 5 has a non-finite coordinate"):
        hexproof.Mesh(v, CUBE_HEX)


def test_objects_that_are_not_arrays_raise():
    with pytest.raises(ValueError, match=r"vertices must be an \(n, 3\) array, got shape \(\)"):
        hexproof.Mesh(None, CUBE_HEX)
    with pytest.raises(ValueError):
        hexproof.Mesh([[0, 0], [1]], CUBE_HEX)


def test_empty_mesh_is_a_mesh():
    m = hexproof.Mesh(np.zeros((0, 3)), np.zeros((0, 8), dtype=np.int64))
    assert (m.vertex_count, m.hex_count) == (0, 0)
    assert m.vertices.shape == (0, 3) and m.hexes.shape == (0, 8)


def test_construction_is_a_small_part_of_the_analysis():
    # A Mesh copies its arrays once (a HexMesh owns its storage): on a 1M-hex grid that copy
    # must stay well under the cost of analysing it (here: the validation stage alone).
    g = hexproof.generate.grid(100, 100, 100)
    vertices, hexes64, hexes32 = np.array(g.vertices), g.hexes.astype(np.int64), g.hexes.astype(np.int32)
    t0 = time.perf_counter()
    m64 = hexproof.Mesh(vertices, hexes64)
    t1 = time.perf_counter()
    m32 = hexproof.Mesh(vertices, hexes32)
    t2 = time.perf_counter()
    r = hexproof.analyze(m32, last_stage="validation", lists=False)
    t3 = time.perf_counter()
    assert m64 == g and m32 == g and r["valid"]
    assert max(t1 - t0, t2 - t1) < 0.2 * (t3 - t2), (t1 - t0, t2 - t1, t3 - t2)
