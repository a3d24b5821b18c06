#include "gdal_session.hpp"

#include <mutex>

namespace tin::io::detail {

void register_gdal_drivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

}  // namespace tin::io::detail
