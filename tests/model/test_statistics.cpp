// Trend, peak, difference and power statistics (src/model/statistics.h) against synthetic batches
// with a known answer and closed-form cases.
#include "model/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace crush::stats;

namespace {

// cases[i] holds `runs` draws of mean[i] + N(0, sd²).
std::vector<std::vector<double>> draw(const std::vector<double> &mean, double sd, int runs, std::mt19937 &rng) {
  std::normal_distribution<double> noise(0.0, sd);
  std::vector<std::vector<double>> cases(mean.size());
  for (std::size_t i = 0; i < mean.size(); ++i)
    for (int r = 0; r < runs; ++r) cases[i].push_back(mean[i] + noise(rng));
  return cases;
}

std::vector<Summary> summaries(const std::vector<std::vector<double>> &cases) {
  std::vector<Summary> s;
  for (const auto &c : cases) s.push_back(summarize(c));
  return s;
}

// Rejections at α = 0.05 in 1000 draws of a true null lie within 50 ± 3 binomial sd (29..71).
constexpr int kDraws = 1000, kLow = 29, kHigh = 71;

}  // namespace

TEST(Statistics, RisingSequenceWithNoiseIsFound) {
  std::mt19937 rng(7);
  const auto cases = draw({0.2, 0.3, 0.45, 0.6}, 0.08, 3, rng);
  const RankTrend jt = jonckheere_terpstra(cases);
  EXPECT_TRUE(jt.exact);
  EXPECT_GT(jt.statistic, jt.mean);
  EXPECT_LT(jt.p, 0.01);
  EXPECT_LT(jt.p_increase, 0.005);
  EXPECT_GT(jt.p_decrease, 0.99);
  const Contrast line = welch_contrast(summaries(cases), linear_trend_weights({1000, 1100, 1300, 1500}));
  EXPECT_GT(line.estimate, 0.0);
  EXPECT_LT(line.p, 0.01);
}

TEST(Statistics, FallingSequenceIsFoundFalling) {
  std::mt19937 rng(11);
  const auto cases = draw({15.0, 14.0, 12.5, 11.0}, 0.6, 5, rng);
  const RankTrend jt = jonckheere_terpstra(cases);
  EXPECT_LT(jt.statistic, jt.mean);
  EXPECT_LT(jt.p_decrease, 0.001);
  EXPECT_LT(welch_contrast(summaries(cases), linear_trend_weights({0, 1, 2, 3})).estimate, 0.0);
}

TEST(Statistics, FlatSequenceRejectedAtRateAlpha) {
  std::mt19937 rng(2024);
  int jt_rejections = 0, line_rejections = 0, peak_rejections = 0;
  for (int d = 0; d < kDraws; ++d) {
    const auto cases = draw({0.3, 0.3, 0.3, 0.3, 0.3}, 0.2, 3, rng);
    jt_rejections += jonckheere_terpstra(cases).p < 0.05;
    line_rejections += welch_contrast(summaries(cases), linear_trend_weights({0.5, 0.92, 1.0, 1.38, 1.76})).p < 0.05;
    peak_rejections += welch_peak(summaries(cases)).p < 0.05;
  }
  EXPECT_GE(jt_rejections, kLow);
  EXPECT_LE(jt_rejections, kHigh);
  EXPECT_GE(line_rejections, kLow);
  EXPECT_LE(line_rejections, kHigh);
  EXPECT_LE(peak_rejections, kHigh);  // Bonferroni over the inside cases: at most α
}

TEST(Statistics, FlatSequenceWithTiesRejectedAtRateAlpha) {
  // Integer counts (fragments): ties, so the normal approximation with the tie-corrected variance.
  std::mt19937 rng(99);
  std::poisson_distribution<int> count(6.0);
  int rejections = 0;
  for (int d = 0; d < kDraws; ++d) {
    std::vector<std::vector<double>> cases(4);
    for (auto &c : cases)
      for (int r = 0; r < 10; ++r) c.push_back(count(rng));
    const RankTrend jt = jonckheere_terpstra(cases);
    EXPECT_FALSE(jt.exact);
    rejections += jt.p < 0.05;
  }
  EXPECT_GE(rejections, kLow);
  EXPECT_LE(rejections, kHigh);
}

TEST(Statistics, JonckheereExactDistributionOfTwoPairs) {
  // Two cases of two runs: U takes 0..4 with counts 1 1 2 1 1 of the 6 orderings.
  const RankTrend up = jonckheere_terpstra({{1.0, 2.0}, {3.0, 4.0}});
  EXPECT_DOUBLE_EQ(up.statistic, 4.0);
  EXPECT_NEAR(up.p_increase, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(up.p_decrease, 1.0, 1e-12);
  const RankTrend mid = jonckheere_terpstra({{1.0, 3.0}, {2.0, 4.0}});
  EXPECT_DOUBLE_EQ(mid.statistic, 3.0);
  EXPECT_NEAR(mid.p_increase, 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(mid.p_decrease, 5.0 / 6.0, 1e-12);
}

TEST(Statistics, JonckheereExactAgreesWithNormalForManyRuns) {
  std::mt19937 rng(5);
  const auto cases = draw({0.0, 0.1, 0.2, 0.3}, 0.5, 25, rng);
  const RankTrend exact = jonckheere_terpstra(cases);
  ASSERT_TRUE(exact.exact);
  const double z = (exact.statistic - exact.mean) / exact.sd;
  EXPECT_NEAR(exact.p_increase, 0.5 * std::erfc(z / std::sqrt(2.0)), 0.01);
}

TEST(Statistics, PeakInsideTheRangeIsFound) {
  std::mt19937 rng(3);
  const auto cases = draw({0.2, 0.4, 0.6, 0.4, 0.2}, 0.1, 10, rng);
  const Peak peak = welch_peak(summaries(cases));
  EXPECT_EQ(peak.at, 2u);
  EXPECT_LT(peak.p, 0.001);
  EXPECT_GT(welch_peak(summaries(cases), true).p, 0.5);  // no dip
  // A rising sequence has no peak inside (its top is at the end), though its trend is clear.
  const auto rising = draw({0.2, 0.3, 0.4, 0.5, 0.6}, 0.1, 10, rng);
  EXPECT_GT(welch_peak(summaries(rising)).p, 0.5);
  EXPECT_LT(jonckheere_terpstra(rising).p, 0.001);
}

TEST(Statistics, WelchDifferenceOfEqualCasesIsTheTwoSampleT) {
  // Equal n and sd: Satterthwaite's df is 2n − 2 and the standard error √(2/n)·sd.
  const Contrast d = welch_difference({3, 0.0, 1.0}, {3, 2.0, 1.0});
  EXPECT_DOUBLE_EQ(d.estimate, 2.0);
  EXPECT_NEAR(d.df, 4.0, 1e-12);
  EXPECT_NEAR(d.se, std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(d.ci95, 2.776445105 * std::sqrt(2.0 / 3.0), 1e-8);  // t_0.975(4) = 2.776445105
  EXPECT_NEAR(d.p, 0.070484, 1e-5);                               // 2·P(T_4 > 2.4495)
}

TEST(Statistics, SummaryFromItsIntervalRoundTrips) {
  const Summary s = summarize({0.1, 0.4, 0.25, 0.33});
  const Summary back = summary_from_ci95(s.n, s.mean, *ci95_half_width(s));
  EXPECT_NEAR(back.sd, s.sd, 1e-12);
  EXPECT_FALSE(ci95_half_width({1, 0.2, 0.0}));
}

TEST(Statistics, SeedsForPowerMatchTheClosedForm) {
  // Two cases of sd 1 and difference d: the two-sample t-test's n per case at 80 % power and
  // α = 0.05 (Cohen's table: d = 0.5, 0.8, 1.0 → 64, 26, 17) ...
  auto seeds = [](double d) { return seeds_for_power({{3, 0.0, 1.0}, {3, d, 1.0}}, {-1.0, 1.0}); };
  EXPECT_EQ(seeds(0.5), 64);
  EXPECT_EQ(seeds(0.8), 26);
  EXPECT_EQ(seeds(1.0), 17);
  // ... and for a small difference the normal closed form n = 2(z_0.975 + z_0.8)²/d².
  const double closed = 2.0 * std::pow(1.959963985 + 0.841621234, 2) / (0.1 * 0.1);
  EXPECT_NEAR(*seeds(0.1), closed, 2.0);
  // The number is where the power crosses 80 %.
  const int n = *seeds(0.7);
  EXPECT_GE(contrast_power({1.0, 1.0}, {-1.0, 1.0}, 0.7, n), 0.8);
  EXPECT_LT(contrast_power({1.0, 1.0}, {-1.0, 1.0}, 0.7, n - 1), 0.8);
  EXPECT_FALSE(seeds(0.0));
}

TEST(Statistics, SeedsForPowerOfATrendFallWithItsSlope) {
  const std::vector<double> c = linear_trend_weights({10, 15, 25});
  const auto shallow = seeds_for_power({{3, 0.24, 0.2}, {3, 0.25, 0.2}, {3, 0.27, 0.2}}, c);
  const auto steep = seeds_for_power({{3, 0.2, 0.2}, {3, 0.3, 0.2}, {3, 0.5, 0.2}}, c);
  ASSERT_TRUE(shallow && steep);
  EXPECT_GT(*shallow, 10 * *steep);
}
