// Elevation rasters through GDAL: a GeoTIFF or any DEM GDAL opens (ESRI ASCII
// grid, IMG, VRT, SRTM .hgt, ...). Every valid cell of the first band becomes
// one point at the cell's centre.
//
// Axis order: x and y are the georeferenced coordinates of the centre of the
// cell in column c, row r (0-based), by the dataset's affine geotransform g,
// rotated ones included:
//   x = g0 + (c + 0.5) g1 + (r + 0.5) g2,   y = g3 + (c + 0.5) g4 + (r + 0.5) g5,
// and z is the cell value times the band's scale plus its offset (when set).
// Cells the band's mask marks invalid (nodata, alpha, a mask band) and
// non-finite values are skipped. PointTable::source_line is the 1-based cell
// number in row-major order (r * width + c + 1); crs_wkt is the dataset's
// coordinate system as WKT (empty when it declares none).
//
// Errors are ParseError with line 0, what() one of:
//   PATH: cannot open: No such file or directory
//   PATH: cannot open as a raster: <GDAL's message>
//   PATH: the raster has no bands
//   PATH: the raster has no geotransform, so its cells have no coordinates
//   PATH: cannot read row 5: <GDAL's message>
//   PATH: cell 7 (row 1, column 2) has a non-finite coordinate   (an extreme geotransform, scale or offset)
//   PATH: no valid cells: all 12 cells are nodata
//   PATH: out of memory while reading points
//   PATH: reading a raster needs GDAL, and the GDAL module (MODULE) could not be loaded: REASON
//         (GDAL is a module loaded by the first call; see io/src/gdal_module.hpp)
#pragma once

#include <filesystem>

#include "tin_io/point_table.hpp"

namespace tin::io {

PointTable read_gdal_raster(const std::filesystem::path& path);

}  // namespace tin::io
