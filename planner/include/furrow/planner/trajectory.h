#pragma once
/// \file trajectory.h
/// A sampled multi-DoF trajectory: the plain data type that flows between demos, DMPs and files.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace furrow {

/// Uniformly sampled trajectory. Column j of `values` is the DoF named `names[j]`.
/// Orientation, when present, is the four consecutive columns named qw, qx, qy, qz (unit
/// quaternion, scalar first); every other column is a position-like DoF (for a tool frame: metres).
struct Trajectory {
  Eigen::VectorXd t;               ///< sample times (n_samples) [s], strictly increasing, uniform
  Eigen::MatrixXd values;          ///< samples (n_samples x n_columns)
  std::vector<std::string> names;  ///< column names (n_columns)

  int n_samples() const { return static_cast<int>(t.size()); }
  int n_columns() const { return static_cast<int>(names.size()); }
  /// Sample period [s] (requires n_samples >= 2).
  double dt() const { return (t(t.size() - 1) - t(0)) / static_cast<double>(t.size() - 1); }
  /// Duration t_last - t_first [s].
  double duration() const { return t(t.size() - 1) - t(0); }
  /// Index of the `qw` column of a qw,qx,qy,qz block, or -1 if the trajectory has none.
  /// Throws furrow::Error if some but not all four names are present, or out of order.
  int orientation_column() const;
  /// Indices of the position-like columns (every column outside the quaternion block).
  std::vector<int> position_columns() const;
  /// Samples first..last (inclusive), their time starting at 0.
  Trajectory rows(int first, int last) const;
};

}  // namespace furrow
