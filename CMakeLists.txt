cmake_minimum_required(VERSION 3.25)
project(tin VERSION 0.1.0 LANGUAGES C CXX)  # C: FindMPI, for the ParaView plugin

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
option(TIN_BUILD_PLUGIN "Build the VTK filter and ParaView plugin (needs ParaView 5.11)" ON)
option(TIN_BUILD_VTK_MODULE "Build the VTK filter alone, as a plain VTK module, against any VTK >= 9.1 (VTK_DIR)" OFF)
option(TIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TIN_THREAD_SANITIZE "Build with ThreadSanitizer (scripts/test.sh runs the tests of the code on two threads)" OFF)
option(TIN_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; see fuzz/README.md)" OFF)

if(TIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TIN_THREAD_SANITIZE)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

add_compile_options(-Wall -Wextra)

# Every library the fuzzers link is instrumented for coverage and sanitized.
if(TIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TIN_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation in Release: the predicates' filters and the frame
# checks then inline into the hot loops across files (about 10% on a build).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT TIN_SANITIZE AND NOT TIN_THREAD_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT tin_ipo_supported OUTPUT tin_ipo_message)
  if(tin_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()

if(TIN_BUILD_PLUGIN AND TIN_BUILD_VTK_MODULE)
  message(FATAL_ERROR "TIN_BUILD_VTK_MODULE builds the filter without ParaView: set TIN_BUILD_PLUGIN=OFF")
endif()
if(TIN_BUILD_PLUGIN OR TIN_BUILD_VTK_MODULE)
  # The filter is a shared library that links the static core.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
if(TIN_BUILD_PLUGIN)
  # ParaView 5.11 and its own VTK 9.2 (plugin/CMakeLists.txt says why).
  # Without components its config asks for Qt5, which a headless build does
  # not need. Only Debian's python sees /usr/lib/python3/dist-packages.
  set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "The Python that ParaView's CMake config uses")
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
elseif(TIN_BUILD_VTK_MODULE)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore
                                          ParallelCore)
endif()

add_subdirectory(core)
add_subdirectory(editing)
if(TIN_BUILD_TOOLS)
  add_subdirectory(io)
  add_subdirectory(session)
  add_subdirectory(data_gen)
  add_subdirectory(cli)
  add_subdirectory(experiments)
endif()

if(TIN_BUILD_PLUGIN)
  add_subdirectory(plugin)
elseif(TIN_BUILD_VTK_MODULE)
  add_subdirectory(plugin/vtk_module)
endif()

if(TIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TIN_BUILD_TOOLS AND (TIN_BUILD_TESTS OR TIN_FUZZ))
  add_subdirectory(fuzz)
endif()

if(TIN_BUILD_BENCH AND TIN_BUILD_TOOLS)
  add_subdirectory(bench)
endif()
