// One executed episode per task: the middle target's demonstration (joint recording) as the
// plan, run by the MuJoCo executor at the model's 4 ms steps. Counters: physics_share = time inside
// mj_step / run() time, steps_per_s = mj_step calls per second of mj_step time, and
// task_s = simulated seconds per episode.
#include <benchmark/benchmark.h>
#include <furrow/sim/executor.h>
#include <furrow/sim/model.h>

#include <string>

#include "furrow/io/demos.h"
#include "furrow/io/task_yaml.h"

namespace {

void BM_ExecutorEpisode(benchmark::State& state, const std::string& task_name) {
  using namespace furrow;
  const sim::TaskSpec task = io::load_task_by_name(task_name);
  const sim::ModelPtr model = sim::load_model(task.scene);
  const kinematics::Chain chain = io::load_tiago_chain();
  sim::Demonstrator demonstrator(task, chain);
  const sim::Demonstration demo = demonstrator.record(task.middle_target, io::kDefaultDemoSeed);
  const sim::JointPlan plan = sim::plan_from_demonstration(demo);
  sim::Executor executor(task, model);

  double physics_ms = 0.0, total_ms = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const sim::ExecutionResult r = executor.run(plan, demo.target);
    benchmark::DoNotOptimize(r.max_tracking_error);
    physics_ms += r.physics_ms;
    total_ms += r.total_ms;
    steps += r.n_steps;
  }
  state.counters["physics_share"] = physics_ms / total_ms;
  state.counters["total_over_physics"] = total_ms / physics_ms;
  state.counters["steps_per_s"] = double(steps) / (physics_ms * 1e-3);
  state.counters["task_s"] = demo.duration();
}

BENCHMARK_CAPTURE(BM_ExecutorEpisode, digging, std::string("digging"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExecutorEpisode, seeding, std::string("seeding"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExecutorEpisode, irrigation, std::string("irrigation"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExecutorEpisode, harvesting, std::string("harvesting"))
    ->Unit(benchmark::kMillisecond);

}  // namespace
