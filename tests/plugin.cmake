# The VTK filter (C++), and the ParaView plugin in pvbatch, pvpython, MPI,
# rendering and the GUI (Python scripts in tests/paraview/).
tin_add_test(test_terrain_tin_filter SOURCES test_terrain_tin_filter.cpp
             LIBS TerrainTIN::vtkTerrainTIN VTK::CommonCore VTK::CommonDataModel CGAL)
