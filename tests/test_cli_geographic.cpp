// `tin build` on longitude/latitude input, run as a user runs it: the four
// kinds of generated lon/lat DEM (a region, 0..360, across the antimeridian,
// around the pole) give a TIN whose vertices are the input's numbers bit for
// bit and whose triangles are exactly Delaunay in the projected plane
// (CGAL's exact in-circle test on the frame's coordinates, and the core's own
// triangulation of them gives the same triangles).
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "tin/triangulation.hpp"
#include "tin_io/geographic_frame.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/number_format.hpp"
#include "tin_io/point_input.hpp"

namespace {

namespace fs = std::filesystem;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = std::array<std::uint32_t, 3>;

struct Outcome {
  int exit_code;
  std::string out, err;
};

std::string contents_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs a command line with stdout and stderr captured in `dir`.
Outcome run_in(const fs::path& dir, const std::string& executable, const std::string& arguments) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = executable + " " + arguments + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), contents_of(out), contents_of(err)};
}

// The triangle rotated so that its smallest index comes first (orientation kept).
Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

class GeographicCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tin-geo-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path generate(const std::string& workload, int n) {
    const fs::path path = dir_ / (workload + ".xyz");
    const Outcome r = run_in(dir_, TIN_DATAGEN_EXECUTABLE, workload + " -n " + std::to_string(n) + " -o " + path.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return path;
  }
  Outcome tin(const std::string& arguments) { return run_in(dir_, TIN_EXECUTABLE, arguments); }

  // Builds `input` with `options`, then checks the output against the frame
  // recorded next to it: vertices bit-identical to the input, the recorded frame
  // the one the points give, every triangle counter-clockwise and every edge
  // locally Delaunay (CGAL's exact side_of_oriented_circle) in the frame's
  // normalized plane, 2n - 2 - h triangles, and the core's own triangulation of
  // the normalized points the same triangles.
  void expect_delaunay_in_projected_plane(const fs::path& input, const std::string& options, const fs::path& output,
                                            const std::string& expected_projection) {
    const Outcome r = tin("build " + input.string() + " " + options + " -o " + output.string() + " --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("tin build: frame: " + expected_projection), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("max distortion"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("\"frame\": {\"projection\": "), std::string::npos) << r.out;

    const tin::io::PointTable points = tin::io::read_point_table(input);
    const tin::io::Mesh mesh = tin::io::read_mesh(output);
    ASSERT_EQ(mesh.vertices.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(mesh.vertices[i][0]), std::bit_cast<std::uint64_t>(points.x[i])) << i;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(mesh.vertices[i][1]), std::bit_cast<std::uint64_t>(points.y[i])) << i;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(mesh.vertices[i][2]), std::bit_cast<std::uint64_t>(points.z[i])) << i;
    }

    fs::path frame_file = output;
    frame_file += ".frame";
    const tin::io::CoordinateFrame frame = tin::io::read_frame_file(frame_file);
    tin::io::FrameRequest request = {.geographic = true, .projection = frame.projection()->kind(), .utm_zone = {},
                                     .normalize = false};
    if (request.projection == tin::io::ProjectionKind::utm) request.utm_zone = frame.projection()->utm_zone();
    EXPECT_EQ(tin::io::CoordinateFrame::fit(request, points, input.string()).frame.to_text(), frame.to_text());
    const tin::io::FrameCoordinates plane = frame.forward(points, input.string(), tin::io::CoordinateSpace::normalized);
    const auto point = [&](std::uint32_t v) { return Kernel::Point_2(plane.x[v], plane.y[v]); };

    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> apex_of_edge;  // Directed edge -> opposite vertex.
    for (const Triangle& t : mesh.triangles) {
      ASSERT_EQ(CGAL::orientation(point(t[0]), point(t[1]), point(t[2])), CGAL::LEFT_TURN);
      for (int k = 0; k < 3; ++k) apex_of_edge[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
    }
    std::size_t hull_edges = 0;
    for (const auto& [edge, apex] : apex_of_edge) {
      const auto twin = apex_of_edge.find({edge.second, edge.first});
      if (twin == apex_of_edge.end()) {
        ++hull_edges;
        continue;
      }
      ASSERT_NE(CGAL::side_of_oriented_circle(point(edge.first), point(edge.second), point(apex), point(twin->second)),
                CGAL::ON_POSITIVE_SIDE)
          << "edge " << edge.first << "-" << edge.second << " is not locally Delaunay";
    }
    EXPECT_EQ(mesh.triangles.size(), 2 * points.size() - 2 - hull_edges);

    std::vector<tin::Point2> xy(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) xy[i] = {plane.x[i], plane.y[i]};
    tin::Triangulation core(tin::Options{});
    const tin::BatchResult batch = core.insert_batch(xy, {}, tin::InsertionOrder::given);
    ASSERT_TRUE(batch.duplicates.empty());
    std::vector<std::uint32_t> input_of_vertex(core.vertex_slot_count());
    for (std::size_t i = 0; i < points.size(); ++i) input_of_vertex[batch.vertex_of_input[i].value()] = std::uint32_t(i);
    std::set<Triangle> expected, actual;
    for (const auto& t : core.finite_triangles())
      expected.insert(canonical(
          {input_of_vertex[t[0].value()], input_of_vertex[t[1].value()], input_of_vertex[t[2].value()]}));
    for (const Triangle& t : mesh.triangles) actual.insert(canonical(t));
    EXPECT_EQ(actual, expected);

    // And as a user checks it: `tin verify` (CGAL) on the projected points,
    // here the working plane, against the TIN written in that plane.
    fs::path plane_tin = output;
    plane_tin.replace_extension(".plane.ply");
    const Outcome in_plane = tin("build " + input.string() + " " + options + " --output-coordinates normalized -o " +
                                 plane_tin.string() + " --quiet");
    ASSERT_EQ(in_plane.exit_code, 0) << in_plane.err;
    std::string plane_points;
    for (std::size_t i = 0; i < plane.size(); ++i)
      plane_points += tin::io::format_double(plane.x[i]) + " " + tin::io::format_double(plane.y[i]) + " " +
                      tin::io::format_double(points.z[i]) + "\n";
    const fs::path plane_xyz = dir_ / "plane.xyz";
    std::ofstream(plane_xyz) << plane_points;
    const Outcome verified = tin("verify " + plane_xyz.string() + " " + plane_tin.string());
    EXPECT_EQ(verified.exit_code, 0) << verified.out << verified.err;
  }

  fs::path dir_;
};

TEST_F(GeographicCli, RegionGridIsDelaunayInTheTransverseMercatorUtmAndTangentPlanes) {
  const fs::path input = generate("lonlat-grid", 1600);
  expect_delaunay_in_projected_plane(input, "--lonlat", dir_ / "tm.off", "transverse Mercator, central meridian");
  expect_delaunay_in_projected_plane(input, "--utm", dir_ / "utm.ply", "UTM zone 33N");
  expect_delaunay_in_projected_plane(input, "--utm 33N", dir_ / "utm33.obj", "UTM zone 33N");
  expect_delaunay_in_projected_plane(input, "--local", dir_ / "local.off", "local tangent plane at (");
}

TEST_F(GeographicCli, ZeroTo360GridIsDelaunay) {
  expect_delaunay_in_projected_plane(generate("lonlat-360", 1600), "--lonlat", dir_ / "tin.off",
                                     "transverse Mercator, central meridian -157.075");
}

TEST_F(GeographicCli, AntimeridianGridIsDelaunayAndCentredOnTheShortArc) {
  expect_delaunay_in_projected_plane(generate("lonlat-antimeridian", 1600), "--lonlat", dir_ / "tin.off",
                                     "transverse Mercator, central meridian 179.875");
}

TEST_F(GeographicCli, PolarGridIsDelaunayInUpsAndTheTransverseMercator) {
  const fs::path input = generate("lonlat-polar", 1600);
  expect_delaunay_in_projected_plane(input, "--utm", dir_ / "ups.off", "UPS north");
  expect_delaunay_in_projected_plane(input, "--lonlat", dir_ / "tm.off", "transverse Mercator");
}

TEST_F(GeographicCli, OutputCoordinatesProjectedAndNormalizedComeFromTheFrame) {
  const fs::path input = generate("lonlat-grid", 400);
  const tin::io::PointTable points = tin::io::read_point_table(input);
  for (const auto space : {tin::io::CoordinateSpace::projected, tin::io::CoordinateSpace::normalized}) {
    const fs::path output = dir_ / "tin.ply";
    const std::string name(tin::io::coordinate_space_name(space));
    const Outcome r = tin("build " + input.string() + " --utm 33N -o " + output.string() + " --output-coordinates " + name);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const tin::io::CoordinateFrame frame = tin::io::read_frame_file(dir_ / "tin.ply.frame");
    const tin::io::FrameCoordinates expected = frame.forward(points, input.string(), space);
    const tin::io::Mesh mesh = tin::io::read_mesh(output);
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(mesh.vertices[i][0], expected.x[i]);
      ASSERT_EQ(mesh.vertices[i][1], expected.y[i]);
      ASSERT_EQ(mesh.vertices[i][2], points.z[i]);
      if (space == tin::io::CoordinateSpace::normalized) {
        ASSERT_GE(mesh.vertices[i][0], 0.0);
        ASSERT_LE(mesh.vertices[i][1], 1.0);
      } else {
        ASSERT_GT(mesh.vertices[i][0], 200000.0);  // UTM eastings.
      }
    }
  }
}

TEST_F(GeographicCli, NormalizeKeepsProjectedInputBitForBit) {
  const fs::path input = dir_ / "utm.xyz";
  std::ofstream(input) << "500000.25 5000000.5 10\n500100.75 5000000.5 11\n500050 5000080.125 12\n500040 5000020 9\n";
  const Outcome r = tin("build " + input.string() + " --normalize -o " + (dir_ / "tin.off").string() + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"frame\": {\"projection\": null, \"unit_square\": {\"origin_x\": 500000.25"), std::string::npos)
      << r.out;
  const tin::io::Mesh mesh = tin::io::read_mesh(dir_ / "tin.off");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[0], (std::array<double, 3>{500000.25, 5000000.5, 10}));
  EXPECT_EQ(mesh.triangles.size(), 3u);
  const std::string frame = contents_of(dir_ / "tin.off.frame");
  EXPECT_NE(frame.find("input=projected\nnormalized=true\norigin_x=500000.25\norigin_y=5000000.5\nscale_exponent=-7\n"),
            std::string::npos)
      << frame;
}

TEST_F(GeographicCli, BadLatitudeIsAnErrorNamingTheLineAndNothingIsWritten) {
  const fs::path input = dir_ / "bad.xyz";
  std::ofstream(input) << "# lon lat elevation\n15 47 100\n15.5 91.5 120\n";
  const fs::path output = dir_ / "tin.off";
  const Outcome r = tin("build " + input.string() + " --lonlat -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + input.string() + ":3: latitude 91.5 is outside [-90, 90]\n");
  EXPECT_FALSE(fs::exists(output));
  EXPECT_FALSE(fs::exists(dir_ / "tin.off.frame"));
  std::ofstream(input) << "15 47 100\n15.5 -600 120\n";
  EXPECT_EQ(tin("build " + input.string() + " --utm -o " + output.string()).err,
            "tin build: " + input.string() + ":2: latitude -600 is outside [-90, 90]\n");
  std::ofstream(input) << "15 47 100\n600 46 120\n";
  EXPECT_EQ(tin("build " + input.string() + " --local -o " + output.string()).err,
            "tin build: " + input.string() + ":2: longitude 600 is outside [-540, 540]\n");
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(GeographicCli, BadOptionsExitWithTwo) {
  const fs::path input = generate("lonlat-grid", 100);
  const std::string out = " -o " + (dir_ / "tin.off").string();
  const Outcome zone = tin("build " + input.string() + " --utm 99Q" + out);
  EXPECT_EQ(zone.exit_code, 2);
  EXPECT_EQ(zone.err, "tin build: --utm takes a zone like 33N, 33S, UPSN or UPSS, or auto, not '99Q'\n");
  const Outcome both = tin("build " + input.string() + " --utm --local" + out);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_EQ(both.err, "tin build: --utm and --local exclude each other\n");
  const Outcome space = tin("build " + input.string() + " --output-coordinates normalized" + out);
  EXPECT_EQ(space.exit_code, 2);
  EXPECT_EQ(space.err, "tin build: --output-coordinates normalized needs --lonlat, --utm, --local or --normalize\n");
  const Outcome name = tin("build " + input.string() + " --lonlat --output-coordinates metres" + out);
  EXPECT_EQ(name.exit_code, 2);
  EXPECT_EQ(name.err, "tin build: --output-coordinates takes original, projected or normalized, not 'metres'\n");
  EXPECT_FALSE(fs::exists(dir_ / "tin.off"));
}

}  // namespace
