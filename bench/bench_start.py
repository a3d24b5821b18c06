#!/usr/bin/env python3
"""The process start of tin: commands that touch no GDAL format, timed whole.

Each command runs REPEATS times (default 20) as its own process, after one
untimed run that warms the page cache; the median wall time is printed in
milliseconds. The floor is a plain C++ program (`int main() {}` compiled with
c++ -O2, linked against libstdc++ only), so that the columns read as "start
cost above an empty program". Several tin executables may be given (e.g. one
built before a change and one after); each gets a row.

  help      tin --help
  info      tin session info SITE  (a site of 1000 points, made once)
  build     tin build of a 1000-point XYZ file to OFF

usage: bench_start.py TIN [TIN...]   (REPEATS=20 in the environment)
"""
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def median_ms(args, repeats):
    def once():
        began = time.monotonic()
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return (time.monotonic() - began) * 1000

    once()
    return statistics.median(once() for _ in range(repeats))


def main():
    tins = sys.argv[1:]
    if not tins:
        sys.exit(__doc__)
    repeats = int(os.environ.get("REPEATS", "20"))
    with tempfile.TemporaryDirectory(prefix="tin_bench_start_") as directory:
        rng = random.Random(1)
        points = os.path.join(directory, "p.xyz")
        survey = os.path.join(directory, "p.pnezd")
        with open(points, "w") as xyz, open(survey, "w") as pnezd:
            for i in range(1000):
                x, y, z = rng.uniform(0, 1000), rng.uniform(0, 1000), rng.uniform(0, 100)
                xyz.write(f"{x!r} {y!r} {z!r}\n")
                pnezd.write(f"{i + 1},{y!r},{x!r},{z!r},shot\n")
        site = os.path.join(directory, "site.gpkg")
        subprocess.run([tins[0], "session", "create", site, "--from", survey, "--format", "pnezd"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

        compiler = shutil.which("c++")
        if compiler:
            source = os.path.join(directory, "empty.cpp")
            with open(source, "w") as f:
                f.write("#include <iostream>\nint main() { std::cout << \"\"; }\n")
            empty = os.path.join(directory, "empty")
            subprocess.run([compiler, "-O2", source, "-o", empty], check=True)
            print(f"plain C++ program: {median_ms([empty], repeats):.1f} ms (median of {repeats})")

        print(f"{'help_ms':>8} {'info_ms':>8} {'build_ms':>9}  executable")
        for tin in tins:
            help_ms = median_ms([tin, "--help"], repeats)
            info_ms = median_ms([tin, "session", "info", site], repeats)
            build_ms = median_ms([tin, "build", points, "-o", os.path.join(directory, "t.off")], repeats)
            print(f"{help_ms:>8.1f} {info_ms:>8.1f} {build_ms:>9.1f}  {tin}", flush=True)


if __name__ == "__main__":
    main()
