// The entry points: validation of the options, their one-line description,
// and the dispatch to the workload generators.
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "tin_datagen/generators.hpp"
#include "workload_generators.hpp"

namespace tin::datagen {
namespace {

// Shortest round-trip form, as in the point files.
std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return {buffer, result.ptr};
}

}  // namespace

std::optional<std::string> options_error(const GeneratorOptions& options) {
  const WorkloadInfo& info = workload_info(options.workload);
  if (options.point_count > max_point_count) return "the point count must be at most 2^53";
  if (info.uses(Parameter::random_prefix) && options.random_prefix > options.point_count) {
    return "the random prefix (" + std::to_string(options.random_prefix) + ") exceeds the point count (" +
           std::to_string(options.point_count) + ")";
  }
  if (info.uses(Parameter::spacing) && !(std::isfinite(options.spacing) && options.spacing > 0.0)) {
    return "the grid spacing must be positive and finite";
  }
  // Below 1/2 a jittered node cannot leave its own cell, which is what rules out duplicates.
  if (info.uses(Parameter::jitter) && !(options.jitter >= 0.0 && options.jitter < 0.5)) {
    return "the jitter must be in [0, 0.5)";
  }
  if (info.uses(Parameter::relief) && !(std::isfinite(options.relief) && options.relief >= 0.0)) {
    return "the relief must be non-negative and finite";
  }
  if (info.uses(Parameter::clusters) && options.clusters == 0) return "there must be at least one cluster";
  return std::nullopt;
}

std::string describe(const GeneratorOptions& options) {
  const WorkloadInfo& info = workload_info(options.workload);
  std::string text = std::string(info.name) + " n=" + std::to_string(options.point_count) +
                     " seed=" + std::to_string(options.seed);
  if (info.uses(Parameter::random_prefix)) text += " random-prefix=" + std::to_string(options.random_prefix);
  if (info.uses(Parameter::spacing)) text += " spacing=" + format_number(options.spacing);
  if (info.uses(Parameter::jitter)) text += " jitter=" + format_number(options.jitter);
  if (info.uses(Parameter::relief)) text += " relief=" + format_number(options.relief);
  if (info.uses(Parameter::clusters)) text += " clusters=" + std::to_string(options.clusters);
  return text;
}

void generate(const GeneratorOptions& options, const PointSink& sink) {
  if (const auto error = options_error(options)) throw std::invalid_argument(*error);
  switch (options.workload) {
    case Workload::uniform: return generate_uniform(options, sink);
    case Workload::gaussian: return generate_gaussian(options, sink);
    case Workload::sorted: return generate_sorted(options, sink);
    case Workload::partial: return generate_partial(options, sink);
    case Workload::grid: return generate_grid(options, sink);
    case Workload::jittered_grid: return generate_jittered_grid(options, sink);
    case Workload::fractal: return generate_fractal(options, sink);
    case Workload::lidar: return generate_lidar(options, sink);
    case Workload::survey: return generate_survey(options, sink);
    case Workload::clustered: return generate_clustered(options, sink);
    case Workload::lonlat_grid: return generate_lonlat_grid(options, sink);
    case Workload::lonlat_360: return generate_lonlat_360(options, sink);
    case Workload::lonlat_antimeridian: return generate_lonlat_antimeridian(options, sink);
    case Workload::lonlat_polar: return generate_lonlat_polar(options, sink);
  }
  throw std::invalid_argument("unknown workload");
}

std::vector<Point3> generate_points(const GeneratorOptions& options) {
  // Checked before reserve(), which would otherwise fail first with a less useful error.
  if (const auto error = options_error(options)) throw std::invalid_argument(*error);
  std::vector<Point3> points;
  points.reserve(options.point_count);
  generate(options, [&](const Point3& point) { points.push_back(point); });
  return points;
}

}  // namespace tin::datagen
