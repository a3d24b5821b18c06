#include "tin_io/las_reader.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <system_error>
#include <utility>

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

// Where the bytes come from: the parser asks for ranges and gets fewer bytes
// only at the end of the input. A view stays valid until the next read.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::string_view read(std::uint64_t offset, std::size_t length) = 0;
  // The whole size: known for files and memory, for a stream once read to
  // its end.
  virtual std::optional<std::uint64_t> size() const = 0;
};

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::string_view data) : data_(data) {}
  std::string_view read(std::uint64_t offset, std::size_t length) override {
    if (offset >= data_.size()) return {};
    return data_.substr(static_cast<std::size_t>(offset), length);
  }
  std::optional<std::uint64_t> size() const override { return data_.size(); }

 private:
  std::string_view data_;
};

// A file (pread at any offset) or a stream (forward only: skipped bytes are
// read and dropped), through one buffer.
class ReadSource final : public ByteSource {
 public:
  ReadSource(const std::filesystem::path& path, const std::string& name) : name_(name) {
    std::size_t size_hint = 0;
    fd_ = detail::open_for_reading(path, size_hint);
    if (size_hint > 0) size_ = size_hint;  // else a pipe, or empty: read to the end
  }
  ReadSource(std::istream& in, const std::string& name) : name_(name), stream_(&in) {
    if (in.bad() || in.rdbuf() == nullptr) throw ParseError(name_, 0, "cannot read: input stream failed");
    at_end_ = !in.good();
  }
  ~ReadSource() override {
    if (fd_ >= 0) ::close(fd_);
  }
  ReadSource(const ReadSource&) = delete;
  ReadSource& operator=(const ReadSource&) = delete;

  std::optional<std::uint64_t> size() const override {
    if (size_) return size_;
    if (at_end_) return position_;
    return std::nullopt;
  }

  std::string_view read(std::uint64_t offset, std::size_t length) override {
    if (size_) {  // a regular file: any offset
      if (offset >= *size_) return {};
      length = static_cast<std::size_t>(std::min<std::uint64_t>(length, *size_ - offset));
      buffer_.resize(length);
      std::size_t got = 0;
      while (got < length) {
        const ssize_t n = ::pread(fd_, buffer_.data() + got, length - got, static_cast<off_t>(offset + got));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw ParseError(name_, 0, "cannot read: " + std::generic_category().message(errno));
        if (n == 0) break;  // shrunk since fstat
        got += static_cast<std::size_t>(n);
      }
      return std::string_view(buffer_.data(), got);
    }
    if (offset < position_)
      throw ParseError(name_, 0, "byte " + std::to_string(offset) + ": a stream cannot go back to this byte (read up to byte " +
                                     std::to_string(position_) + "); read the LAS file from a file");
    while (position_ < offset && !at_end_) {  // skip forward
      buffer_.resize(std::size_t{1} << 16);
      position_ += sequential(buffer_.data(), static_cast<std::size_t>(
                                                  std::min<std::uint64_t>(buffer_.size(), offset - position_)));
    }
    // In pieces, so that a length the input does not have (a corrupt
    // header's claim) costs no more memory than the bytes that come.
    buffer_.clear();
    while (buffer_.size() < length && !at_end_) {
      const std::size_t before = buffer_.size();
      const std::size_t piece = std::min(length - before, std::size_t{1} << 20);
      buffer_.resize(before + piece);
      buffer_.resize(before + sequential(buffer_.data() + before, piece));
    }
    position_ += buffer_.size();
    return buffer_;
  }

 private:
  // Some bytes from the pipe or stream; 0 (and at_end_) at its end.
  std::size_t sequential(char* to, std::size_t room) {
    const std::size_t n =
        stream_ ? detail::read_stream_some(*stream_, to, room, name_) : detail::read_some(fd_, to, room, name_);
    if (n == 0) at_end_ = true;
    return n;
  }

  const std::string& name_;
  int fd_ = -1;
  std::istream* stream_ = nullptr;
  std::optional<std::uint64_t> size_;
  std::uint64_t position_ = 0;  // streams and pipes: bytes consumed
  bool at_end_ = false;
  std::string buffer_;
};

// Point records are parsed this many bytes' worth of whole records at a time.
constexpr std::size_t chunk_bytes = std::size_t{1} << 20;

class LasParser {
 public:
  LasParser(ByteSource& source, const std::string& name, const LasReadOptions& options)
      : source_(source), name_(name), options_(options) {}

  PointTable run() {
    read_header();
    read_records();
    read_points();
    read_extended_records();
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
  [[noreturn]] void fail(std::uint64_t offset, const std::string& reason) const {
    throw ParseError(name_, 0, "byte " + std::to_string(offset) + ": " + reason);
  }

  // The input's size for a message; a stream is read to its end for it, so
  // that its messages are a file's.
  std::uint64_t file_size() {
    if (!source_.size()) source_.read(std::numeric_limits<std::uint64_t>::max(), 0);
    return *source_.size();
  }

  void read_header() {
    // The 1.0 header first, then what the version adds: a stream must not
    // be read past the header before its size is known.
    header_ = std::string(source_.read(0, 227));
    if (header_.size() < 4 || std::string_view(header_).substr(0, 4) != "LASF")
      fail(0, "not a LAS file (it does not start with 'LASF')");
    if (header_.size() < 227)
      fail(0, "truncated header: the file has " + std::to_string(header_.size()) + " bytes, a LAS header at least 227");
    const unsigned major = static_cast<unsigned char>(header_[24]), minor = static_cast<unsigned char>(header_[25]);
    if (major != 1 || minor > 4)
      fail(24, "LAS version " + std::to_string(major) + "." + std::to_string(minor) +
                   " is not supported (1.0 to 1.4 are)");
    minor_ = minor;
    const std::size_t needed = minor <= 2 ? 227 : minor == 3 ? 235 : 375;
    const Bytes bytes(header_);
    header_size_ = bytes.u16(94);
    if (header_size_ < needed)
      fail(94, "header size " + std::to_string(header_size_) + " is smaller than the " + std::to_string(needed) +
                   " bytes of a LAS 1." + std::to_string(minor) + " header");
    if (needed > 227) {
      header_ += source_.read(227, needed - 227);
      if (header_.size() < needed) truncated_header();  // only a 1.3 or 1.4 header can be cut here
    }
    const Bytes full(header_);
    read_header_fields(full);
  }

  void read_header_fields(const Bytes& bytes) {
    point_offset_ = bytes.u32(96);
    const std::optional<std::uint64_t> size = source_.size();
    // A stream learns its size by reading: the rest of the header and the
    // records before the points are read here, so that a cut in them is
    // reported where a file's size reports it, before the fields below.
    if (!size && header_size_ > header_.size()) {
      const std::size_t rest = header_size_ - header_.size();
      if (source_.read(header_.size(), rest).size() < rest) truncated_header();
    }
    if (size && *size < header_size_) truncated_header();
    if (point_offset_ < header_size_)
      fail(96, "point data offset " + std::to_string(point_offset_) + " lies inside the header (" +
                   std::to_string(header_size_) + " bytes)");
    if (size && point_offset_ > *size) offset_past_end();
    records_ = std::string(source_.read(header_size_, point_offset_ - header_size_));
    if (records_.size() < point_offset_ - header_size_) offset_past_end();  // a stream's or a shrunk file's end
    vlr_count_ = bytes.u32(100);
    const unsigned format = bytes.u8(104);
    if (format >= 128)
      fail(104, "point data format " + std::to_string(format) +
                    " is LAZ-compressed: decompress it first (laszip -i IN.laz -o OUT.las)");
    if (format >= minimum_record_length.size())
      fail(104, "point data format " + std::to_string(format) + " is not one of 0 to 10");
    format_ = format;
    record_length_ = bytes.u16(105);
    if (record_length_ < minimum_record_length[format])
      fail(105, "point record length " + std::to_string(record_length_) + " is shorter than format " +
                    std::to_string(format) + " needs (" + std::to_string(minimum_record_length[format]) + " bytes)");
    const std::uint64_t legacy_count = bytes.u32(107);
    point_count_ = legacy_count;
    if (minor_ == 4) {
      const std::uint64_t count64 = bytes.u64(247);
      if (legacy_count != 0 && legacy_count != count64)
        fail(247, "the 64-bit point count " + std::to_string(count64) + " disagrees with the legacy count " +
                      std::to_string(legacy_count) + " at byte 107");
      point_count_ = count64;
      evlr_at_ = bytes.u64(235);
      evlr_count_ = bytes.u32(243);
    }
    for (std::size_t a = 0; a < 3; ++a) {
      scale_[a] = bytes.f64(131 + 8 * a);
      offset_[a] = bytes.f64(155 + 8 * a);
      if (!std::isfinite(scale_[a]) || scale_[a] == 0.0)
        fail(131 + 8 * a, std::string(axis_names[a]) + " scale factor " + format_double(scale_[a]) +
                              " is not a non-zero finite number");
      if (!std::isfinite(offset_[a]))
        fail(155 + 8 * a, std::string(axis_names[a]) + " offset " + format_double(offset_[a]) + " is not finite");
    }
  }

  [[noreturn]] void truncated_header() {
    fail(0, "truncated header: the file has " + std::to_string(file_size()) + " bytes, its header " +
                std::to_string(header_size_));
  }
  [[noreturn]] void offset_past_end() {
    fail(96, "point data offset " + std::to_string(point_offset_) + " lies past the end of the file (" +
                 std::to_string(file_size()) + " bytes)");
  }

  void keep_if_wkt(std::string_view user, std::uint16_t record_id, std::string_view data) {
    if (until_nul(user) == "LASF_Projection" && record_id == wkt_record_id)
      table_.crs_wkt = std::string(until_nul(data));
  }

  // The variable length records between the header and the point data.
  void read_records() {
    const std::string_view region = records_;
    const Bytes bytes(region);
    std::size_t at = 0;  // in region; the file's offset is header_size_ + at
    const std::size_t end = region.size();
    for (std::uint64_t k = 0; k < vlr_count_; ++k) {
      const std::string where = "variable length record " + std::to_string(k + 1) + " of " + std::to_string(vlr_count_);
      if (at + vlr_header_size > end)
        fail(header_size_ + at,
             where + " (a 54-byte header) runs past the point data offset " + std::to_string(point_offset_));
      const std::size_t length = bytes.u16(at + 20);
      if (at + vlr_header_size + length > end)
        fail(header_size_ + at, where + " (54+" + std::to_string(length) + " bytes) runs past the point data offset " +
                                    std::to_string(point_offset_));
      keep_if_wkt(bytes.text(at + 2, 16), bytes.u16(at + 18), bytes.text(at + vlr_header_size, length));
      at += vlr_header_size + length;
    }
  }

  // LAS 1.4's extended records, which follow the point data.
  void read_extended_records() {
    constexpr std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t at = evlr_at_;
    for (std::uint32_t k = 0; k < evlr_count_; ++k) {
      const std::string where =
          "extended variable length record " + std::to_string(k + 1) + " of " + std::to_string(evlr_count_);
      auto past_end = [&] { fail(235, where + " runs past the end of the file (" + std::to_string(file_size()) + " bytes)"); };
      const std::string head(source_.read(at, evlr_header_size));
      if (head.size() < evlr_header_size) past_end();
      const Bytes bytes(head);
      const std::uint64_t length = bytes.u64(20);
      const std::optional<std::uint64_t> size = source_.size();
      if (length > most - at - evlr_header_size || (size && length > *size - at - evlr_header_size)) past_end();
      const bool wkt = until_nul(bytes.text(2, 16)) == "LASF_Projection" && bytes.u16(18) == wkt_record_id;
      if (wkt) {
        if (length > std::numeric_limits<std::size_t>::max() / 2) past_end();
        const std::string_view data = source_.read(at + evlr_header_size, static_cast<std::size_t>(length));
        if (data.size() < length) past_end();
        keep_if_wkt(bytes.text(2, 16), bytes.u16(18), data);
      } else if (!size && length > 0 && source_.read(at + evlr_header_size + length - 1, 1).empty()) {
        past_end();  // A stream's size is only known at its end: is the record's last byte there?
      }
      at += evlr_header_size + length;
    }
  }

  [[noreturn]] void truncated_points() {
    const std::uint64_t available = file_size() - point_offset_;
    fail(point_offset_, "truncated point data: " + std::to_string(point_count_) + " records of " +
                            std::to_string(record_length_) + " bytes do not fit in the " +
                            std::to_string(available) + " bytes from here to the end");
  }

  void read_points() {
    const std::optional<std::uint64_t> size = source_.size();
    if (size && point_count_ > (*size - point_offset_) / record_length_) truncated_points();
    bool keep_class[256] = {};
    for (std::uint8_t c : options_.classes) keep_class[c] = true;
    const bool filter = !options_.classes.empty();
    const std::size_t class_byte = format_ <= 5 ? 15 : 16;
    const std::uint8_t class_mask = format_ <= 5 ? 0x1F : 0xFF;
    // A stream's count is only a claim until the records are there.
    if (!filter && size) table_.reserve(static_cast<std::size_t>(point_count_));
    const std::size_t records_per_chunk = std::max<std::size_t>(1, chunk_bytes / record_length_);
    // A stream's first bad record waits until all its records are known to
    // be there: a file with too few records says so before any record.
    std::optional<std::pair<std::uint64_t, std::string>> bad_record;
    for (std::uint64_t first = 0; first < point_count_; first += records_per_chunk) {
      const std::size_t records = static_cast<std::size_t>(std::min<std::uint64_t>(records_per_chunk, point_count_ - first));
      const std::uint64_t chunk_offset = point_offset_ + first * record_length_;
      const std::string_view chunk = source_.read(chunk_offset, records * record_length_);
      if (chunk.size() < records * record_length_) truncated_points();
      const Bytes bytes(chunk);
      std::size_t at = 0;
      for (std::size_t r = 0; r < records && !bad_record; ++r, at += record_length_) {
        if (filter && !keep_class[bytes.u8(at + class_byte) & class_mask]) continue;
        const std::uint64_t k = first + r;
        std::array<double, 3> xyz;
        for (std::size_t a = 0; a < 3 && !bad_record; ++a) {
          const std::int32_t raw = bytes.i32(at + 4 * a);
          xyz[a] = raw * scale_[a] + offset_[a];
          // A huge scale factor or offset can overflow (found by fuzz_las).
          if (!std::isfinite(xyz[a]))
            bad_record.emplace(chunk_offset + at + 4 * a,
                               "record " + std::to_string(k + 1) + ": " + axis_names[a] + " " + std::to_string(raw) +
                                   " * scale " + format_double(scale_[a]) + " + offset " + format_double(offset_[a]) +
                                   " is not finite");
        }
        if (bad_record && size) fail(bad_record->first, bad_record->second);
        if (bad_record) break;
        table_.x.push_back(xyz[0]);
        table_.y.push_back(xyz[1]);
        table_.z.push_back(xyz[2]);
        table_.source_line.push_back(k + 1);
      }
    }
    if (bad_record) fail(bad_record->first, bad_record->second);
  }

  ByteSource& source_;
  const std::string& name_;
  const LasReadOptions& options_;
  std::string header_;
  std::string records_;  // the variable length records: the bytes between the header and the points
  PointTable table_;
  unsigned minor_ = 0;
  std::size_t header_size_ = 0;
  std::size_t point_offset_ = 0;
  std::uint64_t vlr_count_ = 0;
  unsigned format_ = 0;
  std::size_t record_length_ = 0;
  std::uint64_t point_count_ = 0;
  std::uint64_t evlr_at_ = 0;
  std::uint32_t evlr_count_ = 0;
  std::array<double, 3> scale_{}, offset_{};
};

}  // namespace

PointTable parse_las(std::string_view bytes, const std::string& name, const LasReadOptions& options) {
  return detail::guard_reader(name, [&] {
    MemorySource source(bytes);
    return LasParser(source, name, options).run();
  });
}

PointTable read_las(std::istream& in, const std::string& name, const LasReadOptions& options) {
  return detail::guard_reader(name, [&] {
    ReadSource source(in, name);
    return LasParser(source, name, options).run();
  });
}

PointTable read_las(const std::filesystem::path& path, const LasReadOptions& options) {
  const std::string name = path.string();
  return detail::guard_reader(name, [&] {
    ReadSource source(path, name);
    return LasParser(source, name, options).run();
  });
}

}  // namespace tin::io
