furrow_add_test(stats_test SOURCES stats_test.cc LIBS furrow_planner)
furrow_add_test(dmp_test SOURCES dmp_test.cc LIBS furrow_planner)
furrow_add_test(generalize_test SOURCES generalize_test.cc LIBS furrow_planner)
furrow_add_test(methods_test SOURCES methods_test.cc LIBS furrow_planner)
furrow_add_test(dmp_fit_test SOURCES dmp_fit_test.cc LIBS furrow_planner)

# The rollout step and a steady-state fit must not allocate: build the DMP sources again with
# Eigen's runtime malloc check and assertions on, so any Eigen heap allocation inside step() or
# fit() aborts the test (the test counts every other allocation with its own operator new).
furrow_add_test(dmp_no_malloc_test SOURCES dmp_no_malloc_test.cc
  ${PROJECT_SOURCE_DIR}/planner/src/dmp.cc ${PROJECT_SOURCE_DIR}/planner/src/basis.cc
  ${PROJECT_SOURCE_DIR}/planner/src/quaternion.cc ${PROJECT_SOURCE_DIR}/planner/src/trajectory.cc
  LIBS Eigen3::Eigen)
target_include_directories(dmp_no_malloc_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/include)
target_compile_definitions(dmp_no_malloc_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(dmp_no_malloc_test PRIVATE -UNDEBUG)

# LS against LWR on the four tasks' recorded demonstrations (needs the demonstrator: io).
furrow_add_test(dmp_fit_robustness_test SOURCES dmp_fit_robustness_test.cc LIBS furrow_experiments)
