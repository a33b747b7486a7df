// DEM calibration without the DEM (src/calibration/calibration_dem.h, plate_run.h): the experiments file
// reader and its errors, free parameters, the breakage include, the deck edits, the objective,
// and the fit driven by a stand-in simulator whose truth is known.
#include "calibration/calibration_dem.h"
#include "calibration/plate_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace crush::calibration::dem {
namespace {

std::string write_file(const std::string &name, const std::string &text) {
  const auto dir = std::filesystem::temp_directory_path() / "crush_test_calibration_dem";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string &text) {
  try {
    read_experiments(write_file("bad.csv", text));
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader = "experiment,shape,speed_m_per_s,sieve_mm,passing_percent\n";

TEST(CalibrationDemExperiments, ReadsGroupsSortsAndConverts) {
  const std::string path = write_file("good.csv",
                                      "# comment\n"
                                      "experiment,shape,size_m,speed_m_per_s,sieve_mm,passing_percent,weight,largest_mm,fraction_broken\n"
                                      "a,5,0.02,25.2,9.5,40,1,15,0.9\n"
                                      "a,5,0.02,25.2,2.36,10,2,,\n"
                                      "b,7,,18,4.75,5,,,\n");
  const std::vector<Experiment> e = read_experiments(path);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].name, "a");
  EXPECT_EQ(e[0].shape, 5);
  EXPECT_NEAR(e[0].mass_kg, 2700.0 * M_PI * 0.02 * 0.02 * 0.02 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(e[0].speed, 25.2);
  ASSERT_EQ(e[0].sieves.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0].sieves[0].size_mm, 2.36);  // sorted by size
  EXPECT_DOUBLE_EQ(e[0].sieves[0].weight, 2.0);
  EXPECT_EQ(e[0].sieves[0].line, 4);
  EXPECT_DOUBLE_EQ(*e[0].largest_mm, 15.0);
  EXPECT_DOUBLE_EQ(*e[0].fraction_broken, 0.9);
  EXPECT_EQ(e[1].shape, 7);
  EXPECT_EQ(e[1].mass_kg, 0.0);  // the shape's own mass
  EXPECT_FALSE(e[1].largest_mm.has_value());
  EXPECT_DOUBLE_EQ(shape_mass(7), 0.0076);
}

TEST(CalibrationDemExperiments, ErrorsNameLineAndField) {
  EXPECT_NE(error_of("experiment,shape,speed_m_per_s,sieve_mm\na,5,20,1\n").find(":1: the header lacks the column passing_percent"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,5,20,2.36,30\na,5,20,4.75,20\n")
                .find(":3: field passing_percent: 20 at sieve 4.75 mm is below 30 at sieve 2.36 mm (line 2)"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,9,20,2.36,30\n").find(":2: field shape: '9' is not allowed; allowed is a particle 1..7"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,5,20,2.36,130\n").find(":2: field passing_percent: 130 is not allowed; allowed is a cumulative"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,5,fast,2.36,30\n").find(":2: field speed_m_per_s: 'fast' is not a number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,5,20,2.36,30\na,5,25,4.75,40\n").find(":3: field speed_m_per_s: '25' differs from '20' on line 2"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,5,20,2.36\n").find(":2: 4 fields, the header has 5"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "a,missing.stl,20,2.36,30\n").find("field shape: cannot read the STL file 'missing.stl'"),
            std::string::npos);
  EXPECT_NE(error_of("experiment,shape,speed,sieve_mm,passing_percent\n").find(":1: unknown column 'speed'"), std::string::npos);
}

// Rotary rows beside plate rows: the scene, its speed, the further measures and the weight.
TEST(CalibrationDemExperiments, ReadsRotaryRowsBesidePlateRows) {
  const std::string path = write_file("joint.csv",
                                      "experiment,scene,shape,speed_m_per_s,rpm,sieve_mm,passing_percent,above_mm,above_percent,eta,"
                                      "experiment_weight\n"
                                      "p,,5,25.2,,2.36,10,,,,\n"
                                      "r,rotary,7,,1200,9.5,40,13.2,30,0.3,2\n"
                                      "r,rotary,7,,,4.75,20,,,,\n"
                                      "r,rotary,7,,,2.36,8,,,,\n");
  const std::vector<Experiment> e = read_experiments(path);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].scene, Scene::plate);  // no scene: a plate row, as in older files
  EXPECT_DOUBLE_EQ(e[0].speed, 25.2);
  EXPECT_DOUBLE_EQ(e[0].weight, 1.0);
  EXPECT_EQ(e[1].scene, Scene::rotary);
  EXPECT_DOUBLE_EQ(e[1].rpm, 1200.0);
  EXPECT_DOUBLE_EQ(e[1].weight, 2.0);
  EXPECT_DOUBLE_EQ(*e[1].above_mm, 13.2);
  EXPECT_DOUBLE_EQ(*e[1].above_percent, 30.0);
  EXPECT_DOUBLE_EQ(*e[1].eta, 0.3);
  ASSERT_EQ(e[1].sieves.size(), 3u);  // given decreasing, sorted increasing
  EXPECT_DOUBLE_EQ(e[1].sieves[0].size_mm, 2.36);
}

TEST(CalibrationDemExperiments, RotaryErrorsNameLineAndField) {
  const std::string h = "experiment,scene,shape,speed_m_per_s,rpm,sieve_mm,passing_percent\n";
  EXPECT_NE(error_of(h + "r,rotary,7,,,2.36,30\n").find(":2: field rpm: missing for the rotary experiment r; allowed is a rotor speed"),
            std::string::npos);
  EXPECT_NE(error_of(h + "p,plate,7,,900,2.36,30\n").find(":2: field rpm: '900' given for a plate experiment"), std::string::npos);
  EXPECT_NE(error_of(h + "r,rotary,7,,-5,2.36,30\n").find(":2: field rpm: -5 is not allowed; allowed is a rotor speed in rev/min in (0, 5000]"),
            std::string::npos);
  EXPECT_NE(error_of(h + "r,Rotary,7,,900,2.36,30\n").find(":2: field scene: 'Rotary' is not allowed; allowed are plate"), std::string::npos);
  EXPECT_NE(error_of(h + "r,rotary,7,,900,2.36,30\nr,rotary,7,,1000,4.75,40\n").find(":3: field rpm: '1000' differs from '900' on line 2"),
            std::string::npos);
  // a first row without scene is a plate row: a later "rotary" contradicts it, a later "plate" does not
  EXPECT_NE(error_of(h + "r,,7,20,,2.36,30\nr,rotary,7,,,4.75,40\n").find(":3: field scene: 'rotary' differs from 'plate' on line 2"),
            std::string::npos);
  EXPECT_EQ(error_of(h + "p,,5,20,,2.36,30\np,plate,5,,,4.75,40\n"), "no error");
  EXPECT_NE(error_of(h + "r,rotary,7,,900,2.36,10\nr,rotary,7,,900,4.75,20\nr,rotary,7,,900,3.35,15\n")
                .find(":4: field sieve_mm: 3.35 mm after 4.75 mm (line 3) breaks the increasing order"),
            std::string::npos);
  EXPECT_NE(error_of("experiment,scene,shape,rpm,sieve_mm,passing_percent,above_mm\nr,rotary,7,900,2.36,10,9.5\n")
                .find(":2: field above_percent: missing for experiment r, which gives above_mm"),
            std::string::npos);
  EXPECT_NE(error_of("experiment,scene,shape,rpm,sieve_mm,passing_percent,experiment_weight\nr,rotary,7,900,2.36,10,-1\n")
                .find(":2: field experiment_weight: -1 is not allowed; allowed is a weight > 0"),
            std::string::npos);
}

TEST(CalibrationDemParameters, FreeParameterScalesAndErrors) {
  const FreeParameter a = parse_free_parameter("A=20:80");
  EXPECT_EQ(a.name, "A");
  EXPECT_TRUE(a.log_scale);  // a factor 4
  EXPECT_NEAR(a.to_value(0.5), 40.0, 1e-12);
  EXPECT_NEAR(a.to_unit(40.0), 0.5, 1e-12);
  const FreeParameter phi = parse_free_parameter("phi=1:2:1.5");
  EXPECT_FALSE(phi.log_scale);
  EXPECT_DOUBLE_EQ(*phi.start, 1.5);
  EXPECT_NEAR(phi.to_value(0.25), 1.25, 1e-12);
  EXPECT_THROW(parse_free_parameter("alpha=1:2"), std::invalid_argument);
  EXPECT_THROW(parse_free_parameter("A=80:20"), std::invalid_argument);
  EXPECT_THROW(parse_free_parameter("A=20:120"), std::invalid_argument);  // A <= 100
  EXPECT_THROW(parse_free_parameter("A=20:80:90"), std::invalid_argument);
  tavares::Parameters p;
  set_parameter(p, "b_prime", 0.7);
  EXPECT_DOUBLE_EQ(parameter_value(p, "b_prime"), 0.7);
}

TEST(CalibrationDemParameters, VariantsAndBreakageInclude) {
  const std::vector<Variant> v = variants({"e50b", "dimensional"}, {"linear", "gaudin-schumann"}, {"discount"});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[1].tag(), "e50b-gaudin-schumann-discount");
  EXPECT_THROW(variants({"e50b"}, {"cubic"}, {"discount"}), std::invalid_argument);
  tavares::Parameters p;
  p.A = 42.5;
  const std::string text = breakage_include(p, v[3], {"hello"});
  EXPECT_NE(text.find("# hello\n"), std::string::npos);
  EXPECT_NE(text.find("variable tav_A           equal 42.5   # %\n"), std::string::npos);
  EXPECT_NE(text.find("variable tav_b_prime     equal 0.033   # kg/J\n"), std::string::npos);
  EXPECT_NE(text.find("variable t10_norm        index dimensional\n"), std::string::npos);
  EXPECT_NE(text.find("variable progeny         index gaudin-schumann\n"), std::string::npos);
  EXPECT_NE(text.find("variable inherited       index discount\n"), std::string::npos);
}

TEST(CalibrationDemDeck, ProgenyOnTheFixLineAndDeckVariablesPerScene) {
  EXPECT_EQ(feed_with_progeny("fix crush all breakage/tavares t10_norm ${t10_norm} &\n", "beta"),
            "fix crush all breakage/tavares t10_norm ${t10_norm} progeny beta &\n");
  EXPECT_THROW(feed_with_progeny("fix crush all breakage/tavares\n", "beta"), std::invalid_argument);
  EXPECT_EQ(parse_deck_var("min_size=3e-3"), std::make_pair(std::string("min_size"), std::string("3e-3")));
  EXPECT_THROW(parse_deck_var("seed=3"), std::invalid_argument);
  EXPECT_THROW(parse_deck_var("tav_A=3"), std::invalid_argument);
  EXPECT_THROW(parse_deck_var("rpm=900"), std::invalid_argument);            // from the experiments file
  EXPECT_THROW(parse_deck_var("breakage_file=x.in"), std::invalid_argument);  // the candidate's
  EXPECT_THROW(parse_deck_var("preset=full"), std::invalid_argument);         // --preset
  const DeckVar every = parse_scene_deck_var("min_size=3e-3");
  EXPECT_FALSE(every.scene.has_value());
  EXPECT_EQ(every.name, "min_size");
  const DeckVar rotary = parse_scene_deck_var("rotary:fast=1");
  ASSERT_TRUE(rotary.scene.has_value());
  EXPECT_EQ(*rotary.scene, Scene::rotary);
  EXPECT_EQ(rotary.name + "=" + rotary.value, "fast=1");
  EXPECT_EQ(*parse_scene_deck_var("plate:settle=1e-4").scene, Scene::plate);
  EXPECT_THROW(parse_scene_deck_var("stream:rate=1"), std::invalid_argument);
  EXPECT_EQ(text_hash("a"), "af63dc4c8601ec8c");  // FNV-1a 64 of "a"
}

// The progeny's shape as fit parameters: α and β of a beta table's rows, their bounds checked by
// the model and by the curve (t_n must not increase with n), and the table written for the fix.
TEST(CalibrationDemParameters, BetaTableRowsAreFitParameters) {
  tavares::Parameters base;
  base.beta_table = {{2.0, 0.5, 1.0}, {4.0, 0.8, 1.0}, {25.0, 1.5, 1.0}};  // t_n = 100 (t10/100)^alpha
  const FreeParameter a2 = parse_free_parameter("beta_alpha_2=0.2:0.75:0.5", base);
  EXPECT_EQ(a2.name, "beta_alpha_2");
  set_parameter(base, "beta_alpha_2", 0.3);
  EXPECT_DOUBLE_EQ(base.beta_table[0].alpha, 0.3);
  EXPECT_DOUBLE_EQ(parameter_value(base, "beta_beta_25"), 1.0);
  const auto refusal = [&](const std::string &text) {
    try {
      parse_free_parameter(text, base);
    } catch (const std::invalid_argument &e) {
      return std::string(e.what());
    }
    return std::string("no refusal");
  };
  // alpha_2 above alpha_4 = 0.8 puts t_2 below t_4: the curve would fall with size
  EXPECT_NE(refusal("beta_alpha_2=0.2:0.9").find("--fit beta_alpha_2=0.2:0.9: the interval's end 0.9 is refused: tavares: beta table gives t_n"),
            std::string::npos);
  EXPECT_NE(refusal("beta_alpha_2=-1:0.5").find("the interval's end -1 is refused"), std::string::npos);
  EXPECT_NE(refusal("beta_alpha_3=0.2:0.5").find("the beta table has no row n = 3; allowed are its rows n = 2, 4, 25"), std::string::npos);
  EXPECT_NE(refusal("beta_beta_2=1:2").find("no refusal"), std::string::npos);  // beta 1..2 keeps t_2 >= t_4 here
  EXPECT_THROW(parse_free_parameter("beta_alpha_2=0.2:0.5"), std::invalid_argument);  // no table without a base
  Variant v;
  v.progeny = tavares::ProgenyFamily::beta;
  const std::string text = breakage_include(base, v, {}, "/r/beta_table.txt");
  EXPECT_NE(text.find("variable progeny         index beta\n"), std::string::npos);
  EXPECT_NE(text.find("variable beta_table      index /r/beta_table.txt\n"), std::string::npos);
  EXPECT_THROW(breakage_include(base, v), std::logic_error);  // beta needs its table's file
  const std::vector<tavares::BetaRow> back = tavares::parse_beta_table(beta_table_text(base.beta_table), "t");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_DOUBLE_EQ(back[0].alpha, 0.3);
  EXPECT_DOUBLE_EQ(back[2].n, 25.0);
}

TEST(CalibrationDemObjective, WeightedMeanOfSquaredResiduals) {
  Experiment e;
  e.sieves = {{1.0, 10.0, 1.0, 2}, {4.0, 50.0, 3.0, 3}};
  e.largest_mm = 10.0;
  e.fraction_broken = 1.0;
  Simulated s = mean_of_runs({{{12.0, 50.0}, 11.0, true}, {{16.0, 54.0}, 13.0, false}});
  EXPECT_DOUBLE_EQ(s.passing[0], 14.0);
  EXPECT_NEAR(s.passing_sd[0], std::sqrt(8.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.fraction_broken, 0.5);
  const Residuals r = residuals({e}, {s}, {1.0, 0.5});
  EXPECT_DOUBLE_EQ(r.sieve[0][0], 4.0);
  EXPECT_DOUBLE_EQ(r.sieve[0][1], 2.0);
  EXPECT_DOUBLE_EQ(r.largest[0], 20.0);   // 100 (12 − 10)/10
  EXPECT_DOUBLE_EQ(r.broken[0], -50.0);   // 100 (0.5 − 1)
  EXPECT_NEAR(r.objective, (16.0 + 3.0 * 4.0 + 400.0 + 0.5 * 2500.0) / (1.0 + 3.0 + 1.0 + 0.5), 1e-12);
}

// Experiments of both scenes in one objective, each by its weight, with the mass above a size and η.
TEST(CalibrationDemObjective, JointTermsByExperimentWeight) {
  Experiment plate, rotary;
  plate.sieves = {{2.0, 10.0, 1.0, 2}};
  rotary.scene = Scene::rotary;
  rotary.weight = 3.0;
  rotary.sieves = {{2.0, 20.0, 1.0, 2}};
  rotary.above_mm = 9.5;
  rotary.above_percent = 40.0;
  rotary.eta = 0.5;
  RunResult p{{12.0}, 0.0, true, 0.0, 0.0};
  RunResult r{{21.0}, 0.0, true, 44.0, 0.45};
  const Residuals res = residuals({plate, rotary}, {mean_of_runs({p}), mean_of_runs({r})}, {0.1, 1.0, 1.0, 2.0});
  EXPECT_DOUBLE_EQ(res.above[1], 4.0);
  EXPECT_NEAR(res.eta[1], -5.0, 1e-12);
  EXPECT_TRUE(std::isnan(res.above[0]));
  // plate: 2² (weight 1); rotary (weight 3): 1², 4², 2 x 5²
  EXPECT_NEAR(res.objective, (4.0 + 3.0 * (1.0 + 16.0 + 2.0 * 25.0)) / (1.0 + 3.0 * (1.0 + 1.0 + 2.0)), 1e-12);
}

// Stand-in for the plate: events at x = e/Ê of 1, 2 and 4 (a spread that tells A from b′), each
// giving the linear progeny curve of t10 = A [1 − exp(−b′ x)]; seeds shift x a little.
std::vector<RunResult> stand_in(const std::vector<Experiment> &experiments, const std::vector<RunRequest> &requests,
                                int &calls) {
  ++calls;
  std::vector<RunResult> out;
  for (const RunRequest &r : requests) {
    const Experiment &e = experiments.at(r.experiment);
    RunResult result;
    for (const Sieve &s : e.sieves) {
      double p = 0.0;
      for (const double x : {1.0, 2.0, 4.0}) {
        const double t10 = r.parameters.A * (1.0 - std::exp(-r.parameters.b_prime * x * e.speed / 20.0 * (1.0 + 0.01 * r.seed)));
        p += std::min(100.0, 10.0 * t10 * s.size_mm / 18.5) / 3.0;
      }
      result.passing.push_back(p);
    }
    result.broken = true;
    out.push_back(result);
  }
  return out;
}

TEST(CalibrationDemFit, RecoversKnownParametersFromAStandIn) {
  std::vector<Experiment> experiments(2);
  for (int i = 0; i < 2; ++i) {
    experiments[i].name = i ? "fast" : "slow";
    experiments[i].shape = 5;
    experiments[i].speed = i ? 30.0 : 15.0;
    for (const double s : {0.5, 1.0, 1.5}) experiments[i].sieves.push_back({s, 0.0, 1.0, 0});
  }
  tavares::Parameters truth;
  truth.A = 30.0;
  truth.b_prime = 0.5;
  int calls = 0;
  std::vector<RunRequest> requests;
  for (std::size_t e = 0; e < 2; ++e)
    for (int seed = 1; seed <= 2; ++seed) requests.push_back({e, seed, truth, Variant{}});
  const std::vector<RunResult> measured = stand_in(experiments, requests, calls);
  for (std::size_t e = 0; e < 2; ++e) {
    const Simulated m = mean_of_runs({measured[2 * e], measured[2 * e + 1]});
    for (std::size_t k = 0; k < 3; ++k) experiments[e].sieves[k].passing = m.passing[k];
  }
  FitOptions options;
  options.free = {parse_free_parameter("A=10:90:50"), parse_free_parameter("b_prime=0.1:3:1")};
  options.seeds = 2;
  options.budget = 80;
  options.xtol = 1e-4;
  int progress = 0;
  options.progress = [&](const Variant &, const Evaluation &ev) { EXPECT_EQ(ev.number, ++progress); };
  calls = 0;
  std::vector<std::size_t> batch_sizes;
  const Fit fit_result = dem::fit(experiments, Variant{}, options,
                                  [&](const std::vector<RunRequest> &r) {
                                    batch_sizes.push_back(r.size());
                                    EXPECT_EQ(r[1].seed, 2);
                                    EXPECT_EQ(r[2].experiment, 1u);
                                    EXPECT_EQ(r[0].parameters.A, r[3].parameters.A);  // one candidate's 4 runs
                                    return stand_in(experiments, r, calls);
                                  });
  // The start and 8 design points in one batch (2 experiments x 2 seeds each), then one at a time.
  ASSERT_GE(batch_sizes.size(), 2u);
  EXPECT_EQ(batch_sizes[0], 36u);
  EXPECT_EQ(batch_sizes[1], 4u);
  EXPECT_NEAR(fit_result.parameters.A, 30.0, 0.3);
  EXPECT_NEAR(fit_result.parameters.b_prime, 0.5, 0.005);
  EXPECT_LT(fit_result.objective, 1e-3);
  EXPECT_EQ(fit_result.history.size(), calls + 8u);
  EXPECT_LE(fit_result.history.size(), 80u);
  EXPECT_EQ(progress, static_cast<int>(fit_result.history.size()));
  EXPECT_TRUE(fit_result.notes.empty());
  ASSERT_EQ(fit_result.near_best.size(), 2u);  // the stand-in's seeds scatter: a small range about the truth
  EXPECT_LE(fit_result.near_best[0].first, fit_result.parameters.A);
  EXPECT_GE(fit_result.near_best[0].second, fit_result.parameters.A);
  EXPECT_GT(fit_result.noise, 0.0);
  // Stage 3 ran: the minimum of the quadratic fitted to the best candidates, near the truth.
  ASSERT_EQ(fit_result.quadratic.size(), 2u);
  EXPECT_NEAR(fit_result.quadratic[0], 30.0, 3.0);
  EXPECT_NEAR(fit_result.quadratic[1], 0.5, 0.05);
  // A bound that excludes the truth: the fit ends on it and says so.
  options.free[0] = parse_free_parameter("A=40:90:50");
  options.progress = nullptr;
  const Fit bounded = dem::fit(experiments, Variant{}, options, [&](const std::vector<RunRequest> &r) { return stand_in(experiments, r, calls); });
  ASSERT_FALSE(bounded.notes.empty());
  EXPECT_NE(bounded.notes[0].find("A = "), std::string::npos);
  EXPECT_THROW(dem::fit(experiments, Variant{}, [&] { FitOptions o = options; o.algorithm = "GN_DIRECT"; return o; }(),
                        [&](const std::vector<RunRequest> &r) { return stand_in(experiments, r, calls); }),
               std::invalid_argument);
}

}  // namespace
}  // namespace crush::calibration::dem
