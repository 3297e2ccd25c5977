// conventional-db: the paper's database of demonstrations (Sec. IV.B, ref. [27]): the nearest
// demonstration, retargeted as conventional-1.
#include "common.h"

#include <cmath>

#include "furrow/planner/error.h"
#include "furrow/planner/quaternion.h"

namespace furrow::generalize {
namespace {

using namespace detail;

/// Look-up rule (the exact rule of the paper's ref. [27] is unverified): the example whose
/// target is nearest to the query target in Euclidean distance; ties go to the lowest index.
class ConventionalDb : public Method {
 public:
  std::string id() const override { return "conventional-db"; }
  dmp::Formulation formulation() const override { return dmp::Formulation::kIjspeert; }
  int examples_required() const override { return 0; }
  bool takes_db_size() const override { return true; }
  int default_db_size() const override { return 9; }
  void check_db_size(int db_size, int n_targets) const override { check_db_size_in(*this, db_size, 1, n_targets); }
  /// Farthest-point sampling from the middle target (session 1 sweeps db_size 1..25).
  std::vector<int> demos(const Grid& grid, int db_size) const override { return farthest_point_targets(grid, db_size); }
  Generalization generalize(const std::vector<Example>& examples,
                            const Query& query) const override {
    check_inputs(*this, examples, query);
    return retarget(examples, nearest(examples, query.target), query);
  }
  std::vector<std::pair<int, double>> blend(const std::vector<Example>& examples,
                                            const Eigen::VectorXd& target) const override {
    return {{nearest(examples, target), 1.0}};
  }

 private:
  static int nearest(const std::vector<Example>& examples, const Eigen::VectorXd& target) {
    int best = 0;
    for (int i = 1; i < static_cast<int>(examples.size()); ++i) {
      if ((examples[i].target - target).squaredNorm() < (examples[best].target - target).squaredNorm()) best = i;
    }
    return best;
  }
};

}  // namespace

std::unique_ptr<Method> conventional_db() { return std::make_unique<ConventionalDb>(); }

}  // namespace furrow::generalize
