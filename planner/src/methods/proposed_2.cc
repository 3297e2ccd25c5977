// proposed-2: the paper's method (Sec. III.B, Eq. 8): relative DMP weights interpolated
// between two demonstrations at the boundary targets.
#include "common.h"

#include <cmath>

#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/planner/quaternion.h"

namespace furrow::generalize {
namespace {

using namespace detail;

class Proposed2 : public Method {
 public:
  std::string id() const override { return "proposed-2"; }
  dmp::Formulation formulation() const override { return dmp::Formulation::kRelative; }
  int examples_required() const override { return 2; }
  std::vector<int> demos(const Grid& grid, int) const override { return {grid.boundary[0], grid.boundary[1]}; }
  Generalization generalize(const std::vector<Example>& examples,
                            const Query& query) const override {
    check_inputs(*this, examples, query);
    const dmp::DmpParams& a = examples[0].dmp;
    const dmp::DmpParams& b = examples[1].dmp;
    const double lambda = projection_weight(examples[0].target, examples[1].target, query.target);
    const bool same_targets = (examples[1].target - examples[0].target).norm() < kEqualGoalTol;

    Generalization out;
    out.examples_used = {0, 1};
    out.dmp = a;
    dmp::DmpParams& p = out.dmp;
    bool outside = lambda < -kRangeTol || lambda > 1.0 + kRangeTol;
    // Eq. (8), per DoF with its own goal coordinate
    for (int d = 0; d < p.n_dofs(); ++d) {
      const double span = b.g(d) - a.g(d);
      double lambda_d = lambda;
      if (std::abs(span) > kSameGoalTol) {
        lambda_d = (query.g(d) - a.g(d)) / span;
        outside = outside || lambda_d < -kRangeTol || lambda_d > 1.0 + kRangeTol;
      } else {
        (same_targets ? out.warnings : out.notes).push_back(
            "DoF '" + p.dof_names[d] + "': both demonstrations end at " + format_sig(a.g(d), 6) +
            (std::abs(span) > 0.0 ? " (within " + format_sig(std::abs(span), 6) + ")" : std::string()) +
            (same_targets ? ", and their targets coincide: using the first demonstration's weights"
                          : ": interpolating its weights with the target's projection weight " +
                                format_sig(lambda, 6)));
      }
      p.weights.row(d) = a.weights.row(d) + lambda_d * (b.weights.row(d) - a.weights.row(d));
    }
    // tau and orientation: the projection weight
    p.tau = a.tau + lambda * (b.tau - a.tau);
    if (p.has_orientation()) {
      p.orientation_weights = a.orientation_weights +
                              lambda * (b.orientation_weights - a.orientation_weights);
      p.orientation_e0 = a.orientation_e0 + lambda * (b.orientation_e0 - a.orientation_e0);
      p.q0 = query.q0 ? *query.q0 : interpolate(a.q0, b.q0, lambda);
      p.qg = query.qg ? *query.qg : interpolate(a.qg, b.qg, lambda);
    }
    p.y0 = query.y0;
    p.g = query.g;
    if (!(p.tau > 0.0)) {
      throw Error(id() + ": interpolated tau " + format_sig(p.tau, 6) + " s is not positive (lambda " +
                  format_sig(lambda, 6) + ")");
    }
    out.extrapolated = outside;
    if (outside) out.warnings.push_back("target outside the demonstrated range: extrapolating");
    return out;
  }
  std::vector<std::pair<int, double>> blend(const std::vector<Example>& examples,
                                            const Eigen::VectorXd& target) const override {
    const double lambda = projection_weight(examples[0].target, examples[1].target, target);
    return {{0, 1.0 - lambda}, {1, lambda}};
  }
};

}  // namespace

std::unique_ptr<Method> proposed_2() { return std::make_unique<Proposed2>(); }

}  // namespace furrow::generalize
