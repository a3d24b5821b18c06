// Survey point files: PNEZD and PENZD, as total stations, data collectors and
// civil design programs export them.
//
//   PNEZD: point number, northing, easting, elevation[, description]
//   PENZD: point number, easting, northing, elevation[, description]
//
// Axis order in the table: x = easting, y = northing, z = elevation, whatever
// the order in the file. Point numbers (any text without separators: "101",
// "CP7") go to PointTable::id, descriptions to PointTable::description (empty
// when a line has none).
//
// Syntax. The first four fields are separated like XYZ fields (blanks and/or
// one ',' or ';', see delimited_reader.hpp). Everything after the fourth
// field's separator, spaces and commas included, is the description ("TOP
// BANK, NORTH"). Blank lines and lines whose first non-blank byte is '#' are
// skipped ('#' elsewhere belongs to the description). A first line whose
// northing, easting and elevation are all non-numbers is a header and skipped.
// Lines end in "\n" or "\r\n"; a UTF-8 byte order mark is ignored.
//
// Errors are ParseError, what() one of (LINE is 1-based):
//   PATH:LINE: expected point number, northing, easting and elevation, found 3 fields
//                                       (PENZD: "point number, easting, northing and elevation")
//   PATH:LINE: empty field: a comma must stand between two numbers
//   PATH:LINE: northing 'abc' is not a number     (also easting, elevation)
//   PATH:LINE: elevation 'nan' is not finite
//   PATH:LINE: easting '1e999' is out of double range
//   PATH: no points in input
//   PATH: cannot open: <strerror text>
//   PATH: cannot read: <strerror text>   (streams: "cannot read: input stream failed")
//   PATH: out of memory while reading points
#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <string_view>

#include "tin_io/point_table.hpp"

namespace tin::io {

enum class SurveyOrder { pnezd, penzd };

// Files and streams are read in blocks of 1 MiB, never whole. `attributes`
// skip: the point numbers and descriptions are not stored.
PointTable read_survey_points(const std::filesystem::path& path, SurveyOrder order,
                              PointAttributes attributes = PointAttributes::read);
PointTable read_survey_points(std::istream& in, const std::string& name_for_errors, SurveyOrder order,
                              PointAttributes attributes = PointAttributes::read);
PointTable parse_survey_points(std::string_view text, const std::string& name_for_errors, SurveyOrder order,
                               PointAttributes attributes = PointAttributes::read);

}  // namespace tin::io
