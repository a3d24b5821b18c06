// Point layers through GDAL/OGR: GeoPackage, Shapefile, GeoJSON or any vector
// format GDAL opens. Point, PointZ, MultiPoint and MultiPointZ features.
//
// Axis order: x, y as the layer stores them (easting, northing; for
// geographic layers, GDAL's traditional GIS order longitude, latitude); z is
// the geometry's Z, or the value of the elevation field when one is named.
//
// Which layer: `layer` when given, else the first. Ids: the field `id_field`
// when given, else the first field called id, point, pointid, point_id, pnt,
// number or name (case-insensitive), else the feature id (FID). The k-th
// point (k >= 2) of a multipoint gets "ID:k". Descriptions: a field called
// description, desc or code, when there is one. PointTable::source_line is
// the 1-based feature number in reading order.
//
// Errors are ParseError, what() one of (FEATURE is the 1-based feature number):
//   PATH: cannot open: No such file or directory
//   PATH: cannot open as a vector dataset: <GDAL's message>
//   PATH: the dataset has no layers             PATH: no layer named 'pts'
//   PATH: layer 'pts' has no field 'H' (fields: name, height)
//   PATH: field 'name' of layer 'pts' is not numeric (String)
//   PATH:FEATURE: feature 3 has no geometry
//   PATH:FEATURE: feature 3 is a LineString, not a point or multipoint
//   PATH:FEATURE: feature 3 has no Z: name an elevation field with --elevation-field
//   PATH:FEATURE: feature 3 has no value in field 'H'
//   PATH:FEATURE: feature 3 has a non-finite coordinate
//   PATH: no points in input
//   PATH: out of memory while reading points
//   PATH: reading a vector layer needs GDAL, and the GDAL module (MODULE) could not be loaded: REASON
//         (GDAL is a module loaded by the first call; see io/src/gdal_module.hpp)
#pragma once

#include <filesystem>
#include <string>

#include "tin_io/point_table.hpp"

namespace tin::io {

struct OgrReadOptions {
  std::string layer;            // empty: the first layer
  std::string elevation_field;  // empty: the geometry's Z
  std::string id_field;         // empty: an obvious id field, else the FID
};

PointTable read_ogr_points(const std::filesystem::path& path, const OgrReadOptions& options = {});

}  // namespace tin::io
