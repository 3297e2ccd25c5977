#include "furrow/planner/trajectory.h"

#include <algorithm>

#include "furrow/planner/error.h"

namespace furrow {

int Trajectory::orientation_column() const {
  static const char* const kQuat[4] = {"qw", "qx", "qy", "qz"};
  int found = 0;
  for (const char* q : kQuat) found += std::count(names.begin(), names.end(), q) > 0;
  if (found == 0) return -1;
  const auto w = std::find(names.begin(), names.end(), "qw");
  const int c = static_cast<int>(w - names.begin());
  bool in_order = found == 4 && c + 4 <= n_columns();
  for (int i = 0; in_order && i < 4; ++i) in_order = names[c + i] == kQuat[i];
  if (!in_order) {
    throw Error("columns: an orientation needs the four consecutive columns qw,qx,qy,qz");
  }
  return c;
}

std::vector<int> Trajectory::position_columns() const {
  const int oc = orientation_column();
  std::vector<int> columns;
  for (int c = 0; c < n_columns(); ++c) {
    if (oc < 0 || c < oc || c >= oc + 4) columns.push_back(c);
  }
  return columns;
}

Trajectory Trajectory::rows(int first, int last) const {
  Trajectory out;
  out.names = names;
  out.t = t.segment(first, last - first + 1).array() - t(first);
  out.values = values.middleRows(first, last - first + 1);
  return out;
}

}  // namespace furrow
