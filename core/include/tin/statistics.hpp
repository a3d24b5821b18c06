// Counters of the work a triangulation has done, measured the way Section 5 of
// Kao-Mount-Saalfeld measures it.
#pragma once

#include <cstdint>

namespace tin {

struct Statistics {
  std::uint64_t insertions = 0;         // Points that became vertices.
  std::uint64_t duplicates = 0;         // Points refused because their (x, y) existed.
  std::uint64_t edge_swaps = 0;         // Flips performed by SwapTest.
  std::uint64_t point_moves = 0;        // Triangles a point passed through while being located:
                                        // DAG levels descended, bucket moves, or walk steps.
  std::uint64_t triangles_created = 0;  // Every triangle ever made (three per split, two per swap).
  std::uint64_t edge_splits = 0;        // Insertions that landed exactly on an edge.
  std::uint64_t dag_nodes = 0;          // Nodes of the history DAG (0 when it is not used).
  std::uint64_t dag_depth = 0;          // Longest root-to-leaf path seen by a location.
  std::uint64_t deletions = 0;          // Vertices removed.
  std::uint64_t deletion_swaps = 0;     // Flips performed by UnSwap.
  std::uint64_t ear_removals = 0;       // Deletions whose D_Gamma was found in place: by ears, one
                                        // in-circle test or a decision tree (RemovalMethod::automatic);
                                        // the others used a scratch triangulation.
  std::uint64_t tree_removals = 0;      // Of those, the ones a decision tree decided (5 to 8 finite neighbours).
  std::uint64_t reorganizations = 0;    // Rebuilds of the history DAG (Section 4).
  std::uint64_t dag_reverts = 0;        // Removals that put the DAG back (Options::revert_dag_on_removal).
  std::uint64_t replayed_changes = 0;   // Journal entries replayed by restore().
  std::uint64_t seam_points = 0;        // Batches built in halves (Options::build_threads): the points
                                        // of their seams, triangulated again to merge the halves.
};

}  // namespace tin
