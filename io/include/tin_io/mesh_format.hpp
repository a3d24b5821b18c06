// Which mesh file format a path names. Both the writer and the reader choose
// by extension, or by name (the CLI's --format); the CLI calls this before
// doing any work to reject a bad -o argument early.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace tin::io {

enum class MeshFormat {
  off,        // ASCII OFF
  ply,        // PLY 1.0, binary little-endian (the reader reads any PLY encoding)
  ply_ascii,  // PLY 1.0, ASCII
  obj,        // Wavefront OBJ (vertices and triangular faces only)
  landxml,    // LandXML 1.2 TIN surface
  gpkg,       // OGC GeoPackage: a PointZ and a PolygonZ layer (through GDAL)
};

// By extension, case-insensitively: ".off", ".ply" (binary), ".obj", ".xml"
// (LandXML), ".gpkg". nullopt otherwise.
std::optional<MeshFormat> mesh_format_from_path(const std::filesystem::path& path);

// By name: "off", "ply", "ply-ascii", "obj", "landxml", "gpkg". nullopt otherwise.
std::optional<MeshFormat> mesh_format_from_name(std::string_view name);
std::string_view mesh_format_name(MeshFormat format);

// Whether the format keeps per-vertex ids, descriptions and a CRS
// (LandXML and GeoPackage do; OFF, PLY and OBJ keep coordinates only).
constexpr bool holds_point_attributes(MeshFormat format) {
  return format == MeshFormat::landxml || format == MeshFormat::gpkg;
}

// ".off, .ply, .obj, .xml, .gpkg", for messages.
std::string_view supported_mesh_extensions();
// "off, ply, ply-ascii, obj, landxml, gpkg", for messages.
std::string_view supported_mesh_format_names();

}  // namespace tin::io
