#!/usr/bin/env python3
"""scripts/tidy.py's cache: a clean file is skipped while nothing it reads changes, a file with
findings is checked (and fails) on every run, and editing a header the clean file includes makes it
checked again.

    tidy_cache_test.py SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

source, work = Path(sys.argv[1]), Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
(work / "src").mkdir(parents=True)
(work / "src" / "clean.h").write_text("inline int twice(int x) { return 2 * x; }\n")
(work / "src" / "clean.cpp").write_text('#include "clean.h"\nint four() { return twice(2); }\n')
# performance-unnecessary-value-param: a string copied only to be read.
(work / "src" / "finding.cpp").write_text(
    "#include <string>\nvoid read(const std::string& s);\nvoid copy(std::string s) { read(s); }\n")
commands = [{"directory": str(work), "file": str(work / "src" / name),
             "command": f"c++ -std=c++20 -c src/{name} -o {name}.o"} for name in ("clean.cpp", "finding.cpp")]
(work / "compile_commands.json").write_text(json.dumps(commands))
env = dict(os.environ, XDG_CACHE_HOME=str(work / "cache"))


def tidy():
    run = subprocess.run([sys.executable, str(source / "scripts" / "tidy.py"), str(work), "src/"],
                         capture_output=True, text=True, env=env)
    return run.returncode, run.stdout


failures, passed = [], []


def expect(what, ok):
    print(("ok   " if ok else "FAIL ") + what)
    (passed if ok else failures).append(what)


code, out = tidy()
expect("the first run fails on the finding", code == 1 and "performance-unnecessary-value-param" in out)
expect("the first run takes nothing from the cache", "2 files, 1 clean (0 of them unchanged" in out)
code, out = tidy()
expect("the second run skips the clean file and checks the other again",
       code == 1 and "(1 of them unchanged" in out and "performance-unnecessary-value-param" in out)
(work / "src" / "clean.h").write_text("inline int twice(int x) { return x + x; }\n")
code, out = tidy()
expect("a changed header makes its includer checked again", "(0 of them unchanged" in out)
(work / "src" / "finding.cpp").unlink()
(work / "compile_commands.json").write_text(json.dumps(commands[:1]))
code, out = tidy()
expect("with the finding gone the run passes", code == 0 and "1 files, 1 clean (1 of them unchanged" in out)
print(f"{len(passed)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
