#include "mesh_export.hpp"

#include <algorithm>
#include <array>

#include "canonical_triangles.hpp"

namespace tin::cli {

io::Mesh export_mesh(const Triangulation& tin, std::span<const VertexId> vertex_order) {
  io::Mesh mesh;
  std::vector<std::uint32_t> index_of_vertex(tin.vertex_slot_count(), 0);
  mesh.vertices.reserve(vertex_order.size());
  for (VertexId v : vertex_order) {
    index_of_vertex[v.value()] = static_cast<std::uint32_t>(mesh.vertices.size());
    const Point2 p = tin.point(v);
    mesh.vertices.push_back({p.x, p.y, tin.elevation(v)});
  }
  mesh.triangles.reserve(tin.finite_triangle_count());
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh.triangles.push_back({a, b, c}); };
  each_canonical_triangle(tin, index_of_vertex, mesh.vertices.size(), add);
  return mesh;
}

namespace {
constexpr std::size_t block_size = 4096;  // elements per block handed to the writer
}

TriangulationMesh::TriangulationMesh(const Triangulation& tin, std::span<const VertexId> vertex_order,
                                     std::span<const double> z_of_vertex)
    : tin_(tin),
      vertex_order_(vertex_order),
      z_of_vertex_(z_of_vertex),
      index_of_vertex_(tin.vertex_slot_count(), 0),
      triangle_count_(tin.finite_triangle_count()) {
  for (std::size_t k = 0; k < vertex_order.size(); ++k)
    index_of_vertex_[vertex_order[k].value()] = static_cast<std::uint32_t>(k);
}

void TriangulationMesh::each_vertex_block(const std::function<void(VertexBlock)>& take) const {
  std::array<std::array<double, 3>, block_size> block;
  for (std::size_t first = 0; first < vertex_order_.size(); first += block_size) {
    const std::size_t count = std::min(block_size, vertex_order_.size() - first);
    for (std::size_t k = 0; k < count; ++k) {
      const VertexId v = vertex_order_[first + k];
      const Point2 p = tin_.point(v);
      block[k] = {p.x, p.y, z_of_vertex_.empty() ? tin_.elevation(v) : z_of_vertex_[v.value()]};
    }
    take(VertexBlock(block.data(), count));
  }
}

void TriangulationMesh::each_triangle_block(const std::function<void(TriangleBlock)>& take) const {
  std::array<std::array<std::uint32_t, 3>, block_size> block;
  std::size_t count = 0;
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    block[count++] = {a, b, c};
    if (count == block_size) take(TriangleBlock(block.data(), count)), count = 0;
  };
  each_canonical_triangle(tin_, index_of_vertex_, vertex_order_.size(), add);
  if (count > 0) take(TriangleBlock(block.data(), count));
}

void attach_point_attributes(io::Mesh& mesh, std::span<const std::size_t> input_of_vertex,
                             const io::TextColumn& ids, const io::TextColumn& descriptions, std::string crs_wkt) {
  const auto pick = [&](const io::TextColumn& column, std::vector<std::string>& out) {
    out.clear();
    if (column.empty()) return;
    out.reserve(input_of_vertex.size());
    for (const std::size_t i : input_of_vertex) out.emplace_back(column[i]);
  };
  pick(ids, mesh.vertex_ids);
  pick(descriptions, mesh.vertex_descriptions);
  mesh.crs_wkt = std::move(crs_wkt);
}

}  // namespace tin::cli
