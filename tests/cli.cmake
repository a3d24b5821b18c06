# The tin command line, run as a user runs it.
# The id table of tin replay (cli/id_table.hpp), on its own.
tin_add_test(test_id_table SOURCES test_id_table.cpp LIBS tin_core)
target_include_directories(test_id_table PRIVATE ${PROJECT_SOURCE_DIR}/cli)
# tin build's line numbers for messages (cli/line_numbers.hpp).
tin_add_test(test_line_numbers SOURCES test_line_numbers.cpp)
target_include_directories(test_line_numbers PRIVATE ${PROJECT_SOURCE_DIR}/cli)
tin_add_test(test_cli SOURCES test_cli.cpp LIBS tin_io)
target_compile_definitions(test_cli PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>"
                                            TIN_DATAGEN_EXECUTABLE="$<TARGET_FILE:tin-datagen>")
add_dependencies(test_cli tin tin-datagen)
# tin build on longitude/latitude input, checked with CGAL in the projected plane.
tin_add_test(test_cli_geographic SOURCES test_cli_geographic.cpp LIBS tin_io tin_core CGAL)
target_compile_definitions(test_cli_geographic PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>"
                                                       TIN_DATAGEN_EXECUTABLE="$<TARGET_FILE:tin-datagen>")
add_dependencies(test_cli_geographic tin tin-datagen)
# convert, info, verify, rasterize and the output formats, end to end (and
# GDAL's ogrinfo on a GeoPackage).
tin_add_test(test_cli_formats SOURCES test_cli_formats.cpp LIBS tin_io)
target_compile_definitions(test_cli_formats PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>")
add_dependencies(test_cli_formats tin)
# GDAL as a module loaded on first use: commands without a GDAL format never
# load it (the loader's trace), the GDAL formats through it, and the message
# without it, or with a stand-in of another interface version or without the
# entry symbol.
tin_add_test(test_cli_gdal_module SOURCES test_cli_gdal_module.cpp)
add_library(gdal_module_stale MODULE gdal_module_stand_in.cpp)
add_library(gdal_module_without_entry MODULE gdal_module_stand_in.cpp)
target_compile_definitions(gdal_module_without_entry PRIVATE TIN_STAND_IN_WITHOUT_ENTRY)
foreach(target test_cli_gdal_module gdal_module_stale gdal_module_without_entry)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/io/src ${PROJECT_SOURCE_DIR}/io/include)
endforeach()
target_compile_definitions(test_cli_gdal_module PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>"
                                                        TIN_STALE_MODULE="$<TARGET_FILE:gdal_module_stale>"
                                                        TIN_MODULE_WITHOUT_ENTRY="$<TARGET_FILE:gdal_module_without_entry>")
add_dependencies(test_cli_gdal_module tin gdal_module_stale gdal_module_without_entry)
