#include "gdal_session.hpp"

#include <mutex>

namespace tin::io::detail {

void register_gdal_drivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

std::string crs_wkt_of(const OGRSpatialReference* srs) {
  std::string text;
  char* wkt = nullptr;
  if (srs && srs->exportToWkt(&wkt) == OGRERR_NONE && wkt) text = wkt;
  CPLFree(wkt);
  return text;
}

}  // namespace tin::io::detail
