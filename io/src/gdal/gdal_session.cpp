#include "gdal_session.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "tin_io/errors.hpp"

namespace tin::io::detail {

void require_readable(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ParseError(path.string(), 0, "cannot open: " + std::generic_category().message(errno));
  ::close(fd);
}

std::string crs_wkt_of(const OGRSpatialReference* srs) {
  std::string text;
  char* wkt = nullptr;
  if (srs && srs->exportToWkt(&wkt) == OGRERR_NONE && wkt) text = wkt;
  CPLFree(wkt);
  return text;
}

}  // namespace tin::io::detail
