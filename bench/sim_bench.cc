// One mj_step of each task scene at the home keyframe, servos at home and gravity
// compensation applied (the executor's per-step work minus planning).
#include <benchmark/benchmark.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <furrow/sim/step.h>

#include <string>

namespace {

void BM_SceneStep(benchmark::State& state, const std::string& scene) {
  using namespace furrow::sim;
  const ModelPtr model = load_model(std::string(FURROW_MODEL_DIR) + "/" + scene);
  const DataPtr data = make_data(model);
  const RobotIndex robot = make_robot_index(model);
  reset_to_keyframe(model, data.get(), "home");
  int steps_since_reset = 0;
  for (auto _ : state) {
    // stay near home: restart every 2 s of simulated time so objects do not come to rest
    if (++steps_since_reset == 1000) {
      state.PauseTiming();
      reset_to_keyframe(model, data.get(), "home");
      steps_since_reset = 0;
      state.ResumeTiming();
    }
    apply_gravity_compensation(robot, data.get());
    mj_step(model.get(), data.get());
    benchmark::DoNotOptimize(data->qpos[0]);
  }
  state.counters["ncon"] = data->ncon;
  state.counters["nv"] = model->nv;
}

BENCHMARK_CAPTURE(BM_SceneStep, tiago, std::string("tiago/tiago.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, digging, std::string("scenes/digging.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, seeding, std::string("scenes/seeding.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, irrigation, std::string("scenes/irrigation.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, harvesting, std::string("scenes/harvesting.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, harvesting_plant, std::string("scenes/harvesting_plant.xml"));

}  // namespace
