"""Installs hexproof into a fresh prefix, builds examples/ against the installed package with
find_package(hexproof), runs it on a corpus mesh and checks that what it prints equals the
hexproof command's JSON report of the same mesh."""
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def run(*cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"FAILED ({r.returncode}): {' '.join(map(str, cmd))}\n{r.stdout}\n{r.stderr}")
    return r.stdout


def main():
    build_dir, source_dir, mesh = map(Path, sys.argv[1:4])
    work = Path(tempfile.mkdtemp(prefix="hexproof-install-"))
    try:
        prefix = work / "prefix"
        run("cmake", "--install", build_dir, "--prefix", prefix)
        for header in ("reference/analysis/analysis.h", "reference/io/mesh_io.h", "validators/validate.h"):
            assert (prefix / "include/hexproof" / header).is_file(), f"{header} not installed"
        assert (prefix / "bin/hexproof").is_file(), "the hexproof command was not installed"
        consumer = work / "consumer"
        run("cmake", "-S", source_dir / "examples", "-B", consumer, "-G", "Ninja",
            "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={prefix}")
        run("cmake", "--build", consumer)
        printed = run(consumer / "structure_summary", mesh).splitlines()
        report = json.loads(run(prefix / "bin/hexproof", "analyze", mesh, "--json", "-", "--no-lists"))
        expected = [
            f"{report['mesh']['hexes']} hexes, {'valid' if report['valid'] else 'invalid'}",
            f"components: {report['base_complex']['components']}",
            f"base-complex sheets: {report['sheets']['count']}",
            "main sheets: " + " ".join(str(s) for s in report["main_sheets"]["ids"]),
            f"||M||_F of the main sheets: {report['complexity']['main']:.4f}",
        ]
        if printed != expected:
            sys.exit("the installed library's example disagrees with the command:\n"
                     f"printed:  {printed}\nexpected: {expected}")
        print("1 passed, 0 failed")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
