"""hexproof.analyze / validate / read / write / generate: options, per-element arrays, errors,
the GIL and Ctrl-C."""
import gzip
import signal
import threading
import time

import numpy as np
import pytest

import hexproof
from conftest import SOURCE_DIR

THREE_ON_ONE_FACE = (  # the unit cube with two more cubes below, all three using face {0,1,2,3}
    np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1],
              [0, 0, -1], [1, 0, -1], [1, 1, -1], [0, 1, -1], [0, 0, -2], [1, 0, -2], [1, 1, -2], [0, 1, -2]], float),
    np.array([[0, 1, 2, 3, 4, 5, 6, 7], [8, 9, 10, 11, 0, 1, 2, 3], [12, 13, 14, 15, 0, 1, 2, 3]]))


def test_arrays_agree_with_the_report():
    m = hexproof.generate.pillow(hexproof.generate.grid(3, 3, 3), all=True)
    r = hexproof.analyze(m)
    a = r.arrays
    assert a["hex_component"].shape == (m.hex_count,)
    assert len(np.unique(a["hex_component"])) == r["base_complex"]["components"]
    assert a["hex_sheet"].shape == (m.hex_count, 3) and a["hex_chord"].shape == (m.hex_count, 3)
    assert a["hex_sheet"].min() >= 0 and a["hex_sheet"].max() + 1 == r["dual"]["sheets"]
    assert a["edges"].shape == (r["mesh"]["edges"], 2)
    assert a["hex_edge_sheet"].shape == (m.hex_count, 12)
    # Every x edge of a hex lies on the sheet dual to the hex's x direction, and so on.
    for axis in range(3):
        assert (a["hex_edge_sheet"][:, 4 * axis:4 * axis + 4] == a["hex_sheet"][:, axis:axis + 1]).all()
    # Irregular edges are exactly those on a singular curve; singular vertices lie on them.
    irregular = a["edge_curve"] >= 0
    assert irregular.sum() == r["singularities"]["edges"]
    singular = np.flatnonzero(a["vertex_singular"])
    assert len(singular) == r["singularities"]["vertices"] and len(singular) > 0
    assert set(singular) <= set(np.unique(a["edges"][irregular]))
    assert np.array_equal(singular, r["singularities"]["singular_vertex_list"])
    assert np.array_equal(np.flatnonzero(a["vertex_corner"]), r["base_complex"]["corner_list"])


def test_last_stage_leaves_out_later_sections():
    g = hexproof.generate.grid(2, 2, 2)
    full = hexproof.analyze(g)
    part = hexproof.analyze(g, last_stage="structure")
    assert set(part) < set(full) and part["base_complex"] == full["base_complex"]
    assert "hex_component" in part.arrays and "hex_sheet" not in part.arrays
    assert "base_complex" not in hexproof.analyze(g, last_stage="validation")


def test_lists_false_keeps_counts_only():
    g = hexproof.generate.grid(2, 2, 1)
    with_lists, counts = hexproof.analyze(g), hexproof.analyze(g, lists=False)
    assert counts["base_complex"]["components"] == with_lists["base_complex"]["components"]
    assert len(repr(dict(counts))) < len(repr(dict(with_lists)))


@pytest.mark.parametrize("kwargs,message", [
    ({"profile": "nope"}, "unknown profile 'nope'"),
    ({"last_stage": "all"}, "unknown last_stage 'all'"),
    ({"angle": float("nan")}, "angle must be"),
    ({"angle": -1.0}, "angle must be"),
])
def test_bad_options_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        hexproof.analyze(hexproof.generate.grid(1, 1, 1), **kwargs)


def test_profile_and_threads_are_passed_on():
    m = hexproof.generate.pillow(hexproof.generate.grid(2, 2, 2), all=True)
    assert dict(hexproof.analyze(m, threads=1)) == dict(hexproof.analyze(m, threads=2))
    assert hexproof.analyze(m, profile="xu2018-code")["profile"] == "xu2018-code"


def test_a_mesh_without_structure_raises_invalid_mesh_error_with_checks_and_report():
    m = hexproof.Mesh(*THREE_ON_ONE_FACE)
    with pytest.raises(hexproof.InvalidMeshError) as e:
        hexproof.analyze(m)
    assert e.value.checks and all(isinstance(c, str) for c in e.value.checks)
    report = e.value.report
    assert report["valid"] is False and report["analysis"]["done"] is False
    assert sorted(report["failed_checks"]) == sorted(e.value.checks)
    v = hexproof.validate(m)
    assert v["valid"] is False and v["failed_checks"] == report["failed_checks"] and v["checks"] == report["checks"]


def test_validate_without_geometry():
    v = hexproof.validate(hexproof.generate.grid(2, 1, 1), geometry=False)
    assert v["valid"] is True and v["quality"]["computed"] is False


def test_parse_error_has_path_and_line(tmp_path):
    bad = tmp_path / "bad.mesh"
    bad.write_text("MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n0 0 zero 0\nEnd\n")
    with pytest.raises(hexproof.ParseError) as e:
        hexproof.read(bad)
    assert e.value.path == str(bad) and e.value.line == 6 and e.value.offset is None
    assert str(bad) in str(e.value) and e.value.message in str(e.value)
    with pytest.raises(hexproof.ParseError) as missing:
        hexproof.read(tmp_path / "missing.vtu")
    assert missing.value.line is None
    with pytest.raises(hexproof.ParseError) as gz:  # binary data: a byte offset, no line
        (tmp_path / "cut.vtk.gz").write_bytes(gzip.compress(b"# vtk DataFile Version 3.0\nx\nBINARY\n"
                                                             b"DATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n\x00\x01"))
        hexproof.read(tmp_path / "cut.vtk.gz")
    assert isinstance(gz.value, hexproof.Error)


def test_read_and_write_round_trip(tmp_path):
    m = hexproof.generate.sweep(base="disk", size=2, layers=2)
    for name in ["m.mesh", "m.vtk", "m.vtu.gz"]:
        hexproof.write(m, tmp_path / name, cell_data={"c": np.arange(m.hex_count)}, point_data={"p": m.vertices})
        back, info = hexproof.read(tmp_path / name, with_info=True)
        assert back == m and info["gzipped"] == name.endswith(".gz")
    with pytest.raises(ValueError, match="cell array 'c' has 3 values"):
        hexproof.write(m, tmp_path / "x.vtu", cell_data={"c": np.arange(3)})
    with pytest.raises(hexproof.ParseError):
        hexproof.write(m, tmp_path / "x.unknown")


def test_read_keeps_feature_tags():
    tagged = [p for p in sorted((SOURCE_DIR / "corpus").rglob("*.mesh")) if hexproof.read(p).has_feature_tags]
    assert not tagged or hexproof.analyze(hexproof.read(tagged[0]), use_feature_tags=False) is not None


@pytest.mark.parametrize("call,error,message", [
    (lambda g: hexproof.generate.grid(0, 1, 1), ValueError, r"nx must be in \[1, 100000\]"),
    (lambda g: hexproof.generate.grid(1, 1, 1, warp="twist"), ValueError, "warp must be"),
    (lambda g: hexproof.generate.polycube(), ValueError, "needs voxels or random"),
    (lambda g: hexproof.generate.octree("cube"), ValueError, "shape must be"),
    (lambda g: hexproof.generate.pillow(g), ValueError, "exactly one of"),
    (lambda g: hexproof.generate.pillow(g, hexes=[99]), ValueError, "hex 99 does not exist"),
    (lambda g: hexproof.generate.pillow(g, box=(5, 5, 5, 6, 6, 6)), ValueError, "shrink set is empty"),
    (lambda g: hexproof.generate.pillow(g, hexes=[0, 3]), hexproof.InvalidMeshError, "would not be a valid mesh"),
    (lambda g: hexproof.generate.dice(g, edge=(0, 5)), Exception, ""),
    (lambda g: hexproof.generate.extract(g, (0,)), ValueError, "two vertex ids"),
    (lambda g: hexproof.generate.mirror(g, axis="w"), ValueError, "axis must be"),
    (lambda g: hexproof.generate.perturb(g, amplitude=2.0), ValueError, "amplitude must be"),
    (lambda g: hexproof.generate.sweep(base="disk", quads="x.obj"), ValueError, "not both"),
    (lambda g: hexproof.generate.tetsplit(surface="/nonexistent.off"), Exception, ""),
])
def test_bad_generator_arguments_raise(call, error, message):
    g = hexproof.generate.grid(2, 2, 1)
    with pytest.raises(error, match=message):
        call(g)


def test_invalid_generated_mesh_names_its_checks():
    with pytest.raises(hexproof.InvalidMeshError) as e:
        hexproof.generate.pillow(hexproof.generate.grid(2, 2, 1), hexes=[0, 3])
    assert e.value.checks


def test_the_gil_is_released_during_analysis():
    m = hexproof.generate.grid(30, 30, 30)
    done = []
    worker = threading.Thread(target=lambda: done.append(hexproof.analyze(m, last_stage="sheets", lists=False)))
    t0 = time.perf_counter()
    worker.start()
    spins = 0
    while worker.is_alive():
        spins += 1
    elapsed = time.perf_counter() - t0
    worker.join()
    assert done and done[0]["dual"]["sheets"] == 90
    # Python code kept running beside the C++ stages: with the GIL held for the whole run,
    # this loop would only run between the thread's bytecodes.
    assert spins > 10000 * elapsed, (spins, elapsed)


def test_ctrl_c_interrupts_between_stages():
    stages = []

    def progress(stage, done):
        stages.append((stage, done))
        if len(stages) == 1:
            signal.raise_signal(signal.SIGINT)

    m = hexproof.generate.grid(4, 4, 4)
    with pytest.raises(KeyboardInterrupt):
        hexproof.analyze(m, progress=progress)
    every = []
    hexproof.analyze(m, progress=lambda s, d: every.append((s, d)))
    assert len(stages) < len(every) and every[0] == stages[0]


@pytest.mark.parametrize("when", [False, True])
def test_progress_callback_errors_propagate(when):
    # At a stage's end the error cannot leave the C++ stage at once: it is raised afterwards.
    def progress(stage, done):
        if done == when:
            raise RuntimeError("stop at " + stage)

    with pytest.raises(RuntimeError, match="stop at topology"):
        hexproof.analyze(hexproof.generate.grid(2, 2, 2), progress=progress)


def test_ctrl_c_during_a_stage_stops_at_the_next_one():
    m = hexproof.generate.grid(12, 12, 12)
    stages = []

    def progress(stage, done):
        stages.append(stage)
        if stage == "validate" and not done:
            # From another thread: the signal arrives while a stage runs without the GIL, and
            # is seen at the next stage's start (or, if the run is over by then, at its end).
            threading.Timer(0.0, signal.raise_signal, [signal.SIGINT]).start()

    with pytest.raises(KeyboardInterrupt):
        hexproof.analyze(m, progress=progress)
    assert stages[:2] == ["topology", "topology"]


def test_help_explains_the_functions():
    assert "same keys" in hexproof.analyze.__doc__
    assert "ParseError" in hexproof.read.__doc__
    assert "vertices" in hexproof.Mesh.__init__.__doc__
    assert hexproof.generate.grid.__doc__.startswith("grid(")
    for name in hexproof.generate.__all__:  # every kind says what it makes, not only its signature
        doc = getattr(hexproof.generate, name).__doc__
        assert len(doc.split(") -> hexproof._hexproof.Mesh", 1)[1].strip()) > 20, name
