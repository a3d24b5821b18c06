#include "text_scan.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <new>
#include <cmath>
#include <system_error>

#include "tin_io/errors.hpp"
#include "tin_io/whole_file.hpp"

namespace tin::io::detail {
namespace {

std::string errno_text(int err) { return std::generic_category().message(err); }

// Closes the descriptor on every path out of read_whole_file.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

}  // namespace

// Opens a regular file (or pipe) for reading; throws "cannot open: ...".
int open_for_reading(const std::filesystem::path& path, std::size_t& size_hint) {
  const std::string name = path.string();
  int fd;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) throw ParseError(name, 0, "cannot open: " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw ParseError(name, 0, "cannot open: " + errno_text(err));
  }
  // open() succeeds on a directory; say so rather than failing on read.
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw ParseError(name, 0, "cannot open: " + errno_text(EISDIR));
  }
  size_hint = S_ISREG(st.st_mode) && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
  return fd;
}

// read() that retries on EINTR; throws "cannot read: ...".
std::size_t read_some(int fd, char* to, std::size_t room, const std::string& name) {
  for (;;) {
    const ssize_t n = ::read(fd, to, room);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno != EINTR) throw ParseError(name, 0, "cannot read: " + errno_text(errno));
  }
}

std::size_t read_stream_some(std::istream& in, char* to, std::size_t room, const std::string& name) {
  std::streamsize got = 0;
  try {
    got = in.rdbuf()->sgetn(to, static_cast<std::streamsize>(room));
  } catch (const std::bad_alloc&) {
    throw;
  } catch (...) {
    throw ParseError(name, 0, "cannot read: input stream failed");
  }
  if (got > 0) return static_cast<std::size_t>(got);
  try {
    in.setstate(std::ios::eofbit);
  } catch (const std::ios_base::failure&) {
    // The caller asked for an exception at eof; the input was read in full.
  }
  return 0;
}


std::size_t count_lines(std::string_view text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

FileLines::FileLines(const std::filesystem::path& path) : name_(path.string()) {
  fd_ = open_for_reading(path, size_);
  buffer_.resize(block_size);
}

FileLines::FileLines(std::istream& in, const std::string& name) : name_(name), stream_(&in) {
  if (in.bad() || in.rdbuf() == nullptr) throw ParseError(name_, 0, "cannot read: input stream failed");
  eof_ = !in.good();  // already at its end
  buffer_.resize(block_size);
}

FileLines::~FileLines() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t FileLines::estimated_lines() {
  if (end_ == 0 && !eof_) refill();
  const std::string_view first(buffer_.data() + begin_, end_ - begin_);
  const auto newlines = static_cast<std::size_t>(std::count(first.begin(), first.end(), '\n'));
  if (size_ == 0 || newlines == 0) return newlines + 1;
  // Lines in the first block, scaled to the file, plus a little for variation.
  return static_cast<std::size_t>(static_cast<double>(size_) / static_cast<double>(first.size()) *
                                  static_cast<double>(newlines) * 1.05) + 16;
}

std::size_t FileLines::read_block(char* to, std::size_t room) {
  return stream_ ? read_stream_some(*stream_, to, room, name_) : read_some(fd_, to, room, name_);
}

void FileLines::refill() {
  // Keep the unfinished line, at the front; grow when it fills the buffer.
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
  const std::size_t n = eof_ ? 0 : read_block(buffer_.data() + end_, buffer_.size() - end_);
  if (n == 0) eof_ = true;
  end_ += n;
  if (at_start_ && (end_ >= 3 || eof_)) {
    at_start_ = false;
    if (std::string_view(buffer_.data(), end_).starts_with("\xEF\xBB\xBF")) begin_ = 3;
  }
}

bool FileLines::next(std::string_view& line) {
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const std::size_t available = end_ - begin_;
    if (!at_start_) {
      if (const void* nl = std::memchr(start, '\n', available)) {
        const auto length = static_cast<std::size_t>(static_cast<const char*>(nl) - start);
        line = std::string_view(start, length);
        begin_ += length + 1;
        break;
      }
      if (eof_) {
        if (available == 0) return false;
        line = std::string_view(start, available);
        begin_ = end_;
        break;
      }
    }
    refill();
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++line_number_;
  return true;
}

bool FileLines::next_lines(std::string_view& text) {
  for (;;) {
    const std::string_view unread(buffer_.data() + begin_, end_ - begin_);
    if (!at_start_) {
      if (const std::size_t last = unread.rfind('\n'); last != std::string_view::npos) {
        text = unread.substr(0, last + 1);
        break;
      }
      if (eof_) {
        if (unread.empty()) return false;
        text = unread;
        break;
      }
    }
    refill();
  }
  begin_ += text.size();
  line_number_ += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + (text.back() != '\n');
  return true;
}

LineReader::LineReader(std::string_view text) : rest_(text) {
  if (rest_.starts_with("\xEF\xBB\xBF")) rest_.remove_prefix(3);
}

bool LineReader::next(std::string_view& line) {
  if (done_) return false;
  const std::size_t nl = rest_.find('\n');
  if (nl == std::string_view::npos) {
    done_ = true;
    if (rest_.empty()) return false;  // the file ended with a terminator
    line = rest_;
  } else {
    line = rest_.substr(0, nl);
    rest_.remove_prefix(nl + 1);
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++line_number_;
  return true;
}

std::string_view trim_blanks(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_blank(s[b])) ++b;
  while (e > b && is_blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string_view strip_hash_comment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

std::size_t split_blank_fields(std::string_view line, std::span<std::string_view> out) {
  std::size_t count = 0;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    while (i < n && is_blank(line[i])) ++i;
    if (i == n) return count;
    const std::size_t start = i;
    while (i < n && !is_blank(line[i])) ++i;
    if (count < out.size()) out[count] = line.substr(start, i - start);
    ++count;
  }
}

NumberStatus parse_double(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  // from_chars follows strtod but without the '+' sign; accept "+1.5" (not
  // "+-1.5", which from_chars would then read as negative).
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') ++first;
  double v;
  const auto result = std::from_chars(first, last, v, std::chars_format::general);
  // A number followed by anything ("1.5m", "0x10", "1e") is not a number.
  if (result.ptr != last) return NumberStatus::not_a_number;
  if (result.ec == std::errc::result_out_of_range) return NumberStatus::out_of_range;
  if (result.ec != std::errc{}) return NumberStatus::not_a_number;
  if (!std::isfinite(v)) return NumberStatus::not_finite;
  value = v;
  return NumberStatus::ok;
}

std::string number_reason(NumberStatus status, std::string_view token, std::string_view what) {
  switch (status) {
    case NumberStatus::not_finite:
      return std::string(what) + " " + quote(token) + " is not finite";
    case NumberStatus::out_of_range:
      return std::string(what) + " " + quote(token) + " is out of double range";
    case NumberStatus::ok:
    case NumberStatus::not_a_number:
      break;
  }
  return quote(token) + " is not a number";
}

bool parse_uint(std::string_view token, std::uint64_t& value) {
  if (token.empty() || token[0] < '0' || token[0] > '9') return false;
  std::uint64_t v;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), v);
  if (result.ec != std::errc{} || result.ptr != token.data() + token.size()) return false;
  value = v;
  return true;
}

void throw_out_of_memory(const std::string& name) {
  throw ParseError(name, 0, "out of memory while reading points");
}

namespace {

// Length of the well-formed UTF-8 sequence at the start of s (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF), or 0.
std::size_t utf8_sequence_length(std::string_view s) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = byte(0);
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;  // bounds of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, low = c == 0xE0 ? 0xA0 : 0x80, high = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, low = c == 0xF0 ? 0x90 : 0x80, high = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (s.size() < n || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  // U+0080..U+009F are control characters too.
  if (n == 2 && c == 0xC2 && byte(1) <= 0x9F) return 0;
  return n;
}

}  // namespace

std::string printable(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    const std::size_t n = c >= 0x80 ? utf8_sequence_length(text.substr(i)) : 0;
    if (n > 0) {  // Well-formed UTF-8 stays readable.
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
    ++i;
  }
  return out;
}

std::string quote(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  std::size_t shown = token.size() > max_shown ? max_shown : token.size();
  // Not in the middle of a UTF-8 sequence: back up over continuation bytes.
  for (int backed = 0; shown < token.size() && backed < 3 && shown > 0 &&
                      (static_cast<unsigned char>(token[shown]) & 0xC0) == 0x80;
       ++backed)
    --shown;
  std::string out = "'";
  out += printable(token.substr(0, shown));
  if (shown < token.size()) out += "...";
  out += '\'';
  return out;
}

}  // namespace tin::io::detail

namespace tin::io {

std::string read_whole_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::size_t size_hint = 0;
  const detail::FdCloser closer{detail::open_for_reading(path, size_hint)};
  const int fd = closer.fd;

  // The size is only a hint (pipes and /proc files report 0), so read to EOF.
  // One spare byte lets the final, empty read happen without growing.
  std::string data;
  data.resize(size_hint > 0 ? size_hint + 1 : 65536);
  std::size_t used = 0;
  for (;;) {
    if (used == data.size()) data.resize(data.size() * 2);
    const std::size_t n = detail::read_some(fd, data.data() + used, data.size() - used, name);
    if (n == 0) break;
    used += n;
  }
  data.resize(used);
  return data;
}

}  // namespace tin::io
