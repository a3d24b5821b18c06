# tests for io: point reading, mesh writing/reading, atomic file replacement.
tin_add_test(test_io SOURCES test_io.cpp LIBS tin_io)
# The coordinate frame: GeographicLib projections, the unit square, frame text.
tin_add_test(test_geographic SOURCES test_geographic.cpp LIBS tin_io tin_core)
# XYZ/CSV headers and --columns, PNEZD/PENZD, the format dispatcher.
tin_add_test(test_point_formats SOURCES test_point_formats.cpp LIBS tin_io)
# The LAS reader, against LAS files the test writes itself.
tin_add_test(test_las SOURCES test_las.cpp LIBS tin_io)
# Rasters and point layers through GDAL, inputs made with GDAL in the test.
find_package(GDAL REQUIRED)
tin_add_test(test_gdal_input SOURCES test_gdal_input.cpp LIBS tin_io GDAL::GDAL)
