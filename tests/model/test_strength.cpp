#include "model/strength.h"

#include "model/body_random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace crush::tavares {
namespace {

// The limestone distribution of docs/model.md §5.2 at the nominal 20 mm, and two others: broad and
// mildly truncated, narrow and strongly truncated.
struct Case {
  const char *name;
  double e50, emax_ratio, sigma2;
};
const Case cases[] = {
    {"limestone", 0.0, 4.0, 0.09}, {"broad", 80.0, 10.0, 0.5}, {"narrow", 400.0, 1.5, 0.02}};

StrengthDistribution make(const Case &c) {
  if (c.e50 > 0.0) return StrengthDistribution(c.e50, c.emax_ratio, c.sigma2);
  return StrengthDistribution(Parameters{}, 0.020);
}

TEST(Strength, E50OfSizeFollowsTheSizeLaw) {
  const Parameters p;  // E∞ = 150 J/kg, d0 = 0.79 mm, φ = 1.3
  EXPECT_NEAR(e50_of_size(p, 0.020), 150.0 * (1.0 + std::pow(0.79 / 20.0, 1.3)), 1e-12);
  EXPECT_NEAR(e50_of_size(p, 0.79e-3), 300.0, 1e-12);       // d = d0 doubles E∞
  EXPECT_GT(e50_of_size(p, 0.002), e50_of_size(p, 0.020));  // smaller is stronger
  EXPECT_THROW(e50_of_size(p, 0.0), std::invalid_argument);
  const StrengthDistribution s(p, 0.020);
  EXPECT_DOUBLE_EQ(s.emax(), 4.0 * s.e50());
  EXPECT_NEAR(s.sigma2(), 0.09, 1e-15);
}

TEST(Strength, CdfMatchesTheFormulaAndItsMedianIsE50) {
  const StrengthDistribution s(100.0, 4.0, 0.09);
  const double e = 70.0, emax = 400.0;
  const double e_star = e * emax / (emax - e), e50_star = 100.0 * emax / 300.0;
  const double expected =
      0.5 * (1.0 + std::erf((std::log(e_star) - std::log(e50_star)) / std::sqrt(2 * 0.09)));
  EXPECT_NEAR(s.cdf(e), expected, 1e-15);
  EXPECT_NEAR(s.cdf(100.0), 0.5, 1e-15);
  EXPECT_EQ(s.cdf(0.0), 0.0);
  EXPECT_EQ(s.cdf(400.0), 1.0);
  EXPECT_EQ(s.pdf(400.0), 0.0);
  EXPECT_NEAR(s.quantile(0.5), 100.0, 1e-12);
}

TEST(Strength, PdfIsTheDerivativeOfTheCdf) {
  for (const Case &c : cases) {
    const StrengthDistribution s = make(c);
    for (double f : {0.1, 0.5, 1.0, 2.0, 0.9 * c.emax_ratio}) {
      const double e = f * s.e50(), h = 1e-5 * e;
      EXPECT_NEAR(s.pdf(e), (s.cdf(e + h) - s.cdf(e - h)) / (2 * h), 1e-6 * s.pdf(e) + 1e-13)
          << c.name << " at " << e;
    }
  }
}

TEST(Strength, InverseCdfRoundTripsTo1e12Relative) {
  for (const Case &c : cases) {
    const StrengthDistribution s = make(c);
    for (double u :
         {1e-12, 1e-9, 1e-6, 1e-3, 0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98, 0.999, 1 - 1e-6, 1 - 1e-9})
      EXPECT_NEAR(s.cdf(s.quantile(u)), u, 1e-12 * u) << c.name << " u = " << u;
    // E from P(E): a double u near 1 holds few digits of 1 − u, so stay below u = 1 − 10^-4 there.
    const double e_low = s.quantile(1e-12), e_high = s.quantile(1 - 1e-4);
    for (double e = e_low; e < e_high; e *= 1.01)
      EXPECT_NEAR(s.quantile(s.cdf(e)), e, 1e-12 * e) << c.name << " E = " << e;
  }
}

TEST(Strength, E50bIsTheMedianOfTheWeakerBodies) {
  const StrengthDistribution s(Parameters{}, 0.020);
  for (double e : {50.0, 150.0, 400.0}) {
    const double e50b = s.e50b(e);
    EXPECT_LT(e50b, e);
    EXPECT_NEAR(s.cdf(e50b), 0.5 * s.cdf(e), 1e-14);
  }
  EXPECT_NEAR(s.e50b(10.0 * s.emax()), s.e50(), 1e-12);  // everyone breaks: the plain median
}

TEST(Strength, SamplesFollowTheDistribution) {
  // A run seed per case: the KS statistic is invariant under the monotone map u -> E, so the same
  // quantiles would give the same D for every parameter set.
  const int n = 100000;
  std::uint64_t seed = 20240601;
  for (const Case &c : cases) {
    const StrengthDistribution s = make(c);
    ++seed;
    std::vector<double> e(n);
    for (int i = 0; i < n; ++i) e[i] = s.sample(body_quantile(seed, i, 0));
    EXPECT_LT(*std::max_element(e.begin(), e.end()), s.emax()) << c.name;
    std::sort(e.begin(), e.end());
    // Kolmogorov–Smirnov: D_n against the 1 % critical value 1.6276/√n (asymptotic, exact enough at
    // n = 10^5).
    double d = 0.0;
    for (int i = 0; i < n; ++i) {
      const double f = s.cdf(e[i]);
      d = std::max({d, (i + 1.0) / n - f, f - double(i) / n});
    }
    EXPECT_LT(d, 1.6276 / std::sqrt(double(n))) << c.name;
    // The sample median estimates E50 with standard error 1 / (2 f(E50) √n).
    const double median = 0.5 * (e[n / 2 - 1] + e[n / 2]);
    const double standard_error = 1.0 / (2.0 * s.pdf(s.e50()) * std::sqrt(double(n)));
    EXPECT_NEAR(median, s.e50(), 4.0 * standard_error) << c.name;
  }
}

TEST(Strength, NoQuantileReachesEmax) {
  for (const Case &c : cases) {
    const StrengthDistribution s = make(c);
    EXPECT_LT(s.quantile(to_open_unit(~0ULL)), s.emax()) << c.name;
    EXPECT_GT(s.quantile(to_open_unit(0ULL)), 0.0) << c.name;
  }
}

TEST(Strength, BadArgumentsAreRejectedWithTheirName) {
  try {
    StrengthDistribution(100.0, 1.0, 0.09);
    FAIL() << "emax_ratio = 1 accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("emax_ratio = 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(StrengthDistribution(100.0, 4.0, 0.0), std::invalid_argument);
  EXPECT_THROW(StrengthDistribution(-1.0, 4.0, 0.09), std::invalid_argument);
  const StrengthDistribution s(100.0, 4.0, 0.09);
  EXPECT_THROW(s.quantile(0.0), std::invalid_argument);
  EXPECT_THROW(s.quantile(1.0), std::invalid_argument);
  EXPECT_THROW(s.quantile(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace crush::tavares
