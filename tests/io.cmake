# tests for io: point reading, mesh writing/reading, atomic file replacement.
tin_add_test(test_io SOURCES test_io.cpp LIBS tin_io)
# The formats beyond text meshes: binary PLY, LandXML (its structure checked
# with expat, an independent parser), GeoPackage and rasters (read back with
# GDAL itself), rasterization, tin info's measures, escaped messages.
find_package(GDAL CONFIG REQUIRED)
find_package(EXPAT REQUIRED)
tin_add_test(test_mesh_formats SOURCES test_mesh_formats.cpp LIBS tin_io GDAL::GDAL EXPAT::EXPAT)
