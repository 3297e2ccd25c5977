// The failure order of an episode (see episode_judge.h).
#include "furrow/episode/episode_judge.h"

#include "furrow/planner/format.h"

namespace furrow::episode {

bool has_samples(const TaskPlan& p) { return p.method_error.empty() && p.degenerate.empty(); }

sim::Verdict judge_plan(const TaskPlan& p, bool guarded) {
  if (!p.method_error.empty()) return {"method-error", p.method_error};
  if (!p.degenerate.empty()) return {"degenerate", p.degenerate};
  if (!p.paper_success && !guarded) {
    return {"workspace", "the plan leaves the workspace box by " + format_sig(p.max_workspace_violation, 4) + " m"};
  }
  if (!p.ik_reason.empty()) return {p.ik_reason, p.ik_detail};
  return {};
}

}  // namespace furrow::episode
