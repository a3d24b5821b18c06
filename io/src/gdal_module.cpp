#include "gdal_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <new>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "tin_io/errors.hpp"

// CMake gives both: the module's file name, and its full path in the build
// tree (io/CMakeLists.txt).
#if !defined(TIN_GDAL_MODULE_FILE_NAME) || !defined(TIN_GDAL_MODULE_BUILD_PATH)
#error "TIN_GDAL_MODULE_FILE_NAME and TIN_GDAL_MODULE_BUILD_PATH must be defined"
#endif

namespace tin::io::detail {
namespace {

struct LoadedModule {
  const GdalModuleTable* table = nullptr;  // null when it could not be loaded
  std::string path;                        // the file loaded, or tried
  std::string error;                       // why it could not be loaded
};

std::string last_dlerror() {
  const char* text = ::dlerror();
  return text ? std::string(text) : std::string("unknown error");
}

LoadedModule open_module(const std::string& path) {
  LoadedModule module{nullptr, path, ""};
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    module.error = last_dlerror();
    return module;
  }
  const auto entry = reinterpret_cast<GdalModuleEntry>(::dlsym(handle, gdal_module_entry_symbol));
  if (!entry) {
    module.error = last_dlerror();
    ::dlclose(handle);
    return module;
  }
  const GdalModuleTable* table = entry();
  if (table->version != gdal_module_interface_version) {
    module.error = "it has interface version " + std::to_string(table->version) + ", this tin needs version " +
                   std::to_string(gdal_module_interface_version);
    ::dlclose(handle);
    return module;
  }
  // Kept loaded for the life of the process: GDAL has no clean unloading.
  module.table = table;
  return module;
}

std::vector<std::string> candidates() {
  if (const char* chosen = std::getenv("TIN_GDAL_MODULE"); chosen && *chosen) return {chosen};
  std::vector<std::string> paths;
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error)
    paths.push_back((executable.parent_path().parent_path() / "lib" / "tin" / TIN_GDAL_MODULE_FILE_NAME).string());
  if (paths.empty() || paths.front() != TIN_GDAL_MODULE_BUILD_PATH) paths.push_back(TIN_GDAL_MODULE_BUILD_PATH);
  return paths;
}

LoadedModule load() {
  const std::vector<std::string> paths = candidates();
  for (const std::string& path : paths) {
    std::error_code error;
    if (std::filesystem::exists(path, error)) return open_module(path);
  }
  return open_module(paths.front());
}

const LoadedModule& module() {
  static const LoadedModule loaded = load();
  return loaded;
}

std::string not_loaded(std::string_view doing, const LoadedModule& loaded) {
  return std::string(doing) + " needs GDAL, and the GDAL module (" + loaded.path +
         ") could not be loaded: " + loaded.error;
}

}  // namespace

const GdalModuleTable& gdal_for_reading(const std::filesystem::path& path, std::string_view doing) {
  const LoadedModule& loaded = module();
  if (!loaded.table) throw ParseError(path.string(), 0, not_loaded(doing, loaded));
  return *loaded.table;
}

const GdalModuleTable& gdal_for_writing(const std::filesystem::path& path, std::string_view doing) {
  const LoadedModule& loaded = module();
  if (!loaded.table) throw WriteError(path.string() + ": " + not_loaded(doing, loaded));
  return *loaded.table;
}

void throw_gdal_failure(const GdalFailure& failure) {
  switch (failure.kind) {
    case GdalFailure::Kind::parse: throw ParseError(failure.path, failure.line, failure.message);
    case GdalFailure::Kind::write: throw WriteError(failure.message);
    case GdalFailure::Kind::out_of_memory: throw std::bad_alloc();
    case GdalFailure::Kind::other: break;
  }
  throw std::runtime_error(failure.message);
}

}  // namespace tin::io::detail
