# furrow_bench: every bench/*.cc is one Google Benchmark file; ./furrow bench runs them all.
file(GLOB FURROW_BENCH_SOURCES CONFIGURE_DEPENDS *.cc)
add_executable(furrow_bench ${FURROW_BENCH_SOURCES})
target_link_libraries(furrow_bench PRIVATE furrow_experiments benchmark::benchmark_main furrow_warnings)
target_compile_definitions(furrow_bench PRIVATE FURROW_MODEL_DIR="${FURROW_MODEL_DIR}")
set_target_properties(furrow_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
