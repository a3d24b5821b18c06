# The tin command line, run as a user runs it.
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
# without it.
tin_add_test(test_cli_gdal_module SOURCES test_cli_gdal_module.cpp)
target_compile_definitions(test_cli_gdal_module PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>")
add_dependencies(test_cli_gdal_module tin)
