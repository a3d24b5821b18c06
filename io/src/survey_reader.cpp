#include "tin_io/survey_reader.hpp"

#include <algorithm>
#include <array>

#include "text_scan.hpp"
#include "tin_io/errors.hpp"

namespace tin::io {
namespace {

using detail::NumberStatus;

template <class Lines>
PointTable parse_impl(Lines& lines, std::size_t expected_lines, const std::string& name, SurveyOrder order,
                      PointAttributes attributes) {
  // Where the file's second and third fields go: slot 0 is the easting.
  const bool northing_first = order == SurveyOrder::pnezd;
  const std::array<std::string_view, 3> value_names =
      northing_first ? std::array<std::string_view, 3>{"northing", "easting", "elevation"}
                     : std::array<std::string_view, 3>{"easting", "northing", "elevation"};
  const std::string expected = northing_first ? "expected point number, northing, easting and elevation, found "
                                              : "expected point number, easting, northing and elevation, found ";

  PointTable table;
  table.reserve(expected_lines);
  const bool keep = attributes == PointAttributes::read;
  if (keep) {
    table.id.reserve(expected_lines);
    table.description.reserve(expected_lines);
  }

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
    if (keep) {
      table.id.push_back(fields[0]);
      table.description.push_back(cursor.rest());
    }
  }
  if (table.empty()) throw ParseError(name, 0, "no points in input");
  return table;
}

}  // namespace

PointTable parse_survey_points(std::string_view text, const std::string& name, SurveyOrder order,
                               PointAttributes attributes) {
  return detail::guard_reader(name, [&] {
    detail::LineReader lines(text);
    return parse_impl(lines, detail::count_lines(text), name, order, attributes);
  });
}

PointTable read_survey_points(std::istream& in, const std::string& name, SurveyOrder order,
                              PointAttributes attributes) {
  return detail::guard_reader(name, [&] {
    detail::FileLines lines(in, name);
    return parse_impl(lines, lines.estimated_lines(), name, order, attributes);
  });
}

PointTable read_survey_points(const std::filesystem::path& path, SurveyOrder order, PointAttributes attributes) {
  const std::string name = path.string();
  return detail::guard_reader(name, [&] {
    detail::FileLines lines(path);
    return parse_impl(lines, lines.estimated_lines(), name, order, attributes);
  });
}

}  // namespace tin::io
