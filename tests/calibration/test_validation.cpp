// Validation of a DEM fit without the DEM (src/calibration/validation.h): the breakage.in a fit
// wrote read back, and each point's error, interval, percentile and verdict from given runs.
#include "calibration/validation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace crush::calibration::dem {
namespace {

std::string write_file(const std::string &name, const std::string &text) {
  const auto dir = std::filesystem::temp_directory_path() / "crush_test_validation";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(CalibrationValidation, ABreakageIncludeReadsBackItsParametersAndVariant) {
  tavares::Parameters p;
  p.A = 41.25;
  p.b_prime = 0.61;
  p.e_inf = 180.0;
  Variant v;
  v.progeny = tavares::ProgenyFamily::gaudin_schumann;
  v.inherited = tavares::InheritedEnergy::count;
  const auto [q, w] = read_breakage_include(write_file("fit.in", breakage_include(p, v, {"a fit"})));
  EXPECT_DOUBLE_EQ(q.A, 41.25);
  EXPECT_DOUBLE_EQ(q.b_prime, 0.61);
  EXPECT_DOUBLE_EQ(q.e_inf, 180.0);
  EXPECT_DOUBLE_EQ(q.gamma, p.gamma);
  EXPECT_EQ(w.tag(), v.tag());
  EXPECT_EQ(q.progeny, tavares::ProgenyFamily::gaudin_schumann);
  try {
    read_breakage_include(write_file("bad.in", "variable tav_A equal 120\n"));
    FAIL() << "A = 120 read";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("bad.in: tavares: A = 120 is not allowed"), std::string::npos) << e.what();
  }
}

// Four runs of one sieve: mean 12, sd sqrt(20/3); the 95 % interval of the mean is
// t(0.975, 3) sd / 2 = 3.182 x 2.582 / 2 either side.
TEST(CalibrationValidation, PointsGiveErrorIntervalPercentileAndVerdict) {
  Experiment e;
  e.name = "r";
  e.scene = Scene::rotary;
  e.sieves = {{2.36, 10.0, 1.0, 2}, {9.5, 50.0, 1.0, 3}};
  e.eta = 0.4;
  e.largest_mm = 10.0;
  std::vector<RunResult> runs;
  for (const double p : {8.0, 10.0, 14.0, 16.0}) {
    RunResult r;
    r.passing = {p, 80.0};
    r.eta = 0.4;
    r.largest_mm = 11.0;
    runs.push_back(r);
  }
  const std::vector<PointCheck> c = check_points({e}, {runs}, 0.25, 1.0);
  ASSERT_EQ(c.size(), 4u);  // two sieves, eta, largest
  EXPECT_EQ(c[0].measure, "passing");
  EXPECT_DOUBLE_EQ(c[0].predicted, 12.0);
  EXPECT_DOUBLE_EQ(c[0].error, 2.0);
  EXPECT_NEAR(c[0].sd, std::sqrt(40.0 / 3.0), 1e-12);
  EXPECT_NEAR(c[0].half_width, 3.182446305 * std::sqrt(40.0 / 3.0) / 2.0, 1e-6);
  EXPECT_DOUBLE_EQ(c[0].percentile, 37.5);  // 8 below 10, 10 equal (half)
  EXPECT_DOUBLE_EQ(c[0].allowed, 2.5);      // 0.25 x 10 % points
  EXPECT_TRUE(c[0].within);
  EXPECT_FALSE(c[1].within);                // 80 predicted, 50 measured: 30 > 12.5
  EXPECT_DOUBLE_EQ(c[1].percentile, 0.0);    // every run above the measured value
  EXPECT_EQ(c[2].measure, "eta");
  EXPECT_DOUBLE_EQ(c[2].measured, 40.0);    // in % (100 eta)
  EXPECT_TRUE(c[2].within);
  EXPECT_EQ(c[3].unit, "mm");
  EXPECT_DOUBLE_EQ(c[3].allowed, 2.5);      // relative only: no absolute floor in mm
  EXPECT_TRUE(c[3].within);
  // A small value: the absolute floor of 1 % point applies.
  e.sieves = {{2.36, 1.0, 1.0, 2}};
  for (RunResult &r : runs) r.passing = {1.8};
  const std::vector<PointCheck> small = check_points({e}, {runs}, 0.25, 1.0);
  EXPECT_DOUBLE_EQ(small[0].allowed, 1.0);
  EXPECT_TRUE(small[0].within);
  // Every piece passes: 100 − 1e-14 from the sum of the masses ties with a measured 100.
  e.sieves = {{13.2, 100.0, 1.0, 2}};
  for (RunResult &r : runs) r.passing = {100.0 - 1e-14};
  const std::vector<PointCheck> all = check_points({e}, {runs}, 0.25, 1.0);
  EXPECT_DOUBLE_EQ(all[0].percentile, 50.0);
  EXPECT_EQ(all[0].sd, 0.0);
  EXPECT_EQ(all[0].error, 0.0);
  EXPECT_THROW(check_points({e}, {{}}, 0.25, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace crush::calibration::dem
