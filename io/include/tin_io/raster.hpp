// A regular elevation grid (a DEM) and its files, through GDAL: what
// `tin rasterize` writes (see rasterize.hpp).
//
// Axis order: columns run east (x, easting), rows run south from the
// northernmost row, as in every GIS raster; a cell's value is the elevation
// at its centre.
//
// Formats, by extension or name:
//   .asc          "aaigrid": ESRI ASCII grid (GDAL's AAIGrid driver, values
//                 with 17 significant digits so that doubles read back
//                 exactly; the header's corner has GDAL's 12 decimals; a
//                 ".prj" side file when the CRS is known)
//   .tif, .tiff   "gtiff": GeoTIFF, one Float64 band, DEFLATE-compressed,
//                 with the geotransform, the nodata value and the CRS
// The file is written to a private temporary directory and renamed into
// place (write_file_atomically_by_name). Errors are WriteError, what() e.g.
//   PATH: unknown raster format extension '.png' (supported: .asc, .tif, .tiff)
//   PATH: an empty raster (0 columns or rows) cannot be written
//   PATH: cannot create raster: <GDAL's message>
//   PATH: writing a GeoTIFF needs GDAL, and the GDAL module (MODULE) could not be loaded: REASON
//         (also "writing an ESRI ASCII grid"; GDAL is a module loaded on first use, io/src/gdal_module.hpp)
// Reading (any GDAL raster, band 1, as doubles; ESRI grids too) throws ParseError "PATH: cannot open as
// a raster: <GDAL's message>", "PATH: the raster's rows are not north-up" or
// "PATH: reading a raster needs GDAL, and the GDAL module ...", as above.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tin::io {

enum class RasterFormat { esri_ascii, geotiff };

std::optional<RasterFormat> raster_format_from_path(const std::filesystem::path& path);
// "aaigrid" or "gtiff".
std::optional<RasterFormat> raster_format_from_name(std::string_view name);
std::string_view supported_raster_extensions();  // ".asc, .tif, .tiff"

struct Raster {
  std::size_t columns = 0;
  std::size_t rows = 0;
  double west = 0.0;   // x of the grid's west edge
  double north = 0.0;  // y of the grid's north edge
  double cell_size = 1.0;  // square cells, in the units of x and y
  double nodata = -9999.0;
  std::vector<double> values;  // rows × columns, row 0 the northernmost
  std::string crs_wkt;         // empty when unknown

  double& at(std::size_t column, std::size_t row) { return values[row * columns + column]; }
  double at(std::size_t column, std::size_t row) const { return values[row * columns + column]; }
  double centre_x(std::size_t column) const { return west + (static_cast<double>(column) + 0.5) * cell_size; }
  double centre_y(std::size_t row) const { return north - (static_cast<double>(row) + 0.5) * cell_size; }
};

void write_raster(const std::filesystem::path& path, const Raster& raster);
void write_raster(const std::filesystem::path& path, const Raster& raster, RasterFormat format);
Raster read_raster(const std::filesystem::path& path);

}  // namespace tin::io
