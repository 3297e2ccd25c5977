// Recording all 100 demonstrations (4 tasks x 25 targets) on one core: hand paths, IK at 100 Hz,
// encoder noise, FK. Target: 2 s or less.
#include <benchmark/benchmark.h>

#include "furrow/io/demos.h"
#include "furrow/io/task_yaml.h"

namespace {

void BM_RecordAllDemonstrations(benchmark::State& state) {
  using namespace furrow;
  const kinematics::Chain chain = io::load_tiago_chain();
  std::vector<sim::TaskSpec> tasks;
  for (const std::string& name : io::task_names()) tasks.push_back(io::load_task_by_name(name));
  long samples = 0;
  for (auto _ : state) {
    samples = 0;
    for (const sim::TaskSpec& task : tasks) {
      for (const sim::Demonstration& d : io::record_task_demos(task, chain, io::kDefaultDemoSeed)) {
        samples += d.joints.n_samples();
      }
    }
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["us_per_sample"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel("4 tasks x 25 targets");
}

}  // namespace

BENCHMARK(BM_RecordAllDemonstrations)->Unit(benchmark::kMillisecond)->MinTime(2.0);
