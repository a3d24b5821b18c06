#!/usr/bin/env python3
"""tin session run as a surveyor runs it: every command its own process.

- long random editing runs (add, remove, move, apply, undo, redo, restore),
  checked at checkpoints against a fresh `tin build` of the live points
  (triangle sets equal), and restored versions against a fresh site made
  from that version's points;
- kill -9 at random moments of a long `apply` and of an `import`: the site
  opens at the last committed version, nothing committed is lost, and it
  still matches a fresh build;
- a second writer is refused with "site is locked by another edit" (exit 3)
  or waits with --wait;
- refused files through the CLI; GDAL (ogrinfo, ogr2ogr) reads the layers,
  their counts and CRS.

usage: test_session_cli.py TIN_EXECUTABLE
"""
import os
import random
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

TIN = None


def run(*args, check=True, **kwargs):
    result = subprocess.run([TIN, "session", *map(str, args)], capture_output=True, text=True, **kwargs)
    if check and result.returncode != 0:
        raise AssertionError(f"tin session {' '.join(map(str, args))} failed ({result.returncode}): {result.stderr}")
    return result


def read_off(path):
    with open(path) as f:
        words = [line for line in f.read().split("\n") if line.strip()]
    assert words[0].strip() == "OFF"
    nv, nf = map(int, words[1].split()[:2])
    vertices = [tuple(float(v) for v in line.split()) for line in words[2:2 + nv]]
    triangles = [tuple(int(i) for i in line.split()[1:4]) for line in words[2 + nv:2 + nv + nf]]
    return vertices, triangles


def triangle_set(vertices, triangles):
    """Triangles as xy triples, rotated so the smallest corner leads (orientation kept)."""
    out = set()
    for t in triangles:
        corners = [vertices[i][:2] for i in t]
        k = corners.index(min(corners))
        out.add(tuple(corners[k:] + corners[:k]))
    return out


def write_pnezd(path, model):
    with open(path, "w") as f:
        for pid, (x, y, z) in sorted(model.items()):
            f.write(f"{pid},{y!r},{x!r},{z!r},shot\n")  # P, N(orthing = y), E(asting = x), Z, D


def write_xyz(path, model):
    with open(path, "w") as f:
        for _, (x, y, z) in sorted(model.items()):
            f.write(f"{x!r} {y!r} {z!r}\n")


class Site:
    def __init__(self, directory, name="site.gpkg"):
        self.directory = directory
        self.path = os.path.join(directory, name)

    def exported(self, version=None):
        out = os.path.join(self.directory, "export.off")
        args = ["export", self.path, "-o", out] + (["--version", version] if version is not None else [])
        run(*args)
        return read_off(out)

    def points(self):
        with sqlite3.connect(f"file:{self.path}?mode=ro", uri=True) as db:
            rows = db.execute("SELECT point_id, elevation, work_x, work_y FROM points").fetchall()
        return {pid: (x, y, z) for pid, z, x, y in rows}

    def state(self):
        with sqlite3.connect(f"file:{self.path}?mode=ro", uri=True) as db:
            return db.execute("SELECT current_version, newest_version FROM tin_state").fetchone()


def fresh_build_triangles(directory, model):
    xyz, off = os.path.join(directory, "fresh.xyz"), os.path.join(directory, "fresh.off")
    write_xyz(xyz, model)
    subprocess.run([TIN, "build", xyz, "-o", off], check=True, capture_output=True)
    return triangle_set(*read_off(off))


class SessionCliTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="tin_session_cli_")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def check_against_fresh(self, site, model, what):
        vertices, triangles = site.exported()
        self.assertEqual(sorted(v[:2] for v in vertices), sorted((x, y) for x, y, _ in model.values()), what)
        self.assertEqual(triangle_set(vertices, triangles), fresh_build_triangles(self.dir, model), what)
        self.assertEqual(site.points(), model, what)
        with sqlite3.connect(f"file:{site.path}?mode=ro", uri=True) as db:
            for layer in ("points", "triangles"):
                fids = db.execute(f"SELECT fid FROM {layer} ORDER BY fid").fetchall()
                indexed = db.execute(f"SELECT id FROM rtree_{layer}_geom ORDER BY id").fetchall()
                self.assertEqual(fids, indexed, f"{what}: the {layer} R-tree is out of step")

    def test_long_random_run_matches_fresh_builds_and_replays(self):
        rng = random.Random(5)
        grid = lambda: (float(rng.randint(0, 30)), float(rng.randint(0, 30)))  # cocircular everywhere
        model = {}
        while len(model) < 120:
            x, y = grid()
            if (x, y) not in {(p[0], p[1]) for p in model.values()}:
                model[str(1000 + len(model))] = (x, y, float(rng.randint(0, 50)))
        start = os.path.join(self.dir, "start.pnezd")
        write_pnezd(start, model)
        site = Site(self.dir)
        run("create", site.path, "--from", start, "--format", "pnezd")
        versions, current, next_id = [dict(model)], 0, 5000

        def free_xy(m):
            taken = {(p[0], p[1]) for p in m.values()}
            while True:
                xy = grid()
                if xy not in taken:
                    return xy

        for step in range(70):
            m = dict(versions[current])
            kind = rng.choice(["add", "add", "remove", "move", "apply", "undo", "redo", "restore"])
            edit = True
            if kind == "add" or len(m) < 10:
                x, y = free_xy(m)
                pid, next_id = str(next_id), next_id + 1
                run("add", site.path, pid, x, y, 7.5, "--desc", "new shot")
                m[pid] = (x, y, 7.5)
            elif kind == "remove":
                pid = rng.choice(sorted(m))
                run("remove", site.path, pid)
                del m[pid]
            elif kind == "move":
                pid = rng.choice(sorted(m))
                x, y = free_xy(m) if rng.random() < 0.5 else m[pid][:2]
                run("move", site.path, pid, x, y, -3.25)
                m[pid] = (x, y, -3.25)
            elif kind == "apply":
                lines = []
                for _ in range(rng.randint(2, 6)):
                    x, y = free_xy(m)
                    pid, next_id = str(next_id), next_id + 1
                    lines.append(f"add {pid} {x!r} {y!r} 1.5")
                    m[pid] = (x, y, 1.5)
                victim = rng.choice(sorted(m))
                lines.append(f"remove {victim}")
                del m[victim]
                script = os.path.join(self.dir, "day.txt")
                with open(script, "w") as f:
                    f.write("# a day's edits\n" + "\n".join(lines) + "\n")
                run("apply", site.path, script)
            elif kind == "undo" and current > 0:
                k = rng.randint(1, min(3, current))
                run("undo", site.path, k)
                current -= k
                edit = False
            elif kind == "redo" and current + 1 < len(versions):
                k = rng.randint(1, len(versions) - 1 - current)
                run("redo", site.path, k)
                current += k
                edit = False
            else:
                v = rng.randrange(len(versions))
                run("restore", site.path, v)
                current = v
                edit = False
            if edit:
                versions = versions[:current + 1] + [m]
                current += 1
            self.assertEqual(site.state()[0], current, f"step {step} ({kind})")
            if step % 10 == 9:
                self.check_against_fresh(site, versions[current], f"checkpoint at step {step}")
        # Each restored version against a fresh site made from its points.
        for v in range(0, len(versions), max(1, len(versions) // 6)):
            replay = Site(self.dir, f"replay{v}.gpkg")
            points = os.path.join(self.dir, f"v{v}.pnezd")
            write_pnezd(points, versions[v])
            run("create", replay.path, "--from", points, "--format", "pnezd")
            expected = triangle_set(*replay.exported())
            self.assertEqual(triangle_set(*site.exported(v)), expected, f"export --version {v}")
            run("restore", site.path, v)
            self.assertEqual(triangle_set(*site.exported()), expected, f"restore {v}")
        log = run("log", site.path).stdout
        self.assertIn("create --from", log)
        self.assertEqual(sum(1 for line in log.splitlines() if line.startswith("*")), 1)

    def kill_repeatedly(self, verb, make_input, kills):
        """Start `verb` on a growing site, kill -9 it at a random moment, check the site."""
        rng = random.Random(11)
        site = Site(self.dir)
        base = {str(i): (float(i % 40), float(i // 40) + 0.5 * (i % 2), float(i)) for i in range(800)}
        start = os.path.join(self.dir, "base.pnezd")
        write_pnezd(start, base)
        run("create", site.path, "--from", start, "--format", "pnezd")
        committed = dict(base)
        # How long one full run takes, to spread the kills over it.
        probe_model, probe_args = make_input(0, committed)
        began = time.monotonic()
        run(verb, site.path, *probe_args)
        full = time.monotonic() - began
        committed = probe_model
        survived = killed = 0
        for attempt in range(1, kills + 1):
            model, args = make_input(attempt, committed)
            version_before = site.state()[0]
            process = subprocess.Popen([TIN, "session", verb, site.path, *args],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(rng.uniform(0.0, full * 2.0))  # Some runs commit, most are cut.
            if process.poll() is None:
                process.send_signal(signal.SIGKILL)
                killed += 1
            process.wait()
            info = run("info", site.path)  # Opens: never a corrupt file.
            self.assertIn("points:", info.stdout)
            version = site.state()[0]
            if version == version_before + 1:
                committed = model
                survived += 1
            else:
                self.assertEqual(version, version_before, f"attempt {attempt}")
            self.assertEqual(site.points(), committed, f"attempt {attempt}: the points of the last commit")
        with sqlite3.connect(site.path) as db:
            self.assertEqual(db.execute("PRAGMA integrity_check").fetchone()[0], "ok")
        self.check_against_fresh(site, committed, f"after {kills} kills of {verb}")
        self.assertGreater(killed, 0, "no run was killed: the kills came too late")
        print(f"\n{verb}: {kills} runs, {killed} killed, {survived} committed", file=sys.stderr)
        return killed, survived

    def test_kill_during_apply_loses_nothing_committed(self):
        def make_script(attempt, committed):
            model = dict(committed)
            lines = []
            for k in range(1500):
                pid = f"A{attempt}_{k}"
                x, y = 100.0 + attempt * 0.001 + (k % 50) * 0.7, 3.0 + (k // 50) * 0.9
                lines.append(f"add {pid} {x!r} {y!r} {k % 7}")
                model[pid] = (x, y, float(k % 7))
            victim = sorted(committed)[attempt]
            lines.append(f"remove {victim}")
            del model[victim]
            path = os.path.join(self.dir, f"script{attempt}.txt")
            with open(path, "w") as f:
                f.write("\n".join(lines) + "\n")
            return model, [path]
        self.kill_repeatedly("apply", make_script, 20)

    def test_kill_during_import_loses_nothing_committed(self):
        def make_points(attempt, committed):
            model = dict(committed)
            rows = {}
            for k in range(1500):
                pid = f"I{attempt}_{k}"
                x, y = -50.0 - attempt * 0.001 - (k % 50) * 0.7, 3.0 + (k // 50) * 0.9
                rows[pid] = (x, y, float(k % 5))
            model.update(rows)
            path = os.path.join(self.dir, f"day{attempt}.pnezd")
            write_pnezd(path, rows)
            return model, [path, "--format", "pnezd"]
        self.kill_repeatedly("import", make_points, 20)

    def test_a_second_writer_is_refused_or_waits(self):
        site = Site(self.dir)
        start = os.path.join(self.dir, "base.pnezd")
        write_pnezd(start, {"1": (0.0, 0.0, 1.0), "2": (10.0, 0.0, 2.0), "3": (0.0, 10.0, 3.0)})
        run("create", site.path, "--from", start, "--format", "pnezd")
        holder = sqlite3.connect(site.path, isolation_level=None)
        holder.execute("BEGIN IMMEDIATE")  # Another edit holds the write lock.
        began = time.monotonic()
        refused = run("add", site.path, "4", 4, 4, 4, check=False)
        self.assertEqual(refused.returncode, 3)
        self.assertEqual(refused.stderr, f"tin session add: {site.path}: site is locked by another edit\n")
        self.assertLess(time.monotonic() - began, 10)
        self.assertEqual(run("info", site.path).returncode, 0)  # Readers go on.
        waiting = subprocess.Popen([TIN, "session", "add", site.path, "4", "4", "4", "4", "--wait"],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(3.0)
        self.assertIsNone(waiting.poll(), "--wait gave up while the lock was held")
        holder.execute("ROLLBACK")
        holder.close()
        _, err = waiting.communicate(timeout=60)
        self.assertEqual(waiting.returncode, 0, err)
        self.assertEqual(site.points()["4"], (4.0, 4.0, 4.0))
        # A reader in the middle of a read (QGIS drawing the layers) does not
        # block an edit, and keeps seeing the version it started reading.
        reader = sqlite3.connect(site.path, isolation_level=None)
        reader.execute("BEGIN")
        self.assertEqual(reader.execute("SELECT count(*) FROM points").fetchone()[0], 4)
        run("add", site.path, "5", 6, 1, 5)  # Blocked, it would fail with exit 3 after 2 s.
        self.assertEqual(reader.execute("SELECT count(*) FROM points").fetchone()[0], 4)
        reader.execute("COMMIT")
        self.assertEqual(reader.execute("SELECT count(*) FROM points").fetchone()[0], 5)
        reader.close()

    def test_bad_files_and_bad_edits_through_the_cli(self):
        text = os.path.join(self.dir, "notes.gpkg")
        with open(text, "w") as f:
            f.write("1,2,3,4\n")
        r = run("info", text, check=False)
        self.assertEqual((r.returncode, r.stderr),
                         (1, f"tin session info: {text}: not a SQLite file (a tin site is a GeoPackage)\n"))
        site = Site(self.dir)
        start = os.path.join(self.dir, "base.pnezd")
        write_pnezd(start, {"1": (0.0, 0.0, 1.0), "2": (10.0, 0.0, 2.0), "3": (0.0, 10.0, 3.0)})
        run("create", site.path, "--from", start, "--format", "pnezd")
        script = os.path.join(self.dir, "bad.txt")
        with open(script, "w") as f:
            f.write("add 9 1 1 1\nremove 8\n")
        r = run("apply", site.path, script, check=False)
        self.assertEqual((r.returncode, r.stderr), (1, f"tin session apply: {script}:2: unknown id '8' in 'remove 8'\n"))
        self.assertEqual(site.state(), (0, 0))
        self.assertNotIn("9", site.points())
        # A script that cannot be read is no script: a directory once read as
        # an empty one and made an empty version.
        missing = os.path.join(self.dir, "missing.txt")
        r = run("apply", site.path, missing, check=False)
        self.assertEqual((r.returncode, r.stderr),
                         (1, f"tin session apply: {missing}: cannot open: No such file or directory\n"))
        r = run("apply", site.path, self.dir, check=False)
        self.assertEqual((r.returncode, r.stderr), (1, f"tin session apply: {self.dir}: cannot open: Is a directory\n"))
        self.assertEqual(site.state(), (0, 0))
        r = run("add", site.path, "5", "x", 1, 1, check=False)
        self.assertEqual((r.returncode, r.stderr), (2, "tin session add: x 'x' is not a number\n"))

    def test_an_old_site_is_upgraded_with_a_copy_kept(self):
        site = Site(self.dir)
        start = os.path.join(self.dir, "base.pnezd")
        model = {str(k): (float(k % 7), float(k // 7) + 0.5 * (k % 2), float(k)) for k in range(1, 60)}
        write_pnezd(start, model)
        run("create", site.path, "--from", start, "--format", "pnezd")
        run("add", site.path, "A", 2.25, 3.75, 5)
        model["A"] = (2.25, 3.75, 5.0)
        with sqlite3.connect(site.path) as db:  # What layout 1 was: no stored slots.
            db.executescript("DROP TABLE tin_slots; DROP TABLE tin_slot_counts; UPDATE tin_layout SET layout_version = 1")
        r = run("remove", site.path, "A")
        backup = site.path + ".layout-1.bak"
        self.assertEqual(r.stderr.splitlines()[0],
                         f"tin session: {site.path}: upgraded from layout 1 to 2; the old file is kept as {backup}")
        del model["A"]
        self.check_against_fresh(site, model, "after the upgrade")
        with sqlite3.connect(f"file:{backup}?mode=ro", uri=True) as db:
            self.assertEqual(db.execute("SELECT layout_version FROM tin_layout").fetchone(), (1,))
            self.assertEqual(db.execute("SELECT count(*) FROM points").fetchone(), (len(model) + 1,))
        r = run("undo", site.path)
        self.assertNotIn("upgraded", r.stderr)  # Upgraded once.
        model["A"] = (2.25, 3.75, 5.0)
        self.check_against_fresh(site, model, "undo across the upgrade")

    def test_gdal_reads_the_layers_and_crs(self):
        # A geographic site: longitude/latitude points, EPSG:4326 layers.
        xyz = os.path.join(self.dir, "lonlat.xyz")
        rng = random.Random(3)
        with open(xyz, "w") as f:
            for k in range(50):
                f.write(f"{15 + rng.random() * 0.01!r} {46 + rng.random() * 0.01!r} {300 + rng.random() * 20!r}\n")
        site = Site(self.dir, "geo.gpkg")
        run("create", site.path, "--from", xyz, "--lonlat")
        run("add", site.path, "51", "15.005", "46.005", "310", "--desc", "control")
        info = subprocess.run(["ogrinfo", "-ro", "-so", site.path, "points", "triangles"], capture_output=True,
                              text=True, check=True).stdout
        counts = [int(line.split(":")[1]) for line in info.splitlines() if line.startswith("Feature Count")]
        with sqlite3.connect(site.path) as db:
            triangles = db.execute("SELECT count(*) FROM triangles").fetchone()[0]
        self.assertEqual(counts, [51, triangles])
        self.assertIn("3D Point", info)
        self.assertIn("3D Polygon", info)
        self.assertIn('ID["EPSG",4326]', info)
        for layer, count in (("points", 51), ("triangles", triangles)):
            sql = subprocess.run(["ogrinfo", "-ro", site.path, "-sql", f"SELECT HasSpatialIndex('{layer}', 'geom')"],
                                 capture_output=True, text=True, check=True).stdout
            self.assertIn("= 1", sql, f"{layer} has no spatial index")
            with sqlite3.connect(site.path) as db:
                self.assertEqual(db.execute(f"SELECT count(*) FROM rtree_{layer}_geom").fetchone()[0], count)
        geojson = os.path.join(self.dir, "triangles.geojson")
        subprocess.run(["ogr2ogr", "-f", "GeoJSON", geojson, site.path, "triangles"], check=True, capture_output=True)
        with open(geojson) as f:
            self.assertEqual(f.read().count('"Polygon"'), triangles)
        shp = os.path.join(self.dir, "points.shp")
        subprocess.run(["ogr2ogr", shp, site.path, "points"], check=True, capture_output=True)
        info = subprocess.run(["ogrinfo", "-ro", "-so", shp, "points"], capture_output=True, text=True, check=True).stdout
        self.assertIn("Feature Count: 51", info)
        # The exported TIN carries the user's own longitudes and latitudes.
        vertices, _ = site.exported()
        self.assertIn((15.005, 46.005, 310.0), vertices)


if __name__ == "__main__":
    TIN = sys.argv.pop(1)
    unittest.main()
