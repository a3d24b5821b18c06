# The Section 5 experiments behind `tin experiments`, a library of their own
# so that the tests run the same pipeline without the command line. They use
# the CLI's JSON writer and UsageError (a plan is made from a command line),
# hence cli/ on the include path; `#include "experiments/..."` names them.
add_library(tin_experiments STATIC
  experiment_plan.cpp
  series_runner.cpp
  dynamic_runner.cpp
  least_squares.cpp
  series_analysis.cpp
  ${PROJECT_SOURCE_DIR}/cli/json_writer.cpp
  experiments_json.cpp
  markdown_report.cpp
  gnuplot_figures.cpp
  experiment_pipeline.cpp
)
target_include_directories(tin_experiments PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(tin_experiments PUBLIC tin_core tin_datagen tin_io)
