#include "tin_io/map_projection.hpp"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

#include "tin_io/errors.hpp"
#include "tin_io/number_format.hpp"

namespace tin::io {
namespace {

// GeographicLib's series is accurate to 5 nm this far from the central meridian.
constexpr double transverse_mercator_limit_m = 3900e3;

const GeographicLib::TransverseMercator& unit_scale_transverse_mercator() {
  static const GeographicLib::TransverseMercator projection(GeographicLib::Constants::WGS84_a(),
                                                             GeographicLib::Constants::WGS84_f(), 1.0);
  return projection;
}

std::string point_text(GeographicPoint point) {
  return "point (" + format_double(point.longitude_deg) + ", " + format_double(point.latitude_deg) + ")";
}

[[noreturn]] void fail(const PointSource& source, const std::string& reason) {
  throw ParseError(std::string(source.path), source.line, reason);
}

double radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

// The cosine of the angle between the ellipsoid's normals at two points: the
// normal's direction is given by the geodetic latitude and the longitude.
double cosine_between_normals(GeographicPoint a, GeographicPoint b) {
  const double la = radians(a.latitude_deg), lb = radians(b.latitude_deg);
  const double dl = radians(b.longitude_deg - a.longitude_deg);
  return std::sin(la) * std::sin(lb) + std::cos(la) * std::cos(lb) * std::cos(dl);
}

}  // namespace

std::string_view projection_name(ProjectionKind kind) {
  switch (kind) {
    case ProjectionKind::transverse_mercator: return "transverse_mercator";
    case ProjectionKind::utm: return "utm";
    case ProjectionKind::local_cartesian: return "local_cartesian";
  }
  return "transverse_mercator";
}

std::optional<ProjectionKind> projection_from_name(std::string_view name) {
  for (ProjectionKind kind : {ProjectionKind::transverse_mercator, ProjectionKind::utm, ProjectionKind::local_cartesian})
    if (projection_name(kind) == name) return kind;
  return std::nullopt;
}

std::optional<UtmZone> parse_utm_zone(std::string_view text) {
  if (text.size() < 2) return std::nullopt;
  const char hemisphere = static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
  if (hemisphere != 'N' && hemisphere != 'S') return std::nullopt;
  const std::string_view number = text.substr(0, text.size() - 1);
  UtmZone zone{0, hemisphere == 'N'};
  if (number.size() == 3 && std::toupper(static_cast<unsigned char>(number[0])) == 'U' &&
      std::toupper(static_cast<unsigned char>(number[1])) == 'P' &&
      std::toupper(static_cast<unsigned char>(number[2])) == 'S')
    return zone;
  if (number.empty() || number.size() > 2) return std::nullopt;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), zone.number);
  if (error != std::errc() || end != number.data() + number.size() || zone.number < 1 || zone.number > 60)
    return std::nullopt;
  return zone;
}

std::string format_utm_zone(UtmZone zone) {
  return (zone.number == 0 ? std::string("UPS") : std::to_string(zone.number)) + (zone.north ? "N" : "S");
}

UtmZone standard_utm_zone(double longitude_deg, double latitude_deg) {
  return {GeographicLib::UTMUPS::StandardZone(latitude_deg, wrap_longitude(longitude_deg)), latitude_deg >= 0};
}

MapProjection MapProjection::transverse_mercator(double central_meridian_deg) {
  MapProjection projection;
  projection.kind_ = ProjectionKind::transverse_mercator;
  projection.central_meridian_deg_ = wrap_longitude(central_meridian_deg);
  return projection;
}

MapProjection MapProjection::utm(UtmZone zone) {
  MapProjection projection;
  projection.kind_ = ProjectionKind::utm;
  projection.zone_ = zone;
  return projection;
}

MapProjection MapProjection::local_cartesian(GeographicPoint origin) {
  MapProjection projection;
  projection.kind_ = ProjectionKind::local_cartesian;
  projection.origin_ = origin;
  projection.tangent_plane_ = std::make_shared<const GeographicLib::LocalCartesian>(
      origin.latitude_deg, origin.longitude_deg, origin.height_m);
  return projection;
}

MapProjection MapProjection::fit(ProjectionKind kind, std::optional<UtmZone> zone, const GeographicExtent& extent) {
  switch (kind) {
    case ProjectionKind::transverse_mercator: return transverse_mercator(extent.central_longitude_deg());
    case ProjectionKind::utm:
      return utm(zone ? *zone : standard_utm_zone(extent.central_longitude_deg(), extent.central_latitude_deg()));
    case ProjectionKind::local_cartesian:
      return local_cartesian(
          {extent.central_longitude_deg(), extent.central_latitude_deg(), extent.central_height_m()});
  }
  return transverse_mercator(extent.central_longitude_deg());
}

ProjectedPoint MapProjection::forward(GeographicPoint point, const PointSource& source) const {
  check_geographic_point(point.longitude_deg, point.latitude_deg, point.height_m, source);
  // Wrapped first, so that 190 and -170 are the same double for GeographicLib.
  const double longitude = wrap_longitude(point.longitude_deg);
  ProjectedPoint result;
  result.height_m = point.height_m;
  switch (kind_) {
    case ProjectionKind::transverse_mercator: {
      double gamma = 0;
      unit_scale_transverse_mercator().Forward(central_meridian_deg_, point.latitude_deg, longitude,
                                               result.easting_m, result.northing_m, gamma, result.scale);
      if (!(std::abs(result.easting_m) <= transverse_mercator_limit_m))
        fail(source, point_text(point) + " is " + format_double(std::round(std::abs(result.easting_m) / 100) / 10) +
                         " km from the central meridian " + format_double(central_meridian_deg_) +
                         "; transverse Mercator is accurate only within 3900 km");
      return result;
    }
    case ProjectionKind::utm: {
      int zone = 0;
      bool north = true;
      double gamma = 0;
      try {
        GeographicLib::UTMUPS::Forward(point.latitude_deg, longitude, zone, north, result.easting_m,
                                       result.northing_m, gamma, result.scale, zone_.number);
      } catch (const GeographicLib::GeographicErr&) {
        fail(source, point_text(point) + " is outside the range of UTM zone " + format_utm_zone(zone_));
      }
      if (north != zone_.north) {
        if (zone_.number == 0)
          fail(source, point_text(point) + " is on the other side of the equator from UPS zone " +
                           format_utm_zone(zone_));
        result.northing_m += zone_.north ? -GeographicLib::UTMUPS::UTMShift() : GeographicLib::UTMUPS::UTMShift();
      }
      return result;
    }
    case ProjectionKind::local_cartesian: {
      const double cosine = cosine_between_normals(origin_, {longitude, point.latitude_deg, 0});
      if (!(cosine > 0))
        fail(source, point_text(point) + " is 90 degrees or more from the origin of the local tangent plane");
      double up = 0;
      tangent_plane_->Forward(point.latitude_deg, longitude, point.height_m, result.easting_m, result.northing_m, up);
      result.scale = cosine;
      return result;
    }
  }
  return result;
}

GeographicPoint MapProjection::reverse(double easting_m, double northing_m, double height_m,
                                       const PointSource& source) const {
  GeographicPoint result;
  result.height_m = height_m;
  switch (kind_) {
    case ProjectionKind::transverse_mercator:
      unit_scale_transverse_mercator().Reverse(central_meridian_deg_, easting_m, northing_m, result.latitude_deg,
                                               result.longitude_deg);
      return result;
    case ProjectionKind::utm: {
      double gamma = 0, scale = 0;
      try {
        GeographicLib::UTMUPS::Reverse(zone_.number, zone_.north, easting_m, northing_m, result.latitude_deg,
                                       result.longitude_deg, gamma, scale);
      } catch (const GeographicLib::GeographicErr&) {
        fail(source, "(" + format_double(easting_m) + ", " + format_double(northing_m) +
                         ") is outside the range of UTM zone " + format_utm_zone(zone_));
      }
      return result;
    }
    case ProjectionKind::local_cartesian: {
      // The plane keeps east and north but not up; find the up that puts the
      // point at the given height. d(height)/d(up) is the cosine between the
      // normals, close to 1, so each step gains many digits.
      double up = height_m - origin_.height_m, height = 0;
      for (int step = 0; step < 8; ++step) {
        tangent_plane_->Reverse(easting_m, northing_m, up, result.latitude_deg, result.longitude_deg, height);
        const double error = height_m - height;
        if (std::abs(error) <= 1e-10 * (1 + std::abs(height_m))) break;
        up += error;
      }
      return result;
    }
  }
  return result;
}

std::string MapProjection::description() const {
  switch (kind_) {
    case ProjectionKind::transverse_mercator:
      return "transverse Mercator, central meridian " + format_double(central_meridian_deg_) + " deg (WGS84, k0 = 1)";
    case ProjectionKind::utm:
      if (zone_.number == 0) return std::string("UPS ") + (zone_.north ? "north" : "south") + " (WGS84)";
      return "UTM zone " + format_utm_zone(zone_) + " (WGS84)";
    case ProjectionKind::local_cartesian:
      return "local tangent plane at (" + format_double(origin_.longitude_deg) + ", " +
             format_double(origin_.latitude_deg) + "), height " + format_double(origin_.height_m) + " m (WGS84)";
  }
  return {};
}

}  // namespace tin::io
