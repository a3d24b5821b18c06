// Replacing a file so that readers (and a crash) see either the old content
// or the complete new content, never a partial file.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace tin::io {

// Calls fill(os) on a stream into a new temporary file in the same directory
// as `path` (".NAME.tmp.<pid>.<counter>", created exclusively, with the
// permissions of an existing target preserved), then flushes it, checks the
// stream, fsyncs, closes and std::filesystem::rename()s it onto `path`, and
// finally fsyncs the directory so the rename itself is durable. Same directory
// because rename is only atomic within one file system.
//
// On any failure the temporary file is removed, an existing target is left
// untouched, and WriteError("PATH: REASON") is thrown, e.g.
//   PATH: cannot create temporary file 'DIR/.NAME.tmp.12.0': No such file or directory
//   PATH: cannot write: No space left on device
//   PATH: cannot rename temporary file onto target: Is a directory
// An exception from fill is passed on if it is a WriteError or ParseError;
// any other is reported as WriteError("PATH: " + e.what()) with the original
// nested (std::throw_with_nested), so nothing else leaves tin_io.
// If fill leaves the stream failed (failbit/badbit), that is a failure too.
//
// If `path` is a symbolic link, the link itself is replaced.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill);

// The same promise for libraries that write a file by name (GDAL): produce
// is called with a path of the same file name inside a new private directory
// ".NAME.tmp.<pid>.XXXXXX" next to `path`, creates the file there (and any
// side files it likes, e.g. an ESRI grid's ".prj"), and returns; then every
// file it made is fsynced and renamed into the target's directory (side files
// first, the file itself last) and the private directory removed. On any
// failure the private directory and everything in it is removed and
// WriteError("PATH: REASON") thrown, as above, e.g.
//   PATH: cannot create temporary directory 'DIR/.NAME.tmp.12.XXXXXX': Permission denied
//   PATH: the writer created no file
void write_file_atomically_by_name(const std::filesystem::path& path,
                                   const std::function<void(const std::filesystem::path& temporary)>& produce);

}  // namespace tin::io
