// One step of each task scene at the home keyframe, servos at home and gravity compensation
// applied (the executor's per-step work minus planning): by mj_step, and by the ContactPass the
// executor steps with (sim/collision.h: the same step, bit for bit).
#include <benchmark/benchmark.h>
#include <furrow/sim/collision.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <furrow/sim/step.h>

#include <string>

namespace {

void scene_step(benchmark::State& state, const std::string& scene, bool contact_pass) {
  using namespace furrow::sim;
  const ModelPtr model = load_model(std::string(FURROW_MODEL_DIR) + "/" + scene);
  const DataPtr data = make_data(model);
  const RobotIndex robot = make_robot_index(model);
  const ContactPass pass(model.get());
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
    if (contact_pass) {
      pass.step(model.get(), data.get());
    } else {
      mj_step(model.get(), data.get());
    }
    benchmark::DoNotOptimize(data->qpos[0]);
  }
  state.counters["ncon"] = data->ncon;
  state.counters["nv"] = model->nv;
}

void BM_SceneStep(benchmark::State& state, const std::string& scene) { scene_step(state, scene, false); }
void BM_SceneStepContactPass(benchmark::State& state, const std::string& scene) { scene_step(state, scene, true); }

BENCHMARK_CAPTURE(BM_SceneStep, tiago, std::string("tiago/tiago.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, digging, std::string("scenes/digging.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, seeding, std::string("scenes/seeding.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, irrigation, std::string("scenes/irrigation.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, harvesting, std::string("scenes/harvesting.xml"));
BENCHMARK_CAPTURE(BM_SceneStep, harvesting_plant, std::string("scenes/harvesting_plant.xml"));

BENCHMARK_CAPTURE(BM_SceneStepContactPass, tiago, std::string("tiago/tiago.xml"));
BENCHMARK_CAPTURE(BM_SceneStepContactPass, digging, std::string("scenes/digging.xml"));
BENCHMARK_CAPTURE(BM_SceneStepContactPass, seeding, std::string("scenes/seeding.xml"));
BENCHMARK_CAPTURE(BM_SceneStepContactPass, irrigation, std::string("scenes/irrigation.xml"));
BENCHMARK_CAPTURE(BM_SceneStepContactPass, harvesting, std::string("scenes/harvesting.xml"));
BENCHMARK_CAPTURE(BM_SceneStepContactPass, harvesting_plant, std::string("scenes/harvesting_plant.xml"));

}  // namespace
