// LAS reader (las_reader.hpp): every input read whole and with a class filter.
#include "fuzz_target.hpp"
#include "tin_io/las_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = tin::fuzz::as_text(data, size);
  tin::fuzz::expect_result_or_parse_error(
      [&] { tin::fuzz::check_table(tin::io::parse_las(bytes, "fuzz.las")); });
  tin::fuzz::expect_result_or_parse_error(
      [&] { tin::fuzz::check_table(tin::io::parse_las(bytes, "fuzz.las", tin::io::LasReadOptions{{2, 9}})); });
  return 0;
}
