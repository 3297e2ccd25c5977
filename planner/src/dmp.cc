#include "furrow/planner/dmp.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "furrow/planner/format.h"
#include "furrow/planner/quaternion.h"

namespace furrow::dmp {
namespace {

constexpr int kMinSamples = 10;

/// First and second derivatives of uniformly sampled y, second-order accurate everywhere
/// (central differences inside, one-sided three/four-point stencils at the ends). yd and ydd
/// have y's size.
void derivatives(const Eigen::Ref<const Eigen::VectorXd>& y, double dt, Eigen::Ref<Eigen::VectorXd> yd,
                 Eigen::Ref<Eigen::VectorXd> ydd) {
  const Eigen::Index n = y.size();
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    yd(k) = (y(k + 1) - y(k - 1)) / (2.0 * dt);
    ydd(k) = (y(k + 1) - 2.0 * y(k) + y(k - 1)) / (dt * dt);
  }
  yd(0) = (-3.0 * y(0) + 4.0 * y(1) - y(2)) / (2.0 * dt);
  yd(n - 1) = (3.0 * y(n - 1) - 4.0 * y(n - 2) + y(n - 3)) / (2.0 * dt);
  ydd(0) = (2.0 * y(0) - 5.0 * y(1) + 4.0 * y(2) - y(3)) / (dt * dt);
  ydd(n - 1) = (2.0 * y(n - 1) - 5.0 * y(n - 2) + 4.0 * y(n - 3) - y(n - 4)) / (dt * dt);
}

using MatrixMap = Eigen::Map<Eigen::MatrixXd>;

/// Scratch of fit(): buffers that only grow, viewed as matrices of the current size, so that a
/// fit no larger than an earlier one on the same thread allocates nothing. Every product is a
/// hand-written loop over the active kernels: Eigen's matrix-matrix products allocate their
/// blocking buffers on the heap.
struct FitWorkspace {
  Eigen::VectorXd x, psi, phi, f, f_o, yd, ydd, omega, numerator, denominator, gram, rhs, reach;
  Eigen::VectorXi first, last;  // active kernels of each sample: first..last (inclusive)
  Eigen::VectorXi from, to;     // least squares: the samples where each kernel is active (inclusive)
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector3d> e_o;
  int n_basis = 0, n_samples = 0;
  bool factored = false;  // gram holds the Cholesky factor of this fit's normal matrix

  static MatrixMap view(Eigen::VectorXd& buffer, Eigen::Index rows, Eigen::Index cols) {
    if (buffer.size() < rows * cols) buffer.resize(rows * cols);
    return MatrixMap(buffer.data(), rows, cols);
  }
  static void reserve(Eigen::VectorXi& buffer, Eigen::Index n) {
    if (buffer.size() < n) buffer.resize(n);
  }

  /// Phases x (already in this->x) to raw activations psi (n_basis x n_samples), 0 where the
  /// exponent passes kNegligibleExponent, and each sample's contiguous active range (the
  /// centres and x are both monotone, and the widths grow with the centres).
  void activate(const Basis& basis, int samples) {
    n_basis = basis.size();
    n_samples = samples;
    factored = false;
    MatrixMap a = view(psi, n_basis, n_samples);
    reserve(first, n_samples);
    reserve(last, n_samples);
    // |x - c| past w sqrt(2 kNegligibleExponent) (1 + 1e-6) puts the exponent past the threshold
    // whatever the rounding (a few ulp): no need to divide to know. The rest are exactly as before.
    auto far = view(reach, n_basis, 1).col(0);
    far = basis.widths * (std::sqrt(2.0 * kNegligibleExponent) * (1.0 + 1e-6));
    for (int k = 0; k < n_samples; ++k) {
      int lo = n_basis, hi = -1;
      for (int i = 0; i < n_basis; ++i) {
        const double d = x(k) - basis.centers(i);
        if (std::abs(d) > far(i)) {
          a(i, k) = 0.0;
          continue;
        }
        const double e = d * d / (2.0 * basis.widths(i) * basis.widths(i));
        if (e <= kNegligibleExponent) {
          a(i, k) = std::exp(-e);
          lo = std::min(lo, i);
          hi = i;
        } else {
          a(i, k) = 0.0;
        }
      }
      first(k) = lo;
      last(k) = hi;
    }
  }
};

FitWorkspace& workspace() {
  thread_local FitWorkspace ws;
  return ws;
}

/// Per-kernel locally weighted regression, Eq. (6), with epsilon = x for every DoF:
/// w_i = sum_t Psi_i x f_t / sum_t Psi_i x^2, into `weights` (n_dofs x n_basis).
void lwr(FitWorkspace& ws, const MatrixMap& f_target, Eigen::Ref<Eigen::MatrixXd> weights) {
  const int nb = ws.n_basis, n_dofs = static_cast<int>(f_target.cols());
  const MatrixMap psi = FitWorkspace::view(ws.psi, nb, ws.n_samples);
  MatrixMap numerator = FitWorkspace::view(ws.numerator, nb, n_dofs);
  MatrixMap denominator = FitWorkspace::view(ws.denominator, nb, 1);
  numerator.setZero();
  denominator.setZero();
  for (int k = 0; k < ws.n_samples; ++k) {
    const int lo = ws.first(k), len = ws.last(k) - lo + 1;
    if (len <= 0) continue;
    const double xk = ws.x(k);
    denominator.col(0).segment(lo, len) += (xk * xk) * psi.col(k).segment(lo, len);
    for (int d = 0; d < n_dofs; ++d) {
      numerator.col(d).segment(lo, len) += (xk * f_target(k, d)) * psi.col(k).segment(lo, len);
    }
  }
  for (int d = 0; d < n_dofs; ++d) {
    weights.row(d) = (numerator.col(d).array() / denominator.col(0).array()).matrix().transpose();
  }
}

/// Phi (n_samples x n_basis) and the Cholesky factor L of Phi^T Phi + lambda I (lower triangle
/// of ws.gram), lambda = ridge * trace / n_basis. Once per fit: every DoF and the orientation
/// share it. Each kernel is active on one range of samples (ws.from..ws.to), so every entry of
/// Phi^T Phi and Phi^T f is one long dot product over the overlap of two such ranges.
void factor_normal_matrix(FitWorkspace& ws, double ridge) {
  const int nb = ws.n_basis, ns = ws.n_samples;
  const MatrixMap psi = FitWorkspace::view(ws.psi, nb, ns);
  MatrixMap phi = FitWorkspace::view(ws.phi, ns, nb);
  MatrixMap gram = FitWorkspace::view(ws.gram, nb, nb);
  FitWorkspace::reserve(ws.from, nb);
  FitWorkspace::reserve(ws.to, nb);
  ws.from.head(nb).setConstant(ns);
  ws.to.head(nb).setConstant(-1);
  for (int k = 0; k < ns; ++k) {
    for (int i = ws.first(k); i <= ws.last(k); ++i) {
      ws.from(i) = std::min(ws.from(i), k);
      ws.to(i) = k;
    }
  }
  for (int i = 0; i < nb; ++i) {
    if (ws.to(i) >= ws.from(i)) phi.col(i).segment(ws.from(i), ws.to(i) - ws.from(i) + 1).setZero();
  }
  for (int k = 0; k < ns; ++k) {
    const int lo = ws.first(k), hi = ws.last(k);
    if (hi < lo) continue;
    const double scale = ws.x(k) / psi.col(k).segment(lo, hi - lo + 1).sum();
    for (int i = lo; i <= hi; ++i) phi(k, i) = psi(i, k) * scale;
  }
  for (int j = 0; j < nb; ++j) {
    for (int i = j; i < nb; ++i) {
      const int a = std::max(ws.from(i), ws.from(j)), b = std::min(ws.to(i), ws.to(j));
      gram(i, j) = b < a ? 0.0 : phi.col(i).segment(a, b - a + 1).dot(phi.col(j).segment(a, b - a + 1));
    }
  }
  const double lambda = ridge * gram.diagonal().sum() / nb;
  gram.diagonal().array() += lambda;
  // in-place Cholesky, lower triangle, column by column
  for (int j = 0; j < nb; ++j) {
    double pivot = gram(j, j);
    for (int m = 0; m < j; ++m) pivot -= gram(j, m) * gram(j, m);
    if (!(pivot > 0.0)) {
      throw Error("least-squares fit: the normal matrix Phi^T Phi + lambda I is not positive definite "
                  "at kernel " + std::to_string(j) + " (lambda " + format_sig(lambda, 3) + ")");
    }
    const double l = std::sqrt(pivot);
    gram(j, j) = l;
    for (int i = j + 1; i < nb; ++i) {
      double v = gram(i, j);
      for (int m = 0; m < j; ++m) v -= gram(i, m) * gram(j, m);
      gram(i, j) = v / l;
    }
  }
  ws.factored = true;
}

/// Global ridge least squares (see dmp.h) into `weights` (n_dofs x n_basis).
void least_squares(FitWorkspace& ws, const MatrixMap& f_target, double ridge,
                   Eigen::Ref<Eigen::MatrixXd> weights) {
  const int nb = ws.n_basis, n_dofs = static_cast<int>(f_target.cols());
  if (!ws.factored) factor_normal_matrix(ws, ridge);
  const MatrixMap phi = FitWorkspace::view(ws.phi, ws.n_samples, nb);
  const MatrixMap chol = FitWorkspace::view(ws.gram, nb, nb);
  MatrixMap rhs = FitWorkspace::view(ws.rhs, nb, n_dofs);
  for (int i = 0; i < nb; ++i) {
    const int a = ws.from(i), len = ws.to(i) - a + 1;
    for (int d = 0; d < n_dofs; ++d) {
      rhs(i, d) = len <= 0 ? 0.0 : phi.col(i).segment(a, len).dot(f_target.col(d).segment(a, len));
    }
  }
  for (int d = 0; d < n_dofs; ++d) {
    auto b = rhs.col(d);
    for (int i = 0; i < nb; ++i) {  // L c = b
      double v = b(i);
      for (int m = 0; m < i; ++m) v -= chol(i, m) * b(m);
      b(i) = v / chol(i, i);
    }
    for (int i = nb - 1; i >= 0; --i) {  // L^T w = c
      double v = b(i);
      for (int m = i + 1; m < nb; ++m) v -= chol(m, i) * b(m);
      b(i) = v / chol(i, i);
    }
    weights.row(d) = b.transpose();
  }
}

void solve_weights(FitMethod method, FitWorkspace& ws, const MatrixMap& f_target, double ridge,
                   Eigen::Ref<Eigen::MatrixXd> weights) {
  if (method == FitMethod::kLeastSquares) {
    least_squares(ws, f_target, ridge, weights);
  } else {
    lwr(ws, f_target, weights);
  }
}

/// Position input u at phase x for forcing value F (see dmp.h).
inline double position_input(Formulation formulation, double forcing, double x, double amplitude,
                             double k) {
  switch (formulation) {
    case Formulation::kIjspeert: return forcing * x * amplitude;
    case Formulation::kRelative: return forcing * x;
    case Formulation::kPastor2009: return k * x * (forcing - amplitude);
  }
  return 0.0;
}

/// Both inputs (positions into state.u_next, orientation into state.u_o_next) at phase x.
void inputs_at(const DmpParams& p, double x, DmpState& s) {
  p.basis.activations(x, s.psi);
  const double psi_sum = s.psi.sum();
  const double k = p.alpha_y * p.beta_y;
  s.u_next.noalias() = p.weights * s.psi;
  for (int d = 0; d < p.n_dofs(); ++d) {
    s.u_next(d) = position_input(p.formulation, s.u_next(d) / psi_sum, x, p.g(d) - p.y0(d), k);
  }
  if (p.has_orientation()) {
    s.u_o_next.noalias() = p.orientation_weights * s.psi;
    s.u_o_next *= x / psi_sum;
  }
}

}  // namespace

const char* to_string(Formulation formulation) {
  switch (formulation) {
    case Formulation::kIjspeert: return "ijspeert";
    case Formulation::kRelative: return "relative";
    case Formulation::kPastor2009: return "pastor2009";
  }
  return "?";
}

Formulation parse_formulation(const std::string& name) {
  for (Formulation f : {Formulation::kIjspeert, Formulation::kRelative, Formulation::kPastor2009}) {
    if (name == to_string(f)) return f;
  }
  throw Error("formulation: expected ijspeert, relative or pastor2009, got '" + name + "'");
}

const char* to_string(FitMethod method) {
  switch (method) {
    case FitMethod::kLwr: return "lwr";
    case FitMethod::kLeastSquares: return "ls";
  }
  return "?";
}

FitMethod parse_fit_method(const std::string& name) {
  for (FitMethod m : {FitMethod::kLwr, FitMethod::kLeastSquares}) {
    if (name == to_string(m)) return m;
  }
  throw Error("fit: expected lwr or ls, got '" + name + "'");
}

std::vector<std::string> DmpParams::column_names() const {
  std::vector<std::string> names = dof_names;
  if (has_orientation()) {
    names.insert(names.begin() + orientation_column, {"qw", "qx", "qy", "qz"});
  }
  return names;
}

std::string to_bytes(const DmpParams& p) {
  std::string out;
  const auto raw = [&](const void* data, std::size_t size) { out.append(static_cast<const char*>(data), size); };
  const auto scalar = [&](const auto& v) { raw(&v, sizeof v); };
  const auto matrix = [&](const auto& m) {
    for (const Eigen::Index n : {m.rows(), m.cols()}) scalar(n);
    raw(m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
  };
  scalar(p.formulation);
  for (double v : {p.alpha_y, p.beta_y, p.alpha_x, p.tau, p.dt}) scalar(v);
  matrix(p.basis.centers);
  matrix(p.basis.widths);
  scalar(p.dof_names.size());
  for (const std::string& name : p.dof_names) {
    scalar(name.size());
    out += name;
  }
  matrix(p.y0);
  matrix(p.g);
  matrix(p.weights);
  scalar(p.orientation_column);
  raw(p.q0.coeffs().data(), 4 * sizeof(double));
  raw(p.qg.coeffs().data(), 4 * sizeof(double));
  matrix(p.orientation_weights);
  raw(p.orientation_e0.data(), 3 * sizeof(double));
  return out;
}

void DmpParams::validate() const {
  const int n = n_dofs();
  const auto field = [](const std::string& what) { throw Error("DMP " + what); };
  if (!(tau > 0.0) || !std::isfinite(tau)) field("tau " + format_sig(tau, 9) + " [s] must be > 0");
  if (!(dt > 0.0) || !std::isfinite(dt)) field("dt " + format_sig(dt, 9) + " [s] must be > 0");
  for (const auto& [name, gain] : {std::pair<const char*, double>{"alpha_y", alpha_y}, {"beta_y", beta_y}, {"alpha_x", alpha_x}}) {
    if (!(gain > 0.0) || !std::isfinite(gain)) field(std::string("gain ") + name + " " + format_sig(gain, 9) + " must be > 0");
  }
  if (basis.size() < 2 || basis.widths.size() != basis.centers.size()) {
    field("basis: expected >= 2 kernels with one width each");
  }
  for (int k = 0; k < basis.size(); ++k) {
    if (!std::isfinite(basis.centers(k))) field("basis: kernel " + std::to_string(k) + " has centre " + format_sig(basis.centers(k), 9));
    if (!(basis.widths(k) > 0.0) || !std::isfinite(basis.widths(k))) {
      field("basis: kernel " + std::to_string(k) + " has width " + format_sig(basis.widths(k), 9) + ", expected > 0");
    }
  }
  for (int d = 0; d < n; ++d) {
    // the names become a CSV header after 't'
    if (dof_names[d].empty() || dof_names[d] == "t" || dof_names[d].find_first_of(",\r\n") != std::string::npos) {
      field("DoF " + std::to_string(d) + " name '" + dof_names[d] + "' cannot be a CSV column (empty, 't', or with , or a line break)");
    }
    for (int e = 0; e < d; ++e) {
      if (dof_names[d] == dof_names[e]) field("DoF name '" + dof_names[d] + "' appears twice");
    }
  }
  if (y0.size() != n || g.size() != n) {
    field("y0/g: expected " + std::to_string(n) + " values, got " + std::to_string(y0.size()) +
          "/" + std::to_string(g.size()));
  }
  if (weights.rows() != n || weights.cols() != basis.size()) {
    field("weights: expected " + std::to_string(n) + " x " + std::to_string(basis.size()) +
          ", got " + std::to_string(weights.rows()) + " x " + std::to_string(weights.cols()));
  }
  for (int d = 0; d < n; ++d) {
    if (!std::isfinite(y0(d))) field("y0 of DoF '" + dof_names[d] + "' is " + format_sig(y0(d), 9));
    if (!std::isfinite(g(d))) field("goal of DoF '" + dof_names[d] + "' is " + format_sig(g(d), 9));
  }
  if (!weights.allFinite()) field("weights contain a non-finite value");
  if (has_orientation()) {
    if (orientation_column > n) field("orientation column out of range");
    if (orientation_weights.rows() != 3 || orientation_weights.cols() != basis.size()) {
      field("orientation weights: expected 3 x " + std::to_string(basis.size()));
    }
    if (!orientation_weights.allFinite() || !q0.coeffs().allFinite() ||
        !qg.coeffs().allFinite() || !orientation_e0.allFinite()) {
      field("orientation contains a non-finite value");
    }
    if (std::abs(q0.norm() - 1.0) > 1e-6 || std::abs(qg.norm() - 1.0) > 1e-6) {
      field("start/goal quaternion is not unit (|q0| = " + format_sig(q0.norm(), 9) + ", |qg| = " +
            format_sig(qg.norm(), 9) + ")");
    }
  }
}

DmpParams fit(const Trajectory& demo, const DmpConfig& config) {
  DmpParams p;
  fit(demo, config, p);
  return p;
}

void fit(const Trajectory& demo, const DmpConfig& config, DmpParams& p) {
  const int n_samples = demo.n_samples();
  if (n_samples < kMinSamples) {
    throw Error("demo: expected at least " + std::to_string(kMinSamples) + " samples, got " +
                std::to_string(n_samples));
  }
  if (!demo.values.allFinite()) throw Error("demo: contains a non-finite value");

  p.formulation = config.formulation;
  p.alpha_y = config.alpha_y;
  p.beta_y = config.beta_y;
  p.alpha_x = alpha_x_for(config.x_end);
  p.tau = demo.duration();
  p.basis.set_equally_spaced_in_time(
      config.n_basis, p.alpha_x, config.fit == FitMethod::kLeastSquares ? kLeastSquaresCrossing : kHalfHeight);
  p.dt = demo.dt();
  const double dt = p.dt;
  const double tau = p.tau;

  // phase and kernel activations at every sample
  FitWorkspace& ws = workspace();
  if (ws.x.size() < n_samples) ws.x.resize(n_samples);
  for (int k = 0; k < n_samples; ++k) ws.x(k) = std::exp(-p.alpha_x * (demo.t(k) - demo.t(0)) / tau);
  ws.activate(p.basis, n_samples);
  const auto x = ws.x.head(n_samples);

  // position DoFs: forcing-term targets, Eq. (5)
  p.orientation_column = demo.orientation_column();
  const int oc = p.orientation_column;
  const int n = demo.n_columns() - (oc >= 0 ? 4 : 0);
  p.dof_names.resize(n);
  p.y0.resize(n);
  p.g.resize(n);
  MatrixMap f_target = FitWorkspace::view(ws.f, n_samples, n);
  auto yd = FitWorkspace::view(ws.yd, n_samples, 1).col(0);
  auto ydd = FitWorkspace::view(ws.ydd, n_samples, 1).col(0);
  const double k_spring = p.alpha_y * p.beta_y;
  for (int d = 0; d < n; ++d) {
    const int column = (oc >= 0 && d >= oc) ? d + 4 : d;
    const auto y = demo.values.col(column);
    p.dof_names[d] = demo.names[column];
    p.y0(d) = y(0);
    p.g(d) = y(n_samples - 1);
    derivatives(y, dt, yd, ydd);
    const double amplitude = p.g(d) - p.y0(d);
    for (int k = 0; k < n_samples; ++k) {
      const double spring = p.alpha_y * (p.beta_y * (p.g(d) - y(k)) - tau * yd(k));
      if (p.formulation == Formulation::kPastor2009) {
        f_target(k, d) = (tau * tau * ydd(k) + p.alpha_y * tau * yd(k)) / k_spring -
                         (p.g(d) - y(k)) + amplitude * x(k);
      } else {
        f_target(k, d) = tau * tau * ydd(k) - spring;
      }
    }
    if (p.formulation == Formulation::kIjspeert && std::abs(amplitude) < kDegenerateAmplitude) {
      throw DegenerateDofError("DoF '" + p.dof_names[d] + "': start equals goal (" +
                                   format_sig(p.y0(d), 9) + "); the Ijspeert scaling x(g - y0) of Eq. 2 is "
                                   "undefined there (use --formulation relative or pastor2009)",
                               p.dof_names[d]);
    }
  }
  p.weights.resize(n, p.basis.size());
  solve_weights(config.fit, ws, f_target, kRidge, p.weights);
  if (p.formulation == Formulation::kIjspeert) {
    // epsilon = x (g - y0): same regression, divided by the demo amplitude
    for (int d = 0; d < n; ++d) p.weights.row(d) /= (p.g(d) - p.y0(d));
  }

  // orientation DoFs (Ude 2014)
  if (!p.has_orientation()) {
    p.q0 = p.qg = Eigen::Quaterniond::Identity();
    p.orientation_weights.resize(0, 0);
    p.orientation_e0.setZero();
    return;
  }
  std::vector<Eigen::Quaterniond>& q = ws.q;
  q.resize(static_cast<size_t>(n_samples));
  for (int k = 0; k < n_samples; ++k) {
    const auto row = demo.values.row(k);
    q[k] = Eigen::Quaterniond(row(oc), row(oc + 1), row(oc + 2), row(oc + 3));
    if (q[k].norm() < 1e-9) {
      throw Error("demo: quaternion at sample " + std::to_string(k) + " has zero norm");
    }
    q[k].normalize();
    if (k > 0 && q[k].dot(q[k - 1]) < 0.0) q[k].coeffs() *= -1.0;  // keep one hemisphere
  }
  p.q0 = q.front();
  p.qg = q[n_samples - 1];
  MatrixMap omega = FitWorkspace::view(ws.omega, n_samples, 3);
  for (int k = 0; k < n_samples; ++k) {
    const int a = std::max(k - 1, 0), b = std::min(k + 1, n_samples - 1);
    omega.row(k) = quat::rotation_between(q[a], q[b]).transpose() / ((b - a) * dt);
  }
  // orientation error, unwrapped from the goal (where it is 0) backwards
  std::vector<Eigen::Vector3d>& e_o = ws.e_o;
  e_o.resize(static_cast<size_t>(n_samples));
  e_o[n_samples - 1] = quat::rotation_between(q[n_samples - 1], p.qg);
  for (int k = n_samples - 2; k >= 0; --k) {
    e_o[k] = quat::nearest_branch(quat::rotation_between(q[k], p.qg), e_o[k + 1]);
  }
  p.orientation_e0 = e_o.front();
  MatrixMap f_o = FitWorkspace::view(ws.f_o, n_samples, 3);
  for (int k = 0; k < n_samples; ++k) {
    const int a = std::max(k - 1, 0), b = std::min(k + 1, n_samples - 1);
    const Eigen::Vector3d omega_d = (omega.row(b) - omega.row(a)).transpose() / ((b - a) * dt);
    const Eigen::Vector3d spring = p.alpha_y * (p.beta_y * e_o[k] - tau * omega.row(k).transpose());
    f_o.row(k) = (tau * tau * omega_d - spring).transpose();
  }
  p.orientation_weights.resize(3, p.basis.size());
  solve_weights(config.fit, ws, f_o, kRidge, p.orientation_weights);
}

Eigen::MatrixXd forcing_weights(const Basis& basis, const Eigen::VectorXd& x,
                                const Eigen::MatrixXd& f_target, FitMethod method, double ridge) {
  if (f_target.rows() != x.size()) {
    throw Error("forcing_weights: " + std::to_string(f_target.rows()) + " targets for " +
                std::to_string(x.size()) + " phases");
  }
  FitWorkspace ws;
  ws.x = x;
  ws.activate(basis, static_cast<int>(x.size()));
  Eigen::MatrixXd f = f_target;
  const MatrixMap targets(f.data(), f.rows(), f.cols());
  Eigen::MatrixXd weights(f.cols(), basis.size());
  solve_weights(method, ws, targets, ridge, weights);
  return weights;
}

DmpState::DmpState(const DmpParams& params, double step) : dt(step) {
  const int n = params.n_dofs();
  y.resize(n);
  z.resize(n);
  ydd.resize(n);
  u.resize(n);
  u_next.resize(n);
  psi.resize(params.basis.size());

  // exact discretisation of s' = A s + B u with u linear over the step:
  // expm([[A h, B h, 0], [0, 0, 1], [0, 0, 0]]) = [[Phi, Gamma0, Gamma1], [0, 1, 1], [0, 0, 1]]
  const double tau = params.tau;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 1) = step / tau;
  m(1, 0) = -params.alpha_y * params.beta_y * step / tau;
  m(1, 1) = -params.alpha_y * step / tau;
  m(1, 2) = step / tau;
  m(2, 3) = 1.0;
  const Eigen::Matrix4d e = m.exp();
  phi = e.topLeftCorner<2, 2>();
  gamma0 = e.block<2, 1>(0, 2);
  gamma1 = e.block<2, 1>(0, 3);
  phase_decay = std::exp(-params.alpha_x * step / tau);
  reset(params);
}

void DmpState::reset(const DmpParams& params) {
  t = 0.0;
  x = 1.0;
  y = params.y0;
  z.setZero();
  q = params.q0;
  eta.setZero();
  e_o = quat::nearest_branch(quat::rotation_between(params.q0, params.qg), params.orientation_e0);
  u_o.setZero();
  u_o_next.setZero();
  inputs_at(params, x, *this);
  u = u_next;
  u_o = u_o_next;
  const double tau2 = params.tau * params.tau;
  ydd = (params.alpha_y * params.beta_y * (params.g - y) + u) / tau2;
}

StepStatus step(const DmpParams& p, DmpState& s) {
  const double tau = p.tau;
  const double x_next = s.x * s.phase_decay;
  inputs_at(p, x_next, s);

  // positions: exact first-order-hold step of the linear transformation system
  for (int d = 0; d < p.n_dofs(); ++d) {
    const double e = s.y(d) - p.g(d);
    const double du = s.u_next(d) - s.u(d);
    const double e_next = s.phi(0, 0) * e + s.phi(0, 1) * s.z(d) + s.gamma0(0) * s.u(d) +
                          s.gamma1(0) * du;
    const double z_next = s.phi(1, 0) * e + s.phi(1, 1) * s.z(d) + s.gamma0(1) * s.u(d) +
                          s.gamma1(1) * du;
    s.y(d) = p.g(d) + e_next;
    s.z(d) = z_next;
    s.ydd(d) = (p.alpha_y * (p.beta_y * (-e_next) - z_next) + s.u_next(d)) / (tau * tau);
  }

  // orientation: semi-implicit Euler on the exponential map, input interpolated linearly
  if (p.has_orientation()) {
    const int n_sub = std::max(1, static_cast<int>(std::ceil(s.dt / kMaxOrientationSubstep)));
    const double h = s.dt / n_sub;
    for (int j = 0; j < n_sub; ++j) {
      const double a = static_cast<double>(j) / n_sub;
      const Eigen::Vector3d u_o = (1.0 - a) * s.u_o + a * s.u_o_next;
      s.e_o = quat::nearest_branch(quat::rotation_between(s.q, p.qg), s.e_o);
      const Eigen::Vector3d spring = p.alpha_y * (p.beta_y * s.e_o - s.eta);
      s.eta += (h / tau) * (spring + u_o);
      s.q = quat::exp((h / (2.0 * tau)) * s.eta) * s.q;
      s.q.normalize();
    }
  }

  s.x = x_next;
  s.t += s.dt;
  s.u.swap(s.u_next);
  s.u_o = s.u_o_next;
  if (!s.y.allFinite() || !s.z.allFinite() || !s.q.coeffs().allFinite()) {
    return StepStatus::kNonFinite;
  }
  return StepStatus::kOk;
}

Trajectory rollout(const DmpParams& params, double dt, double duration) {
  params.validate();
  if (duration < 0.0) duration = params.tau;
  if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("rollout: dt " + format_sig(dt, 9) + " [s] must be > 0");
  if (!std::isfinite(duration)) throw Error("rollout: duration " + format_sig(duration, 9) + " [s]");
  const long n_steps = std::lround(duration / dt);
  if (n_steps < 1 || n_steps > 100'000'000) {
    throw Error("rollout: duration " + format_sig(duration, 9) + " s at dt " + format_sig(dt, 9) +
                " s gives " + std::to_string(n_steps) + " steps");
  }

  Trajectory out;
  out.names = params.column_names();
  out.t.resize(n_steps + 1);
  out.values.resize(n_steps + 1, out.n_columns());
  DmpState state(params, dt);
  const int oc = params.orientation_column;
  const auto record = [&](long k) {
    out.t(k) = static_cast<double>(k) * dt;
    for (int d = 0; d < params.n_dofs(); ++d) {
      out.values(k, (oc >= 0 && d >= oc) ? d + 4 : d) = state.y(d);
    }
    if (oc >= 0) {
      out.values.block<1, 4>(k, oc) << state.q.w(), state.q.x(), state.q.y(), state.q.z();
    }
  };
  record(0);
  for (long k = 1; k <= n_steps; ++k) {
    if (step(params, state) != StepStatus::kOk) {
      throw Error("rollout: non-finite state at t = " + format_sig(state.t, 9) + " s");
    }
    record(k);
  }
  return out;
}

}  // namespace furrow::dmp
