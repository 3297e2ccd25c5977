#include <furrow/sim/engine.h>

#include <atomic>
#include <cstdio>
#include <mutex>

namespace furrow::sim {
namespace {

std::atomic<std::uint64_t> g_warning_count{0};
std::atomic<bool> g_warnings_to_stderr{true};
std::mutex g_last_warning_mutex;
std::string g_last_warning;  // guarded by g_last_warning_mutex

// mju_user_error must not return: throw through MuJoCo's frames (see engine.h)
void on_mujoco_error(const char* msg) {
  throw MujocoError(std::string("MuJoCo error: ") + (msg ? msg : "(no message)"));
}

void on_mujoco_warning(const char* msg) { report_mujoco_warning(msg ? msg : "(no message)"); }

// installed as soon as the furrow_sim library is loaded, and again by every entry point
const bool g_installed_at_startup = (install_mujoco_handlers(), true);

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = on_mujoco_warning;
  });
  (void)g_installed_at_startup;
}

void report_mujoco_warning(const std::string& message) {
  g_warning_count.fetch_add(1);
  {
    std::lock_guard<std::mutex> lock(g_last_warning_mutex);
    g_last_warning = message;
  }
  if (g_warnings_to_stderr.load())
    std::fprintf(stderr, "furrow: MuJoCo warning: %s\n", message.c_str());
}

std::uint64_t mujoco_warning_count() { return g_warning_count.load(); }

std::string last_mujoco_warning() {
  std::lock_guard<std::mutex> lock(g_last_warning_mutex);
  return g_last_warning;
}

void set_mujoco_warnings_to_stderr(bool enabled) { g_warnings_to_stderr.store(enabled); }

}  // namespace furrow::sim
