#include "model/progeny.h"

#include "model/body_random.h"
#include "model/damage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace crush::tavares {
namespace {

constexpr double density = 2700.0;

double sphere_mass(double size) { return density * M_PI / 6.0 * size * size * size; }

// t_n rows with α = 1, for which I_x(1, β) = 1 − (1 − x)^β is known in closed form.
const std::vector<BetaRow> analytic_table = {
    {2, 1.0, 6.0}, {4, 1.0, 2.5}, {25, 1.0, 0.4}, {50, 1.0, 0.2}};

double exact_tn(double beta, double t10) {
  return 100.0 * (1.0 - std::pow(1.0 - t10 / 100.0, beta));
}

// Neumaier sum, so that the test's own rounding does not hide or fake an error.
double compensated_sum(const std::vector<double> &values) {
  double sum = 0.0, c = 0.0;
  for (double x : values) {
    const double t = sum + x;
    c += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  return sum + c;
}

TEST(T10, LimitsAndFormula) {
  EXPECT_EQ(t10(0.0, 150.0, 63.4, 0.033), 0.0);
  EXPECT_NEAR(t10(1e6 * 150.0, 150.0, 63.4, 0.033), 63.4, 1e-12);
  EXPECT_NEAR(t10(300.0, 150.0, 63.4, 0.033), 63.4 * (1.0 - std::exp(-0.066)), 1e-12);
  double previous = 0.0;
  for (double e = 10.0; e < 1e5; e *= 1.5) {
    const double t = t10(e, 150.0, 63.4, 0.033);
    EXPECT_GT(t, previous);
    EXPECT_LT(t, 63.4);
    previous = t;
  }
  EXPECT_THROW(t10(100.0, 0.0, 63.4, 0.033), std::invalid_argument);
  EXPECT_THROW(t10(-1.0, 150.0, 63.4, 0.033), std::invalid_argument);
}

TEST(T10, E50bNormalisationGivesAtLeastTheFractureOne) {
  // A body breaks as soon as e_c exceeds E_{n−1}, so e_cb = E_{n−1}; E50b(e_cb) is the median of
  // the strengths below e_cb, hence below E_{n−1}, and t10 with E50b is the larger. Intact and
  // damaged bodies alike.
  Parameters e50b, fracture;
  fracture.t10_norm = T10Normalisation::fracture;
  const StrengthDistribution strength(e50b, 0.020);
  for (int id = 0; id < 2000; ++id) {
    double e = strength.sample(body_quantile(11, id, 0));
    if (id % 2) e = next_fracture_energy(e, 0.8 * e, e50b.gamma, e50b.e_min);
    const double with_e50b = breakage_t10(e50b, strength, e, e);
    const double with_fracture = breakage_t10(fracture, strength, e, e);
    EXPECT_GE(with_e50b, with_fracture) << "body " << id << " E " << e;
    EXPECT_NEAR(with_fracture, 63.4 * (1.0 - std::exp(-0.033)), 1e-12);
  }
}

// Each normalisation against its own formula, with an independently computed E50b for a 20 mm
// limestone body: E50 = E∞[1 + (d0/d)^φ], Emax = 4 E50, E* = E Emax/(Emax − E), and E50b the
// energy whose P is half of P(e_cb).
TEST(T10, EachNormalisationMatchesItsFormula) {
  Parameters p;
  const double d = 0.020, e50 = 150.0 * (1.0 + std::pow(0.79e-3 / d, 1.3)), emax = 4.0 * e50;
  const StrengthDistribution strength(p, d);
  EXPECT_NEAR(strength.e50(), e50, 1e-9);
  const auto star = [&](double e) { return e * emax / (emax - e); };
  const auto cdf = [&](double e) {
    return 0.5 * (1.0 + std::erf((std::log(star(e)) - std::log(star(e50))) / std::sqrt(2.0 * 0.09)));
  };
  for (const double e_cb : {100.0, 180.0, 300.0, 500.0}) {
    // E50b by bisection on the independent cdf.
    double lo = 1e-9, hi = e_cb;
    for (int k = 0; k < 200; ++k) ((cdf(0.5 * (lo + hi)) < 0.5 * cdf(e_cb)) ? lo : hi) = 0.5 * (lo + hi);
    const double e50b = 0.5 * (lo + hi);
    p.t10_norm = T10Normalisation::e50b;
    EXPECT_NEAR(breakage_t10(p, strength, e_cb, 250.0), 63.4 * (1.0 - std::exp(-0.033 * e_cb / e50b)), 1e-6);
    p.t10_norm = T10Normalisation::fracture;
    EXPECT_NEAR(breakage_t10(p, strength, e_cb, 250.0), 63.4 * (1.0 - std::exp(-0.033 * e_cb / 250.0)), 1e-12);
    p.t10_norm = T10Normalisation::dimensional;
    EXPECT_NEAR(breakage_t10(p, strength, e_cb, 250.0), 63.4 * (1.0 - std::exp(-0.033 * e_cb)), 1e-12);
  }
}

TEST(ProgenyCurve, EveryFamilyPassesT10AtATenthOfTheParentSize) {
  const double t = 23.0;
  EXPECT_NEAR(ProgenyCurve(ProgenyFamily::linear, t).passing(0.002, 0.020), t, 1e-12);
  EXPECT_NEAR(ProgenyCurve(ProgenyFamily::gaudin_schumann, t).passing(0.002, 0.020), t, 1e-12);
  EXPECT_NEAR(ProgenyCurve(ProgenyFamily::beta, t, analytic_table).passing(0.002, 0.020), t, 1e-12);
}

TEST(ProgenyCurve, LinearAndGaudinSchumannFollowTheirFormulas) {
  const ProgenyCurve linear(ProgenyFamily::linear, 20.0), gs(ProgenyFamily::gaudin_schumann, 20.0);
  EXPECT_NEAR(linear.passing_relative(0.3), 60.0, 1e-12);
  EXPECT_EQ(linear.passing_relative(0.5), 100.0);  // reaches 100 % at L/(0.1 t10) = L/2
  EXPECT_EQ(linear.top_passing(), 100.0);
  EXPECT_NEAR(gs.passing_relative(0.3), 100.0 * std::pow(0.3, std::log10(5.0)), 1e-12);
  const ProgenyCurve weak(ProgenyFamily::linear, 4.0);
  EXPECT_NEAR(weak.passing_relative(0.999), 39.96, 1e-12);
  EXPECT_EQ(weak.top_passing(), 40.0);  // 60 % is the unbroken residue
  for (const ProgenyCurve &c : {linear, gs, weak}) {
    EXPECT_EQ(c.passing_relative(1.0), 100.0);
    EXPECT_EQ(c.passing_relative(3.0), 100.0);  // nothing is coarser than its parent
    EXPECT_EQ(c.passing_relative(0.0), 0.0);
  }
}

TEST(ProgenyCurve, BetaUsesTheIncompleteBetaAndInterpolatesOnLogSize) {
  const double t = 30.0;
  const ProgenyCurve beta(ProgenyFamily::beta, t, analytic_table);
  for (const BetaRow &row : analytic_table)
    EXPECT_NEAR(beta.passing_relative(1.0 / row.n), exact_tn(row.beta, t), 1e-10)
        << "n = " << row.n;
  // Halfway between n = 4 and n = 10 in ln size, halfway between t4 and t10.
  EXPECT_NEAR(beta.passing_relative(1.0 / std::sqrt(40.0)), 0.5 * (exact_tn(2.5, t) + t), 1e-10);
  // Between n = 2 and the parent (100 % at n = 1).
  EXPECT_NEAR(beta.passing_relative(1.0 / std::sqrt(2.0)), 0.5 * (exact_tn(6.0, t) + 100.0), 1e-10);
  // Below n = 50: the power law through t25 and t50.
  const double slope = std::log(exact_tn(0.4, t) / exact_tn(0.2, t)) / std::log(2.0);
  EXPECT_NEAR(beta.passing_relative(0.01), exact_tn(0.2, t) * std::pow(0.5, slope), 1e-10);
  // A general α: I_x(a, 1) = x^a.
  const ProgenyCurve general(ProgenyFamily::beta, t, {{3, 0.5, 1.0}});
  EXPECT_NEAR(general.passing_relative(1.0 / 3.0), 100.0 * std::sqrt(0.3), 1e-10);
}

TEST(ProgenyCurve, RejectsBadT10AndTablesThatDecreaseWithSize) {
  EXPECT_THROW(ProgenyCurve(ProgenyFamily::linear, 0.0), std::invalid_argument);
  EXPECT_THROW(ProgenyCurve(ProgenyFamily::gaudin_schumann, 100.5), std::invalid_argument);
  EXPECT_THROW(ProgenyCurve(ProgenyFamily::beta, 20.0), std::invalid_argument);  // no table
  // t25 > t10 with β < 1 is impossible: reject rather than build a curve that falls with size.
  EXPECT_THROW(ProgenyCurve(ProgenyFamily::beta, 20.0, {{25, 1.0, 3.0}}), std::invalid_argument);
}

// Mass fraction of the realised sample that the deviation bound charges: the largest fragment (its
// step), the smallest (it may be cut to the remaining mass), the fine leftovers and the residue.
struct Charges {
  double largest = 0.0, smallest = 0.0, leftover = 0.0, residue = 0.0;
};

Charges charges(const FragmentSample &s, const ProgenyCurve &curve, double mass, double size,
                double min_size) {
  Charges c;
  c.residue = 1.0 - curve.top_passing() / 100.0;
  for (const Fragment &f : s.fragments) {
    const double w = f.mass / mass;
    if (c.residue > 0.0 && std::abs(w - c.residue) < 1e-12) continue;
    c.largest = std::max(c.largest, w);
  }
  if (!s.fragments.empty()) c.smallest = s.fragments.back().mass / mass;
  c.leftover = std::max(0.0, s.fines.mass / mass - curve.passing(min_size, size) / 100.0);
  return c;
}

TEST(SampleFragments, ConservesMassExactlyOverManyRandomParents) {
  BodyRng draw(5, 0, 0, RandomStream::geometry);
  const ProgenyFamily families[] = {ProgenyFamily::linear, ProgenyFamily::gaudin_schumann,
                                    ProgenyFamily::beta};
  for (int parent = 0; parent < 10000; ++parent) {
    const double size = 0.005 + 0.035 * draw.uniform();
    const double mass = sphere_mass(size) * (0.5 + draw.uniform());  // sizes need not be d_eq
    const double t = 2.0 + 60.0 * draw.uniform();
    const double min_size = size * (0.05 + 0.15 * draw.uniform());
    const double jitter = draw.uniform();
    const ProgenyCurve curve(families[parent % 3], t, analytic_table);
    BodyRng rng(17, parent, 1, RandomStream::fragments);
    const FragmentSample s = sample_fragments(mass, size, density, curve, min_size, rng, jitter);

    std::vector<double> masses{s.fines.mass};
    for (const Fragment &f : s.fragments) {
      ASSERT_GE(f.size, min_size) << "parent " << parent;
      ASSERT_GT(f.mass, 0.0);
      ASSERT_NEAR(f.size, sphere_equivalent_size(f.mass, density), 1e-12 * f.size);
      masses.push_back(f.mass);
    }
    ASSERT_GE(s.fines.mass, 0.0);
    ASSERT_NEAR(compensated_sum(masses), mass, 1e-12 * mass) << "parent " << parent;
    ASSERT_TRUE(
        std::is_sorted(s.fragments.begin(), s.fragments.end(),
                       [](const Fragment &a, const Fragment &b) { return a.size > b.size; }));

    // Deterministic bound (see sample_fragments): one straddling fragment at max(θ, 1 − θ) ≤
    // (1 + jitter)/2 of its mass, plus the fragments and leftovers the walk cut short.
    const Charges c = charges(s, curve, mass, size, min_size);
    const double bound =
        100.0 * ((0.5 + 0.5 * jitter) * c.largest + c.smallest + c.leftover + c.residue);
    ASSERT_LE(realised_curve_deviation(s, curve, mass, size, min_size), bound + 1e-9)
        << "parent " << parent << " family " << to_string(curve.family()) << " t10 " << t;
  }
}

TEST(SampleFragments, DeviationIsSetByTheLargestFragment) {
  // sup|F − P| ≥ w_max/2 for any sample (F jumps by w_max where P is continuous); the midpoint rule
  // reaches it, jitter 0.5 gives E[max(θ, 1 − θ)] = 0.625 of w_max on average.
  const double size = 0.020, mass = sphere_mass(size), min_size = 1e-3;
  for (const ProgenyFamily family : {ProgenyFamily::gaudin_schumann, ProgenyFamily::beta}) {
    const ProgenyCurve curve(family, 20.0, analytic_table);
    double ratio_midpoint = 0.0, ratio_default = 0.0;
    const int seeds = 200;
    for (int seed = 0; seed < seeds; ++seed) {
      BodyRng a(seed, 1, 0, RandomStream::fragments), b(seed, 1, 0, RandomStream::fragments);
      const FragmentSample midpoint =
          sample_fragments(mass, size, density, curve, min_size, a, 0.0);
      const FragmentSample jittered = sample_fragments(mass, size, density, curve, min_size, b);
      const double w_mid = 100.0 * midpoint.fragments.front().mass / mass;
      const double w_jit = 100.0 * jittered.fragments.front().mass / mass;
      const double d_mid = realised_curve_deviation(midpoint, curve, mass, size, min_size);
      const double d_jit = realised_curve_deviation(jittered, curve, mass, size, min_size);
      EXPECT_GE(d_jit, 0.5 * w_jit - 1e-9);
      ratio_midpoint += d_mid / w_mid / seeds;
      ratio_default += d_jit / w_jit / seeds;
    }
    EXPECT_NEAR(ratio_midpoint, 0.5, 0.01) << to_string(family);
    EXPECT_NEAR(ratio_default, 0.625, 0.03) << to_string(family);
  }
}

TEST(SampleFragments, MeanRealisedCurveFollowsPBelowTheCoarsestFragments) {
  // Averaged over seeds, the mass passing L/10 and L/4 matches P within 4 standard errors plus a
  // quarter of the mass fraction w(x) of one fragment of that size: near the top of the curve few
  // fragments lie above x, so where the straddling one falls is not yet mixed and its count keeps
  // a bias of a fraction of w(x) (0.17 w(x) measured at the worst case here, linear t10 = 25 at
  // L/4). jitter 1 is far worse (−2.9 % at L/4 for gaudin-schumann): see sample_fragments.
  const double size = 0.020, mass = sphere_mass(size), min_size = 1e-3;
  for (const ProgenyFamily family :
       {ProgenyFamily::linear, ProgenyFamily::gaudin_schumann, ProgenyFamily::beta}) {
    const ProgenyCurve curve(family, 25.0, analytic_table);
    for (const double sieve : {size / 10, size / 4}) {
      const int seeds = 400;
      double sum = 0.0, sum2 = 0.0;
      for (int seed = 0; seed < seeds; ++seed) {
        BodyRng rng(seed, 2, 0, RandomStream::fragments);
        const FragmentSample s = sample_fragments(mass, size, density, curve, min_size, rng);
        double finer = s.fines.mass;
        for (const Fragment &f : s.fragments)
          if (f.size <= sieve) finer += f.mass;
        const double error = 100.0 * finer / mass - curve.passing(sieve, size);
        sum += error;
        sum2 += error * error;
      }
      const double mean = sum / seeds, se = std::sqrt((sum2 / seeds - mean * mean) / seeds);
      const double w = 100.0 * sphere_mass(sieve) / mass;
      EXPECT_LT(std::abs(mean), 4.0 * se + 0.25 * w) << to_string(family) << " sieve " << sieve;
    }
  }
}

TEST(SampleFragments, FinesRecordIsACumulativeCurveOfTheFinesMass) {
  const double size = 0.020, mass = sphere_mass(size), min_size = 2e-3;
  const ProgenyCurve curve(ProgenyFamily::gaudin_schumann, 30.0);
  BodyRng rng(1, 1, 0, RandomStream::fragments);
  const FragmentSample s = sample_fragments(mass, size, density, curve, min_size, rng, 0.5, 8);
  const FinesRecord &f = s.fines;
  ASSERT_EQ(f.sizes.size(), 8u);
  ASSERT_EQ(f.passing.size(), 8u);
  EXPECT_EQ(f.sizes.back(), min_size);
  EXPECT_EQ(f.passing.back(), 100.0);
  EXPECT_TRUE(std::is_sorted(f.passing.begin(), f.passing.end()));
  EXPECT_GE(f.mass, mass * curve.passing(min_size, size) / 100.0 * (1 - 1e-12));
  const std::vector<double> bins = f.bin_masses();
  EXPECT_NEAR(compensated_sum(bins), f.mass, 1e-12 * f.mass);
  // Below the leftovers, the fines follow P scaled to their mass: at a quarter of min_size
  // P(x)/P(min_size) = (1/4)^m of the curve's own share of the fines.
  const double own = mass * curve.passing(min_size, size) / 100.0;
  EXPECT_NEAR(f.passing[1] * f.mass / 100.0, own * std::pow(0.25, std::log10(100.0 / 30.0)),
              1e-12 * own);
}

TEST(SampleFragments, SameKeySameFragments) {
  const double size = 0.015, mass = sphere_mass(size);
  const ProgenyCurve curve(ProgenyFamily::linear, 35.0);
  BodyRng a(9, 4, 1, RandomStream::fragments), b(9, 4, 1, RandomStream::fragments);
  const FragmentSample x = sample_fragments(mass, size, density, curve, 1e-3, a);
  const FragmentSample y = sample_fragments(mass, size, density, curve, 1e-3, b);
  ASSERT_EQ(x.fragments.size(), y.fragments.size());
  for (size_t i = 0; i < x.fragments.size(); ++i)
    EXPECT_EQ(x.fragments[i].mass, y.fragments[i].mass);
  EXPECT_EQ(x.fines.mass, y.fines.mass);
}

TEST(SampleFragments, WeakLinearBreakageLeavesOneResidue) {
  // linear with t10 = 4: 60 % of the mass passes no size below L, so it stays as one fragment.
  const double size = 0.020, mass = sphere_mass(size);
  const ProgenyCurve curve(ProgenyFamily::linear, 4.0);
  BodyRng rng(3, 3, 0, RandomStream::fragments);
  const FragmentSample s = sample_fragments(mass, size, density, curve, 1e-3, rng);
  ASSERT_FALSE(s.fragments.empty());
  EXPECT_NEAR(s.fragments.front().mass, 0.6 * mass, 1e-12 * mass);
  EXPECT_LT(s.fragments.front().size, size);
}

TEST(SampleFragments, BadArgumentsNameTheirValue) {
  const ProgenyCurve curve(ProgenyFamily::linear, 20.0);
  BodyRng rng(1, 1, 0, RandomStream::fragments);
  try {
    sample_fragments(1e-3, 0.01, density, curve, 0.01, rng);
    FAIL() << "min_size = parent size accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("min_size = 0.01"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sample_fragments(0.0, 0.01, density, curve, 1e-3, rng), std::invalid_argument);
  EXPECT_THROW(sample_fragments(1e-3, 0.01, -1.0, curve, 1e-3, rng), std::invalid_argument);
  EXPECT_THROW(sample_fragments(1e-3, 0.01, density, curve, 1e-3, rng, 1.5), std::invalid_argument);
  EXPECT_THROW(sample_fragments(1e-3, 0.01, density, curve, 1e-3, rng, 0.5, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace crush::tavares
