// Internal: the GDAL module, loaded on first use. Where it is looked for, in
// this order:
//   $TIN_GDAL_MODULE, when set and not empty: that file and no other (a
//     name without a '/' is searched for as dlopen() does);
//   EXE/../lib/tin/libtin_io_gdal.so, EXE the directory of /proc/self/exe
//     (the install layout, PREFIX/bin/tin and PREFIX/lib/tin/, and the build
//     tree's, build/bin/ and build/lib/tin/);
//   the module's path in the build tree this tin_io was built in.
// The first candidate that exists is loaded (the first of all when none does,
// so that its error is the one reported). The outcome, either way, is kept
// for the life of the process: the module is never unloaded, and GDAL's
// drivers are registered once, when it loads.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "gdal_module_interface.hpp"

namespace tin::io::detail {

// The module's table, for `doing` (e.g. "reading a raster") on the file
// `path`. When the module cannot be loaded, throws
//   ParseError(path, 0, "DOING needs GDAL, and the GDAL module (MODULE) could not be loaded: REASON")
// (gdal_for_reading) or WriteError("PATH: " + the same) (gdal_for_writing),
// REASON being dlerror()'s text or a mismatch of interface versions.
const GdalModuleTable& gdal_for_reading(const std::filesystem::path& path, std::string_view doing);
const GdalModuleTable& gdal_for_writing(const std::filesystem::path& path, std::string_view doing);

// Throws what the module's entry point threw: the same ParseError (path,
// line, reason), WriteError (what()), std::bad_alloc, or std::runtime_error.
[[noreturn]] void throw_gdal_failure(const GdalFailure& failure);

}  // namespace tin::io::detail
