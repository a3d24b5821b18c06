// The raster formats of raster.hpp by extension and by name. Writing and
// reading them is GDAL's (gdal_formats.cpp).
#include <string>

#include "text_scan.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/raster.hpp"

namespace tin::io {

std::optional<RasterFormat> raster_format_from_path(const std::filesystem::path& path) {
  const std::string ext = detail::ascii_lower(path.extension().string());
  if (ext == ".asc") return RasterFormat::esri_ascii;
  if (ext == ".tif" || ext == ".tiff") return RasterFormat::geotiff;
  return std::nullopt;
}

std::optional<RasterFormat> raster_format_from_name(std::string_view name) {
  if (name == "aaigrid") return RasterFormat::esri_ascii;
  if (name == "gtiff") return RasterFormat::geotiff;
  return std::nullopt;
}

std::string_view supported_raster_extensions() { return ".asc, .tif, .tiff"; }

void write_raster(const std::filesystem::path& path, const Raster& raster) {
  const auto format = raster_format_from_path(path);
  if (!format)
    throw WriteError(path.string() + ": unknown raster format extension '" + path.extension().string() +
                     "' (supported: " + std::string(supported_raster_extensions()) + ")");
  write_raster(path, raster, *format);
}

}  // namespace tin::io
