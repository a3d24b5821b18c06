#include "mesh_export.hpp"

#include <algorithm>
#include <array>
#include <thread>
#include <vector>

#include "chunks_in_order.hpp"

namespace tin::cli {

namespace {

// Per vertex slot, its output index: k for vertex_order[k]. The writes are
// random (the output follows the input, the slots the insertion): two
// threads make them, each for half the indices, to distinct slots.
std::vector<std::uint32_t> index_of_vertices(std::span<const VertexId> vertex_order, std::size_t slots) {
  std::vector<std::uint32_t> index(slots, 0);
  const auto scatter = [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) index[vertex_order[k].value()] = static_cast<std::uint32_t>(k);
  };
  const std::size_t middle = vertex_order.size() / 2;
  {
    std::jthread other([&] { scatter(middle, vertex_order.size()); });
    scatter(0, middle);
  }
  return index;
}

// Output indices per chunk that two threads gather (chunks_in_order.hpp).
constexpr std::size_t chunk_size = std::size_t(1) << 14;

}  // namespace

io::Mesh export_mesh(Triangulation&& tin, std::span<const VertexId> vertex_order) {
  Triangulation::Arrays arrays = Triangulation::into_arrays(std::move(tin));
  io::Mesh mesh;
  mesh.vertices.reserve(vertex_order.size());
  for (VertexId v : vertex_order) {
    const Point2 p = arrays.points[v.value()];
    mesh.vertices.push_back({p.x, p.y, arrays.elevations[v.value()]});
  }
  const CanonicalTriangles triangles(std::move(arrays.triangles),
                                     index_of_vertices(vertex_order, arrays.points.size()), vertex_order.size());
  arrays = {};
  mesh.triangles.reserve(triangles.size());
  triangles.each_block([&](CanonicalTriangles::Block block) {
    mesh.triangles.insert(mesh.triangles.end(), block.begin(), block.end());
  });
  return mesh;
}

TriangulationMesh::TriangulationMesh(Triangulation&& tin, std::span<const VertexId> vertex_order,
                                     std::span<const double> z_of_vertex)
    : TriangulationMesh(Triangulation::into_arrays(std::move(tin)), vertex_order, z_of_vertex) {}

TriangulationMesh::TriangulationMesh(Triangulation::Arrays&& arrays, std::span<const VertexId> vertex_order,
                                     std::span<const double> z_of_vertex)
    : points_(std::move(arrays.points)),
      elevations_(std::move(arrays.elevations)),
      vertex_order_(vertex_order),
      z_of_vertex_(z_of_vertex),
      triangles_(std::move(arrays.triangles), index_of_vertices(vertex_order, points_.size()), vertex_order.size()) {}

void TriangulationMesh::each_vertex_block(const std::function<void(VertexBlock)>& take) const {
  // The vertices follow the output's order and the slots the insertion's:
  // the reads are random, so two threads gather them.
  using Vertices = std::vector<std::array<double, 3>>;
  const auto fill = [&](std::size_t low, std::size_t high, Vertices& out) {
    out.resize(high - low);
    for (std::size_t k = low; k < high; ++k) {
      const std::uint32_t v = vertex_order_[k].value();
      out[k - low] = {points_[v].x, points_[v].y, z_of_vertex_.empty() ? elevations_[v] : z_of_vertex_[v]};
    }
  };
  chunks_in_order<Vertices>(vertex_order_.size(), chunk_size, fill, [&](const Vertices& block) { take(block); });
}

void TriangulationMesh::each_triangle_block(const std::function<void(TriangleBlock)>& take) const {
  triangles_.each_block(take);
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
