// What every fuzz target shares. A reader given arbitrary bytes must either
// return a well-formed result or throw tin::io::ParseError; anything else (a
// crash, another exception, a sanitizer report, a result that breaks the
// checks below) is a bug. An exception other than ParseError escapes
// LLVMFuzzerTestOneInput, which libFuzzer and the regression runner both
// report as a failure.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tin_io/errors.hpp"
#include "tin_io/point_table.hpp"

namespace tin::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Aborts (a finding) when a property that every result has is broken.
inline void require(bool property, const char* what) {
  if (!property) {
    std::fprintf(stderr, "fuzz property broken: %s\n", what);
    std::abort();
  }
}

// A point table as the readers promise it: columns of one length, at least
// one point, finite coordinates, ids and descriptions absent or complete.
inline void check_table(const io::PointTable& t) {
  require(!t.empty(), "a successful read has points");
  require(t.y.size() == t.x.size() && t.z.size() == t.x.size() && t.source_line.size() == t.x.size(),
          "coordinate columns have one length");
  require(t.id.empty() || t.id.size() == t.x.size(), "ids absent or one per point");
  require(t.description.empty() || t.description.size() == t.x.size(), "descriptions absent or one per point");
  for (std::size_t i = 0; i < t.size(); ++i)
    require(std::isfinite(t.x[i]) && std::isfinite(t.y[i]) && std::isfinite(t.z[i]), "coordinates are finite");
}

// Runs one read; ParseError is a normal outcome.
template <class F>
void expect_result_or_parse_error(F&& read) {
  try {
    read();
  } catch (const io::ParseError& e) {
    require(e.what()[0] != '\0', "a ParseError has a message");
  }
}

// What a read gave: the table, or the ParseError's message.
struct Outcome {
  std::optional<io::PointTable> table;
  std::string message;
};

template <class F>
Outcome outcome_of(F&& read) {
  try {
    return {read(), ""};
  } catch (const io::ParseError& e) {
    return {std::nullopt, e.what()};
  }
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// The memory reader and the piecewise one (a stream) agree: the same table
// bit for bit, or the same message.
inline void require_same_outcome(const Outcome& memory, const Outcome& stream) {
  require(memory.message == stream.message, "a stream read gives the message of a read from memory");
  if (!memory.table || !stream.table) return;
  const io::PointTable& a = *memory.table;
  const io::PointTable& b = *stream.table;
  require(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) && a.source_line == b.source_line &&
              a.id == b.id && a.description == b.description && a.crs_wkt == b.crs_wkt,
          "a stream read gives the table of a read from memory");
}

}  // namespace tin::fuzz
