# culture_results: the SQLite results store of studies (resume, merge, digest), CSV export,
# statistics (Boost.Math) and the bridge to the plotting scripts under plots/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(Boost 1.74 REQUIRED)
culture_prefer_archives(CULTURE_SQLITE3 PkgConfig::SQLITE3 sqlite3)
culture_prefer_archives(CULTURE_XXHASH PkgConfig::XXHASH xxhash)

add_library(culture_results
  src/store_sqlite.cpp
  src/store_open.cpp
  src/store_schema.cpp
  src/store_write.cpp
  src/store_read.cpp
  src/store_merge.cpp
  src/schema.cpp
  src/stats.cpp
  src/export.cpp
  src/plot.cpp
  src/report.cpp
)
target_include_directories(culture_results PUBLIC include)
target_link_libraries(culture_results PUBLIC culture_base)
target_link_libraries(culture_results PRIVATE ${CULTURE_SQLITE3} ${CULTURE_XXHASH} Boost::headers
  culture_base culture_io culture_fmt culture_warnings)
