// CoordinateFrame::to_text and from_text: the frame as key=value lines, and
// the frame files written next to a TIN.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <initializer_list>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "tin_io/atomic_file.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/geographic_frame.hpp"
#include "tin_io/number_format.hpp"

namespace tin::io {
namespace {

constexpr std::string_view first_line = "# tin coordinate frame, version 1";

constexpr std::string_view known_keys[] = {
    "input",     "projection", "central_meridian_deg", "utm_zone",   "origin_longitude_deg",
    "origin_latitude_deg", "origin_height_m", "normalized", "origin_x", "origin_y",
    "scale_exponent", "scale_min", "scale_max"};

// Bytes outside printable ASCII as \xHH, so a damaged file cannot garble the terminal.
std::string printable(std::string_view text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      out += escaped;
    }
  }
  return out;
}

// The number that is the whole of `text` (std::from_chars: exact, no locale).
template <typename Number>
std::optional<Number> parse_whole(const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

struct Entry {
  std::string value;
  std::size_t line = 0;
  bool used = false;
};

// The key=value lines of a frame text, and the checks of their values.
class FrameEntries {
 public:
  FrameEntries(std::string_view text, const std::string& name) : name_(name) {
    std::size_t line = 0;
    while (!text.empty()) {
      const std::size_t end = std::min(text.find('\n'), text.size());
      std::string_view content = text.substr(0, end);
      text.remove_prefix(std::min(end + 1, text.size()));
      ++line;
      if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
      if (line == 1) {
        if (content != first_line)
          throw ParseError(name_, 1, "not a tin coordinate frame (expected '" + std::string(first_line) + "')");
        continue;
      }
      if (content.empty() || content.front() == '#') continue;
      const std::size_t equals = content.find('=');
      if (equals == std::string_view::npos || equals == 0)
        throw ParseError(name_, line, "expected KEY=VALUE, found '" + printable(content) + "'");
      const std::string key(content.substr(0, equals));
      if (std::find(std::begin(known_keys), std::end(known_keys), key) == std::end(known_keys))
        throw ParseError(name_, line, "unknown key '" + printable(key) + "'");
      if (entries_.count(key)) throw ParseError(name_, line, "key '" + key + "' given twice");
      entries_[key] = {std::string(content.substr(equals + 1)), line, false};
    }
    if (line == 0) throw ParseError(name_, 1, "not a tin coordinate frame (expected '" + std::string(first_line) + "')");
  }

  const Entry& take(const std::string& key) {
    const auto found = entries_.find(key);
    if (found == entries_.end()) throw ParseError(name_, 0, "missing key '" + key + "'");
    found->second.used = true;
    return found->second;
  }

  double number(const std::string& key) {
    const Entry& entry = take(key);
    const std::optional<double> value = parse_whole<double>(entry.value);
    if (!value || !std::isfinite(*value))
      throw ParseError(name_, entry.line, key + " '" + printable(entry.value) + "' is not a finite number");
    return *value;
  }

  int exponent(const std::string& key) {
    const Entry& entry = take(key);
    const std::optional<int> value = parse_whole<int>(entry.value);
    if (!value || *value < -1074 || *value > 1074)
      throw ParseError(name_, entry.line,
                       key + " '" + printable(entry.value) + "' is not an integer in [-1074, 1074]");
    return *value;
  }

  // The value, which must be one of `choices` (described by `expected`).
  std::string choice(const std::string& key, std::initializer_list<std::string_view> choices, const char* expected) {
    const Entry& entry = take(key);
    for (std::string_view choice : choices)
      if (entry.value == choice) return entry.value;
    throw ParseError(name_, entry.line, key + " '" + printable(entry.value) + "' is not " + expected);
  }

  UtmZone zone(const std::string& key) {
    const Entry& entry = take(key);
    const std::optional<UtmZone> zone = parse_utm_zone(entry.value);
    if (!zone)
      throw ParseError(name_, entry.line,
                       key + " '" + printable(entry.value) + "' is not a UTM zone (1N to 60S, UPSN, UPSS)");
    return *zone;
  }

  // Every key must have been read: one that was not belongs to another kind of frame.
  void check_all_used() const {
    for (const auto& [key, entry] : entries_)
      if (!entry.used) throw ParseError(name_, entry.line, "key '" + key + "' does not apply to this frame");
  }

 private:
  const std::string& name_;
  std::map<std::string, Entry> entries_;
};

}  // namespace

std::string CoordinateFrame::to_text() const {
  std::string text(first_line);
  text += '\n';
  const auto line = [&](std::string_view key, const std::string& value) {
    text.append(key).append("=").append(value).append("\n");
  };
  line("input", projection_ ? "geographic" : "projected");
  if (projection_) {
    line("projection", std::string(projection_name(projection_->kind())));
    switch (projection_->kind()) {
      case ProjectionKind::transverse_mercator:
        line("central_meridian_deg", format_double(projection_->central_meridian_deg()));
        break;
      case ProjectionKind::utm: line("utm_zone", format_utm_zone(projection_->utm_zone())); break;
      case ProjectionKind::local_cartesian:
        line("origin_longitude_deg", format_double(projection_->origin().longitude_deg));
        line("origin_latitude_deg", format_double(projection_->origin().latitude_deg));
        line("origin_height_m", format_double(projection_->origin().height_m));
        break;
    }
  }
  line("normalized", unit_square_ ? "true" : "false");
  if (unit_square_) {
    line("origin_x", format_double(unit_square_->origin_x()));
    line("origin_y", format_double(unit_square_->origin_y()));
    line("scale_exponent", std::to_string(unit_square_->scale_exponent()));
  }
  line("scale_min", format_double(scale_.minimum));
  line("scale_max", format_double(scale_.maximum));
  return text;
}

CoordinateFrame CoordinateFrame::from_text(std::string_view text, const std::string& name_for_errors) {
  FrameEntries entries(text, name_for_errors);
  std::optional<MapProjection> projection;
  if (entries.choice("input", {"geographic", "projected"}, "geographic or projected") == "geographic") {
    const ProjectionKind kind = *projection_from_name(entries.choice(
        "projection", {"transverse_mercator", "utm", "local_cartesian"}, "transverse_mercator, utm or local_cartesian"));
    switch (kind) {
      case ProjectionKind::transverse_mercator:
        projection = MapProjection::transverse_mercator(entries.number("central_meridian_deg"));
        break;
      case ProjectionKind::utm: projection = MapProjection::utm(entries.zone("utm_zone")); break;
      case ProjectionKind::local_cartesian: {
        const double longitude = entries.number("origin_longitude_deg");
        const double latitude = entries.number("origin_latitude_deg");
        projection = MapProjection::local_cartesian({longitude, latitude, entries.number("origin_height_m")});
        break;
      }
    }
  }
  std::optional<UnitSquare> unit_square;
  if (entries.choice("normalized", {"true", "false"}, "true or false") == "true") {
    const double origin_x = entries.number("origin_x");
    const double origin_y = entries.number("origin_y");
    unit_square = UnitSquare(origin_x, origin_y, entries.exponent("scale_exponent"));
  }
  const double scale_min = entries.number("scale_min");
  const ScaleRange scale{scale_min, entries.number("scale_max")};
  entries.check_all_used();
  return CoordinateFrame(std::move(projection), unit_square, scale);
}

void write_frame_file(const std::filesystem::path& path, const CoordinateFrame& frame) {
  const std::string text = frame.to_text();
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

CoordinateFrame read_frame_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), 0, std::string("cannot open: ") + std::generic_category().message(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path.string(), 0, "cannot read: input stream failed");
  return CoordinateFrame::from_text(text.str(), path.string());
}

}  // namespace tin::io
