// Internal: the pieces shared by the text readers (points, OFF, OBJ, PLY).
// Inputs are read whole into memory and scanned in place with string_views,
// and numbers are parsed with std::from_chars: exact (correctly rounded),
// locale-independent and much faster than iostreams or strtod.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <span>
#include <string>
#include <string_view>

namespace tin::io::detail {

// The whole content of a file. Throws ParseError(path, 0, "cannot open: ...")
// or ParseError(path, 0, "cannot read: ...").
std::string read_whole_file(const std::filesystem::path& path);
// The rest of a stream. Throws ParseError(name, 0, "cannot read: ...").
std::string read_whole_stream(std::istream& in, const std::string& name);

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

// Spaces, tabs and stray carriage returns separate fields.
constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim_blanks(std::string_view s);
// Drops everything from the first '#'.
std::string_view strip_hash_comment(std::string_view line);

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

// Text as it may appear in a message on a terminal: control bytes (C0, DEL,
// C1) and bytes that are not well-formed UTF-8 shown as \xNN, valid UTF-8
// (accents, non-Latin names) kept as it is. Every reader quotes input text
// through this, so no reader can send raw bytes of a binary file to a terminal.
std::string printable(std::string_view text);

// A token as it appears in error messages: single-quoted, printable() (so
// control and invalid bytes are shown as \xNN), long tokens cut to their
// first 40 bytes (not inside a UTF-8 character) followed by "...".
std::string quote(std::string_view token);

}  // namespace tin::io::detail
