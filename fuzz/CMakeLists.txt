# Fuzz targets for every text and binary reader and the edit-script parser.
# Each target builds twice:
#  - always (any compiler): fuzz_<name>_regression, the target under a main()
#    that feeds it every file of fuzz/corpus/<name>/, registered with CTest;
#  - with -DTIN_FUZZ=ON and clang: fuzz_<name>, a libFuzzer binary with
#    AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test.sh builds
#    them in build-fuzz/ and runs each for a fixed time). See fuzz/README.md.
function(tin_fuzz_target name source)
  add_executable(fuzz_${name}_regression ${source} regression_main.cpp ${ARGN})
  target_link_libraries(fuzz_${name}_regression PRIVATE tin_io)
  target_include_directories(fuzz_${name}_regression PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cli)
  add_test(NAME fuzz_corpus_${name} COMMAND fuzz_${name}_regression ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(TIN_FUZZ)
    add_executable(fuzz_${name} ${source} ${ARGN})
    target_link_libraries(fuzz_${name} PRIVATE tin_io)
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cli)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

tin_fuzz_target(xyz fuzz_xyz.cpp)
tin_fuzz_target(pnezd fuzz_pnezd.cpp)
tin_fuzz_target(las fuzz_las.cpp)
tin_fuzz_target(edit_script fuzz_edit_script.cpp ${PROJECT_SOURCE_DIR}/cli/edit_script.cpp)
foreach(format off ply obj)
  tin_fuzz_target(${format} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_${format}_regression PRIVATE TIN_FUZZ_MESH_FORMAT=${format})
  if(TIN_FUZZ)
    target_compile_definitions(fuzz_${format} PRIVATE TIN_FUZZ_MESH_FORMAT=${format})
  endif()
endforeach()
