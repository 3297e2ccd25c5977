#pragma once
/// \file metrics.h
/// The paper's performance indices (Section IV.B.1, Eqs. 9-12).

#include <Eigen/Core>

namespace furrow::metrics {

/// Normalised Position Error, Eq. (9):
///   NPE = 1/N * 1/|g - y0| * sum_i |p(i) - p_m(i)|,
/// with g and y0 the last and first recorded positions. Both are (N x d) position samples at the
/// same instants (rows). Returns NaN when the recorded motion has no displacement (|g - y0| = 0).
double npe(const Eigen::MatrixXd& computed, const Eigen::MatrixXd& recorded);

/// Human-Likeness Index, Eq. (10): RMS over samples of |a_r(i)| - |a_c(i)|, with accelerations
/// from second differences of both (N x d) position tracks sampled at period dt [s]
/// (the same operator for both). Units: position units / s^2.
double hli(const Eigen::MatrixXd& computed, const Eigen::MatrixXd& recorded, double dt);

/// Database Building Time, Eq. (11), read as (demonstrations in the database) x (mean time to
/// record one demonstration over the whole session) [same unit as the mean time].
double dbt(int n_demos_in_database, double mean_recording_time);

/// Success rate, Eq. (12): 100 * n_success / n_total [%]. NaN for n_total = 0.
double success_rate(int n_success, int n_total);

/// Resample (N x d) rows on a uniform grid to n_out rows on the same normalised time span
/// [0, 1], linearly. Used to compare a plan and a recording of different durations sample by
/// sample (phase-aligned).
Eigen::MatrixXd resample(const Eigen::MatrixXd& samples, int n_out);

}  // namespace furrow::metrics
