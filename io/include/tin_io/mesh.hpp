// The triangle mesh exchanged with the mesh files: vertex coordinates plus
// triangles as triples of 0-based vertex indices, and optionally, column-wise
// as in point_table.hpp, a point id and a description per vertex and the
// coordinate reference system. Kept free of tin_core types so that tin_io
// builds on its own; the CLI converts.
//
// Axis order of a vertex: {x, y, z} with x the easting (or a longitude-like
// coordinate), y the northing (latitude-like) and z the elevation.
//
// Which formats keep the attributes (see mesh_writer.hpp): LandXML keeps the
// ids (as P ids, when they are positive integers), the descriptions (as
// CgPoints) and the CRS; GeoPackage keeps all three; OFF, PLY and OBJ none.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tin::io {

// Non-owning, so a writer can be fed from any contiguous storage.
struct MeshView {
  std::span<const std::array<double, 3>> vertices;
  std::span<const std::array<std::uint32_t, 3>> triangles;
  // Empty when the source has none, else one per vertex.
  std::span<const std::string> vertex_ids;
  std::span<const std::string> vertex_descriptions;
  // WKT (or any text GDAL's SetFromUserInput accepts, e.g. "EPSG:32633");
  // empty when unknown.
  std::string_view crs_wkt;
};

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::string> vertex_ids;
  std::vector<std::string> vertex_descriptions;
  std::string crs_wkt;

  MeshView view() const { return MeshView{vertices, triangles, vertex_ids, vertex_descriptions, crs_wkt}; }
};

}  // namespace tin::io
