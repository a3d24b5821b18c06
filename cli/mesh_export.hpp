// The TIN of a Triangulation as a mesh for the writers of tin_io: the given
// live vertices in the given order, then every finite triangle.
#pragma once

#include <span>
#include <string>

#include "tin/triangulation.hpp"
#include "tin_io/mesh.hpp"

namespace tin::cli {

io::Mesh export_mesh(const Triangulation& tin, std::span<const VertexId> vertex_order);

// The input points' ids and descriptions (each an empty span when the input
// has none, else one per input point) onto the mesh's vertices, vertex k
// being input point input_of_vertex[k]; and the input's CRS (may be empty).
void attach_point_attributes(io::Mesh& mesh, std::span<const std::size_t> input_of_vertex,
                             std::span<const std::string> ids, std::span<const std::string> descriptions,
                             std::string crs_wkt);

}  // namespace tin::cli
