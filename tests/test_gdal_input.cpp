// Rasters and point layers read through GDAL. The inputs are made here with
// GDAL itself (GeoTIFF, GeoPackage, Shapefile) or written as text (GeoJSON).
#include <gtest/gtest.h>

#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tin_io/errors.hpp"
#include "tin_io/gdal_raster_reader.hpp"
#include "tin_io/ogr_point_reader.hpp"
#include "tin_io/point_input.hpp"

#include "io_test_support.hpp"

namespace fs = std::filesystem;
using namespace tin::io;
using tin::io::testing::parse_error_of;
using tin::io::testing::TempDir;

namespace {



std::string utm32_wkt() {
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(srs, 32632);
  char* wkt = nullptr;
  OSRExportToWkt(srs, &wkt);
  std::string out = wkt;
  CPLFree(wkt);
  OSRDestroySpatialReference(srs);
  return out;
}

// A width x height Float32 GeoTIFF with the given cells (row-major).
void write_tiff(const fs::path& path, int width, int height, const std::vector<float>& cells,
                const std::array<double, 6>* transform, const double* nodata, const std::string& wkt = "") {
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  GDALDatasetH ds = GDALCreate(driver, path.c_str(), width, height, 1, GDT_Float32, nullptr);
  ASSERT_NE(ds, nullptr);
  if (transform) GDALSetGeoTransform(ds, const_cast<double*>(transform->data()));
  if (!wkt.empty()) GDALSetProjection(ds, wkt.c_str());
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  if (nodata) GDALSetRasterNoDataValue(band, *nodata);
  ASSERT_EQ(GDALRasterIO(band, GF_Write, 0, 0, width, height, const_cast<float*>(cells.data()), width, height,
                         GDT_Float32, 0, 0),
            CE_None);
  GDALClose(ds);
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// GDAL's drivers, registered once before any test makes a file.
const bool gdal_registered = [] {
  GDALAllRegister();
  return true;
}();

}  // namespace

// ---- rasters -------------------------------------------------------------------

TEST(GdalRaster, CellCentresNodataSkippedCrsKept) {
  TempDir dir;
  const std::array<double, 6> g = {1000.0, 10.0, 0.0, 5000.0, 0.0, -10.0};
  const double nodata = -9999.0;
  // 3 columns, 2 rows; two cells are nodata.
  write_tiff(dir / "dem.tif", 3, 2, {1.5f, -9999.0f, 3.5f, 4.5f, 5.5f, -9999.0f}, &g, &nodata, utm32_wkt());
  const PointTable t = read_point_table(dir / "dem.tif");
  ASSERT_EQ(t.size(), 4u);
  const std::vector<std::array<double, 4>> expected = {
      {1005.0, 4995.0, 1.5, 1}, {1025.0, 4995.0, 3.5, 3}, {1005.0, 4985.0, 4.5, 4}, {1015.0, 4985.0, 5.5, 5}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(t.x[i], expected[i][0]) << i;
    EXPECT_EQ(t.y[i], expected[i][1]) << i;
    EXPECT_EQ(t.z[i], expected[i][2]) << i;
    EXPECT_EQ(t.source_line[i], expected[i][3]) << i;
  }
  EXPECT_NE(t.crs_wkt.find("UTM zone 32N"), std::string::npos) << t.crs_wkt;
}

TEST(GdalRaster, RotatedGeotransform) {
  TempDir dir;
  const std::array<double, 6> g = {100.0, 2.0, 0.5, 200.0, 0.25, -3.0};
  write_tiff(dir / "r.tif", 2, 2, {1, 2, 3, 4}, &g, nullptr);
  const PointTable t = read_gdal_raster(dir / "r.tif");
  ASSERT_EQ(t.size(), 4u);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * 2 + c);
      EXPECT_EQ(t.x[i], g[0] + (c + 0.5) * g[1] + (r + 0.5) * g[2]);
      EXPECT_EQ(t.y[i], g[3] + (c + 0.5) * g[4] + (r + 0.5) * g[5]);
      EXPECT_EQ(t.z[i], double(i + 1));
    }
}

TEST(GdalRaster, AsciiGridThroughTheGdalFormat) {
  TempDir dir;
  write_text(dir / "dem.asc",
             "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nNODATA_value -1\n5 -1\n7 8\n");
  PointReadOptions options;
  options.format = PointFormat::gdal;
  const PointTable t = read_point_table(dir / "dem.asc", options);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.x[0], 0.5);
  EXPECT_EQ(t.y[0], 1.5);
  EXPECT_EQ(t.z[0], 5.0);
}

TEST(GdalRaster, Errors) {
  TempDir dir;
  const std::array<double, 6> g = {0, 1, 0, 0, 0, -1};
  const double nodata = 0.0;
  write_tiff(dir / "empty.tif", 2, 3, std::vector<float>(6, 0.0f), &g, &nodata);
  EXPECT_EQ(parse_error_of([&] { read_gdal_raster(dir / "empty.tif"); }),
            (dir / "empty.tif").string() + ": no valid cells: all 6 cells are nodata");
  write_tiff(dir / "loose.tif", 2, 2, {1, 2, 3, 4}, nullptr, nullptr);
  EXPECT_EQ(parse_error_of([&] { read_gdal_raster(dir / "loose.tif"); }),
            (dir / "loose.tif").string() + ": the raster has no geotransform, so its cells have no coordinates");
  EXPECT_EQ(parse_error_of([&] { read_gdal_raster(dir / "missing.tif"); }),
            (dir / "missing.tif").string() + ": cannot open: No such file or directory");
  write_text(dir / "junk.tif", "not a tiff at all");
  const std::string junk = parse_error_of([&] { read_gdal_raster(dir / "junk.tif"); });
  EXPECT_EQ(junk.rfind((dir / "junk.tif").string() + ": cannot open as a raster: ", 0), 0u) << junk;
}

// ---- vector layers -------------------------------------------------------------

TEST(OgrPoints, GeoJsonPointZMultiPointAndIds) {
  TempDir dir;
  write_text(dir / "pts.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "A1", "code": "tree"}, "geometry": {"type": "Point", "coordinates": [10.5, 20.25, 3.0]}},
    {"type": "Feature", "properties": {"name": "B2", "code": "rock"}, "geometry": {"type": "MultiPoint", "coordinates": [[1, 2, 3], [4, 5, 6]]}}
  ]})");
  const PointTable t = read_point_table(dir / "pts.geojson");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.x[0], 10.5);
  EXPECT_EQ(t.y[0], 20.25);
  EXPECT_EQ(t.z[0], 3.0);
  EXPECT_EQ(t.z[2], 6.0);
  ASSERT_TRUE(t.has_ids());
  EXPECT_EQ(t.id[0], "A1");
  EXPECT_EQ(t.id[1], "B2");
  EXPECT_EQ(t.id[2], "B2:2");
  ASSERT_TRUE(t.has_descriptions());
  EXPECT_EQ(t.description[2], "rock");
  EXPECT_EQ(t.source_line[2], 2u);
  EXPECT_NE(t.crs_wkt.find("WGS 84"), std::string::npos);  // GeoJSON is always WGS 84
}

TEST(OgrPoints, ElevationFieldAndErrors) {
  TempDir dir;
  const fs::path flat = dir / "flat.json";
  write_text(flat, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"H": 12.5, "label": "x"}, "geometry": {"type": "Point", "coordinates": [1, 2]}},
    {"type": "Feature", "properties": {"H": null, "label": "y"}, "geometry": {"type": "Point", "coordinates": [3, 4]}}
  ]})");
  EXPECT_EQ(parse_error_of([&] { read_ogr_points(flat); }),
            flat.string() + ":1: feature 1 has no Z: name an elevation field with --elevation-field");
  EXPECT_EQ(parse_error_of([&] { read_ogr_points(flat, OgrReadOptions{"", "H", ""}); }),
            flat.string() + ":2: feature 2 has no value in field 'H'");
  EXPECT_EQ(parse_error_of([&] { read_ogr_points(flat, OgrReadOptions{"", "Height", ""}); }),
            flat.string() + ": layer 'flat' has no field 'Height' (fields: H, label)");
  EXPECT_EQ(parse_error_of([&] { read_ogr_points(flat, OgrReadOptions{"", "label", ""}); }),
            flat.string() + ": field 'label' of layer 'flat' is not numeric (String)");
  EXPECT_EQ(parse_error_of([&] { read_ogr_points(flat, OgrReadOptions{"nope", "", ""}); }),
            flat.string() + ": no layer named 'nope'");

  const fs::path line = dir / "line.geojson";
  write_text(line, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[1, 2, 3], [4, 5, 6]]}}]})");
  EXPECT_EQ(parse_error_of([&] { read_ogr_points(line); }),
            line.string() + ":1: feature 1 is a Line String, not a point or multipoint");
}

namespace {

// A PointZ layer with a name and an elevation field, through OGR.
void write_layer(const fs::path& path, const char* driver_name) {
  GDALDriverH driver = GDALGetDriverByName(driver_name);
  GDALDatasetH ds = GDALCreate(driver, path.c_str(), 0, 0, 0, GDT_Unknown, nullptr);
  ASSERT_NE(ds, nullptr);
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  OSRImportFromEPSG(srs, 32632);
  OGRLayerH layer = GDALDatasetCreateLayer(ds, "survey", srs, wkbPoint25D, nullptr);
  OSRDestroySpatialReference(srs);
  OGRFieldDefnH name = OGR_Fld_Create("Point", OFTString);
  OGR_L_CreateField(layer, name, TRUE);
  OGR_Fld_Destroy(name);
  OGRFieldDefnH h = OGR_Fld_Create("H", OFTReal);
  OGR_L_CreateField(layer, h, TRUE);
  OGR_Fld_Destroy(h);
  const double coords[3][3] = {{500000.5, 4000000.25, 10.0}, {500010.0, 4000005.0, 11.0}, {500003.0, 4000010.0, 12.0}};
  for (int k = 0; k < 3; ++k) {
    OGRFeatureH f = OGR_F_Create(OGR_L_GetLayerDefn(layer));
    OGR_F_SetFieldString(f, 0, ("P" + std::to_string(k + 1)).c_str());
    OGR_F_SetFieldDouble(f, 1, 100.0 + k);
    OGRGeometryH g = OGR_G_CreateGeometry(wkbPoint25D);
    OGR_G_SetPoint(g, 0, coords[k][0], coords[k][1], coords[k][2]);
    OGR_F_SetGeometryDirectly(f, g);
    ASSERT_EQ(OGR_L_CreateFeature(layer, f), OGRERR_NONE);
    OGR_F_Destroy(f);
  }
  GDALClose(ds);
}

}  // namespace

TEST(OgrPoints, GeoPackageAndShapefileMadeWithOgr) {
  TempDir dir;
  for (const auto& [file, driver] : {std::pair{"survey.gpkg", "GPKG"}, std::pair{"survey.shp", "ESRI Shapefile"}}) {
    SCOPED_TRACE(driver);
    write_layer(dir / file, driver);
    const PointTable t = read_point_table(dir / file);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t.x[0], 500000.5);
    EXPECT_EQ(t.y[0], 4000000.25);
    EXPECT_EQ(t.z[2], 12.0);
    EXPECT_EQ(t.id[1], "P2");  // the "Point" field, found by its name
    EXPECT_NE(t.crs_wkt.find("UTM zone 32N"), std::string::npos);
    PointReadOptions options;
    options.elevation_field = "H";
    EXPECT_EQ(read_point_table(dir / file, options).z[2], 102.0);
    options.id_field = "H";
    EXPECT_EQ(read_point_table(dir / file, options).id[0].rfind("100", 0), 0u);
  }
}
