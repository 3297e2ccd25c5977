// contextual-dmp: the DMP's parameters regressed on the task target over the database by
// Gaussian-process regression. Sources: F. Stulp, G. Raiola, A. Hoarau, S. Ivaldi, O. Sigaud,
// "Learning compact parameterized skills with a single regression", Humanoids 2013 (its
// "two-step" contextual DMP, the one implemented here: one DMP per demo, then a regression of its
// parameters on the task parameters; dmpbbo's DmpContextualTwoStep with GPR); A. Ude, A. Gams,
// T. Asfour, J. Morimoto, "Task-specific generalization of discrete and periodic dynamic
// movement primitives", IEEE T-RO 26(5), 2010 (a database of DMPs labelled with query points,
// the parameters for a new query by regression over it, GPR among the regressors).
//
// theta is what the DMP carries that depends on the target, as in promp: relative weights, tau,
// and with orientation its weights, e0 and the rotation vectors of q0 and qg from example 0's.
// One GP over the target, shared by every component of theta: squared-exponential kernel
// k(a, b) = exp(-|a - b|^2 / (2 l^2)) (unit signal variance), noise variance s^2 relative to it,
// and a constant mean m = the examples' mean theta. Its posterior mean,
//   theta(t) = m + k(t)^T (K + s^2 I)^-1 (theta_i - m)_i = sum_i w_i(t) theta_i,
//   w(t) = alpha + (1 - sum_j alpha_j) / N,   alpha = (K + s^2 I)^-1 k(t),
// is a blend whose weights sum to 1; generalize() and blend() both use them. Far from every
// demo k(t) -> 0 and w_i -> 1/N: the database mean. At a demo's target it reproduces that demo
// up to s^2 / (lambda_min(K) + s^2) of the parameters' spread.
#include "common.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "furrow/planner/error.h"
#include "furrow/planner/format.h"

namespace furrow::generalize {
namespace {

using namespace detail;

/// Noise variance of the GP relative to its signal variance [-]: numerical jitter only. Each
/// example's parameters are fitted exactly to its demo, so the GP interpolates them (as interp-n
/// does); 1e-6 keeps K + s^2 I positive definite when targets nearly coincide (its condition
/// number stays below N / 1e-6 = 2.5e7 on a 25-target grid, leaving ~8 significant digits) and
/// costs ~1e-6 / lambda_min(K) of the spread at the demos (lambda_min(K) = 0.043 on a 3 x 3
/// grid at l = its spacing: ~2e-5).
constexpr double kNugget = 1e-6;
/// Median nearest-neighbour distances below this mean the targets coincide [m]: no length
/// scale can be read from them (same tolerance as interp-n's grid lines).
constexpr double kCoincidentTol = 1e-6;

class ContextualDmp final : public WeightedDatabase {
 public:
  std::string id() const override { return "contextual-dmp"; }

 protected:
  std::string rule() const override { return "regressed"; }
  /// The kernel's length scale l [m]: the median distance from an example's target to its
  /// nearest other one (the upper median for an even count), i.e. the database's spacing (a grid's
  /// step). Neighbouring demos then correlate by exp(-1/2) = 0.61: a shorter l sags to the mean
  /// between demos, a longer one makes K near-singular and the fit a global low-order surface.
  double length_scale(const std::vector<Example>& examples) const {
    std::vector<double> nearest;
    for (const Example& a : examples) {
      double d = std::numeric_limits<double>::infinity();
      for (const Example& b : examples) {
        if (&a != &b) d = std::min(d, (a.target - b.target).norm());
      }
      nearest.push_back(d);
    }
    std::sort(nearest.begin(), nearest.end());
    const double l = nearest[nearest.size() / 2];
    if (!(l > kCoincidentTol)) {
      throw Error(id() + ": the demonstrations' targets coincide (median nearest-neighbour distance " + format_sig(l, 6) + " m)");
    }
    return l;
  }

  /// w(t) of the file comment.
  Eigen::VectorXd weights(const std::vector<Example>& examples, const Eigen::VectorXd& target) const override {
    const Eigen::Index n = static_cast<Eigen::Index>(examples.size());
    const double l = length_scale(examples);
    const auto kernel = [l](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      return std::exp(-(a - b).squaredNorm() / (2.0 * l * l));
    };
    Eigen::MatrixXd k_nn(n, n);
    Eigen::VectorXd k_t(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) k_nn(i, j) = kernel(examples[i].target, examples[j].target);
      k_t(i) = kernel(examples[i].target, target);
    }
    k_nn.diagonal().array() += kNugget;
    const Eigen::VectorXd alpha = k_nn.llt().solve(k_t);
    return alpha.array() + (1.0 - alpha.sum()) / static_cast<double>(n);
  }
};

}  // namespace

std::unique_ptr<Method> contextual_dmp() { return std::make_unique<ContextualDmp>(); }

}  // namespace furrow::generalize
