#pragma once
/// \file generalize.h
/// Generalisation methods: turn fitted demonstrations into a DMP for a new target.
///
/// Each method is one file in planner/src/methods/ holding one class behind `Method`: its id,
/// which demonstrations of the task's target grid it plans from (and so how many count toward
/// DBT, Eq. 11), the database size it accepts, the formulation its examples are fitted with, and
/// its planning rule. planner/src/methods/registry.cc lists them; it is the only place that
/// names a method. A method is given the examples it picked (fitted with its `formulation()`)
/// and a query, and returns the DMP to roll out, with the warnings and flags it raised.
///
/// | id              | examples | rule |
/// |-----------------|----------|------|
/// | conventional-1  | 1        | Ijspeert: same weights, new y0 and g; f scales with x(g - y0) (Eq. 2) |
/// | conventional-db | M >= 1   | the example whose target is nearest (Euclidean) to the query's, then as conventional-1 |
/// | proposed-2      | 2        | relative weights, Eq. (8) per DoF: w(g) = w0 + (w2 - w0)/(g2 - g0) (g - g0) |
/// | pastor2009-1    | 1        | Hoffmann/Pastor 2009: same weights, new y0 and g, no (g - y0) amplification |
/// | interp-n        | N (grid) | relative weights, tau and orientation interpolated multilinearly over the demos' target grid |
/// | promp           | M >= 2   | ProMP (Paraschos 2013): a Gaussian over the demos' parameters and targets, conditioned on the target |
/// | contextual-dmp  | M >= 2   | the parameters regressed on the target by a Gaussian process (contextual DMPs, Stulp 2013) |
///
/// Weight lambda. Eq. (8) gives every position DoF its own weight
/// lambda_d = (g_d - g0_d) / (g2_d - g0_d). What has no coordinate of its own (the orientation goal
/// when the query does not give one, tau, and a DoF whose two demo goals coincide) uses the
/// lambda of the query target projected onto the line through the two example targets:
/// lambda = (t - t0).(t2 - t0) / |t2 - t0|^2. A DoF with g2 == g0 therefore interpolates with that
/// projected lambda (psi0 when the two targets coincide too), and says so in a warning.
/// "Coincide" means closer than kSameGoalTol: the goal of a fixed pose (a tool rack, home)
/// differs between two human demonstrations only by the hand's repeatability, and Eq. (8) would
/// divide by that noise, turning millimetres of jitter into arbitrarily large weights.
/// Targets outside the demonstrated range are extrapolated (never clipped) and flagged.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "furrow/planner/dmp.h"

namespace furrow::generalize {

/// Two demonstrations' goals closer than this on a DoF coincide for Eq. (8) [m]: about 3 SD of
/// a person's repeatability when returning to a fixed pose (3 mm), rounded up.
inline constexpr double kSameGoalTol = 0.01;

/// A fitted demonstration, labelled by the task target it was demonstrated for.
struct Example {
  Eigen::VectorXd target;  ///< task target of the demo (n_target), e.g. (x, y, z) [m]
  dmp::DmpParams dmp;      ///< fitted with the method's formulation
};

/// What to plan for.
struct Query {
  Eigen::VectorXd target;  ///< new task target (n_target), same space as Example::target
  Eigen::VectorXd y0;      ///< start of the position DoFs (n_dofs)
  Eigen::VectorXd g;       ///< goal of the position DoFs (n_dofs)
  std::optional<Eigen::Quaterniond> q0;  ///< start orientation; default: the example's
  std::optional<Eigen::Quaterniond> qg;  ///< goal orientation; default: method-specific
  /// The motion's start and goal do not depend on the target (a fixed pose to a fixed pose): the
  /// new start and goal differ from the demonstrated ones by the demonstrator's jitter only, so
  /// the forcing term keeps its demonstrated amplitude instead of being rescaled by
  /// (g - y0) / (g - y0)_demo (which would amplify that jitter where g - y0 is small).
  bool fixed = false;
};

/// A planned DMP and what the method had to say about it.
struct Generalization {
  dmp::DmpParams dmp;                 ///< ready to roll out
  std::vector<std::string> warnings;  ///< coinciding demos, extrapolation, a mirrored shape, ...
  /// Where the rule has a defined fallback, applied as documented: proposed-2's DoFs whose two
  /// demonstrations end alike (Eq. 8's denominator vanishes there, so the projection weight is
  /// used). Expected on every task, so counted rather than warned.
  std::vector<std::string> notes;
  bool extrapolated = false;          ///< the query target lies outside the demonstrated range
  std::vector<int> examples_used;     ///< indices into the examples given
};

/// A task's demonstration grid, the targets a method picks its demonstrations from: rows x
/// columns targets, row-major (id = row * columns + column).
struct Grid {
  int rows = 0, columns = 0;
  std::vector<Eigen::VectorXd> targets;  ///< by id
  int middle = 0;                        ///< the middle target's id
  std::array<int, 2> boundary{{0, 0}};   ///< the two boundary targets of the paper's method
  int size() const { return static_cast<int>(targets.size()); }
};

/// Target ids of a k-demo database: farthest-point sampling on the grid from the middle target
/// (k = 1 is the middle target, k = size the whole grid); among equally far candidates the
/// lowest id wins. Deterministic.
std::vector<int> farthest_point_targets(const Grid& grid, int k);

/// One generalisation method.
class Method {
 public:
  virtual ~Method() = default;
  /// The method id, e.g. "proposed-2".
  virtual std::string id() const = 0;
  /// Formulation its examples must be fitted with.
  virtual dmp::Formulation formulation() const = 0;
  /// Number of examples it needs, or 0 for "one or more".
  virtual int examples_required() const = 0;

  /// Whether it plans from a database whose size a suite chooses (`db_size`).
  virtual bool takes_db_size() const { return false; }
  /// The database size when none is given (0: the method takes none).
  virtual int default_db_size() const { return 0; }
  /// Throws furrow::Error when `db_size` is not one it can use on a grid of `n_targets`.
  virtual void check_db_size(int db_size, int n_targets) const;
  /// The label of the method in every file: its id, then "/<db_size>" when it takes one.
  std::string label(int db_size) const;
  /// The target ids of the demonstrations it plans from on `grid`.
  virtual std::vector<int> demos(const Grid& grid, int db_size) const = 0;
  /// How many demonstrations it needs recorded (DBT, Eq. 11): those it plans from.
  virtual int demos_recorded(const Grid& grid, int db_size) const { return static_cast<int>(demos(grid, db_size).size()); }

  /// Plan for `query`. Throws furrow::Error for a wrong number of examples, mismatched examples
  /// (DoFs, kernels, formulation) or a query of the wrong size.
  virtual Generalization generalize(const std::vector<Example>& examples,
                                    const Query& query) const = 0;
  /// How the method combines its examples for `target` by the target alone (what it does where
  /// a value has no goal coordinate of its own): (example index, weight) pairs, weights summing
  /// to 1. Used to carry a demonstrated configuration, e.g. the joint goal of a joint-space move.
  virtual std::vector<std::pair<int, double>> blend(const std::vector<Example>& examples,
                                                    const Eigen::VectorXd& target) const = 0;
};

/// The ids make_method accepts, in the registry's order.
std::vector<std::string> method_ids();
/// A method by id; throws furrow::Error listing the valid ids.
std::unique_ptr<Method> make_method(const std::string& id);
/// Whether `id` is a registered method.
bool is_method(const std::string& id);
/// The same, shared and made once per id (methods hold no state).
const Method& method(const std::string& id);

/// Projection weight of `target` on the line from t0 to t2 (0 at t0, 1 at t2), unclipped.
/// Returns 0 when t0 == t2.
double projection_weight(const Eigen::VectorXd& t0, const Eigen::VectorXd& t2,
                         const Eigen::VectorXd& target);

}  // namespace furrow::generalize
