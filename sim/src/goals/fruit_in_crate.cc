// Goal fruit_in_crate (harvesting): the task's fruit came off its stem and ends, released,
// inside the crate.
#include <cmath>
#include <sstream>

#include "goal.h"
#include "measures.h"
#include "furrow/planner/format.h"

namespace furrow::sim::goals {
namespace {

class FruitInCrate : public Goal {
 public:
  FruitInCrate(const TaskSpec& task, const std::vector<detail::FreeObject>& objects, const Landmarks& scene)
      : objects_(objects), crate_pos_(scene.body_position("crate")), inner_(task.goal.boxes.at("crate_inner")) {
    scene.any_object();
  }

  void reset(const GoalEpisode& episode) override { fruit_ = episode.task_object; }
  void observe(const mjData*, int) override {}

  GoalVerdict judge(const GoalEnd& end) const override {
    const auto o = std::size_t(fruit_);
    const Eigen::Vector3d p = detail::object_position(end.d, objects_[o]);
    const Eigen::Vector3d rel = p - crate_pos_;
    const bool inside = (rel.array() > inner_.min.array()).all() && (rel.array() < inner_.max.array()).all();
    std::ostringstream out;
    out << objects_[o].name << (end.detached[o] ? " detached at t " + format_fixed(end.detach_time[o], 2)
                                                : std::string(" never detached"))
        << ", ends at (" << format_fixed(p.x(), 3) << ", " << format_fixed(p.y(), 3) << ", " << format_fixed(p.z(), 3) << ") "
        << (inside ? "inside" : "outside") << " the crate";
    return {end.detached[o] && inside && end.held != fruit_, out.str()};
  }

 private:
  const std::vector<detail::FreeObject>& objects_;
  Eigen::Vector3d crate_pos_;  ///< the crate's origin, on the ground [m]
  Box inner_;                  ///< its inside, from its origin [m]
  int fruit_ = -1;
};

}  // namespace

std::unique_ptr<Goal> make_fruit_in_crate(const TaskSpec& task, const mjModel* m,
                                          const std::vector<detail::FreeObject>& objects) {
  return std::make_unique<FruitInCrate>(task, objects, Landmarks(task, m, objects));
}

}  // namespace furrow::sim::goals
