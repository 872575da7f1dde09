#!/usr/bin/env python3
"""Where a grid's peak memory is: runs `hexproof analyze --no-lists --json --progress` on an
NX x NY x NZ grid and, at every progress line (the end of each stage and, with
HEXPROOF_PROGRESS_PERCENT_AFTER=0, after each step of the long stages), reads the process's
VmHWM (maximum RSS so far) and VmRSS from /proc. The peak is the stage whose line first shows
the final VmHWM.

usage: bench/grid_memory_stages.py [HEXPROOF] [THREADS] [NX NY NZ]   (default 100 100 100)
Results: docs/performance.md (memory passes).
"""
import os
import subprocess
import sys
import tempfile


def status_kb(pid, key):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def main():
    args = sys.argv[1:]
    binary = os.path.realpath(args[0] if args else "build/hexproof")
    threads = args[1] if len(args) > 1 else "0"
    nx, ny, nz = (int(a) for a in (args[2:5] if len(args) >= 5 else ("100", "100", "100")))
    hexes = nx * ny * nz
    with tempfile.TemporaryDirectory() as out:
        grid = os.path.join(out, "grid.vtk")
        subprocess.run([binary, "generate", "grid", str(nx), str(ny), str(nz), "-o", grid],
                       check=True, stdout=subprocess.DEVNULL)
        cmd = [binary]
        if threads != "0":
            cmd += ["--threads", threads]
        cmd += ["analyze", grid, "--no-lists", "--json", os.path.join(out, "report.json"), "--progress"]
        env = dict(os.environ, HEXPROOF_PROGRESS_PERCENT_AFTER="0")
        p = subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, env=env)
        print(f"== {nx}x{ny}x{nz} grid ({hexes} hexes, threads: {threads if threads != '0' else 'all'})")
        print(f"{'max RSS B/hex':>14} {'RSS B/hex':>10}  line")
        last_hwm = None
        for line in p.stderr:
            hwm, rss = status_kb(p.pid, "VmHWM"), status_kb(p.pid, "VmRSS")
            if hwm is None:
                break
            last_hwm = hwm
            print(f"{hwm * 1024 // hexes:>14} {rss * 1024 // hexes:>10}  {line.rstrip()}")
        p.wait()
        if p.returncode not in (0, 1):
            sys.exit(f"hexproof exited with {p.returncode}")
        if last_hwm is not None:
            print(f"last max RSS seen: {last_hwm} KB = {last_hwm * 1024 // hexes} bytes per hex "
                  "(bench/analyze_grid.sh gives the whole run's, from /usr/bin/time)")


if __name__ == "__main__":
    main()
