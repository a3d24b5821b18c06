#!/usr/bin/env python3
"""`tin replay` of the steady state against the library and CGAL, in one run.

The steady state of tin-bench-dynamic (10^5 live points, then 10^6 edits
alternating the removal of a random live point and the addition of a new
one) is written as an edit script (`tin-bench-dynamic --write-steady-script`)
and replayed by `tin replay --stats`. Each round runs, one after the other on
the same machine load, CGAL's Triangulation_hierarchy_2 and the library's
walk with the undo journal on the same edits in memory
(`tin-bench-dynamic --steady-walk`), then the command. Replay keeps the
journal (its script may undo), so the library's row with the journal is the
one its edits are held to (issue 10: "the library's steady-state speed plus
parsing"); CGAL's hierarchy is the issue's peer for the whole command.

Printed, each the best of the rounds:
- the command's phases from --stats: read_s (the script and the base
  read), names_s (the ids made numbers), base_s (the base built), edits_s
  (the edits), write_s, and the command's wall time, process start included;
- the edits per edit against the library's walk + journal per edit;
- CGAL's hierarchy for the 10^6 edits against the command's edits, and
  against the whole command;
- `tin session apply` of the same script on a site made from the base
  points (`tin session create`, timed apart): the edits as one version of a
  survey site, its GeoPackage layers and R-trees rewritten;
- the peak resident set of the replay, the create and the apply, each
  command's own (wait4's, as /usr/bin/time -v reports it).

usage: bench_replay.py [--bin build/bin] [--reps 3] [--dir /tmp/tin-bench-replay]
                       [--json bench-replay.json] [--quick]
  --quick: 10^4 live points and 10^5 edits (a smoke run, not the issue's size)
"""
import argparse
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time


def run_peers(bench_dynamic, directory, quick, round_index):
    path = os.path.join(directory, f"peers-{round_index}.json")
    command = [bench_dynamic, "--steady-walk", "--reps", "1", "--json", path] + (["--quick"] if quick else [])
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        rows = json.load(f)["rows"]
    found = {}
    for row in rows:
        if row["experiment"].startswith("steady"):
            found[row["contender"]] = row["ns_per_op"]
    wanted = {
        "hierarchy_ns": "CGAL Triangulation_hierarchy_2",
        "walk_ns": "ours (walk: grid starts, ears)",
        "walk_journal_ns": "ours (walk + undo journal)",
    }
    missing = [label for label in wanted.values() if label not in found]
    if missing:
        sys.exit(f"bench_replay.py: {path}: no row for {', '.join(missing)}")
    return {key: found[label] for key, label in wanted.items()}


def run_measured(command):
    """Runs a command to its end: its standard output, its wall time, and its own peak resident set in
    MiB (from wait4, as /usr/bin/time -v reports it)."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        child = subprocess.Popen(command, stdout=out, stderr=err)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.monotonic() - start
        child.returncode = os.waitstatus_to_exitcode(status)  # Reaped here: Popen must not wait again.
        out.seek(0)
        err.seek(0)
        if child.returncode != 0:
            sys.exit(f"bench_replay.py: {' '.join(command)}: exit {child.returncode}: {err.read().decode().strip()}")
        return out.read().decode(), wall, usage.ru_maxrss / 1024  # ru_maxrss is in KiB on Linux.


def run_replay(tin, directory):
    command = [tin, "replay", os.path.join(directory, "steady.txt"), "--base", os.path.join(directory, "base.xyz"),
               "-o", os.path.join(directory, "out.ply"), "--stats"]
    out, wall, peak = run_measured(command)
    stats = json.loads(out)
    stats["wall_s"] = wall
    stats["peak_rss_mib"] = peak
    return stats


def run_session(tin, directory):
    """`tin session create` of the base points, then `tin session apply` of the script: the same edits
    as one version of a survey site, written to its GeoPackage (both layers and their R-trees)."""
    site = os.path.join(directory, "site.gpkg")
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(site + suffix):
            os.remove(site + suffix)
    _, create_s, create_peak = run_measured([tin, "session", "create", site, "--from", os.path.join(directory, "base.xyz")])
    _, apply_s, apply_peak = run_measured([tin, "session", "apply", site, os.path.join(directory, "steady.txt")])
    return {"create_s": create_s, "apply_s": apply_s, "create_peak_rss_mib": create_peak,
            "apply_peak_rss_mib": apply_peak}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", default="build/bin", help="the directory of tin and tin-bench-dynamic")
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--dir", default="/tmp/tin-bench-replay")
    parser.add_argument("--json", default="bench-replay.json")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    tin = os.path.join(args.bin, "tin")
    bench_dynamic = os.path.join(args.bin, "tin-bench-dynamic")
    for program in (tin, bench_dynamic):
        if not os.access(program, os.X_OK):
            sys.exit(f"bench_replay.py: {program}: not found (build first, or give --bin)")
    os.makedirs(args.dir, exist_ok=True)
    # --quick first: tin-bench-dynamic writes the script as soon as it reads --write-steady-script.
    subprocess.run([bench_dynamic] + (["--quick"] if args.quick else []) + ["--write-steady-script", args.dir],
                   check=True, stdout=subprocess.DEVNULL)

    rounds = []
    for r in range(max(1, args.reps)):
        peers = run_peers(bench_dynamic, args.dir, args.quick, r)
        replay = run_replay(tin, args.dir)
        session = run_session(tin, args.dir)
        rounds.append({"peers": peers, "replay": replay, "session": session})
        print(f"round {r + 1}: hierarchy {peers['hierarchy_ns']:.0f} ns/edit, walk + journal "
              f"{peers['walk_journal_ns']:.0f}; replay edits {1e9 * replay['edits_s'] / replay['commands']:.0f} "
              f"ns/edit, read {replay['read_s']:.3f} s, names {replay['names_s']:.3f} s, "
              f"base {replay['base_s']:.3f} s, write {replay['write_s']:.3f} s, wall {replay['wall_s']:.3f} s; "
              f"session create {session['create_s']:.3f} s, apply {session['apply_s']:.3f} s; peak resident "
              f"replay {replay['peak_rss_mib']:.0f} MiB, apply {session['apply_peak_rss_mib']:.0f} MiB",
              flush=True)

    edits = rounds[0]["replay"]["commands"]
    best = {key: min(r["peers"][key] for r in rounds) for key in rounds[0]["peers"]}
    for key in ("read_s", "names_s", "base_s", "edits_s", "write_s", "wall_s"):
        best[key] = min(r["replay"][key] for r in rounds)
    for key in ("create_s", "apply_s", "create_peak_rss_mib", "apply_peak_rss_mib"):
        best["session_" + key] = min(r["session"][key] for r in rounds)
    best["peak_rss_mib"] = min(r["replay"]["peak_rss_mib"] for r in rounds)
    replay_edit_ns = 1e9 * best["edits_s"] / edits
    hierarchy_s = best["hierarchy_ns"] * edits * 1e-9
    ratios = {
        "replay_edits_over_library_walk_journal": replay_edit_ns / best["walk_journal_ns"],
        "hierarchy_over_replay_edits": best["hierarchy_ns"] / replay_edit_ns,
        "hierarchy_over_replay_command": hierarchy_s / best["wall_s"],
        "session_apply_over_replay_command": best["session_apply_s"] / best["wall_s"],
    }
    print(f"\n{edits} edits on {rounds[0]['replay']['base_points']} base points, best of {len(rounds)}:")
    print(f"  CGAL hierarchy         {best['hierarchy_ns']:8.0f} ns/edit ({hierarchy_s:.3f} s)")
    print(f"  library walk + journal {best['walk_journal_ns']:8.0f} ns/edit (without the journal {best['walk_ns']:.0f})")
    print(f"  tin replay, the edits  {replay_edit_ns:8.0f} ns/edit: "
          f"{ratios['replay_edits_over_library_walk_journal']:.2f}x the library's")
    print(f"  tin replay, reading    read {best['read_s']:.3f} s + names {best['names_s']:.3f} s; "
          f"base {best['base_s']:.3f} s; write {best['write_s']:.3f} s; the command {best['wall_s']:.3f} s")
    print(f"  tin session apply      {best['session_apply_s']:.3f} s for the script as one version of a site "
          f"(its create from the base points {best['session_create_s']:.3f} s): "
          f"{ratios['session_apply_over_replay_command']:.2f}x tin replay's command")
    print(f"  peak resident set      tin replay {best['peak_rss_mib']:.0f} MiB, tin session apply "
          f"{best['session_apply_peak_rss_mib']:.0f} MiB (create {best['session_create_peak_rss_mib']:.0f} MiB)")
    print(f"  hierarchy / replay's edits   {ratios['hierarchy_over_replay_edits']:.2f}")
    print(f"  hierarchy / the whole command {ratios['hierarchy_over_replay_command']:.2f}")
    with open(args.json, "w") as f:
        json.dump({"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                   "edits": edits, "rounds": rounds, "best": best, "ratios": ratios}, f, indent=1)
    print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
