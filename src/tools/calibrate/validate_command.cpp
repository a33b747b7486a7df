// crush-calibrate validate: predicts experiments with the parameters of a dem fit and seeds the
// fit did not use (docs/calibration.md, "Validation"): per point the mean prediction error with
// its 95 % interval and the measured value's percentile in the runs' spread; validation.csv,
// validation.json and the measured-against-predicted figure; exit status 3 when a point lies
// outside --tolerance.
#include "tools/calibrate/calibrate.h"
#include "tools/calibrate/parallel_runner.h"

#include "calibration/validation.h"
#include "model/deck_root.h"
#include "model/version.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

namespace crush::calibrate {
namespace {

struct ValidateOptions {
  std::string experiments, fit, out, liggghts, root;
  int seeds = 20, first_seed = 0, jobs = 0;
  double tolerance = 0.2, tolerance_abs = 1.0;
  std::vector<std::string> formats = {"png", "svg"};
  bool no_plots = false;
};

// What the fit ran with (its fit.json): the seeds it used, the decks, preset and deck variables.
struct FitRecord {
  int first_seed = 1, last_seed = 0;  // the seeds it used
  dem::TesterDecks decks;
  std::string breakage;  // its breakage.in (the best variant)
};

FitRecord read_fit(const ValidateOptions &o) {
  const std::string path = o.fit + "/fit.json";
  std::ifstream in(path);
  if (!in) throw InputError("--fit " + o.fit + ": no " + path + "; allowed is the --out folder of crush-calibrate dem");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception &e) {
    throw InputError(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  FitRecord r;
  try {
    r.first_seed = j.value("first_seed", 1);
    r.last_seed = r.first_seed + j.at("seeds").get<int>() - 1;
    r.decks.plate = j.value("deck", r.decks.plate);
    r.decks.rotary = j.value("rotary_deck", r.decks.rotary);
    r.decks.preset = j.value("preset", std::string("full"));  // fits before the preset was named ran at full
    r.decks.size = crush::parse_size_definition(j.value("size", std::string("d_sieve")));
    for (const std::string &v : j.value("deck_vars", std::vector<std::string>{})) r.decks.vars.push_back(dem::parse_scene_deck_var(v));
  } catch (const std::exception &e) {
    throw InputError(path + ": " + e.what() + "; allowed is the fit.json of crush-calibrate dem");
  }
  r.breakage = o.fit + "/breakage.in";
  return r;
}

std::string point_name(const dem::PointCheck &c) {
  if (c.measure == "passing") return "passing " + g(c.size_mm) + " mm";
  if (c.measure == "above") return "above " + g(c.size_mm) + " mm";
  return c.measure;
}

std::string table_csv(const std::vector<dem::Experiment> &experiments, const std::vector<dem::PointCheck> &points) {
  std::string csv =
      "experiment,scene,measure,size_mm,unit,measured,predicted,sd,runs,error,error_ci95_low,error_ci95_high,percentile,allowed,"
      "within\n";
  for (const dem::PointCheck &c : points) {
    const auto x = std::find_if(experiments.begin(), experiments.end(), [&](const dem::Experiment &e) { return e.name == c.experiment; });
    csv += c.experiment + "," + dem::to_string(x->scene) + "," + c.measure + "," + g(c.size_mm) + "," + c.unit + "," + g(c.measured) +
           "," + g(c.predicted) + "," + g(c.sd) + "," + std::to_string(c.runs) + "," + g(c.error) + "," + g(c.error - c.half_width) +
           "," + g(c.error + c.half_width) + "," + g(c.percentile) + "," + g(c.allowed) + "," + (c.within ? "1" : "0") + "\n";
  }
  return csv;
}

// Measured against predicted, the 95 % interval of the mean as error bars, the line of perfect
// prediction and the tolerance band about it; the points outside it drawn apart. One block per
// unit (% and mm), each row: measured predicted half_width allowed within.
Figure validation_figure(const std::vector<dem::PointCheck> &points, const ValidateOptions &o) {
  std::string data = "# measured predicted ci95_half_width allowed within (one block per unit: %, mm)\n";
  for (const std::string unit : {"%", "mm"}) {
    data += "# unit " + unit + "\n";
    for (const dem::PointCheck &c : points)
      if (c.unit == unit)
        data += g(c.measured) + " " + g(c.predicted) + " " + g(c.half_width) + " " + g(c.allowed) + " " + (c.within ? "1" : "0") +
                "\n";
    data += "\n\n";
  }
  const std::string tol = g(o.tolerance), abs = g(o.tolerance_abs);
  const std::string commands =
      "set title 'Validation: measured against predicted (mean over " + std::to_string(o.seeds) +
      " seeds, 95 % interval), tolerance " + tol + " relative, " + abs + " % points' noenhanced\n"
      "set xlabel 'measured (% passing, % above, 100 eta, % broken)'\nset ylabel 'predicted'\nset grid\nset key below\n"
      "set xrange [0:100]\nset yrange [0:100]\n"
      "plot x with lines lc rgb 'black' title 'predicted = measured', "
      "(x + (" + tol + "*x > " + abs + " ? " + tol + "*x : " + abs + ")) with lines dt 2 lc rgb 'gray40' title 'tolerance', "
      "(x - (" + tol + "*x > " + abs + " ? " + tol + "*x : " + abs + ")) with lines dt 2 lc rgb 'gray40' notitle, "
      "'validation.dat' index 0 using 1:($5 == 1 ? $2 : 1/0):3 with yerrorbars pt 7 lc rgb 'dark-green' title 'within', "
      "'' index 0 using 1:($5 == 0 ? $2 : 1/0):3 with yerrorbars pt 5 lc rgb 'red' title 'outside'\n";
  return {"validation", data, commands};
}

void report(const std::vector<dem::PointCheck> &points, const ValidateOptions &o, int first_seed) {
  std::ostringstream r;
  r << "\nvalidation (seeds " << first_seed << ".." << first_seed + o.seeds - 1 << "; error = predicted mean - measured, 95 % "
    << "interval of the mean; percentile of the measured value among the runs; tolerance max(" << g(o.tolerance)
    << " x measured, " << g(o.tolerance_abs) << " % points)):\n";
  r << "  experiment        point              measured  predicted      sd   error   error 95 % CI       pct  allowed  \n";
  for (const dem::PointCheck &c : points) {
    char line[300];
    std::snprintf(line, sizeof line, "  %-16s %-18s %9.4g %10.4g %7.3g %+7.3g  [%+7.3g, %+7.3g] %5.1f %8.3g  %s\n", c.experiment.c_str(),
                  point_name(c).c_str(), c.measured, c.predicted, c.sd, c.error, c.error - c.half_width, c.error + c.half_width,
                  c.percentile, c.allowed, c.within ? "within" : "OUTSIDE");
    r << line;
  }
  std::cout << r.str();
}

void run_validate(const ValidateOptions &o) {
  std::vector<dem::Experiment> experiments;
  try {
    experiments = dem::read_experiments(o.experiments);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  FitRecord fit = read_fit(o);
  std::pair<tavares::Parameters, dem::Variant> fitted;
  try {
    fitted = dem::read_breakage_include(fit.breakage);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  const int first_seed = o.first_seed > 0 ? o.first_seed : fit.last_seed + 1;
  if (first_seed <= fit.last_seed && first_seed + o.seeds - 1 >= fit.first_seed)
    throw InputError("--first-seed " + std::to_string(first_seed) + " --seeds " + std::to_string(o.seeds) + ": the fit used seeds " +
                     std::to_string(fit.first_seed) + ".." + std::to_string(fit.last_seed) +
                     "; allowed are seeds the fit did not use (e.g. --first-seed " + std::to_string(fit.last_seed + 1) + ")");
  if (first_seed + o.seeds - 1 > 400)
    throw InputError("--seeds " + std::to_string(o.seeds) + " from " + std::to_string(first_seed) +
                     ": the decks take seeds up to 400; allowed is fewer seeds or a lower --first-seed");
  fit.decks.liggghts = o.liggghts.empty() ? default_liggghts() : o.liggghts;
  fit.decks.root = o.root.empty() ? crush::deck_root() : o.root;
  std::filesystem::create_directories(o.out);
  std::unique_ptr<dem::TesterRunner> runner;
  try {
    runner = std::make_unique<dem::TesterRunner>(fit.decks, experiments, o.out);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::cout << "crush-calibrate validate: " << experiments.size() << " experiment(s) from " << o.experiments << ", parameters of "
            << fit.breakage << " (" << fitted.second.label() << "), seeds " << first_seed << ".." << first_seed + o.seeds - 1
            << " (the fit used " << fit.first_seed << ".." << fit.last_seed << "), preset " << fit.decks.preset << ", " << jobs << " parallel run(s)\n"
            << std::flush;
  std::vector<dem::RunRequest> requests;
  for (std::size_t e = 0; e < experiments.size(); ++e)
    for (int seed = first_seed; seed < first_seed + o.seeds; ++seed) requests.push_back({e, seed, fitted.first, fitted.second});
  ParallelRunner parallel(*runner, jobs);
  int cached = 0;
  const std::vector<dem::RunResult> results = parallel(requests, cached);
  std::cout << "  " << requests.size() << " runs, " << cached << " read from the cache\n";
  std::vector<std::vector<dem::RunResult>> runs(experiments.size());
  for (std::size_t i = 0; i < requests.size(); ++i) runs[requests[i].experiment].push_back(results[i]);
  const std::vector<dem::PointCheck> points = dem::check_points(experiments, runs, o.tolerance, o.tolerance_abs);
  report(points, o, first_seed);
  write_text_atomically(o.out + "/validation.csv", table_csv(experiments, points));
  const auto outside = std::count_if(points.begin(), points.end(), [](const dem::PointCheck &c) { return !c.within; });
  nlohmann::json j;
  j["tool"] = std::string("crush-calibrate ") + crush::version() + " validate";
  j["experiments"] = o.experiments;
  j["fit"] = o.fit;
  j["variant"] = fitted.second.label();
  j["seeds"] = {first_seed, first_seed + o.seeds - 1};
  j["fit_seeds"] = {fit.first_seed, fit.last_seed};
  j["preset"] = fit.decks.preset;
  j["tolerance"] = o.tolerance;
  j["tolerance_abs"] = o.tolerance_abs;
  j["points"] = points.size();
  j["outside"] = outside;
  write_text_atomically(o.out + "/validation.json", j.dump(2) + "\n");
  std::cout << "\n" << o.out << "/validation.csv\n" << o.out << "/validation.json\n";
  if (!o.no_plots) {
    draw(o.out, validation_figure(points, o), o.formats);
    for (const std::string &f : o.formats) std::cout << o.out << "/validation." << f << "\n";
  }
  if (outside > 0)
    throw OutsideTolerance("validate: " + std::to_string(outside) + " of " + std::to_string(points.size()) +
                           " points outside the tolerance (max(" + g(o.tolerance) + " x measured, " + g(o.tolerance_abs) +
                           " % points)); see " + o.out + "/validation.csv");
  std::cout << "validate: all " << points.size() << " points within the tolerance\n";
}

}  // namespace

void setup_validate(CLI::App &app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App *vc = app.add_subcommand("validate",
                                    "predict experiments with a dem fit's parameters and seeds it did not use; exit status 3 when a "
                                    "point is outside --tolerance (docs/calibration.md)");
  vc->add_option("--experiments", o->experiments, "CSV of the experiments to predict, as dem takes: " + dem::experiment_columns())
      ->required();
  vc->add_option("--fit", o->fit, "the --out folder of crush-calibrate dem (its fit.json and breakage.in)")->required();
  vc->add_option("--out", o->out, "folder for validation.csv, validation.json, the figure and the run cache (runs/)")->required();
  vc->add_option("--seeds", o->seeds, "seeds per experiment")->check(CLI::Range(1, 400))->capture_default_str();
  vc->add_option("--first-seed", o->first_seed, "the first seed (default: one after the fit's last)")->check(CLI::Range(1, 400));
  vc->add_option("--tolerance", o->tolerance, "allowed |mean error| relative to the measured value")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  vc->add_option("--tolerance-abs", o->tolerance_abs,
                 "allowed |mean error| in % points where the relative one is smaller (not for the largest fragment)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  vc->add_option("--jobs", o->jobs, "runs at a time (0: one per core)")->check(CLI::Range(0, 1024))->capture_default_str();
  vc->add_option("--liggghts", o->liggghts, "the liggghts-crush executable (default: beside crush-calibrate)");
  vc->add_option("--root", o->root, "folder the decks run in, with input/ (default as dem)");
  vc->add_option("--format", o->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  vc->add_flag("--no-plots", o->no_plots, "write validation.csv and validation.json only");
  vc->callback([o] { run_validate(*o); });
}

}  // namespace crush::calibrate
