#include "tin_io/mesh_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <vector>

#include "mesh_formats.hpp"
#include "text_scan.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/number_format.hpp"
#include "tin_io/whole_file.hpp"

namespace tin::io {
namespace {

using detail::NumberStatus;
using detail::quote;

constexpr std::array<std::string_view, 3> axis_names = {"x coordinate", "y coordinate",
                                                        "z coordinate"};
constexpr std::uint64_t max_index = std::numeric_limits<std::uint32_t>::max();

// Non-empty lines split into blank-separated fields; '#' comments optional
// because in PLY '#' is not special.
class Records {
 public:
  Records(std::string_view text, bool hash_comments) : lines_(text), hash_comments_(hash_comments) {}

  // Next line with at least one field; false at end of input.
  bool next() {
    std::string_view line;
    while (lines_.next(line)) {
      if (hash_comments_) line = detail::strip_hash_comment(line);
      fields_.clear();
      std::size_t i = 0;
      const std::size_t n = line.size();
      while (true) {
        while (i < n && detail::is_blank(line[i])) ++i;
        if (i == n) break;
        const std::size_t start = i;
        while (i < n && !detail::is_blank(line[i])) ++i;
        fields_.push_back(line.substr(start, i - start));
      }
      if (!fields_.empty()) {
        text_ = detail::trim_blanks(line);
        return true;
      }
    }
    return false;
  }

  const std::vector<std::string_view>& fields() const { return fields_; }
  std::size_t size() const { return fields_.size(); }
  std::string_view operator[](std::size_t i) const { return fields_[i]; }
  std::string_view text() const { return text_; }  // the line, trimmed
  std::size_t line() const { return lines_.line_number(); }

 private:
  detail::LineReader lines_;
  bool hash_comments_;
  std::vector<std::string_view> fields_;
  std::string_view text_;
};

struct PlyElement;

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Mesh off();
  Mesh ply();
  Mesh obj();

 private:
  Mesh ply_binary(const std::vector<PlyElement>& elements, const PlyElement* vertex, const PlyElement* face,
                  std::array<std::size_t, 3> xyz_slot, std::size_t index_slot, bool big_endian);

 private:
  [[noreturn]] void fail(std::size_t line, std::string reason) const {
    throw ParseError(name_, line, std::move(reason));
  }

  double coordinate(std::string_view token, std::size_t axis, std::size_t line) const {
    double v = 0.0;
    const NumberStatus status = detail::parse_double(token, v);
    if (status != NumberStatus::ok) fail(line, detail::number_reason(status, token, axis_names[axis]));
    return v;
  }

  // A 0-based index into `nv` vertices (OFF and PLY).
  std::uint32_t index(std::string_view token, std::uint64_t nv, std::size_t line) const {
    std::uint64_t i = 0;
    if (!detail::parse_uint(token, i)) fail(line, quote(token) + " is not a valid vertex index");
    if (i >= nv)
      fail(line, "vertex index " + std::to_string(i) + " is out of range (" + std::to_string(nv) + " vertices)");
    return static_cast<std::uint32_t>(i);
  }

  // A header count cannot exceed what the file can hold (each record needs
  // at least two bytes), so reserving it is safe against absurd counts.
  std::size_t plausible(std::uint64_t count) const {
    return static_cast<std::size_t>(std::min<std::uint64_t>(count, text_.size() / 2 + 1));
  }

  std::string_view text_;
  const std::string& name_;
};

Mesh Parser::off() {
  Mesh mesh;
  Records r(text_, true);
  if (!r.next()) fail(0, "empty file, expected 'OFF' header");
  if (r.size() != 1 || r[0] != "OFF") fail(r.line(), "expected 'OFF' header, found " + quote(r.text()));

  if (!r.next()) fail(0, "unexpected end of file: expected counts (vertices faces [edges])");
  if (r.size() != 2 && r.size() != 3)
    fail(r.line(), "expected counts (vertices faces [edges]), found " + std::to_string(r.size()) + " values");
  std::array<std::uint64_t, 2> counts{};
  for (std::size_t k = 0; k < r.size(); ++k) {
    std::uint64_t c = 0;
    if (!detail::parse_uint(r[k], c)) fail(r.line(), quote(r[k]) + " is not a valid count");
    if (k < 2) counts[k] = c;
  }
  const auto [nv, nf] = counts;
  if (nv > max_index + 1) fail(r.line(), "too many vertices (" + std::to_string(nv) + ")");

  mesh.vertices.reserve(plausible(nv));
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!r.next())
      fail(0, "unexpected end of file: expected " + std::to_string(nv) + " vertices, found " + std::to_string(i));
    if (r.size() != 3) fail(r.line(), "expected 3 coordinates (x y z), found " + std::to_string(r.size()));
    mesh.vertices.push_back({coordinate(r[0], 0, r.line()), coordinate(r[1], 1, r.line()),
                             coordinate(r[2], 2, r.line())});
  }

  mesh.triangles.reserve(plausible(nf));
  for (std::uint64_t t = 0; t < nf; ++t) {
    if (!r.next())
      fail(0, "unexpected end of file: expected " + std::to_string(nf) + " faces, found " + std::to_string(t));
    std::uint64_t n = 0;
    if (!detail::parse_uint(r[0], n)) fail(r.line(), quote(r[0]) + " is not a valid vertex count");
    if (n != 3) fail(r.line(), "face with " + std::to_string(n) + " vertices; only triangles are supported");
    if (r.size() != 4) fail(r.line(), "expected '3 i j k', found " + std::to_string(r.size()) + " values");
    mesh.triangles.push_back({index(r[1], nv, r.line()), index(r[2], nv, r.line()), index(r[3], nv, r.line())});
  }
  if (r.next()) fail(r.line(), "unexpected content after the last face");
  return mesh;
}

// ---- PLY -------------------------------------------------------------------

bool is_ply_type(std::string_view t) {
  static constexpr std::string_view types[] = {
      "char",  "uchar",  "short",  "ushort",  "int",     "uint",    "float",   "double",
      "int8",  "uint8",  "int16",  "uint16",  "int32",   "uint32",  "float32", "float64"};
  return std::find(std::begin(types), std::end(types), t) != std::end(types);
}

struct PlyProperty {
  std::string_view name;
  bool is_list = false;
  std::string_view type;        // of the value, or of a list's items
  std::string_view count_type;  // of a list's length
};

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

// Size in bytes of a PLY scalar type (checked by is_ply_type before).
std::size_t ply_type_size(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

// Reads the binary records after the header. `offset` is where they start.
class PlyBinaryBody {
 public:
  PlyBinaryBody(std::string_view data, std::size_t offset, bool big_endian, const std::string& name)
      : data_(data), offset_(offset), big_endian_(big_endian), name_(name) {}

  bool at_end() const { return offset_ >= data_.size(); }
  std::size_t offset() const { return offset_; }
  // The value of a scalar of type `t` as a double (any PLY type converts
  // exactly: the widest integers are 32 bits).
  double value(std::string_view t, const std::function<void()>& truncated) {
    const std::size_t n = ply_type_size(t);
    if (data_.size() - offset_ < n) truncated();
    std::array<unsigned char, 8> b{};
    std::memcpy(b.data(), data_.data() + offset_, n);
    if (big_endian_) std::reverse(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n));
    offset_ += n;
    const auto as = [&](auto v) {
      std::memcpy(&v, b.data(), sizeof v);
      return static_cast<double>(v);
    };
    if (t == "char" || t == "int8") return as(std::int8_t{});
    if (t == "uchar" || t == "uint8") return as(std::uint8_t{});
    if (t == "short" || t == "int16") return as(std::int16_t{});
    if (t == "ushort" || t == "uint16") return as(std::uint16_t{});
    if (t == "int" || t == "int32") return as(std::int32_t{});
    if (t == "uint" || t == "uint32") return as(std::uint32_t{});
    if (t == "float" || t == "float32") return as(float{});
    return as(double{});
  }
  [[noreturn]] void fail(std::size_t at, const std::string& reason) const {
    throw ParseError(name_, 0, "byte " + std::to_string(at) + ": " + reason);
  }

 private:
  std::string_view data_;
  std::size_t offset_;
  bool big_endian_;
  const std::string& name_;
};

struct PlyElement {
  std::string_view name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

Mesh Parser::ply() {
  Records r(text_, false);
  if (!r.next() || r.line() != 1 || r.size() != 1 || r[0] != "ply") fail(1, "expected 'ply' magic line");

  std::vector<PlyElement> elements;
  bool have_format = false;
  bool ended = false;
  PlyEncoding encoding = PlyEncoding::ascii;
  while (r.next()) {
    const std::string_view key = r[0];
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      const bool known = r.size() == 3 && r[2] == "1.0" &&
                         (r[1] == "ascii" || r[1] == "binary_little_endian" || r[1] == "binary_big_endian");
      if (!known)
        fail(r.line(), "unsupported PLY format " + quote(detail::trim_blanks(r.text().substr(6))) +
                           " (only 'ascii 1.0', 'binary_little_endian 1.0', 'binary_big_endian 1.0')");
      encoding = r[1] == "ascii"                  ? PlyEncoding::ascii
                 : r[1] == "binary_little_endian" ? PlyEncoding::binary_little_endian
                                                  : PlyEncoding::binary_big_endian;
      have_format = true;
    } else if (key == "element") {
      std::uint64_t count = 0;
      if (r.size() != 3 || !detail::parse_uint(r[2], count))
        fail(r.line(), "malformed PLY header line " + quote(r.text()));
      elements.push_back(PlyElement{r[1], count, {}});
    } else if (key == "property") {
      if (elements.empty()) fail(r.line(), "PLY 'property' before any 'element'");
      PlyProperty p;
      if (r.size() == 5 && r[1] == "list") {
        if (!is_ply_type(r[2])) fail(r.line(), "unknown PLY property type " + quote(r[2]));
        if (!is_ply_type(r[3])) fail(r.line(), "unknown PLY property type " + quote(r[3]));
        p = {r[4], true, r[3], r[2]};
      } else if (r.size() == 3) {
        if (!is_ply_type(r[1])) fail(r.line(), "unknown PLY property type " + quote(r[1]));
        p = {r[2], false, r[1], {}};
      } else {
        fail(r.line(), "malformed PLY header line " + quote(r.text()));
      }
      elements.back().properties.push_back(p);
    } else {
      fail(r.line(), "malformed PLY header line " + quote(r.text()));
    }
  }
  if (!ended) fail(0, "unexpected end of file in PLY header (no 'end_header')");
  if (!have_format) fail(r.line(), "PLY header has no 'format' line");

  // Where x, y, z and the index list are within their records.
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex" && !vertex) vertex = &e;
    if (e.name == "face" && !face) face = &e;
  }
  if (!vertex) fail(0, "PLY header has no 'vertex' element");
  std::array<std::size_t, 3> xyz_slot{};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::string_view want = std::array<std::string_view, 3>{"x", "y", "z"}[axis];
    const auto& ps = vertex->properties;
    const auto it = std::find_if(ps.begin(), ps.end(), [&](const PlyProperty& p) { return !p.is_list && p.name == want; });
    if (it == ps.end()) fail(0, "PLY 'vertex' element lacks property '" + std::string(want) + "'");
    xyz_slot[axis] = static_cast<std::size_t>(it - ps.begin());
  }
  std::size_t index_slot = 0;
  if (face) {
    const auto& ps = face->properties;
    const auto it = std::find_if(ps.begin(), ps.end(), [](const PlyProperty& p) {
      return p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index");
    });
    if (it == ps.end()) fail(0, "PLY 'face' element lacks a list property 'vertex_indices'");
    index_slot = static_cast<std::size_t>(it - ps.begin());
  }
  const std::uint64_t nv = vertex->count;
  if (nv > max_index + 1) fail(0, "too many vertices (" + std::to_string(nv) + ")");

  if (encoding != PlyEncoding::ascii)
    return ply_binary(elements, vertex, face, xyz_slot, index_slot, encoding == PlyEncoding::binary_big_endian);

  Mesh mesh;
  mesh.vertices.reserve(plausible(nv));
  if (face) mesh.triangles.reserve(plausible(face->count));

  for (const auto& e : elements) {
    const bool is_vertex = &e == vertex;
    const bool is_face = &e == face;
    const std::string element = quote(e.name);
    for (std::uint64_t rec = 0; rec < e.count; ++rec) {
      if (!r.next())
        fail(0, "unexpected end of file: expected " + std::to_string(e.count) + " " + element +
                    " records, found " + std::to_string(rec));
      std::array<double, 3> xyz{};
      std::array<std::uint32_t, 3> tri{};
      std::size_t f = 0;  // next field
      const auto take = [&]() -> std::string_view {
        if (f >= r.size()) fail(r.line(), "too few values for element " + element);
        return r[f++];
      };
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        if (!e.properties[p].is_list) {
          const std::string_view token = take();
          std::size_t axis = 3;
          if (is_vertex)
            axis = static_cast<std::size_t>(std::find(xyz_slot.begin(), xyz_slot.end(), p) - xyz_slot.begin());
          if (axis < 3) {
            xyz[axis] = coordinate(token, axis, r.line());
          } else {
            double ignored;
            if (detail::parse_double(token, ignored) == NumberStatus::not_a_number)
              fail(r.line(), quote(token) + " is not a number");
          }
          continue;
        }
        const std::string_view count_token = take();
        std::uint64_t n = 0;
        if (!detail::parse_uint(count_token, n)) fail(r.line(), quote(count_token) + " is not a valid list length");
        if (is_face && p == index_slot) {
          if (n != 3) fail(r.line(), "face with " + std::to_string(n) + " vertices; only triangles are supported");
          for (auto& v : tri) v = index(take(), nv, r.line());
        } else {
          for (std::uint64_t k = 0; k < n; ++k) {
            const std::string_view token = take();
            double ignored;
            if (detail::parse_double(token, ignored) == NumberStatus::not_a_number)
              fail(r.line(), quote(token) + " is not a number");
          }
        }
      }
      if (f != r.size()) fail(r.line(), "too many values for element " + element);
      if (is_vertex) mesh.vertices.push_back(xyz);
      if (is_face) mesh.triangles.push_back(tri);
    }
  }
  if (r.next()) fail(r.line(), "unexpected content after the last element");
  return mesh;
}

// The records start after the line "end_header" (the header is text, so the
// first such line ends it).
std::size_t ply_body_offset(std::string_view text) {
  std::size_t at = 0;
  for (;;) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string_view::npos) return text.size();
    std::string_view line = text.substr(at, nl - at);
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (detail::trim_blanks(line) == "end_header") return nl + 1;
    at = nl + 1;
  }
}

Mesh Parser::ply_binary(const std::vector<PlyElement>& elements, const PlyElement* vertex, const PlyElement* face,
                        std::array<std::size_t, 3> xyz_slot, std::size_t index_slot, bool big_endian) {
  PlyBinaryBody body(text_, ply_body_offset(text_), big_endian, name_);
  const std::uint64_t nv = vertex->count;
  Mesh mesh;
  // At least one byte per record remains to be read for each one announced.
  const std::size_t remaining = text_.size() - body.offset();
  mesh.vertices.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(nv, remaining)));
  if (face) mesh.triangles.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(face->count, remaining)));
  for (const auto& e : elements) {
    const bool is_vertex = &e == vertex;
    const bool is_face = &e == face;
    for (std::uint64_t rec = 0; rec < e.count; ++rec) {
      const std::size_t record_start = body.offset();
      const auto truncated = [&] {
        throw ParseError(name_, 0, "unexpected end of file at byte " + std::to_string(text_.size()) + ": expected " +
                                       std::to_string(e.count) + " " + quote(e.name) + " records, found " +
                                       std::to_string(rec));
      };
      std::array<double, 3> xyz{};
      std::array<std::uint32_t, 3> tri{};
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& property = e.properties[p];
        if (!property.is_list) {
          const double v = body.value(property.type, truncated);
          if (is_vertex)
            for (std::size_t axis = 0; axis < 3; ++axis)
              if (xyz_slot[axis] == p) {
                if (!std::isfinite(v))
                  body.fail(record_start, "vertex " + std::to_string(rec) + " has a non-finite " +
                                              std::string(axis_names[axis]));
                xyz[axis] = v;
              }
          continue;
        }
        const double n = body.value(property.count_type, truncated);
        // A float count beyond 2^32 would overflow the conversion below (found
        // by fuzz_ply); no list of this reader is that long.
        if (!(n >= 0) || n != std::floor(n) || n > 4294967295.0)
          body.fail(record_start, "invalid list length " + std::to_string(n));
        if (is_face && p == index_slot && n != 3)
          body.fail(record_start, "face with " + std::to_string(static_cast<std::uint64_t>(n)) +
                                      " vertices; only triangles are supported");
        for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) {
          const double v = body.value(property.type, truncated);
          if (is_face && p == index_slot) {
            if (!(v >= 0 && v < static_cast<double>(nv)) || v != std::floor(v))
              body.fail(record_start, "vertex index " + format_double(v) + " is out of range (" +
                                          std::to_string(nv) + " vertices)");
            tri[k] = static_cast<std::uint32_t>(v);
          }
        }
      }
      if (is_vertex) mesh.vertices.push_back(xyz);
      if (is_face) mesh.triangles.push_back(tri);
    }
  }
  if (!body.at_end()) body.fail(body.offset(), "unexpected content after the last element");
  return mesh;
}

// ---- OBJ -------------------------------------------------------------------

Mesh Parser::obj() {
  static constexpr std::string_view ignored_statements[] = {"vt", "vn", "vp", "o", "g",
                                                            "s",  "usemtl", "mtllib", "l", "p"};
  Mesh mesh;
  Records r(text_, true);
  while (r.next()) {
    const std::string_view key = r[0];
    if (key == "v") {
      if (r.size() != 4)
        fail(r.line(), "expected 3 coordinates after 'v', found " + std::to_string(r.size() - 1));
      mesh.vertices.push_back({coordinate(r[1], 0, r.line()), coordinate(r[2], 1, r.line()),
                               coordinate(r[3], 2, r.line())});
    } else if (key == "f") {
      if (r.size() != 4)
        fail(r.line(), "face with " + std::to_string(r.size() - 1) + " vertices; only triangles are supported");
      std::array<std::uint32_t, 3> tri{};
      const std::uint64_t defined = mesh.vertices.size();
      for (std::size_t k = 0; k < 3; ++k) {
        // "i/t/n": only the vertex part matters here.
        const std::string_view ref = r[k + 1].substr(0, r[k + 1].find('/'));
        const bool relative = ref.starts_with('-');
        std::uint64_t i = 0;
        if (!detail::parse_uint(relative ? ref.substr(1) : ref, i))
          fail(r.line(), quote(r[k + 1]) + " is not a valid vertex index");
        if (i == 0) fail(r.line(), "vertex index 0 is invalid (OBJ indices start at 1)");
        if (i > defined)
          fail(r.line(), "face refers to vertex " + std::string(ref) + ", but only " + std::to_string(defined) +
                             " vertices are defined so far");
        const std::uint64_t zero_based = relative ? defined - i : i - 1;
        if (zero_based > max_index) fail(r.line(), "vertex index " + std::string(ref) + " is out of range");
        tri[k] = static_cast<std::uint32_t>(zero_based);
      }
      mesh.triangles.push_back(tri);
    } else if (std::find(std::begin(ignored_statements), std::end(ignored_statements), key) ==
               std::end(ignored_statements)) {
      fail(r.line(), "unsupported OBJ statement " + quote(key));
    }
  }
  return mesh;
}

Mesh guarded_parse(std::string_view text, MeshFormat format, const std::string& name) {
  Parser parser(text, name);
  try {
    switch (format) {
      case MeshFormat::off: return parser.off();
      case MeshFormat::ply:
      case MeshFormat::ply_ascii: return parser.ply();
      case MeshFormat::obj: return parser.obj();
      case MeshFormat::landxml: return detail::parse_landxml(text, name);
      case MeshFormat::gpkg: break;  // GDAL reads by name: see read_mesh.
    }
  } catch (const std::bad_alloc&) {
    throw ParseError(name, 0, "out of memory while reading mesh");
  } catch (const std::length_error&) {
    throw ParseError(name, 0, "out of memory while reading mesh");
  }
  throw ParseError(name, 0, "unknown mesh format");
}

}  // namespace

Mesh parse_mesh(std::string_view text, MeshFormat format, const std::string& name_for_errors) {
  return guarded_parse(text, format, name_for_errors);
}

Mesh read_mesh(const std::filesystem::path& path, MeshFormat format) {
  const std::string name = path.string();
  if (format == MeshFormat::gpkg) return detail::read_geopackage(path);
  std::string text;
  try {
    text = read_whole_file(path);
  } catch (const std::bad_alloc&) {
    throw ParseError(name, 0, "out of memory while reading mesh");
  } catch (const std::length_error&) {
    throw ParseError(name, 0, "out of memory while reading mesh");
  }
  return guarded_parse(text, format, name);
}

Mesh read_mesh(const std::filesystem::path& path) {
  const auto format = mesh_format_from_path(path);
  if (!format) {
    const std::string ext = path.extension().string();
    const std::string supported = "(supported: " + std::string(supported_mesh_extensions()) + ")";
    if (ext.empty()) throw ParseError(path.string(), 0, "missing mesh format extension " + supported);
    throw ParseError(path.string(), 0, "unknown mesh format extension '" + ext + "' " + supported);
  }
  return read_mesh(path, *format);
}

}  // namespace tin::io
