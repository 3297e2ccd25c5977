// One step of each task scene at the home keyframe, servos at home and gravity compensation
// applied (the executor's per-step work minus planning): by mj_step, and by the ContactPass the
// executor steps with (sim/collision.h: the same step, bit for bit).
#include <benchmark/benchmark.h>
#include <furrow/sim/collision.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>
#include <furrow/sim/step.h>

#include <string>
#include <utility>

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

// BM_SceneStep/<scene> (mj_step) and BM_SceneStepContactPass/<scene>
const bool kRegistered = [] {
  const std::pair<const char*, const char*> scenes[] = {
      {"tiago", "tiago/tiago.xml"},           {"digging", "scenes/digging.xml"},
      {"seeding", "scenes/seeding.xml"},      {"irrigation", "scenes/irrigation.xml"},
      {"harvesting", "scenes/harvesting.xml"}, {"harvesting_plant", "scenes/harvesting_plant.xml"}};
  for (const bool contact_pass : {false, true})
    for (const auto& [name, file] : scenes)
      benchmark::RegisterBenchmark((std::string(contact_pass ? "BM_SceneStepContactPass/" : "BM_SceneStep/") + name).c_str(),
                                   scene_step, std::string(file), contact_pass);
  return true;
}();

}  // namespace
