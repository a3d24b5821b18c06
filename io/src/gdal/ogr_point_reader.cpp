#include "module_formats.hpp"

#include <cpl_conv.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <array>
#include <cmath>
#include <string_view>

#include "gdal_dataset.hpp"
#include "text_scan.hpp"
#include "tin_io/errors.hpp"

namespace tin::io::gdal {
namespace {

// Owns a feature handle.
struct Feature {
  OGRFeatureH handle;
  ~Feature() {
    if (handle) OGR_F_Destroy(handle);
  }
};

class LayerReader {
 public:
  LayerReader(const std::filesystem::path& path, const OgrReadOptions& options)
      : name_(path.string()), options_(options), dataset_(path, GDAL_OF_VECTOR, "vector dataset") {}

  PointTable run() {
    choose_layer();
    choose_fields();
    OGR_L_ResetReading(layer_);
    std::uint64_t number = 0;
    for (;;) {
      const Feature feature{OGR_L_GetNextFeature(layer_)};
      if (!feature.handle) break;
      add_feature(feature.handle, ++number);
    }
    if (table_.empty()) throw ParseError(name_, 0, "no points in input");
    return std::move(table_);
  }

 private:
  void choose_layer() {
    GDALDatasetH ds = dataset_.get();
    if (GDALDatasetGetLayerCount(ds) < 1) throw ParseError(name_, 0, "the dataset has no layers");
    layer_ = options_.layer.empty() ? GDALDatasetGetLayer(ds, 0) : GDALDatasetGetLayerByName(ds, options_.layer.c_str());
    if (!layer_) throw ParseError(name_, 0, "no layer named " + detail::quote(options_.layer));
    layer_name_ = OGR_L_GetName(layer_);
    if (OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer_)) {
      char* wkt = nullptr;
      if (OSRExportToWkt(srs, &wkt) == OGRERR_NONE && wkt) table_.crs_wkt = wkt;
      CPLFree(wkt);
    }
  }

  int field_named(const std::string& wanted) const {
    OGRFeatureDefnH defn = OGR_L_GetLayerDefn(layer_);
    const int index = OGR_FD_GetFieldIndex(defn, wanted.c_str());
    if (index >= 0) return index;
    std::string fields;
    for (int k = 0; k < OGR_FD_GetFieldCount(defn); ++k) {
      if (k) fields += ", ";
      fields += OGR_Fld_GetNameRef(OGR_FD_GetFieldDefn(defn, k));
    }
    throw ParseError(name_, 0, "layer " + detail::quote(layer_name_) + " has no field " + detail::quote(wanted) +
                                   " (fields: " + (fields.empty() ? "none" : fields) + ")");
  }

  int first_field_among(std::initializer_list<std::string_view> names) const {
    OGRFeatureDefnH defn = OGR_L_GetLayerDefn(layer_);
    for (std::string_view wanted : names)
      for (int k = 0; k < OGR_FD_GetFieldCount(defn); ++k)
        if (detail::ascii_lower(OGR_Fld_GetNameRef(OGR_FD_GetFieldDefn(defn, k))) == wanted) return k;
    return -1;
  }

  void choose_fields() {
    OGRFeatureDefnH defn = OGR_L_GetLayerDefn(layer_);
    if (!options_.elevation_field.empty()) {
      elevation_ = field_named(options_.elevation_field);
      const OGRFieldType type = OGR_Fld_GetType(OGR_FD_GetFieldDefn(defn, elevation_));
      if (type != OFTReal && type != OFTInteger && type != OFTInteger64)
        throw ParseError(name_, 0, "field " + detail::quote(options_.elevation_field) + " of layer " +
                                       detail::quote(layer_name_) + " is not numeric (" +
                                       OGR_GetFieldTypeName(type) + ")");
    }
    id_ = options_.id_field.empty() ? first_field_among({"id", "point", "pointid", "point_id", "pnt", "number", "name"})
                                    : field_named(options_.id_field);
    description_ = first_field_among({"description", "desc", "code"});
  }

  void add_feature(OGRFeatureH feature, std::uint64_t number) {
    auto fail = [&](const std::string& reason) {
      throw ParseError(name_, number, "feature " + std::to_string(number) + " " + reason);
    };
    OGRGeometryH geometry = OGR_F_GetGeometryRef(feature);
    if (!geometry) fail("has no geometry");
    const OGRwkbGeometryType type = wkbFlatten(OGR_G_GetGeometryType(geometry));
    if (type != wkbPoint && type != wkbMultiPoint)
      fail(std::string("is a ") + OGRGeometryTypeToName(type) + ", not a point or multipoint");

    double field_z = 0.0;
    if (elevation_ >= 0) {
      if (!OGR_F_IsFieldSetAndNotNull(feature, elevation_))
        fail("has no value in field " + detail::quote(options_.elevation_field));
      field_z = OGR_F_GetFieldAsDouble(feature, elevation_);
    }
    const std::string id = id_ >= 0 ? OGR_F_GetFieldAsString(feature, id_) : std::to_string(OGR_F_GetFID(feature));
    const std::string description = description_ >= 0 ? OGR_F_GetFieldAsString(feature, description_) : "";

    const int parts = type == wkbPoint ? 1 : OGR_G_GetGeometryCount(geometry);
    for (int k = 0; k < parts; ++k) {
      OGRGeometryH point = type == wkbPoint ? geometry : OGR_G_GetGeometryRef(geometry, k);
      if (OGR_G_IsEmpty(point)) continue;
      if (elevation_ < 0 && !OGR_G_Is3D(point)) fail("has no Z: name an elevation field with --elevation-field");
      const double x = OGR_G_GetX(point, 0), y = OGR_G_GetY(point, 0);
      const double z = elevation_ >= 0 ? field_z : OGR_G_GetZ(point, 0);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) fail("has a non-finite coordinate");
      table_.x.push_back(x);
      table_.y.push_back(y);
      table_.z.push_back(z);
      table_.source_line.push_back(number);
      table_.id.push_back(k == 0 ? id : id + ":" + std::to_string(k + 1));
      if (description_ >= 0) table_.description.push_back(description);
    }
  }

  std::string name_;
  const OgrReadOptions& options_;
  detail::GdalDataset dataset_;
  OGRLayerH layer_ = nullptr;
  std::string layer_name_;
  int elevation_ = -1, id_ = -1, description_ = -1;
  PointTable table_;
};

}  // namespace

PointTable read_layer_points(const std::filesystem::path& path, const OgrReadOptions& options) {
  return detail::guard_reader(path.string(), [&] { return LayerReader(path, options).run(); });
}

}  // namespace tin::io::gdal
