// Goal dig_and_put_back (digging): during the digging segment the trowel's tip goes below the
// soil within the position tolerance of the target, and the trowel ends, released, back in its
// rack's cup.
#include <algorithm>
#include <limits>
#include <sstream>

#include "goal.h"
#include "measures.h"
#include "furrow/planner/format.h"

namespace furrow::sim::goals {
namespace {

class DigAndPutBack : public Goal {
 public:
  DigAndPutBack(const TaskSpec& task, const mjModel* m, const std::vector<detail::FreeObject>& objects,
                const Landmarks& scene)
      : task_(task),
        m_(m),
        objects_(objects),
        trowel_(scene.object("trowel")),
        tip_site_(scene.site("trowel_tip")),
        soil_z_(scene.soil().max.z()),
        rack_pos_(scene.body_position("rack")),
        cup_floor_z_(scene.geom_top_z("rack_cup_floor") - task.goal.numbers.at("below_cup_floor_m")),
        cup_top_z_(scene.geom_top_z("rack_cup_wall_px")),
        put_back_(task.goal.numbers.at("put_back_m")) {}

  void reset(const GoalEpisode& episode) override {
    target_ = episode.target;
    segment_ = segment_index(task_, task_.goal.segments.at("segment"), episode.plan_segments);
    best_dist_ = std::numeric_limits<double>::infinity();
    min_tip_z_ = std::numeric_limits<double>::infinity();
  }

  void observe(const mjData* d, int segment) override {
    if (segment < 0 || segment != segment_) return;
    const Eigen::Vector3d tip = tip_position(d);
    min_tip_z_ = std::min(min_tip_z_, tip.z());
    if (tip.z() < soil_z_) best_dist_ = std::min(best_dist_, horizontal_distance(tip, target_));
  }

  GoalVerdict judge(const GoalEnd& end) const override {
    const double tol = task_.position_tolerance;
    const bool dug = best_dist_ <= tol;
    // back in the rack: the blade's tip in the cup (the trowel may lean on the cup's wall)
    const Eigen::Vector3d tip = tip_position(end.d);
    const double rack_dist = horizontal_distance(tip, rack_pos_);
    const bool put_back =
        end.held != trowel_ && rack_dist <= put_back_ && tip.z() > cup_floor_z_ && tip.z() < cup_top_z_;
    std::ostringstream out;
    out << "trowel tip lowest z " << format_fixed(min_tip_z_, 3) << " m (soil " << format_fixed(soil_z_, 2) << "), below the soil "
        << fmt_or_never(best_dist_) << " m from the target (tol " << format_fixed(tol, 2) << "); tip ends " << format_fixed(rack_dist, 3)
        << " m from the rack at z " << format_fixed(tip.z(), 3) << (put_back ? " (in the rack)" : " (not in the rack)");
    return {dug && put_back, out.str()};
  }

 private:
  /// The trowel's tip, from the trowel's qpos [m].
  Eigen::Vector3d tip_position(const mjData* d) const {
    return detail::object_site_position(m_, d, objects_[std::size_t(trowel_)], tip_site_);
  }

  const TaskSpec& task_;
  const mjModel* m_;
  const std::vector<detail::FreeObject>& objects_;
  int trowel_, tip_site_;
  double soil_z_;             ///< the soil's surface [m]
  Eigen::Vector3d rack_pos_;  ///< the rack's origin [m]
  double cup_floor_z_;        ///< the tip rests in the cup above this height [m]
  double cup_top_z_;          ///< and below the top of its wall [m]
  double put_back_;           ///< the tip ends within this horizontal distance of the rack [m]
  // per episode
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  int segment_ = -1;        ///< the plan segment that digs
  double best_dist_ = 0.0;  ///< the tip's nearest horizontal pass to the target below the soil [m]
  double min_tip_z_ = 0.0;  ///< the tip's lowest height while digging [m]
};

}  // namespace

std::unique_ptr<Goal> make_dig_and_put_back(const TaskSpec& task, const mjModel* m,
                                            const std::vector<detail::FreeObject>& objects) {
  return std::make_unique<DigAndPutBack>(task, m, objects, Landmarks(task, m, objects));
}

}  // namespace furrow::sim::goals
