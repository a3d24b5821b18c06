// The coordinate frame of tin_io: projections against published values and
// their own inverses, the centring rules (0..360, the antimeridian, the pole),
// the unit square's exactness, the frame text round trip, and every error
// message exactly.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "tin/predicates.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/geographic_frame.hpp"

namespace {

using namespace tin::io;

PointTable table_of(const std::vector<std::array<double, 3>>& points) {
  PointTable table;
  for (std::size_t i = 0; i < points.size(); ++i) {
    table.x.push_back(points[i][0]), table.y.push_back(points[i][1]), table.z.push_back(points[i][2]);
    table.source_line.push_back(i + 1);
  }
  return table;
}

// A lon/lat grid with steps of 1/8 degree (exact in binary), longitudes given
// as west + i/8 for i < columns, written in the convention `write`.
template <typename Write>
PointTable lonlat_grid(double west, double south, int columns, int rows, Write write) {
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) points.push_back({write(west + i / 8.0), south + j / 8.0, 100.0 + i + j});
  return table_of(points);
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

FrameRequest geographic(ProjectionKind kind = ProjectionKind::transverse_mercator,
                        std::optional<UtmZone> zone = std::nullopt) {
  return {.geographic = true, .projection = kind, .utm_zone = zone, .normalize = false};
}
FrameRequest normalize_only() { return {.geographic = false, .projection = {}, .utm_zone = {}, .normalize = true}; }
FrameRequest as_given() { return {.geographic = false, .projection = {}, .utm_zone = {}, .normalize = false}; }

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

// --- Projections against values that do not come from GeographicLib -------

TEST(MapProjection, TransverseMercatorIsTrueAlongTheCentralMeridian) {
  const MapProjection tm = MapProjection::transverse_mercator(15);
  const ProjectedPoint equator = tm.forward({15, 0, 7});
  EXPECT_EQ(equator.easting_m, 0.0);
  EXPECT_EQ(equator.northing_m, 0.0);
  EXPECT_EQ(equator.height_m, 7.0);
  EXPECT_NEAR(equator.scale, 1.0, 1e-15);
  // The WGS84 quarter meridian, 10 001 965.7293 m (e.g. NGA TR8350.2 / Karney 2011).
  EXPECT_NEAR(tm.forward({15, 90, 0}).northing_m, 10001965.7293, 1e-3);
  // Point scale off the meridian: about 1 + x^2 / (2 R^2), R ~ 6371 km.
  const ProjectedPoint off = tm.forward({16, 0, 0});
  // One degree of the equator, 111319.49 m, lengthened by the integral of k:
  // x = s (1 + s^2 / (6 R^2)).
  EXPECT_NEAR(off.easting_m, 111319.49 * (1 + 111319.49 * 111319.49 / (6 * 6378137.0 * 6378137.0)), 0.1);
  EXPECT_NEAR(off.scale, 1 + off.easting_m * off.easting_m / (2 * 6378137.0 * 6378137.0), 2e-6);
}

TEST(MapProjection, UtmAndUpsOriginsAndCentralScales) {
  const ProjectedPoint utm = MapProjection::utm({33, true}).forward({15, 0, 0});
  EXPECT_NEAR(utm.easting_m, 500000.0, 1e-9);
  EXPECT_NEAR(utm.northing_m, 0.0, 1e-9);
  EXPECT_NEAR(utm.scale, 0.9996, 1e-15);
  EXPECT_NEAR(MapProjection::utm({33, false}).forward({15, 0, 0}).northing_m, 10000000.0, 1e-9);
  const ProjectedPoint pole = MapProjection::utm({0, true}).forward({123, 90, 0});
  EXPECT_NEAR(pole.easting_m, 2000000.0, 1e-9);
  EXPECT_NEAR(pole.northing_m, 2000000.0, 1e-9);
  EXPECT_NEAR(pole.scale, 0.994, 1e-15);
  // UTM 33N's central meridian, 1 degree north: k0 times the meridian arc.
  EXPECT_NEAR(MapProjection::utm({33, true}).forward({15, 1, 0}).northing_m, 0.9996 * 110574.3886, 1e-3);
}

TEST(MapProjection, ZonesFollowTheStandardRules) {
  EXPECT_EQ(standard_utm_zone(15, 47), (UtmZone{33, true}));
  EXPECT_EQ(standard_utm_zone(-157, 20), (UtmZone{4, true}));
  EXPECT_EQ(standard_utm_zone(203, 20), (UtmZone{4, true}));  // 0..360 convention.
  EXPECT_EQ(standard_utm_zone(-70, -33), (UtmZone{19, false}));
  EXPECT_EQ(standard_utm_zone(4, 60), (UtmZone{32, true}));   // Norway's exception (32V).
  EXPECT_EQ(standard_utm_zone(10, 78), (UtmZone{33, true}));  // Svalbard's (33X).
  EXPECT_EQ(standard_utm_zone(10, 84), (UtmZone{0, true}));   // UPS from 84 N ...
  EXPECT_EQ(standard_utm_zone(10, -80.5), (UtmZone{0, false}));  // ... and south of 80 S.
  EXPECT_EQ(standard_utm_zone(180, 0), (UtmZone{1, true}));
}

TEST(MapProjection, ZoneTextRoundTrips) {
  EXPECT_EQ(parse_utm_zone("33N"), (UtmZone{33, true}));
  EXPECT_EQ(parse_utm_zone("7s"), (UtmZone{7, false}));
  EXPECT_EQ(parse_utm_zone("upsS"), (UtmZone{0, false}));
  for (const char* bad : {"", "N", "0N", "61N", "33", "33X", "033N", "+3N", "UPS", "33NN"})
    EXPECT_FALSE(parse_utm_zone(bad)) << bad;
  for (int number = 0; number <= 60; ++number)
    for (bool north : {true, false}) EXPECT_EQ(parse_utm_zone(format_utm_zone({number, north})), (UtmZone{number, north}));
}

// Forward then reverse within 1e-9 degrees (GeographicLib promises 5 nm, about 5e-14 degrees).
TEST(MapProjection, ReverseUndoesForward) {
  const GeographicPoint centre{15, 47, 500};
  const MapProjection projections[] = {MapProjection::transverse_mercator(15), MapProjection::utm({33, true}),
                                       MapProjection::local_cartesian(centre)};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> longitude(12, 18), latitude(44, 50), height(-400, 4000);
  for (const MapProjection& projection : projections) {
    for (int k = 0; k < 2000; ++k) {
      const GeographicPoint p{longitude(random), latitude(random), height(random)};
      const ProjectedPoint q = projection.forward(p);
      const GeographicPoint back = projection.reverse(q.easting_m, q.northing_m, q.height_m);
      ASSERT_NEAR(back.longitude_deg, p.longitude_deg, 1e-9) << projection.description();
      ASSERT_NEAR(back.latitude_deg, p.latitude_deg, 1e-9) << projection.description();
      ASSERT_NEAR(back.height_m, p.height_m, 1e-6) << projection.description();
    }
  }
  const MapProjection ups = MapProjection::utm({0, true});
  for (double lon = -180; lon < 180; lon += 7.5) {
    const ProjectedPoint q = ups.forward({lon, 87.25, 0});
    const GeographicPoint back = ups.reverse(q.easting_m, q.northing_m, 0);
    EXPECT_NEAR(back.latitude_deg, 87.25, 1e-9);
    EXPECT_NEAR(std::remainder(back.longitude_deg - lon, 360.0), 0.0, 1e-9);
  }
}

TEST(MapProjection, LocalTangentPlaneUsesHeightsAndKeepsTheUserElevation) {
  const MapProjection local = MapProjection::local_cartesian({15, 47, 1000});
  const ProjectedPoint origin = local.forward({15, 47, 1000});
  EXPECT_NEAR(origin.easting_m, 0, 1e-9);
  EXPECT_NEAR(origin.northing_m, 0, 1e-9);
  // The same position 2 km higher sits a little farther from the origin
  // in the plane: heights are used, as the tangent plane demands.
  const ProjectedPoint low = local.forward({15.5, 47, 0}), high = local.forward({15.5, 47, 2000});
  EXPECT_GT(high.easting_m, low.easting_m);
  EXPECT_EQ(high.height_m, 2000.0);  // z stays the user's elevation.
  EXPECT_LT(low.scale, 1.0);
  EXPECT_GT(low.scale, 0.9999);  // cos(0.34 deg): 38 km from the origin.
}

TEST(MapProjection, UtmContinuesTheZonesHemisphereAcrossTheEquator) {
  const MapProjection north = MapProjection::utm({33, true});
  const ProjectedPoint south_of_equator = north.forward({15, -0.5, 0});
  EXPECT_LT(south_of_equator.northing_m, 0.0);
  EXPECT_GT(south_of_equator.northing_m, -60000.0);
  const GeographicPoint back = north.reverse(south_of_equator.easting_m, south_of_equator.northing_m, 0);
  EXPECT_NEAR(back.latitude_deg, -0.5, 1e-9);
}

// --- Centring on the data -------------------------------------------------

TEST(GeographicExtent, ShortestArcAcrossTheAntimeridianAndInAnyConvention) {
  const auto plain = [](double lon) { return lon; };
  const auto wrapped = [](double lon) { return lon >= 180 ? lon - 360 : lon; };
  const auto unsigned_convention = [](double lon) { return lon < 0 ? lon + 360 : lon; };
  const PointTable across = lonlat_grid(175, -20, 81, 9, wrapped);  // 175 .. 185 as 175..180, -180..-175
  const GeographicExtent extent = geographic_extent(across, "across");
  EXPECT_EQ(extent.west_deg, 175.0);
  EXPECT_EQ(extent.width_deg, 10.0);
  EXPECT_EQ(extent.central_longitude_deg(), -180.0);
  EXPECT_EQ(extent.south_deg, -20.0);
  EXPECT_EQ(extent.north_deg, -19.0);
  // The same physical points in 0..360 and 175..185: the identical frame and
  // the identical projected coordinates, bit for bit.
  const PointTable as_360 = lonlat_grid(175, -20, 81, 9, plain);
  const PointTable as_signed = lonlat_grid(-185, -20, 81, 9, [](double lon) { return lon + 0.0; });
  for (const ProjectionKind kind : {ProjectionKind::transverse_mercator, ProjectionKind::local_cartesian}) {
    const FrameRequest request = geographic(kind);
    const FittedFrame reference = CoordinateFrame::fit(request, across, "across");
    for (const PointTable* other : {&as_360, &as_signed}) {
      const FittedFrame fitted = CoordinateFrame::fit(request, *other, "other");
      EXPECT_EQ(fitted.frame.to_text(), reference.frame.to_text());
      for (std::size_t i = 0; i < across.size(); ++i) {
        ASSERT_EQ(bits(fitted.working.x[i]), bits(reference.working.x[i]));
        ASSERT_EQ(bits(fitted.working.y[i]), bits(reference.working.y[i]));
      }
    }
  }
  const PointTable hawaii_360 = lonlat_grid(200, 18, 33, 9, plain);
  const PointTable hawaii = lonlat_grid(200, 18, 33, 9, wrapped);
  const PointTable hawaii_back = lonlat_grid(-160, 18, 33, 9, unsigned_convention);
  const FrameRequest utm = geographic(ProjectionKind::utm);
  const FittedFrame a = CoordinateFrame::fit(utm, hawaii_360, "a"), b = CoordinateFrame::fit(utm, hawaii, "b"),
                    c = CoordinateFrame::fit(utm, hawaii_back, "c");
  EXPECT_EQ(a.frame.projection()->utm_zone(), (UtmZone{4, true}));
  EXPECT_EQ(a.frame.to_text(), b.frame.to_text());
  EXPECT_EQ(a.frame.to_text(), c.frame.to_text());
  EXPECT_EQ(a.working.x, b.working.x);
  EXPECT_EQ(a.working.y, c.working.y);
}

TEST(GeographicExtent, CentralMeridianIsTheMiddleOfTheData) {
  const GeographicExtent extent = geographic_extent(lonlat_grid(12, 44, 49, 9, [](double lon) { return lon; }), "g");
  EXPECT_EQ(extent.central_longitude_deg(), 15.0);
  EXPECT_EQ(extent.central_latitude_deg(), 44.5);
  const FittedFrame fitted =
      CoordinateFrame::fit(geographic(), lonlat_grid(12, 44, 49, 9, [](double lon) { return lon; }), "g");
  EXPECT_EQ(fitted.frame.projection()->central_meridian_deg(), 15.0);
  // Two points on either side of 0: the short arc, not the long one.
  const GeographicExtent small = geographic_extent(table_of({{359.5, 0, 0}, {0.25, 1, 0}}), "s");
  EXPECT_EQ(small.west_deg, -0.5);
  EXPECT_EQ(small.width_deg, 0.75);
  EXPECT_EQ(small.central_longitude_deg(), -0.125);
}

TEST(GeographicExtent, PolarCapGoesToUpsAndStaysNearTheTransverseMercatorsMeridian) {
  const PointTable cap = lonlat_grid(-180, 84, 2880, 4, [](double lon) { return lon; });  // 360 degrees by 1/8.
  const FittedFrame ups = CoordinateFrame::fit(geographic(ProjectionKind::utm), cap, "cap");
  EXPECT_EQ(ups.frame.projection()->utm_zone(), (UtmZone{0, true}));
  // k0 = 0.994 at the pole, growing away from it: 0.9964 to 0.9968 at 84.4 to 84 N.
  EXPECT_NEAR(ups.frame.scale_range().minimum, 0.9964, 1e-4);
  EXPECT_NEAR(ups.frame.scale_range().maximum, 0.9968, 1e-4);
  const FittedFrame tm = CoordinateFrame::fit(geographic(), cap, "cap");
  EXPECT_LT(tm.frame.scale_range().maximum, 1.006);  // The pole lies on every central meridian.
}

// --- The unit square ------------------------------------------------------

TEST(UnitSquare, FittedDataFillTheSquareWithAPowerOfTwoScale) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> east(-80000, 120000), north(4.9e6, 5.0e6);
  std::vector<double> x, y;
  for (int k = 0; k < 10000; ++k) x.push_back(east(random)), y.push_back(north(random));
  const UnitSquare square = UnitSquare::fit(x, y);
  EXPECT_EQ(square.scale_exponent(), -18);  // 200 km -> 2^18 m = 262 144 m.
  double high = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const PlanePoint p = square.forward({x[i], y[i]});
    ASSERT_GE(p.x, 0.0);
    ASSERT_LE(p.x, 1.0);
    ASSERT_GE(p.y, 0.0);
    ASSERT_LE(p.y, 1.0);
    high = std::max(high, p.x);
  }
  EXPECT_GT(high, 0.5);  // The larger side spans more than half the square.
  // Affine and not clamped: a later point outside the extent maps outside the
  // square and comes back.
  const PlanePoint outside = square.forward({-300000, 5.3e6});
  EXPECT_LT(outside.x, 0.0);
  EXPECT_GT(outside.y, 1.0);
  const PlanePoint back = square.reverse(outside);
  EXPECT_EQ(back.x, -300000.0);
  EXPECT_EQ(back.y, 5.3e6);
}

// With coordinates >= 0 (UTM), normalizing is exact and reversible bit for bit.
TEST(UnitSquare, PowerOfTwoScaleIsExactForNonNegativeCoordinates) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> east(4.3e5, 5.7e5), north(5.2e6, 5.31e6);
  std::vector<double> x, y;
  for (int k = 0; k < 100000; ++k) x.push_back(east(random)), y.push_back(north(random));
  x.push_back(1e-300), y.push_back(5.2e6);  // Small coordinates too, as long as none is negative.
  const UnitSquare square = UnitSquare::fit(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const PlanePoint p = square.forward({x[i], y[i]});
    // Exact: the normalized value times 2^-k is the exact difference from the origin.
    ASSERT_EQ(std::ldexp(p.x, -square.scale_exponent()) + square.origin_x(), x[i]);
    const PlanePoint back = square.reverse(p);
    ASSERT_EQ(bits(back.x), bits(x[i]));
    ASSERT_EQ(bits(back.y), bits(y[i]));
  }
}

// What the power of two buys: the normalized points are an exact similarity
// image of the projected ones, so every in-circle sign, zero included, is the
// same and the triangulation is exactly the projected plane's. A scale of
// 1/side rounds each coordinate on its own: on a rotated square lattice in
// UTM coordinates (every cell cocircular) it makes most cells non-cocircular
// (measured: 2929 of 3481 cells for this 60 x 60 lattice).
TEST(UnitSquare, PowerOfTwoKeepsEveryInCircleSignWhereOneOverSideDoesNot) {
  constexpr int n = 60;
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) x.push_back(500000.0 + 3 * i - 4 * j), y.push_back(5000000.0 + 4 * i + 3 * j);
  const UnitSquare square = UnitSquare::fit(x, y);
  const double low_x = *std::min_element(x.begin(), x.end()), low_y = *std::min_element(y.begin(), y.end());
  const double inverse_side = 1 / (*std::max_element(y.begin(), y.end()) - low_y);
  const auto at = [&](int i, int j) { return std::size_t(i) * n + std::size_t(j); };
  int power_of_two_changed = 0, one_over_side_changed = 0;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const std::size_t corners[] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      tin::Point2 original[4], normalized[4], rescaled[4];
      for (int c = 0; c < 4; ++c) {
        const std::size_t k = corners[c];
        original[c] = {x[k], y[k]};
        const PlanePoint p = square.forward({x[k], y[k]});
        normalized[c] = {p.x, p.y};
        rescaled[c] = {(x[k] - low_x) * inverse_side, (y[k] - low_y) * inverse_side};
      }
      ASSERT_EQ(tin::incircle(original[0], original[1], original[2], original[3]), tin::Sign::zero);
      power_of_two_changed += tin::incircle(normalized[0], normalized[1], normalized[2], normalized[3]) != tin::Sign::zero;
      one_over_side_changed += tin::incircle(rescaled[0], rescaled[1], rescaled[2], rescaled[3]) != tin::Sign::zero;
    }
  }
  EXPECT_EQ(power_of_two_changed, 0);
  EXPECT_GT(one_over_side_changed, (n - 1) * (n - 1) / 2);
}

// --- The frame text -------------------------------------------------------

TEST(CoordinateFrame, TextRoundTripsBitForBit) {
  const PointTable grid = lonlat_grid(12, 44, 49, 9, [](double lon) { return lon + 1e-7; });
  const FrameRequest requests[] = {geographic(),
                                   geographic(ProjectionKind::utm, UtmZone{33, true}),
                                   geographic(ProjectionKind::utm),
                                   geographic(ProjectionKind::local_cartesian),
                                   normalize_only(),
                                   as_given()};
  for (const FrameRequest& request : requests) {
    const FittedFrame fitted = CoordinateFrame::fit(request, grid, "grid");
    const std::string text = fitted.frame.to_text();
    const CoordinateFrame parsed = CoordinateFrame::from_text(text, "frame");
    EXPECT_EQ(parsed.to_text(), text);
    // The restored frame maps every point to the very same working coordinates.
    const FrameCoordinates again = parsed.forward(grid, "grid", parsed.working_space());
    for (std::size_t i = 0; i < grid.size(); ++i) {
      ASSERT_EQ(bits(again.x[i]), bits(fitted.working.x[i])) << text;
      ASSERT_EQ(bits(again.y[i]), bits(fitted.working.y[i])) << text;
      ASSERT_EQ(bits(again.z[i]), bits(grid.z[i]));
    }
  }
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "tin-test-geographic.frame";
  const CoordinateFrame frame = CoordinateFrame::fit(geographic(), grid, "grid").frame;
  write_frame_file(path, frame);
  EXPECT_EQ(read_frame_file(path), frame);
  std::filesystem::remove(path);
}

TEST(CoordinateFrame, ForwardAndReverseArePairedOverEverySpace) {
  const PointTable grid = lonlat_grid(-3, 51, 25, 9, [](double lon) { return lon; });
  const FittedFrame fitted = CoordinateFrame::fit(geographic(), grid, "grid");
  const CoordinateFrame& frame = fitted.frame;
  const FrameCoordinates projected = frame.forward(grid, "grid", CoordinateSpace::projected);
  const FrameCoordinates original = frame.reverse(fitted.working, CoordinateSpace::normalized);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_NEAR(original.x[i], grid.x[i], 1e-9);
    EXPECT_NEAR(original.y[i], grid.y[i], 1e-9);
    EXPECT_EQ(original.z[i], grid.z[i]);
    const FramePoint p = frame.reverse({fitted.working.x[i], fitted.working.y[i], 0}, CoordinateSpace::normalized);
    const FramePoint q = frame.forward(p, CoordinateSpace::projected);
    EXPECT_NEAR(q.x, projected.x[i], 1e-6);
    EXPECT_NEAR(q.y, projected.y[i], 1e-6);
  }
  const FramePoint same = frame.forward({1, 2, 3}, CoordinateSpace::original);
  EXPECT_EQ(same.x, 1.0);
}

// --- Errors, exactly --------------------------------------------------------

TEST(CoordinateFrame, BadPointsNameTheirLine) {
  const auto fit = [](std::vector<std::array<double, 3>> points, FrameRequest request = geographic()) {
    return error_of([&] { CoordinateFrame::fit(request, table_of(points), "in.xyz"); });
  };
  EXPECT_EQ(fit({{10, 45, 0}, {10, 91.5, 0}}), "in.xyz:2: latitude 91.5 is outside [-90, 90]");
  EXPECT_EQ(fit({{10, -90.25, 0}}), "in.xyz:1: latitude -90.25 is outside [-90, 90]");
  EXPECT_EQ(fit({{600, 45, 0}}), "in.xyz:1: longitude 600 is outside [-540, 540]");
  EXPECT_EQ(fit({{10, 45, 0}, {NAN, 45, 0}}), "in.xyz:2: longitude nan is not finite");
  EXPECT_EQ(fit({{10, -INFINITY, 0}}), "in.xyz:1: latitude -inf is not finite");
  EXPECT_EQ(fit({{10, 45, INFINITY}}), "in.xyz:1: elevation inf is not finite");
  EXPECT_EQ(fit({{10, 45, NAN}}, normalize_only()),
            "in.xyz:1: elevation nan is not finite");
  EXPECT_EQ(fit({}), "in.xyz: no points to fit a coordinate frame to");
  EXPECT_EQ(fit({{0, 0, 0}, {40, 0, 0}, {80, 0, 0}}),
            "in.xyz:1: point (0, 0) is 4869.5 km from the central meridian 40; transverse Mercator is accurate "
            "only within 3900 km");
  EXPECT_EQ(fit({{10, 45, 0}, {30, 45, 0}}, geographic(ProjectionKind::utm, UtmZone{32, true})),
            "in.xyz:2: point (30, 45) is outside the range of UTM zone 32N");
  EXPECT_EQ(fit({{10, 89, 0}, {10, -85, 0}}, geographic(ProjectionKind::utm, UtmZone{0, true})),
            "in.xyz:2: point (10, -85) is on the other side of the equator from UPS zone UPSN");
  EXPECT_EQ(fit({{10, 89, 0}, {10, -1, 0}}, geographic(ProjectionKind::utm, UtmZone{0, true})),
            "in.xyz:2: point (10, -1) is outside the range of UTM zone UPSN");
  EXPECT_EQ(fit({{0, 0, 0}, {100, 0, 0}, {-100, 0, 0}}, geographic(ProjectionKind::local_cartesian)),
            "in.xyz:2: point (100, 0) is 90 degrees or more from the origin of the local tangent plane");
  EXPECT_EQ(error_of([] { MapProjection::utm({33, true}).reverse(-5e6, 0, 0, {"edit.txt", 4}); }),
            "edit.txt:4: (-5e+06, 0) is outside the range of UTM zone 33N");
}

TEST(CoordinateFrame, DamagedTextIsAnErrorNamingTheLine) {
  const std::string good = CoordinateFrame::fit(geographic(), lonlat_grid(12, 44, 9, 9, [](double l) { return l; }), "g")
                               .frame.to_text();
  const auto parse = [](const std::string& text) {
    return error_of([&] { CoordinateFrame::from_text(text, "t.frame"); });
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_EQ(parse(good), "no error");
  EXPECT_EQ(parse(""), "t.frame:1: not a tin coordinate frame (expected '# tin coordinate frame, version 1')");
  EXPECT_EQ(parse("OFF\n"), "t.frame:1: not a tin coordinate frame (expected '# tin coordinate frame, version 1')");
  EXPECT_EQ(parse(replaced("input=", "input ")), "t.frame:2: expected KEY=VALUE, found 'input geographic'");
  EXPECT_EQ(parse(replaced("scale_min=", "scale_mn=")), "t.frame:9: unknown key 'scale_mn'");
  EXPECT_EQ(parse(good + "origin_x=1\n"), "t.frame:11: key 'origin_x' given twice");
  EXPECT_EQ(parse(good + "utm_zone=33N\n"), "t.frame:11: key 'utm_zone' does not apply to this frame");
  const std::size_t origin_at = good.find("origin_x=") + 9;
  const std::string origin_x = good.substr(origin_at, good.find('\n', origin_at) - origin_at);
  EXPECT_EQ(parse(replaced("origin_x=", "origin_x=0x")), "t.frame:6: origin_x '0x" + origin_x + "' is not a finite number");
  EXPECT_EQ(parse(replaced("central_meridian_deg=", "central_meridian_deg=nan")),
            "t.frame:4: central_meridian_deg 'nan12.5' is not a finite number");
  EXPECT_EQ(parse(replaced("central_meridian_deg=12.5", "central_meridian_deg=1e999")),
            "t.frame:4: central_meridian_deg '1e999' is not a finite number");
  ASSERT_NE(good.find("scale_exponent=-17\n"), std::string::npos);
  EXPECT_EQ(parse(replaced("scale_exponent=-17", "scale_exponent=-2017")),
            "t.frame:8: scale_exponent '-2017' is not an integer in [-1074, 1074]");
  EXPECT_EQ(parse(replaced("scale_exponent=-17", "scale_exponent=-17.5")),
            "t.frame:8: scale_exponent '-17.5' is not an integer in [-1074, 1074]");
  EXPECT_EQ(parse(replaced("input=geographic", "input=lonlat")),
            "t.frame:2: input 'lonlat' is not geographic or projected");
  EXPECT_EQ(parse(replaced("projection=transverse_mercator", "projection=mercator")),
            "t.frame:3: projection 'mercator' is not transverse_mercator, utm or local_cartesian");
  EXPECT_EQ(parse(replaced("projection=transverse_mercator\ncentral_meridian_deg=12.5", "projection=utm\nutm_zone=99Q")),
            "t.frame:4: utm_zone '99Q' is not a UTM zone (1N to 60S, UPSN, UPSS)");
  EXPECT_EQ(parse(replaced("normalized=true", "normalized=yes")), "t.frame:5: normalized 'yes' is not true or false");
  EXPECT_EQ(parse(replaced("scale_max=", "# scale_max=")), "t.frame: missing key 'scale_max'");
  EXPECT_EQ(parse(replaced("input=", "inp\x01t=")), "t.frame:2: unknown key 'inp\\x01t'");
}

}  // namespace
