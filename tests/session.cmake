# Survey sessions: the site file, the session over the keyed TIN, and the
# tin session verbs run as processes (crashes, locks, GDAL's view of the file).
find_package(SQLite3 REQUIRED)
tin_add_test(test_session SOURCES test_session.cpp LIBS tin_session tin_core SQLite::SQLite3)
