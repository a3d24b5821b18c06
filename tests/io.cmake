# tests for io: point reading, mesh writing/reading, atomic file replacement.
tin_add_test(test_io SOURCES test_io.cpp LIBS tin_io)
# The coordinate frame: GeographicLib projections, the unit square, frame text.
tin_add_test(test_geographic SOURCES test_geographic.cpp LIBS tin_io tin_core)
