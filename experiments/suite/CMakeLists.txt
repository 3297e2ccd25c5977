# furrow_suite: suite files, the suite runner and its journal, summary.json, report.md, plots.
file(GLOB FURROW_SUITE_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(furrow_suite ${FURROW_SUITE_SOURCES})
target_include_directories(furrow_suite PUBLIC include)
target_link_libraries(furrow_suite PUBLIC furrow_render PRIVATE furrow_warnings)
target_compile_definitions(furrow_suite PRIVATE FURROW_VERSION="${PROJECT_VERSION}")
