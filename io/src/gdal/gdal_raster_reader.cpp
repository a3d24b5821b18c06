#include "module_formats.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "gdal_dataset.hpp"
#include "text_scan.hpp"
#include "tin_io/errors.hpp"

namespace tin::io::gdal {
namespace {

PointTable read_impl(const std::filesystem::path& path) {
  const std::string name = path.string();
  const detail::GdalDataset dataset(path, GDAL_OF_RASTER, "raster");
  GDALDatasetH ds = dataset.get();
  if (GDALGetRasterCount(ds) < 1) throw ParseError(name, 0, "the raster has no bands");
  std::array<double, 6> g{};
  if (GDALGetGeoTransform(ds, g.data()) != CE_None)
    throw ParseError(name, 0, "the raster has no geotransform, so its cells have no coordinates");

  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  const int width = GDALGetRasterXSize(ds), height = GDALGetRasterYSize(ds);
  const bool all_valid = (GDALGetMaskFlags(band) & GMF_ALL_VALID) != 0;
  GDALRasterBandH mask = all_valid ? nullptr : GDALGetMaskBand(band);
  int has_scale = 0, has_offset = 0;
  const double scale = GDALGetRasterScale(band, &has_scale);
  const double offset = GDALGetRasterOffset(band, &has_offset);
  const bool rescale = (has_scale && scale != 1.0) || (has_offset && offset != 0.0);

  PointTable table;
  const char* wkt = GDALGetProjectionRef(ds);
  if (wkt) table.crs_wkt = wkt;
  const auto cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (all_valid) table.reserve(cells);
  std::vector<double> row(static_cast<std::size_t>(width));
  std::vector<unsigned char> valid(static_cast<std::size_t>(width), 1);
  for (int r = 0; r < height; ++r) {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
    bool ok = GDALRasterIO(band, GF_Read, 0, r, width, 1, row.data(), width, 1, GDT_Float64, 0, 0) == CE_None;
    if (ok && mask) ok = GDALRasterIO(mask, GF_Read, 0, r, width, 1, valid.data(), width, 1, GDT_Byte, 0, 0) == CE_None;
    const std::string message = detail::gdal_last_error();
    CPLPopErrorHandler();
    if (!ok) throw ParseError(name, 0, "cannot read row " + std::to_string(r) + ": " + message);
    const double cy = r + 0.5;
    for (int c = 0; c < width; ++c) {
      const auto k = static_cast<std::size_t>(c);
      if (!valid[k] || !std::isfinite(row[k])) continue;
      const double cx = c + 0.5;
      const double x = g[0] + cx * g[1] + cy * g[2];
      const double y = g[3] + cx * g[4] + cy * g[5];
      const double z = rescale ? row[k] * (has_scale ? scale : 1.0) + (has_offset ? offset : 0.0) : row[k];
      const std::uint64_t cell = static_cast<std::uint64_t>(r) * static_cast<std::uint64_t>(width) + k + 1;
      // An extreme geotransform, scale or offset can overflow.
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw ParseError(name, 0, "cell " + std::to_string(cell) + " (row " + std::to_string(r) + ", column " +
                                      std::to_string(c) + ") has a non-finite coordinate");
      table.x.push_back(x);
      table.y.push_back(y);
      table.z.push_back(z);
      table.source_line.push_back(cell);
    }
  }
  if (table.empty())
    throw ParseError(name, 0, "no valid cells: all " + std::to_string(cells) + " cells are nodata");
  return table;
}

}  // namespace

PointTable read_raster_points(const std::filesystem::path& path) {
  return detail::guard_reader(path.string(), [&] { return read_impl(path); });
}

}  // namespace tin::io::gdal
