#pragma once
/// \file step.h
/// Checked stepping: mj_step that reports instability instead of hiding it.
///
/// MuJoCo 2.2.2 silently calls mj_resetData when qpos, qvel or qacc become NaN / huge
/// (mjWARN_BADQPOS etc.) and continues from qpos0. step_checked() snapshots
/// d->warning[i].number before each mj_step and compares after, as dm_control's
/// Physics.check_invalid_state() does. It never throws (STYLE rule 16).

#include <furrow/sim/collision.h>
#include <mujoco/mujoco.h>

#include <string>

namespace furrow::sim {

/// Outcome of a checked step.
enum class StepStatus {
  kOk = 0,         ///< no MuJoCo warning was raised during the step(s)
  kUnstable = -1,  ///< a warning was raised; the state may have been reset by MuJoCo
};

/// Result of step_checked().
struct StepResult {
  StepStatus status = StepStatus::kOk;
  int warning = -1;          ///< mjtWarning index of the first new warning, -1 if none
  std::string warning_name;  ///< e.g. "mjWARN_BADQPOS"; "" if none
  std::string message;       ///< e.g. "mjWARN_BADQPOS at t = 0.2 s (info 3)"; "" if ok
  int n_steps = 0;           ///< steps actually taken (stops at the first unstable one)

  bool ok() const { return status == StepStatus::kOk; }
};

/// Name of an mjtWarning value ("mjWARN_INERTIA", ...), "unknown" out of range.
const char* warning_name(int warning);

/// Take `n_steps` mj_step calls (>= 1), stopping at the first one that raises a warning.
/// \param m        model (read-only, may be shared).
/// \param d        this worker's data.
/// \param n_steps  number of steps of m->opt.timestep each.
/// \param pass     if given, pass->step(m, d) takes each step: the same step, for less (collision.h).
StepResult step_checked(const mjModel* m, mjData* d, int n_steps = 1, const ContactPass* pass = nullptr);

}  // namespace furrow::sim
