#include <furrow/planner/error.h>
#include <furrow/planner/stats.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>

namespace furrow::stats {
namespace {

std::string format_double(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void check_finite(const std::vector<double>& v, const char* name, const char* where) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw Error(std::string(where) + ": " + name + "[" + std::to_string(i) +
                  "]: expected a finite number, got " + format_double(v[i]));
    }
  }
}

void check_counts_n(int n, const char* where) {
  if (n < 0 || n > kCountsMaxN) {
    throw Error(std::string(where) + ": expected 0 <= n <= " + std::to_string(kCountsMaxN) +
                ", got n = " + std::to_string(n));
  }
}

void check_n_comparisons(int n_comparisons, const char* where) {
  if (n_comparisons < 1) {
    throw Error(std::string(where) + ": expected n_comparisons >= 1, got " +
                std::to_string(n_comparisons));
  }
}

void check_alpha(double alpha, const char* where) {
  if (!(alpha > 0.0 && alpha <= 1.0)) {
    throw Error(std::string(where) + ": expected 0 < alpha <= 1, got " + format_double(alpha));
  }
}

void check_p_value(double p_value, const char* where) {
  if (!(p_value >= 0.0 && p_value <= 1.0)) {
    throw Error(std::string(where) + ": expected 0 <= p_value <= 1, got " + format_double(p_value));
  }
}

}  // namespace

double mean(const std::vector<double>& x) {
  if (x.empty()) throw Error("mean: expected at least 1 value, got 0");
  check_finite(x, "x", "mean");
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double standard_deviation(const std::vector<double>& x) {
  if (x.size() < 2) {
    throw Error("standard_deviation: expected at least 2 values, got " + std::to_string(x.size()));
  }
  check_finite(x, "x", "standard_deviation");

  // two-pass: centre first, then sum squares (no cancellation of a large mean)
  const double m = mean(x);
  double sum_sq = 0.0;
  for (double v : x) sum_sq += (v - m) * (v - m);
  return std::sqrt(sum_sq / static_cast<double>(x.size() - 1));
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

const char* to_string(PValueMethod method) {
  switch (method) {
    case PValueMethod::kAuto:
      return "auto";
    case PValueMethod::kExact:
      return "exact";
    case PValueMethod::kNormal:
      return "normal";
  }
  return "unknown";
}

std::vector<std::uint64_t> signed_rank_counts(int n) {
  check_counts_n(n, "signed_rank_counts");
  const int w_max = n * (n + 1) / 2;
  std::vector<std::uint64_t> c(static_cast<std::size_t>(w_max) + 1, 0);
  c[0] = 1;

  // add rank k to the set: c_k(w) = c_{k-1}(w) + c_{k-1}(w - k), in place from the top
  for (int k = 1; k <= n; ++k) {
    const int w_top = k * (k + 1) / 2;
    for (int w = w_top; w >= k; --w) c[w] += c[w - k];
  }
  return c;
}

double exact_signed_rank_cdf(int n, double w) {
  check_counts_n(n, "exact_signed_rank_cdf");
  if (std::isnan(w)) throw Error("exact_signed_rank_cdf: expected a number w, got nan");
  const int w_max = n * (n + 1) / 2;
  if (w < 0.0) return 0.0;
  if (w >= static_cast<double>(w_max)) return 1.0;

  // sum the counts up to floor(w), divide by 2^n (exact in double up to n = 53)
  const std::vector<std::uint64_t> c = signed_rank_counts(n);
  const int w_floor = static_cast<int>(std::floor(w));
  std::uint64_t below = 0;
  for (int v = 0; v <= w_floor; ++v) below += c[v];
  return std::ldexp(static_cast<double>(below), -n);
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y,
                                    const WilcoxonOptions& options) {
  if (x.size() != y.size()) {
    throw Error("wilcoxon_signed_rank: expected y of length " + std::to_string(x.size()) +
                " (same as x), got " + std::to_string(y.size()));
  }
  check_finite(x, "x", "wilcoxon_signed_rank");
  check_finite(y, "y", "wilcoxon_signed_rank");

  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  return wilcoxon_signed_rank_differences(d, options);
}

WilcoxonResult wilcoxon_signed_rank_differences(const std::vector<double>& d,
                                                const WilcoxonOptions& options) {
  check_finite(d, "d", "wilcoxon_signed_rank");
  const bool pratt = options.zero_method == ZeroMethod::kPratt;

  // select the differences to rank: all of them (Pratt) or the nonzero ones (Wilcoxon)
  WilcoxonResult r;
  std::vector<double> ranked;
  ranked.reserve(d.size());
  for (double di : d) {
    if (di == 0.0) ++r.n_zero;
    if (di != 0.0 || pratt) ranked.push_back(di);
  }
  r.n_eff = static_cast<int>(d.size()) - r.n_zero;
  const int n = static_cast<int>(ranked.size());  // ranks 1..n are handed out

  // no nonzero difference: W+ = W- = 0 with probability 1, p = min(1, 2 * 1) = 1
  if (r.n_eff == 0) {
    r.z = std::numeric_limits<double>::quiet_NaN();
    r.p_value = 1.0;
    r.method = PValueMethod::kExact;
    return r;
  }

  // sort |d| and give each tie group the average of its ranks; collect sum(t^3 - t)
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&ranked](int a, int b) { return std::fabs(ranked[a]) < std::fabs(ranked[b]); });
  double tie_term = 0.0;  // sum over tie groups of nonzero |d| of (t^3 - t)
  for (int begin = 0; begin < n;) {
    const double a = std::fabs(ranked[order[begin]]);
    int end = begin + 1;
    while (end < n && std::fabs(ranked[order[end]]) == a) ++end;
    const double t = static_cast<double>(end - begin);
    const double average_rank = 0.5 * static_cast<double>(begin + 1 + end);  // of begin+1..end
    for (int k = begin; k < end; ++k) {
      const double dk = ranked[order[k]];
      if (dk > 0.0) r.w_plus += average_rank;
      if (dk < 0.0) r.w_minus += average_rank;
    }
    if (end - begin > 1 && a != 0.0) {
      tie_term += t * t * t - t;
      r.has_ties = true;
    }
    begin = end;
  }
  r.statistic = std::min(r.w_plus, r.w_minus);

  // choose the p-value method
  const bool zeros_ranked = pratt && r.n_zero > 0;
  const bool exact_allowed = !r.has_ties && !zeros_ranked;
  PValueMethod method = options.p_value_method;
  if (method == PValueMethod::kAuto) {
    method =
        (exact_allowed && r.n_eff <= kExactMaxN) ? PValueMethod::kExact : PValueMethod::kNormal;
  }
  if (method == PValueMethod::kExact && !exact_allowed) {
    throw Error(std::string("wilcoxon_signed_rank: exact p-value requested, but ") +
                (r.has_ties ? "|d| has ties" : "zeros are ranked (Pratt)") +
                "; expected untied nonzero differences");
  }
  if (method == PValueMethod::kExact && r.n_eff > kCountsMaxN) {
    throw Error("wilcoxon_signed_rank: exact p-value requested, expected n_eff <= " +
                std::to_string(kCountsMaxN) + ", got " + std::to_string(r.n_eff));
  }
  r.method = method;

  // exact: p = min(1, 2 P(W+ <= T)) from the subset-sum counts
  if (method == PValueMethod::kExact) {
    r.z = std::numeric_limits<double>::quiet_NaN();
    r.p_value = std::min(1.0, 2.0 * exact_signed_rank_cdf(r.n_eff, r.statistic));
    return r;
  }

  // normal: mean and tie-corrected variance of W+ (Pratt: minus the zeros' ranks 1..n_0)
  const double nd = static_cast<double>(n);
  const double n0 = static_cast<double>(zeros_ranked ? r.n_zero : 0);
  const double mu = (nd * (nd + 1.0) - n0 * (n0 + 1.0)) / 4.0;
  const double var =
      (nd * (nd + 1.0) * (2.0 * nd + 1.0) - n0 * (n0 + 1.0) * (2.0 * n0 + 1.0)) / 24.0 -
      tie_term / 48.0;
  const double sigma = std::sqrt(var);

  // continuity correction towards mu; T <= mu, so the lower tail is the smaller one
  r.z = (r.statistic - mu + 0.5) / sigma;
  r.p_value = std::min(1.0, 2.0 * normal_cdf(r.z));
  return r;
}

double bonferroni_threshold(double alpha, int n_comparisons) {
  check_alpha(alpha, "bonferroni_threshold");
  check_n_comparisons(n_comparisons, "bonferroni_threshold");
  return alpha / static_cast<double>(n_comparisons);
}

double bonferroni_adjust(double p_value, int n_comparisons) {
  check_p_value(p_value, "bonferroni_adjust");
  check_n_comparisons(n_comparisons, "bonferroni_adjust");
  return std::min(1.0, p_value * static_cast<double>(n_comparisons));
}

bool bonferroni_significant(double p_value, double alpha, int n_comparisons) {
  check_p_value(p_value, "bonferroni_significant");
  return p_value < bonferroni_threshold(alpha, n_comparisons);
}

}  // namespace furrow::stats
