#pragma once
/// \file basis.h
/// Canonical system and Gaussian kernels of a discrete DMP (paper Eqs. 3-4).
///
/// Canonical system, Eq. (4): tau * xd = -alpha_x * x, x(0) = 1, solved in closed form,
///   x(t) = exp(-alpha_x * t / tau),
/// with alpha_x = -ln(x_end) so that x(tau) = x_end (default 0.01, as in DESIGN.md).
///
/// Kernels, Eq. (3): Psi_i(x) = exp(-(x - c_i)^2 / (2 sigma_i^2)), i = 0..N-1.
/// Centres are equally spaced in *time* over [0, tau]: c_i = exp(-alpha_x * i / (N - 1)).
/// Widths come from the spacing: neighbouring kernels cross at height h of their peak,
///   sigma_i = |c_{i+1} - c_i| / (2 sqrt(2 ln(1/h))),
/// the last kernel reusing the previous spacing. h = 1/2 (kHalfHeight) by default; the global
/// least-squares fit uses wider kernels (dmp::kLeastSquaresCrossing).

#include <Eigen/Core>

namespace furrow::dmp {

/// Neighbouring kernels cross at half their height (the default crossing) [-].
inline constexpr double kHalfHeight = 0.5;

/// Phase decay rate for a phase that falls to `x_end` at t = tau [-].
double alpha_x_for(double x_end);

/// Fixed Gaussian basis in phase space. Immutable once built.
struct Basis {
  Eigen::VectorXd centers;  ///< kernel centres c_i in phase (n_basis) [-]
  Eigen::VectorXd widths;   ///< kernel widths sigma_i in phase (n_basis) [-]

  /// N kernels equally spaced in time for phase rate alpha_x, neighbours crossing at height
  /// `crossing` in (0, 1). Throws furrow::Error if n < 2 or the crossing is out of range.
  static Basis equally_spaced_in_time(int n_basis, double alpha_x, double crossing = kHalfHeight);
  /// The same, in place: allocates nothing when the basis already has n_basis kernels.
  void set_equally_spaced_in_time(int n_basis, double alpha_x, double crossing = kHalfHeight);

  int size() const { return static_cast<int>(centers.size()); }

  /// Activation Psi_i(x) of kernel i at phase x, Eq. (3), unscaled [-].
  double value(int i, double x) const;

  /// Kernel activations at phase x, scaled by a common positive factor so that the largest is 1
  /// (the normalised forcing term sum(Psi w) / sum(Psi) is invariant to that factor, and the
  /// scaling keeps it finite far from every centre). `psi` must have size() entries.
  /// Does not allocate.
  void activations(double x, Eigen::Ref<Eigen::VectorXd> psi) const;
};

}  // namespace furrow::dmp
