# tin_io: reading point files and writing/reading meshes for the CLI.
# Standard C++ plus POSIX (open/fsync for atomic replacement), GDAL for
# rasters and vector layers, and GeographicLib (below); deliberately
# independent of tin_core, so it builds and is tested on its own.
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

# The coordinate frame (projections of geographic input, the unit square)
# needs GeographicLib. Debian ships no CMake config for it, only a
# FindGeographicLib.cmake outside CMake's module path, so take the config when
# there is one (a source build installs it) and else find the library itself.
find_package(GeographicLib CONFIG QUIET)
if(NOT TARGET GeographicLib::GeographicLib)
  find_library(TIN_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
  find_path(TIN_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/TransverseMercator.hpp REQUIRED)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION ${TIN_GEOGRAPHICLIB_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${TIN_GEOGRAPHICLIB_INCLUDE_DIR})
endif()
target_sources(tin_io PRIVATE
  src/geographic_extent.cpp
  src/map_projection.cpp
  src/unit_square.cpp
  src/geographic_frame.cpp
  src/geographic_frame_text.cpp
)
target_link_libraries(tin_io PRIVATE GeographicLib::GeographicLib)
