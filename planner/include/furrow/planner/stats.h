#pragma once
/// \file stats.h
/// Descriptive statistics and the paired comparison of the paper (Sec. IV.B.2): mean and SD over
/// the 25 targets, Wilcoxon paired-sample (signed-rank) test, Bonferroni correction
/// p < 0.05 / N_c, where N_c is the number of comparisons.
///
/// Wilcoxon signed-rank test (Wilcoxon 1945; Hollander & Wolfe, Nonparametric Statistical
/// Methods, Sec. 3.1), two-sided, for paired samples x, y of length n:
///   d_i = x_i - y_i,
///   zero differences are dropped (Wilcoxon's method, the default) or ranked and then dropped
///   (Pratt 1959); n_eff is the number of nonzero d_i,
///   R_i = rank of |d_i| among the ranked |d|, tied values get the average of their ranks,
///   W+ = sum_{d_i > 0} R_i,   W- = sum_{d_i < 0} R_i,   T = min(W+, W-).
/// Under H0 (d symmetric about 0) each nonzero d_i is positive with probability 1/2.
///
/// p-value, exact (n_eff <= kExactMaxN, no ties among |d|, and no zeros when Pratt is used):
/// W+ is the sum of a uniformly random subset of the ranks {1..n_eff}, so
///   P(W+ = w) = c_n(w) / 2^n,   c_k(w) = c_{k-1}(w) + c_{k-1}(w - k),   c_0 = [1],
/// and p = min(1, 2 P(W+ <= T)), which equals P(min(W+, W-) <= T) exactly.
///
/// p-value, normal approximation (otherwise), with tie and continuity corrections:
///   mu    = n(n+1)/4,
///   sigma^2 = n(n+1)(2n+1)/24 - sum_j (t_j^3 - t_j)/48,   t_j = size of the j-th tie group,
///   z     = (T - mu + 0.5) / sigma,   p = min(1, 2 Phi(z)).
/// With Pratt, n counts the zeros too and mu, sigma^2 lose the zeros' ranks 1..n_0 (Cureton
/// 1967): mu -= n_0(n_0+1)/4, sigma^2 -= n_0(n_0+1)(2n_0+1)/24; ties are those among the nonzero
/// |d|. This is the normal approximation of scipy.stats.wilcoxon(method="approx", correction=True).
///
/// Ties are exact floating-point equality of |d_i|; no tolerance is applied.

#include <cstdint>
#include <vector>

namespace furrow::stats {

/// Largest n_eff for which the exact null distribution of W+ is used [-].
inline constexpr int kExactMaxN = 25;

/// Largest n for which signed_rank_counts() is representable in uint64 [-].
inline constexpr int kCountsMaxN = 63;

/// Arithmetic mean of `x` (n >= 1) [units of x]. Throws furrow::Error if empty or non-finite.
double mean(const std::vector<double>& x);

/// Sample standard deviation sqrt(sum (x_i - mean)^2 / (n - 1)) of `x` (n >= 2) [units of x].
/// Throws furrow::Error if n < 2 or any entry is non-finite.
double standard_deviation(const std::vector<double>& x);

/// Standard normal CDF Phi(z) = erfc(-z / sqrt(2)) / 2 [-]; accurate in the lower tail.
double normal_cdf(double z);

/// How zero differences d_i = 0 enter the signed-rank test.
enum class ZeroMethod {
  kWilcox,  ///< drop zeros before ranking (Wilcoxon 1945; scipy "wilcox"), the default
  kPratt,   ///< rank zeros with the rest, then drop their ranks (Pratt 1959; scipy "pratt")
};

/// How the p-value is computed.
enum class PValueMethod {
  kAuto,    ///< exact when allowed (see file docstring), else normal; only valid as a request
  kExact,   ///< exact null distribution by dynamic programming
  kNormal,  ///< normal approximation with tie and continuity corrections
};

/// "auto", "exact" or "normal".
const char* to_string(PValueMethod method);

/// Options of wilcoxon_signed_rank().
struct WilcoxonOptions {
  ZeroMethod zero_method = ZeroMethod::kWilcox;
  /// kExact throws furrow::Error when ties (or, with Pratt, zeros) make it invalid,
  /// or when n_eff > kCountsMaxN.
  PValueMethod p_value_method = PValueMethod::kAuto;
};

/// Result of a two-sided Wilcoxon signed-rank test.
struct WilcoxonResult {
  double statistic = 0.0;  ///< T = min(W+, W-) [rank sum]
  double w_plus = 0.0;     ///< W+, sum of ranks of positive d_i [rank sum]
  double w_minus = 0.0;    ///< W-, sum of ranks of negative d_i [rank sum]
  int n_eff = 0;           ///< number of nonzero differences [-]
  int n_zero = 0;          ///< number of zero differences (dropped or Pratt-ranked) [-]
  bool has_ties = false;   ///< true if two nonzero |d_i| are equal [-]
  double z = 0.0;          ///< continuity-corrected z of the normal method; NaN when exact [-]
  double p_value = 1.0;    ///< two-sided p-value in [0, 1] [-]
  PValueMethod method = PValueMethod::kExact;  ///< kExact or kNormal, never kAuto
};

/// Two-sided Wilcoxon signed-rank test of paired samples `x`, `y` (n each, n >= 0) on
/// d = x - y. If every d_i is zero (n_eff = 0, or n = 0) there is no evidence against H0:
/// p = 1, T = W+ = W- = 0, method kExact. Throws furrow::Error if the lengths differ or any
/// entry is non-finite.
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y,
                                    const WilcoxonOptions& options = {});

/// Same test on given differences `d` (n) = x - y.
WilcoxonResult wilcoxon_signed_rank_differences(const std::vector<double>& d,
                                                const WilcoxonOptions& options = {});

/// Null distribution counts c_n(w), w = 0..n(n+1)/2, of W+ for n untied ranks 1..n: the
/// number of subsets of {1..n} with sum w (n(n+1)/2 + 1 entries; they sum to 2^n).
/// Throws furrow::Error unless 0 <= n <= kCountsMaxN.
std::vector<std::uint64_t> signed_rank_counts(int n);

/// Exact lower tail P(W+ <= w) for n untied ranks [-]; 0 for w < 0, 1 for w >= n(n+1)/2.
/// Throws furrow::Error unless 0 <= n <= kCountsMaxN.
double exact_signed_rank_cdf(int n, double w);

/// Bonferroni per-comparison threshold alpha / n_comparisons [-] (paper: 0.05 / N_c).
/// Throws furrow::Error unless 0 < alpha <= 1 and n_comparisons >= 1.
double bonferroni_threshold(double alpha, int n_comparisons);

/// Bonferroni-adjusted p-value min(1, p * n_comparisons) [-].
/// Throws furrow::Error unless 0 <= p <= 1 and n_comparisons >= 1.
double bonferroni_adjust(double p_value, int n_comparisons);

/// True if p < alpha / n_comparisons (strict, as in the paper), i.e. the comparison stays
/// significant after Bonferroni correction. Same argument checks as above.
bool bonferroni_significant(double p_value, double alpha, int n_comparisons);

}  // namespace furrow::stats
