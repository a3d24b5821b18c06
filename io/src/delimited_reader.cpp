#include "tin_io/delimited_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <optional>
#include <thread>

#include "text_scan.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/point_input.hpp"

namespace tin::io {
namespace {

using detail::NumberStatus;
using Role = ColumnSpec::Role;

// Columns past this are counted but cannot be read (no point file has them).
constexpr std::size_t max_kept_fields = 64;

constexpr std::array<std::string_view, ColumnSpec::role_count> role_names = {"x", "y", "z", "id",
                                                                             "description"};
constexpr std::array<std::string_view, 3> axis_names = {"x coordinate", "y coordinate", "z coordinate"};
// The names a header may use for each role, lower case.
const std::array<std::vector<std::string_view>, ColumnSpec::role_count> header_names = {{
    {"x", "e", "east", "easting", "lon", "long", "lng", "longitude"},
    {"y", "n", "north", "northing", "lat", "latitude"},
    {"z", "h", "elev", "elevation", "height", "alt", "altitude", "ele"},
    {"id", "p", "pt", "pnt", "point", "pointid", "point_id", "name", "number"},
    {"d", "desc", "description", "code"},
}};
constexpr std::array<std::string_view, 3> names_for_message = {
    "x, easting, e, lon, longitude", "y, northing, n, lat, latitude", "z, elevation, height, alt"};

std::optional<Role> header_role(std::string_view field) {
  const std::string name = detail::ascii_lower(detail::trim_blanks(detail::unquote(field)));
  for (std::size_t r = 0; r < ColumnSpec::role_count; ++r)
    for (std::string_view known : header_names[r])
      if (known == name) return static_cast<Role>(r);
  return std::nullopt;
}

struct Fields {
  std::array<std::string_view, max_kept_fields> kept;
  std::size_t count = 0;  // total, may exceed kept.size()
};

// False on an empty field.
bool split(std::string_view line, Fields& f) {
  f.count = 0;
  detail::FieldCursor cursor(line);
  std::string_view field;
  for (;;) {
    switch (cursor.next(field)) {
      case detail::FieldCursor::Step::end: return true;
      case detail::FieldCursor::Step::empty_field: return false;
      case detail::FieldCursor::Step::field:
        if (f.count < f.kept.size()) f.kept[f.count] = detail::unquote(field);
        ++f.count;
    }
  }
}

bool is_number(std::string_view s) {
  double ignored;
  return detail::parse_double(s, ignored) != NumberStatus::not_a_number;
}

std::size_t kept_count(const Fields& f) { return std::min(f.count, f.kept.size()); }

// The 0-based column of each role (-1: absent), the field count every line
// must have, and the line that set it.
struct Layout {
  std::array<long, ColumnSpec::role_count> column = {-1, -1, -1, -1, -1};
  std::size_t width = 0;
  std::size_t width_line = 0;
};

class Parser {
 public:
  Parser(const std::string& name, const ColumnSpec& spec, PointAttributes attributes)
      : name_(name), spec_(spec), attributes_(attributes) {}

  // Lines: detail::LineReader or detail::FileLines. expected_lines: for
  // reserving, so that large columns are not regrown.
  template <class Lines>
  PointTable run(Lines& lines, std::size_t expected_lines) {
    table_.reserve(expected_lines);
    std::string_view line;
    while (lines.next(line)) take_line(line, lines.line_number());
    return finish();
  }

  // The same points from a file or stream, a block of lines at a time. Once
  // the layout is known, a large block is split at a line feed near its
  // middle and the second part parsed on another thread into a table of its
  // own, appended after the first part's; the first error in the file's
  // order is the one thrown, as on one thread.
  PointTable run_in_blocks(detail::FileLines& lines, std::size_t expected_lines) {
    table_.reserve(expected_lines);
    std::optional<Parser> side;  // The second part's parser.
    std::string_view text;
    std::size_t first_line = lines.line_number() + 1;
    while (lines.next_lines(text)) {
      const std::size_t middle = text.size() < min_split_block ? std::string_view::npos : text.find('\n', text.size() / 2);
      if (!have_layout_ || middle == std::string_view::npos) {
        take_lines(text, first_line);
      } else {
        const std::string_view first = text.substr(0, middle + 1), second = text.substr(middle + 1);
        if (!side) {
          side.emplace(name_, spec_, attributes_);
          side->layout_ = layout_;
          side->have_layout_ = true;
          side->plain_numbers_ = plain_numbers_;
        }
        const auto first_lines = static_cast<std::size_t>(std::count(first.begin(), first.end(), '\n'));
        side->clear_table();  // Its columns keep their memory from block to block.
        side->table_.reserve(lines.line_number() + 1 - first_line - first_lines);  // The second part's lines.
        std::exception_ptr side_error;
        {
          std::jthread other([&] {
            try {
              side->take_lines(second, first_line + first_lines);
            } catch (...) {
              side_error = std::current_exception();
            }
          });
          take_lines(first, first_line);  // An error here is the earlier one (and joins the other thread).
        }
        if (side_error) std::rethrow_exception(side_error);
        append_points(table_, side->table_);
      }
      first_line = lines.line_number() + 1;
    }
    return finish();
  }

 private:
  // Blocks shorter than this are parsed on one thread.
  static constexpr std::size_t min_split_block = std::size_t(1) << 16;

  [[noreturn]] void fail(const std::string& reason) const { throw ParseError(name_, line_, reason); }

  void take_line(std::string_view line, std::size_t number) {
    line_ = number;
    if (plain_numbers_ && take_plain_numbers(line)) return;
    if (!split(detail::strip_hash_comment(line), fields_)) fail("empty field: a comma must stand between two numbers");
    if (fields_.count == 0) return;
    if (!have_layout_) {
      have_layout_ = true;
      const bool header = choose_layout();
      if (attributes_ == PointAttributes::skip) layout_.column[3] = layout_.column[4] = -1;
      plain_numbers_ = spec_.form == ColumnSpec::Form::automatic && layout_.column[0] == 0 &&
                       layout_.column[1] == 1 && layout_.column[2] == (layout_.width == 3 ? 2 : -1) &&
                       layout_.column[3] < 0 && layout_.column[4] < 0 && (layout_.width == 2 || layout_.width == 3);
      if (header) return;
    }
    if (fields_.count != layout_.width) {
      fail("expected " + std::to_string(layout_.width) + " columns like line " + std::to_string(layout_.width_line) +
           ", found " + std::to_string(fields_.count));
    }
    add_point();
  }

  // The line of a plain XYZ file, two or three numbers x y [z] and nothing
  // else, read in one pass: each number where it starts, then its separator
  // (blanks holding at most one ',' or ';'). False, having added nothing,
  // at anything else (a quote, a '+' sign, a comment, an empty field, NaN or
  // infinity, a number out of range, a field more or less, any other byte),
  // which the general path then reads, with its message if the line is bad.
  // What this accepts the general path reads the same: a field ends at a
  // blank or a delimiter, from_chars reads no further, and the separator
  // is then required, so the number read is the whole field.
  bool take_plain_numbers(std::string_view line) {
    const char* at = line.data();
    const char* const end = at + line.size();
    while (at != end && detail::is_blank(*at)) ++at;
    std::array<double, 3> xyz = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < layout_.width; ++k) {
      const auto [after, error] = std::from_chars(at, end, xyz[k], std::chars_format::general);
      if (error != std::errc{} || !std::isfinite(xyz[k])) return false;
      const char* next = after;
      while (next != end && detail::is_blank(*next)) ++next;
      const bool delimiter = next != end && detail::FieldCursor::is_delimiter(*next);
      if (delimiter)
        for (++next; next != end && detail::is_blank(*next);) ++next;
      if (k + 1 == layout_.width) {
        if (next != end || delimiter) return false;
      } else if (next == after || next == end) {
        return false;
      }
      at = next;
    }
    table_.x.push_back(xyz[0]);
    table_.y.push_back(xyz[1]);
    table_.z.push_back(xyz[2]);
    table_.source_line.push_back(line_);
    return true;
  }

  // Whole lines (FileLines::next_lines), the first one numbered `number`.
  void take_lines(std::string_view text, std::size_t number) {
    while (!text.empty()) {
      const std::size_t end = text.find('\n');
      std::string_view line = text.substr(0, end);
      text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      take_line(line, number++);
    }
  }

  void clear_table() {
    table_.x.clear();
    table_.y.clear();
    table_.z.clear();
    table_.source_line.clear();
    table_.id.clear();
    table_.description.clear();
  }

  PointTable finish() {
    if (table_.empty()) throw ParseError(name_, 0, "no points in input");
    return std::move(table_);
  }

  bool is_header_row() const {
    for (std::size_t k = 0; k < kept_count(fields_); ++k)
      if (is_number(fields_.kept[k])) return false;
    return true;
  }

  void first_non_number_is_an_error() const {
    for (std::size_t k = 0; k < kept_count(fields_); ++k)
      if (!is_number(fields_.kept[k])) fail(detail::quote(fields_.kept[k]) + " is not a number");
  }

  // Decides the layout from the first non-empty line; true when that line is
  // a header row (and so holds no point).
  bool choose_layout() {
    layout_.width = fields_.count;
    layout_.width_line = line_;
    const bool all_names = is_header_row();
    switch (spec_.form) {
      case ColumnSpec::Form::by_position:
        for (std::size_t r = 0; r < ColumnSpec::role_count; ++r)
          if (spec_.columns[r].given()) layout_.column[r] = static_cast<long>(spec_.columns[r].number - 1);
        check_within_width();
        return all_names;
      case ColumnSpec::Form::by_reference:
        return layout_by_reference(all_names);
      case ColumnSpec::Form::automatic:
        break;
    }
    if (all_names && layout_from_header()) return true;
    if (fields_.count != 2 && fields_.count != 3) {
      // A line that is text ("x y z elevation") is better described by its
      // first non-number than by its field count.
      first_non_number_is_an_error();
      fail("expected 2 or 3 numbers (x y [z]), found " + std::to_string(fields_.count) +
           " (name the columns with --columns)");
    }
    layout_.column[0] = 0;
    layout_.column[1] = 1;
    if (fields_.count == 3) layout_.column[2] = 2;
    return false;
  }

  // False when no field is a known name (the line is then data, and its first
  // field reported as not a number).
  bool layout_from_header() {
    bool any = false;
    for (std::size_t k = 0; k < kept_count(fields_); ++k) {
      const auto role = header_role(fields_.kept[k]);
      if (!role) continue;
      any = true;
      long& column = layout_.column[static_cast<std::size_t>(*role)];
      if (column >= 0) {
        fail("the header names two " + std::string(role_names[static_cast<std::size_t>(*role)]) + " columns, " +
             detail::quote(fields_.kept[static_cast<std::size_t>(column)]) + " and " +
             detail::quote(fields_.kept[k]) + ": choose one with --columns");
      }
      column = static_cast<long>(k);
    }
    if (!any) return false;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (layout_.column[axis] >= 0) continue;
      if (axis == 2 && fields_.count == 2) continue;  // x y: z = 0
      fail("the header names no " + std::string(role_names[axis]) + " column (" +
           std::string(names_for_message[axis]) + "): name the columns with --columns");
    }
    return true;
  }

  bool layout_by_reference(bool all_names) {
    bool uses_names = false;
    for (const auto& ref : spec_.columns) uses_names = uses_names || !ref.name.empty();
    if (uses_names && !all_names) fail("--columns names header columns, but this line is not a header row");
    for (std::size_t r = 0; r < ColumnSpec::role_count; ++r) {
      const ColumnSpec::Reference& ref = spec_.columns[r];
      if (!ref.given()) continue;
      if (ref.number != 0) {
        layout_.column[r] = static_cast<long>(ref.number - 1);
        continue;
      }
      const std::string wanted = detail::ascii_lower(ref.name);
      for (std::size_t k = 0; k < kept_count(fields_) && layout_.column[r] < 0; ++k)
        if (detail::ascii_lower(detail::trim_blanks(fields_.kept[k])) == wanted) layout_.column[r] = static_cast<long>(k);
      if (layout_.column[r] < 0) fail("--columns names column " + detail::quote(ref.name) + ", which the header does not have");
    }
    check_within_width();
    return all_names;
  }

  void check_within_width() const {
    for (long column : layout_.column) {
      if (column < 0) continue;
      if (static_cast<std::size_t>(column) >= kept_count(fields_))
        fail("--columns names column " + std::to_string(column + 1) + ", but the line has " +
             std::to_string(fields_.count));
    }
  }

  void add_point() {
    std::array<double, 3> xyz = {0.0, 0.0, 0.0};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const long column = layout_.column[axis];
      if (column < 0) continue;
      const std::string_view token = fields_.kept[static_cast<std::size_t>(column)];
      const NumberStatus status = detail::parse_double(token, xyz[axis]);
      if (status != NumberStatus::ok) fail(detail::number_reason(status, token, axis_names[axis]));
    }
    table_.x.push_back(xyz[0]);
    table_.y.push_back(xyz[1]);
    table_.z.push_back(xyz[2]);
    table_.source_line.push_back(line_);
    if (const long c = layout_.column[3]; c >= 0)
      table_.id.push_back(detail::trim_blanks(fields_.kept[static_cast<std::size_t>(c)]));
    if (const long c = layout_.column[4]; c >= 0)
      table_.description.push_back(detail::trim_blanks(fields_.kept[static_cast<std::size_t>(c)]));
  }

  const std::string& name_;
  const ColumnSpec& spec_;
  const PointAttributes attributes_;
  PointTable table_;
  Fields fields_;
  Layout layout_;
  bool have_layout_ = false;
  bool plain_numbers_ = false;  // The layout found is x y [z], nothing else: take_plain_numbers() may read a line.
  std::size_t line_ = 0;
};

[[noreturn]] void spec_error(const std::string& reason) { throw ParseError("--columns", 0, reason); }

std::optional<Role> role_by_name(std::string_view name) {
  for (std::size_t r = 0; r < ColumnSpec::role_count; ++r)
    if (role_names[r] == name) return static_cast<Role>(r);
  return std::nullopt;
}

Role required_role(std::string_view name) {
  const auto role = role_by_name(name);
  if (!role) spec_error("unknown column role " + detail::quote(name) + " (x, y, z, id, description, -)");
  return *role;
}

}  // namespace

ColumnSpec parse_column_spec(std::string_view text) {
  ColumnSpec spec;
  const bool by_reference = text.find('=') != std::string_view::npos;
  spec.form = by_reference ? ColumnSpec::Form::by_reference : ColumnSpec::Form::by_position;
  std::size_t position = 0;
  while (true) {
    const std::size_t comma = text.find(',');
    const std::string_view item = detail::trim_blanks(text.substr(0, comma));
    ++position;
    if (item.empty()) spec_error("empty item in " + detail::quote(text));
    if (by_reference) {
      const std::size_t eq = item.find('=');
      if (eq == std::string_view::npos) spec_error(detail::quote(item) + ": expected ROLE=COLUMN");
      const Role role = required_role(detail::trim_blanks(item.substr(0, eq)));
      const std::string_view column = detail::trim_blanks(item.substr(eq + 1));
      if (column.empty()) spec_error(detail::quote(item) + ": expected ROLE=COLUMN");
      ColumnSpec::Reference& ref = spec.columns[static_cast<std::size_t>(role)];
      if (ref.given()) spec_error(std::string(role_names[static_cast<std::size_t>(role)]) + " is given twice");
      std::uint64_t number = 0;
      if (detail::parse_uint(column, number)) {
        if (number == 0) spec_error(detail::quote(item) + ": columns are numbered from 1");
        if (number > max_kept_fields) spec_error(detail::quote(item) + ": at most 64 columns are read");
        ref.number = static_cast<std::size_t>(number);
      } else {
        ref.name = std::string(column);
      }
    } else if (item != "-") {
      const Role role = required_role(item);
      ColumnSpec::Reference& ref = spec.columns[static_cast<std::size_t>(role)];
      if (ref.given()) spec_error(std::string(role_names[static_cast<std::size_t>(role)]) + " is given twice");
      if (position > max_kept_fields) spec_error("at most 64 columns are read");
      ref.number = position;
    }
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  if (!spec.columns[0].given() || !spec.columns[1].given()) spec_error("x and y are required");
  return spec;
}

PointTable parse_delimited_points(std::string_view text, const std::string& name, const ColumnSpec& columns,
                                  PointAttributes attributes) {
  return detail::guard_reader(name, [&] {
    detail::LineReader lines(text);
    return Parser(name, columns, attributes).run(lines, detail::count_lines(text));
  });
}

PointTable read_delimited_points(std::istream& in, const std::string& name, const ColumnSpec& columns,
                                 PointAttributes attributes) {
  return detail::guard_reader(name, [&] {
    detail::FileLines lines(in, name);
    return Parser(name, columns, attributes).run_in_blocks(lines, lines.estimated_lines());
  });
}

PointTable read_delimited_points(const std::filesystem::path& path, const ColumnSpec& columns,
                                 PointAttributes attributes) {
  const std::string name = path.string();
  return detail::guard_reader(name, [&] {
    detail::FileLines lines(path);
    return Parser(name, columns, attributes).run_in_blocks(lines, lines.estimated_lines());
  });
}

}  // namespace tin::io
