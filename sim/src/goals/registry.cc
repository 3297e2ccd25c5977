// The goal types a task file may name: the one place that maps a type's name to its parameters
// (goal_types.h) and to its measurement (goal.h; one file per type in this folder).
#include <algorithm>
#include <set>

#include "furrow/planner/error.h"
#include "furrow/sim/goal_types.h"
#include "goal.h"

namespace furrow::sim {
namespace goals {

using Factory = std::unique_ptr<Goal> (*)(const TaskSpec&, const mjModel*, const std::vector<detail::FreeObject>&);

std::unique_ptr<Goal> make_dig_and_put_back(const TaskSpec&, const mjModel*, const std::vector<detail::FreeObject>&);
std::unique_ptr<Goal> make_seed_in_hole(const TaskSpec&, const mjModel*, const std::vector<detail::FreeObject>&);
std::unique_ptr<Goal> make_pour_and_put_back(const TaskSpec&, const mjModel*, const std::vector<detail::FreeObject>&);
std::unique_ptr<Goal> make_fruit_in_crate(const TaskSpec&, const mjModel*, const std::vector<detail::FreeObject>&);

namespace {

struct Registered {
  GoalType type;
  Factory make;
};

using Kind = GoalParam::Kind;

const std::vector<Registered>& registry() {
  static const std::vector<Registered> goals = {
      {{"dig_and_put_back", {{"segment", Kind::kSegment}, {"put_back_m", Kind::kNumber}, {"below_cup_floor_m", Kind::kNumber}}},
       make_dig_and_put_back},
      {{"seed_in_hole", {{"max_z_m", Kind::kNumber}, {"below_soil_m", Kind::kNumber}}, true}, make_seed_in_hole},
      {{"pour_and_put_back",
        {{"segment", Kind::kSegment},
         {"pour_tilt_rad", Kind::kNumber},
         {"put_back_m", Kind::kNumber},
         {"on_stand_m", Kind::kNumber},
         {"upright_rad", Kind::kNumber}}},
       make_pour_and_put_back},
      {{"fruit_in_crate", {{"crate_inner", Kind::kBox}}}, make_fruit_in_crate},
  };
  return goals;
}

const Registered* find(const std::string& name) {
  const auto& goals = registry();
  const auto it = std::find_if(goals.begin(), goals.end(), [&](const Registered& r) { return r.type.name == name; });
  return it == goals.end() ? nullptr : &*it;
}

/// The parameter names `spec` holds.
std::set<std::string> given(const GoalSpec& spec) {
  std::set<std::string> names;
  for (const auto& kv : spec.numbers) names.insert(kv.first);
  for (const auto& kv : spec.boxes) names.insert(kv.first);
  for (const auto& kv : spec.segments) names.insert(kv.first);
  return names;
}

/// Whether `spec` holds `p` as a parameter of its kind.
bool holds(const GoalSpec& spec, const GoalParam& p) {
  switch (p.kind) {
    case Kind::kNumber: return spec.numbers.count(p.name) > 0;
    case Kind::kBox: return spec.boxes.count(p.name) > 0;
    case Kind::kSegment: return spec.segments.count(p.name) > 0;
  }
  return false;
}

}  // namespace
}  // namespace goals

const std::vector<GoalType>& goal_types() {
  static const std::vector<GoalType> types = [] {
    std::vector<GoalType> out;
    for (const goals::Registered& r : goals::registry()) out.push_back(r.type);
    return out;
  }();
  return types;
}

const GoalType* find_goal_type(const std::string& name) {
  const goals::Registered* r = goals::find(name);
  return r ? &r->type : nullptr;
}

bool goal_object_at_target(const GoalSpec& goal) {
  const GoalType* type = find_goal_type(goal.type);
  return type && type->object_at_target;
}

std::unique_ptr<Goal> make_goal(const TaskSpec& task, const mjModel* m, const std::vector<detail::FreeObject>& objects) {
  const std::string where = task.source + ": goal '" + task.goal.type + "': ";
  const goals::Registered* r = goals::find(task.goal.type);
  if (!r) throw furrow::Error(task.source + ": unknown goal type '" + task.goal.type + "'");
  std::set<std::string> extra = goals::given(task.goal);
  for (const GoalParam& p : r->type.params) {
    if (!goals::holds(task.goal, p)) throw furrow::Error(where + "missing parameter '" + p.name + "'");
    extra.erase(p.name);
  }
  if (!extra.empty()) throw furrow::Error(where + "unknown parameter '" + *extra.begin() + "'");
  return r->make(task, m, objects);
}

}  // namespace furrow::sim
