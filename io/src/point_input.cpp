#include "tin_io/point_input.hpp"

#include "tin_io/errors.hpp"
#include "tin_io/gdal_raster_reader.hpp"
#include "tin_io/las_reader.hpp"
#include "tin_io/ogr_point_reader.hpp"
#include "tin_io/survey_reader.hpp"

namespace tin::io {
namespace {

void refuse_option(const std::string& name, const char* option, const char* applies_to, PointFormat format) {
  throw ParseError(name, 0,
                   std::string(option) + " applies to " + applies_to + " input, not " +
                       std::string(point_format_name(format)));
}

void append_column(TextColumn& to, std::size_t to_size, const TextColumn& from, std::size_t from_size) {
  if (to.empty() && from.empty()) return;
  to.resize(to_size);
  if (from.empty())
    to.resize(to_size + from_size);
  else
    to.append(from);
}

}  // namespace

PointFormat resolve_point_format(const std::filesystem::path& path, const PointReadOptions& options) {
  if (options.format) return *options.format;
  if (const auto format = point_format_from_path(path)) return *format;
  throw ParseError(path.string(), 0,
                   "cannot tell the point format from the extension '" + path.extension().string() +
                       "' (supported: " + std::string(supported_point_extensions()) + "); use --format");
}

namespace {

void refuse_options_of_other_formats(const std::string& name, PointFormat format, const PointReadOptions& options) {
  const bool text = format == PointFormat::xyz || format == PointFormat::csv;
  if (options.columns && !text) refuse_option(name, "--columns", "xyz and csv", format);
  if (!options.classes.empty() && format != PointFormat::las) refuse_option(name, "--class", "las", format);
  if ((!options.elevation_field.empty() || !options.id_field.empty()) && format != PointFormat::ogr)
    refuse_option(name, options.elevation_field.empty() ? "--id-field" : "--elevation-field", "ogr", format);
}

}  // namespace

PointTable read_point_table(const std::filesystem::path& path, const PointReadOptions& options) {
  const std::string name = path.string();
  const PointFormat format = resolve_point_format(path, options);
  refuse_options_of_other_formats(name, format, options);
  switch (format) {
    case PointFormat::xyz:
    case PointFormat::csv:
      return read_delimited_points(path, options.columns.value_or(ColumnSpec{}), options.attributes);
    case PointFormat::pnezd:
      return read_survey_points(path, SurveyOrder::pnezd, options.attributes);
    case PointFormat::penzd:
      return read_survey_points(path, SurveyOrder::penzd, options.attributes);
    case PointFormat::las:
      return read_las(path, LasReadOptions{options.classes});
    case PointFormat::gdal:
      return read_gdal_raster(path);
    case PointFormat::ogr:
      return read_ogr_points(path, OgrReadOptions{"", options.elevation_field, options.id_field});
  }
  throw ParseError(name, 0, "unknown point format");
}

PointTable read_point_stream(std::istream& in, const std::string& name, const PointReadOptions& options) {
  const PointFormat format = options.format.value_or(PointFormat::xyz);
  refuse_options_of_other_formats(name, format, options);
  switch (format) {
    case PointFormat::xyz:
    case PointFormat::csv:
      return read_delimited_points(in, name, options.columns.value_or(ColumnSpec{}), options.attributes);
    case PointFormat::pnezd:
      return read_survey_points(in, name, SurveyOrder::pnezd, options.attributes);
    case PointFormat::penzd:
      return read_survey_points(in, name, SurveyOrder::penzd, options.attributes);
    case PointFormat::las:
      return read_las(in, name, LasReadOptions{options.classes});
    case PointFormat::gdal:
    case PointFormat::ogr:
      break;
  }
  throw ParseError(name, 0,
                   std::string(point_format_name(format)) + " input cannot be read from a stream: GDAL opens files by name");
}

void append_points(PointTable& table, const PointTable& more) {
  const std::size_t before = table.size(), added = more.size();
  append_column(table.id, before, more.id, added);
  append_column(table.description, before, more.description, added);
  table.x.insert(table.x.end(), more.x.begin(), more.x.end());
  table.y.insert(table.y.end(), more.y.begin(), more.y.end());
  table.z.insert(table.z.end(), more.z.begin(), more.z.end());
  table.source_line.insert(table.source_line.end(), more.source_line.begin(), more.source_line.end());
  if (table.crs_wkt.empty()) table.crs_wkt = more.crs_wkt;
}

}  // namespace tin::io
