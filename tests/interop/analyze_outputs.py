#!/usr/bin/env python3
"""Checks `hexproof analyze` outputs with tools hexproof did not write.

usage: analyze_outputs.py HEXPROOF MESH SCHEMA

- the JSON report validates against docs/report.schema.json (python3-jsonschema);
- two runs give the same bytes (deterministic output);
- base_complex.vtu, singularities.vtu, sheets.vtu, dual_surfaces.vtu, dual_surfaces_coarse.vtu
  and chords.vtu open with VTK's own XML reader (python3-vtk9), with the counts and arrays the
  report promises; the matrix SVGs parse and match the report; PNG copies exist when
  rsvg-convert is installed.
Prints 'N passed, M failed'.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import xml.etree.ElementTree as ET

import jsonschema
import vtk


def main(argv):
    binary, mesh, schema_path = argv[1], argv[2], argv[3]
    passed = failed = 0

    def check(ok, what):
        nonlocal passed, failed
        if ok:
            passed += 1
        else:
            failed += 1
            print("FAILED:", what)

    schema = json.load(open(schema_path))
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        runs = [subprocess.run([binary, "analyze", mesh, "--json", "-", "--out", out], capture_output=True) for _ in range(2)]
        check(runs[0].returncode == 0, f"analyze exit code {runs[0].returncode}: {runs[0].stderr.decode()}")
        check(runs[0].stdout == runs[1].stdout, "two runs give different JSON")
        report = json.loads(runs[0].stdout)
        try:
            jsonschema.validate(report, schema)
            check(True, "")
        except jsonschema.ValidationError as e:
            check(False, f"analyze report does not match the schema: {e.message} at {list(e.path)}")
        # The off-diagonal norms from the listed entries ([Xu18] Table 1's ||M||_F reading).
        entries = {(r["a"], r["b"]): r["m"] for r in report["relations"]["list"]}
        main_ids = set(report["main_sheets"]["ids"])
        off_all = math.sqrt(2 * sum(m * m for m in entries.values()))
        off_main = math.sqrt(2 * sum(m * m for (a, b), m in entries.items() if a in main_ids and b in main_ids))
        cx = report["complexity"]
        check(math.isclose(cx["off_diagonal"], off_all, rel_tol=1e-9, abs_tol=1e-12), "complexity.off_diagonal")
        check(math.isclose(cx["main_off_diagonal"], off_main, rel_tol=1e-9, abs_tol=1e-12), "complexity.main_off_diagonal")
        check(cx["off_diagonal"] <= cx["all"] + 1e-12, "off-diagonal norm at most the full one")
        validate = subprocess.run([binary, "validate", mesh, "--json", "-"], capture_output=True)
        try:
            jsonschema.validate(json.loads(validate.stdout), schema)
            check(True, "")
        except jsonschema.ValidationError as e:
            check(False, f"validate report does not match the schema: {e.message}")

        def read(name):
            r = vtk.vtkXMLUnstructuredGridReader()
            r.SetFileName(os.path.join(out, name))
            r.Update()
            return r.GetOutput()

        grid = read("base_complex.vtu")
        check(grid.GetNumberOfCells() == report["mesh"]["hexes"], "base_complex.vtu cell count")
        check(grid.GetNumberOfPoints() == report["mesh"]["vertices"], "base_complex.vtu point count")
        comp = grid.GetCellData().GetArray("component")
        check(comp is not None and grid.GetCellData().GetArray("singular_edge_count") is not None, "base_complex.vtu arrays")
        if comp is not None:
            values = {int(comp.GetValue(i)) for i in range(comp.GetNumberOfTuples())}
            check(len(values) == report["base_complex"]["components"], "component ids in base_complex.vtu")
        check(all(grid.GetCellType(i) == vtk.VTK_HEXAHEDRON for i in range(grid.GetNumberOfCells())), "hexahedron cells")
        lines = read("singularities.vtu")
        check(lines.GetNumberOfCells() == report["singularities"]["curve_count"], "singularities.vtu one polyline per curve")
        val = lines.GetCellData().GetArray("valence")
        check(val is not None, "singularities.vtu valence array")
        if val is not None:
            want = [c["valence"] for c in report["singularities"]["curves"]]
            check([int(val.GetValue(i)) for i in range(val.GetNumberOfTuples())] == want, "valence per curve")
        # The matrix views are well-formed SVG with one disk per nonzero off-diagonal entry (both
        # triangles), coloured by relation, and one diagonal square per sheet.
        ns = "{http://www.w3.org/2000/svg}"
        svg = ET.parse(os.path.join(out, "matrix.svg")).getroot()
        circles = [c for c in svg.iter(ns + "circle") if c.get("class")]
        kinds = {"adjacent": 0, "intersecting": 0, "hybrid": 0}
        for r in report["relations"]["list"]:
            kinds[r["kind"]] += 2
        check(len(circles) == sum(kinds.values()), f"matrix.svg: {len(circles)} disks for {sum(kinds.values())} entries")
        for k, n in kinds.items():
            check(sum(1 for c in circles if c.get("class") == k) == n, f"matrix.svg: {k} disks")
        squares = [r for r in svg.iter(ns + "rect") if r.get("class") == "diagonal"]
        check(len(squares) == report["sheets"]["count"], "matrix.svg: one diagonal square per sheet")
        main = ET.parse(os.path.join(out, "main_matrix.svg")).getroot()
        check(sum(1 for r in main.iter(ns + "rect") if r.get("class") == "diagonal") == report["main_sheets"]["count"],
              "main_matrix.svg: one diagonal square per main sheet")
        # The multi-level files.
        hexes = report["mesh"]["hexes"]
        sheets_vtu = read("sheets.vtu")
        check(sheets_vtu.GetNumberOfCells() == hexes, "sheets.vtu cell count")
        names = {sheets_vtu.GetCellData().GetArrayName(i) for i in range(sheets_vtu.GetCellData().GetNumberOfArrays())}
        want_names = {"main_sheet"} | {f"main_sheet_{s}" for s in report["main_sheets"]["ids"]}
        check(names == want_names, f"sheets.vtu arrays {sorted(names)}")
        fine = read("dual_surfaces.vtu")
        check(fine.GetNumberOfCells() == 3 * hexes, "dual_surfaces.vtu: three mid-quads per hex")
        check(all(fine.GetCellType(i) == vtk.VTK_QUAD for i in range(fine.GetNumberOfCells())), "dual_surfaces.vtu quads")
        sheet_arr = fine.GetCellData().GetArray("sheet")
        check(sheet_arr is not None and fine.GetCellData().GetArray("main") is not None, "dual_surfaces.vtu arrays")
        if sheet_arr is not None:
            seen = {int(sheet_arr.GetValue(i)) for i in range(sheet_arr.GetNumberOfTuples())}
            check(seen <= set(range(report["sheets"]["count"])) | {-1}, "dual_surfaces.vtu sheet ids")
        duals = report["dual_surfaces"]["list"]
        coarse = read("dual_surfaces_coarse.vtu")
        check(coarse.GetNumberOfCells() == sum(d["faces"] for d in duals), "dual_surfaces_coarse.vtu: one face per visit")
        carr = coarse.GetCellData().GetArray("sheet")
        if carr is not None:
            per_sheet = {}
            for i in range(carr.GetNumberOfTuples()):
                per_sheet[int(carr.GetValue(i))] = per_sheet.get(int(carr.GetValue(i)), 0) + 1
            check(all(per_sheet.get(d["sheet"], 0) == d["faces"] for d in duals), "coarse faces per sheet")
        else:
            check(False, "dual_surfaces_coarse.vtu sheet array")
        chords = read("chords.vtu")
        want_lines = sum(len(c["skeleton"]) for d in duals for c in d["chords"]["list"])
        check(chords.GetNumberOfCells() == want_lines, f"chords.vtu: {chords.GetNumberOfCells()} polylines, {want_lines} in the report")
        check(all(chords.GetCellData().GetArray(n) is not None for n in ("chord", "sheet", "main_chord")), "chords.vtu arrays")
        for s in report["main_sheets"]["ids"]:
            path = os.path.join(out, f"chord_matrix_sheet_{s}.svg")
            d = next(x for x in duals if x["sheet"] == s)
            root = ET.parse(path).getroot()
            check(sum(1 for r in root.iter(ns + "rect") if r.get("class") == "diagonal") == d["chords"]["count"],
                  f"chord_matrix_sheet_{s}.svg: one diagonal square per chord")
            disks = [c for c in root.iter(ns + "circle") if c.get("class")]
            check(len(disks) == 2 * d["chords"]["relations"]["count"], f"chord_matrix_sheet_{s}.svg: disks")
            if shutil.which("rsvg-convert"):
                check(os.path.getsize(path[:-4] + ".png") > 0, f"PNG copy of chord_matrix_sheet_{s}.svg")
        if shutil.which("rsvg-convert"):
            check(all(os.path.getsize(os.path.join(out, n)) > 0 for n in ("matrix.png", "main_matrix.png")), "PNG copies")
        md = open(os.path.join(out, "report.md")).read()
        check("![matrix of all sheets](matrix.svg)" in md and "main_matrix.svg" in md, "report.md embeds the matrix views")
        sections, current = {}, None
        for line in md.splitlines():
            if line.startswith("## "):
                current = line[3:].strip()
                sections[current] = 0
            elif current and line.startswith("| ") and line.split("|")[1].strip().isdigit():
                sections[current] += 1
        for title, key in (("Sheets", "sheets"), ("Relations", "relations"), ("Dual surfaces", "dual_surfaces")):
            want = min(report[key]["count"], 200)
            check(sections.get(title) == want, f"report.md: {sections.get(title)} rows under {title}, expected {want}")
        check("Constraints ([SJ08])" in sections, "report.md has the constraints section")
        features = read("features.vtu")
        check(features.GetNumberOfCells() > 0 and features.GetCellData().GetArray("surface") is not None,
              "features.vtu opens with its surface array")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
