#include "mesh_export.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <memory>
#include <thread>

namespace tin::cli {

namespace {

// The finite triangles in output indices, in the canonical order (see
// mesh_export.hpp): bucketed by their least index, a count and a scatter
// over the slots, then each bucket (two triangles on average) sorted by the
// next index. 4 bytes per vertex and 8 per triangle while it lives.
//
// Both passes are random access into arrays of fresh pages, and each page's
// first touch is costly (on this project's machines about 5 ms per MB, more
// than the rest of the work at 10^7 points), so two threads share every
// pass, the slots or buckets split between them, counting and claiming
// places by atomic increments. The order places are claimed in varies; the
// sort within each bucket makes the result the same.
class CanonicalTriangles {
 public:
  CanonicalTriangles(const Triangulation& tin, std::span<const std::uint32_t> index_of_vertex,
                     std::size_t vertex_count)
      : buckets_(vertex_count), end_(new std::uint32_t[vertex_count + 1]) {
    const std::size_t slots = tin.triangle_slot_count();
    const auto each_rotated = [&](std::size_t begin, std::size_t end, auto&& take) {
      for (std::size_t slot = begin; slot < end; ++slot) {
        const TriangleId t(static_cast<std::uint32_t>(slot));
        if (!tin.is_finite(t)) continue;
        const std::uint32_t a = index_of_vertex[tin.vertex(t, 0).value()];
        const std::uint32_t b = index_of_vertex[tin.vertex(t, 1).value()];
        const std::uint32_t c = index_of_vertex[tin.vertex(t, 2).value()];
        if (a < b && a < c)
          take(a, b, c);
        else if (b < c)
          take(b, c, a);
        else
          take(c, a, b);
      }
    };
    // Runs part(begin, end) on [0, count) split in two, the second half on another thread.
    const auto on_two_threads = [](std::size_t count, auto&& part) {
      std::jthread other([&] { part(count / 2, count); });
      part(0, count / 2);
    };
    std::uint32_t* const end = end_.get();
    on_two_threads(buckets_ + 1, [&](std::size_t begin, std::size_t finish) {
      std::fill(end + begin, end + finish, 0u);
    });
    // end[k + 1] counts bucket k, then the prefix sums make end[k] its start;
    // the scatter advances each start to its bucket's end.
    on_two_threads(slots, [&](std::size_t begin, std::size_t finish) {
      each_rotated(begin, finish, [&](std::uint32_t first, std::uint32_t, std::uint32_t) {
        std::atomic_ref<std::uint32_t>(end[first + 1]).fetch_add(1, std::memory_order_relaxed);
      });
    });
    for (std::size_t k = 1; k <= buckets_; ++k) end[k] += end[k - 1];
    count_ = end[buckets_];
    rest_.reset(new std::array<std::uint32_t, 2>[count_]);
    on_two_threads(slots, [&](std::size_t begin, std::size_t finish) {
      each_rotated(begin, finish, [&](std::uint32_t first, std::uint32_t second, std::uint32_t third) {
        const std::uint32_t at = std::atomic_ref<std::uint32_t>(end[first]).fetch_add(1, std::memory_order_relaxed);
        rest_[at] = {second, third};
      });
    });
    // end[k] is now where bucket k ends, the next one's start.
    on_two_threads(buckets_, [&](std::size_t begin, std::size_t finish) {
      for (std::size_t k = begin; k < finish; ++k)
        std::sort(rest_.get() + (k == 0 ? 0 : end[k - 1]), rest_.get() + end[k]);
    });
  }

  // take(a, b, c) for every triangle, in the canonical order.
  template <class Take>
  void each(Take&& take) const {
    std::uint32_t begin = 0;
    for (std::uint32_t first = 0; first < buckets_; ++first) {
      for (std::uint32_t k = begin; k < end_[first]; ++k) take(first, rest_[k][0], rest_[k][1]);
      begin = end_[first];
    }
  }

  std::size_t size() const { return count_; }

 private:
  std::size_t buckets_;                              // One per vertex: its least-index triangles.
  std::unique_ptr<std::uint32_t[]> end_;             // Per bucket: where it ends in rest_.
  std::unique_ptr<std::array<std::uint32_t, 2>[]> rest_;  // Per triangle: its other two indices.
  std::size_t count_ = 0;
};

}  // namespace

io::Mesh export_mesh(const Triangulation& tin, std::span<const VertexId> vertex_order) {
  io::Mesh mesh;
  std::vector<std::uint32_t> index_of_vertex(tin.vertex_slot_count(), 0);
  mesh.vertices.reserve(vertex_order.size());
  for (VertexId v : vertex_order) {
    index_of_vertex[v.value()] = static_cast<std::uint32_t>(mesh.vertices.size());
    const Point2 p = tin.point(v);
    mesh.vertices.push_back({p.x, p.y, tin.elevation(v)});
  }
  const CanonicalTriangles triangles(tin, index_of_vertex, mesh.vertices.size());
  mesh.triangles.reserve(triangles.size());
  triangles.each([&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh.triangles.push_back({a, b, c}); });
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
  const CanonicalTriangles triangles(tin_, index_of_vertex_, vertex_order_.size());
  std::array<std::array<std::uint32_t, 3>, block_size> block;
  std::size_t count = 0;
  triangles.each([&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    block[count++] = {a, b, c};
    if (count == block_size) take(TriangleBlock(block.data(), count)), count = 0;
  });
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
