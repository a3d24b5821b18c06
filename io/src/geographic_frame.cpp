#include "tin_io/geographic_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tin_io/errors.hpp"
#include "tin_io/number_format.hpp"

namespace tin::io {
namespace {

constexpr CoordinateSpace all_spaces[] = {CoordinateSpace::original, CoordinateSpace::projected,
                                          CoordinateSpace::normalized};

void check_finite_plane_point(FramePoint point, const PointSource& source) {
  const char* const names[] = {"x coordinate", "y coordinate", "elevation"};
  const double values[] = {point.x, point.y, point.z};
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(values[axis]))
      throw ParseError(std::string(source.path), source.line,
                       std::string(names[axis]) + " " + format_double(values[axis]) + " is not finite");
}

}  // namespace

std::string_view coordinate_space_name(CoordinateSpace space) {
  switch (space) {
    case CoordinateSpace::original: return "original";
    case CoordinateSpace::projected: return "projected";
    case CoordinateSpace::normalized: return "normalized";
  }
  return "original";
}

std::optional<CoordinateSpace> coordinate_space_from_name(std::string_view name) {
  for (CoordinateSpace space : all_spaces)
    if (coordinate_space_name(space) == name) return space;
  return std::nullopt;
}

double ScaleRange::max_distortion() const { return std::max(std::abs(minimum - 1), std::abs(maximum - 1)); }

CoordinateFrame::CoordinateFrame(std::optional<MapProjection> projection, std::optional<UnitSquare> unit_square,
                                 ScaleRange scale)
    : projection_(std::move(projection)), unit_square_(unit_square), scale_(scale) {}

CoordinateSpace CoordinateFrame::working_space() const {
  return normalized() ? CoordinateSpace::normalized : CoordinateSpace::projected;
}

FittedFrame CoordinateFrame::fit(const FrameRequest& request, const PointTable& points, const std::string& path) {
  if (points.empty()) throw ParseError(path, 0, "no points to fit a coordinate frame to");
  FittedFrame fitted;
  CoordinateFrame& frame = fitted.frame;
  FrameCoordinates& working = fitted.working;
  const std::size_t n = points.size();
  if (request.geographic) {
    const GeographicExtent extent = geographic_extent(points, path);
    frame.projection_ = MapProjection::fit(request.projection, request.utm_zone, extent);
    working.x.resize(n), working.y.resize(n), working.z.resize(n);
    frame.scale_ = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < n; ++i) {
      const ProjectedPoint p =
          frame.projection_->forward({points.x[i], points.y[i], points.z[i]}, {path, points.source_line[i]});
      working.x[i] = p.easting_m, working.y[i] = p.northing_m, working.z[i] = p.height_m;
      frame.scale_.minimum = std::min(frame.scale_.minimum, p.scale);
      frame.scale_.maximum = std::max(frame.scale_.maximum, p.scale);
    }
    // The tangent plane keeps lengths across the direction to its origin.
    if (frame.projection_->kind() == ProjectionKind::local_cartesian) frame.scale_.maximum = 1;
  } else {
    for (std::size_t i = 0; i < n; ++i)
      check_finite_plane_point({points.x[i], points.y[i], points.z[i]}, {path, points.source_line[i]});
    working.x = points.x, working.y = points.y, working.z = points.z;
  }
  if (request.geographic || request.normalize) {
    frame.unit_square_ = UnitSquare::fit(working.x, working.y);
    for (std::size_t i = 0; i < n; ++i) {
      const PlanePoint p = frame.unit_square_->forward({working.x[i], working.y[i]});
      working.x[i] = p.x, working.y[i] = p.y;
    }
  }
  return fitted;
}

FramePoint CoordinateFrame::forward(FramePoint original, CoordinateSpace to, const PointSource& source) const {
  if (to == CoordinateSpace::original) return original;
  FramePoint point = original;
  if (projection_) {
    const ProjectedPoint p = projection_->forward({original.x, original.y, original.z}, source);
    point = {p.easting_m, p.northing_m, p.height_m};
  } else {
    check_finite_plane_point(original, source);
  }
  if (to == CoordinateSpace::normalized && unit_square_) {
    const PlanePoint p = unit_square_->forward({point.x, point.y});
    point.x = p.x, point.y = p.y;
  }
  return point;
}

FramePoint CoordinateFrame::reverse(FramePoint point, CoordinateSpace from, const PointSource& source) const {
  if (from == CoordinateSpace::original) return point;
  if (from == CoordinateSpace::normalized && unit_square_) {
    const PlanePoint p = unit_square_->reverse({point.x, point.y});
    point.x = p.x, point.y = p.y;
  }
  if (projection_) {
    const GeographicPoint g = projection_->reverse(point.x, point.y, point.z, source);
    point = {g.longitude_deg, g.latitude_deg, g.height_m};
  }
  return point;
}

FrameCoordinates CoordinateFrame::forward(const PointTable& points, const std::string& path,
                                          CoordinateSpace to) const {
  FrameCoordinates result;
  result.x.resize(points.size()), result.y.resize(points.size()), result.z.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FramePoint p = forward({points.x[i], points.y[i], points.z[i]}, to, {path, points.source_line[i]});
    result.x[i] = p.x, result.y[i] = p.y, result.z[i] = p.z;
  }
  return result;
}

FrameCoordinates CoordinateFrame::reverse(const FrameCoordinates& points, CoordinateSpace from) const {
  FrameCoordinates result;
  result.x.resize(points.size()), result.y.resize(points.size()), result.z.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FramePoint p = reverse({points.x[i], points.y[i], points.z[i]}, from, {"point", i + 1});
    result.x[i] = p.x, result.y[i] = p.y, result.z[i] = p.z;
  }
  return result;
}

std::string CoordinateFrame::description() const {
  std::string text = projection_ ? projection_->description() : "projected input";
  if (projection_) {
    char scale[160];
    std::snprintf(scale, sizeof scale, "; point scale %.7f to %.7f over the data (max distortion %.1f ppm)",
                  scale_.minimum, scale_.maximum, scale_.max_distortion() * 1e6);
    text += scale;
  }
  if (unit_square_) {
    text += "; unit square side 2^" + std::to_string(-unit_square_->scale_exponent()) + (projection_ ? " m" : "") +
            " from (" + format_double(unit_square_->origin_x()) + ", " + format_double(unit_square_->origin_y()) + ")";
  }
  return text;
}

}  // namespace tin::io
