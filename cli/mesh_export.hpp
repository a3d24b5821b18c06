// The TIN of a Triangulation as a mesh for the writers of tin_io: the given
// live vertices in the given order, then every finite triangle in a
// canonical order: each triangle's corners counter-clockwise from its least
// output index, the triangles sorted by that index, then by the next. The
// order depends on the TIN and the vertex order alone, so a file is the same
// whatever built the triangulation: locate method, insertion order, seed,
// threads (Options::build_threads), or edits replayed.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "canonical_triangles.hpp"
#include "tin/triangulation.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/mesh_source.hpp"
#include "tin_io/text_column.hpp"

namespace tin::cli {

// The triangulation is taken over (Triangulation::into_arrays): its
// triangle slots are sorted into the canonical order where they lie
// (canonical_triangles.hpp) instead of being copied.
io::Mesh export_mesh(Triangulation&& tin, std::span<const VertexId> vertex_order);

// The same mesh handed to a writer block by block (io/mesh_source.hpp),
// without the copy that export_mesh makes: vertex k is vertex_order[k],
// with elevation z_of_vertex[its slot] when z_of_vertex is not empty
// (duplicates merged by keep-last or average); the triangles in the
// canonical order. Beside the triangulation's arrays it holds 4 bytes per
// vertex, and while the vertices (the triangles) are handed over, chunks of
// them gathered (read out) on two threads. vertex_order must list every
// live vertex.
class TriangulationMesh final : public io::MeshSource {
 public:
  TriangulationMesh(Triangulation&& tin, std::span<const VertexId> vertex_order, std::span<const double> z_of_vertex);
  std::size_t vertex_count() const override { return vertex_order_.size(); }
  std::size_t triangle_count() const override { return triangles_.size(); }
  void each_vertex_block(const std::function<void(VertexBlock)>& take) const override;
  void each_triangle_block(const std::function<void(TriangleBlock)>& take) const override;

 private:
  TriangulationMesh(Triangulation::Arrays&& arrays, std::span<const VertexId> vertex_order,
                    std::span<const double> z_of_vertex);

  std::vector<Point2> points_;
  std::vector<double> elevations_;
  std::span<const VertexId> vertex_order_;
  std::span<const double> z_of_vertex_;
  CanonicalTriangles triangles_;
};

// The input points' ids and descriptions (each an empty span when the input
// has none, else one per input point) onto the mesh's vertices, vertex k
// being input point input_of_vertex[k]; and the input's CRS (may be empty).
void attach_point_attributes(io::Mesh& mesh, std::span<const std::size_t> input_of_vertex,
                             const io::TextColumn& ids, const io::TextColumn& descriptions, std::string crs_wkt);

}  // namespace tin::cli
