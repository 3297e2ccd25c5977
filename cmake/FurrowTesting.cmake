# furrow_add_test(NAME SOURCES... LIBS... [LABELS...]): one GoogleTest executable, linked with
# gtest_main and registered case by case with ctest, each case with the LABELS (ctest -L/-LE).
function(furrow_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main furrow_warnings)
  target_compile_definitions(${name} PRIVATE
    FURROW_MODEL_DIR="${FURROW_MODEL_DIR}"
    FURROW_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/tests/testdata"
    FURROW_BIN="$<TARGET_FILE:furrow>")
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
