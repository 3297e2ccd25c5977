// Is the least-squares fit (FitMethod::kLeastSquares) at least as robust as LWR on the four
// tasks' own demonstrations (issue 17)? Every move of the boundary and middle demonstrations of
// digging, seeding, irrigation and harvesting, in every formulation the methods use, fitted both
// ways: the reproduction error of every DoF, and the rollout at a new goal (the same move of the
// other boundary demonstration), compared.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "furrow/io/demos.h"
#include "furrow/io/task_yaml.h"
#include "furrow/planner/dmp.h"

namespace furrow {
namespace {

// LS's reproduction error of a DoF may exceed LWR's by this fraction of LWR's [-]. LS is not
// better everywhere: on three joint-space moves (digging move 6 at targets 0 and 12, irrigation
// move 5 at target 0), whose finite-difference targets carry the encoder noise, its mean error
// is up to 4.7% above LWR's, whatever the ridge (1e-10 to 1e-4); that is why lwr stays the
// default. The slack bounds that gap so that a worse LS fails here.
constexpr double kReproductionSlack = 0.05;
// At a new goal, LS's largest excursion max_t |y(t) - y0| of a DoF may exceed LWR's by this
// factor [-]: the fits differ, the move they generalise must not grow.
constexpr double kExcursionFactor = 1.05;
// Floor of an excursion, below which a DoF is not compared [DoF units: m or rad].
constexpr double kExcursionFloor = 1e-3;
// LS's largest forcing-term weight may be this many times LWR's [-] (a bounded solve, no
// oscillating pairs of kernels cancelling each other).
constexpr double kWeightFactor = 3.0;
constexpr int kKernels = 50;  // episode::MethodSpec's default

/// The DMP-fitted pieces of a demonstration: its moves, in joint space or tool space, as the
/// episode runner fits them.
std::vector<Trajectory> pieces(const sim::Demonstration& d) {
  std::vector<sim::DemoMove> moves = d.moves;
  if (moves.empty()) {
    for (size_t s = 0; s < d.segment_end.size(); ++s) moves.push_back({d.segment_end[s], false, 0});
  }
  std::vector<Trajectory> out;
  int a = 0;
  for (const sim::DemoMove& m : moves) {
    out.push_back((m.joint_space ? d.joints : d.tool).rows(a, m.last));
    a = m.last;
  }
  return out;
}

/// Mean |rollout - demo| of each position DoF (the per-DoF NPE of Eq. 9 times |g - y0|).
Eigen::VectorXd mean_errors(const Trajectory& demo, const dmp::DmpParams& p) {
  const Trajectory r = dmp::rollout(p, demo.dt(), demo.duration());
  const std::vector<int> cols = demo.position_columns();
  const int n = std::min(demo.n_samples(), r.n_samples());
  Eigen::VectorXd e(cols.size());
  for (size_t c = 0; c < cols.size(); ++c) {
    e(static_cast<Eigen::Index>(c)) =
        (r.values.col(cols[c]).head(n) - demo.values.col(cols[c]).head(n)).cwiseAbs().mean();
  }
  return e;
}

/// Mean geodesic angle between the rollout's orientation and the demo's [rad]; 0 without one.
double mean_angle_error(const Trajectory& demo, const dmp::DmpParams& p) {
  if (!p.has_orientation()) return 0.0;
  const Trajectory r = dmp::rollout(p, demo.dt(), demo.duration());
  const int c = p.orientation_column, n = std::min(demo.n_samples(), r.n_samples());
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond a(demo.values(k, c), demo.values(k, c + 1), demo.values(k, c + 2), demo.values(k, c + 3));
    const Eigen::Quaterniond b(r.values(k, c), r.values(k, c + 1), r.values(k, c + 2), r.values(k, c + 3));
    sum += a.normalized().angularDistance(b);
  }
  return sum / n;
}

/// Largest excursion max_t |y(t) - y0| of each position DoF of the rollout of `p` at goal `g`.
Eigen::VectorXd excursions(dmp::DmpParams p, const Eigen::VectorXd& g, const Eigen::Quaterniond& qg) {
  p.g = g;
  p.qg = qg;
  const Trajectory r = dmp::rollout(p, p.dt);
  const std::vector<int> cols = r.position_columns();
  Eigen::VectorXd e(cols.size());
  for (size_t c = 0; c < cols.size(); ++c) {
    e(static_cast<Eigen::Index>(c)) = (r.values.col(cols[c]).array() - p.y0(static_cast<Eigen::Index>(c))).abs().maxCoeff();
  }
  return e;
}

TEST(FitRobustness, LeastSquaresIsAtLeastAsGoodAsLwrOnTheFourTasks) {
  const kinematics::Chain chain = io::load_tiago_chain();
  double worst_reproduction = 0.0, worst_excursion = 0.0, worst_weight = 0.0, npe_lwr = 0.0, npe_ls = 0.0;
  int compared = 0, dofs = 0, ls_better = 0;
  for (const std::string& name : io::task_names()) {
    const sim::TaskSpec task = io::load_task_by_name(name);
    const std::vector<sim::Demonstration> demos = io::record_task_demos(task, chain, io::kDefaultDemoSeed);
    const std::vector<Trajectory> other = pieces(demos[static_cast<size_t>(task.boundary_targets[1])]);
    for (int id : {task.boundary_targets[0], task.middle_target}) {
      const std::vector<Trajectory> moves = pieces(demos[static_cast<size_t>(id)]);
      for (size_t m = 0; m < moves.size(); ++m) {
        for (dmp::Formulation f : {dmp::Formulation::kIjspeert, dmp::Formulation::kRelative, dmp::Formulation::kPastor2009}) {
          dmp::DmpConfig config;
          config.formulation = f;
          config.n_basis = kKernels;
          dmp::DmpParams lwr, ls;
          try {
            lwr = dmp::fit(moves[m], config);
          } catch (const dmp::DegenerateDofError&) {
            continue;  // a DoF that does not move: no kIjspeert fit either way
          }
          config.fit = dmp::FitMethod::kLeastSquares;
          ls = dmp::fit(moves[m], config);
          const std::string where = name + " target " + std::to_string(id) + " move " + std::to_string(m) +
                                    " " + dmp::to_string(f);
          const Eigen::VectorXd e_lwr = mean_errors(moves[m], lwr), e_ls = mean_errors(moves[m], ls);
          for (Eigen::Index d = 0; d < e_lwr.size(); ++d) {
            EXPECT_LE(e_ls(d), (1.0 + kReproductionSlack) * e_lwr(d)) << where << " DoF " << lwr.dof_names[d];
            if (e_lwr(d) > 0.0) worst_reproduction = std::max(worst_reproduction, e_ls(d) / e_lwr(d));
            ++dofs;
            ls_better += e_ls(d) <= e_lwr(d);
            const double amplitude = std::abs(lwr.g(d) - lwr.y0(d));
            if (amplitude > 0.0) {
              npe_lwr = std::max(npe_lwr, e_lwr(d) / amplitude);
              npe_ls = std::max(npe_ls, e_ls(d) / amplitude);
            }
          }
          const double a_lwr = mean_angle_error(moves[m], lwr), a_ls = mean_angle_error(moves[m], ls);
          EXPECT_LE(a_ls, (1.0 + kReproductionSlack) * a_lwr) << where << " orientation";
          if (a_lwr > 0.0) {
            worst_reproduction = std::max(worst_reproduction, a_ls / a_lwr);
            ++dofs;
            ls_better += a_ls <= a_lwr;
          }
          const double w_lwr = std::max(lwr.weights.cwiseAbs().maxCoeff(),
                                        lwr.has_orientation() ? lwr.orientation_weights.cwiseAbs().maxCoeff() : 0.0);
          const double w_ls = std::max(ls.weights.cwiseAbs().maxCoeff(),
                                       ls.has_orientation() ? ls.orientation_weights.cwiseAbs().maxCoeff() : 0.0);
          EXPECT_LE(w_ls, kWeightFactor * w_lwr) << where;
          worst_weight = std::max(worst_weight, w_ls / w_lwr);
          if (m < other.size() && other[m].names == moves[m].names) {
            const dmp::DmpParams target = dmp::fit(other[m], dmp::DmpConfig{});  // its goal
            const Eigen::VectorXd x_lwr = excursions(lwr, target.g, target.qg), x_ls = excursions(ls, target.g, target.qg);
            for (Eigen::Index d = 0; d < x_lwr.size(); ++d) {
              if (x_lwr(d) < kExcursionFloor) continue;
              EXPECT_LE(x_ls(d), kExcursionFactor * x_lwr(d)) << where << " DoF " << lwr.dof_names[d];
              worst_excursion = std::max(worst_excursion, x_ls(d) / x_lwr(d));
            }
          }
          ++compared;
        }
      }
    }
  }
  std::printf("fits compared %d; LS's reproduction at least as good as LWR's on %d of %d DoFs; worst "
              "LS/LWR: reproduction error %.4g, excursion at a new goal %.4g, largest weight %.3g; "
              "largest per-DoF NPE: LWR %.3g, LS %.3g\n",
              compared, ls_better, dofs, worst_reproduction, worst_excursion, worst_weight, npe_lwr, npe_ls);
  EXPECT_GT(compared, 0);
}

}  // namespace
}  // namespace furrow
