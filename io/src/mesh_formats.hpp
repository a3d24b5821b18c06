// Internal: the mesh formats that live in files of their own, called by the
// dispatchers in mesh_writer.cpp and mesh_reader.cpp after those have checked
// the mesh (writers) or read the file (text readers).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>

#include "tin_io/mesh.hpp"

namespace tin::io::detail {

// LandXML 1.2 (landxml_writer.cpp, landxml_reader.cpp).
void write_landxml(std::ostream& os, const MeshView& mesh, std::string_view surface_name);
Mesh parse_landxml(std::string_view text, const std::string& name_for_errors);

// GeoPackage through GDAL (gdal_formats.cpp, calling the GDAL module's
// gdal/geopackage_mesh.cpp). The writer creates `path` (a temporary of
// write_file_atomically_by_name); errors are WriteError about `target`. The
// reader throws ParseError.
void write_geopackage(const std::filesystem::path& path, const std::filesystem::path& target, const MeshView& mesh);
Mesh read_geopackage(const std::filesystem::path& path);

}  // namespace tin::io::detail
