// ASPRS LAS 1.0-1.4 point clouds (uncompressed), point data record formats
// 0 to 10, written here because Debian bookworm packages no LAS library.
//
// Axis order: x = easting, y = northing, z = elevation, each the record's
// 32-bit integer times the header's scale factor plus its offset (one double
// multiply and one add, X * scale + offset, as the specification defines).
// PointTable::source_line is the 1-based record number.
//
// What is read: the public header (227 bytes in 1.0-1.2, 235 in 1.3, 375 in
// 1.4); the point count from the legacy 32-bit field, or in 1.4 from the
// 64-bit field (the legacy field, when not 0, must agree with it); the
// variable length records, of which an OGC WKT coordinate system (user
// "LASF_Projection", record 2112, also as an extended record in 1.4) goes to
// crs_wkt; the points. A record may be longer than its format's minimum
// (20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67 bytes for formats 0-10): the
// extra bytes are skipped. The classification is the low 5 bits of byte 15
// in formats 0-5 and the full byte 16 in formats 6-10; `classes`, when not
// empty, keeps only those (2 = ground, 9 = water in the ASPRS table).
// GeoTIFF key records (34735) are not turned into WKT.
//
// Files and streams are read piecewise: the header, the variable length
// records, then the point records about 1 MiB at a time (whole records,
// by the header's record length), then the extended records; the input is
// never held whole. A stream is read forward only, and its size (for the
// messages below, which are the same as a file's) is known at its end.
//
// Errors are ParseError with line 0, what() "PATH: byte OFFSET: REASON" for a
// bad header (OFFSET the field's position), one of:
//   PATH: byte 0: not a LAS file (it does not start with 'LASF')
//   PATH: byte 0: truncated header: the file has 100 bytes, a LAS header at least 227
//   PATH: byte 24: LAS version 2.0 is not supported (1.0 to 1.4 are)
//   PATH: byte 94: header size 200 is smaller than the 227 bytes of a LAS 1.2 header
//   PATH: byte 96: point data offset 50 lies inside the header (227 bytes)
//   PATH: byte 104: point data format 131 is LAZ-compressed: decompress it first (laszip -i IN.laz -o OUT.las)
//   PATH: byte 104: point data format 12 is not one of 0 to 10
//   PATH: byte 105: point record length 20 is shorter than format 1 needs (28 bytes)
//   PATH: byte 131: X scale factor 0 is not a non-zero finite number
//   PATH: byte 155: X offset nan is not finite
//   PATH: byte 247: the 64-bit point count 10 disagrees with the legacy count 9 at byte 107
//   PATH: byte 227: variable length record 1 of 2 (54+100 bytes) runs past the point data offset 300
//   PATH: byte 235: extended variable length record 1 of 1 runs past the end of the file (4000 bytes)
//   PATH: byte 96: point data offset 5000 lies past the end of the file (4000 bytes)
//   PATH: byte 327: truncated point data: 1000 records of 28 bytes do not fit in the 27990 bytes from here to the end
//   PATH: byte 255: record 2: X 2147483647 * scale 1e+300 + offset 0 is not finite
//   PATH: byte 9000: a stream cannot go back to this byte (read up to byte 12000); read the LAS file from a file
//              (a stream whose extended records lie before the end of its point data)
//   PATH: no points in input
//   PATH: no points of class 2 in input (1000 points read)
//   PATH: cannot open: <strerror text>      PATH: cannot read: <strerror text>
//   (streams: "cannot read: input stream failed")
//   PATH: out of memory while reading points
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "tin_io/point_table.hpp"

namespace tin::io {

struct LasReadOptions {
  std::vector<std::uint8_t> classes;  // classifications to keep; empty keeps all
};

PointTable read_las(const std::filesystem::path& path, const LasReadOptions& options = {});
PointTable read_las(std::istream& in, const std::string& name_for_errors, const LasReadOptions& options = {});
PointTable parse_las(std::string_view bytes, const std::string& name_for_errors, const LasReadOptions& options = {});

}  // namespace tin::io
