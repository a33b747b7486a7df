// Laboratory calibration (src/calibration/calibration.h): the fits recover the parameters of synthetic
// data drawn from the model with fixed seeds, within their 95 % intervals; the goodness of fit
// rejects data from another model; the damage thresholds agree with the damage law impact by
// impact.
#include "calibration/calibration.h"

#include "model/damage.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace crush::calibration {
namespace {

using tavares::Parameters;
using tavares::StrengthDistribution;
using tavares::T10Normalisation;

const std::vector<double> kSizes = {1e-3, 2e-3, 4e-3, 8e-3, 16e-3, 32e-3};

void expect_covers(const Estimate &e, double truth) {
  EXPECT_LE(e.low, truth) << e.name << " = " << e.value << " [" << e.low << ", " << e.high << "]";
  EXPECT_GE(e.high, truth) << e.name << " = " << e.value << " [" << e.low << ", " << e.high << "]";
}

TEST(CalibrationKs, KolmogorovSurvivalAndUniformSample) {
  EXPECT_NEAR(kolmogorov_survival(1.3581), 0.05, 1e-3);
  EXPECT_NEAR(kolmogorov_survival(1.6276), 0.01, 1e-3);
  std::vector<double> u;
  for (int i = 0; i < 100; ++i) u.push_back((i + 0.5) / 100.0);
  const KsResult r = ks_uniform(u);
  EXPECT_NEAR(r.statistic, 0.005, 1e-12);
  EXPECT_GT(r.p_value, 0.99);
  std::vector<double> skewed;
  for (double v : u) skewed.push_back(v * v);
  EXPECT_LT(ks_uniform(skewed).p_value, 1e-4);  // D = 0.25 at u = 0.5
}

TEST(CalibrationStrength, RecoversLimestoneParametersWithinTheirIntervals) {
  const Parameters truth;  // docs/model.md §5.2
  const auto data = synthetic_strength(truth, kSizes, 80, 11);
  const StrengthFit fit = fit_strength(data);
  ASSERT_EQ(fit.free_parameters, 5);
  expect_covers(fit.estimates[kEInf], truth.e_inf);
  expect_covers(fit.estimates[kD0], truth.d0);
  expect_covers(fit.estimates[kPhi], truth.phi);
  expect_covers(fit.estimates[kSigma2], truth.sigma2);
  expect_covers(fit.estimates[kEmaxRatio], truth.emax_ratio);
  // The optimum is at least as likely as the truth (it is the maximum).
  EXPECT_GE(fit.log_likelihood, strength_log_likelihood(truth, data) - 1e-6);
  EXPECT_GT(fit.pooled.p_value, 0.05);
  ASSERT_EQ(fit.classes.size(), kSizes.size());
  for (const SizeClassFit &c : fit.classes) EXPECT_GT(c.ks.p_value, 0.01) << c.size;
}

// Coverage of the intervals over independent data sets: each 95 % interval should hold the truth
// in about 95 % of them (binomial: at least 15 of 20 fails with probability < 1e-3 when the real
// coverage is 95 %).
TEST(CalibrationStrength, IntervalsCoverTheTruthOverSeeds) {
  Parameters truth;
  truth.e_inf = 80.0, truth.d0 = 2e-3, truth.phi = 0.9, truth.sigma2 = 0.25, truth.emax_ratio = 6.0;
  std::array<int, kStrengthParameters> covered{};
  const int runs = 20;
  for (int seed = 1; seed <= runs; ++seed) {
    const StrengthFit fit = fit_strength(synthetic_strength(truth, kSizes, 50, 100 + seed));
    for (int i = 0; i < kStrengthParameters; ++i) {
      const Estimate &e = fit.estimates[i];
      const double t = i == kEInf ? truth.e_inf
                     : i == kD0   ? truth.d0
                     : i == kPhi  ? truth.phi
                     : i == kSigma2 ? truth.sigma2
                                    : truth.emax_ratio;
      covered[i] += e.low <= t && t <= e.high;
    }
  }
  for (int i = 0; i < kStrengthParameters; ++i)
    EXPECT_GE(covered[i], 15) << strength_parameter_names()[i] << " covered " << covered[i] << "/" << runs;
}

TEST(CalibrationStrength, ParametricBootstrapIntervalsAndKs) {
  const Parameters truth;
  const auto data = synthetic_strength(truth, kSizes, 50, 13);
  const StrengthFit fit = fit_strength(data);
  const StrengthBootstrap boot = bootstrap_strength(fit, data, {}, 40, 99);
  EXPECT_EQ(boot.replicates, 40);
  for (int i = 0; i < kStrengthParameters; ++i) {
    const Estimate &e = boot.estimates[i];
    EXPECT_LT(e.low, e.high) << e.name;
    EXPECT_EQ(e.value, fit.estimates[i].value);
  }
  expect_covers(boot.estimates[kEInf], truth.e_inf);
  expect_covers(boot.estimates[kD0], truth.d0);
  expect_covers(boot.estimates[kPhi], truth.phi);
  expect_covers(boot.estimates[kSigma2], truth.sigma2);
  expect_covers(boot.estimates[kEmaxRatio], truth.emax_ratio);
  EXPECT_GT(boot.ks_p, 0.05);
  // The same seed gives the same intervals.
  EXPECT_EQ(bootstrap_strength(fit, data, {}, 40, 99).estimates[kSigma2].low, boot.estimates[kSigma2].low);
}

TEST(CalibrationStrength, WrongModelIsRejectedByTheGoodnessOfFit) {
  // Two populations per size, weak and strong (E50 × 0.4 and × 2.5, σ² = 0.02 each): bimodal, not
  // a truncated lognormal.
  std::vector<StrengthRecord> data;
  Parameters weak, strong;
  weak.sigma2 = strong.sigma2 = 0.02;
  weak.e_inf = 0.4 * 150.0, strong.e_inf = 2.5 * 150.0;
  for (const auto &part : {synthetic_strength(weak, kSizes, 50, 5), synthetic_strength(strong, kSizes, 50, 6)})
    data.insert(data.end(), part.begin(), part.end());
  const StrengthFit fit = fit_strength(data);
  EXPECT_LT(fit.pooled.p_value, 1e-3) << "D = " << fit.pooled.statistic;
  // The same number of particles from the model itself passes.
  const StrengthFit good = fit_strength(synthetic_strength(Parameters{}, kSizes, 100, 7));
  EXPECT_GT(good.pooled.p_value, 0.05);
  EXPECT_GT(good.log_likelihood / good.n, fit.log_likelihood / fit.n);
}

TEST(CalibrationStrength, FixedParametersAndTooFewSizes) {
  const Parameters truth;
  const auto one_size = synthetic_strength(truth, {8e-3}, 200, 3);
  EXPECT_THROW(fit_strength(one_size), std::invalid_argument);
  StrengthFitOptions options;
  options.fixed[kD0] = truth.d0;
  options.fixed[kPhi] = truth.phi;
  // One size class barely shows the truncation: σ² and Emax/E50 trade off along a ridge (Emax/E50
  // → ∞ with a smaller σ² is nearly as likely), so the test fixes Emax/E50 as well.
  options.fixed[kEmaxRatio] = truth.emax_ratio;
  const StrengthFit fit = fit_strength(one_size, options);
  EXPECT_EQ(fit.free_parameters, 2);
  EXPECT_TRUE(fit.estimates[kD0].fixed);
  EXPECT_EQ(fit.estimates[kD0].value, truth.d0);
  expect_covers(fit.estimates[kEInf], truth.e_inf);
  expect_covers(fit.estimates[kSigma2], truth.sigma2);
  // Everything fixed: the goodness of fit of given parameters.
  StrengthFitOptions all;
  all.fixed = {truth.e_inf, truth.d0, truth.phi, truth.sigma2, truth.emax_ratio};
  const StrengthFit given = fit_strength(one_size, all);
  EXPECT_EQ(given.free_parameters, 0);
  EXPECT_DOUBLE_EQ(given.log_likelihood, strength_log_likelihood(truth, one_size));
  EXPECT_GT(given.pooled.p_value, 0.05);
  options.fixed[kSigma2] = -1.0;
  EXPECT_THROW(fit_strength(one_size, options), std::invalid_argument);
}

TEST(CalibrationT10, RecoversAAndBPrimeForEveryNormalisation) {
  const Parameters strength;
  const std::vector<double> sizes = {2e-3, 4e-3, 8e-3, 16e-3};
  const std::vector<double> energies = {300, 600, 1200, 2500, 5000, 10000};
  struct Case {
    T10Normalisation norm;
    double A, b;
  };
  for (const Case c : {Case{T10Normalisation::e50b, 63.4, 0.033}, Case{T10Normalisation::fracture, 50.0, 0.05},
                       Case{T10Normalisation::dimensional, 63.4, 2e-4}}) {
    const auto data = synthetic_t10(strength, c.norm, c.A, c.b, sizes, energies, 5, 1.0, 21);
    const T10Fit fit = fit_t10(data, c.norm, strength);
    SCOPED_TRACE(tavares::to_string(c.norm));
    expect_covers(fit.A, c.A);
    expect_covers(fit.b_prime, c.b);
    EXPECT_GT(fit.r2, 0.95);
    if (c.norm == T10Normalisation::fracture)  // each particle's own E_f adds scatter
      EXPECT_GT(fit.rmse, 1.0);
    else
      EXPECT_NEAR(fit.rmse, 1.0, 0.2);  // the noise
  }
}

TEST(CalibrationT10, TheGeneratingNormalisationFitsBest) {
  const Parameters strength;
  const std::vector<double> sizes = {1e-3, 2e-3, 8e-3, 32e-3};
  const std::vector<double> energies = {300, 600, 1200, 2500, 5000, 10000};
  for (const T10Normalisation truth : {T10Normalisation::e50b, T10Normalisation::dimensional}) {
    const double b = truth == T10Normalisation::dimensional ? 2e-4 : 0.033;
    const auto data = synthetic_t10(strength, truth, 63.4, b, sizes, energies, 5, 1.0, 31);
    SCOPED_TRACE(tavares::to_string(truth));
    const T10Fit right = fit_t10(data, truth, strength);
    // Normalised against dimensional: the size dependence of Ê separates them clearly. (e50b
    // against fracture: see the next test.)
    for (const T10Normalisation other : {T10Normalisation::e50b, T10Normalisation::fracture, T10Normalisation::dimensional}) {
      if (other == truth || (truth != T10Normalisation::dimensional && other != T10Normalisation::dimensional)) continue;
      EXPECT_LT(right.aic, fit_t10(data, other, strength).aic - 100.0) << tavares::to_string(other);
    }
  }
}

// From (e, t10) alone, e50b and fracture are nearly the same model (the median strength of the
// bodies that break at e against the average over them) and cannot be told apart; with each
// particle's measured fracture energy (an impact load cell), fracture is found.
TEST(CalibrationT10, MeasuredFractureEnergiesRevealTheFractureNormalisation) {
  const Parameters strength;
  const std::vector<double> sizes = {1e-3, 2e-3, 8e-3, 32e-3};
  const std::vector<double> energies = {300, 600, 1200, 2500, 5000, 10000};
  const auto data = synthetic_t10(strength, T10Normalisation::fracture, 63.4, 0.033, sizes, energies, 5, 1.0,
                                  33, true);
  const T10Fit right = fit_t10(data, T10Normalisation::fracture, strength);
  expect_covers(right.A, 63.4);
  expect_covers(right.b_prime, 0.033);
  EXPECT_NEAR(right.rmse, 1.0, 0.2);
  EXPECT_LT(right.aic, fit_t10(data, T10Normalisation::e50b, strength).aic - 10.0);
  EXPECT_LT(right.aic, fit_t10(data, T10Normalisation::dimensional, strength).aic - 10.0);
}

TEST(CalibrationT10, TermsNeedASizeAndUseAMeasuredFractureEnergy) {
  const Parameters strength;
  const T10Record no_size{1000.0, 20.0, 0.0, 0.0, 7};
  EXPECT_NO_THROW(t10_terms(T10Normalisation::dimensional, strength, no_size));
  try {
    t10_terms(T10Normalisation::e50b, strength, no_size);
    FAIL() << "no error";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("line 7"), std::string::npos) << e.what();
  }
  const T10Record measured{1000.0, 20.0, 0.0, 250.0, 8};
  const T10Terms t = t10_terms(T10Normalisation::fracture, strength, measured);
  ASSERT_EQ(t.x.size(), 1u);
  EXPECT_DOUBLE_EQ(t.x[0], 4.0);
  // Expected form: weights sum to 1, every E_f below e.
  const T10Terms expected = t10_terms(T10Normalisation::fracture, strength, {100.0, 5.0, 8e-3, 0.0, 0});
  double w = 0.0;
  for (std::size_t j = 0; j < expected.x.size(); ++j) {
    w += expected.weights[j];
    EXPECT_GT(expected.x[j], 1.0);
  }
  EXPECT_NEAR(w, 1.0, 1e-12);
}

TEST(CalibrationDamage, ThresholdsFollowTheDamageLawImpactByImpact) {
  for (double gamma : {1.0, 5.0, 12.0}) {
    const double e = 100.0;
    const std::vector<double> t = breakage_thresholds(e, gamma, 15, 1e9);
    ASSERT_EQ(t.size(), 15u);
    EXPECT_EQ(t[0], e);
    for (std::size_t k = 1; k < t.size(); ++k) {
      EXPECT_GT(t[k], t[k - 1]);
      // One damage step at e takes T_k to T_{k−1}.
      EXPECT_NEAR(tavares::next_fracture_energy(t[k], e, gamma) / t[k - 1], 1.0, 1e-9) << gamma << " " << k;
      // t[k] is T_{k+1}: just below it the body breaks at impact k + 1, just above one later.
      EXPECT_EQ(simulate_impacts(t[k] * (1.0 - 1e-7), e, gamma), static_cast<int>(k) + 1);
      EXPECT_EQ(simulate_impacts(t[k] * (1.0 + 1e-7), e, gamma), static_cast<int>(k) + 2);
    }
  }
  const StrengthDistribution s(Parameters{}, 8e-3);
  double total = 0.0;
  for (int k = 1; k <= 400; ++k) total += impacts_probability(s, 0.5 * s.e50(), 5.0, k);
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST(CalibrationDamage, RecoversGammaWithinItsInterval) {
  const Parameters strength;
  for (double gamma : {2.0, 5.0, 10.0}) {
    const auto data = synthetic_repeated(strength, gamma, {4e-3, 16e-3}, {0.5, 0.7}, 60, 41);
    const RepeatedFit fit = fit_gamma(data, strength);
    SCOPED_TRACE(gamma);
    expect_covers(fit.gamma, gamma);
    EXPECT_LT(fit.gamma.high / fit.gamma.low, 2.0);
    EXPECT_GT(fit.chi2_p, 0.01) << "chi2 " << fit.chi2 << " dof " << fit.chi2_dof;
    ASSERT_EQ(fit.groups.size(), 4u);
    for (const RepeatedGroup &g : fit.groups) EXPECT_NEAR(g.mean_model / g.mean_observed, 1.0, 0.3);
  }
}

// Tests stopped after 4 impacts: the particles still whole are censored rows, with likelihood
// 1 − P(T_4); γ is still recovered, and the χ² has the "whole after 4" cell.
TEST(CalibrationDamage, CensoredTestsStillRecoverGamma) {
  const Parameters strength;
  const auto data = synthetic_repeated(strength, 5.0, {4e-3, 16e-3}, {0.5, 0.7}, 60, 41, 4);
  int censored = 0;
  for (const RepeatedRecord &r : data) censored += !r.broken;
  ASSERT_GT(censored, 40);  // at 0.5 E50 most particles outlast 4 impacts
  const RepeatedFit fit = fit_gamma(data, strength);
  expect_covers(fit.gamma, 5.0);
  EXPECT_GT(fit.chi2_p, 0.01) << "chi2 " << fit.chi2 << " dof " << fit.chi2_dof;
  for (const RepeatedGroup &g : fit.groups) {
    EXPECT_EQ(g.censored_at, 4);
    EXPECT_NEAR(g.mean_model / g.mean_observed, 1.0, 0.15);  // means of min(k, 4)
  }
  // Treating the censored rows as broken at impact 4 would bias γ: it must differ from the fit.
  std::vector<RepeatedRecord> naive = data;
  for (RepeatedRecord &r : naive) r.broken = true;
  EXPECT_GT(std::abs(fit_gamma(naive, strength).gamma.value - fit.gamma.value), 0.05);
}

// The bootstrap with the strength refitted in every replicate is wider than with the strength held,
// and both hold the truth.
TEST(CalibrationDamage, BootstrapIncludesTheStrengthUncertainty) {
  const Parameters truth;
  const auto strength_data = synthetic_strength(truth, kSizes, 50, 51);
  const StrengthFit sfit = fit_strength(strength_data);
  const auto data = synthetic_repeated(truth, 5.0, {4e-3, 16e-3}, {0.5, 0.7}, 50, 52);
  const RepeatedFit fit = fit_gamma(data, sfit.parameters);
  const Estimate held = bootstrap_gamma(fit, data, sfit.parameters, nullptr, {}, 40, 7);
  const Estimate joint = bootstrap_gamma(fit, data, sfit.parameters, &strength_data, {}, 40, 7);
  expect_covers(held, 5.0);
  expect_covers(joint, 5.0);
  EXPECT_GT(joint.high - joint.low, held.high - held.low);
  // The held bootstrap agrees with the profile-likelihood interval to about a third of its width.
  EXPECT_NEAR(held.high - held.low, fit.gamma.high - fit.gamma.low, 0.35 * (fit.gamma.high - fit.gamma.low));
}

TEST(CalibrationDamage, WrongStrengthIsRejectedByTheGoodnessOfFit) {
  // Data from a narrow strength distribution, fitted with the limestone one: no γ explains them.
  Parameters narrow;
  narrow.sigma2 = 0.01;
  const auto data = synthetic_repeated(narrow, 5.0, {4e-3, 16e-3}, {0.5, 0.7}, 80, 43);
  const RepeatedFit fit = fit_gamma(data, Parameters{});
  EXPECT_LT(fit.chi2_p, 1e-3) << "chi2 " << fit.chi2 << " dof " << fit.chi2_dof;
}

TEST(CalibrationDamage, AllFirstImpactIsAnError) {
  std::vector<RepeatedRecord> data(5, RepeatedRecord{8e-3, 1000.0, 1, 0});
  EXPECT_THROW(fit_gamma(data, Parameters{}), std::invalid_argument);
}

}  // namespace
}  // namespace crush::calibration
