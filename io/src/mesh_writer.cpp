#include "tin_io/mesh_writer.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <span>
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
void check_vertex(const std::filesystem::path& path, const std::array<double, 3>& v, std::size_t i) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
}

void check_triangle(const std::filesystem::path& path, const std::array<std::uint32_t, 3>& triangle, std::size_t t,
                    std::size_t nv) {
  for (const std::uint32_t corner : triangle)
    if (corner >= nv)
      fail(path, "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(corner) +
                     ", but there are only " + std::to_string(nv) + " vertices");
}

void check_count(const std::filesystem::path& path, std::size_t nv, MeshFormat format) {
  if ((format == MeshFormat::ply || format == MeshFormat::ply_ascii) &&
      nv > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    fail(path, "too many vertices for PLY 'int' indices");
}

// A source whose blocks are checked on their way to the writer, so that a
// source is read once: a bad element stops the writing, and the temporary
// file is removed (write_file_atomically), the target untouched.
class CheckedSource final : public MeshSource {
 public:
  CheckedSource(const std::filesystem::path& path, const MeshSource& mesh) : path_(path), mesh_(mesh) {}
  std::size_t vertex_count() const override { return mesh_.vertex_count(); }
  std::size_t triangle_count() const override { return mesh_.triangle_count(); }
  void each_vertex_block(const std::function<void(VertexBlock)>& take) const override {
    std::size_t i = 0;
    mesh_.each_vertex_block([&](VertexBlock block) {
      for (const auto& v : block) check_vertex(path_, v, i++);
      take(block);
    });
  }
  void each_triangle_block(const std::function<void(TriangleBlock)>& take) const override {
    std::size_t t = 0;
    const std::size_t nv = mesh_.vertex_count();
    mesh_.each_triangle_block([&](TriangleBlock block) {
      for (const auto& triangle : block) check_triangle(path_, triangle, t++, nv);
      take(block);
    });
  }

 private:
  const std::filesystem::path& path_;
  const MeshSource& mesh_;
};

void validate(const std::filesystem::path& path, const MeshView& mesh, MeshFormat format) {
  const std::size_t nv = mesh.vertices.size();
  for (std::size_t i = 0; i < nv; ++i) check_vertex(path, mesh.vertices[i], i);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) check_triangle(path, mesh.triangles[t], t, nv);
  if (!mesh.vertex_ids.empty() && mesh.vertex_ids.size() != nv)
    fail(path, std::to_string(mesh.vertex_ids.size()) + " vertex ids for " + std::to_string(nv) + " vertices");
  if (!mesh.vertex_descriptions.empty() && mesh.vertex_descriptions.size() != nv)
    fail(path, std::to_string(mesh.vertex_descriptions.size()) + " vertex descriptions for " + std::to_string(nv) +
                   " vertices");
  check_count(path, nv, format);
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
void write_elements(std::ostream& os, std::string header, const MeshSource& mesh, const char* vertex_prefix,
                    const char* face_prefix, std::uint32_t index_base) {
  BlockWriter w(os);
  std::string& b = w.buffer();
  b += header;
  bool ok = true;
  mesh.each_vertex_block([&](MeshSource::VertexBlock block) {
    for (const auto& v : block) {
      if (!ok) return;
      b += vertex_prefix;
      append_xyz(b, v);
      ok = w.maybe_flush();
    }
  });
  mesh.each_triangle_block([&](MeshSource::TriangleBlock block) {
    for (const auto& t : block) {
      if (!ok) return;
      b += face_prefix;
      append_ijk(b, t, index_base);
      ok = w.maybe_flush();
    }
  });
  if (ok) w.flush();
}

std::string off_header(const MeshSource& mesh) {
  std::string h = "OFF\n";
  append_uint(h, mesh.vertex_count());
  h += ' ';
  append_uint(h, mesh.triangle_count());
  h += " 0\n";
  return h;
}

std::string ply_header(const MeshSource& mesh, const char* encoding) {
  std::string h = "ply\nformat ";
  h += encoding;
  h += " 1.0\nelement vertex ";
  append_uint(h, mesh.vertex_count());
  h += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_uint(h, mesh.triangle_count());
  h += "\nproperty list uchar int vertex_indices\nend_header\n";
  return h;
}

// The bytes of a value in little-endian order, whatever the host's order.
template <class T>
void store_little_endian(char* at, T value) {
  std::memcpy(at, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(at, at + sizeof(T));
}

// Appends a block of records of `size` bytes each, encode(record, at)
// writing one at `at`: the buffer grows once per block, not per number.
template <class Record, class Encode>
void append_records(std::string& out, std::span<const Record> records, std::size_t size, Encode&& encode) {
  const std::size_t first = out.size();
  out.resize(first + records.size() * size);
  char* at = out.data() + first;
  for (const Record& record : records) {
    encode(record, at);
    at += size;
  }
}

// Appends the records in slices that fit the writer's block, handing each
// full block over: its two buffers then never grow past what they reserved
// (a source's block of 16384 vertices is 384 KiB; appended whole, it
// doubled both buffers, 4 MiB at the build's peak). False once the stream
// has failed.
template <class Record, class Encode>
bool append_in_blocks(BlockWriter& w, std::span<const Record> records, std::size_t size, Encode&& encode) {
  while (!records.empty()) {
    const std::size_t count = std::min(records.size(), std::max<std::size_t>(1, w.room() / size));
    append_records(w.buffer(), records.first(count), size, encode);
    records = records.subspan(count);
    if (!w.maybe_flush()) return false;
  }
  return true;
}

// Binary PLY: 24 bytes per vertex, 13 per triangle, about a third of the
// ASCII size and no number formatting at all.
void write_ply_binary(std::ostream& os, const MeshSource& mesh) {
  BlockWriter w(os);
  w.buffer() += ply_header(mesh, "binary_little_endian");
  bool ok = true;
  mesh.each_vertex_block([&](MeshSource::VertexBlock block) {
    ok = ok && append_in_blocks(w, block, 24, [](const std::array<double, 3>& v, char* at) {
           for (int i = 0; i < 3; ++i) store_little_endian(at + 8 * i, v[i]);
         });
  });
  mesh.each_triangle_block([&](MeshSource::TriangleBlock block) {
    ok = ok && append_in_blocks(w, block, 13, [](const std::array<std::uint32_t, 3>& t, char* at) {
           at[0] = '\3';
           for (int i = 0; i < 3; ++i) store_little_endian(at + 1 + 4 * i, static_cast<std::int32_t>(t[i]));
         });
  });
  if (ok) w.flush();
}

// OFF, PLY and OBJ, to an open stream.
void write_elements_as(std::ostream& os, const MeshSource& mesh, MeshFormat format) {
  switch (format) {
    case MeshFormat::off: write_elements(os, off_header(mesh), mesh, "", "3 ", 0); break;
    case MeshFormat::ply: write_ply_binary(os, mesh); break;
    case MeshFormat::ply_ascii: write_elements(os, ply_header(mesh, "ascii"), mesh, "", "3 ", 0); break;
    case MeshFormat::obj: write_elements(os, "", mesh, "v ", "f ", 1); break;
    case MeshFormat::landxml:
    case MeshFormat::gpkg: break;  // Not element lists: see write_mesh.
  }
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
    if (format == MeshFormat::landxml)
      detail::write_landxml(os, mesh, path.stem().string());
    else
      write_elements_as(os, MeshViewSource(mesh), format);
  });
}

void write_mesh(const std::filesystem::path& path, const MeshSource& mesh, MeshFormat format) {
  if (format == MeshFormat::landxml || format == MeshFormat::gpkg) {
    // Their writers take the whole mesh (LandXML numbers the points first,
    // GDAL writes by feature).
    Mesh whole;
    whole.vertices.reserve(mesh.vertex_count());
    whole.triangles.reserve(mesh.triangle_count());
    mesh.each_vertex_block([&](MeshSource::VertexBlock b) { whole.vertices.insert(whole.vertices.end(), b.begin(), b.end()); });
    mesh.each_triangle_block(
        [&](MeshSource::TriangleBlock b) { whole.triangles.insert(whole.triangles.end(), b.begin(), b.end()); });
    write_mesh(path, whole.view(), format);
    return;
  }
  check_count(path, mesh.vertex_count(), format);
  write_file_atomically(path, [&](std::ostream& os) { write_elements_as(os, CheckedSource(path, mesh), format); });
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
