cmake_minimum_required(VERSION 3.25)
project(tin VERSION 0.1.0 LANGUAGES CXX)

# A TIN library and tool that keeps a terrain triangulation exactly Delaunay
# under insertions and deletions (Kao, Mount, Saalfeld). See README.md.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TIN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TIN_BUILD_BENCH "Build the benchmarks (needs CGAL)" ON)
option(TIN_BUILD_TOOLS "Build the CLI and data generators" ON)
option(TIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(TIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra)

# Link-time optimisation in Release: the predicates' filters and the frame
# checks then inline into the hot loops across files (about 10% on a build).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT TIN_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT tin_ipo_supported OUTPUT tin_ipo_message)
  if(tin_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()

add_subdirectory(core)
if(TIN_BUILD_TOOLS)
  add_subdirectory(io)
  add_subdirectory(data_gen)
  add_subdirectory(cli)
  add_subdirectory(experiments)
endif()

if(TIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TIN_BUILD_BENCH AND TIN_BUILD_TOOLS)
  add_subdirectory(bench)
endif()
