# The ParaView plugin: the TerrainTIN module plus its Server Manager XML.
paraview_add_plugin(TerrainTIN
  VERSION "${PROJECT_VERSION}"
  MODULES TerrainTIN::vtkTerrainTIN
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../TerrainTIN/vtk.module"
  SERVER_MANAGER_XML TerrainTIN.xml
  XML_DOCUMENTATION OFF)
