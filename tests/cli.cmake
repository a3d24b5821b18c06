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
