#include "command_options.hpp"

#include <charconv>
#include <cmath>

#include "arguments.hpp"

namespace tin::cli {

LocateMethod parse_locate(const std::string& name) {
  if (name == "dag") return LocateMethod::history_dag;
  if (name == "bucket") return LocateMethod::bucketing;
  if (name == "walk") return LocateMethod::walk;
  throw UsageError("--locate takes dag, bucket or walk, not '" + name + "'");
}

io::MeshFormat output_format(const std::filesystem::path& output) {
  const auto format = io::mesh_format_from_path(output);
  if (!format)
    throw UsageError("cannot tell the mesh format of '" + output.string() + "' (supported: " +
                     std::string(io::supported_mesh_extensions()) + ")");
  return *format;
}

namespace {

io::MeshFormat named_format(const std::string& name) {
  const auto format = io::mesh_format_from_name(name);
  if (!format)
    throw UsageError("unknown mesh format '" + name + "' (supported: " +
                     std::string(io::supported_mesh_format_names()) + ")");
  return *format;
}

}  // namespace

io::MeshFormat output_mesh_format(const std::filesystem::path& output, const std::optional<std::string>& format_name,
                                  bool ascii) {
  io::MeshFormat format = format_name ? named_format(*format_name) : output_format(output);
  if (ascii) {
    if (format != io::MeshFormat::ply && format != io::MeshFormat::ply_ascii)
      throw UsageError("--ascii applies to PLY output only");
    format = io::MeshFormat::ply_ascii;
  }
  return format;
}

io::MeshFormat input_mesh_format(const std::filesystem::path& input, const std::optional<std::string>& format_name) {
  if (format_name) return named_format(*format_name);
  const auto format = io::mesh_format_from_path(input);
  if (!format)
    throw UsageError("cannot tell the mesh format of '" + input.string() + "' (supported: " +
                     std::string(io::supported_mesh_extensions()) + "; or --input-format NAME)");
  return *format;
}

bool ascii_requested(const Arguments& args) { return args.flag("ascii") || args.flag("ply-ascii"); }

double parse_number(const std::string& option, const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw UsageError("option --" + option + " takes a number, not '" + text + "'");
  return value;
}

}  // namespace tin::cli
