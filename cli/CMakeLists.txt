# The command-line tool: build/bin/tin.
add_executable(tin
  main.cpp
  arguments.cpp
  command_options.cpp
  build_command.cpp
  geographic_options.cpp
  replay_command.cpp
  edit_script.cpp
  mesh_export.cpp
  point_input_options.cpp
  experiments_command.cpp
  session_command.cpp
)
target_link_libraries(tin PRIVATE tin_core tin_io tin_experiments tin_session)

# The Section 5 experiments behind `tin experiments`, a library of their own
# so that the tests run the same pipeline without the command line.
add_library(tin_experiments STATIC
  experiments/experiment_plan.cpp
  experiments/series_runner.cpp
  experiments/dynamic_runner.cpp
  experiments/least_squares.cpp
  experiments/series_analysis.cpp
  json_writer.cpp
  experiments/experiments_json.cpp
  experiments/markdown_report.cpp
  experiments/gnuplot_figures.cpp
  experiments/experiment_pipeline.cpp
)
target_include_directories(tin_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tin_experiments PUBLIC tin_core tin_datagen tin_io)
