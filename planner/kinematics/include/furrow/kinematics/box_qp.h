#pragma once
/// \file box_qp.h
/// Small dense box-constrained quadratic programs, the inner solver of the IK step.
///
///   minimize_x  0.5 x^T H x + g^T x   subject to  lower <= x <= upper  (elementwise)
///
/// with H symmetric positive definite. Projected Newton method with an Armijo line search
/// along the projection arc (Bertsekas, "Projected Newton methods for optimization problems
/// with simple constraints", SIAM J. Control Optim. 20(2), 1982), in the form used by
/// MuJoCo's mju_boxQP and by Tassa, Mansard & Todorov, "Control-limited differential dynamic
/// programming", ICRA 2014, Alg. 3. Each iteration fixes the variables that sit at a bound
/// with the gradient pushing outward, takes the Newton step on the others and projects.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace furrow::kinematics {

/// Preallocated scratch for solve_box_qp, sized for n variables (allocates once).
struct BoxQpWorkspace {
  explicit BoxQpWorkspace(int n = 0);
  void resize(int n);
  Eigen::MatrixXd h_free;                 ///< reduced Hessian (n x n)
  Eigen::LLT<Eigen::MatrixXd> llt;        ///< its factorization (n x n)
  Eigen::VectorXd grad, step, trial, hx;  ///< (n) each
  Eigen::Matrix<bool, -1, 1> clamped;     ///< (n) variables held at a bound
};

/// Result of solve_box_qp.
struct BoxQpResult {
  bool converged = false;  ///< projected gradient below tolerance
  int iterations = 0;      ///< Newton iterations used
};

/// Solves the box QP above. H: (n x n) SPD; g, lower, upper: (n), lower <= upper (entries may
/// be -inf/+inf); x: (n) in: initial guess (projected onto the box), out: solution, always
/// inside the box. Units are the caller's (the IK step uses [rad]/[m]). No allocation when
/// `ws` was sized for n. `tolerance` bounds the infinity norm of the projected gradient.
BoxQpResult solve_box_qp(const Eigen::Ref<const Eigen::MatrixXd>& h,
                         const Eigen::Ref<const Eigen::VectorXd>& g,
                         const Eigen::Ref<const Eigen::VectorXd>& lower,
                         const Eigen::Ref<const Eigen::VectorXd>& upper,
                         Eigen::Ref<Eigen::VectorXd> x, BoxQpWorkspace& ws, int max_iterations = 50,
                         double tolerance = 1e-12);

}  // namespace furrow::kinematics
