// XYZ and CSV point files: one point per line, in columns.
//
// Axis order: x is the easting (or longitude), y the northing (or latitude),
// z the elevation, whatever order the columns have in the file; no axis
// swapping or projection happens here; values are kept exactly as written.
//
// Syntax. Fields are separated by blanks (spaces, tabs; a stray carriage
// return counts as one) and/or one ',' or ';', so "1 2 3", "1,2,3", "1; 2; 3"
// and "1\t2\t3" are the same point. A ',' or ';' must stand between two fields
// (",1,2", "1,,2" and "1,2," are errors): an empty CSV cell usually means
// missing data, and closing the gap would shift the columns. A field in
// double quotes loses them ("1.5" is 1.5). '#' starts a comment to the end of
// the line; blank and comment-only lines are skipped. Lines end in "\n" or
// "\r\n"; a UTF-8 byte order mark at the start is ignored. Numbers are decimal
// as std::from_chars reads them (plus a leading '+'), exact and
// locale-independent.
//
// Columns. Every data line must have as many fields as the file's first data
// line (or header row): a line missing its z is an error, never elevation 0.
//  - Without --columns and without a header: 2 or 3 fields, x y [z]; with two,
//    z = 0 for every point.
//  - A header row is the first non-comment line when none of its fields is a
//    number and at least one is a known name (case-insensitive, quotes
//    dropped): x: x e east easting lon long lng longitude; y: y n north
//    northing lat latitude; z: z h elev elevation height alt altitude ele;
//    id: id p pt pnt point pointid point_id name number; description: d desc
//    description code. Other columns are ignored. x and y must be named; z
//    too unless the header has only two columns.
//  - --columns, two forms (see parse_column_spec):
//      by position:  "x,y,z"  "id,y,x,z,description"  "x,y,-,z" ('-' skips a column)
//      by reference: "x=2,y=1,z=5" (1-based column numbers) or
//                    "x=Easting,y=Northing,z=H" (header names, case-insensitive)
//    A header row, when the file has one, is skipped in the positional form.
//
// Errors are ParseError, what() one of (LINE is 1-based):
//   PATH:LINE: 'abc' is not a number
//   PATH:LINE: expected 2 or 3 numbers (x y [z]), found 4 (name the columns with --columns)
//   PATH:LINE: expected 3 columns like line 2, found 2
//   PATH:LINE: z coordinate 'nan' is not finite          (also inf, infinity)
//   PATH:LINE: x coordinate '1e999' is out of double range  (also 1e-999)
//   PATH:LINE: empty field: a comma must stand between two numbers
//   PATH:LINE: the header names no x column (x, easting, e, lon, longitude): name the columns with --columns
//              (also y: y, northing, n, lat, latitude; z: z, elevation, height, alt)
//   PATH:LINE: the header names two z columns, 'z' and 'elev': choose one with --columns
//   PATH:LINE: --columns names column 'H', which the header does not have
//   PATH:LINE: --columns names column 5, but the line has 3
//   PATH:LINE: --columns names header columns, but this line is not a header row
//   PATH: no points in input
//   PATH: cannot open: No such file or directory         (any strerror text)
//   PATH: cannot read: <strerror text>   (streams: "cannot read: input stream failed")
//   PATH: out of memory while reading points
// and from parse_column_spec, what() "--columns: REASON", e.g.
//   --columns: unknown column role 'q' (x, y, z, id, description, -)
//   --columns: x is given twice
//   --columns: x and y are required
//   --columns: 'x=0': columns are numbered from 1
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "tin_io/point_table.hpp"

namespace tin::io {

// What --columns says, parsed. Default-constructed: automatic (header or
// x y [z]).
struct ColumnSpec {
  enum class Role { x, y, z, id, description };
  static constexpr std::size_t role_count = 5;
  enum class Form { automatic, by_position, by_reference };

  // A column named by --columns: a 1-based number or a header name.
  struct Reference {
    std::size_t number = 0;  // 0 when `name` is used
    std::string name;
    bool given() const { return number != 0 || !name.empty(); }
  };

  Form form = Form::automatic;
  std::array<Reference, role_count> columns;  // by Role; by_position uses numbers
};

// Throws ParseError("--columns", 0, reason).
ColumnSpec parse_column_spec(std::string_view text);

// Files and streams are read in blocks of 1 MiB, never whole. `attributes`
// skip: the id and description columns are not stored.
PointTable read_delimited_points(const std::filesystem::path& path, const ColumnSpec& columns = {},
                                 PointAttributes attributes = PointAttributes::read);
// name_for_errors takes the place of PATH.
PointTable read_delimited_points(std::istream& in, const std::string& name_for_errors,
                                 const ColumnSpec& columns = {}, PointAttributes attributes = PointAttributes::read);
PointTable parse_delimited_points(std::string_view text, const std::string& name_for_errors,
                                  const ColumnSpec& columns = {}, PointAttributes attributes = PointAttributes::read);

}  // namespace tin::io
