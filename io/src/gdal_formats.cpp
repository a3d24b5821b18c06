// The io/ functions that GDAL implements, each a call through the GDAL
// module's table (gdal_module.hpp): the module is loaded by the first of
// them a process calls, and a process that calls none never maps GDAL.
// Their documentation and messages are at their declarations; besides those,
// each throws the "needs GDAL" error of gdal_module.hpp.
#include <utility>

#include "gdal_module.hpp"
#include "mesh_formats.hpp"
#include "tin_io/atomic_file.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/gdal_raster_reader.hpp"
#include "tin_io/ogr_point_reader.hpp"
#include "tin_io/raster.hpp"

namespace tin::io {
namespace {

// Calls an entry point with `arguments` and throws what it threw.
template <class Entry, class... Arguments>
void call(Entry entry, Arguments&&... arguments) {
  detail::GdalFailure failure;
  if (!entry(std::forward<Arguments>(arguments)..., failure)) detail::throw_gdal_failure(failure);
}

}  // namespace

PointTable read_gdal_raster(const std::filesystem::path& path) {
  PointTable table;
  call(detail::gdal_for_reading(path, "reading a raster").read_raster_points, path, table);
  return table;
}

PointTable read_ogr_points(const std::filesystem::path& path, const OgrReadOptions& options) {
  PointTable table;
  call(detail::gdal_for_reading(path, "reading a vector layer").read_layer_points, path, options, table);
  return table;
}

void detail::write_geopackage(const std::filesystem::path& path, const std::filesystem::path& target,
                              const MeshView& mesh) {
  call(gdal_for_writing(target, "writing a GeoPackage").write_geopackage, path, target, mesh);
}

Mesh detail::read_geopackage(const std::filesystem::path& path) {
  Mesh mesh;
  call(gdal_for_reading(path, "reading a GeoPackage").read_geopackage, path, mesh);
  return mesh;
}

void write_raster(const std::filesystem::path& path, const Raster& raster, RasterFormat format) {
  if (raster.columns == 0 || raster.rows == 0)
    throw WriteError(path.string() + ": an empty raster (0 columns or rows) cannot be written");
  if (raster.columns > 0x7fffffff || raster.rows > 0x7fffffff || raster.values.size() != raster.columns * raster.rows)
    throw WriteError(path.string() + ": the raster's size does not fit GDAL");
  const auto& gdal =
      detail::gdal_for_writing(path, format == RasterFormat::geotiff ? "writing a GeoTIFF" : "writing an ESRI ASCII grid");
  write_file_atomically_by_name(path, [&](const std::filesystem::path& temporary) {
    call(gdal.write_raster, temporary, path, raster, format);
  });
}

Raster read_raster(const std::filesystem::path& path) {
  Raster raster;
  call(detail::gdal_for_reading(path, "reading a raster").read_raster, path, raster);
  return raster;
}

}  // namespace tin::io
