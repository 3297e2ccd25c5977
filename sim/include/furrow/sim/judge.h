#pragma once
/// \file judge.h
/// How an execution is judged: the one place that says which failure an executed episode had.
/// The first of, in this order:
///   unstable   MuJoCo warned or went non-finite (the run stopped there)
///   collision  a contact broke the contact rule (contacts.h)
///   tracking   the grasp site left the plan (as the controller held it to the speed limits:
///              the servos' command) by more than kTrackingTol
///   goal       the task's goal was not met (the task file names its goal type; what each
///              type measures: sim/src/goals/<type>.cc)
/// After the key pose, an execution stops at its first collision or tracking failure
/// (Executor::stop_at_failure); an episode with both names the collision, whichever came first.

#include <cstdint>
#include <string>

#include "furrow/sim/executor.h"

namespace furrow::sim {

/// The grasp site may leave the plan by this much before the episode fails `tracking` [m]: twice
/// the 1 cm the servos hold on a feasible plan.
inline constexpr double kTrackingTol = 0.02;

/// The reason an execution failed ("" when it succeeded) and what was measured.
struct Verdict {
  std::string reason;
  std::string detail;
  bool success() const { return reason.empty(); }
};

/// Judges `e` (see the file comment).
Verdict judge(const ExecutionResult& e);

/// Why the replay `e` of recording `d` (demonstrator seed `seed`) is not clean: "<task file>:
/// the demonstration at target T (demonstrator seed S) is not clean: its replay fails in segment
/// 'X' (reason): <detail>" (fruit F on the plant).
std::string not_clean(const TaskSpec& task, const Demonstration& d, std::uint64_t seed, const Verdict& v,
                      const ExecutionResult& e);

}  // namespace furrow::sim
