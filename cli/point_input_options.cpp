#include "point_input_options.hpp"

#include <charconv>

#include "tin_io/errors.hpp"

namespace tin::cli {

const char* const kPointInputUsage =
    "  --format NAME      input format instead of the extension's: xyz, csv (.xyz .txt .csv),\n"
    "                     pnezd, penzd (survey points), las (.las), gdal (any GDAL raster: .tif .tiff),\n"
    "                     ogr (any GDAL vector layer: .gpkg .shp .geojson .json)\n"
    "  --columns SPEC     xyz/csv columns: by position 'x,y,z', 'id,y,x,z', 'x,y,-,z' ('-' skips),\n"
    "                     or by reference 'x=2,y=1,z=5' (1-based) or 'x=Easting,y=Northing,z=H'\n"
    "                     (header names); default: a header row if there is one, else x y [z]\n"
    "  --class LIST       las: keep only these classifications, e.g. 2 (ground) or 2,9\n"
    "  --elevation-field NAME  ogr: z from this attribute instead of the geometry's Z\n"
    "  --id-field NAME    ogr: point ids from this attribute (default: id/point/name, else the FID)\n";

std::set<std::string> point_input_option_names() {
  return {"format", "columns", "class", "elevation-field", "id-field"};
}

io::PointReadOptions point_read_options(const Arguments& args) {
  io::PointReadOptions options;
  if (const auto name = args.value("format")) {
    options.format = io::point_format_from_name(*name);
    if (!options.format)
      throw UsageError("--format takes " + std::string(io::supported_point_format_names()) + ", not '" + *name + "'");
  }
  if (const auto spec = args.value("columns")) {
    try {
      options.columns = io::parse_column_spec(*spec);
    } catch (const io::ParseError& e) {
      throw UsageError(e.what());
    }
  }
  if (const auto list = args.value("class")) {
    std::string_view rest = *list;
    while (true) {
      const std::size_t comma = rest.find(',');
      const std::string_view item = rest.substr(0, comma);
      unsigned value = 0;
      const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
      if (item.empty() || error != std::errc() || end != item.data() + item.size() || value > 255)
        throw UsageError("--class takes classification numbers 0 to 255 separated by commas, not '" + *list + "'");
      options.classes.push_back(static_cast<std::uint8_t>(value));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
  }
  options.elevation_field = args.value_or("elevation-field", "");
  options.id_field = args.value_or("id-field", "");
  return options;
}

}  // namespace tin::cli
