#include "text_scan.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <new>
#include <cmath>
#include <system_error>

#include "tin_io/errors.hpp"

namespace tin::io::detail {
namespace {

std::string errno_text(int err) { return std::generic_category().message(err); }

// Closes the descriptor on every path out of read_whole_file.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

}  // namespace

std::string read_whole_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  int fd;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) throw ParseError(name, 0, "cannot open: " + errno_text(errno));
  const FdCloser closer{fd};

  struct stat st {};
  if (::fstat(fd, &st) != 0) throw ParseError(name, 0, "cannot open: " + errno_text(errno));
  // open() succeeds on a directory; say so rather than failing on read.
  if (S_ISDIR(st.st_mode)) throw ParseError(name, 0, "cannot open: " + errno_text(EISDIR));

  // The size is only a hint (pipes and /proc files report 0), so read to EOF.
  // One spare byte lets the final, empty read happen without growing.
  std::string data;
  data.resize(S_ISREG(st.st_mode) && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) + 1 : 65536);
  std::size_t used = 0;
  for (;;) {
    if (used == data.size()) data.resize(data.size() * 2);
    const ssize_t n = ::read(fd, data.data() + used, data.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ParseError(name, 0, "cannot read: " + errno_text(errno));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  data.resize(used);
  return data;
}

std::string read_whole_stream(std::istream& in, const std::string& name) {
  // Straight from the streambuf: the stream's exception mask (a caller may
  // have enabled failbit exceptions, which the normal end of input triggers)
  // must not turn into a foreign exception leaving the reader.
  if (in.bad() || in.rdbuf() == nullptr) throw ParseError(name, 0, "cannot read: input stream failed");
  std::string data;
  if (!in.good()) return data;  // already at its end
  std::streambuf& sb = *in.rdbuf();
  constexpr std::size_t chunk = 65536;
  try {
    for (;;) {
      const std::size_t used = data.size();
      data.resize(used + chunk);
      const auto got = static_cast<std::size_t>(sb.sgetn(data.data() + used, static_cast<std::streamsize>(chunk)));
      data.resize(used + got);
      if (got < chunk) break;  // sgetn only returns short at end of input
    }
  } catch (const std::bad_alloc&) {
    throw;
  } catch (...) {
    throw ParseError(name, 0, "cannot read: input stream failed");
  }
  try {
    in.setstate(std::ios::eofbit);
  } catch (const std::ios_base::failure&) {
    // The caller asked for an exception at eof; the input was read in full.
  }
  return data;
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

std::string quote(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  std::string out = "'";
  const std::size_t shown = token.size() > max_shown ? max_shown : token.size();
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c == 0x7f) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);  // bytes >= 0x80 kept: UTF-8 stays readable
    }
  }
  if (shown < token.size()) out += "...";
  out += '\'';
  return out;
}

}  // namespace tin::io::detail
