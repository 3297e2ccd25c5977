# libFuzzer targets, one per loader of user files (./furrow fuzz; clang only). Each writes its input
# to a file and calls the loader: furrow::Error is the expected answer to bad input; anything
# else (another exception, a crash, ASan or UBSan) is a bug.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FURROW_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target csv suite_yaml task_yaml dmp_json journal merge urdf mjcf)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_libraries(fuzz_${target} PRIVATE furrow_experiments furrow_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endforeach()
