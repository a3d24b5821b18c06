// Option values that several subcommands share.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "tin/triangulation.hpp"
#include "tin_io/mesh_format.hpp"

namespace tin::cli {

class Arguments;

// --locate dag|bucket|walk
LocateMethod parse_locate(const std::string& name);

// The mesh format of -o OUTPUT by its extension; a UsageError when unknown,
// so that a bad output name fails before any work.
io::MeshFormat output_format(const std::filesystem::path& output);

// The output mesh format: `format_name` (--format or --output-format) when
// given, else by the extension of `output`; with `ascii` (--ascii,
// --ply-ascii) a PLY is written in ASCII. UsageError for unknown names or
// extensions, and for --ascii with a format other than PLY.
io::MeshFormat output_mesh_format(const std::filesystem::path& output, const std::optional<std::string>& format_name,
                                  bool ascii);
// The same for an input TIN (--input-format, else the extension).
io::MeshFormat input_mesh_format(const std::filesystem::path& input, const std::optional<std::string>& format_name);

// Whether --ascii or --ply-ascii was given.
bool ascii_requested(const Arguments& args);

// A finite number for an option such as --cell; UsageError otherwise.
double parse_number(const std::string& option, const std::string& text);

}  // namespace tin::cli
