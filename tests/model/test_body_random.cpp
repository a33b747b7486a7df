#include "model/body_random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace crush {
namespace {

TEST(BodyRandom, QuantileIsAPureFunctionOfSeedIdAndGeneration) {
  const double u = body_quantile(7, 123, 2);
  // Drawing other bodies in between, in any order (as another rank would), changes nothing.
  for (std::uint64_t id = 1000; id > 0; --id) body_quantile(7, id, 2);
  EXPECT_EQ(body_quantile(7, 123, 2), u);
  EXPECT_NE(body_quantile(8, 123, 2), u);
  EXPECT_NE(body_quantile(7, 124, 2), u);
  EXPECT_NE(body_quantile(7, 123, 3), u);
  EXPECT_NE(body_quantile(7, 123, 2), BodyRng(7, 123, 2, RandomStream::fragments).uniform());
}

TEST(BodyRandom, SwappedIdAndGenerationGiveDifferentKeys) {
  std::set<std::uint64_t> keys;
  for (std::uint64_t a = 0; a < 64; ++a)
    for (std::uint64_t b = 0; b < 64; ++b) keys.insert(body_key(1, a, b, RandomStream::strength));
  EXPECT_EQ(keys.size(), 64u * 64u);
}

TEST(BodyRandom, UnitDoublesAreStrictlyInside) {
  EXPECT_GT(to_open_unit(0), 0.0);
  EXPECT_LT(to_open_unit(~0ULL), 1.0);
  EXPECT_EQ(to_open_unit(1ULL << 63), 0.5 + 0x1.0p-53);
  EXPECT_EQ(to_open_unit(~0ULL), 1.0 - 0x1.0p-53);
}

TEST(BodyRandom, QuantilesOfConsecutiveIdsAreUniformAndUncorrelated) {
  const int n = 100000, bins = 100;
  std::vector<int> count(bins, 0);
  double sum_xy = 0.0, sum_x = 0.0, sum_x2 = 0.0, previous = body_quantile(99, 0, 0);
  for (int id = 1; id <= n; ++id) {
    const double u = body_quantile(99, id, 0);
    ++count[static_cast<int>(u * bins)];
    sum_xy += u * previous;
    sum_x += u;
    sum_x2 += u * u;
    previous = u;
  }
  // χ² with 99 degrees of freedom: the 0.1 % upper critical value is 148.2.
  double chi2 = 0.0;
  const double expected = double(n) / bins;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 148.2);
  // Lag-1 correlation of consecutive ids: standard error 1/√n, so |r| < 4/√n.
  const double mean = sum_x / n, var = sum_x2 / n - mean * mean;
  EXPECT_LT(std::abs((sum_xy / n - mean * mean) / var), 4.0 / std::sqrt(double(n)));
}

TEST(BodyRandom, GeneratorWorksWithStandardDistributions) {
  BodyRng a(3, 4, 5, RandomStream::geometry), b(3, 4, 5, RandomStream::geometry);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
  std::vector<double> draws;
  for (int i = 0; i < 1000; ++i) draws.push_back(a.uniform());
  EXPECT_GT(*std::min_element(draws.begin(), draws.end()), 0.0);
  EXPECT_LT(*std::max_element(draws.begin(), draws.end()), 1.0);
}

}  // namespace
}  // namespace crush
