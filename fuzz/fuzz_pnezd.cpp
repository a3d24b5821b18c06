// PNEZD/PENZD reader (survey_reader.hpp), both orders on every input.
#include <sstream>
#include <string>

#include "fuzz_target.hpp"
#include "tin_io/survey_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = tin::fuzz::as_text(data, size);
  for (const auto order : {tin::io::SurveyOrder::pnezd, tin::io::SurveyOrder::penzd})
    tin::fuzz::expect_result_or_parse_error([&] {
      const tin::io::PointTable t = tin::io::parse_survey_points(text, "fuzz.txt", order);
      tin::fuzz::check_table(t);
      tin::fuzz::require(t.has_ids() && t.has_descriptions(), "survey points have ids and descriptions");
    });
  // Read in blocks from a stream: the same result as from memory.
  std::istringstream stream{std::string(text)};
  tin::fuzz::require_same_outcome(
      tin::fuzz::outcome_of([&] { return tin::io::parse_survey_points(text, "fuzz.txt", tin::io::SurveyOrder::pnezd); }),
      tin::fuzz::outcome_of([&] { return tin::io::read_survey_points(stream, "fuzz.txt", tin::io::SurveyOrder::pnezd); }));
  return 0;
}
