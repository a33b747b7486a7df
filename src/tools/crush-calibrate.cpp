// crush-calibrate: fits the Tavares breakage model to laboratory data (docs/calibration.md).
//   lab    strength distribution (E∞, d0, φ, σ², Emax/E50) from single-particle fracture energies,
//          A and b′ of every t10 normalisation from (energy, t10) pairs, γ from impacts to
//          breakage; prints the values with 95 % intervals and the goodness of fit, and writes
//          fit.json, a breakage.in for the decks and plots of data against model (gnuplot).
//   dem    fits breakage parameters to the user's impact tests by running the impact plate deck
//          (several seeds per candidate, runs in parallel processes, cached), for every discrete
//          model choice given; writes the best fit, residuals per sieve, measured-vs-simulated
//          curves and breakage.in files.
//   synth  writes synthetic laboratory data drawn from given parameters (examples, tests).
#include "calibration/calibration.h"
#include "calibration/calibration_dem.h"
#include "calibration/plate_run.h"
#include "model/deck_root.h"
#include "model/ledger.h"
#include "calibration/process.h"
#include "model/version.h"

#include <CLI/CLI.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>


namespace {

using namespace crush::calibration;
using crush::run_program;
using crush::write_text_atomically;
using crush::tavares::Parameters;
using crush::tavares::T10Normalisation;

// An input error: "FILE:LINE: message", exit status 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string format(const char *fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}
std::string g(double value) { return format("%.6g", value); }
std::string g4(double value) { return format("%.4g", value); }

std::string trim(const std::string &s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_csv(const std::string &line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// One column of an input table: its name(s), whether required, and what values are allowed.
struct Column {
  std::vector<std::string> names;  // first is the canonical one
  bool required;
  std::string allowed;                   // for messages
  std::function<bool(double)> accepts;
  bool integer = false;
};

// Rows of numbers by canonical column name (NaN where an optional column is absent), with lines.
struct Table {
  std::vector<std::map<std::string, double>> rows;
  std::vector<int> lines;
};

Table read_table(const std::string &path, const std::vector<Column> &columns, const std::string &what) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file");
  std::string columns_text;
  for (const Column &c : columns) columns_text += (columns_text.empty() ? "" : ",") + c.names[0] + (c.required ? "" : " (optional)");
  Table table;
  std::vector<int> index_of;  // field index -> column index
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> fields = split_csv(t);
    if (!header) {
      std::set<int> seen;
      for (const std::string &f : fields) {
        int found = -1;
        for (std::size_t c = 0; c < columns.size(); ++c)
          if (std::find(columns[c].names.begin(), columns[c].names.end(), f) != columns[c].names.end()) found = static_cast<int>(c);
        if (found < 0)
          throw InputError(path + ":" + std::to_string(number) + ": unknown column '" + f + "' in the header; " + what +
                           " files have the columns " + columns_text + " (a header line, then one row per particle)");
        if (!seen.insert(found).second)
          throw InputError(path + ":" + std::to_string(number) + ": column '" + f + "' is given twice");
        index_of.push_back(found);
      }
      for (std::size_t c = 0; c < columns.size(); ++c)
        if (columns[c].required && !seen.count(static_cast<int>(c)))
          throw InputError(path + ":" + std::to_string(number) + ": the header lacks the column " + columns[c].names[0] +
                           "; " + what + " files have the columns " + columns_text);
      header = true;
      continue;
    }
    if (fields.size() != index_of.size())
      throw InputError(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(index_of.size()));
    std::map<std::string, double> row;
    for (const Column &c : columns) row[c.names[0]] = std::nan("");
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const Column &c = columns[index_of[f]];
      double value = 0.0;
      std::size_t used = 0;
      bool ok = !fields[f].empty();
      try {
        value = std::stod(fields[f], &used);
      } catch (const std::exception &) {
        ok = false;
      }
      ok = ok && used == fields[f].size() && std::isfinite(value);
      if (!ok)
        throw InputError(path + ":" + std::to_string(number) + ": field " + c.names[0] + ": '" + fields[f] +
                         "' is not a number; allowed is " + c.allowed);
      if (!c.accepts(value) || (c.integer && value != std::floor(value)))
        throw InputError(path + ":" + std::to_string(number) + ": field " + c.names[0] + ": " + fields[f] +
                         " is not allowed; allowed is " + c.allowed);
      row[c.names[0]] = value;
    }
    table.rows.push_back(std::move(row));
    table.lines.push_back(number);
  }
  if (!header) throw InputError(path + ": no header line; " + what + " files have the columns " + columns_text);
  if (table.rows.empty()) throw InputError(path + ": no data rows after the header");
  return table;
}

const auto positive = [](double v) { return v > 0.0; };
const auto size_range = [](double v) { return v > 0.0 && v <= 1.0; };
const std::string size_allowed = "a size in metres in (0, 1] (e.g. 0.004 for 4 mm)";

std::vector<StrengthRecord> read_strength(const std::string &path) {
  const Table t = read_table(path,
                             {{{"size_m"}, true, size_allowed, size_range},
                              {{"fracture_energy_J_per_kg"}, true, "a specific energy > 0 (J/kg)", positive}},
                             "strength");
  std::vector<StrengthRecord> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    data.push_back({t.rows[i].at("size_m"), t.rows[i].at("fracture_energy_J_per_kg"), t.lines[i]});
  return data;
}

std::vector<T10Record> read_t10(const std::string &path, double default_size) {
  const Table t = read_table(
      path,
      {{{"e_J_per_kg", "impact_energy_J_per_kg"}, true, "a specific impact energy > 0 (J/kg)", positive},
       {{"t10_percent"}, true, "a percentage in [0, 100]", [](double v) { return v >= 0.0 && v <= 100.0; }},
       {{"size_m"}, false, size_allowed, size_range},
       {{"fracture_energy_J_per_kg"}, false, "the particle's measured fracture energy > 0 (J/kg)", positive}},
      "t10");
  std::vector<T10Record> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto &r = t.rows[i];
    const double size = std::isnan(r.at("size_m")) ? default_size : r.at("size_m");
    const double ef = std::isnan(r.at("fracture_energy_J_per_kg")) ? 0.0 : r.at("fracture_energy_J_per_kg");
    data.push_back({r.at("e_J_per_kg"), r.at("t10_percent"), size, ef, t.lines[i]});
  }
  return data;
}

std::vector<RepeatedRecord> read_repeated(const std::string &path) {
  const Table t = read_table(path,
                             {{{"size_m"}, true, size_allowed, size_range},
                              {{"impact_energy_J_per_kg"}, true, "a specific energy > 0 (J/kg) of every impact", positive},
                              {{"impacts_to_breakage"}, true,
                               "a whole number >= 1 (the impact at which it broke; with broken 0 the impacts it survived)",
                               [](double v) { return v >= 1.0 && v < 1e7; }, true},
                              {{"broken"}, false, "1 (broke at impacts_to_breakage) or 0 (still whole when the test stopped)",
                               [](double v) { return v == 0.0 || v == 1.0; }, true}},
                             "repeated-impact");
  std::vector<RepeatedRecord> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    data.push_back({t.rows[i].at("size_m"), t.rows[i].at("impact_energy_J_per_kg"),
                    static_cast<int>(t.rows[i].at("impacts_to_breakage")), t.lines[i], t.rows[i].at("broken") != 0.0});
  return data;
}

// ---- output -------------------------------------------------------------------------------------


struct Figure {
  std::string name, data, commands;  // commands read '<name>.dat'
};

// Data and script beside the figures; gnuplot draws PNG and SVG (as crush-post plot does).
void draw(const std::string &dir, const Figure &f, const std::vector<std::string> &formats) {
  write_text_atomically(dir + "/" + f.name + ".dat", f.data);
  std::string script = "# gnuplot script written by crush-calibrate; run in this folder: gnuplot " + f.name + ".gp\n";
  for (const std::string &fmt : formats) {
    script += fmt == "png" ? "set terminal pngcairo size 900,600 font 'sans,11'\n" : "set terminal svg size 900,600 font 'sans,11'\n";
    script += "set output '" + f.name + "." + fmt + "'\n" + f.commands + "unset output\n";
  }
  write_text_atomically(dir + "/" + f.name + ".gp", script);
  if (run_program({"gnuplot", f.name + ".gp"}, dir) != 0) throw std::runtime_error("gnuplot failed on " + dir + "/" + f.name + ".gp");
}

std::string mm(double size) { return g(size * 1e3) + " mm"; }

nlohmann::json estimate_json(const Estimate &e) {
  nlohmann::json j = {{"value", e.value}};
  if (std::isfinite(e.low) && std::isfinite(e.high)) j["ci95"] = {e.low, e.high};
  else j["ci95"] = nullptr;
  j["fixed"] = e.fixed;
  j["at_bound"] = e.at_bound;
  return j;
}

std::string estimate_text(const Estimate &e, const std::string &unit = "") {
  if (e.fixed) return g(e.value) + unit + " (fixed)";
  std::string s = g(e.value) + unit;
  s += std::isfinite(e.low) ? "  95 % CI [" + g(e.low) + ", " + g(e.high) + "]" : "  (no CI)";
  if (e.at_bound) s += "  at search bound";
  return s;
}

std::string t10_unit(T10Normalisation norm) { return norm == T10Normalisation::dimensional ? " kg/J" : ""; }

// ---- lab ------------------------------------------------------------------------------------------

struct LabOptions {
  std::string strength, t10, repeated, out;
  std::vector<std::string> set;
  double t10_size = 0.0;
  int bootstrap = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> formats = {"png", "svg"};
  bool no_plots = false;
};

void run_lab(const LabOptions &o) {
  if (o.strength.empty() && o.t10.empty() && o.repeated.empty())
    throw InputError("lab: give at least one of --strength, --t10, --repeated");
  // --set KEY=VALUE: strength parameters held fixed / used when not fitted.
  StrengthFitOptions fit_options;
  Parameters given;
  const auto &names = strength_parameter_names();
  for (const std::string &kv : o.set) {
    const auto eq = kv.find('=');
    const std::string key = eq == std::string::npos ? kv : kv.substr(0, eq);
    const auto it = std::find(names.begin(), names.end(), key);
    if (eq == std::string::npos || it == names.end())
      throw InputError("--set " + kv + ": allowed is KEY=VALUE with KEY one of e_inf, d0, phi, sigma2, emax_ratio");
    double value = 0.0;
    std::size_t used = 0;
    try {
      value = std::stod(kv.substr(eq + 1), &used);
    } catch (const std::exception &) {
      used = 0;
    }
    if (used == 0 || used != kv.size() - eq - 1)
      throw InputError("--set " + kv + ": '" + kv.substr(eq + 1) + "' is not a number");
    const int index = static_cast<int>(it - names.begin());
    fit_options.fixed[index] = value;
    switch (index) {
      case kEInf: given.e_inf = value; break;
      case kD0: given.d0 = value; break;
      case kPhi: given.phi = value; break;
      case kSigma2: given.sigma2 = value; break;
      default: given.emax_ratio = value; break;
    }
  }
  try {
    given.validate();
  } catch (const std::invalid_argument &e) {
    throw InputError(std::string("--set: ") + e.what());
  }

  // Read every input first: a bad file stops before any fit or output.
  std::vector<StrengthRecord> strength_data;
  std::vector<T10Record> t10_data;
  std::vector<RepeatedRecord> repeated_data;
  if (!o.strength.empty()) strength_data = read_strength(o.strength);
  if (!o.t10.empty()) t10_data = read_t10(o.t10, o.t10_size);
  if (!o.repeated.empty()) repeated_data = read_repeated(o.repeated);

  nlohmann::json j;
  j["tool"] = std::string("crush-calibrate ") + crush::version() + " lab";
  j["inputs"] = {{"strength", o.strength.empty() ? nullptr : nlohmann::json(o.strength)},
                 {"t10", o.t10.empty() ? nullptr : nlohmann::json(o.t10)},
                 {"repeated", o.repeated.empty() ? nullptr : nlohmann::json(o.repeated)}};
  std::vector<Figure> figures;
  std::ostringstream report;

  Parameters strength = given;
  std::string strength_source = o.set.empty() ? "limestone values of docs/model.md §5.2 (no --strength)"
                                              : "--set values, the rest limestone values of docs/model.md §5.2";
  if (!strength_data.empty()) {
    StrengthFit fit;
    try {
      fit = fit_strength(strength_data, fit_options);
    } catch (const std::invalid_argument &e) {
      throw InputError(o.strength + ": " + e.what());
    }
    strength = fit.parameters;
    strength_source = "fitted to " + o.strength;
    report << "Strength distribution (" << o.strength << ": " << fit.n << " particles, " << fit.classes.size()
           << " size classes), maximum likelihood:\n";
    const char *units[] = {" J/kg", " m", "", "", ""};
    for (int i = 0; i < kStrengthParameters; ++i)
      report << "  " << names[i] << std::string(12 - names[i].size(), ' ') << estimate_text(fit.estimates[i], units[i]) << "\n";
    report << "  log-likelihood " << g(fit.log_likelihood) << ", AIC " << g(fit.aic) << " (" << fit.free_parameters
           << " free parameters)\n";
    report << "  Kolmogorov-Smirnov of the fitted P(E; d) per size class (p conservative: parameters fitted):\n";
    report << "    size        n    median    E50 model   D       p\n";
    nlohmann::json classes = nlohmann::json::array();
    for (const SizeClassFit &c : fit.classes) {
      char line[200];
      std::snprintf(line, sizeof line, "    %-10s %4d  %8.4g  %9.4g   %.3f  %.3g\n", mm(c.size).c_str(), c.n, c.median_data,
                    c.e50_model, c.ks.statistic, c.ks.p_value);
      report << line;
      classes.push_back({{"size_m", c.size}, {"n", c.n}, {"median_J_per_kg", c.median_data}, {"e50_model_J_per_kg", c.e50_model},
                         {"emax_model_J_per_kg", c.emax_model}, {"ks_D", c.ks.statistic}, {"ks_p", c.ks.p_value}});
    }
    report << "    pooled     " << fit.pooled.n << "  D " << format("%.3f", fit.pooled.statistic) << "  p " << g(fit.pooled.p_value)
           << (fit.pooled.p_value < 0.01 ? "  -> the model does NOT describe these data (p < 0.01)\n" : "\n");
    for (const std::string &n : fit.notes) report << "  note: " << n << "\n";
    nlohmann::json params;
    for (int i = 0; i < kStrengthParameters; ++i) params[names[i]] = estimate_json(fit.estimates[i]);
    nlohmann::json boot_json = nullptr;
    if (o.bootstrap > 0) {
      const StrengthBootstrap boot = bootstrap_strength(fit, strength_data, fit_options, o.bootstrap, o.seed);
      report << "  parametric bootstrap, " << boot.replicates << " replicates (seed " << o.seed << "), 95 % percentile intervals:\n";
      nlohmann::json bp;
      for (int i = 0; i < kStrengthParameters; ++i) {
        const Estimate &e = boot.estimates[i];
        if (e.fixed) continue;
        report << "    " << names[i] << std::string(12 - names[i].size(), ' ') << "[" << g(e.low) << ", " << g(e.high) << "]\n";
        bp[names[i]] = {e.low, e.high};
      }
      report << "    pooled KS p (bootstrap, accounts for the fitted parameters) " << g(boot.ks_p)
             << (boot.ks_p < 0.01 ? "  -> the model does NOT describe these data" : "") << "\n";
      boot_json = {{"replicates", boot.replicates}, {"seed", o.seed}, {"ci95", bp}, {"ks_p", boot.ks_p}};
    }
    j["strength"] = {{"parameters", params}, {"log_likelihood", fit.log_likelihood}, {"aic", fit.aic}, {"n", fit.n},
                     {"free_parameters", fit.free_parameters}, {"classes", classes},
                     {"ks_pooled", {{"n", fit.pooled.n}, {"D", fit.pooled.statistic}, {"p", fit.pooled.p_value}}},
                     {"bootstrap", boot_json}, {"notes", fit.notes}};

    // Figures: cumulative distribution per class; E50 against size.
    std::string data, plot = "plot ";
    int block = 0;
    for (const SizeClassFit &c : fit.classes) {
      data += "# data " + mm(c.size) + ": energy_J_per_kg cumulative_fraction\n";
      for (std::size_t i = 0; i < c.energies.size(); ++i) data += g(c.energies[i]) + " " + g((i + 0.5) / c.energies.size()) + "\n";
      data += "\n\n# model " + mm(c.size) + "\n";
      const crush::tavares::StrengthDistribution s(strength, c.size);
      const double lo = std::min(c.energies.front(), s.quantile(1e-3)), hi = s.emax();
      for (int i = 0; i <= 200; ++i) {
        const double e = lo * std::pow(hi / lo, i / 200.0) * (i == 200 ? 0.999999 : 1.0);
        data += g(e) + " " + g(s.cdf(e)) + "\n";
      }
      data += "\n\n";
      plot += std::string(block ? ", " : "") + "'strength_cdf.dat' index " + std::to_string(2 * block) +
              " using 1:2 with points pt 7 ps 0.6 lc " + std::to_string(block + 1) + " title '" + mm(c.size) + " data', '' index " +
              std::to_string(2 * block + 1) + " using 1:2 with lines lw 2 lc " + std::to_string(block + 1) + " title 'model'";
      ++block;
    }
    figures.push_back({"strength_cdf", data,
                       "set title 'Fracture energy distribution per size class: data and fitted model' noenhanced\n"
                       "set xlabel 'specific fracture energy (J/kg)'\nset ylabel 'cumulative fraction broken'\n"
                       "set logscale x\nset grid\nset yrange [0:1]\nset key outside right\n" + plot + "\n"});
    std::string e50 = "# size_mm median_J_per_kg (data)\n";
    for (const SizeClassFit &c : fit.classes) e50 += g(c.size * 1e3) + " " + g(c.median_data) + "\n";
    e50 += "\n\n# size_mm E50_model_J_per_kg\n";
    const double d_lo = fit.classes.front().size * 0.7, d_hi = fit.classes.back().size * 1.4;
    for (int i = 0; i <= 100; ++i) {
      const double d = d_lo * std::pow(d_hi / d_lo, i / 100.0);
      e50 += g(d * 1e3) + " " + g(crush::tavares::e50_of_size(strength, d)) + "\n";
    }
    figures.push_back({"strength_e50", e50,
                       "set title 'Median fracture energy against size: E50(d) = Einf [1 + (d0/d)^phi]' noenhanced\n"
                       "set xlabel 'size (mm)'\nset ylabel 'E50 (J/kg)'\nset logscale x\nset grid\nset key top right\n"
                       "plot 'strength_e50.dat' index 0 using 1:2 with points pt 7 ps 1.3 title 'sample medians', "
                       "'' index 1 using 1:2 with lines lw 2 title 'fitted size law'\n"});
  }
  j["strength_used"] = {{"source", strength_source},
                        {"e_inf", strength.e_inf}, {"d0", strength.d0}, {"phi", strength.phi},
                        {"sigma2", strength.sigma2}, {"emax_ratio", strength.emax_ratio}};

  std::optional<T10Fit> best_t10;
  std::string t10_runner_up;  // "NAME dAIC" when the next normalisation is within 2 of the best
  if (!t10_data.empty()) {
    bool sizes = true;
    for (const T10Record &r : t10_data) sizes = sizes && (r.size > 0.0 || r.fracture_energy > 0.0);
    bool all_sizes = true;
    for (const T10Record &r : t10_data) all_sizes = all_sizes && r.size > 0.0;
    report << "\nt10 = A [1 - exp(-b' e / E^)] (" << o.t10 << ": " << t10_data.size() << " pairs), least squares;"
           << " strength: " << strength_source << ":\n";
    report << "  t10_norm     A (%)                                b'                                             R^2     RMSE (%)  AIC\n";
    nlohmann::json fits = nlohmann::json::array();
    std::vector<T10Fit> all;
    for (const T10Normalisation norm : {T10Normalisation::e50b, T10Normalisation::fracture, T10Normalisation::dimensional}) {
      // e50b needs every row's size; fracture a size or a measured fracture energy on every row.
      if (norm != T10Normalisation::dimensional && (norm == T10Normalisation::e50b ? !all_sizes : !sizes)) {
        report << "  " << crush::tavares::to_string(norm) << ": not fitted, it needs size_m on every row (or --t10-size)\n";
        continue;
      }
      T10Fit fit;
      try {
        fit = fit_t10(t10_data, norm, strength);
      } catch (const std::invalid_argument &e) {
        throw InputError(o.t10 + ": " + e.what());
      }
      char line[400];
      std::snprintf(line, sizeof line, "  %-12s %-36s %-46s %.4f  %-8.3g  %.4g\n", crush::tavares::to_string(norm).c_str(),
                    estimate_text(fit.A).c_str(), estimate_text(fit.b_prime, t10_unit(norm)).c_str(), fit.r2, fit.rmse, fit.aic);
      report << line;
      for (const std::string &n : fit.notes) report << "    note: " << n << "\n";
      fits.push_back({{"t10_norm", crush::tavares::to_string(norm)}, {"A_percent", estimate_json(fit.A)},
                      {"b_prime", estimate_json(fit.b_prime)}, {"b_prime_unit", norm == T10Normalisation::dimensional ? "kg/J" : "1"},
                      {"rss", fit.rss}, {"r2", fit.r2}, {"rmse_percent", fit.rmse}, {"aic", fit.aic}, {"n", fit.n},
                      {"notes", fit.notes}});
      all.push_back(fit);

      // Figure: data and model against e (one curve per size where the model is a curve in e).
      std::string data = "# e_J_per_kg t10_percent (data)\n";
      for (const T10Record &r : t10_data) data += g(r.energy) + " " + g(r.t10) + "\n";
      data += "\n\n# e_J_per_kg t10_percent (model at the data)\n";
      for (std::size_t i = 0; i < t10_data.size(); ++i) data += g(t10_data[i].energy) + " " + g(fit.predicted[i]) + "\n";
      data += "\n\n";
      std::string plot = "plot 't10_" + crush::tavares::to_string(norm) + ".dat' index 0 using 1:2 with points pt 7 ps 0.8 title 'data', "
                         "'' index 1 using 1:2 with points pt 2 ps 1.0 title 'model at the data'";
      std::set<double> size_set;
      for (const T10Record &r : t10_data)
        if (r.fracture_energy <= 0.0) size_set.insert(norm == T10Normalisation::dimensional ? 0.0 : r.size);
      double e_lo = t10_data[0].energy, e_hi = e_lo;
      for (const T10Record &r : t10_data) e_lo = std::min(e_lo, r.energy), e_hi = std::max(e_hi, r.energy);
      int block = 2;
      for (double size : size_set) {
        data += "# model curve " + (size > 0.0 ? mm(size) : std::string("(no size)")) + "\n";
        for (int i = 0; i <= 100; ++i) {
          const double e = 0.8 * e_lo * std::pow(1.25 * e_hi / (0.8 * e_lo), i / 100.0);
          data += g(e) + " " + g(t10_model(t10_terms(norm, strength, {e, 0.0, size, 0.0, 0}), fit.A.value, fit.b_prime.value)) + "\n";
        }
        data += "\n\n";
        plot += ", '' index " + std::to_string(block++) + " using 1:2 with lines lw 2 title 'model" +
                (size > 0.0 ? " " + mm(size) : std::string()) + "'";
      }
      const std::string name = "t10_" + crush::tavares::to_string(norm);
      figures.push_back({name, data,
                         "set title 't10 against specific impact energy, t10_norm " + crush::tavares::to_string(norm) +
                             ": A = " + g4(fit.A.value) + " %, b'' = " + g4(fit.b_prime.value) + t10_unit(norm) +
                             ", R^2 = " + format("%.4f", fit.r2) + "' noenhanced\n"
                             "set xlabel 'specific impact energy e (J/kg)'\nset ylabel 't10 (%)'\nset logscale x\nset grid\n"
                             "set yrange [0:*]\nset key top left\n" + plot + "\n"});
    }
    if (!all.empty()) {
      std::sort(all.begin(), all.end(), [](const T10Fit &a, const T10Fit &b) { return a.aic < b.aic; });
      best_t10 = all[0];
      report << "  best: " << crush::tavares::to_string(all[0].norm) << " (lowest AIC";
      if (all.size() > 1) {
        const double delta = all[1].aic - all[0].aic;
        report << ", " << g(delta) << " below " << crush::tavares::to_string(all[1].norm)
               << (delta < 2.0 ? ": not a clear difference, |dAIC| < 2" : "");
        if (delta < 2.0) t10_runner_up = crush::tavares::to_string(all[1].norm) + " (dAIC " + g4(delta) + ")";
      }
      report << ")\n";
      j["t10"] = {{"fits", fits}, {"best", crush::tavares::to_string(all[0].norm)}, {"strength_source", strength_source}};
    }
  }

  std::optional<RepeatedFit> damage;
  if (!repeated_data.empty()) {
    RepeatedFit fit;
    try {
      fit = fit_gamma(repeated_data, strength);
    } catch (const std::invalid_argument &e) {
      throw InputError(o.repeated + ": " + e.what());
    }
    damage = fit;
    report << "\nDamage exponent from impacts to breakage (" << o.repeated << ": " << fit.n << " particles), maximum likelihood;"
           << " strength: " << strength_source << ":\n";
    report << "  gamma       " << estimate_text(fit.gamma) << " (profile likelihood)\n";
    nlohmann::json gamma_boot = nullptr;
    if (o.bootstrap > 0) {
      const bool joint = !strength_data.empty();
      const Estimate b = bootstrap_gamma(fit, repeated_data, strength, joint ? &strength_data : nullptr, fit_options,
                                         o.bootstrap, o.seed);
      report << "  gamma       parametric bootstrap, " << o.bootstrap << " replicates (seed " << o.seed << "): 95 % ["
             << g(b.low) << ", " << g(b.high) << "]"
             << (joint ? ", the strength refitted in every replicate\n" : ", the strength held\n");
      gamma_boot = {{"replicates", o.bootstrap}, {"seed", o.seed}, {"ci95", {b.low, b.high}},
                    {"strength_refitted", joint}};
    }
    report << "  log-likelihood " << g(fit.log_likelihood) << ", AIC " << g(fit.aic) << "; ";
    if (fit.chi2_dof > 0)
      report << "Pearson chi2 " << g(fit.chi2) << " on " << fit.chi2_dof << " dof, p " << g(fit.chi2_p)
             << (fit.chi2_p < 0.01 ? "  -> the model does NOT describe these data (p < 0.01)" : "") << "\n";
    else
      report << "no Pearson chi2: too few cells with an expected count >= 5 (test more particles)\n";
    report << "    size        e (J/kg)   n     whole  mean impacts: data  model\n";
    nlohmann::json groups = nlohmann::json::array();
    std::string data;
    std::string plot = "plot ";
    int block = 0;
    for (const RepeatedGroup &gr : fit.groups) {
      char line[200];
      std::snprintf(line, sizeof line, "    %-10s %9.4g  %4d  %5d  %18s  %6.3f%s\n", mm(gr.size).c_str(), gr.energy, gr.n, gr.survived,
                    std::isfinite(gr.mean_observed) ? format("%.3f", gr.mean_observed).c_str() : "-", gr.mean_model,
                    gr.censored_at ? ("   (of min(k, " + std::to_string(gr.censored_at) + "))").c_str() : "");
      report << line;
      groups.push_back({{"size_m", gr.size}, {"energy_J_per_kg", gr.energy}, {"n", gr.n}, {"whole_at_end", gr.survived},
                        {"censored_at", gr.censored_at},
                        {"mean_impacts_data", std::isfinite(gr.mean_observed) ? nlohmann::json(gr.mean_observed) : nullptr},
                        {"mean_impacts_model", gr.mean_model}});
      data += "# " + mm(gr.size) + " e " + g(gr.energy) + " J/kg: impact fraction_broken_data fraction_broken_model\n";
      for (std::size_t k = 0; k < gr.observed_cumulative.size(); ++k)
        data += std::to_string(k + 1) + " " + g(gr.observed_cumulative[k]) + " " + g(gr.model_cumulative[k]) + "\n";
      data += "\n\n";
      const std::string label = mm(gr.size) + ", " + g4(gr.energy) + " J/kg";
      plot += std::string(block ? ", " : "") + "'damage_impacts.dat' index " + std::to_string(block) + " using 1:2 with points pt 7 lc " +
              std::to_string(block + 1) + " title '" + label + " data', '' index " + std::to_string(block) +
              " using 1:3 with steps lw 2 lc " + std::to_string(block + 1) + " title 'model'";
      ++block;
    }
    for (const std::string &n : fit.notes) report << "  note: " << n << "\n";
    figures.push_back({"damage_impacts", data,
                       "set title 'Fraction broken by impact k at a fixed energy: data and model, gamma = " + g4(fit.gamma.value) +
                           "' noenhanced\nset xlabel 'impact number k'\nset ylabel 'cumulative fraction broken'\nset grid\n"
                           "set yrange [0:1.02]\nset key outside right\n" + plot + "\n"});
    j["damage"] = {{"gamma", estimate_json(fit.gamma)}, {"log_likelihood", fit.log_likelihood}, {"aic", fit.aic}, {"n", fit.n},
                   {"chi2", fit.chi2}, {"chi2_dof", fit.chi2_dof}, {"chi2_p", std::isfinite(fit.chi2_p) ? nlohmann::json(fit.chi2_p) : nullptr},
                   {"groups", groups}, {"strength_source", strength_source}, {"bootstrap", gamma_boot},
                   {"notes", fit.notes}};
  }
  std::cout << report.str();

  if (o.out.empty()) return;
  std::filesystem::create_directories(o.out);
  write_text_atomically(o.out + "/fit.json", j.dump(2) + "\n");

  // breakage.in: the decks' variables (input/common/breakage.in), defaults where nothing was fitted.
  const Parameters defaults;
  const auto origin = [&](bool fitted) { return fitted ? "" : "   # not fitted: limestone default"; };
  const bool fitted_strength = !strength_data.empty();
  std::string in = "# Breakage parameters written by crush-calibrate lab (docs/calibration.md) from\n";
  for (const std::string &f : {o.strength, o.t10, o.repeated})
    if (!f.empty()) in += "#   " + f + "\n";
  in += "# Include right after input/common/breakage.in (equal-style variables are replaced; t10_norm is\n"
        "# an index variable and counts only when defined before input/common/feed.in), or use it in its place.\n";
  const auto var = [](const std::string &name, double value) {
    char line[120];
    std::snprintf(line, sizeof line, "variable %-15s equal %.8g", name.c_str(), value);
    return std::string(line);
  };
  in += var("tav_sigma2", strength.sigma2) + (fitted_strength ? "" : origin(false)) + "\n";
  in += var("tav_Emax_ratio", strength.emax_ratio) + (fitted_strength ? "" : origin(false)) + "\n";
  in += var("tav_E_inf", strength.e_inf) + (fitted_strength ? "   # J/kg" : origin(false)) + "\n";
  in += var("tav_d0", strength.d0) + (fitted_strength ? "   # m" : origin(false)) + "\n";
  in += var("tav_phi", strength.phi) + (fitted_strength ? "" : origin(false)) + "\n";
  in += var("tav_gamma", damage ? damage->gamma.value : defaults.gamma) + origin(damage.has_value()) + "\n";
  in += var("tav_A", best_t10 ? best_t10->A.value : defaults.A) + (best_t10 ? "   # %" : origin(false)) + "\n";
  in += var("tav_b_prime", best_t10 ? best_t10->b_prime.value : defaults.b_prime) +
        (best_t10 ? (best_t10->norm == T10Normalisation::dimensional ? "   # kg/J" : "") : origin(false)) + "\n";
  if (best_t10)
    in += "variable t10_norm        index " + crush::tavares::to_string(best_t10->norm) +
          "   # the normalisation that fitted best (lowest AIC)\n" +
          (t10_runner_up.empty() ? std::string()
                                 : "# note: " + t10_runner_up + " fits about as well: the data do not tell them apart\n");
  write_text_atomically(o.out + "/breakage.in", in);
  std::cout << "\n" << o.out << "/fit.json\n" << o.out << "/breakage.in\n";
  if (o.no_plots) return;
  for (const Figure &f : figures) {
    draw(o.out, f, o.formats);
    for (const std::string &fmt : o.formats) std::cout << o.out << "/" << f.name << "." << fmt << "\n";
  }
}

// ---- dem ------------------------------------------------------------------------------------------

namespace dem = crush::calibration::dem;

struct DemOptions {
  std::string experiments, out, write_simulated;
  std::vector<std::string> fit, set, deck_vars;
  std::vector<std::string> t10_norms = {"e50b"}, progenies = {"linear"}, inherited = {"discount"};
  int seeds = 3, budget = 30, jobs = 0, design = -1;
  double xtol = 0.01, weight_largest = 0.1, weight_broken = 1.0;
  std::string algorithm = "LN_SBPLX", size = "d_sieve", liggghts, deck = "input/impact_plate/in.impact_plate", root;
  std::vector<std::string> formats = {"png", "svg"};
  bool no_plots = false;
};

// liggghts-crush beside this executable (both are built into the build folder).
std::string default_liggghts() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? "liggghts-crush" : (self.parent_path() / "liggghts-crush").string();
}

std::string seconds_text(double s) { return s < 120 ? format("%.0f s", s) : format("%.1f min", s / 60.0); }

// The runs of a batch on a shared pool of `jobs` worker threads, one liggghts-crush process each.
class ParallelRunner {
 public:
  ParallelRunner(const dem::PlateRunner &runner, int jobs) : runner_(runner), pool_(static_cast<std::size_t>(jobs)) {}
  ~ParallelRunner() { pool_.join(); }
  std::vector<dem::RunResult> operator()(const std::vector<dem::RunRequest> &requests, int &cached) {
    std::vector<std::future<std::pair<dem::RunResult, bool>>> futures;
    for (const dem::RunRequest &r : requests) {
      auto task = std::make_shared<std::packaged_task<std::pair<dem::RunResult, bool>()>>([this, r] {
        bool was_cached = false;
        dem::RunResult result = runner_.run(r, &was_cached);
        return std::make_pair(result, was_cached);
      });
      futures.push_back(task->get_future());
      boost::asio::post(pool_, [task] { (*task)(); });
    }
    std::vector<dem::RunResult> results;
    cached = 0;
    for (auto &f : futures) {
      auto [result, was_cached] = f.get();  // rethrows a failed run
      results.push_back(result);
      cached += was_cached;
    }
    return results;
  }

 private:
  const dem::PlateRunner &runner_;
  boost::asio::thread_pool pool_;
};

std::string values_text(const std::vector<dem::FreeParameter> &free, const std::vector<double> &values) {
  std::string s;
  for (std::size_t i = 0; i < free.size(); ++i) s += (i ? ", " : "") + free[i].name + " " + g4(values[i]);
  return s.empty() ? "(no free parameters)" : s;
}

void run_dem(const DemOptions &o) {
  if (o.out.empty()) throw InputError("dem: --out DIR is required (the runs are cached under DIR/runs)");
  // Everything is read and checked before the first run.
  std::vector<dem::Experiment> experiments;
  try {
    experiments = dem::read_experiments(o.experiments);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  Parameters base;
  for (const std::string &kv : o.set) {
    const auto eq = kv.find('=');
    std::size_t used = 0;
    double value = 0.0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument("");
      value = std::stod(kv.substr(eq + 1), &used);
      if (used != kv.size() - eq - 1) throw std::invalid_argument("");
      dem::set_parameter(base, kv.substr(0, eq), value);
    } catch (const std::exception &e) {
      std::string allowed;
      for (const std::string &n : dem::parameter_names()) allowed += (allowed.empty() ? "" : ", ") + n;
      throw InputError("--set " + kv + ": allowed is KEY=VALUE with KEY one of " + allowed + " and VALUE a number");
    }
  }
  try {
    base.validate();
  } catch (const std::invalid_argument &e) {
    throw InputError(std::string("--set: ") + e.what());
  }
  std::vector<dem::FreeParameter> free;
  std::vector<dem::Variant> variants;
  dem::PlateDeck deck;
  try {
    for (const std::string &f : o.fit) {
      free.push_back(dem::parse_free_parameter(f));
      for (std::size_t i = 0; i + 1 < free.size(); ++i)
        if (free[i].name == free.back().name) throw std::invalid_argument("--fit " + f + ": " + free[i].name + " is given twice");
    }
    variants = dem::variants(o.t10_norms, o.progenies, o.inherited);
    for (const std::string &v : o.deck_vars) deck.vars.push_back(dem::parse_deck_var(v));
    deck.size = crush::parse_size_definition(o.size);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  for (const dem::Variant &v : variants)
    if (v.progeny == crush::tavares::ProgenyFamily::beta)
      throw InputError("--progeny beta: the plate deck cannot pass a beta_table to the breakage fix; allowed here are linear, "
                       "gaudin-schumann");
  deck.liggghts = o.liggghts.empty() ? default_liggghts() : o.liggghts;
  deck.deck = o.deck;
  deck.root = o.root.empty() ? crush::deck_root() : o.root;
  std::filesystem::create_directories(o.out);
  std::unique_ptr<dem::PlateRunner> plate;
  try {
    plate = std::make_unique<dem::PlateRunner>(deck, experiments, o.out);
  } catch (const std::invalid_argument &e) {
    throw InputError(e.what());
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  ParallelRunner parallel(*plate, jobs);

  std::cout << "crush-calibrate dem: " << experiments.size() << " experiment(s) from " << o.experiments << ", " << o.seeds
            << " seed(s) each, " << variants.size() << " variant(s), up to " << o.budget << " candidates each, " << jobs
            << " parallel run(s); runs cached under " << o.out << "/runs\n";
  std::cout << "  objective J: weighted mean of squared differences of % passing (simulated mean over seeds minus measured)"
            << " at every sieve" << (o.weight_largest > 0 ? ", largest fragment (% of measured)" : "")
            << (o.weight_broken > 0 ? ", fraction broken (%)" : "") << "; %^2\n";
  std::cout << "  free: " << (free.empty() ? "none" : "") << std::flush;
  for (std::size_t i = 0; i < free.size(); ++i)
    std::cout << (i ? ", " : "") << free[i].name << " in [" << g(free[i].low) << ", " << g(free[i].high) << "]"
              << (free[i].log_scale ? " (log)" : "");
  std::cout << "\n";

  std::mutex output;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::map<std::string, int> cached_runs, total_runs;
  std::map<std::string, std::string> history_text;
  dem::FitOptions options;
  options.base = base;
  options.free = free;
  options.seeds = o.seeds;
  options.budget = o.budget;
  options.design = o.design;
  options.xtol = o.xtol;
  options.algorithm = o.algorithm;
  options.weights = {o.weight_largest, o.weight_broken};

  std::vector<std::future<dem::Fit>> fits;
  for (const dem::Variant &variant : variants) {
    fits.push_back(std::async(std::launch::async, [&, variant] {
      dem::FitOptions mine = options;
      double best = std::numeric_limits<double>::infinity();
      mine.progress = [&](const dem::Variant &v, const dem::Evaluation &ev) {
        std::lock_guard<std::mutex> lock(output);
        best = std::min(best, ev.objective);
        std::cout << "  [" << v.tag() << "] candidate " << ev.number << "/" << o.budget << ": " << values_text(free, ev.values)
                  << " -> J " << g4(ev.objective) << " (best " << g4(best) << "); runs " << cached_runs[v.tag()] << " of "
                  << total_runs[v.tag()] << " cached; " << seconds_text(elapsed()) << "\n"
                  << std::flush;
        std::string &h = history_text[v.tag()];
        if (h.empty()) {
          h = "candidate";
          for (const auto &f : free) h += "," + f.name;
          h += ",objective\n";
        }
        h += std::to_string(ev.number);
        for (const double x : ev.values) h += "," + g(x);
        h += "," + g(ev.objective) + "\n";
        write_text_atomically(o.out + "/history_" + v.tag() + ".csv", h);
      };
      const dem::BatchRunner runner = [&, variant](const std::vector<dem::RunRequest> &requests) {
        int cached = 0;
        std::vector<dem::RunResult> results = parallel(requests, cached);
        std::lock_guard<std::mutex> lock(output);
        cached_runs[variant.tag()] += cached;
        total_runs[variant.tag()] += static_cast<int>(requests.size());
        return results;
      };
      return dem::fit(experiments, variant, mine, runner);
    }));
  }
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
  const double wall = elapsed();

  std::vector<std::size_t> order(results.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return results[a].objective < results[b].objective; });
  const dem::Fit &best = results[order[0]];

  std::ostringstream report;
  report << "\nDEM fit (" << seconds_text(wall) << " wall time, " << jobs << " parallel run(s)):\n";
  report << "  variant                                                J (%^2)   RMS (%)  candidates  best values\n";
  nlohmann::json jv = nlohmann::json::array();
  for (const std::size_t i : order) {
    const dem::Fit &f = results[i];
    char line[300];
    std::snprintf(line, sizeof line, "  %-52s %9.4g %9.3g %11zu  %s\n", f.variant.label().c_str(), f.objective, std::sqrt(f.objective),
                  f.history.size(), values_text(free, f.values).c_str());
    report << line;
  }
  report << "  best: " << best.variant.label();
  if (results.size() > 1) {
    const double ratio = results[order[1]].objective / std::max(best.objective, 1e-300);
    report << " (J " << g4(ratio) << "x lower than " << results[order[1]].variant.label() << ")";
  }
  report << "\n  stop: " << best.stop << "\n";
  if (!best.quadratic.empty())
    report << "  quadratic fit to the best candidates: minimum at " << values_text(free, best.quadratic) << ", J "
           << g4(best.quadratic_objective) << (best.from_quadratic ? " (the lowest: taken as the fit)" : "")
           << "\n";
  if (!free.empty()) {
    report << "  another set of " << o.seeds << " seeds would move J by about " << g4(best.noise)
           << " %^2 (2 mean sd^2/seeds); the candidates within that of the best span";
    for (std::size_t k = 0; k < free.size(); ++k)
      report << (k ? "," : "") << " " << free[k].name << " " << g4(best.near_best[k].first) << "-" << g4(best.near_best[k].second);
    report << "\n";
  }
  for (const std::string &n : best.notes) report << "  note: " << n << "\n";
  report << "\n  residual per sieve of the best fit (simulated mean over " << o.seeds << " seeds - measured):\n";
  report << "    experiment        sieve_mm  measured_%  simulated_%  sd_%  residual_%  weight\n";
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const dem::Experiment &x = experiments[e];
    for (std::size_t k = 0; k < x.sieves.size(); ++k) {
      char line[200];
      std::snprintf(line, sizeof line, "    %-16s %9.4g  %10.3f  %11.3f %5.2f  %+10.3f  %6.3g\n", x.name.c_str(), x.sieves[k].size_mm,
                    x.sieves[k].passing, best.simulated[e].passing[k], best.simulated[e].passing_sd[k], best.residuals.sieve[e][k],
                    x.sieves[k].weight);
      report << line;
    }
    if (x.largest_mm)
      report << "    " << x.name << ": largest " << g4(best.simulated[e].largest_mm) << " mm simulated, " << g4(*x.largest_mm)
             << " mm measured\n";
    if (x.fraction_broken)
      report << "    " << x.name << ": fraction broken " << g4(best.simulated[e].fraction_broken) << " simulated, "
             << g4(*x.fraction_broken) << " measured\n";
  }
  std::cout << report.str();

  // fit.json, breakage.in files and the figures.
  nlohmann::json j;
  j["tool"] = std::string("crush-calibrate ") + crush::version() + " dem";
  j["experiments"] = o.experiments;
  j["seeds"] = o.seeds;
  j["budget"] = o.budget;
  j["jobs"] = jobs;
  j["wall_time_s"] = wall;
  j["algorithm"] = o.algorithm;
  j["objective"] = "weighted mean of squared differences of % passing (mean over seeds - measured) per sieve, plus largest "
                   "fragment (% of measured) and fraction broken (%) terms; %^2";
  j["deck"] = o.deck;
  j["deck_vars"] = o.deck_vars;
  std::vector<std::string> figures;
  for (const std::size_t i : order) {
    const dem::Fit &f = results[i];
    nlohmann::json values, sieves = nlohmann::json::array();
    for (std::size_t k = 0; k < free.size(); ++k) values[free[k].name] = f.values[k];
    for (std::size_t e = 0; e < experiments.size(); ++e)
      for (std::size_t k = 0; k < experiments[e].sieves.size(); ++k)
        sieves.push_back({{"experiment", experiments[e].name}, {"sieve_mm", experiments[e].sieves[k].size_mm},
                          {"measured", experiments[e].sieves[k].passing}, {"simulated", f.simulated[e].passing[k]},
                          {"simulated_sd", f.simulated[e].passing_sd[k]}, {"residual", f.residuals.sieve[e][k]}});
    nlohmann::json near;
    for (std::size_t k = 0; k < free.size(); ++k) near[free[k].name] = {f.near_best[k].first, f.near_best[k].second};
    jv.push_back({{"variant", f.variant.label()}, {"tag", f.variant.tag()}, {"objective", f.objective}, {"values", values},
                  {"seed_scatter", f.noise}, {"near_best", near}, {"from_quadratic", f.from_quadratic},
                  {"candidates", f.history.size()}, {"stop", f.stop}, {"notes", f.notes}, {"residuals", sieves}});
    const std::string in_name = "breakage_" + f.variant.tag() + ".in";
    std::vector<std::string> header = {"Breakage parameters fitted by crush-calibrate dem (docs/calibration.md) to " + o.experiments,
                                       f.variant.label() + ": J = " + g4(f.objective) + " %^2 with " + values_text(free, f.values),
                                       "Include right after input/common/breakage.in (equal-style variables are replaced; t10_norm and",
                                       "inherited are index variables and count only when defined before input/common/feed.in)."};
    write_text_atomically(o.out + "/" + in_name, dem::breakage_include(f.parameters, f.variant, header));
    if (i == order[0]) {
      header.insert(header.begin() + 1, "the best of " + std::to_string(results.size()) + " variant(s)");
      write_text_atomically(o.out + "/breakage.in", dem::breakage_include(f.parameters, f.variant, header));
    }
    if (o.no_plots) continue;
    std::string data, plot = "plot ";
    for (std::size_t e = 0; e < experiments.size(); ++e) {
      data += "# " + experiments[e].name + ": sieve_mm measured_% simulated_% simulated_sd_%\n";
      for (std::size_t k = 0; k < experiments[e].sieves.size(); ++k)
        data += g(experiments[e].sieves[k].size_mm) + " " + g(experiments[e].sieves[k].passing) + " " + g(f.simulated[e].passing[k]) +
                " " + g(f.simulated[e].passing_sd[k]) + "\n";
      data += "\n\n";
      const std::string lc = " lc " + std::to_string(e + 1);
      plot += std::string(e ? ", " : "") + "'passing_" + f.variant.tag() + ".dat' index " + std::to_string(e) +
              " using 1:2 with points pt 7 ps 1.2" + lc + " title '" + experiments[e].name + " measured', '' index " + std::to_string(e) +
              " using 1:3:4 with yerrorlines lw 2" + lc + " title '" + experiments[e].name + " simulated (mean, sd over seeds)'";
    }
    const std::string name = "passing_" + f.variant.tag();
    draw(o.out,
         {name, data,
          "set title 'Measured and simulated % passing, " + f.variant.tag() + ", J = " + g4(f.objective) +
              " %^2' noenhanced\nset xlabel 'sieve (mm)'\nset ylabel 'cumulative mass % passing'\nset logscale x\nset grid\n"
              "set yrange [0:100]\nset key top left\n" + plot + "\n"},
         o.formats);
    for (const std::string &fmt : o.formats) figures.push_back(o.out + "/" + name + "." + fmt);
  }
  j["variants"] = jv;
  j["best"] = best.variant.tag();
  if (!o.write_simulated.empty()) {
    // The best fit's simulated product as an experiments file (synthetic measurements).
    std::string csv = "# simulated by crush-calibrate dem (mean over seeds 1.." + std::to_string(o.seeds) + ") from " + o.experiments +
                      ", " + best.variant.label() + "\n# " + values_text(free, best.values) + "; set: ";
    for (const std::string &kv : o.set) csv += kv + " ";
    csv += "\nexperiment,shape,mass_kg,speed_m_per_s,sieve_mm,passing_percent,weight,largest_mm,fraction_broken\n";
    for (std::size_t e = 0; e < experiments.size(); ++e) {
      const dem::Experiment &x = experiments[e];
      const double mass = x.mass_kg > 0.0 ? x.mass_kg : dem::shape_mass(x.shape);
      for (std::size_t k = 0; k < x.sieves.size(); ++k) {
        const bool first = k == 0;
        csv += x.name + "," + (x.shape ? std::to_string(x.shape) : x.stl) + "," + g(mass) + "," + g(x.speed) + "," + g(x.sieves[k].size_mm) +
               "," + format("%.4f", best.simulated[e].passing[k]) + "," + g(x.sieves[k].weight) + "," +
               (first ? g(best.simulated[e].largest_mm) : "") + "," + (first ? g(best.simulated[e].fraction_broken) : "") + "\n";
      }
    }
    write_text_atomically(o.write_simulated, csv);
    std::cout << o.write_simulated << "\n";
  }
  write_text_atomically(o.out + "/fit.json", j.dump(2) + "\n");
  std::cout << "\n" << o.out << "/fit.json\n" << o.out << "/breakage.in\n";
  for (const std::size_t i : order) std::cout << o.out << "/breakage_" << results[i].variant.tag() << ".in\n";
  for (const std::string &f : figures) std::cout << f << "\n";
}

// ---- synth ------------------------------------------------------------------------------------------

struct SynthOptions {
  std::string out;
  std::uint64_t seed = 1;
  std::string t10_norm = "e50b";
  double A = 63.4, b_prime = 0.033, gamma = 5.0, noise = 1.0;
  int per_class = 50, per_cell = 5, per_group = 50, max_impacts = 0;
};

void run_synth(const SynthOptions &o) {
  const Parameters p;  // limestone, docs/model.md §5.2
  const T10Normalisation norm = crush::tavares::parse_t10_normalisation(o.t10_norm);
  std::filesystem::create_directories(o.out);
  const std::string head = "# synthetic data drawn by crush-calibrate synth from the limestone parameters of docs/model.md §5.2"
                           " (e_inf 150 J/kg, d0 0.79e-3 m, phi 1.3, sigma2 0.09, emax_ratio 4), seed " + std::to_string(o.seed) + "\n";
  std::string s = head + "size_m,fracture_energy_J_per_kg\n";
  for (const StrengthRecord &r : synthetic_strength(p, {1e-3, 2e-3, 4e-3, 8e-3, 16e-3, 32e-3}, o.per_class, o.seed))
    s += g(r.size) + "," + g(r.energy) + "\n";
  write_text_atomically(o.out + "/strength.csv", s);
  std::string t = head + "# t10_norm " + o.t10_norm + ", A " + g(o.A) + " %, b' " + g(o.b_prime) + ", normal noise sd " + g(o.noise) + " %\n" +
                  "e_J_per_kg,t10_percent,size_m\n";
  for (const T10Record &r : synthetic_t10(p, norm, o.A, o.b_prime, {2e-3, 4e-3, 8e-3, 16e-3}, {300, 600, 1200, 2500, 5000, 10000},
                                          o.per_cell, o.noise, o.seed + 1))
    t += g(r.energy) + "," + format("%.4g", r.t10) + "," + g(r.size) + "\n";
  write_text_atomically(o.out + "/t10.csv", t);
  std::string r = head + "# gamma " + g(o.gamma) + ", impacts at 0.5 and 0.7 E50(d)" +
                  (o.max_impacts > 0 ? ", tests stopped after " + std::to_string(o.max_impacts) + " impacts (broken 0: still whole)" : "") +
                  "\nsize_m,impact_energy_J_per_kg,impacts_to_breakage" + (o.max_impacts > 0 ? ",broken" : "") + "\n";
  for (const RepeatedRecord &x : synthetic_repeated(p, o.gamma, {4e-3, 16e-3}, {0.5, 0.7}, o.per_group, o.seed + 2, o.max_impacts))
    r += g(x.size) + "," + g(x.energy) + "," + std::to_string(x.impacts) + (o.max_impacts > 0 ? (x.broken ? ",1" : ",0") : "") + "\n";
  write_text_atomically(o.out + "/repeated.csv", r);
  std::cout << o.out << "/strength.csv\n" << o.out << "/t10.csv\n" << o.out << "/repeated.csv\n";
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"crush-calibrate " + std::string(crush::version()) +
               ": fits the Tavares breakage model to laboratory data (docs/calibration.md)"};
  app.require_subcommand(1);

  auto lab = std::make_shared<LabOptions>();
  CLI::App *cmd = app.add_subcommand("lab", "fit strength, t10 and damage parameters to single-particle laboratory tests");
  cmd->add_option("--strength", lab->strength, "CSV size_m,fracture_energy_J_per_kg: one row per particle tested");
  cmd->add_option("--t10", lab->t10, "CSV e_J_per_kg,t10_percent[,size_m][,fracture_energy_J_per_kg]");
  cmd->add_option("--repeated", lab->repeated,
                  "CSV size_m,impact_energy_J_per_kg,impacts_to_breakage[,broken]: one row per particle (broken 0: still whole "
                  "after that many impacts)");
  cmd->add_option("--set", lab->set,
                  "KEY=VALUE: hold a strength parameter (e_inf, d0, phi, sigma2, emax_ratio) fixed in the strength fit, "
                  "and use it for the t10 and gamma fits without --strength; repeatable");
  cmd->add_option("--t10-size", lab->t10_size, "size (m) of t10 rows without size_m")->check(CLI::PositiveNumber);
  cmd->add_option("--bootstrap", lab->bootstrap,
                  "also a parametric bootstrap with N replicates: strength (percentile intervals, KS p) and gamma (with "
                  "the strength refitted in every replicate when --strength is given)")
      ->check(CLI::Range(10, 100000));
  cmd->add_option("--seed", lab->seed, "seed of the bootstrap draws")->capture_default_str();
  cmd->add_option("--out", lab->out, "folder for fit.json, breakage.in and the plots");
  cmd->add_option("--format", lab->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  cmd->add_flag("--no-plots", lab->no_plots, "write fit.json and breakage.in only");
  cmd->callback([lab] { run_lab(*lab); });

  auto demo = std::make_shared<DemOptions>();
  CLI::App *dc = app.add_subcommand("dem", "fit breakage parameters to impact tests by running the impact plate deck (docs/calibration.md)");
  dc->add_option("--experiments", demo->experiments, "CSV, one row per sieve of an experiment: " + dem::experiment_columns())
      ->required();
  dc->add_option("--out", demo->out, "folder for fit.json, breakage.in, the plots and the run cache (runs/)")->required();
  dc->add_option("--fit", demo->fit, "NAME=LOW:HIGH[:START]: fit NAME (e_inf, d0, phi, sigma2, emax_ratio, gamma, A, b_prime) "
                                     "within [LOW, HIGH]; repeatable");
  dc->add_option("--set", demo->set, "NAME=VALUE: hold a parameter at VALUE (default: the limestone values of docs/model.md); repeatable");
  dc->add_option("--t10-norm", demo->t10_norms, "t10 normalisations to compare (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"e50b", "fracture", "dimensional"}))
      ->capture_default_str();
  dc->add_option("--progeny", demo->progenies, "progeny families to compare (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"linear", "gaudin-schumann", "beta"}))
      ->capture_default_str();
  dc->add_option("--inherited", demo->inherited, "inherited contact energy choices to compare (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"discount", "count"}))
      ->capture_default_str();
  dc->add_option("--seeds", demo->seeds, "seeds 1..N per experiment and candidate")->check(CLI::Range(1, 400))->capture_default_str();
  dc->add_option("--budget", demo->budget, "most candidates per variant")->check(CLI::Range(1, 100000))->capture_default_str();
  dc->add_option("--design", demo->design,
                 "candidates of the first, space-filling stage besides the start, run side by side (-1: 4 per free parameter)")
      ->check(CLI::Range(-1, 100000))
      ->capture_default_str();
  dc->add_option("--jobs", demo->jobs, "runs at a time (0: one per core)")->check(CLI::Range(0, 1024))->capture_default_str();
  dc->add_option("--algorithm", demo->algorithm, "NLopt local derivative-free algorithm")->capture_default_str();
  dc->add_option("--xtol", demo->xtol, "stop when steps are below this fraction of every search interval")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  dc->add_option("--weight-largest", demo->weight_largest, "weight of the largest-fragment term (when measured)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dc->add_option("--weight-broken", demo->weight_broken, "weight of the fraction-broken term (when measured)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dc->add_option("--size", demo->size, "fragment size the sieves see: d_sieve or d_eq")
      ->check(CLI::IsMember({"d_sieve", "d_eq"}))
      ->capture_default_str();
  dc->add_option("--deck-var", demo->deck_vars, "NAME=VALUE: a further -var of the plate deck (e.g. min_size=3e-3); repeatable");
  dc->add_option("--liggghts", demo->liggghts, "the liggghts-crush executable (default: beside crush-calibrate)");
  dc->add_option("--deck", demo->deck, "the deck, relative to --root")->capture_default_str();
  dc->add_option("--root", demo->root,
                 "folder the deck runs in, with input/ (default: $CRUSH_ROOT, else the installed share/liggghts-crush, "
                 "else the source tree)");
  dc->add_option("--format", demo->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  dc->add_flag("--no-plots", demo->no_plots, "write fit.json and the breakage.in files only");
  dc->add_option("--write-simulated", demo->write_simulated,
                 "also write the best fit's simulated product as an experiments file (synthetic measurements; without --fit "
                 "the --set values are simulated once)");
  dc->callback([demo] { run_dem(*demo); });

  auto synth = std::make_shared<SynthOptions>();
  CLI::App *sc = app.add_subcommand("synth", "write synthetic laboratory data drawn from the limestone parameters (strength.csv, t10.csv, repeated.csv)");
  sc->add_option("--out", synth->out, "folder for the CSV files")->required();
  sc->add_option("--seed", synth->seed, "seed of the draws")->capture_default_str();
  sc->add_option("--t10-norm", synth->t10_norm, "normalisation of the t10 data")
      ->check(CLI::IsMember({"e50b", "fracture", "dimensional"}))
      ->capture_default_str();
  sc->add_option("--A", synth->A, "A of the t10 data (%)")->capture_default_str();
  sc->add_option("--b-prime", synth->b_prime, "b' of the t10 data")->capture_default_str();
  sc->add_option("--gamma", synth->gamma, "damage exponent of the repeated-impact data")->capture_default_str();
  sc->add_option("--noise", synth->noise, "standard deviation of the t10 noise (%)")->capture_default_str();
  sc->add_option("--per-class", synth->per_class, "particles per size class (strength)")->capture_default_str();
  sc->add_option("--per-cell", synth->per_cell, "particles per size and energy (t10)")->capture_default_str();
  sc->add_option("--per-group", synth->per_group, "particles per size and energy (repeated)")->capture_default_str();
  sc->add_option("--max-impacts", synth->max_impacts, "stop the repeated tests after this many impacts (0: never)")
      ->capture_default_str();
  sc->callback([synth] { run_synth(*synth); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e);
  } catch (const std::exception &e) {
    std::cerr << "crush-calibrate: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
