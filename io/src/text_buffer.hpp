// Internal: fast appending of numbers to an output buffer. Writers build their
// text with std::to_chars into a std::string and hand it to the stream in large
// blocks, because iostream formatting per number is several times slower and
// its output depends on stream flags and the locale.
#pragma once

#include <array>
#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>

namespace tin::io::detail {

// Longest shortest-round-trip double ("-2.2250738585072014e-308") is 24 chars.
inline constexpr std::size_t max_double_chars = 32;

inline void append_double(std::string& out, double v) {
  std::array<char, max_double_chars> buf;
  // No precision argument: the shortest text that round-trips exactly.
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), result.ptr);
}

inline void append_uint(std::string& out, std::uint64_t v) {
  std::array<char, 24> buf;
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), result.ptr);
}

// Accumulates text and passes it to the stream in blocks of about 1 MiB. A
// full block is written on a thread of its own while the caller fills the
// next: the kernel's copy of a large file into its cache (about a third of a
// second for the 500 MB of a 10^7-point PLY) then overlaps the formatting.
// The stream is touched by one thread at a time: the caller's thread only
// after the block in flight is done (flush() waits for it).
class BlockWriter {
 public:
  explicit BlockWriter(std::ostream& os) : os_(os) {
    buf_.reserve(capacity);
    in_flight_.reserve(capacity);
  }
  BlockWriter(const BlockWriter&) = delete;
  BlockWriter& operator=(const BlockWriter&) = delete;
  ~BlockWriter() { wait(); }

  std::string& buffer() { return buf_; }
  // Bytes that fit in the buffer before it outgrows its reserve.
  std::size_t room() const { return buf_.size() < capacity ? capacity - buf_.size() : 0; }

  // Call after each record; hands the block over once it is full. Returns
  // false once the stream has failed, so callers can stop early.
  bool maybe_flush() {
    if (buf_.size() >= block_size) hand_over();
    return !failed_;
  }

  // Writes out what is buffered, and waits until the stream has it.
  void flush() {
    hand_over();
    wait();
  }

 private:
  static constexpr std::size_t block_size = std::size_t{1} << 20;
  static constexpr std::size_t capacity = block_size + 256;  // Reserved by both buffers.

  void wait() {
    if (!writer_.joinable()) return;
    writer_.join();  // Its writes, and write_threw_, are seen from here on.
    if (write_threw_ || !os_) failed_ = true;
  }
  void hand_over() {
    wait();
    if (buf_.empty() || failed_) {
      buf_.clear();
      return;
    }
    std::swap(buf_, in_flight_);
    buf_.clear();
    writer_ = std::thread([this] {
      try {
        os_.write(in_flight_.data(), static_cast<std::streamsize>(in_flight_.size()));
      } catch (...) {
        write_threw_ = true;  // A stream set to throw: failed all the same.
      }
    });
  }

  std::ostream& os_;
  std::string buf_;        // Being filled by the caller.
  std::string in_flight_;  // Being written by writer_.
  std::thread writer_;
  bool write_threw_ = false;  // Set by writer_ only, read after joining it.
  bool failed_ = false;       // Read and set by the caller's thread only.
};

}  // namespace tin::io::detail
