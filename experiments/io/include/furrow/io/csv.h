#pragma once
/// \file csv.h
/// Trajectory CSV files: a header `t,<column names>` and one uniformly spaced sample per row.

#include <string>
#include <vector>

#include "furrow/planner/trajectory.h"

namespace furrow::io {

/// Minimum number of samples a demonstration file must hold.
inline constexpr int kMinCsvSamples = 10;
/// Largest relative deviation of a time step from the first one that still counts as uniform
/// (spreadsheet exports round times; 1e-3 of a step is far above that rounding and far below a
/// missing or doubled sample).
inline constexpr double kUniformStepRelTol = 1e-3;

/// Reads and validates a trajectory CSV. Throws furrow::Error naming the file, the line and the
/// column, and the bad value, for: a missing file, a bad header (first column must be `t`,
/// names unique), a ragged row, a non-numeric or non-finite cell, non-increasing or non-uniform
/// `t`, or fewer than kMinCsvSamples samples.
Trajectory read_trajectory_csv(const std::string& path);

/// Writes `t,<names>` and the samples, each number in its shortest exact (round-trip) form.
/// The file appears atomically (written to a temporary name, then renamed); `sync` as below.
void write_trajectory_csv(const std::string& path, const Trajectory& trajectory, bool sync = true);

/// Writes `text` to `path` atomically: a new temporary file in the same folder (O_EXCL,
/// O_NOFOLLOW), fsync'ed, renamed over `path`, the folder fsync'ed (`sync` false: no fsync, for
/// many files that one syncfs then makes durable). Throws furrow::Error naming the path when the
/// folder is missing or not writable, the disk is full, or `path` is a symbolic link.
void write_file_atomically(const std::string& path, const std::string& text, bool sync = true);

/// Whether `path` names an existing file or folder; false, never an exception, for a path the
/// system cannot even look up (a name too long, a component that is a file).
bool path_exists(const std::string& path);

/// `s` without leading and trailing spaces, tabs, CRs and LFs.
std::string trim(const std::string& s);

/// The pieces of `s` between the separators `sep` (a trailing separator adds no empty piece).
std::vector<std::string> split(const std::string& s, char sep);

/// `items` with `sep` between them.
std::string join(const std::vector<std::string>& items, const std::string& sep);

/// Shortest decimal text that parses back to exactly `value`.
std::string format_double(double value);

}  // namespace furrow::io
