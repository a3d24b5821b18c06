#include "tin_io/las_reader.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>

#include "text_scan.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/number_format.hpp"

namespace tin::io {
namespace {

// Minimum record length of point data formats 0-10 (LAS 1.4 R15, tables 7-17).
constexpr std::array<std::uint16_t, 11> minimum_record_length = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
constexpr std::uint16_t wkt_record_id = 2112;
constexpr std::size_t vlr_header_size = 54;
constexpr std::size_t evlr_header_size = 60;
constexpr std::array<const char*, 3> axis_names = {"X", "Y", "Z"};

// Little-endian fields at a byte offset the caller has checked.
class Bytes {
 public:
  explicit Bytes(std::string_view data) : data_(data) {}
  std::size_t size() const { return data_.size(); }
  std::uint64_t unsigned_at(std::size_t offset, std::size_t width) const {
    std::uint64_t v = 0;
    for (std::size_t k = width; k-- > 0;) v = (v << 8) | static_cast<unsigned char>(data_[offset + k]);
    return v;
  }
  std::uint8_t u8(std::size_t offset) const { return static_cast<std::uint8_t>(unsigned_at(offset, 1)); }
  std::uint16_t u16(std::size_t offset) const { return static_cast<std::uint16_t>(unsigned_at(offset, 2)); }
  std::uint32_t u32(std::size_t offset) const { return static_cast<std::uint32_t>(unsigned_at(offset, 4)); }
  std::uint64_t u64(std::size_t offset) const { return unsigned_at(offset, 8); }
  std::int32_t i32(std::size_t offset) const { return static_cast<std::int32_t>(u32(offset)); }
  double f64(std::size_t offset) const { return std::bit_cast<double>(u64(offset)); }
  std::string_view text(std::size_t offset, std::size_t length) const { return data_.substr(offset, length); }

 private:
  std::string_view data_;
};

// A user id or WKT string: up to its first NUL.
std::string_view until_nul(std::string_view s) { return s.substr(0, s.find('\0')); }

class LasParser {
 public:
  LasParser(std::string_view data, const std::string& name, const LasReadOptions& options)
      : bytes_(data), name_(name), options_(options) {}

  PointTable run() {
    read_header();
    read_records();
    read_points();
    if (table_.empty()) {
      if (options_.classes.empty() || point_count_ == 0) throw ParseError(name_, 0, "no points in input");
      std::string classes;
      for (std::uint8_t c : options_.classes) {
        if (!classes.empty()) classes += ',';
        classes += std::to_string(c);
      }
      throw ParseError(name_, 0, "no points of class " + classes + " in input (" + std::to_string(point_count_) +
                                     " points read)");
    }
    return std::move(table_);
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& reason) const {
    throw ParseError(name_, 0, "byte " + std::to_string(offset) + ": " + reason);
  }

  void read_header() {
    if (bytes_.size() < 4 || bytes_.text(0, 4) != "LASF") fail(0, "not a LAS file (it does not start with 'LASF')");
    if (bytes_.size() < 227)
      fail(0, "truncated header: the file has " + std::to_string(bytes_.size()) + " bytes, a LAS header at least 227");
    const unsigned major = bytes_.u8(24), minor = bytes_.u8(25);
    if (major != 1 || minor > 4)
      fail(24, "LAS version " + std::to_string(major) + "." + std::to_string(minor) +
                   " is not supported (1.0 to 1.4 are)");
    minor_ = minor;
    const std::size_t needed = minor <= 2 ? 227 : minor == 3 ? 235 : 375;
    header_size_ = bytes_.u16(94);
    if (header_size_ < needed)
      fail(94, "header size " + std::to_string(header_size_) + " is smaller than the " + std::to_string(needed) +
                   " bytes of a LAS 1." + std::to_string(minor) + " header");
    if (bytes_.size() < header_size_)
      fail(0, "truncated header: the file has " + std::to_string(bytes_.size()) + " bytes, its header " +
                  std::to_string(header_size_));
    point_offset_ = bytes_.u32(96);
    if (point_offset_ < header_size_)
      fail(96, "point data offset " + std::to_string(point_offset_) + " lies inside the header (" +
                   std::to_string(header_size_) + " bytes)");
    if (point_offset_ > bytes_.size())
      fail(96, "point data offset " + std::to_string(point_offset_) + " lies past the end of the file (" +
                   std::to_string(bytes_.size()) + " bytes)");
    vlr_count_ = bytes_.u32(100);
    const unsigned format = bytes_.u8(104);
    if (format >= 128)
      fail(104, "point data format " + std::to_string(format) +
                    " is LAZ-compressed: decompress it first (laszip -i IN.laz -o OUT.las)");
    if (format >= minimum_record_length.size())
      fail(104, "point data format " + std::to_string(format) + " is not one of 0 to 10");
    format_ = format;
    record_length_ = bytes_.u16(105);
    if (record_length_ < minimum_record_length[format])
      fail(105, "point record length " + std::to_string(record_length_) + " is shorter than format " +
                    std::to_string(format) + " needs (" + std::to_string(minimum_record_length[format]) + " bytes)");
    const std::uint64_t legacy_count = bytes_.u32(107);
    point_count_ = legacy_count;
    if (minor == 4) {
      const std::uint64_t count64 = bytes_.u64(247);
      if (legacy_count != 0 && legacy_count != count64)
        fail(247, "the 64-bit point count " + std::to_string(count64) + " disagrees with the legacy count " +
                      std::to_string(legacy_count) + " at byte 107");
      point_count_ = count64;
    }
    for (std::size_t a = 0; a < 3; ++a) {
      scale_[a] = bytes_.f64(131 + 8 * a);
      offset_[a] = bytes_.f64(155 + 8 * a);
      if (!std::isfinite(scale_[a]) || scale_[a] == 0.0)
        fail(131 + 8 * a, std::string(axis_names[a]) + " scale factor " + format_double(scale_[a]) +
                              " is not a non-zero finite number");
      if (!std::isfinite(offset_[a]))
        fail(155 + 8 * a, std::string(axis_names[a]) + " offset " + format_double(offset_[a]) + " is not finite");
    }
  }

  void keep_if_wkt(std::string_view user, std::uint16_t record_id, std::size_t data_offset, std::size_t length) {
    if (until_nul(user) == "LASF_Projection" && record_id == wkt_record_id)
      table_.crs_wkt = std::string(until_nul(bytes_.text(data_offset, length)));
  }

  void read_records() {
    std::size_t at = header_size_;
    for (std::uint64_t k = 0; k < vlr_count_; ++k) {
      const std::string where = "variable length record " + std::to_string(k + 1) + " of " + std::to_string(vlr_count_);
      if (at + vlr_header_size > point_offset_)
        fail(at, where + " (a 54-byte header) runs past the point data offset " + std::to_string(point_offset_));
      const std::size_t length = bytes_.u16(at + 20);
      if (at + vlr_header_size + length > point_offset_)
        fail(at, where + " (54+" + std::to_string(length) + " bytes) runs past the point data offset " +
                     std::to_string(point_offset_));
      keep_if_wkt(bytes_.text(at + 2, 16), bytes_.u16(at + 18), at + vlr_header_size, length);
      at += vlr_header_size + length;
    }
    if (minor_ < 4) return;
    std::uint64_t evlr_at = bytes_.u64(235);
    const std::uint32_t evlr_count = bytes_.u32(243);
    for (std::uint32_t k = 0; k < evlr_count; ++k) {
      const std::string where =
          "extended variable length record " + std::to_string(k + 1) + " of " + std::to_string(evlr_count);
      if (evlr_at > bytes_.size() || bytes_.size() - evlr_at < evlr_header_size)
        fail(235, where + " runs past the end of the file (" + std::to_string(bytes_.size()) + " bytes)");
      const std::uint64_t length = bytes_.u64(evlr_at + 20);
      if (length > bytes_.size() - evlr_at - evlr_header_size)
        fail(235, where + " runs past the end of the file (" + std::to_string(bytes_.size()) + " bytes)");
      keep_if_wkt(bytes_.text(evlr_at + 2, 16), bytes_.u16(evlr_at + 18), evlr_at + evlr_header_size, length);
      evlr_at += evlr_header_size + length;
    }
  }

  void read_points() {
    const std::uint64_t available = bytes_.size() - point_offset_;
    if (point_count_ > available / record_length_)
      fail(point_offset_, "truncated point data: " + std::to_string(point_count_) + " records of " +
                              std::to_string(record_length_) + " bytes do not fit in the " +
                              std::to_string(available) + " bytes from here to the end");
    const std::size_t count = static_cast<std::size_t>(point_count_);
    bool keep_class[256] = {};
    for (std::uint8_t c : options_.classes) keep_class[c] = true;
    const bool filter = !options_.classes.empty();
    const std::size_t class_byte = format_ <= 5 ? 15 : 16;
    const std::uint8_t class_mask = format_ <= 5 ? 0x1F : 0xFF;
    if (!filter) table_.reserve(count);
    std::size_t at = point_offset_;
    for (std::size_t k = 0; k < count; ++k, at += record_length_) {
      if (filter && !keep_class[bytes_.u8(at + class_byte) & class_mask]) continue;
      std::array<double, 3> xyz;
      for (std::size_t a = 0; a < 3; ++a) {
        const std::int32_t raw = bytes_.i32(at + 4 * a);
        xyz[a] = raw * scale_[a] + offset_[a];
        // A huge scale factor or offset can overflow (found by fuzz_las).
        if (!std::isfinite(xyz[a]))
          fail(at + 4 * a, "record " + std::to_string(k + 1) + ": " + axis_names[a] + " " + std::to_string(raw) +
                               " * scale " + format_double(scale_[a]) + " + offset " + format_double(offset_[a]) +
                               " is not finite");
      }
      table_.x.push_back(xyz[0]);
      table_.y.push_back(xyz[1]);
      table_.z.push_back(xyz[2]);
      table_.source_line.push_back(k + 1);
    }
  }

  Bytes bytes_;
  const std::string& name_;
  const LasReadOptions& options_;
  PointTable table_;
  unsigned minor_ = 0;
  std::size_t header_size_ = 0;
  std::size_t point_offset_ = 0;
  std::uint64_t vlr_count_ = 0;
  unsigned format_ = 0;
  std::size_t record_length_ = 0;
  std::uint64_t point_count_ = 0;
  std::array<double, 3> scale_{}, offset_{};
};

}  // namespace

PointTable parse_las(std::string_view bytes, const std::string& name, const LasReadOptions& options) {
  return detail::guard_reader(name, [&] { return LasParser(bytes, name, options).run(); });
}

PointTable read_las(const std::filesystem::path& path, const LasReadOptions& options) {
  const std::string name = path.string();
  return detail::guard_reader(name, [&] {
    const std::string bytes = detail::read_whole_file(path);
    return LasParser(bytes, name, options).run();
  });
}

}  // namespace tin::io
