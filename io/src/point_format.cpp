#include "tin_io/point_format.hpp"

#include "text_scan.hpp"

#include <array>
#include <string>
#include <utility>

namespace tin::io {
namespace {

constexpr std::array<std::pair<std::string_view, PointFormat>, 7> names = {{
    {"xyz", PointFormat::xyz},
    {"csv", PointFormat::csv},
    {"pnezd", PointFormat::pnezd},
    {"penzd", PointFormat::penzd},
    {"las", PointFormat::las},
    {"gdal", PointFormat::gdal},
    {"ogr", PointFormat::ogr},
}};

constexpr std::array<std::pair<std::string_view, PointFormat>, 10> extensions = {{
    {".xyz", PointFormat::xyz},
    {".txt", PointFormat::xyz},
    {".csv", PointFormat::csv},
    {".las", PointFormat::las},
    {".tif", PointFormat::gdal},
    {".tiff", PointFormat::gdal},
    {".gpkg", PointFormat::ogr},
    {".shp", PointFormat::ogr},
    {".geojson", PointFormat::ogr},
    {".json", PointFormat::ogr},
}};

}  // namespace

std::optional<PointFormat> point_format_from_name(std::string_view name) {
  for (const auto& [n, format] : names)
    if (n == name) return format;
  return std::nullopt;
}

std::optional<PointFormat> point_format_from_path(const std::filesystem::path& path) {
  const std::string ext = detail::ascii_lower(path.extension().string());
  for (const auto& [e, format] : extensions)
    if (e == ext) return format;
  return std::nullopt;
}

std::string_view point_format_name(PointFormat format) {
  for (const auto& [n, f] : names)
    if (f == format) return n;
  return "?";
}

std::string_view supported_point_format_names() { return "xyz, csv, pnezd, penzd, las, gdal, ogr"; }

std::string_view supported_point_extensions() {
  return ".xyz, .txt, .csv, .las, .tif, .tiff, .gpkg, .shp, .geojson, .json";
}

}  // namespace tin::io
