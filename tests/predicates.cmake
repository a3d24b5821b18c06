# Exact predicates (core/src/predicates.cpp and expansion.hpp) against CGAL's
# exact rationals.
tin_add_test(test_predicates SOURCES test_predicates.cpp LIBS tin_core CGAL)
# The test calls expansion.hpp's primitives directly and evaluates naive
# determinants to compare against: both need a*b+c left uncontracted.
set_source_files_properties(test_predicates.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-fast-math")
# The bounds a removal's ears are ranked by (core/src/plane_height.hpp)
# against the same rationals; compiled as the core is, uncontracted.
tin_add_test(test_plane_height SOURCES test_plane_height.cpp LIBS tin_core CGAL)
set_source_files_properties(test_plane_height.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-fast-math")
