#include "tin_io/survey_reader.hpp"

#include <algorithm>
#include <array>

#include "text_scan.hpp"
#include "tin_io/errors.hpp"

namespace tin::io {
namespace {

using detail::NumberStatus;

PointTable parse_impl(std::string_view text, const std::string& name, SurveyOrder order) {
  // Where the file's second and third fields go: slot 0 is the easting.
  const bool northing_first = order == SurveyOrder::pnezd;
  const std::array<std::string_view, 3> value_names =
      northing_first ? std::array<std::string_view, 3>{"northing", "easting", "elevation"}
                     : std::array<std::string_view, 3>{"easting", "northing", "elevation"};
  const std::string expected = northing_first ? "expected point number, northing, easting and elevation, found "
                                              : "expected point number, easting, northing and elevation, found ";

  PointTable table;
  const auto lines_upper = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  table.reserve(lines_upper);
  table.id.reserve(lines_upper);
  table.description.reserve(lines_upper);

  detail::LineReader lines(text);
  std::string_view line;
  bool first = true;
  while (lines.next(line)) {
    const std::string_view trimmed = detail::trim_blanks(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    const std::size_t line_number = lines.line_number();
    auto fail = [&](const std::string& reason) { throw ParseError(name, line_number, reason); };

    detail::FieldCursor cursor(trimmed);
    std::array<std::string_view, 4> fields;
    std::size_t found = 0;
    while (found < fields.size()) {
      const auto step = cursor.next(fields[found]);
      if (step == detail::FieldCursor::Step::empty_field) fail("empty field: a comma must stand between two numbers");
      if (step == detail::FieldCursor::Step::end) break;
      fields[found] = detail::unquote(fields[found]);
      ++found;
    }
    if (found < fields.size()) fail(expected + std::to_string(found) + (found == 1 ? " field" : " fields"));

    std::array<double, 3> values{};
    std::array<NumberStatus, 3> status{};
    for (std::size_t k = 0; k < 3; ++k) status[k] = detail::parse_double(fields[k + 1], values[k]);
    if (first) {
      first = false;
      if (std::all_of(status.begin(), status.end(), [](NumberStatus s) { return s == NumberStatus::not_a_number; }))
        continue;  // a header row
    }
    for (std::size_t k = 0; k < 3; ++k)
      if (status[k] != NumberStatus::ok) {
        const std::string reason = detail::number_reason(status[k], fields[k + 1], value_names[k]);
        fail(status[k] == NumberStatus::not_a_number ? std::string(value_names[k]) + " " + reason : reason);
      }
    table.x.push_back(northing_first ? values[1] : values[0]);
    table.y.push_back(northing_first ? values[0] : values[1]);
    table.z.push_back(values[2]);
    table.source_line.push_back(line_number);
    table.id.emplace_back(fields[0]);
    table.description.emplace_back(cursor.rest());
  }
  if (table.empty()) throw ParseError(name, 0, "no points in input");
  return table;
}

}  // namespace

PointTable parse_survey_points(std::string_view text, const std::string& name, SurveyOrder order) {
  return detail::guard_reader(name, [&] { return parse_impl(text, name, order); });
}

PointTable read_survey_points(const std::filesystem::path& path, SurveyOrder order) {
  const std::string name = path.string();
  return detail::guard_reader(name, [&] {
    const std::string text = detail::read_whole_file(path);
    return parse_impl(text, name, order);
  });
}

}  // namespace tin::io
