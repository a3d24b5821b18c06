#!/usr/bin/env python3
"""End-to-end `tin build` of 10^6 points from each input format.

Writes the same random terrain (uniform in a 1 km square at UTM-like
coordinates, elevations 0..1000 m, millimetre resolution) as XYZ, CSV with a
header, PNEZD and LAS 1.2 (format 1), runs `tin build FILE -o OUT.ply --stats`
on each, and prints the time split the command reports (read_s, project_s,
triangulate_s, write_s) next to the wall time of the whole command, and the
process's peak resident set (per point: whole process, start-up included).
The goals: the whole command at most 1.5x the triangulation alone (issue 7),
at most 100 bytes per point (issue 10).

usage: bench_end_to_end.py [--tin build-release/bin/tin] [--points 1000000]
                           [--reps 3] [--dir /tmp/tin-bench-e2e] [--json out.json]
"""
import argparse
import json
import os
import random
import struct
import subprocess
import sys
import tempfile
import time


def make_points(n, seed):
    rng = random.Random(seed)
    # Integers in millimetres, so LAS (scale 0.001) holds exactly the text's values.
    return [(rng.randrange(0, 1_000_000), rng.randrange(0, 1_000_000), rng.randrange(0, 1_000_000)) for _ in range(n)]


def mm(v, offset):
    return repr((offset * 1000 + v) / 1000)


def write_inputs(points, directory):
    os.makedirs(directory, exist_ok=True)
    e0, n0 = 500_000, 4_000_000
    rows = [(mm(x, e0), mm(y, n0), mm(z, 0)) for x, y, z in points]
    paths = {}
    paths["xyz"] = os.path.join(directory, "points.xyz")
    with open(paths["xyz"], "w") as f:
        f.writelines(f"{x} {y} {z}\n" for x, y, z in rows)
    paths["csv"] = os.path.join(directory, "points.csv")
    with open(paths["csv"], "w") as f:
        f.write("Easting,Northing,Elevation\n")
        f.writelines(f"{x},{y},{z}\n" for x, y, z in rows)
    paths["pnezd"] = os.path.join(directory, "points.pnezd.txt")
    with open(paths["pnezd"], "w") as f:
        f.writelines(f"{i + 1},{y},{x},{z},GROUND SHOT\n" for i, (x, y, z) in enumerate(rows))
    paths["las"] = os.path.join(directory, "points.las")
    header = bytearray(227)
    header[0:4] = b"LASF"
    header[24], header[25] = 1, 2
    struct.pack_into("<HIIBHI", header, 94, 227, 227, 0, 1, 28, len(points))
    struct.pack_into("<6d", header, 131, 0.001, 0.001, 0.001, float(e0), float(n0), 0.0)
    record = struct.Struct("<iiiHBB12x")  # X Y Z intensity returns classification (ground), rest zero: 28 bytes
    with open(paths["las"], "wb") as f:
        f.write(header)
        f.write(b"".join(record.pack(x, y, z, 0, 0, 2) for x, y, z in points))
    return paths


GNU_TIME = "/usr/bin/time"  # Debian's "time" package


def run(tin, path, fmt, output):
    command = [tin, "build", path, "-o", output, "--stats"]
    if fmt == "pnezd":
        command += ["--format", "pnezd"]
    with tempfile.NamedTemporaryFile("r") as peak:
        # GNU time's %M is the command's own peak resident set. (Not wait4 from
        # here: a child's ru_maxrss starts at this process's, which holds the points.)
        timed = [GNU_TIME, "-f", "%M", "-o", peak.name] + command if os.path.exists(GNU_TIME) else command
        start = time.perf_counter()
        done = subprocess.run(timed, capture_output=True, text=True)
        wall = time.perf_counter() - start
        if done.returncode != 0:
            sys.exit(f"{' '.join(command)} failed: {done.stderr}")
        stats = json.loads(done.stdout)
        text = peak.read().strip()
    stats["wall_s"] = wall
    stats["peak_rss_bytes"] = int(text.splitlines()[-1]) * 1024 if text else 0  # %M is in KiB
    return stats


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tin", default="build-release/bin/tin")
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--dir", default="/tmp/tin-bench-e2e")
    parser.add_argument("--json", default="")
    args = parser.parse_args()

    paths = write_inputs(make_points(args.points, args.seed), args.dir)
    output = os.path.join(args.dir, "out.ply")
    results = {}
    print(f"tin build of {args.points} points, best of {args.reps} (by wall time); seconds; "
          f"load average {os.getloadavg()[0]:.1f}")
    print(f"{'format':7} {'MB':>6} {'read':>7} {'project':>8} {'triang.':>8} {'write':>7} {'wall':>7} {'read/tri':>9} {'wall/tri':>9}"
          f" {'peak MiB':>9} {'B/point':>8}")
    for fmt, path in paths.items():
        best = min((run(args.tin, path, fmt, output) for _ in range(args.reps)), key=lambda s: s["wall_s"])
        results[fmt] = best
        size = os.path.getsize(path) / 2**20
        print(f"{fmt:7} {size:6.1f} {best['read_s']:7.3f} {best.get('project_s', 0.0):8.3f} "
              f"{best['triangulate_s']:8.3f} {best['write_s']:7.3f} {best['wall_s']:7.3f} "
              f"{best['read_s'] / best['triangulate_s']:9.2f} {best['wall_s'] / best['triangulate_s']:9.2f}"
              f" {best['peak_rss_bytes'] / 2**20:9.1f} {best['peak_rss_bytes'] / best['points_read']:8.1f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
