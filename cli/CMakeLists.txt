# The command-line tool: build/bin/tin. The experiments' command lives with
# the experiments (experiments/); the CGAL check of `tin verify` in verify/.
add_subdirectory(verify)
add_executable(tin
  main.cpp
  arguments.cpp
  command_options.cpp
  progress.cpp
  build_command.cpp
  geographic_options.cpp
  replay_command.cpp
  convert_command.cpp
  info_command.cpp
  verify_command.cpp
  rasterize_command.cpp
  edit_script.cpp
  mesh_export.cpp
  canonical_triangles.cpp
  point_input_options.cpp
  ${PROJECT_SOURCE_DIR}/experiments/experiments_command.cpp
  session_command.cpp
)
target_include_directories(tin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tin PRIVATE tin_core tin_editing tin_io tin_experiments tin_verify tin_session)
# Installed as PREFIX/bin/tin, where it finds the GDAL module in
# PREFIX/lib/tin/ (io/CMakeLists.txt).
install(TARGETS tin RUNTIME DESTINATION bin)
