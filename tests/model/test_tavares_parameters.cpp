#include "model/tavares_parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace crush::tavares {
namespace {

// Expects validate() to throw std::invalid_argument whose message contains every fragment.
void expect_rejected(const std::function<void(Parameters &)> &spoil, const std::string &keyword,
                     const std::string &value) {
  Parameters p;
  spoil(p);
  try {
    p.validate();
    FAIL() << keyword << " = " << value << " accepted";
  } catch (const std::invalid_argument &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(keyword + " = " + value), std::string::npos) << what;
    EXPECT_NE(what.find("must be"), std::string::npos) << what;
  }
}

TEST(TavaresParameters, DefaultsAreTheSpecLimestone) {
  const Parameters p;
  EXPECT_EQ(p.sigma2, 0.09);
  EXPECT_EQ(p.emax_ratio, 4.0);
  EXPECT_EQ(p.e_inf, 150.0);
  EXPECT_EQ(p.d0, 0.79e-3);
  EXPECT_EQ(p.phi, 1.3);
  EXPECT_EQ(p.gamma, 5.0);
  EXPECT_EQ(p.A, 63.4);
  EXPECT_EQ(p.b_prime, 0.033);
  EXPECT_EQ(p.progeny, ProgenyFamily::linear);
  EXPECT_NO_THROW(p.validate());
}

TEST(TavaresParameters, OutOfRangeValuesNameKeywordAndValue) {
  expect_rejected([](Parameters &p) { p.sigma2 = 0; }, "sigma2", "0");
  expect_rejected([](Parameters &p) { p.sigma2 = -0.5; }, "sigma2", "-0.5");
  expect_rejected([](Parameters &p) { p.emax_ratio = 1; }, "emax_ratio", "1");
  expect_rejected([](Parameters &p) { p.e_inf = 0; }, "e_inf", "0");
  expect_rejected([](Parameters &p) { p.d0 = -1e-3; }, "d0", "-0.001");
  expect_rejected([](Parameters &p) { p.phi = -1; }, "phi", "-1");
  expect_rejected([](Parameters &p) { p.gamma = 0; }, "gamma", "0");
  expect_rejected([](Parameters &p) { p.A = 0; }, "A", "0");
  expect_rejected([](Parameters &p) { p.A = 100.5; }, "A", "100.5");
  expect_rejected([](Parameters &p) { p.b_prime = 0; }, "b_prime", "0");
  expect_rejected([](Parameters &p) { p.e_min = -1; }, "e_min", "-1");
  expect_rejected([](Parameters &p) { p.min_size = 0; }, "min_size", "0");
  expect_rejected([](Parameters &p) { p.sigma2 = std::nan(""); }, "sigma2", "nan");
  Parameters edge;
  edge.d0 = 0.0;
  edge.phi = 0.0;
  edge.A = 100.0;
  EXPECT_NO_THROW(edge.validate());
}

TEST(TavaresParameters, BetaTableIsCheckedWhenTheFamilyIsBeta) {
  Parameters p;
  p.progeny = ProgenyFamily::beta;
  EXPECT_THROW(p.validate(), std::invalid_argument);  // no table
  p.beta_table = {{2, 1.5, 0.8}, {4, 1.2, 1.0}};
  EXPECT_NO_THROW(p.validate());
  for (const BetaRow bad :
       {BetaRow{1, 1, 1}, BetaRow{3, 0, 1}, BetaRow{3, 1, -1}, BetaRow{4, 1, 1}}) {
    Parameters q = p;
    q.beta_table.push_back(bad);
    EXPECT_THROW(q.validate(), std::invalid_argument)
        << bad.n << " " << bad.alpha << " " << bad.beta;
  }
}

TEST(TavaresParameters, ParsesBetaTablesAndKeywords) {
  const auto table =
      parse_beta_table("# n alpha beta\n2 1.5 0.8\n4 1.2 1.0 ; 25 0.9 2.5\n\n", "test");
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[2].n, 25.0);
  EXPECT_EQ(table[2].beta, 2.5);
  try {
    parse_beta_table("2 1.5\n", "table.txt");
    FAIL() << "a row of two numbers accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("table.txt:1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_beta_table("2 1.5 0.8 7\n", "t"), std::invalid_argument);
  EXPECT_EQ(parse_progeny_family("gaudin-schumann"), ProgenyFamily::gaudin_schumann);
  EXPECT_EQ(parse_t10_normalisation("fracture"), T10Normalisation::fracture);
  EXPECT_EQ(parse_t10_normalisation("dimensional"), T10Normalisation::dimensional);
  EXPECT_EQ(parse_inherited_energy("count"), InheritedEnergy::count);
  EXPECT_EQ(parse_inherited_energy("discount"), InheritedEnergy::discount);
  EXPECT_THROW(parse_inherited_energy("all"), std::invalid_argument);
  EXPECT_EQ(to_string(parse_progeny_family("beta")), "beta");
  try {
    parse_progeny_family("rosin");
    FAIL() << "unknown family accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("linear, gaudin-schumann or beta"), std::string::npos);
  }
  EXPECT_THROW(parse_t10_normalisation("e50"), std::invalid_argument);
}

}  // namespace
}  // namespace crush::tavares
