// GeoPackage geometry blobs (OGC 12-128r18, "GeoPackageBinary"), written by
// hand so that the site's layers are plain SQLite rows:
//
//   'G' 'P' version=0 flags srs_id(int32) envelope WKB
//
// flags: bit 0 = little-endian (always set here), bits 1-3 = envelope kind
// (2: [minx, maxx, miny, maxy, minz, maxz], always written here). The WKB is
// ISO WKB, little-endian: PointZ (type 1001) or PolygonZ (type 1003, one
// closed ring). Axis order x, y, z as stored (longitude first for EPSG:4326,
// as GeoPackage requires).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace tin::session {

struct Point3 {
  double x = 0, y = 0, z = 0;
};

std::vector<std::uint8_t> point_blob(const Point3& p, std::int32_t srs_id);
// The triangle as a polygon with one ring a, b, c, a.
std::vector<std::uint8_t> triangle_blob(const std::array<Point3, 3>& corners, std::int32_t srs_id);

// The point of a PointZ blob (any byte order, any envelope), or nothing when
// the blob is not one.
std::optional<Point3> read_point_blob(std::span<const std::uint8_t> blob);

// The blob's 2D envelope {minx, maxx, miny, maxy} from its header, or from
// the point of a PointZ blob without one; nothing for an empty geometry or
// a blob that is neither.
std::optional<std::array<double, 4>> blob_envelope(std::span<const std::uint8_t> blob);
bool blob_is_empty(std::span<const std::uint8_t> blob);

}  // namespace tin::session
