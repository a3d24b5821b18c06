# The tin command line, run as a user runs it.
tin_add_test(test_cli SOURCES test_cli.cpp LIBS tin_io)
target_compile_definitions(test_cli PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>"
                                            TIN_DATAGEN_EXECUTABLE="$<TARGET_FILE:tin-datagen>")
add_dependencies(test_cli tin tin-datagen)
# convert, info, verify, rasterize and the output formats, end to end (and
# GDAL's ogrinfo on a GeoPackage).
tin_add_test(test_cli_formats SOURCES test_cli_formats.cpp LIBS tin_io)
target_compile_definitions(test_cli_formats PRIVATE TIN_EXECUTABLE="$<TARGET_FILE:tin>")
add_dependencies(test_cli_formats tin)
