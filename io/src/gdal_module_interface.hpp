// Internal: the table of entry points between tin_io and the GDAL module
// (libtin_io_gdal.so, io/src/gdal/), which is the only part of io/ that links
// GDAL. tin_io dlopen()s the module on the first call that needs a GDAL
// format (gdal_module.hpp), so that a command that reads XYZ and writes OFF
// never maps GDAL's hundred shared libraries (see docs/design.md).
//
// The module exports one C symbol, tin_io_gdal_table, which returns the
// table. Both sides are built from the same tree with the same compiler and
// standard library, so the entry points take the io/ types by reference; the
// version guards against a module left from another build (an old install),
// and is raised whenever an entry point, GdalFailure or a type passed here
// changes. No exception crosses the boundary: every entry point catches
// everything and describes it in a GdalFailure, which tin_io throws again as
// the same ParseError or WriteError, message for message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "tin_io/mesh.hpp"
#include "tin_io/ogr_point_reader.hpp"
#include "tin_io/point_table.hpp"
#include "tin_io/raster.hpp"

namespace tin::io::detail {

inline constexpr std::uint32_t gdal_module_interface_version = 2;  // 2: PointTable holds ids and descriptions as TextColumn.
inline constexpr const char* gdal_module_entry_symbol = "tin_io_gdal_table";

// What an entry point threw.
struct GdalFailure {
  enum class Kind { parse, write, out_of_memory, other };
  Kind kind = Kind::other;
  // parse: the parts of the ParseError. write and other: what().
  std::string path;
  std::size_t line = 0;
  std::string message;
};

// Every entry point returns true when it is done, else false after filling
// `failure`. The functions are those of the same names in io/src/gdal/.
struct GdalModuleTable {
  std::uint32_t version;
  // gdal_raster_reader.hpp, ogr_point_reader.hpp.
  bool (*read_raster_points)(const std::filesystem::path& path, PointTable& out, GdalFailure& failure) noexcept;
  bool (*read_layer_points)(const std::filesystem::path& path, const OgrReadOptions& options, PointTable& out,
                            GdalFailure& failure) noexcept;
  // The GeoPackage mesh (mesh_formats.hpp): `path` is the temporary file,
  // errors are about `target`.
  bool (*write_geopackage)(const std::filesystem::path& path, const std::filesystem::path& target,
                           const MeshView& mesh, GdalFailure& failure) noexcept;
  bool (*read_geopackage)(const std::filesystem::path& path, Mesh& out, GdalFailure& failure) noexcept;
  // raster.hpp: the file at `path` (a temporary), errors about `target`.
  bool (*write_raster)(const std::filesystem::path& path, const std::filesystem::path& target, const Raster& raster,
                       RasterFormat format, GdalFailure& failure) noexcept;
  bool (*read_raster)(const std::filesystem::path& path, Raster& out, GdalFailure& failure) noexcept;
};

// The type of tin_io_gdal_table.
using GdalModuleEntry = const GdalModuleTable* (*)();

}  // namespace tin::io::detail
