// The names, descriptions and parameters of the workloads: the single table
// that the CLI's parser, --list and the file headers all read.
#include <algorithm>
#include <array>
#include <stdexcept>

#include "tin_datagen/generators.hpp"

namespace tin::datagen {
namespace {

constexpr unsigned flags(Parameter parameter) { return static_cast<unsigned>(parameter); }
constexpr unsigned terrain = flags(Parameter::relief);

constexpr std::array catalog{
    WorkloadInfo{Workload::uniform, "uniform", "uniform in the unit square [0,1)^2, z = 0 (paper)", 0},
    WorkloadInfo{Workload::gaussian, "gaussian", "normal around (0.5, 0.5) with sd 0.2, not clipped, z = 0 (paper)", 0},
    WorkloadInfo{Workload::sorted, "sorted", "uniform in [0,1)^2 emitted in increasing x, z = 0 (paper)", 0},
    WorkloadInfo{Workload::partial, "partial",
                 "first P uniform points in random order, the other n-P in increasing x, z = 0 (paper)",
                 flags(Parameter::random_prefix)},
    WorkloadInfo{Workload::grid, "grid",
                 "DEM lattice (i*h, j*h), ceil(sqrt(n)) columns, row by row, z = fractal terrain",
                 flags(Parameter::spacing) | terrain},
    WorkloadInfo{Workload::jittered_grid, "jittered-grid", "DEM lattice with each node moved by up to J*h in x and y",
                 flags(Parameter::spacing) | flags(Parameter::jitter) | terrain},
    WorkloadInfo{Workload::fractal, "fractal", "fractal (fBm value-noise) terrain at uniform random (x, y) in [0,1)^2",
                 terrain},
    WorkloadInfo{Workload::lidar, "lidar", "parallel scan lines, dense along each line, jittered, with dropout gaps",
                 terrain},
    WorkloadInfo{Workload::survey, "survey", "meandering survey traverses plus a few densely sampled breaklines",
                 terrain},
    WorkloadInfo{Workload::clustered, "clustered", "K Gaussian clusters of differing spread in the unit square",
                 flags(Parameter::clusters) | terrain},
    WorkloadInfo{Workload::lonlat_grid, "lonlat-grid",
                 "WGS84 lon/lat DEM lattice, lon [12, 18) lat [44, 50) (degrees, -180..180), z in metres", terrain},
    WorkloadInfo{Workload::lonlat_360, "lonlat-360",
                 "WGS84 lon/lat DEM lattice written 0..360: lon [200, 206) lat [18, 24), z in metres", terrain},
    WorkloadInfo{Workload::lonlat_antimeridian, "lonlat-antimeridian",
                 "WGS84 lon/lat DEM lattice across 180: lon 175..180, -180..-175, lat [-20, -12)", terrain},
    WorkloadInfo{Workload::lonlat_polar, "lonlat-polar",
                 "WGS84 lon/lat DEM lattice around the north pole: lon [-180, 180) lat [84, 89.5)", terrain},
};

}  // namespace

std::span<const WorkloadInfo> workload_catalog() { return catalog; }

const WorkloadInfo& workload_info(Workload workload) {
  const auto* found = std::find_if(catalog.begin(), catalog.end(),
                                   [&](const WorkloadInfo& info) { return info.workload == workload; });
  if (found == catalog.end()) throw std::invalid_argument("unknown workload");
  return *found;
}

std::optional<Workload> workload_from_name(std::string_view name) {
  for (const WorkloadInfo& info : catalog) {
    if (info.name == name) return info.workload;
  }
  return std::nullopt;
}

}  // namespace tin::datagen
