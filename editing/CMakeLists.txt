# tin_editing: the keyed, versioned TIN that every editing path shares (the
# VTK filter, tin replay, survey sessions). Standard C++ over tin_core.
add_library(tin_editing
  src/editable_tin.cpp
  src/mesh_mirror.cpp
  src/point_set_sync.cpp
  src/edit_script.cpp
  src/terrain_attributes.cpp
  src/repeats.cpp
)
target_include_directories(tin_editing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tin_editing PUBLIC tin_core)
target_compile_features(tin_editing PUBLIC cxx_std_20)
