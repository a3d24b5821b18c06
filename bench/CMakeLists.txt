# Benchmarks: this project's triangulation and predicates against CGAL, side by
# side in one process. Not registered with CTest (they measure, they do not
# test); `cmake --build <dir> --target bench-smoke` runs a quick build
# benchmark with cross-checks. See bench/README.md.
find_package(CGAL REQUIRED)
find_package(benchmark REQUIRED)

if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "bench: CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}', not Release; benchmark numbers will not be representative")
endif()

# tin-bench-build: building (bulk and online) against CGAL, with its own driver.
add_executable(tin-bench-build bench_build.cpp)
target_link_libraries(tin-bench-build PRIVATE tin_core CGAL::CGAL)
target_compile_definitions(tin-bench-build PRIVATE TIN_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# tin-bench-predicates: orient2d / incircle against CGAL's EPICK, Google Benchmark.
add_executable(tin-bench-predicates bench_predicates.cpp)
target_link_libraries(tin-bench-predicates PRIVATE tin_core CGAL::CGAL benchmark::benchmark)

# Not part of `all`: builds tin-bench-build and runs the 10^5 sets once, with
# validation and the triangle-set cross-check against CGAL.
add_custom_target(bench-smoke
  COMMAND tin-bench-build --quick --validate --reps 1 --json ${CMAKE_CURRENT_BINARY_DIR}/bench-smoke.json
  DEPENDS tin-bench-build
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Running tin-bench-build --quick (smoke)"
  USES_TERMINAL
  VERBATIM)

# tin-bench-dynamic: deletion, the steady state (the core, and the editing
# layer over it), the pathological sequence and restore() against CGAL's
# remove/insert (plain and with the hierarchy).
add_executable(tin-bench-dynamic bench_dynamic.cpp)
target_link_libraries(tin-bench-dynamic PRIVATE tin_core tin_editing CGAL::CGAL)

# tin-bench-plugin: the VTK filter against vtkDelaunay2D, and edit latency.
if(TIN_BUILD_PLUGIN)
  add_executable(tin-bench-plugin bench_plugin.cpp)
  target_link_libraries(tin-bench-plugin PRIVATE TerrainTIN::vtkTerrainTIN VTK::CommonCore VTK::CommonDataModel
                                                 VTK::FiltersCore)
endif()
# tin-bench-session: survey sessions through the library (create, cold open
# against a fresh build, time per edit); bench_session.py times the commands.
add_executable(tin-bench-session bench_session.cpp)
target_link_libraries(tin-bench-session PRIVATE tin_session tin_core)
