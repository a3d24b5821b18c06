// A whole file read into memory, for inputs that are parsed whole (mesh
// files, edit scripts): one string of the file's size, the bytes as they are.
#pragma once

#include <filesystem>
#include <string>

namespace tin::io {

// The whole content of a file (or of a pipe, read to its end; the file's
// size is only where reading starts). Throws ParseError(path, 0, "cannot
// open: REASON") (also for a directory) or ParseError(path, 0, "cannot read:
// REASON"), REASON as the system words it.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace tin::io
