// The map projections of geographic input, on the WGS84 ellipsoid, through
// GeographicLib (C. F. F. Karney, "Transverse Mercator with an accuracy of a
// few nanometers", J. Geodesy 85, 475-485 (2011); "Algorithms for geodesics"
// and the LocalCartesian/Geocentric classes of GeographicLib 2.1).
//
// Axis order: forward() takes longitude, latitude (degrees) and height
// (metres) and gives easting, northing (metres) and the height unchanged;
// reverse() the other way.
//
//   transverse_mercator  Centred on a central meridian, scale 1 on it (k0 = 1),
//                        no false easting or northing. Conformal. Accurate to
//                        about 5 nm within 3900 km of the central meridian;
//                        farther points are refused. The point scale grows
//                        about as 1 + x^2 / (2 R^2) with x the distance from
//                        the central meridian: 1.00012 at 100 km, 1.0031 at
//                        500 km.
//   utm                  UTM zones 1-60 (k0 = 0.9996, false easting 500 km,
//                        false northing 10000 km in the south) and UPS at the
//                        poles (zone 0, k0 = 0.994, false origin 2000 km),
//                        GeographicLib's UTMUPS, accurate to about 5 nm.
//                        Conformal. The hemisphere is the zone's: points on
//                        the other side of the equator continue the zone's
//                        northing (negative in the north, beyond 10000 km in
//                        the south) instead of jumping by 10000 km. A point
//                        outside GeographicLib's generous zone limits (UTM
//                        eastings 0-1000 km, ...) is refused.
//   local_cartesian      The tangent plane (east, north) of a local east-north-
//                        up frame at an origin (LocalCartesian): exact (the
//                        ellipsoid's geocentric coordinates rotated), heights
//                        used in the east and north. Not conformal: distances
//                        towards the origin shrink by about cos c at an angle
//                        c from it (scale 0.99988 at 100 km), while those
//                        across keep scale 1. The up coordinate is not kept:
//                        the z of a point stays the user's elevation. Points
//                        90 degrees or more from the origin are refused (the
//                        plane folds there).
//
// Errors are ParseError naming the point (PointSource), with what() one of:
//   PATH:LINE: point (LON, LAT) is 4012.5 km from the central meridian 15; transverse Mercator is accurate only within 3900 km
//   PATH:LINE: point (LON, LAT) is outside the range of UTM zone 33N
//   PATH:LINE: point (LON, LAT) is on the other side of the equator from UPS zone UPSN
//   PATH:LINE: point (LON, LAT) is 90 degrees or more from the origin of the local tangent plane
//   PATH:LINE: (X, Y) is outside the range of UTM zone 33N      (reverse)
// preceded by the checks of check_geographic_point (geographic_extent.hpp).
// Numbers are in the shortest form that reads back to the value.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "tin_io/geographic_extent.hpp"

namespace GeographicLib {
class LocalCartesian;
}

namespace tin::io {

enum class ProjectionKind { transverse_mercator, utm, local_cartesian };

// "transverse_mercator", "utm", "local_cartesian": the names in frame files.
std::string_view projection_name(ProjectionKind kind);
std::optional<ProjectionKind> projection_from_name(std::string_view name);

// A UTM zone and hemisphere; number 0 is UPS (the polar stereographic of the
// north or south polar cap).
struct UtmZone {
  int number = 0;  // 0 (UPS) or 1-60.
  bool north = true;
  friend bool operator==(const UtmZone&, const UtmZone&) = default;
};

// "33N", "33s", "7N", "UPSN", "upss": the zone number 1-60 (or UPS) and the
// hemisphere N or S, case-insensitive. Nothing when the text is not a zone.
std::optional<UtmZone> parse_utm_zone(std::string_view text);
// "33N", "UPSS": the form parse_utm_zone reads.
std::string format_utm_zone(UtmZone zone);
// The zone GeographicLib's standard rules give a point (UTMUPS::StandardZone:
// UPS north of 84 and south of -80 degrees, Norway and Svalbard exceptions
// included); the hemisphere is the latitude's.
UtmZone standard_utm_zone(double longitude_deg, double latitude_deg);

struct GeographicPoint {
  double longitude_deg = 0;
  double latitude_deg = 0;
  double height_m = 0;
};

struct ProjectedPoint {
  double easting_m = 0;
  double northing_m = 0;
  double height_m = 0;  // The input's height, unchanged.
  // The point scale k of the projection here: a short distance on the
  // ellipsoid times k is its length in the plane. For local_cartesian, the
  // smaller of the two principal scales (the radial one).
  double scale = 1;
};

class MapProjection {
 public:
  static MapProjection transverse_mercator(double central_meridian_deg);
  static MapProjection utm(UtmZone zone);
  // The tangent plane at (longitude, latitude, height).
  static MapProjection local_cartesian(GeographicPoint origin);

  // The projection a request names, fitted to the data's extent: the
  // transverse Mercator's central meridian is the middle of the arc of
  // longitude; UTM takes the given zone or, without one, the standard zone
  // of the extent's centre (UPS near the poles); the tangent plane touches
  // the centre at the middle of the height range.
  static MapProjection fit(ProjectionKind kind, std::optional<UtmZone> zone, const GeographicExtent& extent);

  ProjectionKind kind() const { return kind_; }
  double central_meridian_deg() const { return central_meridian_deg_; }  // transverse_mercator
  UtmZone utm_zone() const { return zone_; }                             // utm
  GeographicPoint origin() const { return origin_; }                     // local_cartesian

  // Projects one point; check_geographic_point's checks included.
  ProjectedPoint forward(GeographicPoint point, const PointSource& source = {"point", 0}) const;
  // The geographic position of a plane point (longitude in [-180, 180]).
  // For local_cartesian the up coordinate is found again by a few Newton
  // steps so that the height comes back as height_m (to well below a
  // nanometre).
  GeographicPoint reverse(double easting_m, double northing_m, double height_m,
                          const PointSource& source = {"point", 0}) const;

  // One line for messages: "transverse Mercator, central meridian 15 deg (WGS84, k0 = 1)".
  std::string description() const;

 private:
  ProjectionKind kind_ = ProjectionKind::transverse_mercator;
  double central_meridian_deg_ = 0;
  UtmZone zone_;
  GeographicPoint origin_;
  std::shared_ptr<const GeographicLib::LocalCartesian> tangent_plane_;  // local_cartesian; immutable, so shared.
};

}  // namespace tin::io
