// One entry for every point reader: the format from --format or from the
// extension (point_format.hpp), then the format's reader with the options
// that apply to it. Axis order and messages are each reader's own (see
// delimited_reader.hpp, survey_reader.hpp, las_reader.hpp,
// gdal_raster_reader.hpp, ogr_point_reader.hpp). Besides theirs:
//   PATH: cannot tell the point format from the extension '.dat' (supported: ...); use --format
//   PATH: --columns applies to xyz and csv input, not las
//   PATH: --class applies to las input, not xyz
//   PATH: --elevation-field applies to ogr input, not las
//   NAME: gdal input cannot be read from a stream: GDAL opens files by name   (also ogr)
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "tin_io/delimited_reader.hpp"
#include "tin_io/point_format.hpp"
#include "tin_io/point_table.hpp"

namespace tin::io {

struct PointReadOptions {
  std::optional<PointFormat> format;  // nullopt: by extension
  std::optional<ColumnSpec> columns;  // xyz, csv
  std::vector<std::uint8_t> classes;  // las; empty keeps all
  std::string elevation_field;        // ogr
  std::string id_field;               // ogr
  // pnezd, penzd, and xyz/csv with id or description columns: skip leaves
  // the table's id and description empty.
  PointAttributes attributes = PointAttributes::read;
};

// The format read_point_table would use; throws the ParseError above when the
// extension is unknown and no format is given.
PointFormat resolve_point_format(const std::filesystem::path& path, const PointReadOptions& options);

// Throws ParseError (and nothing else).
PointTable read_point_table(const std::filesystem::path& path, const PointReadOptions& options = {});
// A stream (standard input): xyz unless options.format says otherwise; text
// and LAS are read piecewise, as from a file. name_for_errors takes the place
// of PATH.
PointTable read_point_stream(std::istream& in, const std::string& name_for_errors,
                             const PointReadOptions& options = {});

// Appends `more` to `table` column by column. A column that only one side
// has (ids, descriptions) is filled with empty strings on the other; the CRS
// is the first non-empty one.
void append_points(PointTable& table, const PointTable& more);

}  // namespace tin::io
