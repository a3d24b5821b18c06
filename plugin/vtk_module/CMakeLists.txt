# The filter alone, as a plain VTK module built against the VTK that VTK_DIR
# names (any VTK >= 9.1), without ParaView: the same module the ParaView
# plugin wraps (plugin/TerrainTIN/vtk.module). The library goes to build/lib.
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../TerrainTIN/vtk.module"
  REQUEST_MODULES TerrainTIN::vtkTerrainTIN
  PROVIDES_MODULES tin_vtk_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${tin_vtk_modules}
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tin")
