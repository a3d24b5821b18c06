// A TIN as an OGC GeoPackage, through GDAL/OGR: see mesh_writer.hpp and
// mesh_reader.hpp for the layout.
#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>

#include <gdal_priv.h>
#include <ogr_feature.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>
#include <ogr_spatialref.h>

#include "gdal_session.hpp"
#include "module_formats.hpp"
#include "tin_io/errors.hpp"

namespace tin::io::gdal {

using detail::crs_wkt_of;
using detail::DatasetHandle;
using detail::GdalQuiet;

namespace {

[[noreturn]] void write_fail(const std::filesystem::path& target, const std::string& reason) {
  throw WriteError(target.string() + ": " + reason);
}

void check(OGRErr error, const std::filesystem::path& target, const char* what) {
  if (error != OGRERR_NONE) write_fail(target, std::string(what) + ": " + GdalQuiet::last_error("GDAL error"));
}

OGRFieldDefn field(const char* name, OGRFieldType type) { return OGRFieldDefn(name, type); }

}  // namespace

void write_geopackage(const std::filesystem::path& path, const std::filesystem::path& target, const MeshView& mesh) {
  const GdalQuiet quiet;
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
  if (!driver) write_fail(target, "GDAL has no GPKG driver");
  DatasetHandle dataset(driver->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!dataset) write_fail(target, "cannot create GeoPackage: " + GdalQuiet::last_error("GDAL error"));

  OGRSpatialReference srs;
  const bool has_crs = !mesh.crs_wkt.empty();
  if (has_crs) {
    if (srs.SetFromUserInput(std::string(mesh.crs_wkt).c_str()) != OGRERR_NONE)
      write_fail(target, "the coordinate reference system is not understood by GDAL");
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting, whatever the CRS's axis order.
  }
  OGRLayer* points = dataset->CreateLayer("points", has_crs ? &srs : nullptr, wkbPoint25D, nullptr);
  OGRLayer* triangles = dataset->CreateLayer("triangles", has_crs ? &srs : nullptr, wkbPolygon25D, nullptr);
  if (!points || !triangles) write_fail(target, "cannot create layer: " + GdalQuiet::last_error("GDAL error"));
  for (auto [name, type] : {std::pair{"id", OFTString}, {"elevation", OFTReal}, {"description", OFTString}}) {
    OGRFieldDefn definition = field(name, type);
    check(points->CreateField(&definition), target, "cannot create field");
  }
  for (const char* name : {"vertex_a", "vertex_b", "vertex_c"}) {
    OGRFieldDefn definition = field(name, OFTInteger64);
    check(triangles->CreateField(&definition), target, "cannot create field");
  }

  // One transaction: GeoPackage is SQLite, and a commit per feature would
  // make a large TIN take minutes.
  check(dataset->StartTransaction(), target, "cannot start transaction");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    OGRFeature feature(points->GetLayerDefn());
    feature.SetFID(static_cast<GIntBig>(i + 1));
    if (!mesh.vertex_ids.empty()) feature.SetField(0, mesh.vertex_ids[i].c_str());
    feature.SetField(1, v[2]);
    if (!mesh.vertex_descriptions.empty()) feature.SetField(2, mesh.vertex_descriptions[i].c_str());
    feature.SetGeometry(std::make_unique<OGRPoint>(v[0], v[1], v[2]).get());
    check(points->CreateFeature(&feature), target, "cannot write point");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    OGRFeature feature(triangles->GetLayerDefn());
    feature.SetFID(static_cast<GIntBig>(t + 1));
    auto ring = std::make_unique<OGRLinearRing>();
    for (std::size_t k = 0; k <= 3; ++k) {
      const auto& v = mesh.vertices[tri[k % 3]];
      ring->addPoint(v[0], v[1], v[2]);
    }
    OGRPolygon polygon;
    polygon.addRingDirectly(ring.release());
    feature.SetGeometry(&polygon);
    for (int k = 0; k < 3; ++k) feature.SetField(k, static_cast<GIntBig>(tri[static_cast<std::size_t>(k)] + 1));
    check(triangles->CreateFeature(&feature), target, "cannot write triangle");
  }
  check(dataset->CommitTransaction(), target, "cannot commit");
  if (!has_crs) {
    // GDAL records a layer without CRS as srs_id 0, "undefined geographic",
    // which makes GIS software take x and y for degrees; -1 is the
    // GeoPackage's own "undefined Cartesian" and right for a terrain.
    for (const char* sql : {"UPDATE gpkg_geometry_columns SET srs_id = -1 WHERE srs_id = 0",
                            "UPDATE gpkg_contents SET srs_id = -1 WHERE srs_id = 0"}) {
      CPLErrorReset();
      dataset->ReleaseResultSet(dataset->ExecuteSQL(sql, nullptr, nullptr));
      if (CPLGetLastErrorType() >= CE_Failure)
        write_fail(target, "cannot record the undefined Cartesian CRS: " + GdalQuiet::last_error("GDAL error"));
    }
  }
  CPLErrorReset();
  dataset.reset();
  if (CPLGetLastErrorType() >= CE_Failure) write_fail(target, "cannot close GeoPackage: " + GdalQuiet::last_error("GDAL error"));
}

Mesh read_geopackage(const std::filesystem::path& path) {
  const std::string name = path.string();
  detail::require_readable(path);
  const GdalQuiet quiet;
  DatasetHandle dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!dataset) throw ParseError(name, 0, "cannot open as GeoPackage: " + GdalQuiet::last_error("not a GeoPackage"));
  OGRLayer* points = dataset->GetLayerByName("points");
  OGRLayer* triangles = dataset->GetLayerByName("triangles");
  if (!points || !triangles)
    throw ParseError(name, 0, "expected layers 'points' and 'triangles' (as tin writes them)");

  Mesh mesh;
  const OGRSpatialReference* srs = points->GetSpatialRef();
  // GeoPackage's "Undefined Cartesian SRS" (srs_id -1, as tin writes a TIN
  // without CRS) and "Undefined geographic SRS" (0) mean: no CRS.
  const bool undefined = srs && srs->GetName() && std::string_view(srs->GetName()).starts_with("Undefined ");
  if (!undefined) mesh.crs_wkt = crs_wkt_of(srs);
  const OGRFeatureDefn* point_fields = points->GetLayerDefn();
  const int id_field = point_fields->GetFieldIndex("id");
  const int description_field = point_fields->GetFieldIndex("description");
  // Triangles name their corners by coordinates: a layer edited in a GIS
  // keeps no other link to the points.
  struct Key {
    std::uint64_t x, y;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const { return std::hash<std::uint64_t>()(k.x * 0x9E3779B97F4A7C15ull ^ k.y); }
  };
  std::unordered_map<Key, std::uint32_t, KeyHash> vertex_of_xy;
  bool any_id = false, any_description = false;
  std::uint64_t record = 0;
  points->ResetReading();
  for (auto& feature : *points) {
    ++record;
    const OGRGeometry* geometry = feature->GetGeometryRef();
    if (!geometry || wkbFlatten(geometry->getGeometryType()) != wkbPoint)
      throw ParseError(name, 0, "layer 'points', feature " + std::to_string(record) + ": not a point");
    const auto* point = geometry->toPoint();
    const std::array<double, 3> v = {point->getX(), point->getY(), point->getZ()};
    if (!vertex_of_xy.emplace(Key{std::bit_cast<std::uint64_t>(v[0]), std::bit_cast<std::uint64_t>(v[1])},
                              static_cast<std::uint32_t>(mesh.vertices.size()))
             .second)
      throw ParseError(name, 0, "layer 'points', feature " + std::to_string(record) + ": a second point at the same x and y");
    mesh.vertices.push_back(v);
    const bool has_id = id_field >= 0 && feature->IsFieldSetAndNotNull(id_field);
    const bool has_description = description_field >= 0 && feature->IsFieldSetAndNotNull(description_field);
    any_id |= has_id;
    any_description |= has_description;
    mesh.vertex_ids.push_back(has_id ? feature->GetFieldAsString(id_field) : "");
    mesh.vertex_descriptions.push_back(has_description ? feature->GetFieldAsString(description_field) : "");
  }
  if (!any_id) mesh.vertex_ids.clear();
  if (!any_description) mesh.vertex_descriptions.clear();

  record = 0;
  triangles->ResetReading();
  for (auto& feature : *triangles) {
    ++record;
    const std::string where = "layer 'triangles', feature " + std::to_string(record) + ": ";
    const OGRGeometry* geometry = feature->GetGeometryRef();
    if (!geometry || wkbFlatten(geometry->getGeometryType()) != wkbPolygon)
      throw ParseError(name, 0, where + "not a polygon");
    const OGRLinearRing* ring = geometry->toPolygon()->getExteriorRing();
    if (!ring || geometry->toPolygon()->getNumInteriorRings() != 0 || ring->getNumPoints() != 4 ||
        ring->getX(0) != ring->getX(3) || ring->getY(0) != ring->getY(3))
      throw ParseError(name, 0, where + "not a triangle (a closed ring of 4 points)");
    std::array<std::uint32_t, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      const auto it = vertex_of_xy.find(
          Key{std::bit_cast<std::uint64_t>(ring->getX(k)), std::bit_cast<std::uint64_t>(ring->getY(k))});
      if (it == vertex_of_xy.end()) throw ParseError(name, 0, where + "a corner that is not in layer 'points'");
      triangle[static_cast<std::size_t>(k)] = it->second;
    }
    mesh.triangles.push_back(triangle);
  }
  return mesh;
}

}  // namespace tin::io::gdal
