// Internal to the GDAL module: the io/ functions that GDAL implements, as the
// module's entry points (module_entry.cpp) call them. Each is documented, with
// its messages, at the public function tin_io forwards to it:
//   read_raster_points   read_gdal_raster (gdal_raster_reader.hpp)
//   read_layer_points    read_ogr_points (ogr_point_reader.hpp)
//   write_geopackage, read_geopackage    the gpkg mesh format (mesh_writer.hpp, mesh_reader.hpp)
//   write_raster, read_raster            raster.hpp
// The writers create `path` (a temporary of write_file_atomically_by_name)
// and throw WriteError about `target`; the readers throw ParseError.
#pragma once

#include <filesystem>

#include "tin_io/mesh.hpp"
#include "tin_io/ogr_point_reader.hpp"
#include "tin_io/point_table.hpp"
#include "tin_io/raster.hpp"

namespace tin::io::gdal {

PointTable read_raster_points(const std::filesystem::path& path);
PointTable read_layer_points(const std::filesystem::path& path, const OgrReadOptions& options);
void write_geopackage(const std::filesystem::path& path, const std::filesystem::path& target, const MeshView& mesh);
Mesh read_geopackage(const std::filesystem::path& path);
void write_raster(const std::filesystem::path& path, const std::filesystem::path& target, const Raster& raster,
                  RasterFormat format);
Raster read_raster(const std::filesystem::path& path);

}  // namespace tin::io::gdal
