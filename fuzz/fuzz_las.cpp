// LAS reader (las_reader.hpp): every input read whole and with a class filter.
#include <sstream>
#include <string>

#include "fuzz_target.hpp"
#include "tin_io/las_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = tin::fuzz::as_text(data, size);
  tin::fuzz::expect_result_or_parse_error(
      [&] { tin::fuzz::check_table(tin::io::parse_las(bytes, "fuzz.las")); });
  tin::fuzz::expect_result_or_parse_error(
      [&] { tin::fuzz::check_table(tin::io::parse_las(bytes, "fuzz.las", tin::io::LasReadOptions{{2, 9}})); });
  // Forward only, its size known at its end: the same result as from memory,
  // unless its extended records lie before the end of its points (the one
  // refusal that only a stream gives, las_reader.hpp).
  std::istringstream stream{std::string(bytes)};
  const tin::fuzz::Outcome from_stream = tin::fuzz::outcome_of([&] { return tin::io::read_las(stream, "fuzz.las"); });
  if (from_stream.message.find(": a stream cannot go back to this byte") == std::string::npos)
    tin::fuzz::require_same_outcome(tin::fuzz::outcome_of([&] { return tin::io::parse_las(bytes, "fuzz.las"); }),
                                    from_stream);
  return 0;
}
