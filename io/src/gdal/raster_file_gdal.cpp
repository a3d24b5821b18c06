// The GDAL half of raster.hpp: writing a grid with GTiff or AAIGrid, reading
// any raster; the formats' names and the atomic replacement are tin_io's
// (raster_format.cpp, gdal_formats.cpp).
#include "module_formats.hpp"

#include <memory>
#include <string>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "gdal_session.hpp"
#include "tin_io/errors.hpp"

namespace tin::io::gdal {
namespace {

using detail::DatasetHandle;
using detail::GdalQuiet;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
  throw WriteError(path.string() + ": " + reason);
}

// The grid in a GDAL dataset.
void fill_dataset(GDALDataset& dataset, const Raster& raster, const std::filesystem::path& target) {
  double transform[6] = {raster.west, raster.cell_size, 0.0, raster.north, 0.0, -raster.cell_size};
  if (dataset.SetGeoTransform(transform) != CE_None)
    fail(target, "cannot set the geotransform: " + GdalQuiet::last_error("GDAL error"));
  if (!raster.crs_wkt.empty()) {
    OGRSpatialReference srs;
    if (srs.SetFromUserInput(raster.crs_wkt.c_str()) != OGRERR_NONE)
      fail(target, "the coordinate reference system is not understood by GDAL");
    dataset.SetSpatialRef(&srs);
  }
  GDALRasterBand* band = dataset.GetRasterBand(1);
  band->SetNoDataValue(raster.nodata);
  if (band->RasterIO(GF_Write, 0, 0, static_cast<int>(raster.columns), static_cast<int>(raster.rows),
                     const_cast<double*>(raster.values.data()), static_cast<int>(raster.columns),
                     static_cast<int>(raster.rows), GDT_Float64, 0, 0, nullptr) != CE_None)
    fail(target, "cannot write the cells: " + GdalQuiet::last_error("GDAL error"));
}

}  // namespace

void write_raster(const std::filesystem::path& temporary, const std::filesystem::path& target, const Raster& raster,
                  RasterFormat format) {
  const GdalQuiet quiet;
  GDALDriverManager* drivers = GetGDALDriverManager();
  const int columns = static_cast<int>(raster.columns), rows = static_cast<int>(raster.rows);
  if (format == RasterFormat::geotiff) {
    GDALDriver* driver = drivers->GetDriverByName("GTiff");
    if (!driver) fail(target, "GDAL has no GTiff driver");
    CPLStringList options;
    options.SetNameValue("COMPRESS", "DEFLATE");
    options.SetNameValue("PREDICTOR", "3");  // Floating-point differences: compress elevations well.
    options.SetNameValue("TILED", "YES");
    DatasetHandle dataset(driver->Create(temporary.c_str(), columns, rows, 1, GDT_Float64, options.List()));
    if (!dataset) fail(target, "cannot create raster: " + GdalQuiet::last_error("GDAL error"));
    fill_dataset(*dataset, raster, target);
    CPLErrorReset();
    dataset.reset();
  } else {
    // AAIGrid writes only by copying a finished dataset.
    GDALDriver* memory = drivers->GetDriverByName("MEM");
    GDALDriver* driver = drivers->GetDriverByName("AAIGrid");
    if (!memory || !driver) fail(target, "GDAL has no AAIGrid driver");
    DatasetHandle source(memory->Create("", columns, rows, 1, GDT_Float64, nullptr));
    if (!source) fail(target, "cannot create raster: " + GdalQuiet::last_error("GDAL error"));
    fill_dataset(*source, raster, target);
    CPLStringList options;
    options.SetNameValue("FORCE_CELLSIZE", "YES");
    options.SetNameValue("SIGNIFICANT_DIGITS", "17");  // Doubles read back exactly.
    DatasetHandle copy(driver->CreateCopy(temporary.c_str(), source.get(), FALSE, options.List(), nullptr, nullptr));
    if (!copy) fail(target, "cannot create raster: " + GdalQuiet::last_error("GDAL error"));
    CPLErrorReset();
    copy.reset();
  }
  if (CPLGetLastErrorType() >= CE_Failure) fail(target, "cannot close raster: " + GdalQuiet::last_error("GDAL error"));
}

Raster read_raster(const std::filesystem::path& path) {
  const std::string name = path.string();
  detail::require_readable(path);
  const GdalQuiet quiet;
  // GDAL reads an ESRI ASCII grid with decimals as Float32 unless told.
  CPLSetThreadLocalConfigOption("AAIGRID_DATATYPE", "Float64");
  DatasetHandle dataset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  CPLSetThreadLocalConfigOption("AAIGRID_DATATYPE", nullptr);
  if (!dataset || dataset->GetRasterCount() < 1)
    throw ParseError(name, 0, "cannot open as a raster: " + GdalQuiet::last_error("no raster band"));
  double transform[6];
  if (dataset->GetGeoTransform(transform) != CE_None || transform[2] != 0 || transform[4] != 0 ||
      transform[1] != -transform[5] || transform[5] >= 0)
    throw ParseError(name, 0, "the raster's rows are not north-up with square cells");
  Raster raster;
  raster.columns = static_cast<std::size_t>(dataset->GetRasterXSize());
  raster.rows = static_cast<std::size_t>(dataset->GetRasterYSize());
  raster.west = transform[0];
  raster.north = transform[3];
  raster.cell_size = transform[1];
  GDALRasterBand* band = dataset->GetRasterBand(1);
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  if (has_nodata) raster.nodata = nodata;
  raster.values.resize(raster.columns * raster.rows);
  if (band->RasterIO(GF_Read, 0, 0, dataset->GetRasterXSize(), dataset->GetRasterYSize(), raster.values.data(),
                     dataset->GetRasterXSize(), dataset->GetRasterYSize(), GDT_Float64, 0, 0, nullptr) != CE_None)
    throw ParseError(name, 0, "cannot read the cells: " + GdalQuiet::last_error("GDAL error"));
  raster.crs_wkt = detail::crs_wkt_of(dataset->GetSpatialRef());
  return raster;
}

}  // namespace tin::io::gdal
