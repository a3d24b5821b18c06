# The VTK filter (C++), and the ParaView plugin in pvbatch, pvpython, MPI,
# rendering and the GUI (Python scripts in tests/paraview/).
tin_add_test(test_terrain_tin_filter SOURCES test_terrain_tin_filter.cpp
             LIBS TerrainTIN::vtkTerrainTIN tin_io VTK::CommonCore VTK::CommonDataModel CGAL)

# The plugin in ParaView's own executables, on a terrain made by data_gen and
# checked against `tin build` of the same points (which test_cli and the CGAL
# tests check). A fixture makes the points and the reference TIN once.
find_program(TIN_PVBATCH pvbatch REQUIRED)
find_program(TIN_PVPYTHON pvpython REQUIRED)
find_program(TIN_PARAVIEW paraview REQUIRED)
find_program(TIN_MPIEXEC mpiexec REQUIRED)
find_program(TIN_XVFB_RUN xvfb-run REQUIRED)
set(pv_dir "${CMAKE_CURRENT_BINARY_DIR}/paraview")
set(pv_points "${pv_dir}/terrain.xyz")
set(pv_reference "${pv_dir}/terrain-reference.off")
set(pv_script "${CMAKE_CURRENT_SOURCE_DIR}/paraview/terrain_tin_pipeline.py")
set(pv_plugin "${TIN_PARAVIEW_PLUGIN_DIR}/TerrainTIN.so")
add_test(NAME paraview_terrain_fixture
         COMMAND sh -c "mkdir -p '${pv_dir}' && '$<TARGET_FILE:tin-datagen>' fractal -n 20000 --seed 3 -o '${pv_points}' && '$<TARGET_FILE:tin>' build '${pv_points}' -o '${pv_reference}'")
set_tests_properties(paraview_terrain_fixture PROPERTIES FIXTURES_SETUP paraview_terrain)
# OpenMPI refuses root without these; the two ranks may outnumber free cores.
set(pv_environment OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
add_test(NAME paraview_pvbatch
         COMMAND ${TIN_PVBATCH} ${pv_script} ${pv_plugin} ${pv_points} ${pv_reference} ${pv_dir}/pvbatch serial)
add_test(NAME paraview_pvpython
         COMMAND ${TIN_PVPYTHON} ${pv_script} ${pv_plugin} ${pv_points} ${pv_reference} ${pv_dir}/pvpython serial)
add_test(NAME paraview_mpi_two_ranks
         COMMAND ${TIN_MPIEXEC} -n 2 ${TIN_PVBATCH} ${pv_script} ${pv_plugin} ${pv_points} ${pv_reference} ${pv_dir}/mpi mpi)
# Rendering needs an X server: Debian's ParaView has GLX only. Each test
# searches for a free display from its own number (-n): run one after the
# other, the second could otherwise take the number of a server that is
# still shutting down and fail to start.
add_test(NAME paraview_render
         COMMAND ${TIN_XVFB_RUN} -a -n 41 -s "-screen 0 1024x768x24" ${TIN_PVBATCH} --force-offscreen-rendering
                 ${pv_script} ${pv_plugin} ${pv_points} ${pv_reference} ${pv_dir}/render render)
# The GUI ignores a --script's exit status: the script leaves a marker on success.
add_test(NAME paraview_gui_smoke
         COMMAND sh -c "rm -f '${pv_dir}/gui/gui-passed'; PV_PLUGIN_PATH='${TIN_PARAVIEW_PLUGIN_DIR}' TIN_PV_ARGS='${pv_plugin}|${pv_points}|${pv_reference}|${pv_dir}/gui|gui' '${TIN_XVFB_RUN}' -a -n 61 -s '-screen 0 1024x768x24' '${TIN_PARAVIEW}' --script='${pv_script}' --exit; test -f '${pv_dir}/gui/gui-passed'")
set_tests_properties(paraview_pvbatch paraview_pvpython paraview_mpi_two_ranks paraview_render paraview_gui_smoke
                     PROPERTIES FIXTURES_REQUIRED paraview_terrain ENVIRONMENT "${pv_environment}"
                                LABELS paraview TIMEOUT 300)
# Two X servers or two MPI jobs at once only slow each other down.
set_tests_properties(paraview_mpi_two_ranks paraview_render paraview_gui_smoke PROPERTIES RUN_SERIAL ON)
