// XYZ/CSV headers and --columns, PNEZD/PENZD survey files, and the format
// dispatcher: accepted syntax and the exact error messages.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>
#include <string>

#include "tin_io/delimited_reader.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/point_input.hpp"
#include "tin_io/survey_reader.hpp"
#include "tin_io/text_column.hpp"

#include "io_test_support.hpp"

namespace fs = std::filesystem;
using namespace tin::io;
using tin::io::testing::parse_error_of;
using tin::io::testing::TempDir;

namespace {


PointTable csv(const std::string& text, const std::string& columns = "") {
  return parse_delimited_points(text, "in.csv", columns.empty() ? ColumnSpec{} : parse_column_spec(columns));
}
std::string csv_error(const std::string& text, const std::string& columns = "") {
  return parse_error_of([&] { csv(text, columns); });
}
std::string spec_error(const std::string& columns) {
  return parse_error_of([&] { parse_column_spec(columns); });
}

PointTable survey(const std::string& text, SurveyOrder order = SurveyOrder::pnezd) {
  return parse_survey_points(text, "pts.txt", order);
}
std::string survey_error(const std::string& text, SurveyOrder order = SurveyOrder::pnezd) {
  return parse_error_of([&] { survey(text, order); });
}


}  // namespace

// ---- headers -----------------------------------------------------------------

TEST(DelimitedHeader, NamesInAnyOrderAndCase) {
  const PointTable t = csv("Elevation;Northing;Easting\n3;2;1\n30;20;10\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.x[0], 1.0);
  EXPECT_EQ(t.y[0], 2.0);
  EXPECT_EQ(t.z[0], 3.0);
  EXPECT_EQ(t.x[1], 10.0);
  EXPECT_EQ(t.source_line[0], 2u);
  EXPECT_FALSE(t.has_ids());
}

TEST(DelimitedHeader, KnownSpellings) {
  const char* headers[] = {"x,y,z",          "X Y Z",           "lon,lat,elev",   "LONG,LAT,HEIGHT",
                           "e,n,z",          "lng\tlat\talt",   "\"x\",\"y\",\"z\"", "Easting,Northing,Elevation",
                           "longitude;latitude;altitude"};
  for (const char* header : headers) {
    SCOPED_TRACE(header);
    const PointTable t = csv(std::string(header) + "\n1,2,3\n");
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t.x[0], 1.0);
    EXPECT_EQ(t.y[0], 2.0);
    EXPECT_EQ(t.z[0], 3.0);
  }
  // lat before lon: the columns follow the names.
  const PointTable t = csv("lat,lon,alt\n45,7,300\n");
  EXPECT_EQ(t.x[0], 7.0);
  EXPECT_EQ(t.y[0], 45.0);
}

TEST(DelimitedHeader, IdDescriptionAndOtherColumns) {
  const PointTable t = csv("id,x,y,z,intensity,code\nP1,1,2,3,77,tree\nP2,4,5,6,78,\"rock\"\n");
  ASSERT_EQ(t.size(), 2u);
  ASSERT_TRUE(t.has_ids());
  ASSERT_TRUE(t.has_descriptions());
  EXPECT_EQ(t.id[0], "P1");
  EXPECT_EQ(t.id[1], "P2");
  EXPECT_EQ(t.description[0], "tree");
  EXPECT_EQ(t.description[1], "rock");
  EXPECT_EQ(t.z[1], 6.0);
}

TEST(DelimitedHeader, TwoColumnHeaderMeansZeroElevation) {
  const PointTable t = csv("x,y\n1,2\n");
  EXPECT_EQ(t.z[0], 0.0);
}

TEST(DelimitedHeader, Errors) {
  EXPECT_EQ(csv_error("x,z,intensity\n1,2,3\n"),
            "in.csv:1: the header names no y column (y, northing, n, lat, latitude): name the columns with --columns");
  EXPECT_EQ(csv_error("x,y,intensity\n1,2,3\n"),
            "in.csv:1: the header names no z column (z, elevation, height, alt): name the columns with --columns");
  EXPECT_EQ(csv_error("x,y,z,elev\n1,2,3,4\n"),
            "in.csv:1: the header names two z columns, 'z' and 'elev': choose one with --columns");
  EXPECT_EQ(csv_error("x,y,z\n1,2\n"), "in.csv:2: expected 3 columns like line 1, found 2");
  EXPECT_EQ(csv_error("x,y,z\n"), "in.csv: no points in input");
  EXPECT_EQ(csv_error("x,y,z\n1,abc,3\n"), "in.csv:2: 'abc' is not a number");
}

// ---- --columns -----------------------------------------------------------------

TEST(DelimitedColumns, ByPosition) {
  const PointTable t = csv("7 200 100 5 spot height\n", "id,y,x,z,description");
  // "spot height" is two fields: the line has 6, the spec reads 5 of them.
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.id[0], "7");
  EXPECT_EQ(t.x[0], 100.0);
  EXPECT_EQ(t.y[0], 200.0);
  EXPECT_EQ(t.z[0], 5.0);
  EXPECT_EQ(t.description[0], "spot");

  const PointTable skip = csv("1,9,2,3\n", "x,-,y,z");
  EXPECT_EQ(skip.y[0], 2.0);
  EXPECT_EQ(skip.z[0], 3.0);
  // A header is skipped; its names do not matter.
  const PointTable header = csv("a,b,c\n1,2,3\n", "z,x,y");
  EXPECT_EQ(header.x[0], 2.0);
  EXPECT_EQ(header.z[0], 1.0);
  EXPECT_EQ(header.source_line[0], 2u);
  // Without z: elevation 0.
  EXPECT_EQ(csv("1,2,3\n", "x,y").z[0], 0.0);
}

TEST(DelimitedColumns, ByReference) {
  const PointTable numbers = csv("1 2 3 4 5\n", "x=4,y=2,z=5");
  EXPECT_EQ(numbers.x[0], 4.0);
  EXPECT_EQ(numbers.y[0], 2.0);
  EXPECT_EQ(numbers.z[0], 5.0);
  const PointTable names = csv("\"Pt\",\"East\",\"North\",\"H\"\nA,1,2,3\n", "x=east,y=North,z=H,id=pt");
  EXPECT_EQ(names.x[0], 1.0);
  EXPECT_EQ(names.z[0], 3.0);
  EXPECT_EQ(names.id[0], "A");
}

TEST(DelimitedColumns, Errors) {
  EXPECT_EQ(csv_error("1,2,3\n", "x=1,y=2,z=H"),
            "in.csv:1: --columns names header columns, but this line is not a header row");
  EXPECT_EQ(csv_error("a,b,c\n1,2,3\n", "x=a,y=b,z=H"),
            "in.csv:1: --columns names column 'H', which the header does not have");
  EXPECT_EQ(csv_error("1,2,3\n", "x=1,y=2,z=5"), "in.csv:1: --columns names column 5, but the line has 3");
  EXPECT_EQ(csv_error("1,2\n", "x,y,z"), "in.csv:1: --columns names column 3, but the line has 2");
  EXPECT_EQ(csv_error("1,2,3\n4,5\n", "x,y,z"), "in.csv:2: expected 3 columns like line 1, found 2");
  EXPECT_EQ(spec_error("x,y,q"), "--columns: unknown column role 'q' (x, y, z, id, description, -)");
  EXPECT_EQ(spec_error("x,x,y"), "--columns: x is given twice");
  EXPECT_EQ(spec_error("x,z"), "--columns: x and y are required");
  EXPECT_EQ(spec_error("x=0,y=1"), "--columns: 'x=0': columns are numbered from 1");
  EXPECT_EQ(spec_error("x=1,y"), "--columns: 'y': expected ROLE=COLUMN");
  EXPECT_EQ(spec_error("x,,y"), "--columns: empty item in ',y'");
}

// ---- PNEZD / PENZD -----------------------------------------------------------

TEST(Survey, PnezdCommaSeparatedWithDescriptions) {
  const PointTable t = survey("1,5000.25,1000.5,101.2,TOP BANK, NORTH SIDE\n2,5001,1001,100\n3,5002,1002,99,\n");
  ASSERT_EQ(t.size(), 3u);
  // x is the easting, y the northing.
  EXPECT_EQ(t.x[0], 1000.5);
  EXPECT_EQ(t.y[0], 5000.25);
  EXPECT_EQ(t.z[0], 101.2);
  EXPECT_EQ(t.id[0], "1");
  EXPECT_EQ(t.description[0], "TOP BANK, NORTH SIDE");
  EXPECT_EQ(t.description[1], "");
  EXPECT_EQ(t.description[2], "");
  EXPECT_EQ(t.source_line[2], 3u);
}

TEST(Survey, BlankSeparatedHeaderCommentsAndCrlf) {
  const PointTable t = survey("\xEF\xBB\xBFP N E Z D\r\n# from the total station\r\n\r\nCP7  200.5  100.5  12  fence #3, corner\r\n");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.id[0], "CP7");
  EXPECT_EQ(t.x[0], 100.5);
  EXPECT_EQ(t.y[0], 200.5);
  EXPECT_EQ(t.description[0], "fence #3, corner");
  EXPECT_EQ(t.source_line[0], 4u);
}

TEST(Survey, PenzdSwapsTheSecondAndThirdField) {
  const PointTable t = survey("10 100.5 200.5 12 spot\n", SurveyOrder::penzd);
  EXPECT_EQ(t.x[0], 100.5);
  EXPECT_EQ(t.y[0], 200.5);
  EXPECT_EQ(t.id[0], "10");
}

TEST(Survey, Errors) {
  EXPECT_EQ(survey_error("1,2,3\n"), "pts.txt:1: expected point number, northing, easting and elevation, found 3 fields");
  EXPECT_EQ(survey_error("1\n"), "pts.txt:1: expected point number, northing, easting and elevation, found 1 field");
  EXPECT_EQ(survey_error("1 2 3\n", SurveyOrder::penzd),
            "pts.txt:1: expected point number, easting, northing and elevation, found 3 fields");
  EXPECT_EQ(survey_error("1,2,,3\n"), "pts.txt:1: empty field: a comma must stand between two numbers");
  EXPECT_EQ(survey_error("1,2,3,4\n2,abc,3,4\n"), "pts.txt:2: northing 'abc' is not a number");
  EXPECT_EQ(survey_error("1,2,3,4\n2,1,abc,4\n"), "pts.txt:2: easting 'abc' is not a number");
  EXPECT_EQ(survey_error("1,2,3,nan\n"), "pts.txt:1: elevation 'nan' is not finite");
  EXPECT_EQ(survey_error("1,2,1e999,4\n"), "pts.txt:1: easting '1e999' is out of double range");
  EXPECT_EQ(survey_error("P,N,E,Z,D\n"), "pts.txt: no points in input");
  EXPECT_EQ(survey_error(""), "pts.txt: no points in input");
}

// ---- the dispatcher ------------------------------------------------------------

TEST(PointInput, FormatByExtensionAndByName) {
  EXPECT_EQ(point_format_from_path("a/b.XYZ"), PointFormat::xyz);
  EXPECT_EQ(point_format_from_path("b.txt"), PointFormat::xyz);
  EXPECT_EQ(point_format_from_path("b.csv"), PointFormat::csv);
  EXPECT_EQ(point_format_from_path("b.las"), PointFormat::las);
  EXPECT_EQ(point_format_from_path("b.tif"), PointFormat::gdal);
  EXPECT_EQ(point_format_from_path("b.tiff"), PointFormat::gdal);
  EXPECT_EQ(point_format_from_path("b.gpkg"), PointFormat::ogr);
  EXPECT_EQ(point_format_from_path("b.shp"), PointFormat::ogr);
  EXPECT_EQ(point_format_from_path("b.geojson"), PointFormat::ogr);
  EXPECT_EQ(point_format_from_path("b.json"), PointFormat::ogr);
  EXPECT_EQ(point_format_from_path("b.dat"), std::nullopt);
  for (const char* name : {"xyz", "csv", "pnezd", "penzd", "las", "gdal", "ogr"}) {
    const auto format = point_format_from_name(name);
    ASSERT_TRUE(format) << name;
    EXPECT_EQ(point_format_name(*format), name);
  }
  EXPECT_EQ(point_format_from_name("XYZ"), std::nullopt);
}

TEST(PointInput, ReadsEachTextFormat) {
  TempDir dir;
  const fs::path pnezd = dir.write("survey.txt", "1,200,100,5,MH\n");
  PointReadOptions options;
  options.format = PointFormat::pnezd;
  const PointTable t = read_point_table(pnezd, options);
  EXPECT_EQ(t.x[0], 100.0);
  EXPECT_EQ(t.id[0], "1");
  // The same file as xyz by its extension has five columns and no header.
  EXPECT_EQ(parse_error_of([&] { read_point_table(pnezd); }),
            pnezd.string() + ":1: 'MH' is not a number");
  const fs::path columns = dir.write("c.dat", "1;2;3\n");
  options = {};
  options.format = PointFormat::csv;
  options.columns = parse_column_spec("y,x,z");
  EXPECT_EQ(read_point_table(columns, options).x[0], 2.0);
}

TEST(PointInput, Errors) {
  TempDir dir;
  const fs::path dat = dir.write("p.dat", "1 2 3\n");
  EXPECT_EQ(parse_error_of([&] { read_point_table(dat); }),
            dat.string() + ": cannot tell the point format from the extension '.dat' (supported: .xyz, .txt, .csv, "
                           ".las, .tif, .tiff, .gpkg, .shp, .geojson, .json); use --format");
  const fs::path xyz = dir.write("p.xyz", "1 2 3\n");
  PointReadOptions options;
  options.classes = {2};
  EXPECT_EQ(parse_error_of([&] { read_point_table(xyz, options); }), xyz.string() + ": --class applies to las input, not xyz");
  options = {};
  options.elevation_field = "H";
  EXPECT_EQ(parse_error_of([&] { read_point_table(xyz, options); }),
            xyz.string() + ": --elevation-field applies to ogr input, not xyz");
  options = {};
  options.format = PointFormat::las;
  options.columns = ColumnSpec{};
  EXPECT_EQ(parse_error_of([&] { read_point_table(xyz, options); }),
            xyz.string() + ": --columns applies to xyz and csv input, not las");
}

TEST(PointInput, AppendKeepsColumnsAligned) {
  PointTable a = csv("1 2 3\n");
  PointTable b = survey("P1 20 10 5 desc\n");
  append_points(a, std::move(b));
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(a.id.size(), 2u);
  ASSERT_EQ(a.description.size(), 2u);
  EXPECT_EQ(a.id[0], "");
  EXPECT_EQ(a.id[1], "P1");
  EXPECT_EQ(a.description[1], "desc");
  EXPECT_EQ(a.x[1], 10.0);
}

// ---- reading files in blocks -----------------------------------------------------

namespace {

void expect_same_table(const PointTable& a, const PointTable& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.source_line, b.source_line);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.description, b.description);
}

}  // namespace

// Files are read in 1 MiB blocks: lines across block boundaries, CRLF and LF
// mixed, a comment line longer than a block, a byte order mark and a last
// line without terminator read as from memory.
TEST(PointInput, FilesReadInBlocksGiveTheSameTableAsMemory) {
  TempDir dir;
  std::string xyz = "\xEF\xBB\xBF";
  std::string pnezd;
  for (int i = 0; i < 150000; ++i) {
    const std::string n = std::to_string(i);
    const std::string end = i % 3 ? "\r\n" : "\n";
    xyz += n + " " + std::to_string(i % 977) + ".25 " + std::string(i % 11, ' ') + "-" + n + end;
    pnezd += "P" + n + "," + std::to_string(i % 977) + "," + n + ",1.5,desc " + std::string(i % 13, 'x') + end;
    if (i == 70000) {
      xyz += "#" + std::string(3 << 20, 'c') + "\n";
      pnezd += "#" + std::string(3 << 20, 'c') + "\n";
    }
  }
  xyz += "1e3 2e3 3e3";  // no terminator
  pnezd += "Q,1,2,3";
  const PointTable from_file = read_delimited_points(dir.write("big.xyz", xyz));
  EXPECT_EQ(from_file.size(), 150001u);
  expect_same_table(from_file, parse_delimited_points(xyz, "big.xyz"));
  expect_same_table(read_survey_points(dir.write("big.txt", pnezd), SurveyOrder::pnezd),
                    parse_survey_points(pnezd, "big.txt", SurveyOrder::pnezd));
  // A stream (standard input) is read in the same blocks.
  std::istringstream xyz_stream(xyz), pnezd_stream(pnezd);
  expect_same_table(read_delimited_points(xyz_stream, "big.xyz"), from_file);
  expect_same_table(read_survey_points(pnezd_stream, "big.txt", SurveyOrder::pnezd),
                    parse_survey_points(pnezd, "big.txt", SurveyOrder::pnezd));
  // Tiny files: shorter than a byte order mark, and one without terminator.
  EXPECT_EQ(read_delimited_points(dir.write("t.xyz", "1 2")).x[0], 1.0);
  EXPECT_EQ(parse_error_of([&] { read_delimited_points(dir.write("e.xyz", "\n")); }),
            (dir / "e.xyz").string() + ": no points in input");
  EXPECT_EQ(parse_error_of([&] { read_delimited_points(dir.write("b.xyz", "\xEF\xBB")); }),
            (dir / "b.xyz").string() + ":1: '\\xef\\xbb' is not a number");
}

namespace {

// Text whose first block ends between the "\r" and the "\n" of a CRLF line
// (reads of a regular file and of a string stream fill the whole block).
std::string crlf_split_at_the_first_block_border() {
  constexpr std::size_t border = std::size_t{1} << 20;
  std::string text;
  for (int i = 0; text.size() < border - 64; ++i) text += std::to_string(i) + " 0.5 7\r\n";
  while (text.size() < border - 8) text += "#\r\n";
  text.resize(border - 8);  // ends inside a comment line at worst
  text += "\r\n9 9 9\r";   // the CR is the block's last byte
  EXPECT_EQ(text.size(), border);
  text += "\n10 10 10\r\n";
  return text;
}

}  // namespace

TEST(PointInput, CrlfSplitAcrossTheBlockBorder) {
  TempDir dir;
  const std::string text = crlf_split_at_the_first_block_border();
  const PointTable memory = parse_delimited_points(text, "split.xyz");
  ASSERT_GE(memory.size(), 2u);
  EXPECT_EQ(memory.z[memory.size() - 2], 9.0);  // not "9\r": the CR is no part of the number
  EXPECT_EQ(memory.x.back(), 10.0);
  std::istringstream in(text);
  expect_same_table(read_delimited_points(dir.write("split.xyz", text)), memory);
  expect_same_table(read_delimited_points(in, "split.xyz"), memory);
}

// A bad line in a later block is named by its line number, whichever way the
// text is read.
TEST(PointInput, ErrorsPastTheFirstBlockNameTheirLine) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 200000; ++i) text += std::to_string(i) + " " + std::to_string(i) + " 1\n";
  text += "5 5\n";  // line 200001, in the third block
  const fs::path file = dir.write("bad.xyz", text);
  std::istringstream in(text);
  const std::string expected = ":200001: expected 3 columns like line 1, found 2";
  EXPECT_EQ(parse_error_of([&] { parse_delimited_points(text, "bad.xyz"); }), "bad.xyz" + expected);
  EXPECT_EQ(parse_error_of([&] { read_delimited_points(in, "bad.xyz"); }), "bad.xyz" + expected);
  EXPECT_EQ(parse_error_of([&] { read_delimited_points(file); }), file.string() + expected);
}

// A large block is parsed in two parts at once (the second on another
// thread): ids and descriptions of a CSV with a header come out in order,
// and of two bad lines the first in the file is the one reported, whether
// both lie in one block (either part) or the second alone is bad.
TEST(PointInput, BlocksParsedInTwoPartsKeepOrderAndTheFirstError) {
  TempDir dir;
  std::string csv = "id,x,y,z,code\n";
  for (int i = 0; i < 120000; ++i)
    csv += "P" + std::to_string(i) + "," + std::to_string(i) + ".5," + std::to_string(i % 101) + ",1,c" +
           std::string(i % 7, 'q') + "\n";
  const PointTable from_file = read_delimited_points(dir.write("big.csv", csv));
  ASSERT_EQ(from_file.size(), 120000u);
  expect_same_table(from_file, parse_delimited_points(csv, "big.csv"));
  EXPECT_EQ(from_file.id[119999], "P119999");
  EXPECT_EQ(from_file.description[60000], "c" + std::string(60000 % 7, 'q'));

  std::string base;
  for (int i = 0; i < 100000; ++i) base += std::to_string(i) + " " + std::to_string(i) + " 1\n";
  const auto line_start = [&](const std::string& text, int line) {
    std::size_t at = 0;
    for (int k = 1; k < line; ++k) at = text.find('\n', at) + 1;
    return at;
  };
  for (const auto& [first, second] : std::vector<std::pair<int, int>>{
           {30000, 30001}, {30000, 45000}, {52000, 70000}, {2, 99999}, {0, 81234}, {0, 47000}}) {
    std::string text = base;
    // The later line first, so that the earlier one's place stays put.
    text.insert(line_start(text, second), "x y z\n");
    if (first > 0) text.insert(line_start(text, first), "1 2\n");
    const int reported = first > 0 ? first : second;
    const std::string expected = ":" + std::to_string(reported) +
                                 (first > 0 ? ": expected 3 columns like line 1, found 2" : ": 'x' is not a number");
    const fs::path file = dir.write("bad.xyz", text);
    std::istringstream in(text);
    EXPECT_EQ(parse_error_of([&] { read_delimited_points(file); }), file.string() + expected);
    EXPECT_EQ(parse_error_of([&] { read_delimited_points(in, "bad.xyz"); }), "bad.xyz" + expected);
    EXPECT_EQ(parse_error_of([&] { parse_delimited_points(text, "bad.xyz"); }), "bad.xyz" + expected);
  }
}

// Plain "x y z" lines are read by a one-pass path (take_plain_numbers in
// delimited_reader.cpp) when the layout was found automatically; columns
// named by position go through the general path only. Random lines of
// numbers, near-numbers and separators give the same table, or the same
// message, both ways.
TEST(PointInput, PlainLinesReadInOnePassAsByTheGeneralPath) {
  const std::vector<std::string> tokens = {
      "1", "-2.5", "1e3", "1E-3", ".5", "5.", "-0", "00012", "0", "123456789012345678901234567890",
      "+1", "+-1", "--1", "-", ".", "0x10", "1e", "1e+", "1e999", "-1e999", "1e-400", "nan", "inf", "-inf",
      "infinity", "NaN", "\"1\"", "'2'", "1.5.5", "12abc", "1_000", "\xd9\xa1", "1#c", "#", "1\v", "\f2"};
  const std::vector<std::string> separators = {" ", "\t", "  ", ",", ", ", " , ", ";", " ;", ",,", "\r", "", "\v"};
  std::mt19937_64 random(11);
  const auto pick = [&](const std::vector<std::string>& from) { return from[random() % from.size()]; };
  const ColumnSpec by_position3 = parse_column_spec("x,y,z"), by_position2 = parse_column_spec("x,y");
  int fast_lines = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool three = trial % 2 == 0;
    std::string line = random() % 4 == 0 ? pick(separators) : "";
    const int fields = random() % 10 < 7 ? (three ? 3 : 2) : 1 + static_cast<int>(random() % 4);
    for (int k = 0; k < fields; ++k) {
      if (k > 0) line += random() % 8 == 0 ? pick(separators) : (random() % 2 ? " " : ",");
      line += random() % 3 == 0 ? pick(tokens) : std::to_string(static_cast<int>(random() % 2001) - 1000) + "." +
                                                     std::to_string(random() % 1000);
    }
    if (random() % 5 == 0) line += pick(separators);
    if (random() % 10 == 0) line += "# note";
    const std::string text = std::string(three ? "0 0 0" : "0 0") + "\n" + line + "\n9 9" + (three ? " 9" : "") + "\n";
    PointTable automatic, general;
    const std::string automatic_error = parse_error_of([&] { automatic = parse_delimited_points(text, "p.xyz"); });
    const std::string general_error = parse_error_of(
        [&] { general = parse_delimited_points(text, "p.xyz", three ? by_position3 : by_position2); });
    ASSERT_EQ(automatic_error, general_error) << "line '" << line << "'";
    if (automatic_error == "<no exception>") {
      expect_same_table(automatic, general);
      fast_lines += automatic.size() == 3;
    }
  }
  EXPECT_GT(fast_lines, 3000);  // Many trials are good lines of numbers.
}

TEST(PointInput, StreamsThroughTheDispatcher) {
  std::istringstream xyz("1 2 3\n4 5 6");
  const PointTable t = read_point_stream(xyz, "standard input");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.z[1], 6.0);
  PointReadOptions survey_options;
  survey_options.format = PointFormat::penzd;
  std::istringstream penzd("7 10 20 30 spot\n");
  const PointTable s = read_point_stream(penzd, "standard input", survey_options);
  EXPECT_EQ(s.id[0], "7");
  EXPECT_EQ(s.description[0], "spot");
  EXPECT_EQ(s.x[0], 10.0);
  std::istringstream bad("1 2 3\n4 5 x\n");
  EXPECT_EQ(parse_error_of([&] { read_point_stream(bad, "standard input"); }), "standard input:2: 'x' is not a number");
  PointReadOptions raster;
  raster.format = PointFormat::gdal;
  std::istringstream any("");
  EXPECT_EQ(parse_error_of([&] { read_point_stream(any, "standard input", raster); }),
            "standard input: gdal input cannot be read from a stream: GDAL opens files by name");
}

TEST(PointInput, AttributesCanBeSkipped) {
  const std::string text = "P1,20,10,5,TOP BANK\nP2,21,11,6,TOE\n";
  const PointTable kept = parse_survey_points(text, "pts.txt", SurveyOrder::pnezd);
  const PointTable skipped = parse_survey_points(text, "pts.txt", SurveyOrder::pnezd, PointAttributes::skip);
  EXPECT_EQ(kept.description[0], "TOP BANK");
  EXPECT_FALSE(skipped.has_ids());
  EXPECT_FALSE(skipped.has_descriptions());
  EXPECT_EQ(skipped.x, kept.x);
  EXPECT_EQ(skipped.y, kept.y);
  EXPECT_EQ(skipped.source_line, kept.source_line);
  const PointTable csv_skipped =
      parse_delimited_points("id,x,y,z,code\nA,1,2,3,tree\n", "in.csv", {}, PointAttributes::skip);
  EXPECT_FALSE(csv_skipped.has_ids());
  EXPECT_FALSE(csv_skipped.has_descriptions());
  EXPECT_EQ(csv_skipped.z[0], 3.0);
}

TEST(TextColumn, EntriesInOneBuffer) {
  TextColumn c;
  c.push_back("P1");
  c.push_back("");
  c.push_back("TOP BANK, NORTH");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], "P1");
  EXPECT_EQ(c[1], "");
  EXPECT_EQ(c[2], "TOP BANK, NORTH");
  EXPECT_EQ(c.text_bytes(), 17u);
  EXPECT_EQ(c.strings(), (std::vector<std::string>{"P1", "", "TOP BANK, NORTH"}));
  std::vector<std::string_view> seen(c.begin(), c.end());
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[2], "TOP BANK, NORTH");

  TextColumn more;
  more.push_back("Q");
  c.append(more);
  EXPECT_EQ(c[3], "Q");
  c.resize(5);  // grows with empty entries
  EXPECT_EQ(c[4], "");
  c.resize(1);  // shrinks, characters too
  EXPECT_EQ(c.text_bytes(), 2u);
  TextColumn p1;
  p1.push_back("P1");
  EXPECT_EQ(c, p1);
  p1.push_back("");
  EXPECT_NE(c, p1);
  c.resize(0);
  EXPECT_TRUE(c.empty());
  EXPECT_EQ(c.text_bytes(), 0u);
}
