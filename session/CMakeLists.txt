# tin_session: survey editing sessions kept in one GeoPackage file (SQLite),
# over the keyed TIN of tin_editing. SQLite is used directly (not through
# GDAL) so that every edit command is one SQLite transaction: see
# docs/sessions.md.
find_package(SQLite3 REQUIRED)
add_library(tin_session
  src/sqlite_database.cpp
  src/geopackage_geometry.cpp
  src/rtree_bulk_load.cpp
  src/site.cpp
  src/session.cpp
)
target_include_directories(tin_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tin_session PUBLIC tin_editing tin_io PRIVATE SQLite::SQLite3)
target_compile_features(tin_session PUBLIC cxx_std_20)
