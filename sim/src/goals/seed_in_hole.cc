// Goal seed_in_hole (seeding): the seed ends, released, on the soil within the position
// tolerance of the hole at the target.
#include <sstream>

#include "goal.h"
#include "measures.h"
#include "furrow/planner/format.h"

namespace furrow::sim::goals {
namespace {

class SeedInHole : public Goal {
 public:
  SeedInHole(const TaskSpec& task, const std::vector<detail::FreeObject>& objects, const Landmarks& scene)
      : objects_(objects),
        seed_(scene.object("seed")),
        soil_z_(scene.soil().max.z()),
        tol_(task.position_tolerance),
        max_z_(task.goal.numbers.at("max_z_m")),
        below_soil_(task.goal.numbers.at("below_soil_m")) {}

  void reset(const GoalEpisode& episode) override { target_ = episode.target; }
  void observe(const mjData*, int) override {}

  GoalVerdict judge(const GoalEnd& end) const override {
    const Eigen::Vector3d p = detail::object_position(end.d, objects_[std::size_t(seed_)]);
    const double dist = horizontal_distance(p, target_);
    std::ostringstream out;
    out << "seed " << format_fixed(dist, 3) << " m from the hole (tol " << format_fixed(tol_, 2) << ") at z " << format_fixed(p.z(), 3);
    return {end.held != seed_ && dist <= tol_ && p.z() < max_z_ && p.z() > soil_z_ - below_soil_, out.str()};
  }

 private:
  const std::vector<detail::FreeObject>& objects_;
  int seed_;
  double soil_z_;      ///< the soil's surface [m]
  double tol_;         ///< the task's position tolerance [m]
  double max_z_;       ///< the seed rests on the soil below this height [m]
  double below_soil_;  ///< and no deeper than this below its surface [m]
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
};

}  // namespace

std::unique_ptr<Goal> make_seed_in_hole(const TaskSpec& task, const mjModel* m,
                                        const std::vector<detail::FreeObject>& objects) {
  return std::make_unique<SeedInHole>(task, objects, Landmarks(task, m, objects));
}

}  // namespace furrow::sim::goals
