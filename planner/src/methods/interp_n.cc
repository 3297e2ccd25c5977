// interp-n: the paper's suggested extension of Eq. (8) to a grid of demonstrations (Sec. IV.C.1).
#include "common.h"

#include <cmath>
#include <algorithm>

#include "furrow/planner/error.h"

namespace furrow::generalize {
namespace {

using namespace detail;

/// interp-n: piecewise multilinear interpolation of relative weights (and tau and orientation)
/// over the examples' target grid, the paper's proposed extension of Eq. (8) to more demos and to
/// a nonlinear dependence on the target (Sec. IV.C.1). The examples' targets must form a full
/// tensor grid over the coordinates that vary (1 to 3 of them); the query's cell is the grid
/// interval containing it on each axis (the outermost interval beyond the grid: extrapolation,
/// flagged). With 2 examples on a line this is proposed-2's projection weight.
class InterpN : public Method {
 public:
  std::string id() const override { return "interp-n"; }
  dmp::Formulation formulation() const override { return dmp::Formulation::kRelative; }
  int examples_required() const override { return 0; }
  bool takes_db_size() const override { return true; }
  int default_db_size() const override { return 4; }
  void check_db_size(int db_size, int) const override {
    if (db_size != 4 && db_size != 9) throw Error(id() + ": db_size " + std::to_string(db_size) + " must be 4 or 9");
  }
  /// The sub-grid of rows and columns {0, last} (4) or {0, middle, last} (9).
  std::vector<int> demos(const Grid& grid, int db_size) const override {
    const auto lines = [&](int n) { return db_size == 4 ? std::vector<int>{0, n - 1} : std::vector<int>{0, n / 2, n - 1}; };
    std::vector<int> ids;
    for (int r : lines(grid.rows)) {
      for (int c : lines(grid.columns)) ids.push_back(r * grid.columns + c);
    }
    return ids;
  }
  Generalization generalize(const std::vector<Example>& examples,
                            const Query& query) const override {
    check_inputs(*this, examples, query);
    bool extrapolated = false;
    const std::vector<std::pair<int, double>> corners = cell(examples, query.target, &extrapolated);
    Generalization out = combine(examples, corners, query, id() + ": interpolated");
    out.extrapolated = extrapolated;
    if (out.extrapolated) out.warnings.push_back("target outside the demonstrated grid: extrapolating");
    return out;
  }
  std::vector<std::pair<int, double>> blend(const std::vector<Example>& examples,
                                            const Eigen::VectorXd& target) const override {
    return cell(examples, target, nullptr);
  }

 private:
  /// The corners of the grid cell holding `target` and their multilinear weights; sets
  /// `*extrapolated` when the target lies outside the grid.
  std::vector<std::pair<int, double>> cell(const std::vector<Example>& examples, const Eigen::VectorXd& target,
                                           bool* extrapolated) const {
    const Eigen::Index dims = target.size();
    // grid axes: coordinates whose example values differ
    std::vector<Eigen::Index> axes;
    std::vector<std::vector<double>> values;
    for (Eigen::Index c = 0; c < dims; ++c) {
      std::vector<double> v;
      for (const Example& e : examples) v.push_back(e.target(c));
      std::sort(v.begin(), v.end());
      std::vector<double> unique;
      for (double x : v) {
        if (unique.empty() || x - unique.back() > kGridTol) unique.push_back(x);
      }
      if (unique.size() > 1) {
        axes.push_back(c);
        values.push_back(unique);
      }
    }
    size_t cells = 1;
    for (const auto& v : values) cells *= v.size();
    if (cells != examples.size()) {
      throw Error(id() + ": the " + std::to_string(examples.size()) +
                  " demonstrations' targets do not form a full grid (" + std::to_string(cells) +
                  " grid points)");
    }
    // the cell and the weight along each axis
    std::vector<size_t> lower(axes.size());
    std::vector<double> frac(axes.size());
    for (size_t a = 0; a < axes.size(); ++a) {
      const std::vector<double>& v = values[a];
      const double x = target(axes[a]);
      size_t i = 0;
      while (i + 2 < v.size() && x > v[i + 1]) ++i;
      lower[a] = i;
      frac[a] = (x - v[i]) / (v[i + 1] - v[i]);
      if (extrapolated && (frac[a] < -kRangeTol || frac[a] > 1.0 + kRangeTol)) *extrapolated = true;
    }
    // corners of the cell and their multilinear weights
    std::vector<std::pair<int, double>> corners;
    for (size_t mask = 0; mask < (size_t{1} << axes.size()); ++mask) {
      double w = 1.0;
      Eigen::VectorXd corner = examples.front().target;
      for (size_t a = 0; a < axes.size(); ++a) {
        const bool upper = (mask >> a) & 1u;
        corner(axes[a]) = values[a][lower[a] + (upper ? 1 : 0)];
        w *= upper ? frac[a] : 1.0 - frac[a];
      }
      int found = -1;
      for (size_t e = 0; e < examples.size(); ++e) {
        bool same = true;
        for (size_t a = 0; a < axes.size(); ++a) {
          same = same && std::abs(examples[e].target(axes[a]) - corner(axes[a])) <= kGridTol;
        }
        if (same) found = static_cast<int>(e);
      }
      corners.push_back({found, w});
    }
    return corners;
  }

  static constexpr double kGridTol = 1e-6;  // targets closer than this share a grid line [m]
};

}  // namespace

std::unique_ptr<Method> interp_n() { return std::make_unique<InterpN>(); }

}  // namespace furrow::generalize
