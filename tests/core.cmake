# The core: the symbolic frame rules, and the triangulation against CGAL.
tin_add_test(test_frame_predicates SOURCES test_frame_predicates.cpp LIBS tin_core CGAL)
# It calls FramePredicates::in_circle_inline, whose stage A (core/src/stage_a.hpp)
# is then compiled here: uncontracted, as the core is.
set_source_files_properties(test_frame_predicates.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-fast-math")
tin_add_test(test_triangulation SOURCES test_triangulation.cpp LIBS tin_core CGAL)
tin_add_test(test_triangulation_cgal SOURCES test_triangulation_cgal.cpp LIBS tin_core CGAL)
tin_add_test(test_removal SOURCES test_removal.cpp LIBS tin_core CGAL)
tin_add_test(test_dag_revert SOURCES test_dag_revert.cpp LIBS tin_core)
# The editing layer over the core (keyed edits, mirror, sync, edit scripts).
tin_add_test(test_editing SOURCES test_editing.cpp LIBS tin_editing)
tin_add_test(test_key_index SOURCES test_key_index.cpp LIBS tin_editing)
tin_add_test(test_removal_in_place SOURCES test_removal_in_place.cpp LIBS tin_core)
tin_add_test(test_remove_each SOURCES test_remove_each.cpp LIBS tin_core)
tin_add_test(test_walk_starts SOURCES test_walk_starts.cpp LIBS tin_core)
tin_add_test(test_slot_events SOURCES test_slot_events.cpp LIBS tin_core)
tin_add_test(test_slot_array SOURCES test_slot_array.cpp LIBS tin_core)
tin_add_test(test_ring_buffer SOURCES test_ring_buffer.cpp LIBS tin_core)
tin_add_test(test_stored_slots SOURCES test_stored_slots.cpp LIBS tin_core)
tin_add_test(test_batch_taken_over SOURCES test_batch_taken_over.cpp LIBS tin_core)
tin_add_test(test_spatial_order SOURCES test_spatial_order.cpp LIBS tin_core)
# The batch built as two halves on two threads, and the canonical order the
# mesh writers put triangles in (cli/canonical_triangles.hpp, also on two
# threads, with cli/mesh_export.hpp and cli/chunks_in_order.hpp):
# scripts/test.sh runs both under ThreadSanitizer too.
tin_add_test(test_batch_in_halves SOURCES test_batch_in_halves.cpp LIBS tin_core)
tin_add_test(test_canonical_triangles SOURCES test_canonical_triangles.cpp ${PROJECT_SOURCE_DIR}/cli/canonical_triangles.cpp
  ${PROJECT_SOURCE_DIR}/cli/mesh_export.cpp LIBS tin_core)
# The mesh types of tin_io are headers only, and the sanitizer builds have no tin_io.
target_include_directories(test_canonical_triangles PRIVATE ${PROJECT_SOURCE_DIR}/cli ${PROJECT_SOURCE_DIR}/io/include)
