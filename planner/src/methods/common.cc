#include "common.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "furrow/planner/error.h"
#include "furrow/planner/quaternion.h"

namespace furrow::generalize::detail {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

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
                               num(demo) + ", now " + num(now) +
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

}  // namespace furrow::generalize::detail
