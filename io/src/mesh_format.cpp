#include "tin_io/mesh_format.hpp"

#include <array>
#include <string>
#include <utility>

namespace tin::io {
namespace {

constexpr std::array<std::pair<std::string_view, MeshFormat>, 6> names = {{
    {"off", MeshFormat::off},
    {"ply", MeshFormat::ply},
    {"ply-ascii", MeshFormat::ply_ascii},
    {"obj", MeshFormat::obj},
    {"landxml", MeshFormat::landxml},
    {"gpkg", MeshFormat::gpkg},
}};

}  // namespace

std::optional<MeshFormat> mesh_format_from_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  // "Terrain.OFF" from a case-insensitive file system is still OFF.
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  if (ext == ".off") return MeshFormat::off;
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".xml") return MeshFormat::landxml;
  if (ext == ".gpkg") return MeshFormat::gpkg;
  return std::nullopt;
}

std::optional<MeshFormat> mesh_format_from_name(std::string_view name) {
  for (const auto& [text, format] : names)
    if (text == name) return format;
  return std::nullopt;
}

std::string_view mesh_format_name(MeshFormat format) {
  for (const auto& [text, f] : names)
    if (f == format) return text;
  return "unknown";
}

std::string_view supported_mesh_extensions() { return ".off, .ply, .obj, .xml, .gpkg"; }

std::string_view supported_mesh_format_names() { return "off, ply, ply-ascii, obj, landxml, gpkg"; }

}  // namespace tin::io
