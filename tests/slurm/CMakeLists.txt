# Scale-out on the engines clusters already have (experiments/slurm/): a real single-node Slurm
# running a suite as a job array plus a dependent merge job, and the same through GNU parallel.
# Shell tests; they need Debian's slurm-wlm and parallel (./furrow installs both) and root for
# slurmd (skipped, exit 77, otherwise).
add_test(NAME slurm_array_merge
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:furrow> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_array_merge PROPERTIES TIMEOUT 420 SKIP_RETURN_CODE 77 PROCESSORS 2 LABELS scale-out)
add_test(NAME parallel_shards_merge
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards_test.sh $<TARGET_FILE:furrow> ${PROJECT_SOURCE_DIR})
set_tests_properties(parallel_shards_merge PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS scale-out)
