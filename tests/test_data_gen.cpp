// The workload generators: exact counts, determinism, and the distribution
// and order each workload promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tin_datagen/generators.hpp"

namespace tin::datagen {

// Shows workload parameters by name in test output (found by ADL, so it lives
// in the workload's namespace).
void PrintTo(Workload workload, std::ostream* out) { *out << workload_info(workload).name; }

namespace {

GeneratorOptions options_for(Workload workload, std::uint64_t point_count, std::uint64_t seed = 1) {
  GeneratorOptions options;
  options.workload = workload;
  options.point_count = point_count;
  options.seed = seed;
  options.random_prefix = point_count / 2;
  return options;
}

std::vector<double> xs_of(const std::vector<Point3>& points) {
  std::vector<double> xs;
  for (const Point3& p : points) xs.push_back(p.x);
  return xs;
}

std::vector<double> ys_of(const std::vector<Point3>& points) {
  std::vector<double> ys;
  for (const Point3& p : points) ys.push_back(p.y);
  return ys;
}

double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double variance_of(const std::vector<double>& values) {
  const double mean = mean_of(values);
  double sum = 0.0;
  for (const double v : values) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(values.size());
}

bool non_decreasing(const std::vector<double>& values) { return std::is_sorted(values.begin(), values.end()); }

std::size_t distinct_positions(const std::vector<Point3>& points) {
  std::set<std::pair<double, double>> positions;
  for (const Point3& p : points) positions.emplace(p.x, p.y);
  return positions.size();
}

// Mean 1/2 and variance 1/12 within four standard errors, every value in [0, 1),
// and the empirical distribution within the 0.1% Kolmogorov-Smirnov bound.
void expect_standard_uniform(std::vector<double> values) {
  const double n = static_cast<double>(values.size());
  EXPECT_NEAR(mean_of(values), 0.5, 4.0 * std::sqrt(1.0 / 12.0 / n));
  // Var of the sample variance is (mu4 - sigma^4) / n = (1/80 - 1/144) / n.
  EXPECT_NEAR(variance_of(values), 1.0 / 12.0, 4.0 * std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / n));
  std::sort(values.begin(), values.end());
  EXPECT_GE(values.front(), 0.0);
  EXPECT_LT(values.back(), 1.0);
  double largest_gap = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    largest_gap = std::max({largest_gap, std::fabs(static_cast<double>(i + 1) / n - values[i]),
                            std::fabs(static_cast<double>(i) / n - values[i])});
  }
  EXPECT_LT(largest_gap, 1.95 / std::sqrt(n));
}

// --- Every workload -------------------------------------------------------

class EveryWorkload : public testing::TestWithParam<Workload> {};

INSTANTIATE_TEST_SUITE_P(DataGen, EveryWorkload,
                         testing::Values(Workload::uniform, Workload::gaussian, Workload::sorted, Workload::partial,
                                         Workload::grid, Workload::jittered_grid, Workload::fractal, Workload::lidar,
                                         Workload::survey, Workload::clustered, Workload::lonlat_grid,
                                         Workload::lonlat_360, Workload::lonlat_antimeridian, Workload::lonlat_polar),
                         [](const testing::TestParamInfo<Workload>& info) {
                           std::string name(workload_info(info.param).name);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST_P(EveryWorkload, ProducesExactlyNFinitePoints) {
  for (const std::uint64_t n : {0u, 1u, 2u, 3u, 7u, 100u, 4999u}) {
    const std::vector<Point3> points = generate_points(options_for(GetParam(), n));
    ASSERT_EQ(points.size(), n);
    for (const Point3& p : points) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << "n = " << n;
    }
  }
}

TEST_P(EveryWorkload, SameSeedGivesIdenticalPoints) {
  const std::vector<Point3> first = generate_points(options_for(GetParam(), 3000, 42));
  const std::vector<Point3> second = generate_points(options_for(GetParam(), 3000, 42));
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    // Bit patterns, so that even -0 and 0 count as different.
    ASSERT_EQ(std::bit_cast<std::uint64_t>(first[i].x), std::bit_cast<std::uint64_t>(second[i].x));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(first[i].y), std::bit_cast<std::uint64_t>(second[i].y));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(first[i].z), std::bit_cast<std::uint64_t>(second[i].z));
  }
}

TEST_P(EveryWorkload, DifferentSeedsGiveDifferentPoints) {
  // For the grid only the terrain (z) can change with the seed.
  EXPECT_NE(generate_points(options_for(GetParam(), 1000, 1)), generate_points(options_for(GetParam(), 1000, 2)));
}

TEST_P(EveryWorkload, StreamingGivesTheCollectedPoints) {
  std::vector<Point3> streamed;
  generate(options_for(GetParam(), 500), [&](const Point3& p) { streamed.push_back(p); });
  EXPECT_EQ(streamed, generate_points(options_for(GetParam(), 500)));
}

TEST_P(EveryWorkload, HasNoDuplicatePositions) {
  const std::vector<Point3> points = generate_points(options_for(GetParam(), 20000));
  EXPECT_EQ(distinct_positions(points), points.size());
}

TEST_P(EveryWorkload, ElevationIsZeroExactlyForThePaperWorkloads) {
  const bool terrain = workload_info(GetParam()).uses(Parameter::relief);
  const std::vector<Point3> points = generate_points(options_for(GetParam(), 2000));
  const auto [lowest, highest] = std::minmax_element(
      points.begin(), points.end(), [](const Point3& a, const Point3& b) { return a.z < b.z; });
  if (terrain) {
    EXPECT_LT(lowest->z, highest->z);
  } else {
    EXPECT_EQ(lowest->z, 0.0);
    EXPECT_EQ(highest->z, 0.0);
  }
}

// The generators are frozen: experiments cite workloads by seed, so a change
// to any generated bit must be deliberate. Update these digests only when a
// workload is meant to change (and say so in the commit).
std::uint64_t digest(const std::vector<Point3>& points) {
  std::uint64_t hash = 0xcbf29ce484222325u;  // FNV-1a over the coordinates' bit patterns.
  for (const Point3& p : points) {
    for (const double coordinate : {p.x, p.y, p.z}) {
      std::uint64_t bits = std::bit_cast<std::uint64_t>(coordinate);
      for (int byte = 0; byte < 8; ++byte, bits >>= 8) hash = (hash ^ (bits & 0xff)) * 0x100000001b3u;
    }
  }
  return hash;
}

TEST(DataGen, WorkloadsAreFrozen) {
  const std::pair<Workload, std::uint64_t> expected[] = {
      {Workload::uniform, 11222725621544116710u},
      {Workload::gaussian, 13474222343187802847u},
      {Workload::sorted, 16354830490529340491u},
      {Workload::partial, 16508607459536179432u},
      {Workload::grid, 17988601012819373766u},
      {Workload::jittered_grid, 1771931436426043201u},
      {Workload::fractal, 6243156469590181785u},
      {Workload::lidar, 8706396809613841972u},
      {Workload::survey, 1584893633255583837u},
      {Workload::clustered, 10732373375844637744u},
      {Workload::lonlat_grid, 13755169931135685446u},
      {Workload::lonlat_360, 14977389374432079765u},
      {Workload::lonlat_antimeridian, 8900739511150116598u},
      {Workload::lonlat_polar, 6316019451003857194u},
  };
  for (const auto& [workload, expected_digest] : expected) {
    EXPECT_EQ(digest(generate_points(options_for(workload, 1000, 2024))), expected_digest)
        << workload_info(workload).name;
  }
}

// --- The paper's workloads --------------------------------------------------

TEST(DataGen, UniformCoversTheUnitSquareEvenly) {
  const std::vector<Point3> points = generate_points(options_for(Workload::uniform, 100000));
  expect_standard_uniform(xs_of(points));
  expect_standard_uniform(ys_of(points));
  // x and y independent: their correlation has standard error 1/sqrt(n).
  const double mx = mean_of(xs_of(points)), my = mean_of(ys_of(points));
  double covariance = 0.0;
  for (const Point3& p : points) covariance += (p.x - mx) * (p.y - my);
  covariance /= static_cast<double>(points.size());
  EXPECT_NEAR(covariance * 12.0, 0.0, 4.0 / std::sqrt(100000.0));
}

TEST(DataGen, GaussianHasCentreHalfAndDeviationPointTwo) {
  constexpr double n = 100000;
  const std::vector<Point3> points = generate_points(options_for(Workload::gaussian, 100000));
  for (const std::vector<double>& values : {xs_of(points), ys_of(points)}) {
    EXPECT_NEAR(mean_of(values), 0.5, 4.0 * 0.2 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(variance_of(values)), 0.2, 4.0 * 0.2 / std::sqrt(2.0 * n));
    // The shape, not only the moments: P(|X - 0.5| < 0.2) = 0.682689.
    const double within = static_cast<double>(std::count_if(values.begin(), values.end(), [](double v) {
                            return std::fabs(v - 0.5) < 0.2;
                          })) / n;
    EXPECT_NEAR(within, 0.682689, 4.0 * std::sqrt(0.682689 * 0.317311 / n));
  }
}

TEST(DataGen, SortedIsUniformInIncreasingX) {
  const std::vector<Point3> points = generate_points(options_for(Workload::sorted, 100000));
  EXPECT_TRUE(non_decreasing(xs_of(points)));
  expect_standard_uniform(xs_of(points));
  expect_standard_uniform(ys_of(points));
}

TEST(DataGen, PartialIsRandomForThePrefixThenIncreasingX) {
  // The paper's setting: 6400 points, of which the first p are random.
  for (const std::uint64_t prefix : {100u, 1600u, 3200u, 6300u}) {
    GeneratorOptions options = options_for(Workload::partial, 6400);
    options.random_prefix = prefix;
    const std::vector<double> xs = xs_of(generate_points(options));
    ASSERT_EQ(xs.size(), 6400u);
    const std::vector<double> head(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(prefix));
    const std::vector<double> tail(xs.begin() + static_cast<std::ptrdiff_t>(prefix), xs.end());
    EXPECT_FALSE(non_decreasing(head)) << "p = " << prefix;
    EXPECT_TRUE(non_decreasing(tail)) << "p = " << prefix;
    // The tail spans the whole square, not just what the prefix left over.
    EXPECT_LT(tail.front(), 0.05);
    EXPECT_GT(tail.back(), 0.95);
  }
}

TEST(DataGen, PartialSharesItsStreamsWithUniformAndSorted) {
  GeneratorOptions partial = options_for(Workload::partial, 5000, 9);
  const std::vector<Point3> uniform = generate_points(options_for(Workload::uniform, 5000, 9));
  const std::vector<Point3> sorted = generate_points(options_for(Workload::sorted, 5000, 9));

  partial.random_prefix = 5000;
  EXPECT_EQ(generate_points(partial), uniform);
  partial.random_prefix = 0;
  EXPECT_EQ(generate_points(partial), sorted);

  partial.random_prefix = 1234;
  const std::vector<Point3> mixed = generate_points(partial);
  EXPECT_TRUE(std::equal(mixed.begin(), mixed.begin() + 1234, uniform.begin()));
}

TEST(DataGen, PartialDistributionIsUniform) {
  GeneratorOptions options = options_for(Workload::partial, 100000);
  options.random_prefix = 30000;
  const std::vector<Point3> points = generate_points(options);
  expect_standard_uniform(xs_of(points));
  expect_standard_uniform(ys_of(points));
}

// --- Grids -----------------------------------------------------------------

TEST(DataGen, GridShapeHasCeilSqrtColumns) {
  const auto shape = [](std::uint64_t n) {
    const GridShape s = grid_shape_for(n);
    return std::pair{s.columns, s.rows};
  };
  EXPECT_EQ(shape(0), (std::pair<std::uint64_t, std::uint64_t>{0, 0}));
  EXPECT_EQ(shape(1), (std::pair<std::uint64_t, std::uint64_t>{1, 1}));
  EXPECT_EQ(shape(2), (std::pair<std::uint64_t, std::uint64_t>{2, 1}));
  EXPECT_EQ(shape(5), (std::pair<std::uint64_t, std::uint64_t>{3, 2}));
  EXPECT_EQ(shape(1024), (std::pair<std::uint64_t, std::uint64_t>{32, 32}));
  EXPECT_EQ(shape(1025), (std::pair<std::uint64_t, std::uint64_t>{33, 32}));
  EXPECT_EQ(shape(10000000), (std::pair<std::uint64_t, std::uint64_t>{3163, 3162}));
  EXPECT_EQ(shape(std::uint64_t{1} << 52), (std::pair<std::uint64_t, std::uint64_t>{1u << 26, 1u << 26}));
  EXPECT_EQ(grid_shape_for((std::uint64_t{1} << 52) + 1).columns, (1u << 26) + 1);
}

TEST(DataGen, GridPointsAreTheLatticeInRowMajorOrder) {
  for (const std::uint64_t n : {1u, 2u, 1000u, 1024u, 1025u, 20001u}) {
    for (const double spacing : {1.0, 2.5, 0.1}) {
      GeneratorOptions options = options_for(Workload::grid, n);
      options.spacing = spacing;
      const std::vector<Point3> points = generate_points(options);
      ASSERT_EQ(points.size(), n);
      const GridShape shape = grid_shape_for(n);
      for (std::uint64_t k = 0; k < n; ++k) {
        const double column = static_cast<double>(k % shape.columns);
        const double row = static_cast<double>(k / shape.columns);
        ASSERT_EQ(points[k].x, column * spacing) << "n = " << n << ", k = " << k;
        ASSERT_EQ(points[k].y, row * spacing) << "n = " << n << ", k = " << k;
      }
      EXPECT_EQ(distinct_positions(points), n);
    }
  }
}

TEST(DataGen, GridCoordinatesAreIntegersForUnitSpacing) {
  for (const Point3& p : generate_points(options_for(Workload::grid, 5000))) {
    ASSERT_EQ(p.x, std::floor(p.x));
    ASSERT_EQ(p.y, std::floor(p.y));
  }
}

TEST(DataGen, JitteredGridStaysNearItsNodesWithoutDuplicates) {
  GeneratorOptions options = options_for(Workload::jittered_grid, 40000);
  options.spacing = 2.0;
  options.jitter = 0.45;
  const std::vector<Point3> points = generate_points(options);
  const GridShape shape = grid_shape_for(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double node_x = static_cast<double>(k % shape.columns) * options.spacing;
    const double node_y = static_cast<double>(k / shape.columns) * options.spacing;
    ASSERT_LE(std::fabs(points[k].x - node_x), options.jitter * options.spacing);
    ASSERT_LE(std::fabs(points[k].y - node_y), options.jitter * options.spacing);
  }
  EXPECT_EQ(distinct_positions(points), points.size());
  // Really jittered: not on the lattice.
  EXPECT_NE(points[1].x, options.spacing);
}

TEST(DataGen, JitteredGridWithoutJitterIsTheGrid) {
  GeneratorOptions jittered = options_for(Workload::jittered_grid, 3000, 5);
  jittered.jitter = 0.0;
  EXPECT_EQ(generate_points(jittered), generate_points(options_for(Workload::grid, 3000, 5)));
}

// --- Terrain ---------------------------------------------------------------

TEST(DataGen, ReliefScalesTheElevation) {
  for (const Workload workload : {Workload::grid, Workload::fractal, Workload::lidar, Workload::survey}) {
    GeneratorOptions flat = options_for(workload, 2000);
    flat.relief = 0.0;
    for (const Point3& p : generate_points(flat)) ASSERT_EQ(p.z, 0.0);

    GeneratorOptions base = options_for(workload, 2000);
    GeneratorOptions doubled = base;
    doubled.relief = 2.0 * base.relief;
    const std::vector<Point3> a = generate_points(base);
    const std::vector<Point3> b = generate_points(doubled);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].x, b[i].x);
      ASSERT_EQ(b[i].z, 2.0 * a[i].z);  // Scaling by 2 is exact.
    }
  }
}

TEST(DataGen, TerrainIsSmooth) {
  // Neighbouring grid nodes differ by a small fraction of the elevation range:
  // a surface, not noise (independent heights would differ by a third of it on average).
  const std::vector<Point3> points = generate_points(options_for(Workload::grid, 250000));
  const GridShape shape = grid_shape_for(points.size());
  const auto [lowest, highest] = std::minmax_element(
      points.begin(), points.end(), [](const Point3& a, const Point3& b) { return a.z < b.z; });
  const double range = highest->z - lowest->z;
  double step_sum = 0.0;
  double largest_step = 0.0;
  std::size_t steps = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (k % shape.columns == 0) continue;  // First node of a row: no left neighbour.
    const double step = std::fabs(points[k].z - points[k - 1].z);
    step_sum += step;
    largest_step = std::max(largest_step, step);
    ++steps;
  }
  EXPECT_LT(step_sum / static_cast<double>(steps), 0.02 * range);
  EXPECT_LT(largest_step, 0.1 * range);
}

TEST(DataGen, SurveyAndLidarStayInTheUnitSquare) {
  for (const Point3& p : generate_points(options_for(Workload::survey, 50000))) {
    ASSERT_TRUE(p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.0);
  }
  // The lidar's last line is partial and its coverage in y only about 1.
  for (const Point3& p : generate_points(options_for(Workload::lidar, 50000))) {
    ASSERT_TRUE(p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.1);
  }
}

TEST(DataGen, LidarScansParallelLinesWithGaps) {
  const std::vector<Point3> points = generate_points(options_for(Workload::lidar, 100000));
  std::vector<double> steps;
  for (std::size_t i = 1; i < points.size(); ++i) steps.push_back(std::fabs(points[i].x - points[i - 1].x));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double sample_spacing = steps[steps.size() / 2];  // The median step along a line.
  const double line_spacing = 4.0 * sample_spacing;

  // Consecutive points stay on one line (y within the small across-line
  // jitter) except where a line ends; along a line, a step of several sample
  // spacings is a dropout gap.
  std::size_t line_changes = 0;
  std::size_t gaps = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double dy = std::fabs(points[i].y - points[i - 1].y);
    if (dy > 0.5 * line_spacing) {
      ++line_changes;
      EXPECT_LT(dy, 1.5 * line_spacing);  // Lines are scanned one after the other.
    } else {
      EXPECT_LT(dy, 0.11 * line_spacing);
      if (std::fabs(points[i].x - points[i - 1].x) > 5.0 * sample_spacing) ++gaps;
    }
  }
  // About 163 lines of 652 samples for this n, and a gap every few hundred samples.
  EXPECT_GT(line_changes, 140u);
  EXPECT_LT(line_changes, 190u);
  EXPECT_GT(gaps, 100u);
}

TEST(DataGen, ClusteredUsesTheRequestedClusterCount) {
  GeneratorOptions options = options_for(Workload::clustered, 20000);
  options.clusters = 1;
  // One cluster: sd in [0.01, 0.05) around one centre in [0.1, 0.9)^2.
  const std::vector<Point3> points = generate_points(options);
  const double sd = std::sqrt(variance_of(xs_of(points)));
  EXPECT_GT(sd, 0.009);
  EXPECT_LT(sd, 0.051);
  options.clusters = 500;
  EXPECT_EQ(generate_points(options).size(), 20000u);
}

// --- Options, catalogue, descriptions ---------------------------------------

TEST(DataGen, InvalidOptionsAreRefused) {
  const auto refused = [](GeneratorOptions options) {
    EXPECT_TRUE(options_error(options).has_value());
    EXPECT_THROW(generate_points(options), std::invalid_argument);
  };
  GeneratorOptions options = options_for(Workload::partial, 100);
  options.random_prefix = 101;
  refused(options);

  options = options_for(Workload::grid, 100);
  options.spacing = 0.0;
  refused(options);
  options.spacing = std::nan("");
  refused(options);

  options = options_for(Workload::jittered_grid, 100);
  options.jitter = 0.5;
  refused(options);
  options.jitter = -0.1;
  refused(options);

  options = options_for(Workload::fractal, 100);
  options.relief = -1.0;
  refused(options);

  options = options_for(Workload::clustered, 100);
  options.clusters = 0;
  refused(options);

  refused(options_for(Workload::uniform, max_point_count + 1));

  // Parameters a workload does not read are not checked.
  options = options_for(Workload::uniform, 100);
  options.random_prefix = 1000;
  options.jitter = 7.0;
  EXPECT_FALSE(options_error(options).has_value());
}

// Each lon/lat lattice stays in its region, written in its convention.
TEST(DataGen, LonLatWorkloadsKeepTheirRegionsAndConventions) {
  struct Region {
    Workload workload;
    double west, east, south, north;  // Longitudes as written.
  };
  const Region regions[] = {{Workload::lonlat_grid, 12, 18, 44, 50},
                            {Workload::lonlat_360, 200, 206, 18, 24},
                            {Workload::lonlat_antimeridian, -180, 180, -20, -12},
                            {Workload::lonlat_polar, -180, 180, 84, 89.5}};
  for (const Region& region : regions) {
    std::size_t west_of_antimeridian = 0;
    for (const Point3& p : generate_points(options_for(region.workload, 2500))) {
      ASSERT_GE(p.x, region.west);
      ASSERT_LT(p.x, region.east);
      ASSERT_GE(p.y, region.south);
      ASSERT_LT(p.y, region.north);
      ASSERT_LT(std::fabs(p.z), 0.1 * 30e3);  // relief 0.1 of 30 km.
      if (region.workload == Workload::lonlat_antimeridian) {
        ASSERT_TRUE(p.x >= 175 || p.x < -175) << p.x;
        west_of_antimeridian += p.x >= 175;
      }
    }
    if (region.workload == Workload::lonlat_antimeridian) {
      EXPECT_EQ(west_of_antimeridian, 2500u / 2);
    }
  }
}

TEST(DataGen, CatalogueNamesEveryWorkloadOnce) {
  const std::vector<std::string> expected = {"uniform", "gaussian", "sorted", "partial", "grid", "jittered-grid",
                                             "fractal", "lidar",    "survey", "clustered",
                                             "lonlat-grid", "lonlat-360", "lonlat-antimeridian", "lonlat-polar"};
  std::vector<std::string> names;
  for (const WorkloadInfo& info : workload_catalog()) {
    names.emplace_back(info.name);
    EXPECT_FALSE(info.description.empty());
    EXPECT_EQ(workload_from_name(info.name), info.workload);
    EXPECT_EQ(&workload_info(info.workload), &info);
  }
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(workload_from_name("Uniform").has_value());
  EXPECT_FALSE(workload_from_name("").has_value());
}

TEST(DataGen, DescriptionNamesEveryOptionTheWorkloadReads) {
  GeneratorOptions options = options_for(Workload::partial, 6400, 3);
  options.random_prefix = 1600;
  EXPECT_EQ(describe(options), "partial n=6400 seed=3 random-prefix=1600");
  EXPECT_EQ(describe(options_for(Workload::uniform, 10)), "uniform n=10 seed=1");
  options = options_for(Workload::jittered_grid, 4, 18446744073709551615u);
  options.spacing = 2.5;
  EXPECT_EQ(describe(options), "jittered-grid n=4 seed=18446744073709551615 spacing=2.5 jitter=0.1 relief=0.1");
  EXPECT_EQ(describe(options_for(Workload::clustered, 4)), "clustered n=4 seed=1 relief=0.1 clusters=16");
}

}  // namespace
}  // namespace tin::datagen
