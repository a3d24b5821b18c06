// Checking geographic points and finding the region they cover, which is what
// a projection centred on the data is fitted to.
//
// Axis order: x is the WGS84 longitude in degrees (east positive), y the
// latitude in degrees (north positive), z the height in metres. Longitudes
// may be written in any convention within [-540, 540]: -180..180, 0..360, or
// a region crossing the antimeridian written as 175..180 followed by
// -180..-175. They are reduced to [-180, 180) by wrap_longitude, exactly.
//
// Errors are ParseError naming the point's source (PATH:LINE, LINE being the
// table's source_line), with what() one of:
//   PATH:LINE: longitude nan is not finite          (also inf, -inf; the same for latitude)
//   PATH:LINE: elevation inf is not finite
//   PATH:LINE: latitude 91.5 is outside [-90, 90]
//   PATH:LINE: longitude 600 is outside [-540, 540]
//   PATH: no points to fit a coordinate frame to
// Numbers in messages are in the shortest form that reads back to the value.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "tin_io/point_table.hpp"

namespace tin::io {

// Where a point came from, for messages: the file (or stream name) and its
// 1-based line; line 0 when there is none (then messages are "PATH: REASON").
// A view: it lives as long as the call it is passed to.
struct PointSource {
  std::string_view path;
  std::uint64_t line = 0;
};

// The longitude reduced to [-180, 180). Exact (std::remainder is): 190 and
// -170 give the same double, and 180 becomes -180.
double wrap_longitude(double longitude_deg);

// Throws the ParseError listed above when the point is not a valid WGS84
// position (non-finite coordinate or elevation, latitude beyond the poles,
// longitude beyond [-540, 540]).
void check_geographic_point(double longitude_deg, double latitude_deg, double height_m, const PointSource& source);

// The smallest region that covers the points: the shortest arc of longitude
// (so data across the antimeridian gives a narrow arc, not one that goes the
// long way round) and the latitude and height ranges.
struct GeographicExtent {
  double west_deg = 0;    // Start of the arc, in [-180, 180).
  double width_deg = 0;   // Length of the arc eastwards from west_deg, in [0, 360).
  double south_deg = 0;
  double north_deg = 0;
  double lowest_m = 0;
  double highest_m = 0;

  // The middle of the arc, in [-180, 180); the middle of the latitude and
  // height ranges.
  double central_longitude_deg() const;
  double central_latitude_deg() const { return south_deg + (north_deg - south_deg) / 2; }
  double central_height_m() const { return lowest_m + (highest_m - lowest_m) / 2; }
};

// Checks every point (check_geographic_point, in table order, so the first bad
// line is the one named) and returns their extent. Linear time: the arc is
// found from the largest empty gap between 0.1-degree longitude buckets, which
// is exact whenever that gap is at least 0.1 degrees; when it is not, the data
// surround the pole (or the globe) and the arc is nearly 360 degrees, so its
// exact start does not matter for the projections that accept such data.
GeographicExtent geographic_extent(const PointTable& points, const std::string& path);

}  // namespace tin::io
