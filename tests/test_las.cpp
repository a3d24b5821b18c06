// The LAS reader against files this test writes: every point data format,
// versions 1.2 to 1.4, scale and offset, classes, extra bytes, WKT records,
// and each refusal of a bad header with its byte offset.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tin_io/errors.hpp"
#include "tin_io/las_reader.hpp"
#include "tin_io/point_input.hpp"

using namespace tin::io;

namespace {

constexpr std::uint16_t minimum_length[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

struct LasPoint {
  std::int32_t x, y, z;
  std::uint8_t classification;
};

// A small LAS writer, only for the tests (the library reads LAS, it does not
// write it). Fields not set stay zero.
struct LasFile {
  unsigned minor = 2;
  unsigned format = 0;
  std::uint16_t record_length = 0;  // 0: the format's minimum
  double scale[3] = {0.01, 0.01, 0.001};
  double offset[3] = {500000.0, 4000000.0, 0.0};
  std::vector<LasPoint> points;
  std::string wkt;              // as a VLR when not empty
  bool wkt_as_extended = false;  // 1.4: as an EVLR after the points instead
  bool legacy_count_zero = false;

  static void put(std::string& s, std::size_t at, std::uint64_t v, std::size_t width) {
    for (std::size_t k = 0; k < width; ++k) s[at + k] = static_cast<char>((v >> (8 * k)) & 0xFF);
  }
  static void put_double(std::string& s, std::size_t at, double v) { put(s, at, std::bit_cast<std::uint64_t>(v), 8); }

  std::string bytes() const {
    const std::size_t header = minor <= 2 ? 227 : minor == 3 ? 235 : 375;
    const std::uint16_t length = record_length ? record_length : minimum_length[format];
    std::string vlrs;
    std::string record;
    if (!wkt.empty()) {
      record.assign(54, '\0');
      std::memcpy(record.data() + 2, "LASF_Projection", 15);
      put(record, 18, 2112, 2);
      record += wkt;
      record += '\0';
    }
    if (!wkt.empty() && !wkt_as_extended) {
      put(record, 20, record.size() - 54, 2);
      vlrs = record;
    }
    std::string s(header, '\0');
    std::memcpy(s.data(), "LASF", 4);
    s[24] = 1;
    s[25] = static_cast<char>(minor);
    put(s, 94, header, 2);
    put(s, 96, header + vlrs.size(), 4);
    put(s, 100, vlrs.empty() ? 0 : 1, 4);
    s[104] = static_cast<char>(format);
    put(s, 105, length, 2);
    put(s, 107, legacy_count_zero ? 0 : points.size(), 4);
    for (int a = 0; a < 3; ++a) put_double(s, 131 + 8 * a, scale[a]), put_double(s, 155 + 8 * a, offset[a]);
    if (minor == 4) put(s, 247, points.size(), 8);
    s += vlrs;
    for (const LasPoint& p : points) {
      std::string r(length, '\0');
      put(r, 0, static_cast<std::uint32_t>(p.x), 4);
      put(r, 4, static_cast<std::uint32_t>(p.y), 4);
      put(r, 8, static_cast<std::uint32_t>(p.z), 4);
      if (format <= 5)
        r[15] = static_cast<char>(p.classification | 0xE0);  // the flag bits above must be masked off
      else
        r[16] = static_cast<char>(p.classification);
      for (std::size_t k = minimum_length[format]; k < length; ++k) r[k] = '\x7f';  // extra bytes
      s += r;
    }
    if (minor == 4 && !wkt.empty() && wkt_as_extended) {
      std::string evlr(60, '\0');
      std::memcpy(evlr.data() + 2, "LASF_Projection", 15);
      put(evlr, 18, 2112, 2);
      put(evlr, 20, wkt.size() + 1, 8);
      put(s, 235, s.size(), 8);
      put(s, 243, 1, 4);
      s += evlr + wkt + '\0';
    }
    return s;
  }
};

std::vector<LasPoint> sample_points() {
  return {{0, 0, 0, 2}, {100, -200, 12345, 1}, {-2147483647 - 1, 2147483647, -5, 2}, {7, 8, 9, 9}};
}

template <class F>
std::string error_of(F&& read) {
  try {
    read();
  } catch (const ParseError& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

// The message of parse_las, after checking that a file (read piecewise at
// offsets) and a stream (forward only, its size known at its end) of the
// same bytes give it too.
std::string las_error(const std::string& bytes, const LasReadOptions& options = {}) {
  static std::atomic<int> counter{0};
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("tin_las_error_" + std::to_string(::getpid()) + "_" +
                                      std::to_string(counter++) + ".las");
  std::ofstream(path, std::ios::binary) << bytes;
  std::string from_file = error_of([&] { read_las(path, options); });
  std::filesystem::remove(path);
  if (from_file.starts_with(path.string())) from_file.replace(0, path.string().size(), "in.las");
  std::istringstream in(bytes);
  const std::string from_stream = error_of([&] { read_las(in, "in.las", options); });
  const std::string from_memory = error_of([&] { parse_las(bytes, "in.las", options); });
  EXPECT_EQ(from_file, from_memory);
  EXPECT_EQ(from_stream, from_memory);
  return from_memory;
}

}  // namespace

TEST(Las, EveryFormatAndVersionWithScaleAndOffset) {
  for (unsigned minor : {2u, 3u, 4u})
    for (unsigned format = 0; format <= 10; ++format) {
      if (format > 5 && minor < 4) continue;  // formats 6-10 arrived with 1.4
      SCOPED_TRACE("LAS 1." + std::to_string(minor) + " format " + std::to_string(format));
      LasFile file;
      file.minor = minor;
      file.format = format;
      file.points = sample_points();
      const PointTable t = parse_las(file.bytes(), "in.las");
      ASSERT_EQ(t.size(), 4u);
      for (std::size_t i = 0; i < 4; ++i) {
        // Exactly X * scale + offset, as the specification defines.
        EXPECT_EQ(t.x[i], file.points[i].x * 0.01 + 500000.0);
        EXPECT_EQ(t.y[i], file.points[i].y * 0.01 + 4000000.0);
        EXPECT_EQ(t.z[i], file.points[i].z * 0.001 + 0.0);
        EXPECT_EQ(t.source_line[i], i + 1);
      }
      EXPECT_TRUE(t.crs_wkt.empty());
      EXPECT_FALSE(t.has_ids());
    }
}

TEST(Las, ClassesAreFiltered) {
  for (unsigned format : {1u, 6u}) {
    LasFile file;
    file.minor = 4;
    file.format = format;
    file.points = sample_points();
    const PointTable ground = parse_las(file.bytes(), "in.las", LasReadOptions{{2}});
    ASSERT_EQ(ground.size(), 2u);
    EXPECT_EQ(ground.source_line[0], 1u);
    EXPECT_EQ(ground.source_line[1], 3u);
    EXPECT_EQ(parse_las(file.bytes(), "in.las", LasReadOptions{{2, 9}}).size(), 3u);
    EXPECT_EQ(las_error(file.bytes(), LasReadOptions{{5, 6}}), "in.las: no points of class 5,6 in input (4 points read)");
  }
}

TEST(Las, ExtraBytesPerRecord) {
  LasFile file;
  file.format = 3;
  file.record_length = 34 + 9;
  file.points = sample_points();
  const PointTable t = parse_las(file.bytes(), "in.las");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t.z[1], 12345 * 0.001);
}

TEST(Las, PointCountsOf14) {
  LasFile file;
  file.minor = 4;
  file.format = 6;
  file.points = sample_points();
  file.legacy_count_zero = true;  // formats 6-10 must leave the legacy count 0
  EXPECT_EQ(parse_las(file.bytes(), "in.las").size(), 4u);
  std::string bytes = file.bytes();
  bytes[107] = 3;  // a legacy count that disagrees
  EXPECT_EQ(las_error(bytes), "in.las: byte 247: the 64-bit point count 4 disagrees with the legacy count 3 at byte 107");
}

TEST(Las, WktRecordsBecomeTheCrs) {
  const std::string wkt = "PROJCS[\"WGS 84 / UTM zone 32N\"]";
  LasFile file;
  file.points = sample_points();
  file.wkt = wkt;
  EXPECT_EQ(parse_las(file.bytes(), "in.las").crs_wkt, wkt);
  file.minor = 4;
  file.wkt_as_extended = true;
  EXPECT_EQ(parse_las(file.bytes(), "in.las").crs_wkt, wkt);
}

TEST(Las, ThroughTheDispatcherFromAFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("tin_las_" + std::to_string(::getpid()) + ".las");
  LasFile file;
  file.points = sample_points();
  std::ofstream(path, std::ios::binary) << file.bytes();
  PointReadOptions options;
  options.classes = {9};
  const PointTable t = read_point_table(path, options);
  std::filesystem::remove(path);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.x[0], 7 * 0.01 + 500000.0);
}

TEST(Las, BadHeadersAreRefusedWithTheirByteOffsets) {
  LasFile file;
  file.points = sample_points();
  const std::string good = file.bytes();
  auto with = [&](std::size_t at, std::uint64_t v, std::size_t width) {
    std::string s = good;
    LasFile::put(s, at, v, width);
    return s;
  };
  EXPECT_EQ(las_error("LASX" + good.substr(4)), "in.las: byte 0: not a LAS file (it does not start with 'LASF')");
  EXPECT_EQ(las_error(""), "in.las: byte 0: not a LAS file (it does not start with 'LASF')");
  EXPECT_EQ(las_error(good.substr(0, 100)), "in.las: byte 0: truncated header: the file has 100 bytes, a LAS header at least 227");
  EXPECT_EQ(las_error(with(24, 2, 1)), "in.las: byte 24: LAS version 2.2 is not supported (1.0 to 1.4 are)");
  EXPECT_EQ(las_error(with(25, 5, 1)), "in.las: byte 24: LAS version 1.5 is not supported (1.0 to 1.4 are)");
  EXPECT_EQ(las_error(with(94, 200, 2)), "in.las: byte 94: header size 200 is smaller than the 227 bytes of a LAS 1.2 header");
  EXPECT_EQ(las_error(with(25, 4, 1)), "in.las: byte 94: header size 227 is smaller than the 375 bytes of a LAS 1.4 header");
  EXPECT_EQ(las_error(with(96, 50, 4)), "in.las: byte 96: point data offset 50 lies inside the header (227 bytes)");
  EXPECT_EQ(las_error(with(96, 5000, 4)), "in.las: byte 96: point data offset 5000 lies past the end of the file (307 bytes)");
  EXPECT_EQ(las_error(with(104, 131, 1)),
            "in.las: byte 104: point data format 131 is LAZ-compressed: decompress it first (laszip -i IN.laz -o OUT.las)");
  EXPECT_EQ(las_error(with(104, 11, 1)), "in.las: byte 104: point data format 11 is not one of 0 to 10");
  EXPECT_EQ(las_error(with(104, 1, 1)), "in.las: byte 105: point record length 20 is shorter than format 1 needs (28 bytes)");
  EXPECT_EQ(las_error(with(131, 0, 8)), "in.las: byte 131: X scale factor 0 is not a non-zero finite number");
  EXPECT_EQ(las_error(with(147, std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity()), 8)),
            "in.las: byte 147: Z scale factor inf is not a non-zero finite number");
  EXPECT_EQ(las_error(with(163, std::bit_cast<std::uint64_t>(std::numeric_limits<double>::quiet_NaN()), 8)),
            "in.las: byte 163: Y offset nan is not finite");
  EXPECT_EQ(las_error(with(100, 1, 4)),
            "in.las: byte 227: variable length record 1 of 1 (a 54-byte header) runs past the point data offset 227");
  EXPECT_EQ(las_error(good.substr(0, good.size() - 1)),
            "in.las: byte 227: truncated point data: 4 records of 20 bytes do not fit in the 79 bytes from here to the end");
  EXPECT_EQ(las_error(with(107, 0xFFFFFFFF, 4)),
            "in.las: byte 227: truncated point data: 4294967295 records of 20 bytes do not fit in the 80 bytes from here to the end");
  EXPECT_EQ(las_error(with(107, 0, 4)), "in.las: no points in input");
  // Finite scale and offset whose product with a record overflows (found by fuzz_las).
  EXPECT_EQ(las_error(with(131, std::bit_cast<std::uint64_t>(1e300), 8)),
            "in.las: byte 267: record 3: X -2147483648 * scale 1e+300 + offset 5e+05 is not finite");

  LasFile with_wkt;
  with_wkt.points = sample_points();
  with_wkt.wkt = "GEOGCS[]";
  std::string s = with_wkt.bytes();
  LasFile::put(s, 227 + 20, 500, 2);  // the record claims more data than there is before the points
  EXPECT_EQ(las_error(s), "in.las: byte 227: variable length record 1 of 1 (54+500 bytes) runs past the point data offset 290");

  LasFile extended;
  extended.minor = 4;
  extended.points = sample_points();
  extended.wkt = "GEOGCS[]";
  extended.wkt_as_extended = true;
  s = extended.bytes();
  EXPECT_EQ(las_error(s.substr(0, s.size() - 3)),
            "in.las: byte 235: extended variable length record 1 of 1 runs past the end of the file (521 bytes)");
}

// Point records are read about 1 MiB at a time: 100 000 records of 37 bytes
// (format 0 and 17 extra bytes, so records do not divide the chunk evenly)
// read from a file and from a stream give every point, and a bad record or a
// cut in a later chunk is reported at its byte offset.
TEST(Las, RecordsAcrossChunksFromAFileAndAStream) {
  LasFile file;
  file.record_length = 37;
  for (std::int32_t i = 0; i < 100000; ++i)
    file.points.push_back({i * 7 - 350000, 1000000 - i * 3, i % 1000, static_cast<std::uint8_t>(i % 3 == 0 ? 2 : 1)});
  const std::string bytes = file.bytes();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("tin_las_chunks_" + std::to_string(::getpid()) + ".las");
  std::ofstream(path, std::ios::binary) << bytes;
  const PointTable from_file = read_las(path);
  std::istringstream in(bytes);
  const PointTable from_stream = read_las(in, "in.las");
  for (const PointTable* t : {&from_file, &from_stream}) {
    ASSERT_EQ(t->size(), 100000u);
    for (std::size_t i = 0; i < t->size(); ++i) {
      const LasPoint& p = file.points[i];
      ASSERT_EQ(t->x[i], p.x * 0.01 + 500000.0) << i;
      ASSERT_EQ(t->y[i], p.y * 0.01 + 4000000.0) << i;
      ASSERT_EQ(t->z[i], p.z * 0.001) << i;
      ASSERT_EQ(t->source_line[i], i + 1) << i;
    }
  }
  LasReadOptions ground;
  ground.classes = {2};
  std::istringstream in_again(bytes);
  const PointTable ground_points = read_las(in_again, "in.las", ground);
  ASSERT_EQ(ground_points.size(), 33334u);
  EXPECT_EQ(ground_points.source_line.back(), 100000u);  // 99 999 (0-based) is a multiple of 3
  std::filesystem::remove(path);

  // Cut in the middle of record 70 001 (the third chunk): the file's size
  // says so before any point is read, the stream's when its end comes.
  const std::size_t cut = 227 + 70000 * 37 + 20;
  EXPECT_EQ(las_error(bytes.substr(0, cut)),
            "in.las: byte 227: truncated point data: 100000 records of 37 bytes do not fit in the " +
                std::to_string(cut - 227) + " bytes from here to the end");
  // A record whose coordinate overflows, in a later chunk: its own offset.
  LasFile overflow = file;
  overflow.scale[0] = 1e300;
  overflow.offset[0] = 0.0;
  for (LasPoint& p : overflow.points) p.x = 1;
  overflow.points[60000].x = 2147483647;
  EXPECT_EQ(las_error(overflow.bytes()), "in.las: byte " + std::to_string(227 + 60000 * 37) +
                                             ": record 60001: X 2147483647 * scale 1e+300 + offset 0 is not finite");
}

// A LAS 1.4 stream whose extended records are not after its points cannot go
// back for them; the same bytes from a file or memory are read.
TEST(Las, StreamsReadForwardOnly) {
  LasFile extended;
  extended.minor = 4;
  extended.points = sample_points();
  extended.wkt = "GEOGCS[]";
  extended.wkt_as_extended = true;
  std::string s = extended.bytes();
  std::istringstream good(s);
  EXPECT_EQ(read_las(good, "in.las").crs_wkt, "GEOGCS[]");
  // Point the extended record's offset at the header's copy of the record.
  const std::size_t evlr = s.size() - 60 - 9;
  s = s.substr(0, 375) + s.substr(evlr) + s.substr(375, evlr - 375);
  LasFile::put(s, 96, 375 + 69, 4);  // the points now follow the record
  LasFile::put(s, 235, 375, 8);
  EXPECT_EQ(parse_las(s, "in.las").crs_wkt, "GEOGCS[]");
  std::istringstream back(s);
  EXPECT_EQ(error_of([&] { read_las(back, "in.las"); }),
            "in.las: byte 375: a stream cannot go back to this byte (read up to byte 524); read the LAS file from a file");
}
