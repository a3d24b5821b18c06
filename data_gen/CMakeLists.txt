# data_gen: deterministic point workloads (tin_datagen) and the tin-datagen
# tool that writes them to files. Standard C++ only, independent of tin_core
# and tin_io, so that workloads stay reproducible while those change.
add_library(tin_datagen
  src/portable_math.cpp
  src/portable_random.cpp
  src/fractal_surface.cpp
  src/sorted_uniform_sequence.cpp
  src/workload_catalog.cpp
  src/generate.cpp
  src/uniform_workload.cpp
  src/gaussian_workload.cpp
  src/increasing_x_workloads.cpp
  src/grid_workloads.cpp
  src/fractal_workload.cpp
  src/lidar_workload.cpp
  src/survey_workload.cpp
  src/clustered_workload.cpp
  src/lonlat_workloads.cpp
  src/point_file_writer.cpp
)
target_include_directories(tin_datagen
  PUBLIC  ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(tin_datagen PUBLIC cxx_std_20)
# Same seed, same bits on every platform: a fused multiply-add rounds once
# where a*b+c rounds twice, so contraction (on by default for some compilers
# and targets, e.g. AArch64) would change the generated coordinates.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(tin_datagen PRIVATE -ffp-contract=off)
endif()

add_executable(tin-datagen
  tools/tin_datagen_main.cpp
  tools/command_line.cpp
)
target_link_libraries(tin-datagen PRIVATE tin_datagen)
