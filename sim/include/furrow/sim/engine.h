#pragma once
/// \file engine.h
/// furrow's MuJoCo error and warning handlers, and the MuJoCo model/data ownership types.
///
/// MuJoCo 2.2.2's default mju_error prints, writes MUJOCO_LOG.TXT, waits for Enter and calls
/// exit(). furrow replaces both handlers before anything loads:
///  - errors: the handler throws furrow::sim::MujocoError (a furrow::Error) straight through
///    MuJoCo's C frames. mju_user_error must not return, and a C++ throw is the only portable
///    way out short of longjmp, which skips destructors on furrow's side. libmujoco is built
///    with unwind tables (Debian default on amd64), so the exception reaches the caller.
///    MuJoCo does not clean up what it was doing: after a MujocoError, discard the mjData the
///    call worked on (the shared mjModel stays valid; errors come from per-data code).
///  - warnings: counted (process-wide, thread-safe), the last message kept, and by default one
///    line printed to stderr. Never a MUJOCO_LOG.TXT.
/// Simulation instability is NOT reported through these handlers alone: use step_checked()
/// (step.h), which compares d->warning[i].number around each mj_step.

#include <furrow/planner/error.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>

namespace furrow::sim {

/// A MuJoCo engine error (mju_error) turned into an exception. Message: "MuJoCo error: <msg>".
class MujocoError : public furrow::Error {
 public:
  explicit MujocoError(const std::string& what) : furrow::Error(what) {}
};

/// Install furrow's mju_user_error / mju_user_warning handlers. Idempotent and thread-safe;
/// every furrow::sim entry point that touches MuJoCo calls it first.
void install_mujoco_handlers();

/// Number of MuJoCo warnings (mju_warning calls plus model-compiler warnings reported by
/// load_model) seen by this process since start.
std::uint64_t mujoco_warning_count();

/// Text of the most recent MuJoCo warning ("" if none).
std::string last_mujoco_warning();

/// Whether warnings are also printed to stderr (default true). Tests that provoke warnings on
/// purpose may switch it off.
void set_mujoco_warnings_to_stderr(bool enabled);

/// Record a warning through furrow's handler (used for compiler warnings returned by
/// mj_loadXML, which MuJoCo does not send through mju_warning).
void report_mujoco_warning(const std::string& message);

/// Deleter for mjModel. `source` is the file (or in-memory name) the model was loaded from, so
/// that errors about the model can name it: model.get_deleter().source.
struct ModelDeleter {
  std::string source;
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};

/// Deleter for mjData.
struct DataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};

/// Owning pointer to an immutable model. Share one model read-only between workers.
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
/// Owning pointer to per-rollout state. One mjData per worker thread.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

}  // namespace furrow::sim
