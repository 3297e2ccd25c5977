// One whole episode per task (plan, IK, MuJoCo execution, checks) with proposed-2 at the middle
// target, and the breakdown. Target: 50 ms for ~15 s of task time; ratio to bare physics <= 1.5.
#include <benchmark/benchmark.h>

#include "furrow/io/demos.h"
#include "furrow/episode/episode_runner.h"
#include "furrow/io/task_yaml.h"
#include "furrow/sim/model.h"

namespace {

void BM_Episode(benchmark::State& state, const std::string& task_name) {
  using namespace furrow;
  const sim::TaskSpec task = io::load_task_by_name(task_name);
  const kinematics::Chain chain = io::load_tiago_chain();
  const sim::ModelPtr model = sim::load_model(task.scene);
  episode::EpisodeRunner runner(task, chain, io::record_task_demos(task, chain, io::kDefaultDemoSeed), model);
  episode::MethodSpec spec;
  spec.method = "proposed-2";
  double plan = 0, ik = 0, sim_total = 0, physics = 0, total = 0, task_time = 0;
  int n = 0;
  for (auto _ : state) {
    const episode::EpisodeResult r = runner.run(spec, task.middle_target);
    plan += r.plan_ms;
    ik += r.ik_ms;
    sim_total += r.sim_ms;
    physics += r.execution.physics_ms;
    total += r.total_ms;
    task_time = r.plan.tool.duration();
    ++n;
  }
  state.counters["task_s"] = task_time;
  state.counters["plan_ms"] = plan / n;
  state.counters["ik_ms"] = ik / n;
  state.counters["physics_ms"] = physics / n;
  state.counters["checks_ms"] = (sim_total - physics) / n;
  state.counters["total_over_physics"] = total / physics;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Episode, digging, std::string("digging"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, seeding, std::string("seeding"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, irrigation, std::string("irrigation"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, harvesting, std::string("harvesting"))->Unit(benchmark::kMillisecond);
