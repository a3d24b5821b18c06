// Deterministic point workloads for the experiments: the four of Kao, Mount
// and Saalfeld (uniform, gaussian, sorted, partial) and terrain-like ones.
//
// A workload is a pure function of (workload, point count, seed, parameters):
// every generator draws from its own std::mt19937_64 streams and converts the
// raw bits with the portable code in portable_random.hpp, so a seed produces
// the same points, bit for bit, on every conforming platform.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tin::datagen {

struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;  // Elevation; 0 for the paper's workloads.
  friend bool operator==(const Point3&, const Point3&) = default;
};

enum class Workload {
  uniform,        // Unit square, random order.
  gaussian,       // Normal around (0.5, 0.5), sd 0.2.
  sorted,         // Unit square, increasing x.
  partial,        // First random_prefix points random, the rest increasing x.
  grid,           // Regular DEM lattice.
  jittered_grid,  // DEM lattice with small random offsets.
  fractal,        // Fractal surface sampled at random positions.
  lidar,          // Parallel scan lines with jitter and dropouts.
  survey,         // Traverses and dense breaklines.
  clustered,      // Gaussian clusters.
  // WGS84 longitude/latitude lattices (degrees), for geographic input:
  lonlat_grid,          // A region in the -180..180 convention.
  lonlat_360,           // A region in the 0..360 convention.
  lonlat_antimeridian,  // A region across the antimeridian (175..180, -180..-175).
  lonlat_polar,         // The cap around the north pole (UPS).
};

// The tunable parameters, as flags, so that the catalogue can say which ones a
// workload reads (the CLI rejects the others instead of silently ignoring them).
enum class Parameter : unsigned {
  random_prefix = 1u << 0,
  spacing = 1u << 1,
  jitter = 1u << 2,
  relief = 1u << 3,
  clusters = 1u << 4,
};

struct WorkloadInfo {
  Workload workload;
  std::string_view name;         // The CLI name, e.g. "jittered-grid".
  std::string_view description;  // One line for `tin-datagen --list`.
  unsigned parameters;           // Bitwise or of the Parameter values it reads.

  bool uses(Parameter parameter) const { return (parameters & static_cast<unsigned>(parameter)) != 0; }
};

// Every workload, in the order `--list` shows them.
std::span<const WorkloadInfo> workload_catalog();
const WorkloadInfo& workload_info(Workload workload);
std::optional<Workload> workload_from_name(std::string_view name);

struct GeneratorOptions {
  Workload workload = Workload::uniform;
  std::uint64_t point_count = 0;
  std::uint64_t seed = 1;
  std::uint64_t random_prefix = 0;  // partial: how many points come first in random order.
  double spacing = 1.0;             // grid, jittered-grid: lattice step h.
  double jitter = 0.1;              // jittered-grid: offsets uniform in [-J, J) * h, 0 <= J < 0.5.
  double relief = 0.1;              // Terrain workloads: z amplitude as a fraction of the extent.
  std::uint32_t clusters = 16;      // clustered: number of clusters.
};

// Counts above this are refused: lattice indices and counts must stay exact in a double.
inline constexpr std::uint64_t max_point_count = std::uint64_t{1} << 53;

// Why the options cannot be generated, or nothing when they can.
std::optional<std::string> options_error(const GeneratorOptions& options);

// "partial n=6400 seed=1 random-prefix=1600": the workload name followed by
// every option it reads, so that a file's header reproduces the file.
std::string describe(const GeneratorOptions& options);

// Receives the points one at a time, in emission order.
using PointSink = std::function<void(const Point3&)>;

// Streams exactly options.point_count points to sink in constant memory.
// Throws std::invalid_argument when options_error() reports a problem.
void generate(const GeneratorOptions& options, const PointSink& sink);

// The same points, collected.
std::vector<Point3> generate_points(const GeneratorOptions& options);

// The lattice a grid workload fills: ceil(sqrt(n)) columns and as many rows as
// needed; points are emitted row by row and the last row may be partial, so a
// grid has exactly n points. Point k sits at column k % columns, row k / columns.
struct GridShape {
  std::uint64_t columns = 0;
  std::uint64_t rows = 0;
};
GridShape grid_shape_for(std::uint64_t point_count);

}  // namespace tin::datagen
