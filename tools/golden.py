#!/usr/bin/env python3
"""Golden reference outputs: regenerate them deliberately, or check hexproof against them.

usage: golden.py regen|check HEXPROOF SOURCE_DIR

Cases: every mesh shipped in corpus/ and a few generated meshes (commands below). Each
expected output is `hexproof analyze CASE --json -` (profile paper; --no-lists above 500
hexes), stored in corpus/golden/NAME.expected.json. `check` compares structure exactly and
numbers to a relative 1e-9, and prints 'N passed, M failed'.
"""
import json
import os
import subprocess
import sys
import tempfile

GENERATED = {
    "grid_3x2x2": [["generate", "grid", "3", "2", "2"]],
    "lshape_padded": [["generate", "polycube", "--voxels", "0,0,0;1,0,0;0,1,0", "--subdiv", "2", "--pad"]],
    "plus": [["generate", "polycube", "--voxels", "1,1,0;0,1,0;2,1,0;1,0,0;1,2,0"]],
    "fan5": [["generate", "sweep", "--fan", "5", "--layers", "2"]],
    "twisted_ring_pillowed": [["generate", "sweep", "--cross-section", "1", "--steps", "12", "--quarter-turns", "1"],
                              ["generate", "pillow", "{prev}", "--hexes", "0"]],
    "tetsplit_sphere": [["generate", "tetsplit", "--shape", "sphere"]],
}


def shipped(source):
    root = os.path.join(source, "corpus")
    out = []
    for d, _, files in os.walk(root):
        if "golden" in d:
            continue
        for f in files:
            if f.endswith((".mesh", ".vtk", ".ovm")):
                out.append(os.path.relpath(os.path.join(d, f), root))
    return sorted(out)


def analyse(binary, path):
    hexes = subprocess.run([binary, "validate", path, "--json", "-"], capture_output=True, text=True)
    count = json.loads(hexes.stdout)["mesh"]["hexes"]
    args = [binary, "analyze", path, "--json", "-"] + (["--no-lists"] if count > 500 else [])
    run = subprocess.run(args, capture_output=True, text=True)
    doc = json.loads(run.stdout)
    doc.pop("file", None)  # the path differs between machines
    return doc


def cases(binary, source, tmp):
    for rel in shipped(source):
        yield rel.replace("/", "__"), os.path.join(source, "corpus", rel)
    for name, steps in GENERATED.items():
        prev = None
        for i, step in enumerate(steps):
            out = os.path.join(tmp, f"{name}_{i}.vtu")
            cmd = [binary] + [prev if a == "{prev}" else a for a in step] + ["-o", out]
            subprocess.run(cmd, check=True, capture_output=True)
            prev = out
        yield name, prev


def same(a, b, where, diffs):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                diffs.append(f"{where}.{k}: only in {'expected' if k in a else 'actual'}")
            else:
                same(a[k], b[k], f"{where}.{k}", diffs)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{where}: {len(a)} items expected, {len(b)} found")
        else:
            for i, (x, y) in enumerate(zip(a, b)):
                same(x, y, f"{where}[{i}]", diffs)
    elif isinstance(a, float) or isinstance(b, float):
        if not isinstance(a, (int, float)) or not isinstance(b, (int, float)) or abs(a - b) > 1e-9 * max(1.0, abs(a), abs(b)):
            diffs.append(f"{where}: expected {a}, found {b}")
    elif a != b:
        diffs.append(f"{where}: expected {a!r}, found {b!r}")


def main(argv):
    if len(argv) != 4 or argv[1] not in ("regen", "check"):
        print(__doc__, file=sys.stderr)
        return 2
    mode, binary, source = argv[1:]
    golden = os.path.join(source, "corpus", "golden")
    passed = failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, path in cases(binary, source, tmp):
            target = os.path.join(golden, name + ".expected.json")
            doc = analyse(binary, path)
            if mode == "regen":
                with open(target, "w") as f:
                    json.dump(doc, f, indent=1, sort_keys=True)
                    f.write("\n")
                print("wrote", os.path.relpath(target, source))
                continue
            if not os.path.exists(target):
                print(f"FAILED {name}: no {target} (run scripts/regen-golden.sh)")
                failed += 1
                continue
            diffs = []
            same(json.load(open(target)), doc, name, diffs)
            if diffs:
                failed += 1
                print(f"FAILED {name}: {len(diffs)} differences, first: " + "; ".join(diffs[:5]))
            else:
                passed += 1
    if mode == "check":
        print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
