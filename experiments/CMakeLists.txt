# experiments/: suites and reports, one library per responsibility; each depends only on those
# before it (README, "Layout"):
#   io       file formats (CSV, YAML, JSON, demos, plans, gnuplot), processes, safe paths
#   episode  the episode runner, its judge, its row of episodes.csv
#   render   frames, contact sheets, videos and the render index of episodes
#   suite    suite files, the runner, journal, summary, report and plots
#   cli      the furrow commands, and the furrow binary
foreach(lib io episode render suite cli)
  add_subdirectory(${lib})
endforeach()

# every library of experiments/, for tests and benchmarks
add_library(furrow_experiments INTERFACE)
target_link_libraries(furrow_experiments INTERFACE furrow_cli)
