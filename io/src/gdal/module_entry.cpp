// The GDAL module's one exported symbol: the table of gdal_module_interface.hpp
// over the functions of module_formats.hpp. Each entry point catches
// everything, so that no exception has to cross the dlopen() boundary (the
// module is built with hidden visibility: its copies of ParseError and the
// text helpers are its own).
#include <gdal.h>

#include <exception>
#include <new>

#include "gdal_module_interface.hpp"
#include "module_formats.hpp"
#include "tin_io/errors.hpp"

namespace tin::io::gdal {
namespace {

using detail::GdalFailure;

template <class Work>
bool guarded(GdalFailure& failure, Work&& work) noexcept {
  try {
    work();
    return true;
  } catch (const ParseError& e) {
    failure = {GdalFailure::Kind::parse, e.path, e.line, e.reason};
  } catch (const WriteError& e) {
    failure = {GdalFailure::Kind::write, "", 0, e.what()};
  } catch (const std::bad_alloc&) {
    failure = {GdalFailure::Kind::out_of_memory, "", 0, ""};
  } catch (const std::exception& e) {
    failure = {GdalFailure::Kind::other, "", 0, e.what()};
  } catch (...) {
    failure = {GdalFailure::Kind::other, "", 0, "an unknown exception in the GDAL module"};
  }
  return false;
}

bool read_raster_points_entry(const std::filesystem::path& path, PointTable& out, GdalFailure& failure) noexcept {
  return guarded(failure, [&] { out = read_raster_points(path); });
}

bool read_layer_points_entry(const std::filesystem::path& path, const OgrReadOptions& options, PointTable& out,
                             GdalFailure& failure) noexcept {
  return guarded(failure, [&] { out = read_layer_points(path, options); });
}

bool write_geopackage_entry(const std::filesystem::path& path, const std::filesystem::path& target,
                            const MeshView& mesh, GdalFailure& failure) noexcept {
  return guarded(failure, [&] { write_geopackage(path, target, mesh); });
}

bool read_geopackage_entry(const std::filesystem::path& path, Mesh& out, GdalFailure& failure) noexcept {
  return guarded(failure, [&] { out = read_geopackage(path); });
}

bool write_raster_entry(const std::filesystem::path& path, const std::filesystem::path& target, const Raster& raster,
                        RasterFormat format, GdalFailure& failure) noexcept {
  return guarded(failure, [&] { write_raster(path, target, raster, format); });
}

bool read_raster_entry(const std::filesystem::path& path, Raster& out, GdalFailure& failure) noexcept {
  return guarded(failure, [&] { out = read_raster(path); });
}

constexpr detail::GdalModuleTable table = {
    detail::gdal_module_interface_version,
    read_raster_points_entry,
    read_layer_points_entry,
    write_geopackage_entry,
    read_geopackage_entry,
    write_raster_entry,
    read_raster_entry,
};

}  // namespace
}  // namespace tin::io::gdal

// Its name is detail::gdal_module_entry_symbol. tin_io calls it once, right
// after loading the module, which is when GDAL's drivers are registered.
extern "C" __attribute__((visibility("default"))) const tin::io::detail::GdalModuleTable* tin_io_gdal_table() {
  static const bool registered = (GDALAllRegister(), true);
  static_cast<void>(registered);
  return &tin::io::gdal::table;
}
