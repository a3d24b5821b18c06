// LandXML 1.2 TIN surface: see mesh_writer.hpp for the layout.
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <string>
#include <unordered_set>

#include "mesh_formats.hpp"
#include "text_buffer.hpp"

namespace tin::io::detail {
namespace {

void append_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\n': out += "&#10;"; break;  // Kept through attribute normalisation.
      case '\r': out += "&#13;"; break;
      case '\t': out += "&#9;"; break;
      default: out += c;
    }
  }
}

// LandXML P ids are positive integers; ids are written as given when every
// one is such a number (decimal, no sign, no leading zero) and they are
// unique, else the points are numbered 1, 2, ... in vertex order.
bool ids_usable(std::span<const std::string> ids) {
  if (ids.empty()) return false;
  std::unordered_set<std::string_view> seen;
  seen.reserve(ids.size());
  for (const std::string& id : ids) {
    if (id.empty() || id.size() > 19 || id[0] < '1' || id[0] > '9') return false;
    for (const char c : id)
      if (c < '0' || c > '9') return false;
    if (!seen.insert(id).second) return false;
  }
  return true;
}

// The root's required date and time: now, or SOURCE_DATE_EPOCH when set (the
// reproducible-builds convention), which makes the output byte-reproducible.
std::string date_and_time_attributes() {
  std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (end != epoch && *end == '\0') t = static_cast<std::time_t>(v);
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "date=\"%Y-%m-%d\" time=\"%H:%M:%S\"", &utc);
  return buffer;
}

}  // namespace

void write_landxml(std::ostream& os, const MeshView& mesh, std::string_view surface_name) {
  BlockWriter w(os);
  std::string& b = w.buffer();
  b += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<LandXML xmlns=\"http://www.landxml.org/schema/LandXML-1.2\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:schemaLocation=\"http://www.landxml.org/schema/LandXML-1.2 "
       "http://www.landxml.org/schema/LandXML-1.2/LandXML-1.2.xsd\" version=\"1.2\" ";
  b += date_and_time_attributes();
  b += " language=\"English\" readOnly=\"false\">\n"
       "  <Units>\n"
       "    <Metric linearUnit=\"meter\" areaUnit=\"squareMeter\" volumeUnit=\"cubicMeter\" "
       "temperatureUnit=\"celsius\" pressureUnit=\"milliBars\" angularUnit=\"decimal degrees\" "
       "directionUnit=\"decimal degrees\"/>\n"
       "  </Units>\n";
  if (!mesh.crs_wkt.empty()) {
    b += "  <CoordinateSystem ogcWktCode=\"";
    append_escaped(b, mesh.crs_wkt);
    b += "\"/>\n";
  }
  b += "  <Application name=\"tin\" manufacturer=\"tin\" version=\"0.1.0\"/>\n";
  const bool own_ids = ids_usable(mesh.vertex_ids);
  const auto append_id = [&](std::size_t i) {
    if (own_ids) b += mesh.vertex_ids[i];
    else append_uint(b, i + 1);
  };
  // LandXML's order: northing, easting, elevation.
  const auto append_nez = [&](const std::array<double, 3>& v) {
    append_double(b, v[1]);
    b += ' ';
    append_double(b, v[0]);
    b += ' ';
    append_double(b, v[2]);
  };
  // A TIN's <P> has no description: survey points with descriptions go to
  // <CgPoints>, named by the same ids, as survey software exchanges them.
  if (!mesh.vertex_descriptions.empty()) {
    b += "  <CgPoints>\n";
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      b += "    <CgPoint name=\"";
      append_id(i);
      b += "\" desc=\"";
      append_escaped(b, mesh.vertex_descriptions[i]);
      b += "\">";
      append_nez(mesh.vertices[i]);
      b += "</CgPoint>\n";
      if (!w.maybe_flush()) return;
    }
    b += "  </CgPoints>\n";
  }
  b += "  <Surfaces>\n"
       "    <Surface name=\"";
  append_escaped(b, surface_name);
  b += "\">\n      <Definition surfType=\"TIN\">\n        <Pnts>\n";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    b += "          <P id=\"";
    append_id(i);
    b += "\">";
    append_nez(mesh.vertices[i]);
    b += "</P>\n";
    if (!w.maybe_flush()) return;
  }
  b += "        </Pnts>\n        <Faces>\n";
  // Counter-clockwise seen from above with x = easting, y = northing, as
  // Civil 3D writes them: the winding is a property of the (E, N) plane and
  // does not change with the order of the numbers inside <P>.
  for (const auto& t : mesh.triangles) {
    b += "          <F>";
    append_id(t[0]);
    b += ' ';
    append_id(t[1]);
    b += ' ';
    append_id(t[2]);
    b += "</F>\n";
    if (!w.maybe_flush()) return;
  }
  b += "        </Faces>\n      </Definition>\n    </Surface>\n  </Surfaces>\n</LandXML>\n";
  w.flush();
}

}  // namespace tin::io::detail
