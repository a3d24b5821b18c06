// `tin build` and `tin replay` end to end: exit codes, exact messages, that
// nothing is written on failure, and that coordinates survive bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "tin_io/mesh_reader.hpp"
#include "tin_io/number_format.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

using cli_fixture::Cli;
using cli_fixture::Outcome;

// `count` lines "x y i" of uniform points in the unit square, i counting from 0.
std::string uniform_xyz(int count, std::uint64_t seed) {
  std::string xyz;
  std::mt19937_64 random(seed);
  for (int i = 0; i < count; ++i)
    xyz += tin::io::format_double(double(random() >> 11) * 0x1p-53) + " " +
           tin::io::format_double(double(random() >> 11) * 0x1p-53) + " " + std::to_string(i) + "\n";
  return xyz;
}

TEST_F(Cli, BuildWritesTheTinAndStatistics) {
  const fs::path input = file("square.xyz", "# corners and centre\n0 0 1\n1,0,2\n1 1 3\n0 1 4\n0.5 0.5 5\n");
  const Outcome r = run("build " + input.string() + " -o " + (dir_ / "tin.off").string() + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"triangles\": 4"), std::string::npos);
  EXPECT_NE(r.out.find("\"read_s\": "), std::string::npos);
  EXPECT_NE(r.out.find("\"triangulate_s\": "), std::string::npos);
  EXPECT_NE(r.out.find("\"write_s\": "), std::string::npos);
  const tin::io::Mesh mesh = tin::io::read_mesh(dir_ / "tin.off");
  ASSERT_EQ(mesh.vertices.size(), 5u);
  EXPECT_EQ(mesh.vertices[4][2], 5.0);  // Input order, elevations kept.
  EXPECT_EQ(mesh.triangles.size(), 4u);
}

TEST_F(Cli, BuildKeepsCoordinatesBitForBit) {
  std::mt19937_64 random(3);
  std::string text;
  std::vector<std::array<double, 3>> expected;
  for (int i = 0; i < 500; ++i) {
    const double x = 5e5 + double(random() >> 11) * 0x1p-53, y = 5e6 + double(random() >> 11) * 0x1p-40;
    const double z = std::nextafter(100.0 + i, 1e9);
    expected.push_back({x, y, z});
    text += tin::io::format_double(x) + " " + tin::io::format_double(y) + " " + tin::io::format_double(z) + "\n";
  }
  const fs::path input = file("points.xyz", text);
  for (const char* extension : {".off", ".ply", ".obj"}) {
    const fs::path output = dir_ / (std::string("tin") + extension);
    ASSERT_EQ(run("build " + input.string() + " -o " + output.string()).exit_code, 0);
    const tin::io::Mesh mesh = tin::io::read_mesh(output);
    ASSERT_EQ(mesh.vertices.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(mesh.vertices[i], expected[i]) << extension;
  }
}

TEST_F(Cli, BuildRejectsBadInputNamingFileAndLineAndWritesNothing) {
  const fs::path output = dir_ / "tin.off";
  const fs::path bad = file("bad.xyz", "0 0 0\n1 1 1\n2 abc 3\n");
  Outcome r = run("build " + bad.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + bad.string() + ":3: 'abc' is not a number\n");
  EXPECT_FALSE(fs::exists(output));
  const fs::path nan = file("nan.xyz", "0 0 0\nnan 1 1\n");
  r = run("build " + nan.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + nan.string() + ":2: x coordinate 'nan' is not finite\n");
  const fs::path empty = file("empty.xyz", "# nothing\n");
  r = run("build " + empty.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + empty.string() + ": no points in input\n");
  EXPECT_FALSE(fs::exists(output));
  // The input is never modified.
  EXPECT_EQ(slurp(bad), "0 0 0\n1 1 1\n2 abc 3\n");
}

TEST_F(Cli, BuildReportsDuplicatesAndCanRefuseThem) {
  const fs::path input = file("dups.xyz", "0 0 1\n1 0 2\n0 1 3\n1 0 9\n");
  const fs::path output = dir_ / "tin.ply";
  Outcome r = run("build " + input.string() + " -o " + output.string());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find(input.string() + ":4: duplicate of line 2 ignored (the first is kept)"), std::string::npos);
  EXPECT_EQ(tin::io::read_mesh(output).vertices[1][2], 2.0);
  fs::remove(output);
  r = run("build " + input.string() + " -o " + output.string() + " --duplicates error");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + input.string() + ":4: duplicate point: same x and y as line 2\n");
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  const fs::path input = file("p.xyz", "0 0\n1 0\n0 1\n");
  EXPECT_EQ(run("build " + input.string()).exit_code, 2);
  EXPECT_EQ(run("build " + input.string() + " -o x.stl").exit_code, 2);
  EXPECT_EQ(run("build " + input.string() + " -o x.off --locate sideways").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("replay").exit_code, 2);
}

TEST_F(Cli, EveryLocateMethodAndOrderGivesTheSameMesh) {
  std::string text;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) text += std::to_string(i) + " " + std::to_string(j) + " 0\n";  // A DEM grid.
  const fs::path input = file("grid.xyz", text);
  std::string reference;
  for (const char* locate : {"dag", "bucket", "walk"})
    for (const char* order : {"random", "given", "spatial"}) {
      const fs::path output = dir_ / "grid.off";
      ASSERT_EQ(run("build " + input.string() + " -o " + output.string() + " --locate " + locate + " --order " +
                    order).exit_code, 0);
      // The same triangles, written in the same canonical order: the same file.
      const std::string written = slurp(output);
      if (reference.empty()) reference = written;
      EXPECT_EQ(written, reference) << locate << " " << order;
    }
}

TEST_F(Cli, BuildOnTwoThreadsWritesTheSameFile) {
  // Enough points for the halves (Triangulation::kMinimumBatchInHalves), a
  // grid among them (cocircular cells), and a duplicate.
  std::string xyz = uniform_xyz(30000, 8);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) xyz += std::to_string(2 + i) + " " + std::to_string(j) + " 1\n";
  xyz += "50 50 7\n";
  const fs::path input = file("points.xyz", xyz);
  for (const char* extension : {".ply", ".off"}) {
    std::string reference;
    for (const char* threads : {"1", "2", "0"}) {
      const fs::path output = dir_ / (std::string("tin") + extension);
      const Outcome built = run("build " + input.string() + " -o " + output.string() + " --threads " + threads +
                                " --stats --quiet");
      ASSERT_EQ(built.exit_code, 0) << built.err;
      // Two halves on two threads, or on every core when there are two.
      const bool halves = built.out.find("\"seam_points\": 0,") == std::string::npos;
      const bool expected = std::string(threads) == "2" ||
                            (std::string(threads) == "0" && std::thread::hardware_concurrency() >= 2);
      EXPECT_EQ(halves, expected) << threads << ": " << built.out;
      const std::string written = slurp(output);
      if (reference.empty()) {
        reference = written;
        // The canonical order: each triangle from its least index, sorted by it, then by the next.
        const tin::io::Mesh mesh = tin::io::read_mesh(output);
        ASSERT_EQ(mesh.vertices.size(), 40000u);
        for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
          const auto& t = mesh.triangles[k];
          ASSERT_TRUE(t[0] < t[1] && t[0] < t[2]) << "triangle " << k;
          if (k > 0) {
            ASSERT_LT((std::array{mesh.triangles[k - 1][0], mesh.triangles[k - 1][1]}), (std::array{t[0], t[1]}))
                << "triangle " << k;
          }
        }
      }
      EXPECT_EQ(written, reference) << extension << ", --threads " << threads;
    }
  }
  const Outcome refused = run("build " + input.string() + " -o " + (dir_ / "x.ply").string() + " --threads 5000");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("option --threads takes 0 (every core) to 1024, not 5000"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.ply"));
}

TEST_F(Cli, ReplayAppliesAddRemoveUndoRedo) {
  const fs::path script = file("session.txt",
                               "# a survey session\n"
                               "add A 0 0 10\nadd B 10 0 11\nadd C 0 10 12\nadd D 10 10 13\n"
                               "add E 5 5 20\nremove E\nundo\nundo 2\nredo\nadd F 3 3 1\nremove A\n");
  const fs::path output = dir_ / "session.off";
  const Outcome r = run("replay " + script.string() + " -o " + output.string() + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tin::io::Mesh mesh = tin::io::read_mesh(output);
  // B, C, D and F remain (A removed; E was undone, then the redo line was dropped by F).
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[0], (std::array<double, 3>{10, 0, 11}));
  EXPECT_EQ(mesh.vertices[3], (std::array<double, 3>{3, 3, 1}));
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_NE(r.out.find("\"deletions\": 2"), std::string::npos);
  EXPECT_NE(r.out.find("\"version\": 6"), std::string::npos);
}

// An id removed and added again names a new vertex; undoing the second add
// and the removal brings the first vertex back, and the id names it again:
// its newest vertex is not live, an older one is.
TEST_F(Cli, ReplayFindsAnIdsOlderVertexBroughtBackByUndo) {
  const fs::path script = file("again.txt",
                               "add A 0 0 10\nadd B 10 0 11\nadd C 0 10 12\nadd D 10 10 13\n"
                               "remove A\nadd A 4 4 14\nundo 2\nadd E 6 6 15\nremove A\n");
  const fs::path output = dir_ / "again.off";
  const Outcome r = run("replay " + script.string() + " -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tin::io::Mesh mesh = tin::io::read_mesh(output);
  // B, C, D and E remain: the A at (0, 0) was brought back, then removed.
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[0], (std::array<double, 3>{10, 0, 11}));
  EXPECT_EQ(mesh.vertices[3], (std::array<double, 3>{6, 6, 15}));
}

TEST_F(Cli, ReplayErrorsNameTheLineAndWriteNothing) {
  const fs::path output = dir_ / "out.off";
  struct Case {
    std::string script, message;
  };
  const std::vector<Case> cases = {
      {"add A 0 0 1\nremove Q\n", ":2: unknown id 'Q' in 'remove Q'"},
      // Ids are named in a pass before the edits: an id added only later is
      // still unknown here, and an earlier bad line is the one reported.
      {"add A 0 0 1\nremove B\nadd B 1 1 1\n", ":2: unknown id 'B' in 'remove B'"},
      {"add A 0 0 1\nadd A 1 1 1\nremove Q\n", ":2: duplicate id 'A' in 'add A 1 1 1'"},
      {"add A 0 0 1\nadd B 0 0 2\nremove B\n", ":2: the point is already in the TIN as id 'A' in 'add B 0 0 2'"},
      {"add A 0 0 1\nadd A 1 1 1\n", ":2: duplicate id 'A' in 'add A 1 1 1'"},
      {"add A 0 0 1\nremove A\nremove A\n", ":3: id 'A' is not in the TIN (removed or undone) in 'remove A'"},
      {"add A 0 0 1\nadd B 0 0 2\n", ":2: the point is already in the TIN as id 'A' in 'add B 0 0 2'"},
      {"add A 0 0 nan\n", ":1: z 'nan' is not finite in 'add A 0 0 nan'"},
      {"add A 0 x 1\n", ":1: y 'x' is not a number in 'add A 0 x 1'"},
      {"add A 0 0\n", ":1: expected 'add ID X Y Z' in 'add A 0 0'"},
      {"add A 0 0 1\nundo 3\n", ":2: cannot undo 3 versions, only 1 to undo in 'undo 3'"},
      {"redo\n", ":1: cannot redo 1 versions, only 0 to redo in 'redo'"},
      {"move A 1 1\n", ":1: expected 'move ID X Y Z' in 'move A 1 1'"},
      {"add A 0 0 1\nmove A 1 1 1\n",
       ":2: tin replay takes no 'move' (tin session and the VTK filter do): remove the point and add it in 'move A 1 1 1'"},
  };
  for (const Case& c : cases) {
    const fs::path script = file("bad.txt", c.script);
    const Outcome r = run("replay " + script.string() + " -o " + output.string());
    EXPECT_EQ(r.exit_code, 1) << c.script;
    EXPECT_EQ(r.err, "tin replay: " + script.string() + c.message + "\n");
    EXPECT_FALSE(fs::exists(output));
  }
}

// A script that cannot be read is an error, not an empty script (a directory
// once replayed as one and wrote an empty TIN).
TEST_F(Cli, ReplayOfAScriptThatCannotBeReadWritesNothing) {
  const fs::path output = dir_ / "out.off";
  const fs::path missing = dir_ / "missing.txt";
  Outcome r = run("replay " + missing.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin replay: " + missing.string() + ": cannot open: No such file or directory\n");
  r = run("replay " + dir_.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin replay: " + dir_.string() + ": cannot open: Is a directory\n");
  EXPECT_FALSE(fs::exists(output));
}

// Runs of removals longer than replay hands to the core at once (64), cut by
// an undo and an add: the TIN left is the one `tin build` makes of the points
// left, triangle for triangle (compared by coordinates).
TEST_F(Cli, ReplayRunsOfRemovalsGiveTheTinOfThePointsLeft) {
  const std::string points = uniform_xyz(400, 17);
  const fs::path base = file("base.xyz", points);
  std::vector<std::string> lines;
  for (std::istringstream in(points); lines.emplace_back(), std::getline(in, lines.back());) {
  }
  lines.pop_back();
  std::mt19937_64 random(5);
  std::vector<int> order(lines.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = int(k) + 1;  // Base ids are line numbers.
  std::shuffle(order.begin(), order.end(), random);
  std::string script;
  for (int k = 0; k < 150; ++k) script += "remove " + std::to_string(order[k]) + "\n";
  script += "undo 30\n";  // Brings back order[120..149].
  script += "add X 0.5 0.25 9\n";
  for (int k = 150; k < 260; ++k) script += "remove " + std::to_string(order[k]) + "\n";
  const fs::path edits = file("edits.txt", script);
  const fs::path replayed = dir_ / "replayed.off";
  const Outcome r = run("replay " + edits.string() + " --base " + base.string() + " -o " + replayed.string() +
                        " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"removes\": 260, \"undos\": 1"), std::string::npos) << r.out;

  std::vector<bool> gone(lines.size() + 1, false);
  for (int k = 0; k < 260; ++k) gone[order[k]] = k < 120 || k >= 150;
  std::string left = "0.5 0.25 9\n";
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (!gone[k + 1]) left += lines[k] + "\n";
  const fs::path expected_points = file("left.xyz", left);
  const fs::path built = dir_ / "built.off";
  ASSERT_EQ(run("build " + expected_points.string() + " -o " + built.string()).exit_code, 0);
  const auto triangles_by_coordinates = [](const tin::io::Mesh& mesh) {
    std::set<std::array<std::array<double, 3>, 3>> set;
    for (const auto& t : mesh.triangles) {
      std::array<std::array<double, 3>, 3> corners = {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
      std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
      set.insert(corners);
    }
    return set;
  };
  const tin::io::Mesh a = tin::io::read_mesh(replayed), b = tin::io::read_mesh(built);
  EXPECT_EQ(a.vertices.size(), 400u - 230u + 1u);
  EXPECT_EQ(triangles_by_coordinates(a), triangles_by_coordinates(b));
}

TEST_F(Cli, ReplayStartsFromBasePointsNamedByLine) {
  const fs::path base = file("base.xyz", "0 0 1\n# a comment line counts\n1 0 2\n0 1 3\n");
  const fs::path script = file("edit.txt", "remove 3\nadd X 1 1 5\nundo\nadd Y 2 2 6\n");
  const fs::path output = dir_ / "edit.obj";
  const Outcome r = run("replay " + script.string() + " --base " + base.string() + " -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tin::io::Mesh mesh = tin::io::read_mesh(output);
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[0], (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(mesh.vertices[1], (std::array<double, 3>{0, 1, 3}));
  EXPECT_EQ(mesh.vertices[2], (std::array<double, 3>{2, 2, 6}));
}

}  // namespace

// ---- inputs: formats, merging, duplicate policies ---------------------------

TEST_F(Cli, BuildMergesInputsOfSeveralFormats) {
  const fs::path a = file("a.xyz", "0 0 1\n10 0 2\n");
  const fs::path b = file("b.csv", "Northing,Easting,Elevation\n10,10,3\n10,0,4\n5,5,5\n");
  const fs::path output = dir_ / "tin.off";
  const Outcome r = run("build " + a.string() + " " + b.string() + " -o " + output.string() + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"inputs\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"locate\": \"walk\""), std::string::npos) << r.out;  // the fastest exact build
  EXPECT_NE(r.out.find("\"order\": \"spatial\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"project_s\": "), std::string::npos) << r.out;
  const tin::io::Mesh mesh = tin::io::read_mesh(output);
  ASSERT_EQ(mesh.vertices.size(), 5u);
  EXPECT_EQ(mesh.vertices[2][0], 10.0);  // b's first point: easting 10, northing 10
  EXPECT_EQ(mesh.vertices[3][0], 0.0);
  EXPECT_EQ(mesh.vertices[3][1], 10.0);
  EXPECT_EQ(mesh.triangles.size(), 4u);
}

TEST_F(Cli, BuildReadsSurveyFilesByName) {
  const fs::path input = file("survey.txt", "101,0,0,10,IP\n102,0,10,11,TOP BANK, N\n103,10,0,12\n104,10,10,13\n");
  const fs::path output = dir_ / "tin.ply";
  Outcome r = run("build " + input.string() + " --format pnezd -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(tin::io::read_mesh(output).vertices[1][0], 10.0);  // x = easting
  r = run("build " + input.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + input.string() + ":1: 'IP' is not a number\n");
}

TEST_F(Cli, BuildRefusesALineMissingItsElevation) {
  const fs::path input = file("gap.xyz", "0 0 1\n1 0 2\n0 1\n");
  const fs::path output = dir_ / "tin.off";
  const Outcome r = run("build " + input.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + input.string() + ":3: expected 3 columns like line 1, found 2\n");
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(Cli, BuildDuplicatePolicies) {
  const fs::path a = file("a.xyz", "0 0 1\n1 0 2\n0 1 3\n");
  const fs::path b = file("b.xyz", "1 0 4\n1 0 9\n");
  const fs::path output = dir_ / "tin.off";
  Outcome r = run("build " + a.string() + " " + b.string() + " -o " + output.string() + " --duplicates keep-last");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(b.string() + ":1: duplicate of " + a.string() + ":2 replaces it (the last is kept)"),
            std::string::npos)
      << r.err;
  tin::io::Mesh mesh = tin::io::read_mesh(output);
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[1][2], 9.0);
  r = run("build " + a.string() + " " + b.string() + " -o " + output.string() + " --duplicates average");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(b.string() + ":2: duplicate of " + a.string() + ":2 averaged with it (mean z)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(tin::io::read_mesh(output).vertices[1][2], 5.0);  // (2 + 4 + 9) / 3
  r = run("build " + a.string() + " " + b.string() + " -o " + output.string() + " --duplicates error");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + b.string() + ":1: duplicate point: same x and y as " + a.string() + ":2\n");
}

TEST_F(Cli, InputUsageErrorsExitWithTwo) {
  const fs::path input = file("p.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  const std::string base = "build " + input.string() + " -o " + (dir_ / "t.off").string();
  Outcome r = run(base + " --format dxf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tin build: --format takes xyz, csv, pnezd, penzd, las, gdal, ogr, not 'dxf'\n");
  EXPECT_EQ(run(base + " --class 300").exit_code, 2);
  EXPECT_EQ(run(base + " --class 2,,3").exit_code, 2);
  EXPECT_EQ(run(base + " --duplicates merge").exit_code, 2);
  r = run(base + " --columns x,q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tin build: --columns: unknown column role 'q' (x, y, z, id, description, -)\n");
  r = run("build " + file("p.dat", "0 0 0\n").string() + " -o " + (dir_ / "t.off").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(dir_ / "t.off"));
}

TEST_F(Cli, ReplayBaseInAnyFormatKeepsPointNumbers) {
  const fs::path base = file("base.txt", "101 0 0 10\n102 0 10 11\n103 10 0 12\n104 10 10 13\n");
  const fs::path script = file("edit.txt", "remove 104\nadd 105 5 5 20\n");
  const fs::path output = dir_ / "tin.off";
  const Outcome r = run("replay " + script.string() + " --base " + base.string() + " --format pnezd -o " +
                        output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tin::io::Mesh mesh = tin::io::read_mesh(output);
  EXPECT_EQ(mesh.vertices.size(), 4u);

  const fs::path twice = file("twice.txt", "101 0 0 10\n102 0 10 11\n101 10 0 12\n");
  const Outcome again = run("replay " + script.string() + " --base " + twice.string() + " --format pnezd -o " +
                            output.string());
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err, "tin replay: " + twice.string() + ":3: point number '101' repeats line 1\n");
}

TEST_F(Cli, BuildReadsLasWithAClassFilterAndGeoJson) {
  // A LAS 1.2 file of format 0: a 227-byte header, then 20-byte records.
  auto put = [](std::string& s, std::size_t at, std::uint64_t v, std::size_t width) {
    for (std::size_t k = 0; k < width; ++k) s[at + k] = static_cast<char>((v >> (8 * k)) & 0xFF);
  };
  const int records[5][4] = {{0, 0, 100, 2}, {1000, 0, 200, 2}, {0, 1000, 300, 2}, {500, 500, 9999, 5}, {1000, 1000, 400, 2}};
  std::string las(227, '\0');
  las.replace(0, 4, "LASF");
  las[24] = 1, las[25] = 2;
  put(las, 94, 227, 2), put(las, 96, 227, 4), put(las, 105, 20, 2), put(las, 107, 5, 4);
  const double scale = 0.01, offset = 0.0;
  for (int a = 0; a < 3; ++a) {
    put(las, 131 + 8 * a, std::bit_cast<std::uint64_t>(scale), 8);
    put(las, 155 + 8 * a, std::bit_cast<std::uint64_t>(offset), 8);
  }
  for (const auto& r : records) {
    std::string record(20, '\0');
    for (int a = 0; a < 3; ++a) put(record, 4 * a, static_cast<std::uint32_t>(r[a]), 4);
    record[15] = static_cast<char>(r[3]);
    las += record;
  }
  const fs::path input = file("tile.las", las);
  const fs::path output = dir_ / "ground.off";
  Outcome r = run("build " + input.string() + " --class 2 -o " + output.string() + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"points_read\": 4"), std::string::npos) << r.out;  // the class 5 spike is left out
  const tin::io::Mesh mesh = tin::io::read_mesh(output);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[1][0], 10.0);
  EXPECT_EQ(mesh.vertices[3][2], 4.0);
  r = run("build " + file("short.las", las.substr(0, las.size() - 1)).string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + (dir_ / "short.las").string() +
                       ": byte 227: truncated point data: 5 records of 20 bytes do not fit in the 99 bytes from here "
                       "to the end\n");

  const fs::path geojson = file("spots.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"H": 1}, "geometry": {"type": "Point", "coordinates": [0, 0]}},
    {"type": "Feature", "properties": {"H": 2}, "geometry": {"type": "Point", "coordinates": [1, 0]}},
    {"type": "Feature", "properties": {"H": 3}, "geometry": {"type": "Point", "coordinates": [0, 1]}}]})");
  r = run("build " + geojson.string() + " --elevation-field H -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(tin::io::read_mesh(output).vertices[2][2], 3.0);
}

// '-' reads standard input, in blocks like a file: the same TIN, byte for
// byte, for each text format and LAS; its errors name "standard input".
TEST_F(Cli, BuildReadsStandardInputLikeAFile) {
  std::string xyz, pnezd;
  std::mt19937_64 random(11);
  for (int i = 0; i < 60000; ++i) {  // about 2 MiB of text: several blocks
    const double x = double(random() >> 11) * 0x1p-53, y = double(random() >> 11) * 0x1p-53;
    const std::string z = std::to_string(i % 97);
    xyz += tin::io::format_double(x) + " " + tin::io::format_double(y) + " " + z + (i % 2 ? "\r\n" : "\n");
    pnezd += std::to_string(i + 1) + "," + tin::io::format_double(y) + "," + tin::io::format_double(x) + "," + z +
             ",GROUND SHOT\n";
  }
  const fs::path xyz_file = file("points.xyz", xyz), pnezd_file = file("points.txt", pnezd);
  for (const char* extension : {".ply", ".off", ".obj"}) {
    const fs::path from_file = dir_ / (std::string("file") + extension), from_stdin = dir_ / (std::string("stdin") + extension);
    ASSERT_EQ(run("build " + xyz_file.string() + " -o " + from_file.string() + " --quiet").exit_code, 0);
    const Outcome r = run("build - -o " + from_stdin.string() + " --quiet < " + xyz_file.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(slurp(from_stdin), slurp(from_file)) << extension;
  }
  const fs::path survey_file = dir_ / "survey.xml", survey_stdin = dir_ / "survey_stdin.xml";
  ASSERT_EQ(run("build " + pnezd_file.string() + " --format pnezd -o " + survey_file.string() + " --quiet").exit_code, 0);
  ASSERT_EQ(run("build - --format pnezd -o " + survey_stdin.string() + " --quiet < " + pnezd_file.string()).exit_code, 0);
  std::string a = slurp(survey_file), b = slurp(survey_stdin);
  // Equal but for the surface's name (the output's stem) and the time of writing.
  const auto from_faces = [](const std::string& s) { return s.substr(s.find("<Pnts>")); };
  EXPECT_EQ(from_faces(a), from_faces(b));
  EXPECT_NE(a.find("<CgPoint name=\"60000\" desc=\"GROUND SHOT\">"), std::string::npos);

  const fs::path bad = file("bad.xyz", xyz + "1 2 x\n");
  const Outcome r = run("build - -o " + (dir_ / "bad.ply").string() + " < " + bad.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: standard input:60001: 'x' is not a number\n");
  EXPECT_FALSE(fs::exists(dir_ / "bad.ply"));
}

// OFF, PLY and OBJ are written from the triangulation block by block, LandXML
// and the other paths from a whole mesh: the same bytes for the same TIN.
TEST_F(Cli, WritingFromTheTriangulationEqualsWritingAMesh) {
  std::string xyz = uniform_xyz(20000, 5);
  xyz += "0.5 0.5 1\n0.5 0.5 2\n";  // a duplicate: keep-last changes a vertex's z
  const fs::path input = file("points.xyz", xyz);
  for (const char* extension : {".ply", ".off", ".obj"}) {
    const fs::path built = dir_ / (std::string("built") + extension), copied = dir_ / (std::string("copied") + extension);
    ASSERT_EQ(run("build " + input.string() + " -o " + built.string() + " --duplicates keep-last --quiet").exit_code, 0);
    ASSERT_EQ(run("convert " + built.string() + " -o " + copied.string()).exit_code, 0);
    EXPECT_EQ(slurp(built), slurp(copied)) << extension;
    const tin::io::Mesh mesh = tin::io::read_mesh(built);
    EXPECT_EQ(mesh.vertices[20000][2], 2.0) << extension;
  }
}
