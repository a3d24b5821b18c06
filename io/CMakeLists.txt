# tin_io: reading point files and writing/reading meshes for the CLI.
# Standard C++ plus POSIX (open/fsync for atomic replacement) and GDAL for
# rasters and vector layers; deliberately independent of tin_core, so it
# builds and is tested on its own.
find_package(GDAL REQUIRED)
add_library(tin_io
  src/errors.cpp
  src/text_scan.cpp
  src/number_format.cpp
  src/point_format.cpp
  src/delimited_reader.cpp
  src/survey_reader.cpp
  src/las_reader.cpp
  src/gdal_dataset.cpp
  src/gdal_raster_reader.cpp
  src/ogr_point_reader.cpp
  src/point_input.cpp
  src/mesh_format.cpp
  src/atomic_file.cpp
  src/mesh_writer.cpp
  src/mesh_reader.cpp
)
target_include_directories(tin_io
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tin_io PRIVATE GDAL::GDAL)
target_compile_features(tin_io PUBLIC cxx_std_20)
