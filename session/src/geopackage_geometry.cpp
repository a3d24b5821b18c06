#include "tin_session/geopackage_geometry.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace tin::session {
namespace {

static_assert(std::endian::native == std::endian::little, "the blobs are written in the machine's byte order");

constexpr std::uint8_t kFlagsLittleEndianXyzEnvelope = 0x01 | (2 << 1);
constexpr std::uint32_t kWkbPointZ = 1001;
constexpr std::uint32_t kWkbPolygonZ = 1003;

template <class T>
void put(std::vector<std::uint8_t>& out, T value) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

void put_header(std::vector<std::uint8_t>& out, std::int32_t srs_id, std::span<const Point3> points) {
  out.push_back('G');
  out.push_back('P');
  out.push_back(0);
  out.push_back(kFlagsLittleEndianXyzEnvelope);
  put(out, srs_id);
  Point3 low = points[0], high = points[0];
  for (const Point3& p : points) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  for (double value : {low.x, high.x, low.y, high.y, low.z, high.z}) put(out, value);
}

void put_point(std::vector<std::uint8_t>& out, const Point3& p) {
  put(out, p.x);
  put(out, p.y);
  put(out, p.z);
}

}  // namespace

std::vector<std::uint8_t> point_blob(const Point3& p, std::int32_t srs_id) {
  std::vector<std::uint8_t> out;
  out.reserve(8 + 48 + 29);
  put_header(out, srs_id, std::span(&p, 1));
  out.push_back(1);  // WKB little-endian
  put(out, kWkbPointZ);
  put_point(out, p);
  return out;
}

std::vector<std::uint8_t> triangle_blob(const std::array<Point3, 3>& corners, std::int32_t srs_id) {
  std::vector<std::uint8_t> out;
  out.reserve(8 + 48 + 13 + 4 + 4 * 24);
  put_header(out, srs_id, corners);
  out.push_back(1);
  put(out, kWkbPolygonZ);
  put(out, std::uint32_t{1});  // rings
  put(out, std::uint32_t{4});  // points of the ring, closed
  for (const Point3& p : corners) put_point(out, p);
  put_point(out, corners[0]);
  return out;
}

std::optional<Point3> read_point_blob(std::span<const std::uint8_t> blob) {
  if (blob.size() < 8 || blob[0] != 'G' || blob[1] != 'P') return std::nullopt;
  const std::uint8_t flags = blob[3];
  static constexpr std::size_t kEnvelopeBytes[8] = {0, 32, 48, 48, 64, 0, 0, 0};
  const std::size_t envelope = kEnvelopeBytes[(flags >> 1) & 7];
  const std::size_t wkb = 8 + envelope;
  if (blob.size() < wkb + 5 + 24) return std::nullopt;
  const bool little = blob[wkb] == 1;
  auto read = [&](std::size_t at, auto value) {
    std::uint8_t bytes[sizeof(value)];
    std::memcpy(bytes, blob.data() + at, sizeof(value));
    if (!little) std::reverse(bytes, bytes + sizeof(value));
    std::memcpy(&value, bytes, sizeof(value));
    return value;
  };
  const std::uint32_t type = read(wkb + 1, std::uint32_t{});
  // ISO 1001, or the old extended form with the Z flag bit.
  if (type != kWkbPointZ && type != 0x80000001u) return std::nullopt;
  return Point3{read(wkb + 5, 0.0), read(wkb + 13, 0.0), read(wkb + 21, 0.0)};
}

bool blob_is_empty(std::span<const std::uint8_t> blob) { return blob.size() >= 4 && (blob[3] & 0x10) != 0; }

std::optional<std::array<double, 4>> blob_envelope(std::span<const std::uint8_t> blob) {
  if (blob.size() < 8 || blob[0] != 'G' || blob[1] != 'P' || blob_is_empty(blob)) return std::nullopt;
  const std::uint8_t flags = blob[3];
  if (((flags >> 1) & 7) != 0 && blob.size() >= 40) {
    std::array<double, 4> envelope;
    for (int k = 0; k < 4; ++k) {
      std::uint8_t bytes[8];
      std::memcpy(bytes, blob.data() + 8 + 8 * k, 8);
      if ((flags & 1) == 0) std::reverse(bytes, bytes + 8);
      std::memcpy(&envelope[k], bytes, 8);
    }
    return envelope;
  }
  const std::optional<Point3> p = read_point_blob(blob);
  if (!p) return std::nullopt;
  return std::array<double, 4>{p->x, p->x, p->y, p->y};
}

}  // namespace tin::session
