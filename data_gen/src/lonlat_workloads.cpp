// lonlat-grid, lonlat-360, lonlat-antimeridian, lonlat-polar: DEM lattices in
// WGS84 longitude and latitude (degrees), for the projections of `tin build
// --lonlat`. Each covers a fixed region, half-open in both directions, with
// grid_shape_for(n) columns and rows (so n sets the density, not the extent):
//
//   lonlat-grid          lon [12, 18)   lat [44, 50)    the eastern Alps, -180..180 (UTM zone 33N)
//   lonlat-360           lon [200, 206) lat [18, 24)    Hawaii written 0..360 (200 = -160 deg, UTM 4N)
//   lonlat-antimeridian  lon [175, 185) lat [-20, -12)  Fiji across the antimeridian, written
//                                                        175..180 then -180..-175 (UTM 60S and 1S)
//   lonlat-polar         lon [-180, 180) lat [84, 89.5) the Arctic cap, all around the pole (UPS north)
//
// The elevation is a function of the position: relief * 30 km * h(u, v) for
// the fractal surface h, u the fraction of the region's longitude arc east of
// its west edge and v of its latitude range (so relief 0.1 gives heights
// within +-3 km). Around the pole u is folded (u -> |2u - 1|) so that the
// terrain has no cliff where the longitudes meet.
#include <cstdint>

#include "fractal_surface.hpp"
#include "stream_seeds.hpp"
#include "workload_generators.hpp"

namespace tin::datagen {
namespace {

struct LonLatRegion {
  double west_deg;
  double width_deg;
  double south_deg;
  double height_deg;
  bool wraps_at_antimeridian;  // Longitudes at or past 180 are written less 360.
  bool surrounds_pole;         // The arc is the whole parallel.
};

constexpr double relief_scale_m = 30e3;

void generate_lonlat(const LonLatRegion& region, const GeneratorOptions& options, const PointSink& sink) {
  const FractalSurface surface(stream_seed(options.seed, StreamTag::terrain_surface));
  const GridShape shape = grid_shape_for(options.point_count);
  const double columns = static_cast<double>(shape.columns), rows = static_cast<double>(shape.rows);
  const double amplitude = options.relief * relief_scale_m;
  std::uint64_t emitted = 0;
  for (std::uint64_t row = 0; row < shape.rows; ++row) {
    const double v = static_cast<double>(row) / rows;
    const double latitude = region.south_deg + v * region.height_deg;
    for (std::uint64_t column = 0; column < shape.columns && emitted < options.point_count; ++column, ++emitted) {
      double u = static_cast<double>(column) / columns;
      double longitude = region.west_deg + u * region.width_deg;
      if (region.wraps_at_antimeridian && longitude >= 180.0) longitude -= 360.0;
      if (region.surrounds_pole) u = u < 0.5 ? 1.0 - 2.0 * u : 2.0 * u - 1.0;
      sink({longitude, latitude, amplitude * surface.height(u, v)});
    }
  }
}

}  // namespace

void generate_lonlat_grid(const GeneratorOptions& options, const PointSink& sink) {
  generate_lonlat({12.0, 6.0, 44.0, 6.0, false, false}, options, sink);
}

void generate_lonlat_360(const GeneratorOptions& options, const PointSink& sink) {
  generate_lonlat({200.0, 6.0, 18.0, 6.0, false, false}, options, sink);
}

void generate_lonlat_antimeridian(const GeneratorOptions& options, const PointSink& sink) {
  generate_lonlat({175.0, 10.0, -20.0, 8.0, true, false}, options, sink);
}

void generate_lonlat_polar(const GeneratorOptions& options, const PointSink& sink) {
  generate_lonlat({-180.0, 360.0, 84.0, 5.5, false, true}, options, sink);
}

}  // namespace tin::datagen
