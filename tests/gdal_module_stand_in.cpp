// Stand-ins for the GDAL module, for test_cli_gdal_module: a module of
// another interface version (a module left by an older install), and, built
// with TIN_STAND_IN_WITHOUT_ENTRY, a shared library without the entry symbol.
#include "gdal_module_interface.hpp"

#ifdef TIN_STAND_IN_WITHOUT_ENTRY
extern "C" int tin_io_gdal_stand_in() { return 0; }
#else
extern "C" const tin::io::detail::GdalModuleTable* tin_io_gdal_table() {
  static const tin::io::detail::GdalModuleTable table = {tin::io::detail::gdal_module_interface_version + 1, nullptr,
                                                         nullptr, nullptr, nullptr, nullptr, nullptr};
  return &table;
}
#endif
