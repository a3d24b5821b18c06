// Measures of a TIN, as `tin info` prints them. All in the units of the
// coordinates; "planimetric" means projected on the (x, y) plane.
#pragma once

#include <array>
#include <cstddef>

#include "tin_io/mesh.hpp"

namespace tin::io {

struct MeshStatistics {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::array<double, 2> min_xy{};  // extent; zeros for an empty mesh
  std::array<double, 2> max_xy{};
  double min_z = 0.0, max_z = 0.0;
  double planimetric_area = 0.0;  // sum of |triangle area| in (x, y)
  double surface_area = 0.0;      // sum of 3-D triangle areas
  double minimum_angle_degrees = 0.0;  // smallest planimetric corner angle; 0 without triangles
  std::size_t boundary_edges = 0;      // edges of one triangle only
  double hull_length = 0.0;            // planimetric length of those edges
};

// O(vertices + triangles) time and O(triangles) memory (an edge table).
MeshStatistics mesh_statistics(const MeshView& mesh);

}  // namespace tin::io
