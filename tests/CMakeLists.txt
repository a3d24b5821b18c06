# GoogleTest suite, registered with CTest. CGAL is the oracle and is linked
# only into the tests that compare against it.
find_package(GTest REQUIRED)
find_package(CGAL QUIET)
include(GoogleTest)

# tin_add_test(NAME SOURCES... [LIBS libs...] [CGAL])
function(tin_add_test name)
  cmake_parse_arguments(ARG "CGAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_CGAL)
    target_link_libraries(${name} PRIVATE CGAL::CGAL)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
endfunction()

if(NOT CGAL_FOUND)
  message(FATAL_ERROR "CGAL (libcgal-dev) is required for the tests: run scripts/setup.sh")
endif()

# One file per area, so that each area's tests are listed where they live.
include(${CMAKE_CURRENT_SOURCE_DIR}/predicates.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)
if(TIN_BUILD_PLUGIN)
  include(${CMAKE_CURRENT_SOURCE_DIR}/plugin.cmake)
endif()
if(TIN_BUILD_TOOLS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/io.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/data_gen.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cli.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/experiments.cmake)
endif()
