#include "furrow/planner/metrics.h"

#include <cmath>
#include <limits>
#include <string>

#include "furrow/planner/error.h"

namespace furrow::metrics {
namespace {

void check_same_shape(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.rows() < 1) {
    throw Error(std::string(what) + ": computed is " + std::to_string(a.rows()) + " x " +
                std::to_string(a.cols()) + ", recorded is " + std::to_string(b.rows()) + " x " +
                std::to_string(b.cols()) + "; expected the same non-empty shape");
  }
}

}  // namespace

double npe(const Eigen::MatrixXd& computed, const Eigen::MatrixXd& recorded) {
  check_same_shape(computed, recorded, "NPE");
  const double displacement = (recorded.row(recorded.rows() - 1) - recorded.row(0)).norm();
  if (!(displacement > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double error_sum = (computed - recorded).rowwise().norm().sum();
  return error_sum / (static_cast<double>(recorded.rows()) * displacement);
}

double hli(const Eigen::MatrixXd& computed, const Eigen::MatrixXd& recorded, double dt) {
  check_same_shape(computed, recorded, "HLI");
  const Eigen::Index n = recorded.rows();
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    const double a_r =
        (recorded.row(i + 1) - 2.0 * recorded.row(i) + recorded.row(i - 1)).norm() / (dt * dt);
    const double a_c =
        (computed.row(i + 1) - 2.0 * computed.row(i) + computed.row(i - 1)).norm() / (dt * dt);
    sum += (a_r - a_c) * (a_r - a_c);
  }
  return std::sqrt(sum / static_cast<double>(n - 2));
}

double dbt(int n_demos_in_database, double mean_recording_time) {
  return n_demos_in_database * mean_recording_time;
}

double success_rate(int n_success, int n_total) {
  if (n_total <= 0) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * n_success / n_total;
}

Eigen::MatrixXd resample(const Eigen::MatrixXd& samples, int n_out) {
  const Eigen::Index n_in = samples.rows();
  if (n_in < 1 || n_out < 1) throw Error("resample: empty input or output");
  Eigen::MatrixXd out(n_out, samples.cols());
  for (int k = 0; k < n_out; ++k) {
    const double s = (n_out == 1) ? 0.0 : static_cast<double>(k) * (n_in - 1) / (n_out - 1);
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(s), n_in - 1);
    const Eigen::Index j = std::min<Eigen::Index>(i + 1, n_in - 1);
    const double a = s - static_cast<double>(i);
    out.row(k) = (1.0 - a) * samples.row(i) + a * samples.row(j);
  }
  return out;
}

}  // namespace furrow::metrics
