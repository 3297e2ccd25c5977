#include "furrow/planner/basis.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "furrow/planner/error.h"

namespace furrow::dmp {

double alpha_x_for(double x_end) {
  if (!(x_end > 0.0 && x_end < 1.0)) {
    throw Error("phase end value x_end " + std::to_string(x_end) + " must lie in (0, 1)");
  }
  return -std::log(x_end);
}

Basis Basis::equally_spaced_in_time(int n_basis, double alpha_x, double crossing) {
  Basis basis;
  basis.set_equally_spaced_in_time(n_basis, alpha_x, crossing);
  return basis;
}

void Basis::set_equally_spaced_in_time(int n_basis, double alpha_x, double crossing) {
  if (n_basis < 2) {
    throw Error("number of kernels " + std::to_string(n_basis) + " must be >= 2");
  }
  if (!(crossing > 0.0 && crossing < 1.0)) {
    throw Error("kernel crossing height " + std::to_string(crossing) + " must lie in (0, 1)");
  }
  centers.resize(n_basis);
  widths.resize(n_basis);
  for (int i = 0; i < n_basis; ++i) {
    centers(i) = std::exp(-alpha_x * i / static_cast<double>(n_basis - 1));
  }
  // neighbours cross at `crossing`: exp(-(d/2)^2 / (2 sigma^2)) = crossing
  const double spacing_per_width = 2.0 * std::sqrt(2.0 * std::log(1.0 / crossing));
  for (int i = 0; i < n_basis; ++i) {
    const int j = (i + 1 < n_basis) ? i : i - 1;
    widths(i) = std::abs(centers(j + 1) - centers(j)) / spacing_per_width;
  }
}

double Basis::value(int i, double x) const {
  const double d = x - centers(i);
  return std::exp(-d * d / (2.0 * widths(i) * widths(i)));
}

void Basis::activations(double x, Eigen::Ref<Eigen::VectorXd> psi) const {
  // exponents, then shift by the largest so the biggest activation is exactly 1
  double largest = -INFINITY;
  for (int i = 0; i < size(); ++i) {
    const double d = x - centers(i);
    psi(i) = -d * d / (2.0 * widths(i) * widths(i));
    largest = std::max(largest, psi(i));
  }
  for (int i = 0; i < size(); ++i) psi(i) = std::exp(psi(i) - largest);
}

}  // namespace furrow::dmp
