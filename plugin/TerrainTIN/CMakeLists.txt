# The VTK module: vtkTerrainTIN, a thin adapter over tin_editing and the core.
vtk_module_add_module(TerrainTIN::vtkTerrainTIN
  CLASSES vtkTerrainTIN)
vtk_module_link(TerrainTIN::vtkTerrainTIN PRIVATE tin_editing tin_io)
