#include "tin_io/geographic_extent.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "tin_io/errors.hpp"
#include "tin_io/number_format.hpp"

namespace tin::io {
namespace {

[[noreturn]] void fail(const PointSource& source, const std::string& reason) {
  throw ParseError(std::string(source.path), source.line, reason);
}

void check_finite(double value, const char* name, const PointSource& source) {
  if (!std::isfinite(value)) fail(source, std::string(name) + " " + format_double(value) + " is not finite");
}

// Buckets of a tenth of a degree: small enough that a real gap between data
// regions is always seen, few enough to stay in cache.
constexpr int bucket_count = 3600;
constexpr double buckets_per_degree = bucket_count / 360.0;

struct Bucket {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  bool empty() const { return low > high; }
};

}  // namespace

double wrap_longitude(double longitude_deg) {
  const double wrapped = std::remainder(longitude_deg, 360.0);
  return wrapped >= 180.0 ? wrapped - 360.0 : wrapped;
}

void check_geographic_point(double longitude_deg, double latitude_deg, double height_m, const PointSource& source) {
  check_finite(longitude_deg, "longitude", source);
  check_finite(latitude_deg, "latitude", source);
  check_finite(height_m, "elevation", source);
  if (!(latitude_deg >= -90.0 && latitude_deg <= 90.0))
    fail(source, "latitude " + format_double(latitude_deg) + " is outside [-90, 90]");
  if (!(longitude_deg >= -540.0 && longitude_deg <= 540.0))
    fail(source, "longitude " + format_double(longitude_deg) + " is outside [-540, 540]");
}

double GeographicExtent::central_longitude_deg() const { return wrap_longitude(west_deg + width_deg / 2); }

GeographicExtent geographic_extent(const PointTable& points, const std::string& path) {
  if (points.empty()) throw ParseError(path, 0, "no points to fit a coordinate frame to");
  GeographicExtent extent;
  extent.south_deg = extent.lowest_m = std::numeric_limits<double>::infinity();
  extent.north_deg = extent.highest_m = -std::numeric_limits<double>::infinity();
  std::vector<Bucket> buckets(bucket_count);
  for (std::size_t i = 0; i < points.size(); ++i) {
    check_geographic_point(points.x[i], points.y[i], points.z[i], {path, points.source_line[i]});
    const double longitude = wrap_longitude(points.x[i]);
    const int index = std::clamp(static_cast<int>(std::floor((longitude + 180.0) * buckets_per_degree)), 0,
                                 bucket_count - 1);
    Bucket& bucket = buckets[index];
    bucket.low = std::min(bucket.low, longitude);
    bucket.high = std::max(bucket.high, longitude);
    extent.south_deg = std::min(extent.south_deg, points.y[i]);
    extent.north_deg = std::max(extent.north_deg, points.y[i]);
    extent.lowest_m = std::min(extent.lowest_m, points.z[i]);
    extent.highest_m = std::max(extent.highest_m, points.z[i]);
  }
  // The arc that covers the data is the circle minus its largest empty gap:
  // it starts where that gap ends. Gaps run from one non-empty bucket's
  // highest longitude to the next non-empty bucket's lowest, round the circle.
  std::vector<int> occupied;
  for (int b = 0; b < bucket_count; ++b)
    if (!buckets[b].empty()) occupied.push_back(b);
  double largest_gap = -1;
  for (std::size_t k = 0; k < occupied.size(); ++k) {
    const Bucket& here = buckets[occupied[k]];
    const bool wraps = k + 1 == occupied.size();
    const Bucket& next = buckets[occupied[wraps ? 0 : k + 1]];
    const double gap = next.low - here.high + (wraps ? 360.0 : 0.0);
    if (gap > largest_gap) {
      largest_gap = gap;
      extent.west_deg = next.low;
    }
  }
  extent.width_deg = 360.0 - largest_gap;
  return extent;
}

}  // namespace tin::io
