// Internal: the pieces shared by the text readers (points, OFF, OBJ, PLY).
// Point files and streams are read in blocks (FileLines); mesh files whole
// into memory. Both are scanned in place with string_views, and numbers are parsed with std::from_chars: exact (correctly rounded),
// locale-independent and much faster than iostreams or strtod.
#pragma once

#include <cstdint>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <istream>
#include <span>
#include <string>
#include <string_view>

namespace tin::io::detail {

// Opens a file (or pipe) for reading; size_hint is its size when it is a
// regular file, else 0. Throws ParseError(path, 0, "cannot open: ...") (also
// for a directory).
int open_for_reading(const std::filesystem::path& path, std::size_t& size_hint);
// read(2) that retries on EINTR; 0 at the end. Throws ParseError(name, 0,
// "cannot read: ...").
std::size_t read_some(int fd, char* to, std::size_t room, const std::string& name);
// Up to `room` bytes from the stream's buffer (not through the stream, whose
// exception mask plays no part); 0 at the end, which sets eofbit. Throws
// ParseError(name, 0, "cannot read: input stream failed") when the buffer
// throws.
std::size_t read_stream_some(std::istream& in, char* to, std::size_t room, const std::string& name);

// Lines of a buffer without their terminator. "\n" and "\r\n" both end a line;
// a last line without terminator counts. A UTF-8 byte order mark at the very
// start (spreadsheet exports write one) is skipped.
class LineReader {
 public:
  explicit LineReader(std::string_view text);
  bool next(std::string_view& line);
  // 1-based number of the line last returned by next().
  std::size_t line_number() const { return line_number_; }

 private:
  std::string_view rest_;
  std::size_t line_number_ = 0;
  bool done_ = false;
};

// An upper bound of the lines of a text: its line feeds plus one.
std::size_t count_lines(std::string_view text);

// The lines of a file or of a stream, read in blocks of 1 MiB, so that a
// reader holds one block (and the line that crosses its end) rather than the
// whole input: the same lines as LineReader gives for the whole content. A
// line stays valid until the next call to next().
// Throws ParseError(path, 0, "cannot open: ...") / "cannot read: ..."; for a
// stream, "cannot read: input stream failed" when it is bad or its buffer
// throws. A stream is read from its streambuf (its exception mask, which a
// caller may have set to throw at the end of input, plays no part) and is
// left with eofbit set.
class FileLines {
 public:
  explicit FileLines(const std::filesystem::path& path);
  FileLines(std::istream& in, const std::string& name);
  ~FileLines();
  FileLines(const FileLines&) = delete;
  FileLines& operator=(const FileLines&) = delete;

  bool next(std::string_view& line);
  // Instead of next(): all the whole lines read so far and not yet returned
  // (about a block), each ended by a line feed but perhaps the last one of
  // the input, carriage returns kept. Valid until the next call.
  bool next_lines(std::string_view& text);
  // The lines returned so far; the last one's 1-based number.
  std::size_t line_number() const { return line_number_; }
  // About how many lines the input has, from its size and its first block:
  // for reserving. Call before the first next().
  std::size_t estimated_lines();

  static constexpr std::size_t block_size = std::size_t{1} << 20;

 private:
  void refill();
  std::size_t read_block(char* to, std::size_t room);

  std::string name_;
  int fd_ = -1;
  std::istream* stream_ = nullptr;  // instead of fd_
  std::size_t size_ = 0;  // 0 when unknown (a pipe, a stream)
  std::string buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the unread part of buffer_
  bool eof_ = false;
  bool at_start_ = true;  // a byte order mark is still possible
  std::size_t line_number_ = 0;
};

// Spaces, tabs and stray carriage returns separate fields.
constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim_blanks(std::string_view s);
// ASCII letters to lower case, other bytes kept (names in headers, extensions).
std::string ascii_lower(std::string_view s);
// Drops everything from the first '#'.
std::string_view strip_hash_comment(std::string_view line);

// Delimited text fields, one after the other. A separator is a run of blanks
// holding at most one ',' or ';' (so "1 2", "1,2", "1 ; 2" and "1\t2" all
// give two fields). A ',' or ';' with no field on one of its sides is an
// empty field, which the point readers reject: an empty CSV cell is missing
// data, and closing the gap would shift the columns.
class FieldCursor {
 public:
  enum class Step { field, end, empty_field };

  explicit FieldCursor(std::string_view line) : line_(line) { skip_blanks(); }

  Step next(std::string_view& field) {
    if (pending_empty_) return Step::empty_field;
    const std::size_t n = line_.size();
    if (i_ == n) return Step::end;
    const std::size_t start = i_;
    while (i_ < n && !is_delimiter(line_[i_]) && !is_blank(line_[i_])) ++i_;
    if (i_ == start) return Step::empty_field;  // a delimiter where a field should be
    field = line_.substr(start, i_ - start);
    skip_blanks();
    if (i_ < n && is_delimiter(line_[i_])) {
      ++i_;
      skip_blanks();
      if (i_ == n) pending_empty_ = true;  // a trailing delimiter
    }
    return Step::field;
  }

  // What follows the separator after the last field returned (a survey
  // point's description), without trailing blanks.
  std::string_view rest() const { return trim_blanks(line_.substr(i_)); }

  static constexpr bool is_delimiter(char c) { return c == ',' || c == ';'; }

 private:
  void skip_blanks() {
    while (i_ < line_.size() && is_blank(line_[i_])) ++i_;
  }

  std::string_view line_;
  std::size_t i_ = 0;
  bool pending_empty_ = false;
};

// "\"name\"" -> "name": spreadsheets quote header cells and sometimes numbers.
constexpr std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

// Splits on runs of blanks. Stores at most out.size() fields and returns the
// total number of fields, so that callers can report a wrong count.
std::size_t split_blank_fields(std::string_view line, std::span<std::string_view> out);

enum class NumberStatus { ok, not_a_number, not_finite, out_of_range };

// The whole token must be a decimal number (a leading '+' is accepted, which
// from_chars alone does not do). Values whose magnitude is too large, or too
// small to be distinguished from zero, are out_of_range; "inf", "nan" and
// the like are not_finite.
NumberStatus parse_double(std::string_view token, double& value);

// The ParseError reason for a status other than ok, e.g.
// "'abc' is not a number", "z coordinate 'nan' is not finite",
// "x coordinate '1e999' is out of double range". `what` names the value
// ("z coordinate"); it is not used for not_a_number.
std::string number_reason(NumberStatus status, std::string_view token, std::string_view what);

// A non-negative decimal integer (no sign, no fraction, no exponent) that fits
// in 64 bits.
bool parse_uint(std::string_view token, std::uint64_t& value);

// ParseError(name, 0, "out of memory while reading points").
[[noreturn]] void throw_out_of_memory(const std::string& name);

// Text as it may appear in a message on a terminal: control bytes (C0, DEL,
// C1) and bytes that are not well-formed UTF-8 shown as \xNN, valid UTF-8
// (accents, non-Latin names) kept as it is. Every reader quotes input text
// through this, so no reader can send raw bytes of a binary file to a terminal.
std::string printable(std::string_view text);

// A token as it appears in error messages: single-quoted, printable() (so
// control and invalid bytes are shown as \xNN), long tokens cut to their
// first 40 bytes (not inside a UTF-8 character) followed by "...".
std::string quote(std::string_view token);

// Runs a reader and keeps the promise that only ParseError leaves it, also
// when the input does not fit in memory.
template <class F>
auto guard_reader(const std::string& name, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw_out_of_memory(name);
  } catch (const std::length_error&) {
    throw_out_of_memory(name);
  }
}

}  // namespace tin::io::detail
