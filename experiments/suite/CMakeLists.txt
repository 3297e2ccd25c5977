# furrow_suite: suite files, the suite runner and its journal, summary.json, report.md, index.html,
# plots.
file(GLOB FURROW_SUITE_SOURCES CONFIGURE_DEPENDS src/*.cc)
# index.html's script and style, embedded (web/report_assets.cc.in); editing them reconfigures
file(READ web/report.js FURROW_REPORT_JS)
file(READ web/report.css FURROW_REPORT_CSS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS web/report.js web/report.css)
configure_file(web/report_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc @ONLY)
add_library(furrow_suite ${FURROW_SUITE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)
target_include_directories(furrow_suite PUBLIC include PRIVATE src)
target_link_libraries(furrow_suite PUBLIC furrow_render PRIVATE furrow_warnings)
target_compile_definitions(furrow_suite PRIVATE FURROW_VERSION="${PROJECT_VERSION}")
