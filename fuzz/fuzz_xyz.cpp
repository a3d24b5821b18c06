// XYZ/CSV reader (delimited_reader.hpp). The first byte chooses the column
// spec, so that headers, positional and by-reference columns all get fuzzed.
#include <array>
#include <sstream>
#include <string>

#include "fuzz_target.hpp"
#include "tin_io/delimited_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::array<const char*, 4> specs = {"", "x,y,z", "id,y,x,-,z,description", "x=x,y=2,z=elev,id=name"};
  if (size == 0) return 0;
  const char* spec = specs[data[0] % specs.size()];
  const std::string_view text = tin::fuzz::as_text(data + 1, size - 1);
  tin::fuzz::expect_result_or_parse_error([&] {
    const tin::io::ColumnSpec columns = *spec ? tin::io::parse_column_spec(spec) : tin::io::ColumnSpec{};
    tin::fuzz::check_table(tin::io::parse_delimited_points(text, "fuzz.xyz", columns));
  });
  // Read in blocks from a stream: the same result as from memory.
  const tin::io::ColumnSpec columns = *spec ? tin::io::parse_column_spec(spec) : tin::io::ColumnSpec{};
  std::istringstream stream{std::string(text)};
  tin::fuzz::require_same_outcome(
      tin::fuzz::outcome_of([&] { return tin::io::parse_delimited_points(text, "fuzz.xyz", columns); }),
      tin::fuzz::outcome_of([&] { return tin::io::read_delimited_points(stream, "fuzz.xyz", columns); }));
  return 0;
}
