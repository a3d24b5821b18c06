#include "mesh_export.hpp"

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
  const auto triangles = tin.finite_triangles();
  mesh.triangles.reserve(triangles.size());
  for (const auto& t : triangles)
    mesh.triangles.push_back(
        {index_of_vertex[t[0].value()], index_of_vertex[t[1].value()], index_of_vertex[t[2].value()]});
  return mesh;
}

void attach_point_attributes(io::Mesh& mesh, std::span<const std::size_t> input_of_vertex,
                             std::span<const std::string> ids, std::span<const std::string> descriptions,
                             std::string crs_wkt) {
  const auto pick = [&](std::span<const std::string> column, std::vector<std::string>& out) {
    out.clear();
    if (column.empty()) return;
    out.reserve(input_of_vertex.size());
    for (const std::size_t i : input_of_vertex) out.push_back(column[i]);
  };
  pick(ids, mesh.vertex_ids);
  pick(descriptions, mesh.vertex_descriptions);
  mesh.crs_wkt = std::move(crs_wkt);
}

}  // namespace tin::cli
