# Survey sessions: the site file, the session over the keyed TIN, and the
# tin session verbs run as processes (crashes, locks, GDAL's view of the file).
find_package(SQLite3 REQUIRED)
tin_add_test(test_session SOURCES test_session.cpp LIBS tin_session tin_core SQLite::SQLite3)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME session_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/session/test_session_cli.py
                                  $<TARGET_FILE:tin>)
set_tests_properties(session_cli PROPERTIES LABELS session_cli TIMEOUT 1200)
