#!/usr/bin/env python3
"""clang-tidy over the sources a regex selects, with a cache of clean results.

    scripts/tidy.py BUILD_DIR REGEX [--jobs N]

Every file whose compile command (in BUILD_DIR/compile_commands.json) matches REGEX is checked
with the repository's .clang-tidy. A file that came out clean is remembered under a key made of
clang-tidy's version, .clang-tidy, the file's compile command and its whole preprocessed text with
macro definitions (clang++ -E -dD), so the key changes whenever anything clang-tidy reads changes.
The next run skips such a file, as ccache skips a compile. Findings are never cached: a file with
findings is checked again on every run. Paths inside the checkout are written relative to it, so
clones in other folders share the cache. Exit status: 0 when every file is clean, 1 otherwise.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TIDY_ARGS = ["--quiet", "--extra-arg=-Wno-unknown-warning-option"]


def cache_dir():
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "hexproof-tidy"


def preprocess_command(entry):
    """The file's compile command turned into a clang++ -E -dD that writes to stdout."""
    words = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    out, skip = ["clang++"], False
    for word in words[1:]:
        if skip:
            skip = False
            continue
        if word == "-o":
            skip = True
            continue
        if word == "-c":
            continue
        out.append(word)
    return out + ["-E", "-dD", "-Wno-unknown-warning-option", "-o", "-"]


def key_of(entry, fixed):
    """The cache key of one file, or None when it cannot be preprocessed (then it is checked)."""
    run = subprocess.run(preprocess_command(entry), cwd=entry["directory"], capture_output=True)
    if run.returncode != 0:
        return None
    root = str(ROOT).encode()
    digest = hashlib.sha256(fixed)
    digest.update(entry.get("command", " ".join(entry.get("arguments", []))).replace(str(ROOT), ".").encode())
    digest.update(run.stdout.replace(root, b"."))
    return digest.hexdigest()


def check(entry, build_dir, fixed, cache):
    key = key_of(entry, fixed)
    if key is not None and (cache / key).exists():
        return entry["file"], True, True, ""
    run = subprocess.run(["clang-tidy", "-p", str(build_dir), f"--config-file={ROOT / '.clang-tidy'}",
                          *TIDY_ARGS, entry["file"]],
                         capture_output=True, text=True)
    if run.returncode == 0 and key is not None:
        cache.mkdir(parents=True, exist_ok=True)
        (cache / key).touch()
    return entry["file"], False, run.returncode == 0, run.stdout + (run.stderr if run.returncode != 0 else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_dir", type=Path)
    parser.add_argument("regex")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    entries = json.loads((args.build_dir / "compile_commands.json").read_text())
    pattern = re.compile(args.regex)
    chosen = sorted({e["file"]: e for e in entries if pattern.search(e["file"])}.values(),
                    key=lambda e: e["file"])
    if not chosen:
        print(f"scripts/tidy.py: no file in {args.build_dir}/compile_commands.json matches {args.regex}",
              file=sys.stderr)
        return 1
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True).stdout
    fixed = version + (ROOT / ".clang-tidy").read_bytes()
    cache = cache_dir()
    failed, cached = [], 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        jobs = [pool.submit(check, e, args.build_dir.resolve(), fixed, cache) for e in chosen]
        for job in concurrent.futures.as_completed(jobs):
            name, hit, clean, output = job.result()
            cached += hit
            if not clean:
                sys.stdout.write(output)
                sys.stdout.flush()
                failed.append(name)
    print(f"clang-tidy: {len(chosen)} files, {len(chosen) - len(failed)} clean ({cached} of them "
          f"unchanged since a clean check), {len(failed)} with findings")
    for name in sorted(failed):
        print(f"  findings in {os.path.relpath(name, ROOT)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
