#include "tin_io/mesh_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace tin::io {

MeshStatistics mesh_statistics(const MeshView& mesh) {
  MeshStatistics s;
  s.vertices = mesh.vertices.size();
  s.triangles = mesh.triangles.size();
  if (!mesh.vertices.empty()) {
    s.min_xy = s.max_xy = {mesh.vertices[0][0], mesh.vertices[0][1]};
    s.min_z = s.max_z = mesh.vertices[0][2];
    for (const auto& v : mesh.vertices) {
      for (std::size_t k = 0; k < 2; ++k) s.min_xy[k] = std::min(s.min_xy[k], v[k]), s.max_xy[k] = std::max(s.max_xy[k], v[k]);
      s.min_z = std::min(s.min_z, v[2]), s.max_z = std::max(s.max_z, v[2]);
    }
  }
  // Each undirected edge with the number of triangles that use it.
  std::unordered_map<std::uint64_t, std::uint32_t> uses;
  uses.reserve(mesh.triangles.size() * 2);
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const std::array<double, 3> w = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double nx = u[1] * w[2] - u[2] * w[1], ny = u[2] * w[0] - u[0] * w[2], nz = u[0] * w[1] - u[1] * w[0];
    s.planimetric_area += std::abs(nz) / 2;
    s.surface_area += std::sqrt(nx * nx + ny * ny + nz * nz) / 2;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& p = mesh.vertices[t[k]];
      const auto& q = mesh.vertices[t[(k + 1) % 3]];
      const auto& r = mesh.vertices[t[(k + 2) % 3]];
      const double ux = q[0] - p[0], uy = q[1] - p[1], vx = r[0] - p[0], vy = r[1] - p[1];
      // atan2 of |cross| and dot: accurate for small angles, unlike acos.
      smallest = std::min(smallest, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy));
      const std::uint32_t i = std::min(t[k], t[(k + 1) % 3]), j = std::max(t[k], t[(k + 1) % 3]);
      ++uses[(std::uint64_t{i} << 32) | j];
    }
  }
  if (!mesh.triangles.empty()) s.minimum_angle_degrees = smallest * 180.0 / std::numbers::pi;
  for (const auto& [key, count] : uses) {
    if (count != 1) continue;
    const auto& p = mesh.vertices[key >> 32];
    const auto& q = mesh.vertices[key & 0xffffffffu];
    ++s.boundary_edges;
    s.hull_length += std::hypot(q[0] - p[0], q[1] - p[1]);
  }
  return s;
}

}  // namespace tin::io
