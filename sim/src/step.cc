#include <furrow/sim/engine.h>
#include <furrow/sim/step.h>

#include <array>
#include <sstream>

namespace furrow::sim {

const char* warning_name(int warning) {
  // mjtWarning in MuJoCo 2.2.2 (mjmodel.h), in enum order
  static constexpr std::array<const char*, mjNWARNING> kNames = {
      "mjWARN_INERTIA", "mjWARN_CONTACTFULL", "mjWARN_CNSTRFULL", "mjWARN_VGEOMFULL",
      "mjWARN_BADQPOS", "mjWARN_BADQVEL",     "mjWARN_BADQACC",   "mjWARN_BADCTRL"};
  if (warning < 0 || warning >= mjNWARNING) return "unknown";
  return kNames[static_cast<std::size_t>(warning)];
}

StepResult step_checked(const mjModel* m, mjData* d, int n_steps, const ContactPass* pass) {
  install_mujoco_handlers();
  StepResult result;
  std::array<int, mjNWARNING> before{};
  for (int step = 0; step < n_steps; ++step) {
    // snapshot warning counters
    for (int i = 0; i < mjNWARNING; ++i) before[static_cast<std::size_t>(i)] = d->warning[i].number;
    const double t = d->time;

    if (pass) {
      pass->step(m, d);
    } else {
      mj_step(m, d);
    }
    ++result.n_steps;

    // any counter that moved marks the step unstable
    for (int i = 0; i < mjNWARNING; ++i) {
      if (d->warning[i].number != before[static_cast<std::size_t>(i)]) {
        result.status = StepStatus::kUnstable;
        result.warning = i;
        result.warning_name = warning_name(i);
        std::ostringstream msg;
        msg << result.warning_name << " at t = " << t << " s (info " << d->warning[i].lastinfo
            << ")";
        result.message = msg.str();
        return result;
      }
    }
  }
  return result;
}

}  // namespace furrow::sim
