// Which reader a point input needs: by the name given with --format, or else
// by the file's extension (case-insensitively), as GDAL's tools choose.
//
//   name    extensions            reader
//   xyz     .xyz .txt             delimited_reader.hpp (x y z, optional header)
//   csv     .csv                  delimited_reader.hpp (the same reader)
//   pnezd   -                     survey_reader.hpp (point, northing, easting, elevation, description)
//   penzd   -                     survey_reader.hpp (point, easting, northing, elevation, description)
//   las     .las                  las_reader.hpp (LAS 1.0-1.4, point formats 0-10)
//   gdal    .tif .tiff            gdal_raster_reader.hpp (any raster GDAL opens: cell centres)
//   ogr     .gpkg .shp .geojson .json  ogr_point_reader.hpp (any vector layer GDAL opens)
//
// Survey files have no extension of their own (.txt and .csv are common), so
// PNEZD and PENZD are always asked for by name.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace tin::io {

enum class PointFormat { xyz, csv, pnezd, penzd, las, gdal, ogr };

// "xyz", "csv", ... as in the table above; nullopt for any other name.
std::optional<PointFormat> point_format_from_name(std::string_view name);
// By extension; nullopt when the extension is not in the table.
std::optional<PointFormat> point_format_from_path(const std::filesystem::path& path);
std::string_view point_format_name(PointFormat format);

// "xyz, csv, pnezd, penzd, las, gdal, ogr" and the extensions, for messages.
std::string_view supported_point_format_names();
std::string_view supported_point_extensions();

}  // namespace tin::io
