// `tin verify`: does a TIN file hold the Delaunay triangulation of a point
// set? The oracle is CGAL's Delaunay_triangulation_2 with exact predicates
// (Exact_predicates_inexact_constructions_kernel), kept in this small library
// because CGAL's triangulations are GPL: only the tin tool links it, never a
// library that users link.
//
// What is compared (points by their exact x and y; z must match too):
//   - the vertex set: the TIN's vertices are the distinct points (x, y) of the
//     point set, each with the elevation of its first occurrence;
//   - the triangles: each counter-clockwise (orientation exact), no edge used
//     twice in one direction (a proper, consistently oriented surface);
//   - the hull: the TIN's boundary edges are exactly CGAL's convex hull edges
//     (collinear hull points included, as every triangulation must have them);
//   - the triangle count equals CGAL's (2n - 2 - h);
//   - the empty-circle test per interior edge, exact (CGAL's
//     side_of_oriented_circle): the vertex across an edge is never strictly
//     inside the circle through the triangle on the other side.
// Cocircular points (DEM grids) have several Delaunay triangulations; tin
// breaks the tie by a symbolic perturbation, CGAL by its own rule. So when
// the triangle sets are equal, the TIN is "identical to CGAL's"; otherwise
// the TIN passes when all the checks above hold (locally Delaunay in the
// non-strict sense everywhere, with the same vertices, hull and count, which
// for a proper triangulation of the hull means globally Delaunay), and the
// report says that this was the criterion.
//
// Time O(n log n) (CGAL's build) plus O(n) hash lookups; memory O(n).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "tin_io/mesh.hpp"

namespace tin::verify {

struct VerificationReport {
  std::size_t distinct_points = 0;
  std::size_t missing_vertices = 0;      // points without a TIN vertex
  std::size_t extra_vertices = 0;        // TIN vertices that are no point
  std::size_t repeated_vertices = 0;     // TIN vertices at the same (x, y) as an earlier one
  std::size_t elevation_mismatches = 0;  // same (x, y), other z
  std::size_t unused_vertices = 0;       // TIN vertices in no triangle
  std::size_t clockwise_triangles = 0;
  std::size_t degenerate_triangles = 0;  // three collinear (or equal) corners
  std::size_t repeated_edges = 0;        // a directed edge in two triangles
  std::size_t hull_edges_expected = 0;
  std::size_t hull_edges_found = 0;      // boundary edges of the TIN
  std::size_t hull_edges_differing = 0;  // in one of the two hulls only
  std::size_t triangles_expected = 0;
  std::size_t triangles_found = 0;
  std::size_t interior_edges = 0;
  std::size_t non_delaunay_edges = 0;    // opposite vertex strictly inside
  std::size_t cocircular_edges = 0;      // opposite vertex on the circle: a tie
  bool identical_to_cgal = false;        // the same set of triangles
  std::vector<std::string> examples;     // the first few differences, for the user

  bool matched() const {
    return missing_vertices == 0 && extra_vertices == 0 && repeated_vertices == 0 && elevation_mismatches == 0 &&
           unused_vertices == 0 && clockwise_triangles == 0 && degenerate_triangles == 0 && repeated_edges == 0 &&
           hull_edges_differing == 0 && triangles_expected == triangles_found && non_delaunay_edges == 0;
  }
};

// points: x, y, z as read (duplicates in (x, y) allowed: the first counts).
// progress, when given, is called with (stage done, stages) at each stage.
VerificationReport verify_delaunay(std::span<const std::array<double, 3>> points, const io::MeshView& tin,
                                   const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace tin::verify
