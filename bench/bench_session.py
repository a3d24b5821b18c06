#!/usr/bin/env python3
"""tin session commands timed end to end, process start included.

For each size: a PNEZD file of uniform random points, `tin session create`
from it, then `add`, `remove` and `undo` commands (each its own process,
each one SQLite transaction), against `tin build` of the same file and
`tin --help` (the process start alone). Prints medians in milliseconds.

usage: bench_session.py TIN [N...]   (default 10000 100000; REPEATS=7 in the environment)
"""
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time


def timed(*args):
    began = time.monotonic()
    subprocess.run([str(a) for a in args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return (time.monotonic() - began) * 1000


def main():
    tin = sys.argv[1]
    sizes = [int(n) for n in sys.argv[2:]] or [10000, 100000]
    repeats = int(os.environ.get("REPEATS", "7"))
    start_ms = statistics.median(timed(tin, "--help") for _ in range(repeats))
    print(f"process start (tin --help): {start_ms:.1f} ms")
    print(f"{'points':>9} {'create_s':>9} {'build_ms':>9} {'add_ms':>8} {'remove_ms':>9} {'undo_ms':>8} {'info_ms':>8}")
    with tempfile.TemporaryDirectory(prefix="tin_bench_session_") as directory:
        for n in sizes:
            rng = random.Random(n)
            points = os.path.join(directory, f"p{n}.pnezd")
            with open(points, "w") as f:
                for i in range(n):
                    f.write(f"{i + 1},{rng.uniform(0, 1000)!r},{rng.uniform(0, 1000)!r},{rng.uniform(0, 100)!r},shot\n")
            site = os.path.join(directory, f"s{n}.gpkg")
            create_s = timed(tin, "session", "create", site, "--from", points, "--format", "pnezd") / 1000
            build_ms = statistics.median(
                timed(tin, "build", points, "--format", "pnezd", "-o", os.path.join(directory, "b.ply")) for _ in range(3))
            adds = [timed(tin, "session", "add", site, f"new{k}", rng.uniform(0, 1000), rng.uniform(0, 1000), 5)
                    for k in range(repeats)]
            removes = [timed(tin, "session", "remove", site, str(k + 1)) for k in range(repeats)]
            undos = [timed(tin, "session", "undo", site) for _ in range(repeats)]
            infos = [timed(tin, "session", "info", site) for _ in range(repeats)]
            print(f"{n:>9} {create_s:>9.2f} {build_ms:>9.1f} {statistics.median(adds):>8.1f} "
                  f"{statistics.median(removes):>9.1f} {statistics.median(undos):>8.1f} {statistics.median(infos):>8.1f}",
                  flush=True)


if __name__ == "__main__":
    main()
