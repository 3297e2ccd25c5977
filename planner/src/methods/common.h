#pragma once
/// \file common.h
/// What the methods of planner/src/methods/ share: input checks, the single-demonstration
/// retargeting, quaternion interpolation. Private to planner/.

#include <memory>
#include <string>
#include <vector>

#include "furrow/planner/generalize.h"

namespace furrow::generalize::detail {

/// Demo goals closer than this on a DoF count as equal for Eq. (8) [DoF units].
inline constexpr double kEqualGoalTol = 1e-9;
/// Interpolation weights this far outside [0, 1] count as extrapolation [-].
inline constexpr double kRangeTol = 1e-9;

/// Checks every method shares: example count, formulation, sizes.
void check_inputs(const Method& method, const std::vector<Example>& examples, const Query& query);

/// True when `target` lies outside the axis-aligned box of the example targets.
bool outside_demonstrated_range(const std::vector<Example>& examples, const Eigen::VectorXd& t);

/// Single-example retargeting shared by conventional-1, conventional-db and pastor2009-1.
Generalization retarget(const std::vector<Example>& examples, int chosen, const Query& query);

/// The DMP whose target-dependent parameters are the weighted sum of those of the examples in
/// `weights` ((index, weight) pairs summing to 1): relative weights, tau, orientation weights and
/// e0, and q0 and qg by their rotation from the first weighted example's (the query's when it
/// gives them); y0 and g from the query. `tau_from` names the rule in the error for a tau <= 0.
Generalization combine(const std::vector<Example>& examples, const std::vector<std::pair<int, double>>& weights,
                       const Query& query, const std::string& tau_from);

/// Throws furrow::Error unless lo <= db_size <= hi.
void check_db_size_in(const Method& method, int db_size, int lo, int hi);

/// q0 * exp(lambda * log(q2 * conj(q0))): slerp that also extrapolates.
Eigen::Quaterniond interpolate(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q2, double lambda);

/// conventional-1 and pastor2009-1: one demonstration, retargeted; they differ only in the
/// formulation its DMP is fitted with (dmp.h).
class SingleDemo final : public Method {
 public:
  SingleDemo(std::string id, dmp::Formulation formulation) : id_(std::move(id)), formulation_(formulation) {}
  std::string id() const override { return id_; }
  dmp::Formulation formulation() const override { return formulation_; }
  int examples_required() const override { return 1; }
  std::vector<int> demos(const Grid& grid, int) const override { return {grid.middle}; }
  Generalization generalize(const std::vector<Example>& examples,
                            const Query& query) const override {
    check_inputs(*this, examples, query);
    return retarget(examples, 0, query);
  }
  std::vector<std::pair<int, double>> blend(const std::vector<Example>&, const Eigen::VectorXd&) const override {
    return {{0, 1.0}};
  }

 private:
  std::string id_;
  dmp::Formulation formulation_;
};

/// A method that plans from a database of farthest-point samples (as conventional-db: M from 2
/// to the grid's size, 9 by default) as the weighted sum of its examples' relative-formulation
/// parameters (combine), with weights that depend on the target alone: the subclass says which.
class WeightedDatabase : public Method {
 public:
  dmp::Formulation formulation() const override { return dmp::Formulation::kRelative; }
  int examples_required() const override { return 0; }
  bool takes_db_size() const override { return true; }
  int default_db_size() const override { return 9; }
  void check_db_size(int db_size, int n_targets) const override { check_db_size_in(*this, db_size, 2, n_targets); }
  std::vector<int> demos(const Grid& grid, int db_size) const override { return farthest_point_targets(grid, db_size); }
  Generalization generalize(const std::vector<Example>& examples, const Query& query) const override;
  std::vector<std::pair<int, double>> blend(const std::vector<Example>& examples,
                                            const Eigen::VectorXd& target) const override;

 protected:
  /// The example weights at `target`, summing to 1.
  virtual Eigen::VectorXd weights(const std::vector<Example>& examples, const Eigen::VectorXd& target) const = 0;
  /// How the rule makes its parameters, for messages ("conditioned", "regressed").
  virtual std::string rule() const = 0;
};

}  // namespace furrow::generalize::detail
