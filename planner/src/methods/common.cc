#include "common.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "furrow/planner/error.h"
#include "furrow/planner/format.h"
#include "furrow/planner/quaternion.h"

namespace furrow::generalize::detail {

void check_inputs(const Method& method, const std::vector<Example>& examples, const Query& query) {
  const int required = method.examples_required();
  const int given = static_cast<int>(examples.size());
  if ((required > 0 && given != required) || given == 0) {
    throw Error(method.id() + ": expected " +
                (required > 0 ? std::to_string(required) : std::string("at least 1")) +
                " demonstration(s), got " + std::to_string(given));
  }
  const dmp::DmpParams& first = examples.front().dmp;
  for (int i = 0; i < given; ++i) {
    const dmp::DmpParams& p = examples[i].dmp;
    if (p.formulation != method.formulation()) {
      throw Error(method.id() + ": demonstration " + std::to_string(i) + " is fitted with '" +
                  dmp::to_string(p.formulation) + "', expected '" +
                  dmp::to_string(method.formulation()) + "'");
    }
    if (p.dof_names != first.dof_names || p.basis.size() != first.basis.size() ||
        p.has_orientation() != first.has_orientation()) {
      throw Error(method.id() + ": demonstration " + std::to_string(i) +
                  " has other DoFs or kernels than demonstration 0");
    }
    if (examples[i].target.size() != query.target.size()) {
      throw Error(method.id() + ": target of demonstration " + std::to_string(i) + " has " +
                  std::to_string(examples[i].target.size()) + " coordinates, the query has " +
                  std::to_string(query.target.size()));
    }
  }
  const int n = first.n_dofs();
  if (query.y0.size() != n || query.g.size() != n) {
    throw Error(method.id() + ": start/goal: expected " + std::to_string(n) + " values, got " +
                std::to_string(query.y0.size()) + "/" + std::to_string(query.g.size()));
  }
  if (!query.y0.allFinite() || !query.g.allFinite() || !query.target.allFinite()) {
    throw Error(method.id() + ": start, goal or target contains a non-finite value");
  }
}

bool outside_demonstrated_range(const std::vector<Example>& examples, const Eigen::VectorXd& t) {
  for (Eigen::Index c = 0; c < t.size(); ++c) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Example& e : examples) {
      lo = std::min(lo, e.target(c));
      hi = std::max(hi, e.target(c));
    }
    if (t(c) < lo - kRangeTol || t(c) > hi + kRangeTol) return true;
  }
  return false;
}

Generalization retarget(const std::vector<Example>& examples, int chosen, const Query& query) {
  Generalization out;
  out.examples_used = {chosen};
  out.dmp = examples[chosen].dmp;
  dmp::DmpParams& p = out.dmp;
  if (p.formulation == dmp::Formulation::kIjspeert) {
    for (int d = 0; d < p.n_dofs(); ++d) {
      const double demo = p.g(d) - p.y0(d), now = query.g(d) - query.y0(d);
      if (demo * now < 0.0) {
        out.warnings.push_back("DoF '" + p.dof_names[d] + "': g - y0 changes sign (demo " +
                               format_sig(demo, 6) + ", now " + format_sig(now, 6) +
                               "): the Ijspeert scaling mirrors the demonstrated shape");
      }
    }
  }
  if (query.fixed && p.formulation == dmp::Formulation::kIjspeert) {
    // keep the demonstrated forcing term: w x (g - y0)_demo = w' x (g - y0)
    for (int d = 0; d < p.n_dofs(); ++d) {
      const double demo = p.g(d) - p.y0(d), now = query.g(d) - query.y0(d);
      if (std::abs(now) > kEqualGoalTol) p.weights.row(d) *= demo / now;
    }
  }
  p.y0 = query.y0;
  p.g = query.g;
  if (query.q0) p.q0 = *query.q0;
  if (query.qg) p.qg = *query.qg;
  out.extrapolated = outside_demonstrated_range(examples, query.target);
  if (out.extrapolated) {
    out.warnings.push_back("target outside the demonstrated range: extrapolating");
  }
  return out;
}

Eigen::Quaterniond interpolate(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q2,
                               double lambda) {
  return quat::exp(0.5 * lambda * quat::rotation_between(q0, q2)) * q0;
}

Generalization combine(const std::vector<Example>& examples, const std::vector<std::pair<int, double>>& weights,
                       const Query& query, const std::string& tau_from) {
  Generalization out;
  for (const auto& [e, w] : weights) out.examples_used.push_back(e);
  const dmp::DmpParams& first = examples[static_cast<size_t>(weights.front().first)].dmp;
  out.dmp = first;
  dmp::DmpParams& p = out.dmp;
  p.weights.setZero();
  p.tau = 0.0;
  Eigen::Vector3d r0 = Eigen::Vector3d::Zero(), rg = Eigen::Vector3d::Zero();
  if (p.has_orientation()) {
    p.orientation_weights.setZero();
    p.orientation_e0.setZero();
  }
  for (const auto& [e, w] : weights) {
    const dmp::DmpParams& c = examples[static_cast<size_t>(e)].dmp;
    p.weights += w * c.weights;
    p.tau += w * c.tau;
    if (p.has_orientation()) {
      p.orientation_weights += w * c.orientation_weights;
      p.orientation_e0 += w * c.orientation_e0;
      r0 += w * quat::rotation_between(first.q0, c.q0);
      rg += w * quat::rotation_between(first.qg, c.qg);
    }
  }
  if (p.has_orientation()) {
    p.q0 = query.q0 ? *query.q0 : quat::exp(0.5 * r0) * first.q0;
    p.qg = query.qg ? *query.qg : quat::exp(0.5 * rg) * first.qg;
  }
  p.y0 = query.y0;
  p.g = query.g;
  if (!(p.tau > 0.0)) throw Error(tau_from + " tau " + format_sig(p.tau, 6) + " s is not positive");
  return out;
}

void check_db_size_in(const Method& method, int db_size, int lo, int hi) {
  if (db_size < lo || db_size > hi) {
    throw Error(method.id() + ": db_size " + std::to_string(db_size) + " must be in " + std::to_string(lo) + ".." +
                std::to_string(hi));
  }
}

Generalization WeightedDatabase::generalize(const std::vector<Example>& examples, const Query& query) const {
  check_inputs(*this, examples, query);
  Generalization out = combine(examples, blend(examples, query.target), query, id() + ": " + rule());
  out.extrapolated = outside_demonstrated_range(examples, query.target);
  if (out.extrapolated) out.warnings.push_back("target outside the demonstrated range: extrapolating");
  return out;
}

std::vector<std::pair<int, double>> WeightedDatabase::blend(const std::vector<Example>& examples,
                                                            const Eigen::VectorXd& target) const {
  const Eigen::Index n = static_cast<Eigen::Index>(examples.size());
  if (n < 2) throw Error(id() + ": needs at least 2 demonstrations, got " + std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (examples[static_cast<size_t>(i)].target.size() != target.size()) {
      throw Error(id() + ": target of demonstration " + std::to_string(i) + " has " +
                  std::to_string(examples[static_cast<size_t>(i)].target.size()) + " coordinates, expected " +
                  std::to_string(target.size()));
    }
  }
  const Eigen::VectorXd w = weights(examples, target);
  std::vector<std::pair<int, double>> out;
  for (Eigen::Index i = 0; i < w.size(); ++i) out.push_back({static_cast<int>(i), w(i)});
  return out;
}

}  // namespace furrow::generalize::detail
