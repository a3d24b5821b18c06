# tin_io: reading point files and writing/reading meshes and rasters for the
# CLI. Standard C++ plus POSIX (open/fsync for atomic replacement) and GDAL
# (GeoPackage, GeoTIFF, ESRI grids); deliberately independent of tin_core, so
# it builds and is tested on its own.
find_package(GDAL CONFIG REQUIRED)
add_library(tin_io
  src/errors.cpp
  src/text_scan.cpp
  src/number_format.cpp
  src/point_reader.cpp
  src/mesh_format.cpp
  src/atomic_file.cpp
  src/mesh_writer.cpp
  src/mesh_reader.cpp
  src/xml_tokenizer.cpp
  src/landxml_writer.cpp
  src/landxml_reader.cpp
  src/gdal_session.cpp
  src/geopackage_mesh.cpp
  src/raster_file.cpp
  src/rasterize.cpp
  src/mesh_statistics.cpp
)
target_include_directories(tin_io
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(tin_io PUBLIC cxx_std_20)
target_link_libraries(tin_io PRIVATE GDAL::GDAL)
