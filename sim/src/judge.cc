// The verdict of an execution (see judge.h).
#include "furrow/sim/judge.h"

#include <cmath>

#include "furrow/planner/format.h"

namespace furrow::sim {

namespace {

Verdict verdict(const ExecutionResult& e) {
  if (e.unstable) return {"unstable", e.unstable_message};
  if (!e.collisions.empty()) return {"collision", e.collisions.front().describe()};
  if (e.max_tracking_error > kTrackingTol) {
    const std::string plan = e.speed_limited.empty() ? "the plan" : "the plan as held";
    return {"tracking", "the grasp site left " + plan + " by " + format_sig(e.max_tracking_error, 4) + " m"};
  }
  if (!e.goal_met) return {"goal", e.goal_detail};
  return {"", e.goal_detail};
}

}  // namespace

Verdict judge(const ExecutionResult& e) {
  Verdict v = verdict(e);
  if (!e.speed_limited.empty()) v.detail += "; " + e.speed_limited;  // the plan was faster than the robot
  return v;
}

std::string not_clean(const TaskSpec& task, const Demonstration& d, std::uint64_t seed, const Verdict& v,
                      const ExecutionResult& e) {
  const double t = !e.collisions.empty() ? e.collisions.front().t_collision : e.stopped_at;
  std::string where;
  if (t >= 0.0 && !d.segment_end.empty()) {
    const int sample = static_cast<int>(std::lround(t / d.tool.dt()));
    size_t s = 0;
    while (s + 1 < d.segment_end.size() && sample > d.segment_end[s]) ++s;
    where = " in segment '" + d.segment_names[s] + "'";
  }
  const bool plant = task.scene.find("plant") != std::string::npos;
  return task.source + ": the demonstration at " + (plant ? "fruit " : "target ") + std::to_string(d.target_id) +
         " (demonstrator seed " + std::to_string(seed) + ") is not clean: its replay fails" + where + " (" + v.reason +
         "): " + v.detail;
}

}  // namespace furrow::sim
