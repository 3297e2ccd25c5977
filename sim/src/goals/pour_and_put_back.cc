// Goal pour_and_put_back (irrigation): during the pouring segment the can pours with its rose
// within the position tolerance of the seeds and never off the soil, and the can ends, released,
// upright on its stand.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "goal.h"
#include "measures.h"
#include "furrow/planner/format.h"

namespace furrow::sim::goals {
namespace {

class PourAndPutBack : public Goal {
 public:
  PourAndPutBack(const TaskSpec& task, const mjModel* m, const std::vector<detail::FreeObject>& objects,
                 const Landmarks& scene)
      : task_(task),
        m_(m),
        objects_(objects),
        can_(scene.object("watering_can")),
        spout_site_(scene.site("can_spout_tip")),
        soil_(scene.soil()),
        stand_pos_(scene.body_position("can_stand")),
        stand_top_z_(scene.geom_top_z("can_stand_top")),
        pour_tilt_(task.goal.numbers.at("pour_tilt_rad")),
        put_back_(task.goal.numbers.at("put_back_m")),
        on_stand_(task.goal.numbers.at("on_stand_m")),
        upright_(task.goal.numbers.at("upright_rad")) {}

  void reset(const GoalEpisode& episode) override {
    target_ = episode.target;
    segment_ = segment_index(task_, task_.goal.segments.at("segment"), episode.plan_segments);
    pour_time_ = 0.0;
    min_dist_ = std::numeric_limits<double>::infinity();
    spilled_ = 0.0;
    max_tilt_ = 0.0;
  }

  void observe(const mjData* d, int segment) override {
    if (segment < 0 || segment != segment_) return;
    const detail::FreeObject& can = objects_[std::size_t(can_)];
    const double tilt = tilt_from_vertical(detail::object_orientation(d, can));
    max_tilt_ = std::max(max_tilt_, tilt);
    if (tilt > pour_tilt_) {
      // the water falls from the rose
      const Eigen::Vector3d spout = detail::object_site_position(m_, d, can, spout_site_);
      const double soil_z = soil_.max.z();
      pour_time_ += m_->opt.timestep;
      min_dist_ = std::min(min_dist_, horizontal_distance(spout, target_));
      spilled_ = std::max(spilled_, soil_.violation(Eigen::Vector3d(spout.x(), spout.y(), soil_z)));
    }
  }

  GoalVerdict judge(const GoalEnd& end) const override {
    const double tol = task_.position_tolerance;
    const bool poured = pour_time_ > 0.0 && min_dist_ <= tol && spilled_ == 0.0;
    const detail::FreeObject& can = objects_[std::size_t(can_)];
    const Eigen::Vector3d p = detail::object_position(end.d, can);
    const double stand_dist = horizontal_distance(p, stand_pos_);
    const double can_tilt = tilt_from_vertical(detail::object_orientation(end.d, can));
    const bool put_back = end.held != can_ && stand_dist <= put_back_ &&
                          std::abs(p.z() - stand_top_z_) < on_stand_ && can_tilt < upright_;
    std::ostringstream out;
    out << "poured " << format_fixed(pour_time_, 2) << " s (tilt > " << format_fixed(pour_tilt_, 2) << " rad, max " << format_fixed(max_tilt_, 3)
        << "), the rose passed " << fmt_or_never(min_dist_) << " m from the seeds (tol " << format_fixed(tol, 2) << ")"
        << (spilled_ > 0.0 ? ", and poured up to " + format_fixed(spilled_, 3) + " m off the soil" : std::string())
        << "; can ends " << format_fixed(stand_dist, 3) << " m from the stand at z " << format_fixed(p.z(), 3)
        << (put_back ? " (back)" : " (not back)");
    return {poured && put_back, out.str()};
  }

 private:
  const TaskSpec& task_;
  const mjModel* m_;
  const std::vector<detail::FreeObject>& objects_;
  int can_, spout_site_;
  Box soil_;                   ///< the bed's soil [m]
  Eigen::Vector3d stand_pos_;  ///< the stand's origin [m]
  double stand_top_z_;         ///< the stand's top [m]
  double pour_tilt_;  ///< the can pours while its axis leans more than this from vertical [rad]
  double put_back_;   ///< it ends within this horizontal distance of the stand [m]
  double on_stand_;   ///< with its origin within this height of the stand's top [m]
  double upright_;    ///< and its axis within this angle of vertical [rad]
  // per episode
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  int segment_ = -1;         ///< the plan segment that pours
  double pour_time_ = 0.0;   ///< how long the can poured [s]
  double min_dist_ = 0.0;    ///< the rose's nearest horizontal pass to the seeds while pouring [m]
  double spilled_ = 0.0;     ///< how far outside the soil it poured, at most [m]
  double max_tilt_ = 0.0;    ///< the can's largest tilt during the segment [rad]
};

}  // namespace

std::unique_ptr<Goal> make_pour_and_put_back(const TaskSpec& task, const mjModel* m,
                                             const std::vector<detail::FreeObject>& objects) {
  return std::make_unique<PourAndPutBack>(task, m, objects, Landmarks(task, m, objects));
}

}  // namespace furrow::sim::goals
