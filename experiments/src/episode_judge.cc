// The failure order of an episode (see episode_judge.h).
#include "furrow/experiments/episode_judge.h"

#include <cstdio>

namespace furrow::episode {

bool has_samples(const TaskPlan& p) { return p.method_error.empty() && p.degenerate.empty(); }

sim::Verdict judge_plan(const TaskPlan& p, bool guarded) {
  if (!p.method_error.empty()) return {"method-error", p.method_error};
  if (!p.degenerate.empty()) return {"degenerate", p.degenerate};
  if (!p.paper_success && !guarded) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "the plan leaves the workspace box by %.4g m", p.max_workspace_violation);
    return {"workspace", buf};
  }
  if (!p.ik_reason.empty()) return {p.ik_reason, p.ik_detail};
  return {};
}

}  // namespace furrow::episode
