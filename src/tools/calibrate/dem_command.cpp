// crush-calibrate dem: fits breakage parameters to the user's impact tests by running the testers'
// decks, impact plate and rotary impact tester, fitted jointly (docs/calibration.md, "DEM fit"):
// several seeds per candidate, runs in parallel processes and cached, one fit per discrete model
// choice; the report, fit.json, breakage.in
// files and the measured-vs-simulated figures.
#include "tools/calibrate/calibrate.h"
#include "tools/calibrate/parallel_runner.h"

#include "calibration/calibration_dem.h"
#include "calibration/plate_run.h"
#include "model/arguments.h"
#include "model/deck_root.h"
#include "model/ledger.h"
#include "model/version.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace crush::calibrate {
namespace {

namespace dem = crush::calibration::dem;
using crush::tavares::Parameters;

struct DemOptions {
  std::string experiments, out, write_simulated;
  std::vector<std::string> fit, set, deck_vars;
  std::vector<std::string> t10_norms = {"e50b"}, progenies = {"linear"}, inherited = {"discount"};
  int seeds = 3, first_seed = 1, budget = 30, jobs = 0, design = -1;
  double xtol = 0.01, weight_largest = 0.1, weight_broken = 1.0, weight_above = 1.0, weight_eta = 1.0;
  std::string algorithm = "LN_SBPLX", size = "d_sieve", liggghts,
              deck = "input/impact_plate/in.impact_plate", rotary_deck = "input/rotary_impact/in.rotary_impact",
              root, preset = "recommended";
  std::vector<std::string> formats = {"png", "svg"};
  bool no_plots = false;
  std::string beta_table;  // the t_n table of progeny beta (its rows' α, β may be fitted)
};

std::string values_text(const std::vector<dem::FreeParameter> &free,
                        const std::vector<double> &values) {
  std::string s;
  for (std::size_t i = 0; i < free.size(); ++i)
    s += (i ? ", " : "") + free[i].name + " " + g4(values[i]);
  return s.empty() ? "(no free parameters)" : s;
}

// ---- inputs
// --------------------------------------------------------------------------------------

// Everything the fit needs, read and checked before the first run.
struct DemInputs {
  std::vector<dem::Experiment> experiments;
  Parameters base;
  std::vector<dem::FreeParameter> free;
  std::vector<dem::Variant> variants;
  dem::TesterDecks deck;
};

// --set NAME=VALUE: the parameters held (the free ones start from them).
Parameters parse_dem_set(const std::vector<std::string> &set, const std::vector<crush::tavares::BetaRow> &beta_table) {
  Parameters base;
  base.beta_table = beta_table;
  for (const std::string &kv : set) {
    const auto eq = kv.find('=');
    try {
      const std::optional<double> value =
          eq == std::string::npos ? std::nullopt : args::parse_real(kv.substr(eq + 1));
      if (!value) throw std::invalid_argument("");
      dem::set_parameter(base, kv.substr(0, eq), *value);
    } catch (const std::exception &e) {
      std::string allowed;
      for (const std::string &n : dem::parameter_names())
        allowed += (allowed.empty() ? "" : ", ") + n;
      throw InputError("--set " + kv + ": allowed is KEY=VALUE with KEY one of " + allowed +
                       " (or beta_alpha_N, beta_beta_N of a --beta-table row) and VALUE a number");
    }
  }
  try {
    base.validate();
  } catch (const std::invalid_argument &e) {
    throw InputError(std::string("--set: ") + e.what());
  }
  return base;
}

DemInputs read_dem_inputs(const DemOptions &o) {
  DemInputs in;
  try {
    in.experiments = dem::read_experiments(o.experiments);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  std::vector<crush::tavares::BetaRow> beta_table;
  if (!o.beta_table.empty()) {
    std::ifstream file(o.beta_table);
    if (!file) throw InputError("--beta-table " + o.beta_table + ": cannot read the file");
    std::stringstream text;
    text << file.rdbuf();
    try {
      beta_table = crush::tavares::parse_beta_table(text.str(), o.beta_table);
    } catch (const std::invalid_argument &e) {
      throw InputError("--beta-table " + o.beta_table + ": " + e.what());
    }
  }
  in.base = parse_dem_set(o.set, beta_table);
  try {
    for (const std::string &f : o.fit) {
      in.free.push_back(dem::parse_free_parameter(f, in.base));
      for (std::size_t i = 0; i + 1 < in.free.size(); ++i)
        if (in.free[i].name == in.free.back().name)
          throw std::invalid_argument("--fit " + f + ": " + in.free[i].name + " is given twice");
    }
    in.variants = dem::variants(o.t10_norms, o.progenies, o.inherited);
    for (const std::string &v : o.deck_vars) in.deck.vars.push_back(dem::parse_scene_deck_var(v));
    in.deck.size = crush::parse_size_definition(o.size);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  for (const dem::Variant &v : in.variants)
    if (v.progeny == crush::tavares::ProgenyFamily::beta && beta_table.empty())
      throw InputError(
          "--progeny beta: needs --beta-table FILE, the rows 'n alpha beta' of the family's t_n "
          "(docs/model.md §3.5; their alpha and beta may be fitted as beta_alpha_N, beta_beta_N)");
  for (const dem::FreeParameter &f : in.free)
    if (f.name.rfind("beta_", 0) == 0 &&
        std::none_of(in.variants.begin(), in.variants.end(),
                     [](const dem::Variant &v) { return v.progeny == crush::tavares::ProgenyFamily::beta; }))
      throw InputError("--fit " + f.name + ": the beta table's parameters act only with --progeny beta; allowed is --progeny "
                       "with beta among its families");
  in.deck.liggghts = o.liggghts.empty() ? default_liggghts() : o.liggghts;
  in.deck.plate = o.deck;
  in.deck.rotary = o.rotary_deck;
  in.deck.preset = o.preset;
  in.deck.root = o.root.empty() ? crush::deck_root() : o.root;
  return in;
}

void print_plan(const DemOptions &o, const DemInputs &in, int jobs) {
  int rotary = 0;
  for (const dem::Experiment &e : in.experiments) rotary += e.scene == dem::Scene::rotary;
  std::cout << "crush-calibrate dem: " << in.experiments.size() << " experiment(s) from "
            << o.experiments << " (" << in.experiments.size() - rotary << " plate, " << rotary
            << " rotary; preset " << o.preset << "), " << o.seeds << " seed(s) each, " << in.variants.size()
            << " variant(s), up to " << o.budget << " candidates each, " << jobs
            << " parallel run(s); runs cached under " << o.out << "/runs\n";
  std::cout << "  objective J: weighted mean of squared differences of % passing (simulated mean "
               "over seeds minus measured)"
            << " at every sieve"
            << (o.weight_largest > 0 ? ", largest fragment (% of measured)" : "")
            << (o.weight_broken > 0 ? ", fraction broken (%)" : "")
            << (o.weight_above > 0 ? ", mass above a size (%)" : "")
            << (o.weight_eta > 0 ? ", eta (100 eta)" : "") << ", each experiment by its weight; %^2\n";
  std::cout << "  free: " << (in.free.empty() ? "none" : "") << std::flush;
  for (std::size_t i = 0; i < in.free.size(); ++i)
    std::cout << (i ? ", " : "") << in.free[i].name << " in [" << g(in.free[i].low) << ", "
              << g(in.free[i].high) << "]" << (in.free[i].log_scale ? " (log)" : "");
  std::cout << "\n";
}

// ---- the fits
// ------------------------------------------------------------------------------------

// The fits of all variants side by side (their runs share the pool), with a progress line and the
// history file of each variant after every candidate.
class VariantFits {
 public:
  VariantFits(const DemOptions &o, const DemInputs &in, ParallelRunner &parallel)
      : o_(o), in_(in), parallel_(parallel), start_(std::chrono::steady_clock::now()) {}

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  std::vector<dem::Fit> run(const dem::FitOptions &options) {
    std::vector<std::future<dem::Fit>> fits;
    for (const dem::Variant &variant : in_.variants)
      fits.push_back(std::async(std::launch::async,
                                [this, &options, variant] { return fit(options, variant); }));
    std::vector<dem::Fit> results;
    std::string failure;
    for (auto &f : fits) {
      try {
        results.push_back(f.get());
      } catch (const std::invalid_argument &e) {
        failure = e.what();
      } catch (const std::exception &e) {
        if (failure.empty()) failure = e.what();
      }
    }
    if (!failure.empty()) throw std::runtime_error(failure);
    return results;
  }

 private:
  dem::Fit fit(const dem::FitOptions &options, const dem::Variant &variant) {
    dem::FitOptions mine = options;
    double best = std::numeric_limits<double>::infinity();
    mine.progress = [this, &best](const dem::Variant &v, const dem::Evaluation &ev) {
      progress(v, ev, best);
    };
    const dem::BatchRunner runner = [this, variant](const std::vector<dem::RunRequest> &requests) {
      int cached = 0;
      std::vector<dem::RunResult> results = parallel_(requests, cached);
      std::lock_guard<std::mutex> lock(output_);
      cached_runs_[variant.tag()] += cached;
      total_runs_[variant.tag()] += static_cast<int>(requests.size());
      return results;
    };
    return dem::fit(in_.experiments, variant, mine, runner);
  }

  void progress(const dem::Variant &v, const dem::Evaluation &ev, double &best) {
    std::lock_guard<std::mutex> lock(output_);
    best = std::min(best, ev.objective);
    std::cout << "  [" << v.tag() << "] candidate " << ev.number << "/" << o_.budget << ": "
              << values_text(in_.free, ev.values) << " -> J " << g4(ev.objective) << " (best "
              << g4(best) << "); runs " << cached_runs_[v.tag()] << " of " << total_runs_[v.tag()]
              << " cached; " << seconds_text(elapsed()) << "\n"
              << std::flush;
    std::string &h = history_text_[v.tag()];
    if (h.empty()) {
      h = "candidate";
      for (const auto &f : in_.free) h += "," + f.name;
      h += ",objective\n";
    }
    h += std::to_string(ev.number);
    for (const double x : ev.values) h += "," + g(x);
    h += "," + g(ev.objective) + "\n";
    write_text_atomically(o_.out + "/history_" + v.tag() + ".csv", h);
  }

  const DemOptions &o_;
  const DemInputs &in_;
  ParallelRunner &parallel_;
  const std::chrono::steady_clock::time_point start_;
  std::mutex output_;
  std::map<std::string, int> cached_runs_, total_runs_;
  std::map<std::string, std::string> history_text_;
};

dem::FitOptions fit_options(const DemOptions &o, const DemInputs &in) {
  dem::FitOptions options;
  options.base = in.base;
  options.free = in.free;
  options.seeds = o.seeds;
  options.first_seed = o.first_seed;
  options.budget = o.budget;
  options.design = o.design;
  options.xtol = o.xtol;
  options.algorithm = o.algorithm;
  options.weights = {o.weight_largest, o.weight_broken, o.weight_above, o.weight_eta};
  return options;
}

// ---- report
// --------------------------------------------------------------------------------------

void report_best(const DemOptions &o, const std::vector<dem::FreeParameter> &free,
                 const std::vector<dem::Fit> &results, const std::vector<std::size_t> &order,
                 std::ostream &report) {
  const dem::Fit &best = results[order[0]];
  report << "  best: " << best.variant.label();
  if (results.size() > 1) {
    const double ratio = results[order[1]].objective / std::max(best.objective, 1e-300);
    report << " (J " << g4(ratio) << "x lower than " << results[order[1]].variant.label() << ")";
  }
  report << "\n  stop: " << best.stop << "\n";
  if (!best.quadratic.empty())
    report << "  quadratic fit to the best candidates: minimum at "
           << values_text(free, best.quadratic) << ", J " << g4(best.quadratic_objective)
           << (best.from_quadratic ? " (the lowest: taken as the fit)" : "") << "\n";
  if (!free.empty()) {
    report << "  another set of " << o.seeds << " seeds would move J by about " << g4(best.noise)
           << " %^2 (2 mean sd^2/seeds); the candidates within that of the best span";
    for (std::size_t k = 0; k < free.size(); ++k)
      report << (k ? "," : "") << " " << free[k].name << " " << g4(best.near_best[k].first) << "-"
             << g4(best.near_best[k].second);
    report << "\n";
  }
  for (const std::string &n : best.notes) report << "  note: " << n << "\n";
}

void report_residuals(const DemOptions &o, const std::vector<dem::Experiment> &experiments,
                      const dem::Fit &best, std::ostream &report) {
  report << "\n  residual per sieve of the best fit (simulated mean over " << o.seeds
         << " seeds - measured):\n";
  report << "    experiment        sieve_mm  measured_%  simulated_%  sd_%  residual_%  weight\n";
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const dem::Experiment &x = experiments[e];
    for (std::size_t k = 0; k < x.sieves.size(); ++k) {
      char line[200];
      std::snprintf(line, sizeof line, "    %-16s %9.4g  %10.3f  %11.3f %5.2f  %+10.3f  %6.3g\n",
                    x.name.c_str(), x.sieves[k].size_mm, x.sieves[k].passing,
                    best.simulated[e].passing[k], best.simulated[e].passing_sd[k],
                    best.residuals.sieve[e][k], x.sieves[k].weight);
      report << line;
    }
    if (x.largest_mm)
      report << "    " << x.name << ": largest " << g4(best.simulated[e].largest_mm)
             << " mm simulated, " << g4(*x.largest_mm) << " mm measured\n";
    if (x.fraction_broken)
      report << "    " << x.name << ": fraction broken " << g4(best.simulated[e].fraction_broken)
             << " simulated, " << g4(*x.fraction_broken) << " measured\n";
    if (x.above_percent)
      report << "    " << x.name << ": mass above " << g4(*x.above_mm) << " mm " << g4(best.simulated[e].above_percent)
             << " % simulated, " << g4(*x.above_percent) << " % measured\n";
    if (x.eta)
      report << "    " << x.name << ": eta " << g4(best.simulated[e].eta) << " simulated, " << g4(*x.eta) << " measured\n";
  }
}

void print_report(const DemOptions &o, const DemInputs &in, const std::vector<dem::Fit> &results,
                  const std::vector<std::size_t> &order, double wall, int jobs) {
  std::ostringstream report;
  report << "\nDEM fit (" << seconds_text(wall) << " wall time, " << jobs << " parallel run(s)):\n";
  report << "  variant                                                J (%^2)   RMS (%)  "
            "candidates  best values\n";
  for (const std::size_t i : order) {
    const dem::Fit &f = results[i];
    char line[300];
    std::snprintf(line, sizeof line, "  %-52s %9.4g %9.3g %11zu  %s\n", f.variant.label().c_str(),
                  f.objective, std::sqrt(f.objective), f.history.size(),
                  values_text(in.free, f.values).c_str());
    report << line;
  }
  report_best(o, in.free, results, order, report);
  report_residuals(o, in.experiments, results[order[0]], report);
  std::cout << report.str();
}

// ---- outputs
// -------------------------------------------------------------------------------------

nlohmann::json variant_json(const dem::Fit &f, const std::vector<dem::Experiment> &experiments,
                            const std::vector<dem::FreeParameter> &free) {
  nlohmann::json values, sieves = nlohmann::json::array();
  for (std::size_t k = 0; k < free.size(); ++k) values[free[k].name] = f.values[k];
  for (std::size_t e = 0; e < experiments.size(); ++e)
    for (std::size_t k = 0; k < experiments[e].sieves.size(); ++k)
      sieves.push_back({{"experiment", experiments[e].name},
                        {"sieve_mm", experiments[e].sieves[k].size_mm},
                        {"measured", experiments[e].sieves[k].passing},
                        {"simulated", f.simulated[e].passing[k]},
                        {"simulated_sd", f.simulated[e].passing_sd[k]},
                        {"residual", f.residuals.sieve[e][k]}});
  nlohmann::json near;
  for (std::size_t k = 0; k < free.size(); ++k)
    near[free[k].name] = {f.near_best[k].first, f.near_best[k].second};
  return {{"variant", f.variant.label()},
          {"tag", f.variant.tag()},
          {"objective", f.objective},
          {"values", values},
          {"seed_scatter", f.noise},
          {"near_best", near},
          {"from_quadratic", f.from_quadratic},
          {"candidates", f.history.size()},
          {"stop", f.stop},
          {"notes", f.notes},
          {"residuals", sieves}};
}

// Measured and simulated % passing of every experiment for one variant's fit.
Figure passing_figure(const dem::Fit &f, const std::vector<dem::Experiment> &experiments) {
  std::string data, plot = "plot ";
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    data += "# " + experiments[e].name + ": sieve_mm measured_% simulated_% simulated_sd_%\n";
    for (std::size_t k = 0; k < experiments[e].sieves.size(); ++k)
      data += g(experiments[e].sieves[k].size_mm) + " " + g(experiments[e].sieves[k].passing) +
              " " + g(f.simulated[e].passing[k]) + " " + g(f.simulated[e].passing_sd[k]) + "\n";
    data += "\n\n";
    const std::string lc = " lc " + std::to_string(e + 1);
    plot += std::string(e ? ", " : "") + "'passing_" + f.variant.tag() + ".dat' index " +
            std::to_string(e) + " using 1:2 with points pt 7 ps 1.2" + lc + " title '" +
            experiments[e].name + " measured', '' index " + std::to_string(e) +
            " using 1:3:4 with yerrorlines lw 2" + lc + " title '" + experiments[e].name +
            " simulated (mean, sd over seeds)'";
  }
  return {"passing_" + f.variant.tag(), data,
          "set title 'Measured and simulated % passing, " + f.variant.tag() +
              ", J = " + g4(f.objective) +
              " %^2' noenhanced\nset xlabel 'sieve (mm)'\nset ylabel 'cumulative mass % "
              "passing'\nset logscale x\nset grid\n"
              "set yrange [0:100]\nset key top left\n" +
              plot + "\n"};
}

// breakage_<tag>.in of every variant, breakage.in of the best; the figures unless --no-plots.
// Returns the JSON of the variants (best first) and the figure files written.
nlohmann::json write_variants(const DemOptions &o, const DemInputs &in,
                              const std::vector<dem::Fit> &results,
                              const std::vector<std::size_t> &order,
                              std::vector<std::string> &figures) {
  nlohmann::json jv = nlohmann::json::array();
  for (const std::size_t i : order) {
    const dem::Fit &f = results[i];
    jv.push_back(variant_json(f, in.experiments, in.free));
    std::vector<std::string> header = {
        "Breakage parameters fitted by crush-calibrate dem (docs/calibration.md) to " +
            o.experiments,
        f.variant.label() + ": J = " + g4(f.objective) + " %^2 with " +
            values_text(in.free, f.values),
        "For any deck: -var breakage_file THIS_FILE (read after input/common/breakage.in; "
        "docs/calibrating.md)."};
    // progeny beta: the table with the fitted rows beside the breakage files that name it
    std::string table;
    if (f.variant.progeny == crush::tavares::ProgenyFamily::beta) {
      table = std::filesystem::absolute(o.out + "/beta_table_" + f.variant.tag() + ".txt").string();
      write_text_atomically(table, dem::beta_table_text(f.parameters.beta_table));
    }
    write_text_atomically(o.out + "/breakage_" + f.variant.tag() + ".in",
                          dem::breakage_include(f.parameters, f.variant, header, table));
    if (i == order[0]) {
      header.insert(header.begin() + 1,
                    "the best of " + std::to_string(results.size()) + " variant(s)");
      write_text_atomically(o.out + "/breakage.in",
                            dem::breakage_include(f.parameters, f.variant, header, table));
    }
    if (o.no_plots) continue;
    const Figure figure = passing_figure(f, in.experiments);
    draw(o.out, figure, o.formats);
    for (const std::string &fmt : o.formats)
      figures.push_back(o.out + "/" + figure.name + "." + fmt);
  }
  return jv;
}

// The best fit's simulated product as an experiments file (synthetic measurements).
void write_simulated(const DemOptions &o, const DemInputs &in, const dem::Fit &best) {
  std::string csv = "# simulated by crush-calibrate dem (mean over seeds " + std::to_string(o.first_seed) + ".." +
                    std::to_string(o.first_seed + o.seeds - 1) + ") from " + o.experiments + ", " +
                    best.variant.label() + "\n# " + values_text(in.free, best.values) + "; set: ";
  for (const std::string &kv : o.set) csv += kv + " ";
  csv +=
      "\nexperiment,scene,shape,mass_kg,speed_m_per_s,rpm,sieve_mm,passing_percent,weight,largest_mm,"
      "fraction_broken,above_mm,above_percent,eta,experiment_weight\n";
  for (std::size_t e = 0; e < in.experiments.size(); ++e) {
    const dem::Experiment &x = in.experiments[e];
    const dem::Simulated &sim = best.simulated[e];
    const double mass = x.mass_kg > 0.0 ? x.mass_kg : dem::shape_mass(x.shape);
    const bool plate = x.scene == dem::Scene::plate;
    for (std::size_t k = 0; k < x.sieves.size(); ++k) {
      const bool first = k == 0;
      // The measures of the experiment on its first row (η and the mass above a size where the
      // template asks for them; no largest fragment when everything is fines).
      const auto once = [&](const std::string &text) { return first ? text : std::string(); };
      csv += x.name + "," + dem::to_string(x.scene) + "," + (x.shape ? std::to_string(x.shape) : x.stl) + "," + g(mass) + "," +
             (plate ? g(x.speed) : "") + "," + (plate ? "" : g(x.rpm)) + "," + g(x.sieves[k].size_mm) + "," +
             format("%.4f", sim.passing[k]) + "," + g(x.sieves[k].weight) + "," + once(sim.largest_mm > 0.0 ? g(sim.largest_mm) : "") + "," +
             once(g(sim.fraction_broken)) + "," + once(x.above_mm ? g(*x.above_mm) : "") + "," +
             once(x.above_mm ? format("%.4f", sim.above_percent) : "") + "," + once(x.eta ? format("%.4f", sim.eta) : "") + "," +
             once(g(x.weight)) + "\n";
    }
  }
  write_text_atomically(o.write_simulated, csv);
  std::cout << o.write_simulated << "\n";
}

void write_dem_outputs(const DemOptions &o, const DemInputs &in,
                       const std::vector<dem::Fit> &results, const std::vector<std::size_t> &order,
                       double wall, int jobs) {
  nlohmann::json j;
  j["tool"] = std::string("crush-calibrate ") + crush::version() + " dem";
  j["experiments"] = o.experiments;
  j["seeds"] = o.seeds;
  j["first_seed"] = o.first_seed;
  j["budget"] = o.budget;
  j["jobs"] = jobs;
  j["wall_time_s"] = wall;
  j["algorithm"] = o.algorithm;
  j["objective"] =
      "weighted mean of squared differences of % passing (mean over seeds - measured) per sieve, "
      "plus largest "
      "fragment (% of measured) and fraction broken (%) terms; %^2";
  j["deck"] = o.deck;
  j["rotary_deck"] = o.rotary_deck;
  j["preset"] = o.preset;
  j["size"] = o.size;
  j["deck_vars"] = o.deck_vars;
  std::vector<std::string> figures;
  j["variants"] = write_variants(o, in, results, order, figures);
  const dem::Fit &best = results[order[0]];
  j["best"] = best.variant.tag();
  if (!o.write_simulated.empty()) write_simulated(o, in, best);
  write_text_atomically(o.out + "/fit.json", j.dump(2) + "\n");
  std::cout << "\n" << o.out << "/fit.json\n" << o.out << "/breakage.in\n";
  for (const std::size_t i : order)
    std::cout << o.out << "/breakage_" << results[i].variant.tag() << ".in\n";
  for (const std::string &f : figures) std::cout << f << "\n";
}

void run_dem(const DemOptions &o) {
  if (o.out.empty())
    throw InputError("dem: --out DIR is required (the runs are cached under DIR/runs)");
  const DemInputs in = read_dem_inputs(o);
  std::filesystem::create_directories(o.out);
  std::unique_ptr<dem::TesterRunner> plate;
  try {
    plate = std::make_unique<dem::TesterRunner>(in.deck, in.experiments, o.out);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  ParallelRunner parallel(*plate, jobs);
  print_plan(o, in, jobs);
  VariantFits fits(o, in, parallel);
  const std::vector<dem::Fit> results = fits.run(fit_options(o, in));
  const double wall = fits.elapsed();
  std::vector<std::size_t> order(results.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return results[a].objective < results[b].objective;
  });
  print_report(o, in, results, order, wall, jobs);
  write_dem_outputs(o, in, results, order, wall, jobs);
}

// The options of the search: seeds, budget, design, parallel runs, optimiser and weights.
void add_search_options(CLI::App *dc, DemOptions *demo) {
  dc->add_option("--first-seed", demo->first_seed,
                 "the first seed (seeds FIRST..FIRST+N-1; e.g. synthetic data with seeds a fit does not use)")
      ->check(CLI::Range(1, 400))
      ->capture_default_str();
  dc->add_option("--seeds", demo->seeds, "seeds 1..N per experiment and candidate (from --first-seed)")
      ->check(CLI::Range(1, 400))
      ->capture_default_str();
  dc->add_option("--budget", demo->budget, "most candidates per variant")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  dc->add_option("--design", demo->design,
                 "candidates of the first, space-filling stage besides the start, run side by side "
                 "(-1: 4 per free parameter)")
      ->check(CLI::Range(-1, 100000))
      ->capture_default_str();
  dc->add_option("--jobs", demo->jobs, "runs at a time (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  dc->add_option("--algorithm", demo->algorithm, "NLopt local derivative-free algorithm")
      ->capture_default_str();
  dc->add_option("--xtol", demo->xtol,
                 "stop when steps are below this fraction of every search interval")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  dc->add_option("--weight-largest", demo->weight_largest,
                 "weight of the largest-fragment term (when measured)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dc->add_option("--weight-broken", demo->weight_broken,
                 "weight of the fraction-broken term (when measured)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dc->add_option("--weight-above", demo->weight_above,
                 "weight of the mass-%-above-a-size term (when measured)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dc->add_option("--weight-eta", demo->weight_eta, "weight of the eta term, 100 (eta_sim - eta) (when measured)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

}  // namespace

void setup_dem(CLI::App &app) {
  auto demo = std::make_shared<DemOptions>();
  CLI::App *dc = app.add_subcommand("dem",
                                    "fit breakage parameters to impact tests by running the impact "
                                    "plate or the rotary tester deck (docs/calibration.md)");
  dc->add_option("--experiments", demo->experiments,
                 "CSV, one row per sieve of an experiment: " + dem::experiment_columns())
      ->required();
  dc->add_option("--out", demo->out,
                 "folder for fit.json, breakage.in, the plots and the run cache (runs/)")
      ->required();
  dc->add_option(
      "--fit", demo->fit,
      "NAME=LOW:HIGH[:START]: fit NAME (e_inf, d0, phi, sigma2, emax_ratio, gamma, A, b_prime, or "
      "beta_alpha_N, beta_beta_N of the --beta-table row n = N) within [LOW, HIGH]; repeatable");
  dc->add_option("--set", demo->set,
                 "NAME=VALUE: hold a parameter at VALUE (default: the limestone values of "
                 "docs/model.md); repeatable");
  dc->add_option("--t10-norm", demo->t10_norms, "t10 normalisations to compare (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"e50b", "fracture", "dimensional"}))
      ->capture_default_str();
  dc->add_option("--progeny", demo->progenies, "progeny families to compare (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"linear", "gaudin-schumann", "beta"}))
      ->capture_default_str();
  dc->add_option("--beta-table", demo->beta_table,
                 "FILE: the t_n table of --progeny beta, rows 'n alpha beta' (docs/model.md §3.5); its alpha and beta "
                 "may be fitted as beta_alpha_N, beta_beta_N");
  dc->add_option("--inherited", demo->inherited,
                 "inherited contact energy choices to compare (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"discount", "count"}))
      ->capture_default_str();
  add_search_options(dc, demo.get());
  dc->add_option("--size", demo->size, "fragment size the sieves see: d_sieve or d_eq")
      ->check(CLI::IsMember({"d_sieve", "d_eq"}))
      ->capture_default_str();
  dc->add_option("--deck-var", demo->deck_vars,
                 "[plate:|rotary:]NAME=VALUE: a further -var of every deck, or of one scene's (e.g. min_size=3e-3, "
                 "rotary:fast=1); repeatable");
  dc->add_option("--preset", demo->preset, "the decks' settings preset (input/common/preset.in, docs/settings.md)")
      ->check(CLI::IsMember({"recommended", "full"}))
      ->capture_default_str();
  dc->add_option("--liggghts", demo->liggghts,
                 "the liggghts-crush executable (default: beside crush-calibrate)");
  dc->add_option("--deck", demo->deck, "the plate deck, relative to --root")->capture_default_str();
  dc->add_option("--rotary-deck", demo->rotary_deck, "the rotary tester's deck, relative to --root")->capture_default_str();
  dc->add_option("--root", demo->root,
                 "folder the deck runs in, with input/ (default: $CRUSH_ROOT, else the installed "
                 "share/liggghts-crush, "
                 "else the source tree)");
  dc->add_option("--format", demo->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  dc->add_flag("--no-plots", demo->no_plots, "write fit.json and the breakage.in files only");
  dc->add_option("--write-simulated", demo->write_simulated,
                 "also write the best fit's simulated product as an experiments file (synthetic "
                 "measurements; without --fit "
                 "the --set values are simulated once)");
  dc->callback([demo] { run_dem(*demo); });
}

}  // namespace crush::calibrate
