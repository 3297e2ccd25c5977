# furrow_add_test(NAME SOURCES... LIBS...): one GoogleTest executable, linked with gtest_main and
# registered case by case with ctest.
function(furrow_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main furrow_warnings)
  target_compile_definitions(${name} PRIVATE
    FURROW_MODEL_DIR="${FURROW_MODEL_DIR}"
    FURROW_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/tests/testdata"
    FURROW_BIN="$<TARGET_FILE:furrow>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
