#include "tin_io/mesh_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>

#include "mesh_formats.hpp"
#include "text_buffer.hpp"
#include "tin_io/atomic_file.hpp"
#include "tin_io/errors.hpp"

namespace tin::io {
namespace {

using detail::append_double;
using detail::append_uint;
using detail::BlockWriter;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
  throw WriteError(path.string() + ": " + reason);
}

// A file that tin's own readers would reject must not be written.
void validate(const std::filesystem::path& path, const MeshView& mesh, MeshFormat format) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  const std::size_t nv = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const std::uint32_t i : mesh.triangles[t]) {
      if (i >= nv)
        fail(path, "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(i) +
                       ", but there are only " + std::to_string(nv) + " vertices");
    }
  }
  if (!mesh.vertex_ids.empty() && mesh.vertex_ids.size() != nv)
    fail(path, std::to_string(mesh.vertex_ids.size()) + " vertex ids for " + std::to_string(nv) + " vertices");
  if (!mesh.vertex_descriptions.empty() && mesh.vertex_descriptions.size() != nv)
    fail(path, std::to_string(mesh.vertex_descriptions.size()) + " vertex descriptions for " + std::to_string(nv) +
                   " vertices");
  if ((format == MeshFormat::ply || format == MeshFormat::ply_ascii) &&
      nv > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    fail(path, "too many vertices for PLY 'int' indices");
}

void append_xyz(std::string& out, const std::array<double, 3>& v) {
  append_double(out, v[0]);
  out += ' ';
  append_double(out, v[1]);
  out += ' ';
  append_double(out, v[2]);
  out += '\n';
}

void append_ijk(std::string& out, const std::array<std::uint32_t, 3>& t, std::uint64_t base) {
  append_uint(out, t[0] + base);
  out += ' ';
  append_uint(out, t[1] + base);
  out += ' ';
  append_uint(out, t[2] + base);
  out += '\n';
}

// The part the three text formats share: one line per vertex, then one per
// triangle, each with its format's prefix; OBJ counts vertices from 1.
void write_elements(std::ostream& os, std::string header, const MeshView& mesh, const char* vertex_prefix,
                    const char* face_prefix, std::uint32_t index_base) {
  BlockWriter w(os);
  std::string& b = w.buffer();
  b += header;
  for (const auto& v : mesh.vertices) {
    b += vertex_prefix;
    append_xyz(b, v);
    if (!w.maybe_flush()) return;
  }
  for (const auto& t : mesh.triangles) {
    b += face_prefix;
    append_ijk(b, t, index_base);
    if (!w.maybe_flush()) return;
  }
  w.flush();
}

std::string off_header(const MeshView& mesh) {
  std::string h = "OFF\n";
  append_uint(h, mesh.vertices.size());
  h += ' ';
  append_uint(h, mesh.triangles.size());
  h += " 0\n";
  return h;
}

std::string ply_header(const MeshView& mesh, const char* encoding) {
  std::string h = "ply\nformat ";
  h += encoding;
  h += " 1.0\nelement vertex ";
  append_uint(h, mesh.vertices.size());
  h += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_uint(h, mesh.triangles.size());
  h += "\nproperty list uchar int vertex_indices\nend_header\n";
  return h;
}

// The bytes of a value in little-endian order, whatever the host's order.
template <class T>
void append_little_endian(std::string& out, T value) {
  std::array<char, sizeof(T)> bytes;
  std::memcpy(bytes.data(), &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes.begin(), bytes.end());
  out.append(bytes.data(), bytes.size());
}

// Binary PLY: 24 bytes per vertex, 13 per triangle, about a third of the
// ASCII size and no number formatting at all.
void write_ply_binary(std::ostream& os, const MeshView& mesh) {
  BlockWriter w(os);
  std::string& b = w.buffer();
  b += ply_header(mesh, "binary_little_endian");
  for (const auto& v : mesh.vertices) {
    for (const double c : v) append_little_endian(b, c);
    if (!w.maybe_flush()) return;
  }
  for (const auto& t : mesh.triangles) {
    b += '\3';
    for (const std::uint32_t i : t) append_little_endian(b, static_cast<std::int32_t>(i));
    if (!w.maybe_flush()) return;
  }
  w.flush();
}

}  // namespace

void write_mesh(const std::filesystem::path& path, const MeshView& mesh, MeshFormat format) {
  validate(path, mesh, format);
  if (format == MeshFormat::gpkg) {
    write_file_atomically_by_name(
        path, [&](const std::filesystem::path& temporary) { detail::write_geopackage(temporary, path, mesh); });
    return;
  }
  write_file_atomically(path, [&](std::ostream& os) {
    switch (format) {
      case MeshFormat::off: write_elements(os, off_header(mesh), mesh, "", "3 ", 0); break;
      case MeshFormat::ply: write_ply_binary(os, mesh); break;
      case MeshFormat::ply_ascii: write_elements(os, ply_header(mesh, "ascii"), mesh, "", "3 ", 0); break;
      case MeshFormat::obj: write_elements(os, "", mesh, "v ", "f ", 1); break;
      case MeshFormat::landxml: detail::write_landxml(os, mesh, path.stem().string()); break;
      case MeshFormat::gpkg: break;  // Handled above: GDAL writes by file name.
    }
  });
}

void write_mesh(const std::filesystem::path& path, const MeshView& mesh) {
  const auto format = mesh_format_from_path(path);
  if (!format) {
    const std::string ext = path.extension().string();
    const std::string supported = "(supported: " + std::string(supported_mesh_extensions()) + ")";
    if (ext.empty()) fail(path, "missing mesh format extension " + supported);
    fail(path, "unknown mesh format extension '" + ext + "' " + supported);
  }
  write_mesh(path, mesh, *format);
}

}  // namespace tin::io
