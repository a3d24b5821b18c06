// A mesh that a writer pulls block by block, for a producer that keeps the
// mesh in a form of its own (the CLI's triangulation): writing OFF, PLY or
// OBJ from it needs no second full copy of the vertices and triangles.
// Axis order and indices as in mesh.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "tin_io/mesh.hpp"

namespace tin::io {

class MeshSource {
 public:
  using VertexBlock = std::span<const std::array<double, 3>>;
  using TriangleBlock = std::span<const std::array<std::uint32_t, 3>>;

  virtual ~MeshSource() = default;
  virtual std::size_t vertex_count() const = 0;
  virtual std::size_t triangle_count() const = 0;
  // Calls `take` with consecutive blocks of all vertices (triangles), in
  // order, vertex_count() (triangle_count()) of them in all. A writer may
  // make several passes.
  virtual void each_vertex_block(const std::function<void(VertexBlock)>& take) const = 0;
  virtual void each_triangle_block(const std::function<void(TriangleBlock)>& take) const = 0;
};

// A MeshView as one block of each.
class MeshViewSource final : public MeshSource {
 public:
  explicit MeshViewSource(const MeshView& mesh) : mesh_(mesh) {}
  std::size_t vertex_count() const override { return mesh_.vertices.size(); }
  std::size_t triangle_count() const override { return mesh_.triangles.size(); }
  void each_vertex_block(const std::function<void(VertexBlock)>& take) const override { take(mesh_.vertices); }
  void each_triangle_block(const std::function<void(TriangleBlock)>& take) const override { take(mesh_.triangles); }

 private:
  const MeshView& mesh_;
};

}  // namespace tin::io
