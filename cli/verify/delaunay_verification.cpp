#include "delaunay_verification.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "tin_io/number_format.hpp"

namespace tin::verify {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;
using Point = Kernel::Point_2;

// A point's identity: the bits of x and y (with -0 taken as +0, as the
// geometry does).
struct Key {
  std::uint64_t x, y;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    return std::hash<std::uint64_t>()(k.x * 0x9E3779B97F4A7C15ull + (k.y ^ (k.y >> 29)));
  }
};
Key key_of(double x, double y) { return {std::bit_cast<std::uint64_t>(x + 0.0), std::bit_cast<std::uint64_t>(y + 0.0)}; }

using Edge = std::pair<std::uint32_t, std::uint32_t>;  // point indices, smaller first
struct EdgeHash {
  std::size_t operator()(const Edge& e) const { return std::hash<std::uint64_t>()((std::uint64_t{e.first} << 32) | e.second); }
};
Edge undirected(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// A triangle of point indices rotated to start at its smallest index, so that
// equal triangles compare equal whatever corner they start at.
std::array<std::uint32_t, 3> canonical(std::array<std::uint32_t, 3> t) {
  while (t[0] > t[1] || t[0] > t[2]) std::rotate(t.begin(), t.begin() + 1, t.end());
  return t;
}

std::string xy_text(const Point& p) { return "(" + io::format_double(p.x()) + ", " + io::format_double(p.y()) + ")"; }

}  // namespace

VerificationReport verify_delaunay(std::span<const std::array<double, 3>> points, const io::MeshView& tin,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  constexpr std::size_t stages = 5;
  const auto stage = [&](std::size_t done) {
    if (progress) progress(done, stages);
  };
  VerificationReport report;
  const auto example = [&](std::string text) {
    if (report.examples.size() < 10) report.examples.push_back(std::move(text));
  };
  stage(0);

  // The distinct points, first occurrence kept.
  std::unordered_map<Key, std::uint32_t, KeyHash> point_of_key;
  point_of_key.reserve(points.size());
  std::vector<Point> xy;
  std::vector<double> z;
  xy.reserve(points.size());
  for (const auto& p : points)
    if (point_of_key.emplace(key_of(p[0], p[1]), static_cast<std::uint32_t>(xy.size())).second)
      xy.emplace_back(p[0], p[1]), z.push_back(p[2]);
  report.distinct_points = xy.size();

  // The oracle.
  std::vector<std::pair<Point, std::uint32_t>> indexed;
  indexed.reserve(xy.size());
  for (std::uint32_t i = 0; i < xy.size(); ++i) indexed.emplace_back(xy[i], i);
  Delaunay delaunay;
  delaunay.insert(indexed.begin(), indexed.end());
  stage(1);

  // The TIN's vertices as point indices (none() when not a point).
  constexpr std::uint32_t none = 0xffffffffu;
  std::vector<std::uint32_t> point_of_vertex(tin.vertices.size(), none);
  std::vector<bool> point_present(xy.size(), false);
  for (std::size_t v = 0; v < tin.vertices.size(); ++v) {
    const auto& p = tin.vertices[v];
    const auto it = point_of_key.find(key_of(p[0], p[1]));
    const std::string where = "vertex " + std::to_string(v) + " " + xy_text(Point(p[0], p[1]));
    if (it == point_of_key.end()) {
      ++report.extra_vertices;
      example(where + " is not one of the points");
      continue;
    }
    if (point_present[it->second]) {
      ++report.repeated_vertices;
      example(where + " repeats an earlier vertex");
      continue;
    }
    point_present[it->second] = true;
    point_of_vertex[v] = it->second;
    if (std::bit_cast<std::uint64_t>(p[2]) != std::bit_cast<std::uint64_t>(z[it->second]) && !(p[2] == 0 && z[it->second] == 0)) {
      ++report.elevation_mismatches;
      example(where + " has elevation " + io::format_double(p[2]) + ", the point " + io::format_double(z[it->second]));
    }
  }
  for (std::uint32_t i = 0; i < xy.size(); ++i)
    if (!point_present[i]) {
      ++report.missing_vertices;
      example("point " + xy_text(xy[i]) + " is not a vertex of the TIN");
    }
  stage(2);

  // Triangles: orientation, and the directed edges with the vertex opposite.
  std::vector<bool> used(tin.vertices.size(), false);
  std::unordered_map<Edge, std::uint32_t, EdgeHash> opposite_of;  // directed (a, b) -> c, as TIN vertices
  opposite_of.reserve(tin.triangles.size() * 3);
  for (std::size_t t = 0; t < tin.triangles.size(); ++t) {
    const auto& tri = tin.triangles[t];
    const auto point = [&](std::uint32_t v) { return Point(tin.vertices[v][0], tin.vertices[v][1]); };
    const CGAL::Orientation o = CGAL::orientation(point(tri[0]), point(tri[1]), point(tri[2]));
    if (o == CGAL::COLLINEAR) {
      ++report.degenerate_triangles;
      example("triangle " + std::to_string(t) + " has collinear corners");
    } else if (o == CGAL::CLOCKWISE) {
      ++report.clockwise_triangles;
      example("triangle " + std::to_string(t) + " is clockwise");
    }
    for (std::size_t k = 0; k < 3; ++k) {
      used[tri[k]] = true;
      if (!opposite_of.emplace(Edge{tri[k], tri[(k + 1) % 3]}, tri[(k + 2) % 3]).second) {
        ++report.repeated_edges;
        example("edge " + xy_text(point(tri[k])) + "-" + xy_text(point(tri[(k + 1) % 3])) +
                " is in two triangles with the same direction");
      }
    }
  }
  for (std::size_t v = 0; v < tin.vertices.size(); ++v)
    if (!used[v] && point_of_vertex[v] != none) ++report.unused_vertices;
  if (report.unused_vertices > 0) example(std::to_string(report.unused_vertices) + " vertices are in no triangle");
  stage(3);

  // Empty circles across interior edges; boundary edges form the hull.
  std::unordered_set<Edge, EdgeHash> tin_hull;
  for (const auto& [edge, c] : opposite_of) {
    const auto [a, b] = edge;
    const auto across = opposite_of.find(Edge{b, a});
    if (across == opposite_of.end()) {
      if (point_of_vertex[a] != none && point_of_vertex[b] != none)
        tin_hull.insert(undirected(point_of_vertex[a], point_of_vertex[b]));
      ++report.hull_edges_found;
      continue;
    }
    if (a > b) continue;  // Each interior edge once.
    ++report.interior_edges;
    const auto point = [&](std::uint32_t v) { return Point(tin.vertices[v][0], tin.vertices[v][1]); };
    const CGAL::Oriented_side side = CGAL::side_of_oriented_circle(point(a), point(b), point(c), point(across->second));
    if (side == CGAL::ON_POSITIVE_SIDE) {
      ++report.non_delaunay_edges;
      example("edge " + xy_text(point(a)) + "-" + xy_text(point(b)) + " is not Delaunay: " +
              xy_text(point(across->second)) + " is inside the circle through " + xy_text(point(a)) + ", " +
              xy_text(point(b)) + ", " + xy_text(point(c)));
    } else if (side == CGAL::ON_ORIENTED_BOUNDARY) {
      ++report.cocircular_edges;
    }
  }
  std::unordered_set<Edge, EdgeHash> cgal_hull;
  if (delaunay.dimension() == 2) {  // Collinear points have no triangles and no hull to compare.
    auto f = delaunay.incident_faces(delaunay.infinite_vertex());
    const auto end = f;
    do {
      const int i = f->index(delaunay.infinite_vertex());
      cgal_hull.insert(undirected(f->vertex(f->ccw(i))->info(), f->vertex(f->cw(i))->info()));
    } while (++f != end);
  }
  report.hull_edges_expected = cgal_hull.size();
  for (const Edge& e : cgal_hull)
    if (!tin_hull.count(e)) {
      ++report.hull_edges_differing;
      example("hull edge " + xy_text(xy[e.first]) + "-" + xy_text(xy[e.second]) + " is not a boundary edge of the TIN");
    }
  for (const Edge& e : tin_hull)
    if (!cgal_hull.count(e)) {
      ++report.hull_edges_differing;
      example("boundary edge " + xy_text(xy[e.first]) + "-" + xy_text(xy[e.second]) + " is not on the convex hull");
    }
  report.hull_edges_differing += report.hull_edges_found - tin_hull.size();  // boundary edges at no point
  stage(4);

  report.triangles_expected = delaunay.number_of_faces();
  report.triangles_found = tin.triangles.size();
  if (report.triangles_expected != report.triangles_found)
    example("the TIN has " + std::to_string(report.triangles_found) + " triangles, the Delaunay triangulation " +
            std::to_string(report.triangles_expected));
  if (report.matched()) {
    std::vector<std::array<std::uint32_t, 3>> ours, theirs;
    ours.reserve(tin.triangles.size());
    for (const auto& t : tin.triangles)
      ours.push_back(canonical({point_of_vertex[t[0]], point_of_vertex[t[1]], point_of_vertex[t[2]]}));
    theirs.reserve(report.triangles_expected);
    for (auto f = delaunay.finite_faces_begin(); f != delaunay.finite_faces_end(); ++f)
      theirs.push_back(canonical({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()}));
    std::sort(ours.begin(), ours.end());
    std::sort(theirs.begin(), theirs.end());
    report.identical_to_cgal = ours == theirs;
  }
  stage(5);
  return report;
}

}  // namespace tin::verify
