# tin_verify: the check behind `tin verify`, against CGAL's Delaunay
# triangulation. CGAL's triangulations are GPL v3 (or commercial): this small
# library is the only one that links CGAL, and only the tin tool links it.
find_package(CGAL REQUIRED)
add_library(tin_verify STATIC delaunay_verification.cpp)
target_include_directories(tin_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tin_verify PUBLIC tin_io PRIVATE CGAL::CGAL)
