// LandXML 1.2 TIN surfaces: see mesh_reader.hpp for what is read.
#include <charconv>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh_formats.hpp"
#include "text_scan.hpp"
#include "tin_io/errors.hpp"
#include "xml_tokenizer.hpp"

namespace tin::io::detail {
namespace {

using Event = XmlTokenizer::Event;

constexpr std::string_view surface_path[] = {"LandXML", "Surfaces", "Surface", "Definition"};

struct FaceRecord {
  std::array<std::int64_t, 3> ids;
  std::size_t line;
};

class LandXmlReader {
 public:
  LandXmlReader(std::string_view text, const std::string& name) : xml_(text, name), name_(name) {}

  Mesh read();

 private:
  [[noreturn]] void fail(std::size_t line, std::string reason) const { throw ParseError(name_, line, std::move(reason)); }

  // Whether the open elements are exactly LandXML/Surfaces/Surface/Definition
  // followed by `tail` (of the first surface).
  bool in_definition(std::initializer_list<std::string_view> tail) const {
    if (surfaces_seen_ != 1 || path_.size() != 4 + tail.size()) return false;
    for (std::size_t i = 0; i < 4; ++i)
      if (path_[i] != surface_path[i]) return false;
    std::size_t i = 4;
    for (const std::string_view t : tail)
      if (path_[i++] != t) return false;
    return true;
  }

  std::int64_t point_id(std::string_view token, std::size_t line) const {
    std::int64_t id = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), id);
    if (token.empty() || ec != std::errc{} || end != token.data() + token.size())
      fail(line, quote(token) + " is not a valid point id");
    return id;
  }

  void start(std::string_view element);
  void end(std::string_view element);

  XmlTokenizer xml_;
  const std::string& name_;
  std::vector<std::string_view> path_;
  std::size_t surfaces_seen_ = 0;
  std::string text_;       // of the open P or F
  std::size_t text_line_ = 0;
  bool invisible_ = false;  // the open F has i="1"
  std::string id_;          // of the open P
  Mesh mesh_;
  std::unordered_map<std::int64_t, std::uint32_t> vertex_of_id_;
  std::unordered_map<std::int64_t, std::size_t> line_of_id_;
  std::vector<FaceRecord> faces_;
  std::unordered_map<std::string, std::string> description_of_name_;  // <CgPoint name= desc=>
};

void LandXmlReader::start(std::string_view element) {
  if (path_.empty() && element != "LandXML") fail(xml_.line(), "root element is " + quote(element) + ", expected 'LandXML'");
  path_.push_back(element);
  if (path_.size() == 3 && path_[1] == "Surfaces" && element == "Surface") ++surfaces_seen_;
  if (path_.size() == 3 && path_[1] == "CgPoints" && element == "CgPoint") {
    const XmlAttribute* name = xml_.attribute("name");
    const XmlAttribute* description = xml_.attribute("desc");
    if (name && description) description_of_name_.emplace(std::string(trim_blanks(name->value)), description->value);
  }
  if (path_.size() == 2 && element == "CoordinateSystem" && mesh_.crs_wkt.empty()) {
    if (const XmlAttribute* wkt = xml_.attribute("ogcWktCode")) mesh_.crs_wkt = wkt->value;
    else if (const XmlAttribute* epsg = xml_.attribute("epsgCode")) mesh_.crs_wkt = "EPSG:" + epsg->value;
  }
  if (in_definition({})) {
    const XmlAttribute* type = xml_.attribute("surfType");
    if (type && type->value != "TIN")
      fail(xml_.line(), "surface type " + quote(type->value) + " is not supported (only 'TIN')");
  } else if (in_definition({"Pnts", "P"})) {
    const XmlAttribute* id = xml_.attribute("id");
    if (!id) fail(xml_.line(), "<P> without an 'id' attribute");
    id_ = id->value;
    text_.clear();
    text_line_ = xml_.line();
  } else if (in_definition({"Faces", "F"})) {
    const XmlAttribute* i = xml_.attribute("i");
    invisible_ = i && i->value == "1";
    text_.clear();
    text_line_ = xml_.line();
  }
}

void LandXmlReader::end(std::string_view) {
  if (in_definition({"Pnts", "P"})) {
    std::array<std::string_view, 4> fields;
    const std::size_t n = split_blank_fields(trim_blanks(text_), fields);
    if (n != 3)
      fail(text_line_, "expected 3 numbers (northing easting elevation) in <P>, found " + std::to_string(n));
    constexpr std::array<std::string_view, 3> what = {"northing", "easting", "elevation"};
    std::array<double, 3> nez{};
    for (std::size_t k = 0; k < 3; ++k) {
      const NumberStatus status = parse_double(fields[k], nez[k]);
      if (status != NumberStatus::ok) fail(text_line_, number_reason(status, fields[k], what[k]));
    }
    const std::int64_t id = point_id(trim_blanks(id_), text_line_);
    const auto [it, inserted] = vertex_of_id_.emplace(id, static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (!inserted)
      fail(text_line_, "duplicate point id " + std::to_string(id) + " (first on line " +
                           std::to_string(line_of_id_[id]) + ")");
    line_of_id_[id] = text_line_;
    mesh_.vertices.push_back({nez[1], nez[0], nez[2]});
    mesh_.vertex_ids.push_back(std::to_string(id));
  } else if (in_definition({"Faces", "F"}) && !invisible_) {
    std::array<std::string_view, 4> fields;
    const std::size_t n = split_blank_fields(trim_blanks(text_), fields);
    if (n != 3) fail(text_line_, "expected 3 point ids in <F>, found " + std::to_string(n));
    faces_.push_back({{point_id(fields[0], text_line_), point_id(fields[1], text_line_), point_id(fields[2], text_line_)},
                      text_line_});
  }
  path_.pop_back();
}

Mesh LandXmlReader::read() {
  for (;;) {
    const Event event = xml_.next();
    if (event == Event::end_of_document) break;
    if (event == Event::start_element) start(xml_.name());
    else if (event == Event::end_element) end(xml_.name());
    else if (in_definition({"Pnts", "P"}) || in_definition({"Faces", "F"})) text_ += xml_.text();
  }
  if (surfaces_seen_ == 0) fail(0, "no <Surface> in the LandXML file");
  // Faces may precede the points they use in a hand-made file: resolved last.
  mesh_.triangles.reserve(faces_.size());
  for (const FaceRecord& f : faces_) {
    std::array<std::uint32_t, 3> triangle{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto it = vertex_of_id_.find(f.ids[k]);
      if (it == vertex_of_id_.end())
        fail(f.line, "face refers to point id " + std::to_string(f.ids[k]) + ", which is not in <Pnts>");
      triangle[k] = it->second;
    }
    mesh_.triangles.push_back(triangle);
  }
  // Descriptions of survey points named like the surface's points.
  bool any_description = false;
  for (const std::string& id : mesh_.vertex_ids) {
    const auto it = description_of_name_.find(id);
    mesh_.vertex_descriptions.push_back(it == description_of_name_.end() ? std::string() : it->second);
    any_description |= it != description_of_name_.end();
  }
  if (!any_description) mesh_.vertex_descriptions.clear();
  return std::move(mesh_);
}

}  // namespace

Mesh parse_landxml(std::string_view text, const std::string& name_for_errors) {
  return LandXmlReader(text, name_for_errors).read();
}

}  // namespace tin::io::detail
