// What every method shares: the grid's database selection, labels, the projection weight. The
// methods themselves are in methods/, listed by methods/registry.cc.
#include "furrow/planner/generalize.h"

#include <limits>

#include "furrow/planner/error.h"

namespace furrow::generalize {

double projection_weight(const Eigen::VectorXd& t0, const Eigen::VectorXd& t2,
                         const Eigen::VectorXd& target) {
  const Eigen::VectorXd axis = t2 - t0;
  const double length2 = axis.squaredNorm();
  if (length2 <= 0.0) return 0.0;
  return (target - t0).dot(axis) / length2;
}

std::vector<int> farthest_point_targets(const Grid& grid, int k) {
  std::vector<int> chosen{grid.middle};
  std::vector<double> nearest(static_cast<size_t>(grid.size()), std::numeric_limits<double>::infinity());
  while (static_cast<int>(chosen.size()) < k) {
    const Eigen::VectorXd& last = grid.targets[static_cast<size_t>(chosen.back())];
    int best = -1;
    for (int id = 0; id < grid.size(); ++id) {
      double& d = nearest[static_cast<size_t>(id)];
      d = std::min(d, (grid.targets[static_cast<size_t>(id)] - last).norm());
      if (d > 0.0 && (best < 0 || d > nearest[static_cast<size_t>(best)] + 1e-12)) best = id;
    }
    if (best < 0) break;
    chosen.push_back(best);
  }
  return chosen;
}

void Method::check_db_size(int db_size, int) const {
  if (db_size != 0) throw Error(id() + ": takes no db_size, got " + std::to_string(db_size));
}

std::string Method::label(int db_size) const {
  return takes_db_size() ? id() + "/" + std::to_string(db_size) : id();
}

}  // namespace furrow::generalize
