// Fuzzes the task loader (io::load_task: models/tasks/*.yaml and the user's own task files).
#include "furrow/io/task_yaml.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = furrow::fuzz::write_input("task.yaml", data, size);
  furrow::fuzz::expect_only_furrow_errors([&] {
    const furrow::sim::TaskSpec t = furrow::io::load_task(path);
    // what the loader promises
    if (t.n_targets() < 1 || t.segments.empty() || t.middle_target < 0 || t.middle_target >= t.n_targets() ||
        !((t.workspace.max - t.workspace.min).minCoeff() > 0.0)) {
      std::fprintf(stderr, "fuzz: load_task accepted an invalid task\n");
      std::abort();
    }
    for (int id = 0; id < t.n_targets(); ++id) (void)t.target(id);
  });
  return 0;
}
