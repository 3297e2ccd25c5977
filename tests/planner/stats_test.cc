// Tests of furrow::stats against closed forms, brute-force enumeration and published examples.
#include <furrow/planner/error.h>
#include <furrow/planner/stats.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace furrow::stats {
namespace {

// exact p-values are dyadic rationals k / 2^n, computed exactly in double on both code paths
constexpr double kExactTol = 1e-15;
// published p-values are printed with ~16 significant digits
constexpr double kPublishedTol = 1e-14;
// closed-form (hand-computed) normal approximations, evaluated with erfc
constexpr double kClosedFormTol = 1e-12;
// |p_exact - p_normal| over every attainable T at n = 25 is at most 0.0066 (computed offline)
constexpr double kNormalApproxTol = 0.01;
// descriptive statistics of small exact data
constexpr double kMomentTol = 1e-12;

constexpr unsigned kSeed = 42;
constexpr int kNumRandomCases = 2000;

// differences (sign_i * i), i = 1..n, with sign_i = +1 where bit i-1 of `mask` is set
std::vector<double> signed_ranks(int n, std::uint32_t mask) {
  std::vector<double> d(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double magnitude = static_cast<double>(i + 1);
    d[static_cast<std::size_t>(i)] = ((mask >> i) & 1u) ? magnitude : -magnitude;
  }
  return d;
}

TEST(Moments, MeanAndSampleStandardDeviationOfClassicData) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, sum of squared deviations 32, sample SD sqrt(32 / 7)
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_NEAR(mean(x), 5.0, kMomentTol);
  EXPECT_NEAR(standard_deviation(x), std::sqrt(32.0 / 7.0), kMomentTol);
}

TEST(Moments, IntegersOneToNMatchClosedForm) {
  // 1..n: mean (n + 1) / 2, sample variance n (n + 1) / 12
  for (int n = 2; n <= 50; ++n) {
    std::vector<double> x;
    for (int i = 1; i <= n; ++i) x.push_back(i);
    const double nd = n;
    EXPECT_NEAR(mean(x), (nd + 1.0) / 2.0, kMomentTol) << "n = " << n;
    EXPECT_NEAR(standard_deviation(x), std::sqrt(nd * (nd + 1.0) / 12.0), kMomentTol)
        << "n = " << n;
  }
}

TEST(Moments, LargeOffsetDoesNotCancel) {
  // two-pass SD: {1e9 + 1, 1e9 + 2, 1e9 + 3} has SD 1 exactly
  const std::vector<double> x = {1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0};
  EXPECT_NEAR(standard_deviation(x), 1.0, kMomentTol);
}

TEST(Moments, BadInputThrows) {
  EXPECT_THROW(mean({}), Error);
  EXPECT_THROW(standard_deviation({1.0}), Error);
  EXPECT_THROW(mean({1.0, std::numeric_limits<double>::quiet_NaN()}), Error);
  EXPECT_THROW(standard_deviation({1.0, std::numeric_limits<double>::infinity()}), Error);
}

TEST(NormalCdf, KnownValuesAndSymmetry) {
  EXPECT_NEAR(normal_cdf(0.0), 0.5, kClosedFormTol);
  // Phi(1.959963984540054) = 0.975 (the two-sided 5% quantile)
  EXPECT_NEAR(normal_cdf(1.959963984540054), 0.975, kClosedFormTol);
  for (double z = -8.0; z <= 8.0; z += 0.25) {
    EXPECT_NEAR(normal_cdf(z) + normal_cdf(-z), 1.0, kClosedFormTol) << "z = " << z;
  }
  // erfc keeps relative accuracy deep in the lower tail: Phi(-10) = 7.6198530241605e-24
  EXPECT_NEAR(normal_cdf(-10.0) / 7.6198530241605269e-24, 1.0, 1e-12);
}

TEST(ExactDistribution, CountsSumToTwoToTheNAndAreSymmetric) {
  for (int n = 0; n <= kExactMaxN; ++n) {
    const std::vector<std::uint64_t> c = signed_rank_counts(n);
    const int w_max = n * (n + 1) / 2;
    ASSERT_EQ(static_cast<int>(c.size()), w_max + 1) << "n = " << n;
    std::uint64_t total = 0;
    for (std::uint64_t v : c) total += v;
    EXPECT_EQ(total, std::uint64_t{1} << n) << "n = " << n;
    for (int w = 0; w <= w_max; ++w) {
      EXPECT_EQ(c[static_cast<std::size_t>(w)], c[static_cast<std::size_t>(w_max - w)])
          << "n = " << n << ", w = " << w;
    }
  }
}

TEST(ExactDistribution, CountsMatchBruteForceSubsetEnumeration) {
  // independent path: enumerate all 2^n subsets of {1..n} and histogram their sums
  for (int n = 0; n <= 16; ++n) {
    const int w_max = n * (n + 1) / 2;
    std::vector<std::uint64_t> brute(static_cast<std::size_t>(w_max) + 1, 0);
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      int sum = 0;
      for (int i = 0; i < n; ++i) {
        if ((mask >> i) & 1u) sum += i + 1;
      }
      ++brute[static_cast<std::size_t>(sum)];
    }
    EXPECT_EQ(signed_rank_counts(n), brute) << "n = " << n;
  }
}

TEST(ExactDistribution, CdfEdgesAndSmallTable) {
  // n = 3: sums of subsets of {1, 2, 3} are 0, 1, 2, 3, 3, 4, 5, 6
  const std::vector<std::uint64_t> expected = {1, 1, 1, 2, 1, 1, 1};
  EXPECT_EQ(signed_rank_counts(3), expected);
  EXPECT_NEAR(exact_signed_rank_cdf(3, 3.0), 5.0 / 8.0, kExactTol);
  EXPECT_NEAR(exact_signed_rank_cdf(3, 3.5), 5.0 / 8.0, kExactTol);
  EXPECT_EQ(exact_signed_rank_cdf(3, -1.0), 0.0);
  EXPECT_EQ(exact_signed_rank_cdf(3, 6.0), 1.0);
  EXPECT_THROW(signed_rank_counts(-1), Error);
  EXPECT_THROW(signed_rank_counts(kCountsMaxN + 1), Error);
}

TEST(Wilcoxon, AllPositiveSmallSamples) {
  // all n differences positive: W+ = n(n+1)/2, T = 0, p = 2 / 2^n
  const WilcoxonResult r5 = wilcoxon_signed_rank_differences({1, 2, 3, 4, 5});
  EXPECT_EQ(r5.w_plus, 15.0);
  EXPECT_EQ(r5.statistic, 0.0);
  EXPECT_EQ(r5.n_eff, 5);
  EXPECT_STREQ(to_string(r5.method), "exact");
  EXPECT_NEAR(r5.p_value, 2.0 / 32.0, kExactTol);  // 0.0625

  const WilcoxonResult r6 = wilcoxon_signed_rank_differences({0.5, 1.5, 2.5, 3.5, 4.5, 5.5});
  EXPECT_EQ(r6.w_plus, 21.0);
  EXPECT_NEAR(r6.p_value, 2.0 / 64.0, kExactTol);  // 0.03125
}

TEST(Wilcoxon, ExactPValueMatchesBruteForceOverSignAssignments) {
  // independent path: for every sign assignment of ranks 1..n, p is the fraction of all 2^n
  // assignments whose min(W+, W-) is <= the observed one
  for (int n = 1; n <= 12; ++n) {
    const int w_max = n * (n + 1) / 2;
    const std::uint32_t n_masks = 1u << n;
    std::vector<int> t_of_mask(n_masks);
    std::vector<int> t_hist(static_cast<std::size_t>(w_max) + 1, 0);
    for (std::uint32_t mask = 0; mask < n_masks; ++mask) {
      int w_plus = 0;
      for (int i = 0; i < n; ++i) {
        if ((mask >> i) & 1u) w_plus += i + 1;
      }
      const int t = std::min(w_plus, w_max - w_plus);
      t_of_mask[mask] = t;
      ++t_hist[static_cast<std::size_t>(t)];
    }
    for (std::uint32_t mask = 0; mask < n_masks; ++mask) {
      int at_least_as_extreme = 0;
      for (int t = 0; t <= t_of_mask[mask]; ++t) at_least_as_extreme += t_hist[t];
      const double p_brute = static_cast<double>(at_least_as_extreme) / n_masks;

      // paired form: y are unrelated integers, x = y + d, so x - y == d exactly
      const std::vector<double> d = signed_ranks(n, mask);
      std::vector<double> x(d.size()), y(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) {
        y[i] = static_cast<double>((7 * i) % 5);
        x[i] = y[i] + d[i];
      }
      const WilcoxonResult r = wilcoxon_signed_rank(x, y);
      ASSERT_EQ(r.method, PValueMethod::kExact);
      EXPECT_EQ(r.statistic, t_of_mask[mask]) << "n = " << n << ", mask = " << mask;
      EXPECT_NEAR(r.p_value, p_brute, kExactTol) << "n = " << n << ", mask = " << mask;
    }
  }
}

TEST(Wilcoxon, FisherZeaMaysExampleFromScipyDocs) {
  // scipy.stats.wilcoxon documentation: Darwin's cross- vs self-fertilised Zea mays height
  // differences (Fisher, The Design of Experiments), default two-sided exact test:
  // statistic 24.0, p-value 0.04125976562499999 (= 2 * 676 / 2^15).
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const WilcoxonResult r = wilcoxon_signed_rank_differences(d);
  EXPECT_EQ(r.n_eff, 15);
  EXPECT_FALSE(r.has_ties);
  EXPECT_EQ(r.statistic, 24.0);  // W- = rank(48) + rank(67) = 10 + 14
  EXPECT_EQ(r.w_minus, 24.0);
  EXPECT_EQ(r.w_plus, 96.0);
  EXPECT_STREQ(to_string(r.method), "exact");
  EXPECT_NEAR(r.p_value, 0.04125976562499999, kPublishedTol);
}

TEST(Wilcoxon, HollanderWolfeDepressionExampleFromRDocs) {
  // Hollander & Wolfe (1973), p. 29, as in R's ?wilcox.test: Hamilton depression scale at the
  // first (x) and second (y) visit. R reports V = 40, one-sided ("greater") p = 0.01953
  // (= 10 / 2^9); the two-sided exact p is twice that, 20 / 512.
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const WilcoxonResult r = wilcoxon_signed_rank(x, y);
  EXPECT_EQ(r.w_plus, 40.0);
  EXPECT_EQ(r.statistic, 5.0);
  EXPECT_NEAR(r.p_value / 2.0, 0.01953, 5e-6);  // R's printed 4 significant digits
  EXPECT_NEAR(r.p_value, 20.0 / 512.0, kExactTol);
}

TEST(Wilcoxon, NormalApproximationWithTiesByHand) {
  // d = {1.5, -2, 2, -3, 4, 4, 4, 5, 0}, Wilcoxon zero method: the 0 is dropped, n = 8.
  //   |d| sorted: 1.5 | 2 2 | 3 | 4 4 4 | 5 -> ranks 1 | 2.5 2.5 | 4 | 6 6 6 | 8
  //   W- = 2.5 + 4 = 6.5, W+ = 36 - 6.5 = 29.5, T = 6.5, ties t = 2 and t = 3 -> exact invalid
  //   mu = 8 * 9 / 4 = 18
  //   sigma^2 = 8 * 9 * 17 / 24 - ((8 - 2) + (27 - 3)) / 48 = 51 - 0.625 = 50.375
  //   z = (6.5 - 18 + 0.5) / sqrt(50.375) = -11 / sqrt(50.375) = -1.549833898087963...
  //   p = 2 Phi(z) = erfc(11 / sqrt(100.75)) = 0.121181388585426... (mpmath, 30 digits)
  const std::vector<double> d = {1.5, -2.0, 2.0, -3.0, 4.0, 4.0, 4.0, 5.0, 0.0};
  const WilcoxonResult r = wilcoxon_signed_rank_differences(d);
  EXPECT_EQ(r.n_eff, 8);
  EXPECT_EQ(r.n_zero, 1);
  EXPECT_TRUE(r.has_ties);
  EXPECT_EQ(r.w_plus, 29.5);
  EXPECT_EQ(r.w_minus, 6.5);
  EXPECT_EQ(r.statistic, 6.5);
  EXPECT_STREQ(to_string(r.method), "normal");
  EXPECT_NEAR(r.z, -1.549833898087963, kClosedFormTol);
  EXPECT_NEAR(r.p_value, 0.121181388585426, kClosedFormTol);

  // exact cannot be forced on tied data
  WilcoxonOptions exact;
  exact.p_value_method = PValueMethod::kExact;
  EXPECT_THROW(wilcoxon_signed_rank_differences(d, exact), Error);
}

TEST(Wilcoxon, PrattZeroMethodByHand) {
  // same d with Pratt: the 0 takes rank 1 and is then dropped, n = 9, n_0 = 1.
  //   ranks 0 | 1.5 | 2 2 | 3 | 4 4 4 | 5 -> (1) | 2 | 3.5 3.5 | 5 | 7 7 7 | 9
  //   W- = 3.5 + 5 = 8.5, W+ = 44 - 8.5 = 35.5, T = 8.5
  //   mu = (9 * 10 - 1 * 2) / 4 = 22
  //   sigma^2 = (9 * 10 * 19 - 1 * 2 * 3) / 24 - 30 / 48 = 71 - 0.625 = 70.375
  //   z = (8.5 - 22 + 0.5) / sqrt(70.375) = -13 / sqrt(70.375) = -1.549651883213589...
  //   p = erfc(13 / sqrt(140.75)) = 0.121225092843966... (mpmath, 30 digits)
  const std::vector<double> d = {1.5, -2.0, 2.0, -3.0, 4.0, 4.0, 4.0, 5.0, 0.0};
  WilcoxonOptions pratt;
  pratt.zero_method = ZeroMethod::kPratt;
  const WilcoxonResult r = wilcoxon_signed_rank_differences(d, pratt);
  EXPECT_EQ(r.n_eff, 8);
  EXPECT_EQ(r.n_zero, 1);
  EXPECT_EQ(r.w_plus, 35.5);
  EXPECT_EQ(r.w_minus, 8.5);
  EXPECT_STREQ(to_string(r.method), "normal");
  EXPECT_NEAR(r.z, -1.549651883213589, kClosedFormTol);
  EXPECT_NEAR(r.p_value, 0.121225092843966, kClosedFormTol);

  // zeros ranked by Pratt make the exact distribution invalid even without ties
  pratt.p_value_method = PValueMethod::kExact;
  EXPECT_THROW(wilcoxon_signed_rank_differences({0.0, 1.0, -2.0, 3.0}, pratt), Error);

  // without zeros Pratt and Wilcoxon agree
  const std::vector<double> no_zeros = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  pratt.p_value_method = PValueMethod::kAuto;
  EXPECT_EQ(wilcoxon_signed_rank_differences(no_zeros, pratt).p_value,
            wilcoxon_signed_rank_differences(no_zeros).p_value);
}

TEST(Wilcoxon, NormalApproximationAgreesWithExactAtN25) {
  constexpr int n = kExactMaxN;
  WilcoxonOptions normal;
  normal.p_value_method = PValueMethod::kNormal;

  // deterministic tails: ranks 1..k negative gives T = k (k + 1) / 2; plus seeded random masks
  std::vector<std::uint32_t> masks;
  const std::uint32_t all = (1u << n) - 1u;
  for (int k = 0; k <= n; ++k) masks.push_back(all & ~((1u << k) - 1u));
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<std::uint32_t> any_mask(0, all);
  for (int i = 0; i < kNumRandomCases; ++i) masks.push_back(any_mask(rng));

  for (std::uint32_t mask : masks) {
    const std::vector<double> d = signed_ranks(n, mask);
    const WilcoxonResult exact = wilcoxon_signed_rank_differences(d);
    const WilcoxonResult approx = wilcoxon_signed_rank_differences(d, normal);
    ASSERT_EQ(exact.method, PValueMethod::kExact);
    ASSERT_EQ(approx.method, PValueMethod::kNormal);
    EXPECT_EQ(exact.statistic, approx.statistic);
    EXPECT_NEAR(approx.p_value, exact.p_value, kNormalApproxTol) << "mask = " << mask;
  }
}

TEST(Wilcoxon, AutoSwitchesToNormalAboveExactMaxN) {
  std::vector<double> d;
  for (int i = 1; i <= kExactMaxN + 1; ++i) d.push_back(i % 3 == 0 ? -i : i);
  EXPECT_STREQ(to_string(wilcoxon_signed_rank_differences(d).method), "normal");
  d.pop_back();
  EXPECT_STREQ(to_string(wilcoxon_signed_rank_differences(d).method), "exact");
}

TEST(Wilcoxon, InvariantsOnSeededRandomPairs) {
  // W+ + W- = n_eff (n_eff + 1) / 2; swapping x and y swaps W+ and W- and keeps p;
  // a common positive scale and a permutation of the pairs change nothing
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_int_distribution<int> size(1, 40);
  for (int c = 0; c < kNumRandomCases / 10; ++c) {
    const int n = size(rng);
    std::vector<double> x(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      x[static_cast<std::size_t>(i)] = noise(rng) + 0.3;
      y[static_cast<std::size_t>(i)] = noise(rng);
    }
    const WilcoxonResult r = wilcoxon_signed_rank(x, y);
    const double nd = r.n_eff;
    EXPECT_NEAR(r.w_plus + r.w_minus, nd * (nd + 1.0) / 2.0, kExactTol);
    EXPECT_GE(r.p_value, 0.0);
    EXPECT_LE(r.p_value, 1.0);

    const WilcoxonResult swapped = wilcoxon_signed_rank(y, x);
    EXPECT_EQ(swapped.w_plus, r.w_minus);
    EXPECT_EQ(swapped.p_value, r.p_value);

    std::vector<double> x_scaled = x, y_scaled = y;
    for (int i = 0; i < n; ++i) {
      x_scaled[static_cast<std::size_t>(i)] *= 4.0;  // power of two: differences scale exactly
      y_scaled[static_cast<std::size_t>(i)] *= 4.0;
    }
    EXPECT_EQ(wilcoxon_signed_rank(x_scaled, y_scaled).p_value, r.p_value);

    std::vector<double> x_perm(x.rbegin(), x.rend()), y_perm(y.rbegin(), y.rend());
    EXPECT_EQ(wilcoxon_signed_rank(x_perm, y_perm).p_value, r.p_value);
  }
}

TEST(Wilcoxon, AllZeroDifferencesGivePOne) {
  const std::vector<double> x = {1.0, 2.0, 3.0};
  const WilcoxonResult r = wilcoxon_signed_rank(x, x);
  EXPECT_EQ(r.n_eff, 0);
  EXPECT_EQ(r.n_zero, 3);
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_EQ(r.method, PValueMethod::kExact);

  WilcoxonOptions pratt;
  pratt.zero_method = ZeroMethod::kPratt;
  EXPECT_EQ(wilcoxon_signed_rank(x, x, pratt).p_value, 1.0);
  EXPECT_EQ(wilcoxon_signed_rank({}, {}).p_value, 1.0);
}

TEST(Wilcoxon, BalancedSignsGivePOne) {
  // W+ = W- = mu: no evidence either way, both methods clamp to 1
  const std::vector<double> d = {1, -2, -3, 4};  // W+ = 5 = W-
  EXPECT_EQ(wilcoxon_signed_rank_differences(d).p_value, 1.0);
  WilcoxonOptions normal;
  normal.p_value_method = PValueMethod::kNormal;
  EXPECT_EQ(wilcoxon_signed_rank_differences(d, normal).p_value, 1.0);
}

TEST(Wilcoxon, BadInputThrowsNamingTheValue) {
  EXPECT_THROW(wilcoxon_signed_rank({1.0, 2.0}, {1.0}), Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(wilcoxon_signed_rank({1.0, nan}, {0.0, 0.0}), Error);
  EXPECT_THROW(wilcoxon_signed_rank({1.0, 2.0}, {0.0, nan}), Error);
  EXPECT_THROW(wilcoxon_signed_rank_differences({std::numeric_limits<double>::infinity()}), Error);
  try {
    wilcoxon_signed_rank({1.0, 2.0, 3.0}, {1.0, nan, 0.0});
    FAIL() << "expected furrow::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("y[1]"), std::string::npos) << what;
    EXPECT_NE(what.find("nan"), std::string::npos) << what;
  }
  try {
    wilcoxon_signed_rank({1.0, 2.0, 3.0}, {1.0});
    FAIL() << "expected furrow::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("length 3"), std::string::npos) << what;
    EXPECT_NE(what.find("got 1"), std::string::npos) << what;
  }
}

TEST(Bonferroni, ThresholdAdjustmentAndClamping) {
  // paper: p < 0.05 / N_c
  EXPECT_NEAR(bonferroni_threshold(0.05, 4), 0.0125, kExactTol);
  EXPECT_NEAR(bonferroni_threshold(0.05, 1), 0.05, kExactTol);
  EXPECT_NEAR(bonferroni_adjust(0.02, 3), 0.06, kExactTol);
  EXPECT_EQ(bonferroni_adjust(0.5, 3), 1.0);  // clamped
  EXPECT_EQ(bonferroni_adjust(1.0, 10), 1.0);
  EXPECT_EQ(bonferroni_adjust(0.0, 10), 0.0);

  EXPECT_TRUE(bonferroni_significant(0.012, 0.05, 4));
  EXPECT_FALSE(bonferroni_significant(0.013, 0.05, 4));
  // strict inequality at the threshold itself
  EXPECT_FALSE(bonferroni_significant(bonferroni_threshold(0.05, 4), 0.05, 4));
  // significance agrees with the adjusted p against alpha (away from the boundary)
  EXPECT_TRUE(bonferroni_adjust(0.012, 4) < 0.05);
  EXPECT_FALSE(bonferroni_adjust(0.013, 4) < 0.05);
}

TEST(Bonferroni, BadInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bonferroni_threshold(0.05, 0), Error);
  EXPECT_THROW(bonferroni_threshold(0.0, 3), Error);
  EXPECT_THROW(bonferroni_threshold(1.5, 3), Error);
  EXPECT_THROW(bonferroni_threshold(nan, 3), Error);
  EXPECT_THROW(bonferroni_adjust(-0.1, 3), Error);
  EXPECT_THROW(bonferroni_adjust(1.1, 3), Error);
  EXPECT_THROW(bonferroni_adjust(nan, 3), Error);
  EXPECT_THROW(bonferroni_adjust(0.1, -2), Error);
  EXPECT_THROW(bonferroni_significant(nan, 0.05, 3), Error);
}

}  // namespace
}  // namespace furrow::stats
