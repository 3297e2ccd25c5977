# furrow_cli: the furrow commands (furrow run, dmp, scene, demos, episode, plan, render, ...).
file(GLOB FURROW_CLI_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(furrow_cli ${FURROW_CLI_SOURCES})
target_include_directories(furrow_cli PUBLIC include)
target_link_libraries(furrow_cli PUBLIC furrow_suite CLI11::CLI11 PRIVATE furrow_warnings)

add_executable(furrow main.cc)
target_link_libraries(furrow PRIVATE furrow_cli furrow_warnings)
set_target_properties(furrow PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
