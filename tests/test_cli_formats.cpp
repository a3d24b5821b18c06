// `tin convert`, `tin info`, `tin verify` and `tin rasterize` end to end, and
// the output formats of `tin build`: exit codes, exact round trips through
// every format, GDAL's own ogrinfo on a GeoPackage, rasters read back, and a
// verify that fails on TINs that are not Delaunay.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/number_format.hpp"
#include "tin_io/raster.hpp"

namespace {

namespace fs = std::filesystem;
using cli_fixture::Cli;
using cli_fixture::Outcome;
using tin::io::format_double;
using tin::io::Mesh;

// n random points with full-precision coordinates, as a point file.
std::string random_points(int n, unsigned seed, double (*elevation)(double, double) = nullptr) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> x(0, 100), y(0, 50);
  std::string text;
  const auto add = [&](double px, double py) {
    const double z = elevation ? elevation(px, py) : std::ldexp(double(random() >> 11), -50);
    text += format_double(px) + " " + format_double(py) + " " + format_double(z) + "\n";
  };
  // The corners make the hull the rectangle [0, 100] x [0, 50].
  for (const auto& [px, py] : {std::pair{0.0, 0.0}, {100.0, 0.0}, {100.0, 50.0}, {0.0, 50.0}}) add(px, py);
  for (int i = 0; i < n; ++i) add(x(random), y(random));
  return text;
}

double plane(double x, double y) { return 0.375 * x - 1.25 * y + 1000.5; }

void expect_same_mesh(const Mesh& a, const Mesh& b, const std::string& what) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size()) << what;
  for (std::size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(a.vertices[i], b.vertices[i]) << what << " vertex " << i;
  EXPECT_EQ(a.triangles, b.triangles) << what;
}

class CliFormats : public Cli {
 protected:
  // A TIN of random points built by tin, as OFF.
  fs::path built_tin(const fs::path& points, const std::string& name = "tin.off") {
    const fs::path output = dir_ / name;
    const Outcome r = run("build " + points.string() + " -o " + output.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // --quiet
    return output;
  }
};

TEST_F(CliFormats, BuildWritesEveryFormatAndConvertPassesThemOnExactly) {
  const fs::path points = file("p.xyz", random_points(300, 1));
  const fs::path first = dir_ / "tin.ply";
  ASSERT_EQ(run("build " + points.string() + " -o " + first.string()).exit_code, 0);
  EXPECT_EQ(slurp(first).substr(0, 36), "ply\nformat binary_little_endian 1.0\n");  // Binary by default.
  const Mesh original = tin::io::read_mesh(first);
  ASSERT_GT(original.triangles.size(), 500u);

  // A chain through every format; each step must keep every double and triangle.
  const std::vector<std::pair<std::string, std::string>> chain = {
      {"tin.xml", ""}, {"tin.gpkg", ""}, {"tin.obj", ""}, {"ascii.ply", " --ascii"}, {"tin.off", ""}, {"last.ply", ""}};
  fs::path previous = first;
  for (const auto& [name, options] : chain) {
    const fs::path next = dir_ / name;
    const Outcome r = run("convert " + previous.string() + " -o " + next.string() + options);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    expect_same_mesh(original, tin::io::read_mesh(next), name);
    previous = next;
  }
  EXPECT_EQ(slurp(dir_ / "ascii.ply").substr(0, 21), "ply\nformat ascii 1.0\n");
  EXPECT_EQ(slurp(dir_ / "last.ply"), slurp(first));  // Byte for byte after the whole chain.
  // LandXML's point ids went on into the GeoPackage.
  const Mesh from_gpkg = tin::io::read_mesh(dir_ / "tin.gpkg");
  ASSERT_EQ(from_gpkg.vertex_ids.size(), original.vertices.size());
  EXPECT_EQ(from_gpkg.vertex_ids.front(), "1");
  EXPECT_EQ(from_gpkg.vertex_ids.back(), std::to_string(original.vertices.size()));

  // build straight to LandXML and GeoPackage gives the same TIN.
  for (const char* name : {"b.xml", "b.gpkg"}) {
    ASSERT_EQ(run("build " + points.string() + " -o " + (dir_ / name).string()).exit_code, 0) << name;
    expect_same_mesh(original, tin::io::read_mesh(dir_ / name), name);
  }
  // --output-format overrides the extension.
  ASSERT_EQ(run("build " + points.string() + " -o " + (dir_ / "x.dat").string() + " --output-format landxml").exit_code, 0);
  EXPECT_TRUE(slurp(dir_ / "x.dat").starts_with("<?xml"));
}

TEST_F(CliFormats, OgrinfoOpensTheGeoPackageWithItsCrs) {
  const fs::path points = file("p.xyz", random_points(50, 2));
  const fs::path tin = built_tin(points, "tin.ply");
  const fs::path gpkg = dir_ / "tin.gpkg";
  ASSERT_EQ(run("convert " + tin.string() + " -o " + gpkg.string() + " --crs EPSG:32633 --quiet").exit_code, 0);
  const Mesh mesh = tin::io::read_mesh(tin);
  const fs::path out = dir_ / "ogrinfo.txt";
  ASSERT_EQ(std::system(("ogrinfo -so " + gpkg.string() + " points triangles >" + out.string() + " 2>&1").c_str()), 0)
      << slurp(out);
  const std::string info = slurp(out);
  EXPECT_NE(info.find("using driver `GPKG' successful"), std::string::npos) << info;
  EXPECT_NE(info.find("Geometry: 3D Point"), std::string::npos) << info;
  EXPECT_NE(info.find("Geometry: 3D Polygon"), std::string::npos) << info;
  EXPECT_NE(info.find("Feature Count: " + std::to_string(mesh.vertices.size())), std::string::npos) << info;
  EXPECT_NE(info.find("Feature Count: " + std::to_string(mesh.triangles.size())), std::string::npos) << info;
  EXPECT_NE(info.find("WGS 84 / UTM zone 33N"), std::string::npos) << info;
  EXPECT_NE(info.find("description: String"), std::string::npos) << info;
}

TEST_F(CliFormats, ConvertUsageAndInputErrors) {
  const fs::path points = file("p.xyz", random_points(10, 3));
  const fs::path tin = built_tin(points);
  EXPECT_EQ(run("convert " + tin.string()).exit_code, 2);
  Outcome r = run("convert " + tin.string() + " -o " + (dir_ / "x.obj").string() + " --ascii");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tin convert: --ascii applies to PLY output only\n");
  r = run("convert " + tin.string() + " -o " + (dir_ / "x.off").string() + " --format stl");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tin convert: unknown mesh format 'stl' (supported: off, ply, ply-ascii, obj, landxml, gpkg)\n");
  r = run("convert " + tin.string() + " -o " + (dir_ / "x.stl").string());
  EXPECT_EQ(r.exit_code, 2);
  const fs::path bad = file("bad.xml", "<LandXML>\n<Surfaces>\n</LandXML>\n");
  r = run("convert " + bad.string() + " -o " + (dir_ / "x.off").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin convert: " + bad.string() +
                       ":3: malformed XML: end tag 'LandXML' does not match start tag 'Surfaces' (line 2)\n");
  EXPECT_FALSE(fs::exists(dir_ / "x.off"));
  EXPECT_EQ(run("convert --help").exit_code, 0);
}

TEST_F(CliFormats, InfoPrintsTheMeasuresAsTextAndJson) {
  const fs::path tin = file("square.off", "OFF\n4 2 0\n0 0 0\n2 0 0\n2 2 2\n0 2 2\n3 0 1 2\n3 0 2 3\n");
  Outcome r = run("info " + tin.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "{\"file\": \"" + tin.string() +
                       "\", \"points\": 4, \"triangles\": 2, \"min_x\": 0, \"min_y\": 0, \"max_x\": 2, \"max_y\": 2, "
                       "\"min_z\": 0, \"max_z\": 2, \"planimetric_area\": 4, \"surface_area\": 5.656854249492381, "
                       "\"minimum_angle_degrees\": 45, \"hull_edges\": 4, \"hull_length\": 8, \"has_ids\": false, "
                       "\"has_descriptions\": false, \"crs\": \"\"}\n");
  r = run("info " + tin.string());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("triangles:         2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("minimum angle:     45 degrees\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hull length:       8 (4 edges)\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(run("info").exit_code, 2);
  EXPECT_EQ(run("info " + (dir_ / "none.off").string()).exit_code, 1);
}

// ---- verify --------------------------------------------------------------------

namespace {

// Flips the first interior edge whose quadrilateral is convex, so that the
// result is still a proper triangulation, only (for points in general
// position) not a Delaunay one. With diagonal_only, only an edge whose ends
// differ in both x and y: in a unit grid, a square's diagonal, whose flip
// gives the other, equally Delaunay, triangulation of the square.
bool flip_one_edge(Mesh& mesh, bool diagonal_only = false) {
  const auto orient = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const auto &p = mesh.vertices[a], &q = mesh.vertices[b], &r = mesh.vertices[c];
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  for (std::size_t s = 0; s < mesh.triangles.size(); ++s)
    for (std::size_t t = s + 1; t < mesh.triangles.size(); ++t)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          auto& u = mesh.triangles[s];
          auto& v = mesh.triangles[t];
          const std::uint32_t a = u[i], b = u[(i + 1) % 3], c = u[(i + 2) % 3];
          if (v[j] != b || v[(j + 1) % 3] != a) continue;
          const std::uint32_t d = v[(j + 2) % 3];
          if (diagonal_only &&
              (mesh.vertices[a][0] == mesh.vertices[b][0] || mesh.vertices[a][1] == mesh.vertices[b][1]))
            continue;
          if (orient(c, a, d) <= 0 || orient(d, b, c) <= 0) continue;  // Not convex: a flip would fold.
          u = {c, a, d};
          v = {d, b, c};
          return true;
        }
  return false;
}

}  // namespace

TEST_F(CliFormats, VerifyAcceptsTinsOwnOutputInEveryFormat) {
  const fs::path points = file("p.xyz", random_points(400, 4));
  for (const char* name : {"tin.off", "tin.ply", "tin.xml", "tin.gpkg"}) {
    const fs::path tin = built_tin(points, name);
    const Outcome r = run("verify " + points.string() + " " + tin.string());
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("result: identical to CGAL's Delaunay triangulation"), std::string::npos) << r.out;
  }
}

TEST_F(CliFormats, VerifyOnCocircularGridsSaysWhichCriterionHeld) {
  std::string text;
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 25; ++j) text += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(i * j) + "\n";
  const fs::path points = file("grid.xyz", text);
  const fs::path tin = built_tin(points);
  const Outcome r = run("verify " + points.string() + " " + tin.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"matched\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"non_delaunay_edges\": 0"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"cocircular_edges\": 0,"), std::string::npos) << r.out;  // A grid is all ties.
  EXPECT_NE(r.out.find("\"triangles_found\": 1152"), std::string::npos) << r.out;   // 2n - 2 - h = 1250 - 2 - 96
  const Outcome text_report = run("verify " + points.string() + " " + tin.string());
  const bool identical = r.out.find("\"identical_to_cgal\": true") != std::string::npos;
  EXPECT_NE(text_report.out.find(identical ? "result: identical to CGAL" : "ties among cocircular points broken differently"),
            std::string::npos)
      << text_report.out;

  // The other diagonal of one square is just as Delaunay: the TIN now differs
  // from CGAL's, and verify must say that the fallback criterion held.
  Mesh other = tin::io::read_mesh(tin);
  ASSERT_TRUE(flip_one_edge(other, true));
  tin::io::write_mesh(dir_ / "other.off", other.view());
  const Outcome tie = run("verify " + points.string() + " " + (dir_ / "other.off").string());
  EXPECT_EQ(tie.exit_code, 0) << tie.out;
  EXPECT_NE(tie.out.find("result: Delaunay (every edge locally Delaunay, same vertices, hull and count as CGAL;\n"
                         "        ties among cocircular points broken differently from CGAL)"),
            std::string::npos)
      << tie.out;
}

TEST_F(CliFormats, VerifyFailsOnAFlippedEdgeAMissingTriangleAndAWrongElevation) {
  const fs::path points = file("p.xyz", random_points(200, 5));
  const Mesh good = tin::io::read_mesh(built_tin(points));

  Mesh flipped = good;
  ASSERT_TRUE(flip_one_edge(flipped));
  tin::io::write_mesh(dir_ / "flipped.off", flipped.view());
  Outcome r = run("verify " + points.string() + " " + (dir_ / "flipped.off").string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("DIFFERS  empty circles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is not Delaunay: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result: NOT the Delaunay triangulation of the points"), std::string::npos) << r.out;
  // The count, hull and vertices still agree: only the empty-circle test can tell.
  EXPECT_NE(r.out.find("ok       count:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ok       hull:"), std::string::npos) << r.out;

  Mesh missing = good;
  missing.triangles.pop_back();
  tin::io::write_mesh(dir_ / "missing.ply", missing.view());
  r = run("verify " + points.string() + " " + (dir_ / "missing.ply").string() + " --json");
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("\"matched\": false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"triangles_found\": " + std::to_string(good.triangles.size() - 1)), std::string::npos);

  Mesh raised = good;
  raised.vertices[7][2] += 1;
  tin::io::write_mesh(dir_ / "raised.obj", raised.view());
  r = run("verify " + points.string() + " " + (dir_ / "raised.obj").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "");  // --quiet: the exit status only.
  EXPECT_EQ(r.err, "");

  EXPECT_EQ(run("verify " + points.string()).exit_code, 2);
  EXPECT_EQ(run("verify " + points.string() + " " + (dir_ / "none.off").string()).exit_code, 1);
}

// ---- rasterize -------------------------------------------------------------------

TEST_F(CliFormats, RasterizeAPlanarTinGivesThePlaneAndNodataOutside) {
  const fs::path points = file("plane.xyz", random_points(300, 6, plane));
  const fs::path tin = built_tin(points, "plane.ply");
  for (const char* name : {"dem.tif", "dem.asc"}) {
    const fs::path dem = dir_ / name;
    const Outcome r = run("rasterize " + tin.string() + " -o " + dem.string() + " --cell 3 --crs EPSG:32633");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos);  // No progress bar when stderr is not a terminal.
    const tin::io::Raster raster = tin::io::read_raster(dem);
    ASSERT_EQ(raster.columns, 34u);  // ceil(100 / 3)
    ASSERT_EQ(raster.rows, 17u);     // ceil(50 / 3)
    std::size_t inside = 0;
    for (std::size_t row = 0; row < raster.rows; ++row)
      for (std::size_t column = 0; column < raster.columns; ++column) {
        const double x = raster.centre_x(column), y = raster.centre_y(row);
        if (x <= 100 && y >= 0) {
          ++inside;
          EXPECT_NEAR(raster.at(column, row), plane(x, y), 1e-9) << name << " " << column << ", " << row;
        } else {
          EXPECT_EQ(raster.at(column, row), -9999.0) << name << " " << column << ", " << row;
        }
      }
    EXPECT_EQ(inside, 33u * 17u) << name;
    EXPECT_NE(raster.crs_wkt.find("UTM zone 33N"), std::string::npos) << name;
  }
  const Outcome quiet = run("rasterize " + tin.string() + " -o " + (dir_ / "q.tif").string() + " --cell 10 --quiet");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(run("rasterize " + tin.string() + " -o " + (dir_ / "x.tif").string()).exit_code, 2);  // no --cell
  EXPECT_EQ(run("rasterize " + tin.string() + " -o " + (dir_ / "x.tif").string() + " --cell -1").exit_code, 2);
  EXPECT_EQ(run("rasterize " + tin.string() + " -o " + (dir_ / "x.png").string() + " --cell 1").exit_code, 2);
  const Outcome huge = run("rasterize " + tin.string() + " -o " + (dir_ / "x.tif").string() + " --cell 0.000001");
  EXPECT_EQ(huge.exit_code, 1);
  EXPECT_EQ(huge.err, "tin rasterize: " + tin.string() +
                          ": a cell size of 1e-06 gives 5e+15 cells (at most 1000000000)\n");
  EXPECT_FALSE(fs::exists(dir_ / "x.tif"));
}

TEST_F(CliFormats, ProgressBarOnlyOnATerminalAndNotWhenQuiet) {
  const fs::path points = file("p.xyz", random_points(2000, 9));
  const fs::path tin = built_tin(points, "p.ply");
  // script(1) (util-linux) runs the command on a pseudo-terminal.
  const auto on_terminal = [&](const std::string& arguments) {
    const fs::path log = dir_ / "terminal.txt";
    const std::string command = "script -qec '" + std::string(TIN_EXECUTABLE) + " " + arguments + "' /dev/null >" +
                                log.string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return slurp(log);
  };
  const std::string shown = on_terminal("rasterize " + tin.string() + " -o " + (dir_ / "a.tif").string() + " --cell 0.5");
  EXPECT_NE(shown.find("\rrasterize [##############################] 100%"), std::string::npos) << shown;
  EXPECT_NE(shown.find("\r\x1b[K"), std::string::npos) << shown;  // The bar is erased before the final message.
  EXPECT_NE(shown.find("tin rasterize: wrote "), std::string::npos) << shown;
  const std::string quiet =
      on_terminal("rasterize " + tin.string() + " -o " + (dir_ / "b.tif").string() + " --cell 0.5 --quiet");
  EXPECT_EQ(quiet, "");
  const std::string verify = on_terminal("verify " + points.string() + " " + tin.string());
  EXPECT_NE(verify.find("\rverify ["), std::string::npos) << verify;
  const std::string build = on_terminal("build " + points.string() + " -o " + (dir_ / "c.ply").string());
  EXPECT_NE(build.find("\rtriangulate [##############################] 100%"), std::string::npos) << build;
  EXPECT_NE(build.find("tin build: wrote "), std::string::npos) << build;
  EXPECT_EQ(on_terminal("build " + points.string() + " -o " + (dir_ / "d.ply").string() + " --quiet"), "");
}

// ---- messages ----------------------------------------------------------------------

TEST_F(CliFormats, BinaryGarbageGivesAPrintableMessage) {
  std::string garbage = "\x7f" "ELF\x02\x01\x01";
  std::mt19937 random(8);
  for (int i = 0; i < 300; ++i) garbage += static_cast<char>(random());
  const fs::path input = file("garbage.xyz", garbage);
  const Outcome r = run("build " + input.string() + " -o " + (dir_ / "x.off").string());
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_TRUE(r.err.starts_with("tin build: " + input.string() + ":1: '\\x7fELF\\x02\\x01\\x01")) << r.err;
  for (std::size_t i = 0; i + 1 < r.err.size(); ++i) {
    const auto c = static_cast<unsigned char>(r.err[i]);
    EXPECT_TRUE(c >= 0x20 && c != 0x7f) << "byte " << i << " of " << r.err;
  }
}

TEST_F(CliFormats, HelpListsTheCommandsAndExitCodes) {
  const Outcome r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"convert", "info", "verify", "rasterize", "exit status: 0 done, 1 bad input",
                           "2 bad command line, 3 'tin verify'"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  for (const char* command : {"convert", "info", "verify", "rasterize", "build"}) {
    const Outcome help = run(std::string(command) + " --help");
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_NE(help.out.find("usage: tin " + std::string(command)), std::string::npos) << command;
  }
}

}  // namespace
