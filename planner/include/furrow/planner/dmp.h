#pragma once
/// \file dmp.h
/// Discrete Dynamic Movement Primitives: several DoFs sharing one phase, optionally with a
/// unit-quaternion orientation DMP (Ude et al. 2014) on the same phase.
///
/// Transformation system, paper Eq. (1), written as in Ijspeert et al. 2013 Eq. (2.1):
///   tau * zd = alpha_y (beta_y (g - y) - z) + u(x),    tau * yd = z.
/// Notation mismatch: the paper writes tau*ydd = alpha_y(beta_y(g - y) - yd) + f; furrow scales
/// the velocity as z = tau*yd (Ijspeert 2013), so that changing tau only stretches time. The
/// fitting target, Eq. (5), is therefore f_t = tau^2 ydd - alpha_y (beta_y (g - y) - tau yd).
///
/// The input u(x) depends on the formulation, with F(x) = sum_i Psi_i(x) w_i / sum_i Psi_i(x):
///   - kIjspeert   (Eqs. 2 and 6): u = F(x) x (g - y0); fit with epsilon = x (g - y0)_demo.
///   - kRelative   (paper Sec. III.D): the motion y - y0 relative to the start, u = F(x) x; fit
///                 with epsilon = x. No (g - y0) factor, so the weights are translation-invariant
///                 and the rollout is linear in (weights, g - y0): the property Eq. (8) needs.
///   - kPastor2009 (Hoffmann et al. 2009, Pastor et al. 2009):
///                 tau vd = K (g - y) - D v - K (g - y0) x + K F(x) x, K = alpha_y beta_y,
///                 D = alpha_y; u = K x (F(x) - (g - y0)); fit with epsilon = x on
///                 f_t = (tau^2 ydd + D tau yd) / K - (g - y) + (g - y0) x.
/// Weights (FitMethod) come either from per-kernel locally weighted regression, Eq. (6):
/// w_i = sum_t Psi_i eps f_t / sum_t Psi_i eps^2 over the demo samples (kLwr), or from one global
/// ridge least-squares problem over all kernels at once (kLeastSquares, as dmpbbo does):
///   min_w sum_t (f_t - eps_t F(x_t))^2 + lambda |w|^2,  i.e.  (Phi^T Phi + lambda I) w = Phi^T f,
/// Phi(t, i) = x_t Psi_i(x_t) / sum_j Psi_j(x_t), with lambda = kRidge * trace(Phi^T Phi) / N,
/// on kernels that cross at kLeastSquaresCrossing instead of half height (basis.h).
/// Both use the same targets f_t; kIjspeert divides the weights by (g - y0) afterwards. The
/// K x K factorisation (a Cholesky LL^T) is shared by every DoF, orientation included.
/// Activations below exp(-kNegligibleExponent) count as 0 in both (far below rounding).
///
/// Orientation (Ude et al. 2014, Eqs. 16-17): tau * etad = alpha_y (beta_y e_o - eta) + F_o(x) x,
/// tau * qd = 1/2 eta * q, with eta = tau * omega (world frame) and e_o = 2 log(qg * conj(q)).
/// The forcing term is unscaled (epsilon = x) in every formulation, as in Ude 2014 and
/// movement_primitives. e_o is unwrapped past pi (quat::nearest_branch): along the demo from its
/// end (where it is 0) backwards, and in a rollout from the branch of the demo's initial e_o
/// (orientation_e0) onwards, so a demo that turns more than half a turn is reproduced instead
/// of being taken the short way round.
///
/// Integration scheme (the same for every method):
///   - the phase is exact: x(t) = exp(-alpha_x t / tau);
///   - positions use the exact discretisation of the linear transformation system with the
///     input u held first-order (linear) between samples: s_{k+1} = Phi s_k + Gamma0 u_k +
///     Gamma1 (u_{k+1} - u_k), s = (y - g, z). It is exact when f = 0 (the closed-form
///     critically damped response) and second-order accurate otherwise;
///   - orientation uses semi-implicit Euler on the quaternion exponential map, with sub-steps of
///     at most kMaxOrientationSubstep, so q stays a unit quaternion by construction.
/// The step is the rollout's dt (default: the demo's sample period).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "furrow/planner/basis.h"
#include "furrow/planner/error.h"
#include "furrow/planner/trajectory.h"

namespace furrow::dmp {

/// How the forcing term scales with the movement (see the file comment).
enum class Formulation { kIjspeert, kRelative, kPastor2009 };

/// "ijspeert", "relative" or "pastor2009".
const char* to_string(Formulation formulation);
/// Inverse of to_string; throws furrow::Error naming the bad value and the valid ones.
Formulation parse_formulation(const std::string& name);

/// How fit() solves for the forcing-term weights (see the file comment).
enum class FitMethod { kLwr, kLeastSquares };

/// "lwr" or "ls".
const char* to_string(FitMethod method);
/// Inverse of to_string; throws furrow::Error naming the bad value and the valid ones.
FitMethod parse_fit_method(const std::string& name);

/// Ridge of the least-squares fit, relative to the mean diagonal of Phi^T Phi [-]. Small enough
/// that its bias (about kRidge x the condition number, relative) stays far below the
/// finite-difference error of the targets, large enough to keep Phi^T Phi + lambda I positive
/// definite in floating point (kernels the demo barely excites at x ~ x_end) and the weights
/// bounded. Unit-free: the trace scales with the basis, not with the DoF's units.
inline constexpr double kRidge = 1e-10;
/// Height at which neighbouring kernels cross in a kLeastSquares fit [-]: dmpbbo's default for
/// its least-squares RBFN (intersection_height 0.7; its LWR uses 0.5, as kLwr does here). A
/// global solve uses the overlap that per-kernel regression would blur: on the 1 s min-jerk
/// demo at 1 kHz, 3 DoF x 10 kernels reproduce to 5.6e-3 at 0.5 and 2.7e-3 at 0.7.
inline constexpr double kLeastSquaresCrossing = 0.7;
/// A kernel activation exp(-e) with exponent e above this counts as 0 [-]: exp(-50) ~ 2e-22 is
/// 1e-6 of the rounding of the largest activation at any phase (>= the crossing height, 1/2 or more),
/// and skipping those kernels spares the exponentials and keeps subnormals out of the sums.
inline constexpr double kNegligibleExponent = 50.0;

/// Largest orientation integration sub-step [s].
inline constexpr double kMaxOrientationSubstep = 1e-3;
/// |g - y0| below this makes a DoF degenerate under kIjspeert (Eq. 2 undefined) [DoF units].
inline constexpr double kDegenerateAmplitude = 1e-9;

/// Thrown when a kIjspeert fit meets a DoF with g == y0 (Eq. 2 undefined).
class DegenerateDofError : public Error {
 public:
  DegenerateDofError(const std::string& what, std::string dof) : Error(what), dof_(std::move(dof)) {}
  const std::string& dof() const { return dof_; }

 private:
  std::string dof_;
};

/// Fit settings. Defaults follow DESIGN.md.
struct DmpConfig {
  Formulation formulation = Formulation::kIjspeert;
  int n_basis = 50;               ///< kernels per DoF [-]
  double alpha_y = 25.0;          ///< spring-damper gain [-]
  double beta_y = 25.0 / 4.0;     ///< critically damped [-]
  double x_end = 0.01;            ///< phase at t = tau [-]
  FitMethod fit = FitMethod::kLwr; ///< how the forcing-term weights are solved
};

/// Immutable DMP parameters: the learned model plus the start, goal and duration it rolls out
/// with. Generalisation methods copy a fitted model and change y0, g, tau (or the weights).
struct DmpParams {
  Formulation formulation = Formulation::kIjspeert;
  double alpha_y = 25.0;       ///< [-]
  double beta_y = 6.25;        ///< [-]
  double alpha_x = 4.605170;   ///< phase decay, x(tau) = exp(-alpha_x) [-]
  double tau = 1.0;            ///< movement duration [s]
  double dt = 0.01;            ///< sample period of the fitted demo, the default rollout step [s]
  Basis basis;                 ///< shared by every DoF

  std::vector<std::string> dof_names;  ///< position-like DoFs (n_dofs)
  Eigen::VectorXd y0;                  ///< start (n_dofs)
  Eigen::VectorXd g;                   ///< goal (n_dofs)
  Eigen::MatrixXd weights;             ///< forcing-term weights (n_dofs x n_basis)

  /// Column of the qw,qx,qy,qz block in the demo's column order, or -1 without orientation.
  int orientation_column = -1;
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();  ///< start orientation
  Eigen::Quaterniond qg = Eigen::Quaterniond::Identity();  ///< goal orientation
  Eigen::MatrixXd orientation_weights;  ///< (3 x n_basis), empty without orientation
  /// e_o at the start of the fitted demo, on its unwrapped branch (3) [rad]
  Eigen::Vector3d orientation_e0 = Eigen::Vector3d::Zero();

  int n_dofs() const { return static_cast<int>(dof_names.size()); }
  bool has_orientation() const { return orientation_column >= 0; }
  /// Column names in the demo's order: position DoFs with qw,qx,qy,qz at orientation_column.
  std::vector<std::string> column_names() const;
  /// Throws furrow::Error naming the first inconsistent field (sizes, non-finite values, tau).
  void validate() const;
};

/// Every field of `params`, as raw bytes: equal bytes roll out identically, so the bytes can key
/// a memo of rollouts. A field added to DmpParams must be added here (dmp_test checks each one).
std::string to_bytes(const DmpParams& params);

/// Fit a DMP to a demonstration (Eqs. 5-6). y0, g and tau are the demo's first sample, last
/// sample and duration. Velocities and accelerations come from second-order finite differences.
/// Throws furrow::Error for fewer than 10 samples or non-finite values, and DegenerateDofError
/// for a kIjspeert DoF whose start equals its goal.
///
/// Scratch: a thread_local workspace inside dmp.cc that only grows. The API stays fit(demo,
/// config); fits on different threads never share scratch (thread-safe without locks); a
/// steady-state fit (sizes no larger than an earlier fit on the same thread) allocates nothing
/// but its result, and the overload below that refits into an existing DmpParams allocates
/// nothing at all. Cost: each thread that fitted keeps its largest scratch, about
/// (2 n_basis + 3 n_dofs + 6) x n_samples doubles (1.6 MB for 50 DoF x 60 kernels x 1001
/// samples), until it exits.
DmpParams fit(const Trajectory& demo, const DmpConfig& config);
/// fit() into `out`, reusing its storage: allocates nothing when `out` already holds a fit of a
/// demo with the same columns and config, and the workspace is warm (see above).
void fit(const Trajectory& demo, const DmpConfig& config, DmpParams& out);

/// The weight solve of fit() on its own: weights (f.cols() x basis.size()) of the forcing term
/// F(x) x for targets `f_target` (n_samples x n_dofs) at phases `x` (n_samples), epsilon = x,
/// with `ridge` in place of kRidge for kLeastSquares (0: plain least squares). Throws
/// furrow::Error if the least-squares normal matrix is not positive definite.
Eigen::MatrixXd forcing_weights(const Basis& basis, const Eigen::VectorXd& x,
                                const Eigen::MatrixXd& f_target, FitMethod method,
                                double ridge = kRidge);

/// Per-rollout mutable state and preallocated scratch. Build once per (params, dt); step() does
/// not allocate.
/// State is stored as (y, z) with z = tau*yd; the paper writes the system in (y, yd).
class DmpState {
 public:
  DmpState(const DmpParams& params, double dt);
  /// Back to t = 0 at (y0, q0) at rest.
  void reset(const DmpParams& params);

  double dt = 0.0;          ///< step [s]
  double t = 0.0;           ///< time since start [s]
  double x = 1.0;           ///< phase [-]
  Eigen::VectorXd y;        ///< position (n_dofs)
  Eigen::VectorXd z;        ///< scaled velocity tau*yd (n_dofs)
  Eigen::VectorXd ydd;      ///< acceleration at t (n_dofs) [units/s^2]
  Eigen::Quaterniond q;     ///< orientation
  Eigen::Vector3d eta;      ///< scaled angular velocity tau*omega (world frame) [rad]
  Eigen::Vector3d e_o;      ///< orientation error 2 log(qg * conj(q)), unwrapped [rad]

  // integrator coefficients and scratch (not part of the physical state)
  Eigen::Matrix2d phi;      ///< exp(A dt)
  Eigen::Vector2d gamma0;   ///< zero-order input response
  Eigen::Vector2d gamma1;   ///< first-order input response
  double phase_decay = 1.0; ///< x(t + dt) / x(t)
  Eigen::VectorXd u;        ///< position input at t (n_dofs)
  Eigen::VectorXd u_next;   ///< position input at t + dt (n_dofs)
  Eigen::Vector3d u_o;      ///< orientation input at t (3)
  Eigen::Vector3d u_o_next; ///< orientation input at t + dt (3)
  Eigen::VectorXd psi;      ///< kernel activations (n_basis)
};

/// Outcome of one integration step.
enum class StepStatus { kOk = 0, kNonFinite = -1 };

/// Advance `state` by state.dt. Never throws, never allocates.
StepStatus step(const DmpParams& params, DmpState& state);

/// Roll out from t = 0 to `duration` (default: tau) at step dt (> 0) [s]. Columns follow
/// params.column_names(). Throws furrow::Error for invalid params, dt or duration, or when the
/// integration produces a non-finite value.
Trajectory rollout(const DmpParams& params, double dt, double duration = -1.0);

}  // namespace furrow::dmp
