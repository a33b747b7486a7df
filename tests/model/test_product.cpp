#include "model/product.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crush {
namespace {

// Synthetic ledgers in grams and millimetres for readability; the ledger itself is SI.
struct Synthetic {
  Ledger ledger;
  explicit Synthetic(double feed_size_mm) {
    ledger.header.feed_size = 1e-3 * feed_size_mm;
    ledger.header.seed = 1;
  }
  Synthetic &body(double d_eq_mm, double grams, double d_sieve_mm = -1.0) {
    LedgerRow r;
    r.id = static_cast<long long>(ledger.rows.size()) + 2;
    r.parent = 1;
    r.generation = 1;
    r.mass = 1e-3 * grams;
    r.d_eq = 1e-3 * d_eq_mm;
    r.d_sieve = 1e-3 * (d_sieve_mm > 0.0 ? d_sieve_mm : d_eq_mm);
    ledger.rows.push_back(r);
    ledger.header.feed_mass += r.mass;
    return *this;
  }
  Synthetic &fines(double upper_mm, double grams) {
    body(upper_mm, grams);
    ledger.rows.back().kind = LedgerKind::fines;
    ledger.rows.back().id = 1;
    return *this;
  }
};

Product product(const Synthetic &s, double bin_mm = 1.0, SizeDefinition size = SizeDefinition::d_eq) {
  ProductOptions options;
  options.bin_mm = bin_mm;
  options.size = size;
  return compute_product(s.ledger, options);
}

// Passing % at the standard series 0.85 ... 19 mm.
std::vector<double> passing_percent(const Product &p) {
  std::vector<double> out;
  for (const SievePassing &s : p.passing) out.push_back(s.percent);
  return out;
}

void expect_near_all(const std::vector<double> &got, const std::vector<double> &want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << "entry " << i;
}

TEST(Product, SingleUnbrokenBody) {
  Synthetic s(20.0);
  s.body(20.0, 9.0, 16.0);
  const Product p = product(s);
  EXPECT_EQ(p.count, 1);
  EXPECT_DOUBLE_EQ(p.largest_mm, 20.0);
  EXPECT_DOUBLE_EQ(p.mean_mm, 20.0);
  expect_near_all(passing_percent(p), {0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(p.t10_percent, 0.0);
  EXPECT_DOUBLE_EQ(p.eta, 1.0);  // one occupied bin is a continuous run of one bin
  ASSERT_EQ(p.bins.size(), 21u);  // bins [0,1) ... [20,21)
  EXPECT_EQ(p.bins[20].count, 1);
  EXPECT_DOUBLE_EQ(p.bins[20].mass_percent, 100.0);

  const Product sieve = product(s, 1.0, SizeDefinition::d_sieve);
  EXPECT_DOUBLE_EQ(sieve.largest_mm, 16.0);
  expect_near_all(passing_percent(sieve), {0, 0, 0, 0, 0, 0, 0, 0, 0, 100});
  EXPECT_EQ(sieve.bins.size(), 17u);
}

TEST(Product, IsolatedBigFragmentAndContinuousFinesRun) {
  Synthetic s(20.0);
  s.body(0.5, 1).body(1.5, 1).body(2.5, 1).body(3.5, 1).body(15.5, 6);
  const Product p = product(s);
  EXPECT_EQ(p.count, 5);
  EXPECT_DOUBLE_EQ(p.largest_mm, 15.5);
  EXPECT_DOUBLE_EQ(p.mean_mm, (0.5 + 1.5 + 2.5 + 3.5 + 15.5) / 5);
  expect_near_all(passing_percent(p), {10, 10, 20, 20, 30, 40, 40, 40, 40, 100});
  // The residue at 15.5 mm is separated by empty bins: the run is bins 0..3 with 4 g of 10 g.
  EXPECT_NEAR(p.eta, 0.4, 1e-12);
  EXPECT_EQ(p.eta_run.first, 0u);
  EXPECT_EQ(p.eta_run.length, 4u);
  // t10 at 2 mm between the points (1.5 mm, 20 %) and (2.5 mm, 30 %), linear in log size.
  EXPECT_DOUBLE_EQ(p.t10_size_mm, 2.0);
  EXPECT_NEAR(p.t10_percent, 20.0 + 10.0 * std::log(2.0 / 1.5) / std::log(2.5 / 1.5), 1e-9);
  EXPECT_NEAR(p.t10_percent, 25.6317, 1e-4);
}

TEST(Product, GapsPickTheLongestRun) {
  Synthetic s(20.0);
  s.body(0.2, 1).body(1.2, 1).body(3.3, 1).body(4.4, 1).body(5.5, 1).body(8.8, 5);
  const Product p = product(s);
  EXPECT_NEAR(p.eta, 0.3, 1e-12);
  EXPECT_EQ(p.eta_run.first, 3u);
  EXPECT_EQ(p.eta_run.length, 3u);
  // With 2 mm bins the bins 0,1,2 (0.2..5.5 mm) join into one run of 5 g, bin 4 holds 8.8 mm.
  const Product wide = product(s, 2.0);
  EXPECT_NEAR(wide.eta, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(wide.bin_mm, 2.0);
}

TEST(Product, TiesGoToMoreMassThenToTheFinerRun) {
  Synthetic heavier(20.0);
  heavier.body(0.5, 1).body(1.5, 1).body(4.5, 3).body(5.5, 4);
  EXPECT_NEAR(product(heavier).eta, 7.0 / 9.0, 1e-12);
  EXPECT_EQ(product(heavier).eta_run.first, 4u);

  Synthetic equal(20.0);
  equal.body(0.5, 1).body(1.5, 1).body(4.5, 1).body(5.5, 1);
  EXPECT_NEAR(product(equal).eta, 0.5, 1e-12);
  EXPECT_EQ(product(equal).eta_run.first, 0u);
}

TEST(Product, EverythingInOneBin) {
  Synthetic s(35.0);
  s.body(3.1, 1).body(3.4, 2).body(3.9, 3);
  const Product p = product(s);
  EXPECT_DOUBLE_EQ(p.eta, 1.0);
  ASSERT_EQ(p.bins.size(), 4u);
  EXPECT_EQ(p.bins[3].count, 3);
  EXPECT_DOUBLE_EQ(p.bins[3].mass_percent, 100.0);
  EXPECT_DOUBLE_EQ(p.bins[2].passing_percent, 0.0);
  EXPECT_DOUBLE_EQ(p.bins[3].passing_percent, 100.0);
  expect_near_all(passing_percent(p), {0, 0, 0, 0, 100.0 / 6, 100, 100, 100, 100, 100});
  // t10 at 3.5 mm between (3.4 mm, 50 %) and (3.9 mm, 100 %).
  EXPECT_NEAR(p.t10_percent, 50.0 + 50.0 * std::log(3.5 / 3.4) / std::log(3.9 / 3.4), 1e-9);
  // Below the smallest size nothing passes; at and above the largest everything does.
  const std::vector<Piece> pieces = ledger_pieces(s.ledger, SizeDefinition::d_eq);
  EXPECT_EQ(interpolated_passing(pieces, 3.0, 6e-3), 0.0);
  EXPECT_NEAR(interpolated_passing(pieces, 3.1, 6e-3), 100.0 / 6, 1e-9);
  EXPECT_NEAR(interpolated_passing(pieces, 3.9, 6e-3), 100.0, 1e-9);
  EXPECT_NEAR(interpolated_passing(pieces, 50.0, 6e-3), 100.0, 1e-9);
}

TEST(Product, SizeDefinitionChangesSievesAndBins) {
  Synthetic s(20.0);
  s.body(2.5, 1, 2.0).body(12.0, 3, 9.0);
  const Product eq = product(s, 1.0, SizeDefinition::d_eq);
  const Product sieve = product(s, 1.0, SizeDefinition::d_sieve);
  expect_near_all(passing_percent(eq), {0, 0, 0, 0, 25, 25, 25, 25, 100, 100});
  expect_near_all(passing_percent(sieve), {0, 0, 0, 25, 25, 25, 25, 100, 100, 100});
  EXPECT_DOUBLE_EQ(eq.mean_mm, 7.25);
  EXPECT_DOUBLE_EQ(sieve.mean_mm, 5.5);
  EXPECT_EQ(eq.bins[2].count, 1);
  EXPECT_EQ(sieve.bins[2].count, 1);  // 2.0 mm lies on the edge: bin [2, 3)
  EXPECT_EQ(sieve.bins[9].count, 1);
  EXPECT_EQ(to_string(parse_size_definition("d_sieve")), "d_sieve");
  EXPECT_THROW(parse_size_definition("d_max"), std::runtime_error);
}

TEST(Product, FinesCountInTheBinsOfTheirUpperSizeAndOnlyByMass) {
  Synthetic s(20.0);
  s.fines(0.5, 1).fines(1.0, 2).body(1.0, 1).body(10.0, 6);
  const Product p = product(s);
  EXPECT_EQ(p.count, 2);  // fines are not fragments
  EXPECT_DOUBLE_EQ(p.mean_mm, 5.5);
  EXPECT_NEAR(p.fines_mass_kg, 3e-3, 1e-15);
  // Fines of upper size 1 mm lie in (0, 1]; a body of exactly 1 mm in [1, 2).
  EXPECT_EQ(p.bins[0].count, 0);
  EXPECT_NEAR(p.bins[0].mass_percent, 30.0, 1e-9);
  EXPECT_NEAR(p.bins[0].fines_mass_kg, 3e-3, 1e-15);
  EXPECT_EQ(p.bins[1].count, 1);
  // Runs: bins 0-1 (4 g) and bin 10 (6 g): the longer one wins although it is lighter.
  EXPECT_NEAR(p.eta, 0.4, 1e-12);
  // A fines row of upper size d passes every sieve >= d, and so does a body of size d.
  const std::vector<Piece> pieces = ledger_pieces(s.ledger, SizeDefinition::d_eq);
  EXPECT_NEAR(percent_passing(pieces, 0.5, 1e-2), 10.0, 1e-9);
  EXPECT_NEAR(percent_passing(pieces, 0.99, 1e-2), 10.0, 1e-9);
  EXPECT_NEAR(percent_passing(pieces, 1.0, 1e-2), 40.0, 1e-9);
  expect_near_all(passing_percent(p), {10, 40, 40, 40, 40, 40, 40, 40, 100, 100});
  // t10 at 2 mm between (1 mm, 40 %) and (10 mm, 100 %).
  EXPECT_NEAR(p.t10_percent, 40.0 + 60.0 * std::log(2.0) / std::log(10.0), 1e-9);
}

TEST(Product, UserSievesAreSortedAndEnergyIsReported) {
  Synthetic s(20.0);
  s.body(1.0, 1).body(5.0, 3);
  s.ledger.header.set("e_dissipated", "42.5");
  ProductOptions options;
  options.sieves_mm = {5.0, 0.5, 1.0};
  const Product p = compute_product(s.ledger, options);
  ASSERT_EQ(p.passing.size(), 3u);
  EXPECT_EQ(p.passing[0].sieve_mm, 0.5);
  EXPECT_DOUBLE_EQ(p.passing[1].percent, 25.0);
  EXPECT_DOUBLE_EQ(p.passing[2].percent, 100.0);
  EXPECT_EQ(p.e_dissipated, 42.5);
  EXPECT_FALSE(product(Synthetic(20.0).body(1.0, 1)).e_dissipated.has_value());
  options.sieves_mm = {-1.0};
  EXPECT_THROW(compute_product(s.ledger, options), std::runtime_error);
  options.sieves_mm = {1.0};
  options.bin_mm = 0.0;
  EXPECT_THROW(compute_product(s.ledger, options), std::runtime_error);
  options.bin_mm = 1e-9;
  EXPECT_THROW(compute_product(s.ledger, options), std::runtime_error);
}

TEST(Product, MassDistributionSumsToHundredPercent) {
  Synthetic s(20.0);
  for (int i = 1; i <= 40; ++i) s.body(0.37 * i, 0.1 * i);
  s.fines(0.25, 0.7);
  const Product p = product(s, 0.5);
  double percent = 0.0;
  int count = 0;
  for (const SizeBin &b : p.bins) {
    percent += b.mass_percent;
    count += b.count;
  }
  EXPECT_NEAR(percent, 100.0, 1e-9);
  EXPECT_EQ(count, 40);
  EXPECT_NEAR(p.bins.back().passing_percent, 100.0, 1e-9);
}

}  // namespace
}  // namespace crush
