// The coordinate frame of a TIN: how the user's coordinates become the plane
// coordinates the triangulation works on, recorded so that the CLI, the VTK
// plugin and the editing sessions all map points the same way.
//
//   original  --projection-->  projected  --unit square-->  normalized
//   (lon, lat, height) or        (easting, northing,         [0, 1]^2 for the
//   projected input (x, y, z)     height; metres)            fitted data, z kept
//
// Axis order everywhere: x first (longitude or easting), then y (latitude or
// northing), then z (the elevation, never projected nor scaled: the plane
// geometry decides the TIN, z rides along).
//
// A frame is fitted once to the data (CoordinateFrame::fit) and then fixed:
// points added later go through the same maps, including points outside the
// fitted extent (the maps are not clamped). The Delaunay criterion is applied
// to the normalized coordinates, a similarity image of the projected plane;
// the projections offered are conformal (transverse Mercator, UTM/UPS), so the
// angles that the Delaunay triangulation maximises are the ellipsoid's, up to
// the point scale's variation over the data (scale_range()). The local tangent
// plane is not conformal (see map_projection.hpp).
//
// Accuracy: GeographicLib's projections are accurate to about 5 nm (within
// 3900 km of the central meridian for the transverse Mercator); the unit square
// adds at most half a unit in the last place of a normalized coordinate, and
// nothing for projected input that is >= 0 (unit_square.hpp). reverse() is the
// inverse to that accuracy; a TIN's output takes the user's own numbers from
// the input instead, never a projected-and-back value.
//
// Errors are ParseError: those of geographic_extent.hpp and map_projection.hpp
// for points, naming PATH:LINE with the table's source_line; frame text errors
// are listed at from_text().
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tin_io/geographic_extent.hpp"
#include "tin_io/map_projection.hpp"
#include "tin_io/point_table.hpp"
#include "tin_io/unit_square.hpp"

namespace tin::io {

enum class CoordinateSpace { original, projected, normalized };

// "original", "projected", "normalized".
std::string_view coordinate_space_name(CoordinateSpace space);
std::optional<CoordinateSpace> coordinate_space_from_name(std::string_view name);

// What the user asked for.
struct FrameRequest {
  bool geographic = false;  // x, y are WGS84 longitude and latitude in degrees.
  ProjectionKind projection = ProjectionKind::transverse_mercator;  // geographic only
  std::optional<UtmZone> utm_zone;  // utm only: the zone, or automatic when empty.
  bool normalize = false;           // Projected input: map into the unit square too.
                                    // Geographic input is always normalized.
};

// The range of the projection's point scale k over the fitted data (1 and 1
// for projected input). Over the TIN's whole area the extremes are within
// rounding of these: the transverse Mercator's and UTM's k grow with the
// distance from the central meridian, UPS's with the distance from the pole,
// the tangent plane's shrink with the distance from its origin, and over a
// convex hull those distances peak at a vertex, i.e. a data point. For the
// tangent plane, maximum is 1: the scale across the direction to the origin.
struct ScaleRange {
  double minimum = 1;
  double maximum = 1;
  // max |k - 1|: 0.0004 is 400 parts per million (400 mm per km).
  double max_distortion() const;
};

// One point in one of the spaces; x, y, z as in the axis order above.
struct FramePoint {
  double x = 0;
  double y = 0;
  double z = 0;
};

// Many points, column-wise like a PointTable.
struct FrameCoordinates {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> z;
  std::size_t size() const { return x.size(); }
};

struct FittedFrame;

class CoordinateFrame {
 public:
  // The identity: projected input, not normalized.
  CoordinateFrame() = default;

  // Fits the frame to the points (longitude/latitude when request.geographic)
  // and maps them all to the working space, in one pass of projection.
  // Throws ParseError for the first bad point (PATH:LINE), or when there are
  // no points.
  static FittedFrame fit(const FrameRequest& request, const PointTable& points, const std::string& path);
  // A frame from its parts (e.g. read from a file).
  CoordinateFrame(std::optional<MapProjection> projection, std::optional<UnitSquare> unit_square, ScaleRange scale);

  bool geographic() const { return projection_.has_value(); }
  const std::optional<MapProjection>& projection() const { return projection_; }
  bool normalized() const { return unit_square_.has_value(); }
  const std::optional<UnitSquare>& unit_square() const { return unit_square_; }
  ScaleRange scale_range() const { return scale_; }
  // Where the triangulation works: normalized when normalized(), else projected.
  CoordinateSpace working_space() const;

  // original -> `to`. Throws ParseError naming `source` for a bad point.
  FramePoint forward(FramePoint original, CoordinateSpace to = CoordinateSpace::normalized,
                     const PointSource& source = {"point", 0}) const;
  // `from` -> original (longitudes in [-180, 180]).
  FramePoint reverse(FramePoint point, CoordinateSpace from = CoordinateSpace::normalized,
                     const PointSource& source = {"point", 0}) const;
  // The same for a whole table (errors name PATH:source_line) and for columns.
  FrameCoordinates forward(const PointTable& points, const std::string& path,
                           CoordinateSpace to = CoordinateSpace::normalized) const;
  FrameCoordinates reverse(const FrameCoordinates& points, CoordinateSpace from = CoordinateSpace::normalized) const;

  // For messages, e.g. "transverse Mercator, central meridian 15 deg (WGS84, k0 = 1); point scale
  // 1.0000000 to 1.0005400 over the data (max distortion 540.0 ppm); unit square side 2^20 m from (X, Y)".
  std::string description() const;

  // The frame as "key=value" lines after a first line "# tin coordinate frame,
  // version 1"; every double in the shortest form that reads back to it, so
  // from_text(to_text()) is the same frame bit for bit. Keys, in order:
  //   input=geographic|projected
  //   projection=transverse_mercator|utm|local_cartesian     (geographic)
  //   central_meridian_deg=D                                  (transverse_mercator)
  //   utm_zone=33N                                            (utm; UPSN, UPSS for UPS)
  //   origin_longitude_deg=D origin_latitude_deg=D origin_height_m=D   (local_cartesian, one a line)
  //   normalized=true|false
  //   origin_x=D origin_y=D scale_exponent=K                  (normalized, one a line)
  //   scale_min=D scale_max=D                                 (one a line)
  std::string to_text() const;
  // Reads to_text()'s form (keys in any order; blank lines and further '#'
  // lines ignored; lines may end in "\r\n"). Errors are ParseError, what() one of:
  //   NAME:1: not a tin coordinate frame (expected '# tin coordinate frame, version 1')
  //   NAME:LINE: expected KEY=VALUE, found 'TEXT'
  //   NAME:LINE: unknown key 'KEY'
  //   NAME:LINE: key 'KEY' given twice
  //   NAME:LINE: key 'KEY' does not apply to this frame
  //   NAME:LINE: KEY 'VALUE' is not a finite number
  //   NAME:LINE: scale_exponent 'VALUE' is not an integer in [-1074, 1074]
  //   NAME:LINE: input 'VALUE' is not geographic or projected
  //   NAME:LINE: projection 'VALUE' is not transverse_mercator, utm or local_cartesian
  //   NAME:LINE: utm_zone 'VALUE' is not a UTM zone (1N to 60S, UPSN, UPSS)
  //   NAME:LINE: normalized 'VALUE' is not true or false
  //   NAME: missing key 'KEY'
  // TEXT and VALUE are shown with bytes outside printable ASCII as \xHH.
  static CoordinateFrame from_text(std::string_view text, const std::string& name_for_errors);

  friend bool operator==(const CoordinateFrame& a, const CoordinateFrame& b) { return a.to_text() == b.to_text(); }

 private:
  std::optional<MapProjection> projection_;
  std::optional<UnitSquare> unit_square_;
  ScaleRange scale_;
};

// The frame, fitted, and the points in its working space, in table order.
struct FittedFrame {
  CoordinateFrame frame;
  FrameCoordinates working;
};

// A frame file next to a TIN: written atomically (write_file_atomically), and
// read back with from_text (errors name the file; "PATH: cannot open: REASON").
void write_frame_file(const std::filesystem::path& path, const CoordinateFrame& frame);
CoordinateFrame read_frame_file(const std::filesystem::path& path);

}  // namespace tin::io
