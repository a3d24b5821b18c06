// Which insertion experiments of Section 5 to run: the workloads, their sizes
// and how many seeds each size gets.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tin::cli::experiments {

// The four insertion workloads of Section 5, in the order the paper reports them.
enum class PaperWorkload { uniform, gaussian, sorted, partial };
inline constexpr PaperWorkload kPaperWorkloads[] = {PaperWorkload::uniform, PaperWorkload::gaussian,
                                                    PaperWorkload::sorted, PaperWorkload::partial};

// The key in experiments.json and the tin_datagen workload name.
std::string_view workload_key(PaperWorkload workload);

// The paper's point counts, 50 to 6400 doubling, and its partial-data total.
inline constexpr std::uint64_t kPaperSizes[] = {50, 100, 200, 400, 800, 1600, 3200, 6400};
inline constexpr std::uint64_t kPaperLargestSize = 6400;
// The paper lists p = 25, 50, ..., 1600, 3600, 6400: a doubling sequence with
// 3600 in the place of 3200, which we take for a typo and run as 3200.
inline constexpr std::uint64_t kPaperPartialPrefixes[] = {25, 50, 100, 200, 400, 800, 1600, 3200, 6400};

// Sorted insertion makes every point descend through ~0.4 n DAG levels (all
// the triangles ever created to the right of the hull), so its cost grows as
// n^2: 25600 points already take ~2.6e8 point moves and ~15 s per seed.
inline constexpr std::uint64_t kSortedLargestSize = 25600;

// Deletion (not measured by the paper): every point of D(P) is deleted in
// random order, each deletion followed by a re-insertion and a second
// deletion of the same point (see dynamic_runner.hpp). About 20 µs per point,
// so the full run stops at 204800 (a few seconds per seed).
inline constexpr std::uint64_t kDeletionLargestSize = 204800;

// The steady state of Section 4: n live points, then alternating deletions
// of a random live point and insertions of a new uniform point.
inline constexpr std::uint64_t kSteadyStatePoints = 10000;
inline constexpr std::uint64_t kSteadyStateRequestsPerPoint = 20;
// Section 3's pathological sequence: one point inserted and deleted N times
// on a fixed base set.
inline constexpr std::uint64_t kPathologicalBasePoints = 1000;
inline constexpr std::uint64_t kPathologicalRepetitionsPerPoint = 5;

// What the user asked for on the command line.
struct PlanRequest {
  enum class Profile { full, quick, tiny };
  Profile profile = Profile::full;
  std::optional<std::uint32_t> seeds;  // Seeds per size; default depends on the profile and size.
  std::uint64_t max_n = 1'000'000;
};

struct ExperimentPlan {
  std::string profile;                          // "full", "quick" or "tiny".
  std::vector<std::uint64_t> sizes;             // uniform and gaussian.
  std::vector<std::uint64_t> sorted_sizes;      // sorted: capped at kSortedLargestSize.
  std::uint64_t partial_point_count = 0;        // The paper's 6400 (less if max_n is smaller).
  std::vector<std::uint64_t> partial_prefixes;  // p, the number of points inserted in random order.
  std::uint32_t seeds_up_to_paper_size = 5;     // For n <= 6400 (and every partial run).
  std::uint32_t seeds_beyond_paper_size = 3;    // For n > 6400, where one run is already smooth.
  std::uint64_t max_n = 0;
  // Deletion: uniform and gaussian data, doubling like `sizes`.
  std::vector<std::uint64_t> deletion_sizes;
  // Steady state: live points n and requests m (half deletions, half
  // insertions), sampled `steady_state_samples` times (every n/5 requests,
  // a few samples per reorganization period of about n requests); one seed.
  std::uint64_t steady_state_points = 0;
  std::uint64_t steady_state_requests = 0;
  std::uint64_t steady_state_samples = 50;
  std::uint64_t steady_state_seed = 1;
  // Pathological: base points and repetitions N of insert-then-delete.
  std::uint64_t pathological_points = 0;
  std::uint64_t pathological_repetitions = 0;

  std::uint32_t seeds_for(std::uint64_t point_count) const {
    return point_count <= kPaperLargestSize ? seeds_up_to_paper_size : seeds_beyond_paper_size;
  }
  const std::vector<std::uint64_t>& sizes_of(PaperWorkload workload) const {
    return workload == PaperWorkload::sorted ? sorted_sizes : sizes;
  }
};

// The paper's sizes up to max_n, then doubling beyond 6400 up to max_n, which
// ends the list even when it is not a doubling (10^6 after 819200).
// quick: at most 6400 points and 3 seeds; tiny (for tests): at most 800
// points and 2 seeds. Deletion sizes stop at kDeletionLargestSize; the
// steady state has kSteadyStatePoints live points and 20 n requests (quick:
// 1000 and 10 n; tiny: 400 and 10 n); the pathological sequence has
// kPathologicalBasePoints and 5 n repetitions (tiny: 200). max_n caps all of them. Throws UsageError when max_n < 100 or seeds == 0.
ExperimentPlan make_plan(const PlanRequest& request);

}  // namespace tin::cli::experiments
