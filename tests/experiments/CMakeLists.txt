furrow_add_test(dmp_io_test SOURCES dmp_io_test.cc LIBS furrow_experiments)
furrow_add_test(cli_dmp_test SOURCES cli_dmp_test.cc LIBS furrow_experiments)
add_dependencies(cli_dmp_test furrow)
furrow_add_test(demos_test SOURCES demos_test.cc LIBS furrow_experiments)
add_dependencies(demos_test furrow)
furrow_add_test(shared_memo_test SOURCES shared_memo_test.cc)
target_include_directories(shared_memo_test PRIVATE ${PROJECT_SOURCE_DIR}/experiments/episode/src)
furrow_add_test(episode_row_test SOURCES episode_row_test.cc LIBS furrow_experiments)
furrow_add_test(episode_judge_test SOURCES episode_judge_test.cc LIBS furrow_experiments)
furrow_add_test(episode_test SOURCES episode_test.cc LIBS furrow_experiments)
add_dependencies(episode_test furrow)
furrow_add_test(suite_test SOURCES suite_test.cc LIBS furrow_experiments)
add_dependencies(suite_test furrow)
target_include_directories(suite_test PRIVATE ${PROJECT_SOURCE_DIR}/experiments/suite/src)
target_compile_definitions(suite_test PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# label regression: the quick suite's SRs against the baseline (release only: sanitizers change no SR)
furrow_add_test(regression_test SOURCES regression_test.cc LIBS furrow_experiments LABELS regression)
add_dependencies(regression_test furrow)
# bad input, tried for real: tests/bad_inputs/cases.yaml through the binary (and load_probe for URDFs)
add_executable(load_probe load_probe.cc)
target_link_libraries(load_probe PRIVATE furrow_kinematics furrow_warnings)
furrow_add_test(bad_inputs_test SOURCES bad_inputs_test.cc LIBS furrow_experiments)
target_compile_definitions(bad_inputs_test PRIVATE FURROW_LOAD_PROBE="$<TARGET_FILE:load_probe>")
add_dependencies(bad_inputs_test furrow load_probe)
# nothing lost: kill -9 and --resume, a cut journal, a full disk, a read-only folder, the lock
furrow_add_test(crash_safety_test SOURCES crash_safety_test.cc)   # drives the binary only
add_dependencies(crash_safety_test furrow)
furrow_add_test(render_episode_test SOURCES render_episode_test.cc LIBS furrow_experiments)
add_dependencies(render_episode_test furrow)
# hostile names that must work, seeds past 2^31, --force, SIGTERM, the journal against every damage
furrow_add_test(security_test SOURCES security_test.cc LIBS furrow_experiments)
add_dependencies(security_test furrow)
# the benchmark's reference: every recording clean, neighbours alike, joint speeds within limits
furrow_add_test(ground_truth_test SOURCES ground_truth_test.cc LIBS furrow_experiments)
add_dependencies(ground_truth_test furrow)
# external methods: a researcher's program, REQUEST.json in, PLAN.csv out (docs/methods.md)
furrow_add_test(external_method_test SOURCES external_method_test.cc LIBS furrow_experiments)
target_compile_definitions(external_method_test PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the same test where the user set LP_NUM_THREADS: furrow keeps it, and so does the child
add_test(NAME RunProcess.AChildKeepsTheUsersOwnLpNumThreads
         COMMAND external_method_test --gtest_filter=RunProcess.AChildGetsTheUsersEnvironmentWithoutWhatFurrowSetForItsRendering)
set_tests_properties(RunProcess.AChildKeepsTheUsersOwnLpNumThreads PROPERTIES ENVIRONMENT LP_NUM_THREADS=3
                     PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")
furrow_add_test(html_test SOURCES html_test.cc LIBS furrow_experiments)
# results/<suite>/index.html in a real browser (Debian's chromium, headless; ./furrow test
# installs it): a rendered run's page, its filters, its media, a screenshot
furrow_add_test(report_page_test SOURCES report_page_test.cc LIBS furrow_experiments LABELS browser)
add_dependencies(report_page_test furrow)
