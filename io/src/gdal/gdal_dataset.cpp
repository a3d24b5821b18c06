#include "gdal_dataset.hpp"

#include <cpl_error.h>
#include <sys/stat.h>

#include <cerrno>
#include <system_error>

#include "tin_io/errors.hpp"

namespace tin::io::detail {

std::string gdal_last_error() {
  const char* message = CPLGetLastErrorMsg();
  return message && *message ? std::string(message) : std::string("unknown error");
}

GdalDataset::GdalDataset(const std::filesystem::path& path, unsigned kind, const char* what) {
  const std::string name = path.string();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw ParseError(name, 0, "cannot open: " + std::generic_category().message(errno));
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  handle_ = GDALOpenEx(path.c_str(), kind | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  const std::string message = gdal_last_error();
  CPLPopErrorHandler();
  if (!handle_) throw ParseError(name, 0, std::string("cannot open as a ") + what + ": " + message);
}

GdalDataset::~GdalDataset() {
  if (handle_) GDALClose(handle_);
}

}  // namespace tin::io::detail
