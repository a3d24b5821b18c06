// Survey and elevation points as every reader of io/ delivers them: one
// column per attribute, so that a reader streams straight into the arrays the
// triangulation takes and nothing is held twice.
//
// Axis order: x is the easting (or the longitude, in degrees, for geographic
// input), y the northing (or the latitude), z the elevation. The values are
// exactly as written in the source (after a format's own scale and offset,
// e.g. LAS); no projection happens here (see geographic_frame.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tin_io/text_column.hpp"

namespace tin::io {

// Whether a reader fills PointTable::id and ::description. Skipping them
// saves their memory and most of a survey file's reading time when the
// consumer drops them anyway (a PLY, OFF or OBJ output).
enum class PointAttributes { read, skip };

struct PointTable {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> z;
  // Where each point came from, for messages: the 1-based line of a text
  // file, the 1-based record of a binary file or of a vector layer, or the
  // 1-based cell number of a raster (row-major).
  std::vector<std::uint64_t> source_line;
  // Point numbers or names (PNEZD/PENZD, LandXML, vector layers); empty when
  // the format has none (or the reader was asked to skip them), else as long
  // as x.
  TextColumn id;
  // Free-text descriptions (PNEZD "D", a description field); empty when the
  // format has none (or the reader skipped them), else as long as x.
  TextColumn description;
  // The source's coordinate reference system as WKT, when it declares one
  // (GDAL rasters and layers, LAS WKT records); empty otherwise.
  std::string crs_wkt;

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
  bool has_ids() const { return !id.empty(); }
  bool has_descriptions() const { return !description.empty(); }

  // Room for n points in the coordinate columns and source_line, so that a
  // reader appending a large file does not regrow them.
  void reserve(std::size_t n) {
    x.reserve(n);
    y.reserve(n);
    z.reserve(n);
    source_line.reserve(n);
  }
};

}  // namespace tin::io
