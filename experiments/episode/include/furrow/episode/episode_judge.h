#pragma once
/// \file episode_judge.h
/// How an episode is judged: the one place that says which failure an episode had. Its reason
/// is the first of, in this order:
///   method-error an external method gave no plan, or a malformed one (its stderr's last line)
///   degenerate   a conventional fit is undefined (a demo DoF with g == y0)
///   workspace    a planned sample outside the task's workspace box (the paper's own rule, also
///                reported alone as paper_success); with the guard, the plan was clamped instead
///   ik           a planned sample the arm cannot reach within kTrackingTol, the distance the
///                executed hand may leave the plan (nearer, the plan is executed as the IK has it)
///   joint-limit  ... because a joint is pinned at its limit
///   then, for a plan that passed all of these, the execution's verdict (sim::judge, the same
///   rule that checks the demonstrations' replays): unstable, collision, tracking, goal
/// Where the numbers are: the workspace box and the goal's tolerances in the task file
/// (models/tasks/), the arm's IK rule in sim/arm_ik.h, kTrackingTol and the contact rule in
/// sim/judge.h and sim/contacts.h.

#include "furrow/episode/episode_runner.h"
#include "furrow/sim/judge.h"

namespace furrow::episode {

/// Whether `p` has samples to measure (NPE, HLI, the workspace): neither a method error nor a
/// degenerate fit.
bool has_samples(const TaskPlan& p);

/// The plan's first failure before execution, or a success (reason ""): execute it. `guarded`:
/// the workspace guard clamped the plan's hand paths, so leaving the box is measured, not failed.
sim::Verdict judge_plan(const TaskPlan& p, bool guarded);

}  // namespace furrow::episode
