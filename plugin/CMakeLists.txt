# plugin/: the VTK filter (a VTK module, TerrainTIN/) and the ParaView plugin
# that wraps it (ParaView/), built against ParaView 5.11's own VTK 9.2: on
# Debian bookworm python3-paraview and libvtk9-dev cannot be installed
# together, so the project uses one VTK. ParaView's CMake package also
# provides VTK's module functions (vtk_module_scan/_build).
#
# find_package(ParaView) is in the top-level CMakeLists.txt, so that the
# tests see VTK's targets too.
include(GNUInstallDirs)
# A plugin is a shared library that ParaView loads, and so is its module.
set(BUILD_SHARED_LIBS ON)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/paraview.plugin"
  PROVIDES_PLUGINS tin_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# The plugin goes to build/lib/paraview-5.11/plugins/TerrainTIN/ (and, with
# `cmake --install`, to PREFIX/lib/paraview-5.11/plugins/TerrainTIN/):
# point PV_PLUGIN_PATH there (ParaView then loads it at start-up), or load it
# with LoadPlugin() or Tools > Manage Plugins.
paraview_plugin_build(
  PLUGINS ${tin_plugins}
  RUNTIME_DESTINATION bin
  LIBRARY_DESTINATION lib
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  # A plugin configuration file beside it: PV_PLUGIN_CONFIG_FILE pointing
  # there lists the plugin in Tools > Manage Plugins, loaded at start-up.
  PLUGINS_FILE_NAME "TerrainTIN.plugins.xml"
  AUTOLOAD ${tin_plugins})

set(TIN_PARAVIEW_PLUGIN_DIR
  "${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TerrainTIN"
  CACHE INTERNAL "Where the built ParaView plugin is")
