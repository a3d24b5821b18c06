# The core: standard C++ only. No VTK, CGAL, GeographicLib or Boost here.
add_library(tin_core
  src/predicates.cpp
  src/frame_predicates.cpp
  src/spatial_order.cpp
  src/history_dag.cpp
  src/triangulation.cpp
  src/insertion.cpp
  src/removal.cpp
  src/removal_ears.cpp
  src/removal_trees.cpp
  src/removal_unswap.cpp
  src/journal.cpp
  src/history.cpp
  src/point_location.cpp
  src/validation.cpp
  src/stored_slots.cpp
  src/batch_in_halves.cpp
)
target_include_directories(tin_core
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(tin_core PUBLIC cxx_std_20)
# A batch may be built as two halves on two threads (Options::build_threads).
find_package(Threads REQUIRED)
target_link_libraries(tin_core PUBLIC Threads::Threads)
# Exact predicates rely on IEEE round-to-nearest double arithmetic (SSE2 on
# x86-64, no excess precision) with no contraction of a*b+c
# into a fused multiply-add and no value-changing optimisations.
set_source_files_properties(src/predicates.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-fast-math")
target_compile_options(tin_core PRIVATE -ffp-contract=off)
