# tin_io: reading point files and writing/reading meshes and rasters for the
# CLI. Standard C++ plus POSIX (open/fsync for atomic replacement, dlopen),
# GeographicLib (below) and, through a module loaded on first use, GDAL
# (rasters and vector layers in; GeoPackage, GeoTIFF, ESRI grids out);
# deliberately independent of tin_core, so it builds and is tested on its own.
add_library(tin_io
  src/errors.cpp
  src/text_scan.cpp
  src/number_format.cpp
  src/point_format.cpp
  src/delimited_reader.cpp
  src/survey_reader.cpp
  src/las_reader.cpp
  src/point_input.cpp
  src/mesh_format.cpp
  src/atomic_file.cpp
  src/mesh_writer.cpp
  src/mesh_reader.cpp
  src/xml_tokenizer.cpp
  src/landxml_writer.cpp
  src/landxml_reader.cpp
  src/raster_format.cpp
  src/gdal_module.cpp
  src/gdal_formats.cpp
  src/rasterize.cpp
  src/mesh_statistics.cpp
)
target_include_directories(tin_io
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(tin_io PUBLIC cxx_std_20)

# The GDAL module: every translation unit of io/ that includes a GDAL header,
# in a shared library of its own that tin_io dlopen()s on the first call
# that needs a GDAL format (src/gdal_module.hpp), so that the ~100 shared
# libraries GDAL pulls in are mapped only by a process that uses them
# (docs/design.md). Its own copies of the error type and the text helpers,
# hidden: nothing but the entry table is exported, and no exception crosses.
# It lands where the lookup looks, EXE/../lib/tin/, both in the build tree
# (build/bin/tin, build/lib/tin/) and installed (PREFIX/bin, PREFIX/lib/tin).
find_package(GDAL CONFIG REQUIRED)
add_library(tin_io_gdal MODULE
  src/gdal/module_entry.cpp
  src/gdal/gdal_dataset.cpp
  src/gdal/gdal_session.cpp
  src/gdal/gdal_raster_reader.cpp
  src/gdal/ogr_point_reader.cpp
  src/gdal/geopackage_mesh.cpp
  src/gdal/raster_file_gdal.cpp
  src/errors.cpp
  src/text_scan.cpp
)
target_include_directories(tin_io_gdal PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/src/gdal)
target_link_libraries(tin_io_gdal PRIVATE GDAL::GDAL)
target_compile_features(tin_io_gdal PRIVATE cxx_std_20)
set_target_properties(tin_io_gdal PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/tin
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(NOT TIN_SANITIZE AND NOT TIN_FUZZ)  # (clang leaves the sanitizer runtimes' symbols to the executable)
  target_link_options(tin_io_gdal PRIVATE -Wl,--no-undefined)
endif()
install(TARGETS tin_io_gdal LIBRARY DESTINATION lib/tin)
# Whatever links tin_io may read a GDAL format: the module is built with it.
add_dependencies(tin_io tin_io_gdal)
target_link_libraries(tin_io PRIVATE ${CMAKE_DL_LIBS})
set_property(SOURCE src/gdal_module.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TIN_GDAL_MODULE_FILE_NAME="$<TARGET_FILE_NAME:tin_io_gdal>"
  TIN_GDAL_MODULE_BUILD_PATH="$<TARGET_FILE:tin_io_gdal>")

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
