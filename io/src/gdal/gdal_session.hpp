// Internal to the GDAL module: what every use of GDAL in io/ needs (the
// drivers are registered when the module loads, module_entry.cpp). While a
// GdalQuiet is alive GDAL's messages are kept from stderr (they come back,
// worded by io/, in the exceptions) and the last one can be asked for.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <cpl_error.h>
#include <gdal.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "text_scan.hpp"

namespace tin::io::detail {

// Closes a dataset (and so flushes it) when the handle goes.
struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using DatasetHandle = std::unique_ptr<GDALDataset, DatasetCloser>;

// Throws ParseError(path, 0, "cannot open: <strerror>") unless the file can
// be opened for reading: the messages of the text readers, not GDAL's.
void require_readable(const std::filesystem::path& path);

// The CRS as WKT, or "" when there is none.
std::string crs_wkt_of(const OGRSpatialReference* srs);

class GdalQuiet {
 public:
  GdalQuiet() {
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
