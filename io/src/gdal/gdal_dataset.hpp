// Internal to the GDAL module: opening a dataset with GDAL for the raster and
// vector readers. GDAL's messages are kept from the terminal while a reader
// runs and end up in the ParseError instead.
#pragma once

#include <gdal.h>

#include <filesystem>
#include <string>

namespace tin::io::detail {

// Owns a GDALDatasetH; closes it on every path out of a reader.
class GdalDataset {
 public:
  // kind: GDAL_OF_RASTER or GDAL_OF_VECTOR. Throws ParseError
  // "PATH: cannot open: <strerror>" when the file is missing, else
  // "PATH: cannot open as a <what>: <GDAL's message>".
  GdalDataset(const std::filesystem::path& path, unsigned kind, const char* what);
  ~GdalDataset();
  GdalDataset(const GdalDataset&) = delete;
  GdalDataset& operator=(const GdalDataset&) = delete;

  GDALDatasetH get() const { return handle_; }

 private:
  GDALDatasetH handle_ = nullptr;
};

// GDAL's last error message, or "unknown error".
std::string gdal_last_error();

}  // namespace tin::io::detail
