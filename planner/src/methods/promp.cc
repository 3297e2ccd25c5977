// promp: ProMP conditioning on the goal. Source: A. Paraschos, C. Daniel, J. Peters, G. Neumann,
// "Probabilistic Movement Primitives", NIPS 2013 (conditioning a Gaussian over the primitive's
// parameters on an observation; here the observation is the task target, not a via-point).
//
// Each example is a sample of z = [theta; t], theta stacking what the DMP carries that depends
// on the target: relative weights (row-major), tau, and with orientation its weights, e0 and the
// rotation vectors of q0 and qg from example 0's (as interp-n). With the sample mean (mu_theta,
// mu_t) and the unbiased sample covariance (1/(N-1)) of z, the Gaussian conditioned on the
// observed target t is
//   E[theta | t] = mu_theta + Sigma_theta_t (Sigma_tt + sigma_t^2 I)^-1 (t - mu_t).
// Since Sigma_theta_t = sum_i (theta_i - mu_theta)(t_i - mu_t)^T / (N-1) and sum_i (t_i - mu_t)
// = 0, this is sum_i w_i(t) theta_i with
//   w_i(t) = 1/N + (t_i - mu_t)^T (Sigma_tt + sigma_t^2 I)^-1 (t - mu_t) / (N-1),
// weights that sum to 1; generalize() and blend() both use them. As sigma_t -> 0 this is the
// least-squares affine regression of theta on t (ridge-regularised by sigma_t^2 (N-1)).
#include "common.h"

#include <Eigen/Cholesky>

#include "furrow/planner/error.h"

namespace furrow::generalize {
namespace {

using namespace detail;

/// Observation noise of a demonstrated target [m]: the demonstrator's repeatability, ~3 mm SD
/// (the figure behind kSameGoalTol). It also makes Sigma_tt + sigma_t^2 I invertible where the
/// targets are coplanar or collinear (Sigma_tt singular): along a direction with no spread the
/// weights then ignore the query's offset, since no example's t_i - mu_t has a component there.
constexpr double kTargetNoise = 0.003;

class ProMp final : public WeightedDatabase {
 public:
  std::string id() const override { return "promp"; }

 protected:
  std::string rule() const override { return "conditioned"; }
  /// w_i(t) of the file comment.
  Eigen::VectorXd weights(const std::vector<Example>& examples, const Eigen::VectorXd& target) const override {
    const Eigen::Index n = static_cast<Eigen::Index>(examples.size());
    Eigen::MatrixXd d(target.size(), n);  // t_i - mu_t, by column
    for (Eigen::Index i = 0; i < n; ++i) {
      d.col(i) = examples[i].target;
    }
    const Eigen::VectorXd mu = d.rowwise().mean();
    d.colwise() -= mu;
    const double dof = static_cast<double>(n - 1);
    Eigen::MatrixXd s_tt = d * d.transpose() / dof;
    s_tt.diagonal().array() += kTargetNoise * kTargetNoise;
    const Eigen::VectorXd a = s_tt.llt().solve(target - mu);
    return (d.transpose() * a / dof).array() + 1.0 / static_cast<double>(n);
  }
};

}  // namespace

std::unique_ptr<Method> promp() { return std::make_unique<ProMp>(); }

}  // namespace furrow::generalize
