// tin_io: point reading, mesh writing and reading, atomic replacement.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tin_io/atomic_file.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/mesh_format.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/mesh_source.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/number_format.hpp"
#include "tin_io/delimited_reader.hpp"

#include "io_test_support.hpp"

#include "mesh_test_support.hpp"

namespace fs = std::filesystem;
using namespace tin::io;
using tin::io::testing::parse_error_of;
using tin::io::testing::TempDir;
using tin::io::testing::expect_bit_identical;
using tin::io::testing::tricky_mesh;
using tin::io::testing::write_error_of;

namespace {


void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good());
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One point of a PointTable, so that the tests read like the file.
struct PointRecord {
  double x, y, z;
  std::uint64_t line;
};

std::vector<PointRecord> records_of(const PointTable& t) {
  std::vector<PointRecord> out;
  for (std::size_t i = 0; i < t.size(); ++i) out.push_back({t.x[i], t.y[i], t.z[i], t.source_line[i]});
  return out;
}

std::vector<PointRecord> read_points(const fs::path& path) { return records_of(read_delimited_points(path)); }
std::vector<PointRecord> read_points(std::istream& in, const std::string& name) {
  return records_of(read_delimited_points(in, name));
}
std::vector<PointRecord> parse_points(std::string_view text, const std::string& name) {
  return records_of(parse_delimited_points(text, name));
}

std::vector<PointRecord> points_from(const std::string& text) {
  std::istringstream in(text);
  return read_points(in, "in.xyz");
}

// The full what() of the ParseError that reading `text` as points throws.
std::string point_error(const std::string& text) {
  try {
    points_from(text);
  } catch (const ParseError& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}


std::string mesh_error(const std::string& text, MeshFormat format) {
  return parse_error_of([&] { parse_mesh(text, format, "m"); });
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

}  // namespace

// ---- ParseError -------------------------------------------------------------

TEST(ParseError, ComposesMessageFromParts) {
  const ParseError with_line("a/b.xyz", 7, "'abc' is not a number");
  EXPECT_STREQ(with_line.what(), "a/b.xyz:7: 'abc' is not a number");
  EXPECT_EQ(with_line.path, "a/b.xyz");
  EXPECT_EQ(with_line.line, 7u);
  EXPECT_EQ(with_line.reason, "'abc' is not a number");

  const ParseError no_line("a/b.xyz", 0, "no points in input");
  EXPECT_STREQ(no_line.what(), "a/b.xyz: no points in input");
}

// ---- read_points: accepted syntax ------------------------------------------

TEST(ReadPoints, ThreeColumnsWithLineNumbers) {
  const auto pts = points_from("1 2 3\n4.5 -5 6e2\n");
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].x, 1.0);
  EXPECT_EQ(pts[0].y, 2.0);
  EXPECT_EQ(pts[0].z, 3.0);
  EXPECT_EQ(pts[0].line, 1u);
  EXPECT_EQ(pts[1].x, 4.5);
  EXPECT_EQ(pts[1].y, -5.0);
  EXPECT_EQ(pts[1].z, 600.0);
  EXPECT_EQ(pts[1].line, 2u);
}

TEST(ReadPoints, TwoColumnsMeanZeroElevation) {
  const auto pts = points_from("1 2\n3 4\n6,7\n");
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0].z, 0.0);
  EXPECT_FALSE(std::signbit(pts[0].z));
  EXPECT_EQ(pts[1].z, 0.0);
  EXPECT_EQ(pts[2].x, 6.0);
  EXPECT_EQ(pts[2].y, 7.0);
  EXPECT_EQ(pts[2].z, 0.0);
}

TEST(ReadPoints, BlanksAndCommasSeparate) {
  const char* lines[] = {"1 2 3",     "1,2,3",     "1, 2, 3",    "1 ,2 ,3",  "1\t2\t3",
                         "  1  2  3  ", "\t1,\t2 ,\t3\t", "1 2,3", "1,2 3", "1;2;3", "1 ; 2; 3",
                         "\"1\",\"2\",\"3\""};
  for (const char* line : lines) {
    SCOPED_TRACE(line);
    const auto pts = points_from(line);
    ASSERT_EQ(pts.size(), 1u);
    EXPECT_EQ(pts[0].x, 1.0);
    EXPECT_EQ(pts[0].y, 2.0);
    EXPECT_EQ(pts[0].z, 3.0);
  }
}

TEST(ReadPoints, CommentsAndBlankLinesAreSkipped) {
  const auto pts = points_from(
      "# x y z\n"
      "1 2 3 # first point\n"
      "\n"
      "   \t \n"
      "   # indented comment\n"
      "4 5 6#no space before comment\n"
      "#\n"
      "7 8 9");
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0].line, 2u);
  EXPECT_EQ(pts[1].line, 6u);
  EXPECT_EQ(pts[1].z, 6.0);
  EXPECT_EQ(pts[2].line, 8u);  // last line without terminator
  EXPECT_EQ(pts[2].y, 8.0);
}

TEST(ReadPoints, CrlfLineEndings) {
  const auto pts = points_from("# comment\r\n1 2 3\r\n\r\n4,5,6\r\n7 8 9\r\n");
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0].line, 2u);
  EXPECT_EQ(pts[0].z, 3.0);
  EXPECT_EQ(pts[1].line, 4u);
  EXPECT_EQ(pts[1].z, 6.0);
  EXPECT_EQ(pts[2].line, 5u);
  EXPECT_EQ(pts[2].z, 9.0);
}

TEST(ReadPoints, Utf8ByteOrderMarkIsIgnored) {
  const auto pts = points_from("\xEF\xBB\xBF" "1,2,3\n");
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].x, 1.0);
}

TEST(ReadPoints, NumberForms) {
  const auto pts = points_from("+1.5 .5 5.\n-0 1e-3 -2.5E+2\n");
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].x, 1.5);
  EXPECT_EQ(pts[0].y, 0.5);
  EXPECT_EQ(pts[0].z, 5.0);
  EXPECT_EQ(pts[1].x, 0.0);
  EXPECT_TRUE(std::signbit(pts[1].x));
  EXPECT_EQ(pts[1].y, 0.001);
  EXPECT_EQ(pts[1].z, -250.0);
}

TEST(ReadPoints, NumbersAreParsedExactly) {
  const auto pts = points_from("0.1 4.9e-324 2.2250738585072009e-308\n"
                               "1.7976931348623157e308 0.30000000000000004 123456.78901234567\n");
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(bits(pts[0].x), bits(0.1));
  EXPECT_EQ(bits(pts[0].y), bits(std::numeric_limits<double>::denorm_min()));
  EXPECT_EQ(bits(pts[0].z), bits(2.2250738585072009e-308));
  EXPECT_EQ(bits(pts[1].x), bits(std::numeric_limits<double>::max()));
  EXPECT_EQ(bits(pts[1].y), bits(0.1 + 0.2));
  EXPECT_EQ(bits(pts[1].z), bits(123456.78901234567));
}

TEST(ReadPoints, FromFile) {
  TempDir dir;
  write_text(dir / "p.xyz", "10 20 30\n40 50 60\n");
  const auto pts = read_points(dir / "p.xyz");
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].x, 40.0);
  EXPECT_EQ(pts[1].z, 60.0);
}

TEST(ReadPoints, StreamWithExceptionsEnabled) {
  std::istringstream in("1 2 3\n4 5 6\n");
  in.exceptions(std::ios::failbit | std::ios::badbit | std::ios::eofbit);
  std::vector<PointRecord> pts;
  EXPECT_NO_THROW(pts = read_points(in, "s"));
  EXPECT_EQ(pts.size(), 2u);
}

TEST(ReadPoints, LargeStreamInChunks) {
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i) + ",0.5," + std::to_string(-i) + "\n";
  std::istringstream in(text);
  const auto pts = read_points(in, "s");
  ASSERT_EQ(pts.size(), 20000u);
  EXPECT_EQ(pts.back().x, 19999.0);
  EXPECT_EQ(pts.back().z, -19999.0);
  EXPECT_EQ(pts.back().line, 20000u);
}

// ---- read_points: errors, with exact messages ------------------------------

TEST(ReadPointsErrors, NotANumber) {
  EXPECT_EQ(point_error("1 2 3\n4 5 6\nabc 1 2\n"), "in.xyz:3: 'abc' is not a number");
  EXPECT_EQ(point_error("1 2 3x\n"), "in.xyz:1: '3x' is not a number");
  EXPECT_EQ(point_error("1 2 0x10\n"), "in.xyz:1: '0x10' is not a number");
  EXPECT_EQ(point_error("1 2 1e\n"), "in.xyz:1: '1e' is not a number");
  EXPECT_EQ(point_error("1 2 +-3\n"), "in.xyz:1: '+-3' is not a number");
  EXPECT_EQ(point_error("1 2 -\n"), "in.xyz:1: '-' is not a number");
  // Text that is not a header (no known column name), and a file with an
  // unsupported separator.
  EXPECT_EQ(point_error("a,b,c\n1,2,3\n"), "in.xyz:1: 'a' is not a number");
  EXPECT_EQ(point_error("1|2|3\n"), "in.xyz:1: '1|2|3' is not a number");
  EXPECT_EQ(point_error("1 2 3 abc\n"), "in.xyz:1: 'abc' is not a number");
  // A second header row is data, and not a number.
  EXPECT_EQ(point_error("x,y,z\nx,y,z\n"), "in.xyz:2: 'x' is not a number");
}

TEST(ReadPointsErrors, TokensAreShownSafely) {
  EXPECT_EQ(point_error("1 2 \x01\n"), "in.xyz:1: '\\x01' is not a number");
  EXPECT_EQ(point_error("1 2 " + std::string(100, 'a') + "\n"),
            "in.xyz:1: '" + std::string(40, 'a') + "...' is not a number");
}

TEST(ReadPointsErrors, WrongCount) {
  const std::string hint = " (name the columns with --columns)";
  EXPECT_EQ(point_error("5\n"), "in.xyz:1: expected 2 or 3 numbers (x y [z]), found 1" + hint);
  EXPECT_EQ(point_error("1,2,3,4,5,6,7,8,9,10\n"), "in.xyz:1: expected 2 or 3 numbers (x y [z]), found 10" + hint);
  EXPECT_EQ(point_error("1 2 3 4\n"), "in.xyz:1: expected 2 or 3 numbers (x y [z]), found 4" + hint);
}

// A line missing its z was elevation 0 before, a spike in the terrain: now
// every line must have the columns of the first.
TEST(ReadPointsErrors, EveryLineHasTheColumnsOfTheFirst) {
  EXPECT_EQ(point_error("1 2 3\n1 2 3 4\n"), "in.xyz:2: expected 3 columns like line 1, found 4");
  EXPECT_EQ(point_error("# survey\n1 2 3\n4 5 6\n7 8\n"), "in.xyz:4: expected 3 columns like line 2, found 2");
  EXPECT_EQ(point_error("1 2\n3 4 5\n"), "in.xyz:2: expected 2 columns like line 1, found 3");
  EXPECT_EQ(point_error("x,y,z\n1,2,3\n4,5\n"), "in.xyz:3: expected 3 columns like line 1, found 2");
}

TEST(ReadPointsErrors, NotFinite) {
  EXPECT_EQ(point_error("1 nan 3\n"), "in.xyz:1: y coordinate 'nan' is not finite");
  EXPECT_EQ(point_error("1 2 inf\n"), "in.xyz:1: z coordinate 'inf' is not finite");
  EXPECT_EQ(point_error("-Infinity 2 3\n"), "in.xyz:1: x coordinate '-Infinity' is not finite");
  EXPECT_EQ(point_error("1 2 NaN(1)\n"), "in.xyz:1: z coordinate 'NaN(1)' is not finite");
}

TEST(ReadPointsErrors, OutOfRange) {
  EXPECT_EQ(point_error("1e400 0 0\n"), "in.xyz:1: x coordinate '1e400' is out of double range");
  EXPECT_EQ(point_error("0 -1e309\n"), "in.xyz:1: y coordinate '-1e309' is out of double range");
  // Too small to be told apart from zero is out of range too.
  EXPECT_EQ(point_error("0 0 1e-400\n"), "in.xyz:1: z coordinate '1e-400' is out of double range");
}

TEST(ReadPointsErrors, EmptyFields) {
  const std::string reason = "empty field: a comma must stand between two numbers";
  EXPECT_EQ(point_error("1,,2\n"), "in.xyz:1: " + reason);
  EXPECT_EQ(point_error("1, ,2\n"), "in.xyz:1: " + reason);
  EXPECT_EQ(point_error("0 0\n,1,2\n"), "in.xyz:2: " + reason);
  EXPECT_EQ(point_error("1,2,\n"), "in.xyz:1: " + reason);
  EXPECT_EQ(point_error("1,2, # comment\n"), "in.xyz:1: " + reason);
  EXPECT_EQ(point_error(",\n"), "in.xyz:1: " + reason);
}

TEST(ReadPointsErrors, NoPoints) {
  EXPECT_EQ(point_error(""), "in.xyz: no points in input");
  EXPECT_EQ(point_error("# only a comment\n\n   # another\n\t\n"), "in.xyz: no points in input");
  EXPECT_EQ(point_error("\r\n\r\n"), "in.xyz: no points in input");

  TempDir dir;
  write_text(dir / "empty.xyz", "");
  write_text(dir / "comments.xyz", "# nothing here\n");
  EXPECT_EQ(parse_error_of([&] { read_points(dir / "empty.xyz"); }),
            (dir / "empty.xyz").string() + ": no points in input");
  EXPECT_EQ(parse_error_of([&] { read_points(dir / "comments.xyz"); }),
            (dir / "comments.xyz").string() + ": no points in input");
}

TEST(ReadPointsErrors, MissingAndUnreadableFiles) {
  TempDir dir;
  const fs::path missing = dir / "missing.xyz";
  try {
    read_points(missing);
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open: No such file or directory");
    EXPECT_EQ(e.path, missing.string());
    EXPECT_EQ(e.line, 0u);
    EXPECT_EQ(e.reason, "cannot open: No such file or directory");
  }
  EXPECT_EQ(parse_error_of([&] { read_points(dir.path()); }),
            dir.path().string() + ": cannot open: Is a directory");
}

TEST(ReadPointsErrors, FailedStream) {
  std::istringstream in("1 2 3\n");
  in.setstate(std::ios::badbit);
  EXPECT_EQ(parse_error_of([&] { read_points(in, "-"); }), "-: cannot read: input stream failed");
}

TEST(ReadPointsErrors, ErrorsFromFileNameThePath) {
  TempDir dir;
  write_text(dir / "in.xyz", "1 2 3\r\n4 5 6\r\nabc 1 2\r\n");
  EXPECT_EQ(parse_error_of([&] { read_points(dir / "in.xyz"); }),
            (dir / "in.xyz").string() + ":3: 'abc' is not a number");
}

TEST(ReadPoints, MillionPointsQuickly) {
  std::string text;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coord(0.0, 1e6), elev(-100.0, 4000.0);
  for (int i = 0; i < 1'000'000; ++i) {
    text += format_double(coord(rng));
    text += ' ';
    text += format_double(coord(rng));
    text += ' ';
    text += format_double(elev(rng));
    text += '\n';
  }
  const auto start = std::chrono::steady_clock::now();
  const auto pts = parse_points(text, "big.xyz");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(pts.size(), 1'000'000u);
  EXPECT_EQ(pts.back().line, 1'000'000u);
  RecordProperty("parse_seconds", std::to_string(seconds));
  std::printf("parsed 10^6 points (%zu MB) in %.3f s\n", text.size() >> 20, seconds);
}

// ---- format_double ---------------------------------------------------------

TEST(FormatDouble, ShortestRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(0.0), "0");
  EXPECT_EQ(format_double(1e300), "1e+300");
  EXPECT_EQ(format_double(1e-300), "1e-300");
  EXPECT_EQ(format_double(5e-324), "5e-324");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_double(-2.5), "-2.5");
  EXPECT_EQ(format_double(1234.5), "1234.5");

  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const auto pts = parse_points(format_double(v) + " 0", "t");
    ASSERT_EQ(bits(pts[0].x), bits(v)) << format_double(v);
  }
}

// ---- mesh round trips --------------------------------------------------------

namespace {

class MeshRoundTrip : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(MeshRoundTrip, BitIdenticalValuesAndBytes) {
  TempDir dir;
  const Mesh original = tricky_mesh();
  const fs::path first = dir / ("a" + GetParam());
  const fs::path second = dir / ("b" + GetParam());

  write_mesh(first, original.view());
  const Mesh back = read_mesh(first);
  expect_bit_identical(original, back);

  write_mesh(second, back.view());
  EXPECT_EQ(read_text(first), read_text(second));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a" + GetParam(), "b" + GetParam()}));
}

TEST_P(MeshRoundTrip, EmptyMesh) {
  TempDir dir;
  const fs::path path = dir / ("e" + GetParam());
  write_mesh(path, MeshView{});
  const Mesh back = read_mesh(path);
  EXPECT_TRUE(back.vertices.empty());
  EXPECT_TRUE(back.triangles.empty());
}

TEST_P(MeshRoundTrip, ExistingTargetIsReplaced) {
  TempDir dir;
  const fs::path path = dir / ("m" + GetParam());
  write_text(path, "old content that is longer than the new one will be ........................\n");
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  write_mesh(path, mesh.view());
  expect_bit_identical(read_mesh(path), mesh);
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip, ::testing::Values(".off", ".ply", ".obj"),
                         [](const auto& param_info) { return param_info.param.substr(1); });

namespace {

Mesh small_mesh() {
  Mesh mesh;
  mesh.vertices = {{0.0, 0.0, 0.0}, {1.5, -0.0, 0.1}, {0.25, 1e300, -2.0}, {1e-300, 3.0, 5e-324}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

}  // namespace

TEST(WriteMesh, OffBytes) {
  TempDir dir;
  write_mesh(dir / "m.off", small_mesh().view());
  EXPECT_EQ(read_text(dir / "m.off"),
            "OFF\n"
            "4 2 0\n"
            "0 0 0\n"
            "1.5 -0 0.1\n"
            "0.25 1e+300 -2\n"
            "1e-300 3 5e-324\n"
            "3 0 1 2\n"
            "3 0 2 3\n");
}

TEST(WriteMesh, PlyAsciiBytes) {
  TempDir dir;
  write_mesh(dir / "m.ply", small_mesh().view(), MeshFormat::ply_ascii);
  EXPECT_EQ(read_text(dir / "m.ply"),
            "ply\n"
            "format ascii 1.0\n"
            "element vertex 4\n"
            "property double x\n"
            "property double y\n"
            "property double z\n"
            "element face 2\n"
            "property list uchar int vertex_indices\n"
            "end_header\n"
            "0 0 0\n"
            "1.5 -0 0.1\n"
            "0.25 1e+300 -2\n"
            "1e-300 3 5e-324\n"
            "3 0 1 2\n"
            "3 0 2 3\n");
}

TEST(WriteMesh, ObjBytes) {
  TempDir dir;
  write_mesh(dir / "m.obj", small_mesh().view());
  EXPECT_EQ(read_text(dir / "m.obj"),
            "v 0 0 0\n"
            "v 1.5 -0 0.1\n"
            "v 0.25 1e+300 -2\n"
            "v 1e-300 3 5e-324\n"
            "f 1 2 3\n"
            "f 1 3 4\n");
}

TEST(WriteMesh, ExtensionIsCaseInsensitive) {
  TempDir dir;
  write_mesh(dir / "M.OFF", small_mesh().view());
  EXPECT_TRUE(read_text(dir / "M.OFF").starts_with("OFF\n"));
  EXPECT_EQ(mesh_format_from_path("x/y.Ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_from_path("x/y.obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_from_path("x/y.stl"), std::nullopt);
  EXPECT_EQ(mesh_format_from_path("x/off"), std::nullopt);
}

TEST(WriteMesh, ExplicitFormatOverridesExtension) {
  TempDir dir;
  write_mesh(dir / "m.txt", small_mesh().view(), MeshFormat::obj);
  expect_bit_identical(read_mesh(dir / "m.txt", MeshFormat::obj), small_mesh());
}

TEST(WriteMeshErrors, UnknownOrMissingExtension) {
  TempDir dir;
  EXPECT_EQ(write_error_of([&] { write_mesh(dir / "out.stl", small_mesh().view()); }),
            (dir / "out.stl").string() + ": unknown mesh format extension '.stl' (supported: .off, .ply, .obj, .xml, .gpkg)");
  EXPECT_EQ(write_error_of([&] { write_mesh(dir / "out", small_mesh().view()); }),
            (dir / "out").string() + ": missing mesh format extension (supported: .off, .ply, .obj, .xml, .gpkg)");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteMeshErrors, InvalidMeshIsRejectedBeforeTouchingDisk) {
  TempDir dir;
  const fs::path path = dir / "m.off";
  write_text(path, "previous\n");

  Mesh bad_index = small_mesh();
  bad_index.triangles.push_back({0, 1, 4});
  EXPECT_EQ(write_error_of([&] { write_mesh(path, bad_index.view()); }),
            path.string() + ": triangle 2 refers to vertex 4, but there are only 4 vertices");

  Mesh bad_coord = small_mesh();
  bad_coord.vertices[3][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(write_error_of([&] { write_mesh(path, bad_coord.view()); }),
            path.string() + ": vertex 3 has a non-finite coordinate");
  bad_coord.vertices[3][2] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(write_error_of([&] { write_mesh(path, bad_coord.view()); }),
            path.string() + ": vertex 3 has a non-finite coordinate");

  EXPECT_EQ(read_text(path), "previous\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.off"});
}

namespace {

// A mesh handed out one element per block, the smallest blocks a writer can get.
class OneByOne final : public MeshSource {
 public:
  explicit OneByOne(const Mesh& mesh) : mesh_(mesh) {}
  std::size_t vertex_count() const override { return mesh_.vertices.size(); }
  std::size_t triangle_count() const override { return mesh_.triangles.size(); }
  void each_vertex_block(const std::function<void(VertexBlock)>& take) const override {
    for (const auto& v : mesh_.vertices) take(VertexBlock(&v, 1));
  }
  void each_triangle_block(const std::function<void(TriangleBlock)>& take) const override {
    for (const auto& t : mesh_.triangles) take(TriangleBlock(&t, 1));
  }

 private:
  const Mesh& mesh_;
};

}  // namespace

TEST(WriteMesh, FromASourceTheSameBytesAsFromAView) {
  TempDir from_view, from_source;
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);  // LandXML's date and time
  const Mesh mesh = small_mesh();
  for (const MeshFormat format :
       {MeshFormat::off, MeshFormat::ply, MeshFormat::ply_ascii, MeshFormat::obj, MeshFormat::landxml}) {
    write_mesh(from_view / "m", mesh.view(), format);
    write_mesh(from_source / "m", OneByOne(mesh), format);
    EXPECT_EQ(read_text(from_source / "m"), read_text(from_view / "m")) << mesh_format_name(format);
  }
  ::unsetenv("SOURCE_DATE_EPOCH");
}

// A mesh handed out in blocks of `block` elements.
class InBlocks final : public MeshSource {
 public:
  InBlocks(const Mesh& mesh, std::size_t block) : mesh_(mesh), block_(block) {}
  std::size_t vertex_count() const override { return mesh_.vertices.size(); }
  std::size_t triangle_count() const override { return mesh_.triangles.size(); }
  void each_vertex_block(const std::function<void(VertexBlock)>& take) const override {
    for (std::size_t k = 0; k < mesh_.vertices.size(); k += block_)
      take(VertexBlock(mesh_.vertices).subspan(k, std::min(block_, mesh_.vertices.size() - k)));
  }
  void each_triangle_block(const std::function<void(TriangleBlock)>& take) const override {
    for (std::size_t k = 0; k < mesh_.triangles.size(); k += block_)
      take(TriangleBlock(mesh_.triangles).subspan(k, std::min(block_, mesh_.triangles.size() - k)));
  }

 private:
  const Mesh& mesh_;
  std::size_t block_;
};

TEST(WriteMesh, ABinaryPlyOfManyWriteBlocksIsTheSameInBlocksOfAnySize) {
  // 5.6 MB of records: the writer's 1 MiB blocks are filled from slices of
  // the source's blocks, whatever their size (one element, 16384 as
  // tin build hands out, or the whole mesh at once).
  Mesh mesh;
  for (std::uint32_t k = 0; k < 120000; ++k)
    mesh.vertices.push_back({k * 0.1 + 1e-7, -1.0 / (k + 3), std::ldexp(double(k), -40)});
  for (std::uint32_t k = 0; k + 2 < 120000; ++k) mesh.triangles.push_back({k, k + 1, (k * 7919u + 2) % 120000u});
  TempDir dir;
  write_mesh(dir / "view.ply", mesh.view());
  const std::string bytes = read_text(dir / "view.ply");
  const std::size_t header = bytes.find("end_header\n") + 11;
  EXPECT_EQ(bytes.size(), header + 120000 * 24 + 119998 * 13);
  expect_bit_identical(read_mesh(dir / "view.ply"), mesh);
  write_mesh(dir / "one.ply", OneByOne(mesh), MeshFormat::ply);
  EXPECT_EQ(read_text(dir / "one.ply"), bytes);
  for (const std::size_t block : {std::size_t(16384), std::size_t(43691), std::size_t(1) << 20}) {
    write_mesh(dir / "blocks.ply", InBlocks(mesh, block), MeshFormat::ply);
    EXPECT_EQ(read_text(dir / "blocks.ply"), bytes) << block;
  }
}

TEST(WriteMeshErrors, ABadSourceElementLeavesTheTargetUntouched) {
  TempDir dir;
  const fs::path path = dir / "m.ply";
  write_text(path, "previous\n");
  Mesh bad_index = small_mesh();
  bad_index.triangles.push_back({0, 1, 4});
  EXPECT_EQ(write_error_of([&] { write_mesh(path, OneByOne(bad_index), MeshFormat::ply); }),
            path.string() + ": triangle 2 refers to vertex 4, but there are only 4 vertices");
  Mesh bad_coord = small_mesh();
  bad_coord.vertices[3][0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(write_error_of([&] { write_mesh(path, OneByOne(bad_coord), MeshFormat::obj); }),
            path.string() + ": vertex 3 has a non-finite coordinate");
  EXPECT_EQ(read_text(path), "previous\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.ply"});
}

TEST(WriteMeshErrors, MissingDirectory) {
  TempDir dir;
  const fs::path path = dir / "no" / "such" / "m.ply";
  const std::string what = write_error_of([&] { write_mesh(path, small_mesh().view()); });
  EXPECT_TRUE(what.starts_with(path.string() + ": cannot create temporary file '" +
                               (dir / "no" / "such" / ".m.ply.tmp.").string()))
      << what;
  EXPECT_TRUE(what.ends_with("': No such file or directory")) << what;
  EXPECT_TRUE(dir.entries().empty());
}

// ---- read_mesh: tolerated input --------------------------------------------

TEST(ReadMesh, OffWithCommentsBlankLinesAndCrlf) {
  const Mesh m = parse_mesh(
      "# exported by something\r\n"
      "OFF\r\n"
      "\r\n"
      "3 1 3   # vertices faces edges\r\n"
      "0 0 0\r\n"
      "# a comment between vertices\r\n"
      "1\t0 0\r\n"
      "0 1 2.5\r\n"
      "3 0 1 2 # the face\r\n",
      MeshFormat::off, "m.off");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[2][2], 2.5);
  EXPECT_EQ(m.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}}));
}

TEST(ReadMesh, OffCountsWithoutEdges) {
  const Mesh m = parse_mesh("OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n", MeshFormat::off, "m.off");
  EXPECT_EQ(m.triangles, (std::vector<std::array<std::uint32_t, 3>>{{2, 1, 0}}));
}

TEST(ReadMesh, ObjWithCommentsAndOtherStatements) {
  const Mesh m = parse_mesh(
      "# comment\n"
      "mtllib terrain.mtl\n"
      "o terrain\n"
      "v 0 0 0\n"
      "v 1 0 0   # trailing\n"
      "\n"
      "v 0 1 0\n"
      "v 1 1 1\r\n"
      "vt 0 0\n"
      "vn 0 0 1\n"
      "g ground\n"
      "s off\n"
      "usemtl grass\n"
      "f 1 2 3\n"
      "f 2/1 4/1 3/1\n"
      "f 1//1 2//1 4//1\n"
      "f 1/1/1 2/1/1 3/1/1\n"
      "f -3 -1 -2\n",
      MeshFormat::obj, "m.obj");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[3][2], 1.0);
  EXPECT_EQ(m.triangles, (std::vector<std::array<std::uint32_t, 3>>{
                             {0, 1, 2}, {1, 3, 2}, {0, 1, 3}, {0, 1, 2}, {1, 3, 2}}));
}

TEST(ReadMesh, PlyWithExtraPropertiesAndElements) {
  const Mesh m = parse_mesh(
      "ply\r\n"
      "format ascii 1.0\n"
      "comment made by hand\n"
      "obj_info nothing\n"
      "element vertex 3\n"
      "property float32 z\n"
      "property uchar red\n"
      "property float x\n"
      "property float y\n"
      "element face 1\n"
      "property uchar flags\n"
      "property list uint8 uint32 vertex_index\n"
      "property list uchar float texcoord\n"
      "element edge 1\n"
      "property int vertex1\n"
      "property int vertex2\n"
      "end_header\n"
      "1.5 255 0 0\n"
      "2.5 0 1 0\n"
      "\n"
      "3.5 7 0 1\n"
      "0 3 0 1 2 2 0.5 0.5\n"
      "0 1\n",
      MeshFormat::ply, "m.ply");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[0], (std::array<double, 3>{0, 0, 1.5}));
  EXPECT_EQ(m.vertices[1], (std::array<double, 3>{1, 0, 2.5}));
  EXPECT_EQ(m.vertices[2], (std::array<double, 3>{0, 1, 3.5}));
  EXPECT_EQ(m.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}}));
}

TEST(ReadMesh, PlyWithoutFaces) {
  const Mesh m = parse_mesh(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double z\n"
      "end_header\n1 2 3\n",
      MeshFormat::ply, "m.ply");
  ASSERT_EQ(m.vertices.size(), 1u);
  EXPECT_TRUE(m.triangles.empty());
}

// ---- read_mesh: errors, with exact messages ---------------------------------

TEST(ReadMeshErrors, ByExtensionAndFile) {
  TempDir dir;
  EXPECT_EQ(parse_error_of([&] { read_mesh(dir / "m.stl"); }),
            (dir / "m.stl").string() + ": unknown mesh format extension '.stl' (supported: .off, .ply, .obj, .xml, .gpkg)");
  EXPECT_EQ(parse_error_of([&] { read_mesh(dir / "m"); }),
            (dir / "m").string() + ": missing mesh format extension (supported: .off, .ply, .obj, .xml, .gpkg)");
  EXPECT_EQ(parse_error_of([&] { read_mesh(dir / "m.off"); }),
            (dir / "m.off").string() + ": cannot open: No such file or directory");
  write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_EQ(parse_error_of([&] { read_mesh(dir / "bad.obj"); }),
            (dir / "bad.obj").string() + ":4: face refers to vertex 4, but only 3 vertices are defined so far");
}

TEST(ReadMeshErrors, Off) {
  const auto off = MeshFormat::off;
  EXPECT_EQ(mesh_error("", off), "m: empty file, expected 'OFF' header");
  EXPECT_EQ(mesh_error("# nothing\n", off), "m: empty file, expected 'OFF' header");
  EXPECT_EQ(mesh_error("COFF\n", off), "m:1: expected 'OFF' header, found 'COFF'");
  EXPECT_EQ(mesh_error("OFF\n3\n", off), "m:2: expected counts (vertices faces [edges]), found 1 values");
  EXPECT_EQ(mesh_error("OFF\n3 x 0\n", off), "m:2: 'x' is not a valid count");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1 0 0\n", off),
            "m: unexpected end of file: expected 3 vertices, found 2");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1 0 0 7\n", off), "m:4: expected 3 coordinates (x y z), found 4");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1 abc 0\n", off), "m:4: 'abc' is not a number");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 nan\n", off), "m:5: z coordinate 'nan' is not finite");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1e999 0 0\n", off), "m:4: x coordinate '1e999' is out of double range");
  const std::string verts = "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(mesh_error(verts + "3 0 1 2\n", off), "m: unexpected end of file: expected 2 faces, found 1");
  EXPECT_EQ(mesh_error(verts + "4 0 1 2 0\n", off), "m:6: face with 4 vertices; only triangles are supported");
  EXPECT_EQ(mesh_error(verts + "3 0 1\n", off), "m:6: expected '3 i j k', found 3 values");
  EXPECT_EQ(mesh_error(verts + "3 0 1 2 9\n", off), "m:6: expected '3 i j k', found 5 values");
  EXPECT_EQ(mesh_error(verts + "3 0 1 3\n", off), "m:6: vertex index 3 is out of range (3 vertices)");
  EXPECT_EQ(mesh_error(verts + "3 0 -1 2\n", off), "m:6: '-1' is not a valid vertex index");
  EXPECT_EQ(mesh_error(verts + "3 0 1 2\n3 0 1 2\n0 0 0\n", off), "m:8: unexpected content after the last face");
}

TEST(ReadMeshErrors, Obj) {
  const auto obj = MeshFormat::obj;
  EXPECT_EQ(mesh_error("v 0 0\n", obj), "m:1: expected 3 coordinates after 'v', found 2");
  EXPECT_EQ(mesh_error("v 0 0 0 1\n", obj), "m:1: expected 3 coordinates after 'v', found 4");
  EXPECT_EQ(mesh_error("v 0 0 x\n", obj), "m:1: 'x' is not a number");
  EXPECT_EQ(mesh_error("v 0 inf 0\n", obj), "m:1: y coordinate 'inf' is not finite");
  const std::string verts = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  EXPECT_EQ(mesh_error(verts + "f 1 2 3 4\n", obj), "m:5: face with 4 vertices; only triangles are supported");
  EXPECT_EQ(mesh_error(verts + "f 0 1 2\n", obj), "m:5: vertex index 0 is invalid (OBJ indices start at 1)");
  EXPECT_EQ(mesh_error(verts + "f 1 2 5\n", obj),
            "m:5: face refers to vertex 5, but only 4 vertices are defined so far");
  EXPECT_EQ(mesh_error(verts + "f 1 2 -5\n", obj),
            "m:5: face refers to vertex -5, but only 4 vertices are defined so far");
  EXPECT_EQ(mesh_error(verts + "f 1 2 a/1\n", obj), "m:5: 'a/1' is not a valid vertex index");
  EXPECT_EQ(mesh_error(verts + "curv 0 1 1 2\n", obj), "m:5: unsupported OBJ statement 'curv'");
}

TEST(ReadMeshErrors, Ply) {
  const auto ply = MeshFormat::ply;
  const std::string props = "property double x\nproperty double y\nproperty double z\n";
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\n" + props +
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(mesh_error("", ply), "m:1: expected 'ply' magic line");
  EXPECT_EQ(mesh_error("PLY\n", ply), "m:1: expected 'ply' magic line");
  EXPECT_EQ(mesh_error("ply\nformat binary_middle_endian 1.0\n", ply),
            "m:2: unsupported PLY format 'binary_middle_endian 1.0' (only 'ascii 1.0', "
            "'binary_little_endian 1.0', 'binary_big_endian 1.0')");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nelement vertex 3\n", ply),
            "m: unexpected end of file in PLY header (no 'end_header')");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nelement vertex\n", ply),
            "m:3: malformed PLY header line 'element vertex'");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nproperty double x\n", ply),
            "m:3: PLY 'property' before any 'element'");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\n", ply),
            "m:4: unknown PLY property type 'float128'");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nend_header\n", ply), "m: PLY header has no 'vertex' element");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty double x\nproperty double z\nend_header\n",
                       ply),
            "m: PLY 'vertex' element lacks property 'y'");
  EXPECT_EQ(mesh_error("ply\nformat ascii 1.0\nelement vertex 0\n" + props +
                           "element face 0\nproperty list uchar int corners\nend_header\n",
                       ply),
            "m: PLY 'face' element lacks a list property 'vertex_indices'");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0\n", ply), "m:11: too few values for element 'vertex'");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0 0\n", ply), "m:11: too many values for element 'vertex'");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n", ply),
            "m: unexpected end of file: expected 3 'vertex' records, found 2");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n0 1 0\n", ply),
            "m: unexpected end of file: expected 1 'face' records, found 0");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n0 1 -inf\n", ply), "m:12: z coordinate '-inf' is not finite");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n", ply),
            "m:13: face with 4 vertices; only triangles are supported");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ply),
            "m:13: vertex index 3 is out of range (3 vertices)");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 5\n", ply), "m:13: too many values for element 'face'");
  EXPECT_EQ(mesh_error(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n1 1 1\n", ply),
            "m:14: unexpected content after the last element");
}

// ---- write_file_atomically ---------------------------------------------------

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path path = dir / "out.txt";
  write_file_atomically(path, [](std::ostream& os) { os << "hello\n"; });
  EXPECT_EQ(read_text(path), "hello\n");
  write_file_atomically(path, [](std::ostream& os) { os << "bye"; });
  EXPECT_EQ(read_text(path), "bye");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, LargeAndBinaryContent) {
  TempDir dir;
  const fs::path path = dir / "blob.bin";
  std::string blob(3 * 1024 * 1024 + 17, '\0');
  std::mt19937 rng(5);
  for (char& c : blob) c = static_cast<char>(rng());
  write_file_atomically(path, [&](std::ostream& os) {
    os.write(blob.data(), 10);  // small writes go through the buffer,
    os.put(blob[10]);
    os.write(blob.data() + 11, static_cast<std::streamsize>(blob.size() - 11));  // large ones bypass it
  });
  EXPECT_EQ(read_text(path), blob);
}

TEST(AtomicFile, ThrowingFillLeavesTargetUntouched) {
  TempDir dir;
  const fs::path path = dir / "out.txt";
  write_text(path, "original");

  try {
    write_file_atomically(path, [](std::ostream& os) {
      os << std::string(200000, 'x');  // some of it already on disk
      throw std::runtime_error("boom");
    });
    FAIL() << "no exception";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": boom");
    try {
      std::rethrow_if_nested(e);
      FAIL() << "not nested";
    } catch (const std::runtime_error& inner) {
      EXPECT_STREQ(inner.what(), "boom");
    }
  }
  EXPECT_EQ(read_text(path), "original");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});

  EXPECT_EQ(write_error_of([&] { write_file_atomically(path, [](std::ostream&) { throw 42; }); }),
            path.string() + ": unknown exception while writing");
  EXPECT_EQ(write_error_of([&] {
              write_file_atomically(path, [](std::ostream&) { throw WriteError("custom: message"); });
            }),
            "custom: message");
  EXPECT_EQ(read_text(path), "original");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, FailedStreamIsAFailure) {
  TempDir dir;
  const fs::path path = dir / "out.txt";
  write_text(path, "original");
  EXPECT_EQ(write_error_of([&] {
              write_file_atomically(path, [](std::ostream& os) {
                os << "partial";
                os.setstate(std::ios::failbit);
              });
            }),
            path.string() + ": cannot write: output stream failed");
  EXPECT_EQ(read_text(path), "original");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, MissingDirectory) {
  TempDir dir;
  const fs::path path = dir / "missing" / "out.txt";
  const std::string what = write_error_of([&] { write_file_atomically(path, [](std::ostream& os) { os << "x"; }); });
  EXPECT_TRUE(what.starts_with(path.string() + ": cannot create temporary file '" +
                               (dir / "missing" / ".out.txt.tmp.").string() + std::to_string(::getpid()) + "."))
      << what;
  EXPECT_TRUE(what.ends_with("': No such file or directory")) << what;
  EXPECT_FALSE(fs::exists(dir / "missing"));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, TargetIsADirectory) {
  TempDir dir;
  fs::create_directory(dir / "taken");
  write_text(dir / "taken" / "inside", "keep");
  EXPECT_EQ(write_error_of([&] { write_file_atomically(dir / "taken", [](std::ostream& os) { os << "x"; }); }),
            (dir / "taken").string() + ": cannot rename temporary file onto target: Is a directory");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken"});
  EXPECT_EQ(read_text(dir / "taken" / "inside"), "keep");
}

TEST(AtomicFile, NotAFileName) {
  TempDir dir;
  EXPECT_EQ(write_error_of([&] { write_file_atomically(dir.path() / "", [](std::ostream&) {}); }),
            (dir.path() / "").string() + ": not a file name");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, WriteErrorFromTheFileSystem) {
  // RLIMIT_FSIZE makes write() fail with EFBIG once the file reaches 4 KiB:
  // a real mid-write failure (like a full disk) without needing one.
  TempDir dir;
  const fs::path path = dir / "out.txt";
  write_text(path, "original");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 4096;
  void (*old_handler)(int) = ::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string what =
      write_error_of([&] { write_file_atomically(path, [](std::ostream& os) { os << std::string(1 << 20, 'y'); }); });
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(what, path.string() + ": cannot write: File too large");
  EXPECT_EQ(read_text(path), "original");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, KeepsPermissionsOfReplacedFile) {
  TempDir dir;
  const fs::path path = dir / "out.txt";
  write_text(path, "original");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_file_atomically(path, [](std::ostream& os) { os << "new"; });
  EXPECT_EQ(read_text(path), "new");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(AtomicFile, ConcurrentWritersNeverExposePartialFiles) {
  TempDir dir;
  const fs::path path = dir / "shared.txt";
  constexpr int writers = 8;
  constexpr int rounds = 20;
  std::vector<std::thread> threads;
  for (int w = 0; w < writers; ++w) {
    threads.emplace_back([&, w] {
      const std::string content(100000 + w, static_cast<char>('a' + w));
      for (int r = 0; r < rounds; ++r) write_file_atomically(path, [&](std::ostream& os) { os << content; });
    });
  }
  // Meanwhile every read sees one writer's complete content.
  for (int r = 0; r < 200; ++r) {
    const std::string seen = read_text(path);
    if (seen.empty()) continue;  // not created yet
    ASSERT_EQ(seen.size(), 100000u + static_cast<unsigned>(seen[0] - 'a'));
    ASSERT_EQ(std::count(seen.begin(), seen.end(), seen[0]), static_cast<long>(seen.size()));
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"shared.txt"});
}

TEST(AtomicFile, WriteMeshFailureKeepsExistingTarget) {
  TempDir dir;
  fs::create_directory(dir / "m.obj");  // rename onto a directory fails
  EXPECT_EQ(write_error_of([&] { write_mesh(dir / "m.obj", small_mesh().view()); }),
            (dir / "m.obj").string() + ": cannot rename temporary file onto target: Is a directory");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.obj"});
}
