// Internal: what every use of GDAL in io/ needs. GDAL's drivers are
// registered once; while a GdalQuiet is alive GDAL's messages are kept from
// stderr (they come back, worded by io/, in the exceptions) and the last one
// can be asked for.
#pragma once

#include <string>

#include <cpl_error.h>
#include <gdal.h>

#include "text_scan.hpp"

namespace tin::io::detail {

void register_gdal_drivers();

class GdalQuiet {
 public:
  GdalQuiet() {
    register_gdal_drivers();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~GdalQuiet() { CPLPopErrorHandler(); }
  GdalQuiet(const GdalQuiet&) = delete;
  GdalQuiet& operator=(const GdalQuiet&) = delete;

  // GDAL's last error message, or `fallback` when it left none.
  static std::string last_error(const char* fallback) {
    const char* message = CPLGetLastErrorMsg();
    return message && *message ? printable(message) : std::string(fallback);
  }
};

}  // namespace tin::io::detail
