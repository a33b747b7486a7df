// crush-calibrate lab: the strength distribution, t10 and damage fits to single-particle
// laboratory tests (docs/calibration.md), the report, fit.json, breakage.in and the figures.
#include "tools/calibrate/calibrate.h"

#include "calibration/calibration_dem.h"
#include "model/arguments.h"
#include "model/ledger.h"
#include "model/version.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

namespace crush::calibrate {
namespace {

using namespace crush::calibration;
using crush::tavares::Parameters;
using crush::tavares::T10Normalisation;

struct LabOptions {
  std::string strength, t10, repeated, out;
  std::vector<std::string> set;
  double t10_size = 0.0;
  int bootstrap = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> formats = {"png", "svg"};
  bool no_plots = false;
};

// What the fits add up to: fit.json, the report and the figures.
struct LabOutput {
  nlohmann::json json;
  std::ostringstream report;
  std::vector<Figure> figures;
};

// Points along a model curve in a figure (the data are drawn as they are).
constexpr int kCurvePoints = 200, kLawPoints = 100;

std::string t10_unit(T10Normalisation norm) {
  return norm == T10Normalisation::dimensional ? " kg/J" : "";
}

// --set KEY=VALUE: strength parameters held fixed in the strength fit, and used when not fitted.
Parameters parse_set(const std::vector<std::string> &set, StrengthFitOptions &fit_options) {
  Parameters given;
  const auto &names = strength_parameter_names();
  for (const std::string &kv : set) {
    const auto eq = kv.find('=');
    const std::string key = eq == std::string::npos ? kv : kv.substr(0, eq);
    const auto it = std::find(names.begin(), names.end(), key);
    if (eq == std::string::npos || it == names.end())
      throw InputError("--set " + kv +
                       ": allowed is KEY=VALUE with KEY one of e_inf, d0, phi, sigma2, emax_ratio");
    const std::optional<double> value = args::parse_real(kv.substr(eq + 1));
    if (!value) throw InputError("--set " + kv + ": '" + kv.substr(eq + 1) + "' is not a number");
    const int index = static_cast<int>(it - names.begin());
    fit_options.fixed[index] = *value;
    calibration::dem::set_parameter(given, key, *value);  // the same names as the DEM fit's
  }
  try {
    given.validate();
  } catch (const std::invalid_argument &e) {
    throw InputError(std::string("--set: ") + e.what());
  }
  return given;
}

// ---- strength
// ------------------------------------------------------------------------------------

nlohmann::json strength_report(const StrengthFit &fit, const std::string &path,
                               std::ostream &report) {
  const auto &names = strength_parameter_names();
  report << "Strength distribution (" << path << ": " << fit.n << " particles, "
         << fit.classes.size() << " size classes), maximum likelihood:\n";
  const char *units[] = {" J/kg", " m", "", "", ""};
  for (int i = 0; i < kStrengthParameters; ++i)
    report << "  " << names[i] << std::string(12 - names[i].size(), ' ')
           << estimate_text(fit.estimates[i], units[i]) << "\n";
  report << "  log-likelihood " << g(fit.log_likelihood) << ", AIC " << g(fit.aic) << " ("
         << fit.free_parameters << " free parameters)\n";
  report << "  Kolmogorov-Smirnov of the fitted P(E; d) per size class (p conservative: parameters "
            "fitted):\n";
  report << "    size        n    median    E50 model   D       p\n";
  nlohmann::json classes = nlohmann::json::array();
  for (const SizeClassFit &c : fit.classes) {
    char line[200];
    std::snprintf(line, sizeof line, "    %-10s %4d  %8.4g  %9.4g   %.3f  %.3g\n",
                  mm(c.size).c_str(), c.n, c.median_data, c.e50_model, c.ks.statistic,
                  c.ks.p_value);
    report << line;
    classes.push_back({{"size_m", c.size},
                       {"n", c.n},
                       {"median_J_per_kg", c.median_data},
                       {"e50_model_J_per_kg", c.e50_model},
                       {"emax_model_J_per_kg", c.emax_model},
                       {"ks_D", c.ks.statistic},
                       {"ks_p", c.ks.p_value}});
  }
  report << "    pooled     " << fit.pooled.n << "  D " << format("%.3f", fit.pooled.statistic)
         << "  p " << g(fit.pooled.p_value)
         << (fit.pooled.p_value < 0.01 ? "  -> the model does NOT describe these data (p < 0.01)\n"
                                       : "\n");
  for (const std::string &n : fit.notes) report << "  note: " << n << "\n";
  return classes;
}

nlohmann::json strength_bootstrap(const StrengthFit &fit, const std::vector<StrengthRecord> &data,
                                  const StrengthFitOptions &fit_options, const LabOptions &o,
                                  std::ostream &report) {
  if (o.bootstrap <= 0) return nullptr;
  const auto &names = strength_parameter_names();
  const StrengthBootstrap boot = bootstrap_strength(fit, data, fit_options, o.bootstrap, o.seed);
  report << "  parametric bootstrap, " << boot.replicates << " replicates (seed " << o.seed
         << "), 95 % percentile intervals:\n";
  nlohmann::json bp;
  for (int i = 0; i < kStrengthParameters; ++i) {
    const Estimate &e = boot.estimates[i];
    if (e.fixed) continue;
    report << "    " << names[i] << std::string(12 - names[i].size(), ' ') << "[" << g(e.low)
           << ", " << g(e.high) << "]\n";
    bp[names[i]] = {e.low, e.high};
  }
  report << "    pooled KS p (bootstrap, accounts for the fitted parameters) " << g(boot.ks_p)
         << (boot.ks_p < 0.01 ? "  -> the model does NOT describe these data" : "") << "\n";
  return {{"replicates", boot.replicates}, {"seed", o.seed}, {"ci95", bp}, {"ks_p", boot.ks_p}};
}

// Cumulative distribution per size class, data and model.
Figure strength_cdf_figure(const StrengthFit &fit) {
  std::string data, plot = "plot ";
  int block = 0;
  for (const SizeClassFit &c : fit.classes) {
    data += "# data " + mm(c.size) + ": energy_J_per_kg cumulative_fraction\n";
    for (std::size_t i = 0; i < c.energies.size(); ++i)
      data += g(c.energies[i]) + " " + g((i + 0.5) / c.energies.size()) + "\n";
    data += "\n\n# model " + mm(c.size) + "\n";
    const crush::tavares::StrengthDistribution s(fit.parameters, c.size);
    // From the 0.1 % quantile (or the weakest particle) to just below Emax, where P reaches 1.
    const double lo = std::min(c.energies.front(), s.quantile(1e-3)), hi = s.emax();
    for (int i = 0; i <= kCurvePoints; ++i) {
      const double e = lo * std::pow(hi / lo, static_cast<double>(i) / kCurvePoints) *
                       (i == kCurvePoints ? 0.999999 : 1.0);
      data += g(e) + " " + g(s.cdf(e)) + "\n";
    }
    data += "\n\n";
    plot += std::string(block ? ", " : "") + "'strength_cdf.dat' index " +
            std::to_string(2 * block) + " using 1:2 with points pt 7 ps 0.6 lc " +
            std::to_string(block + 1) + " title '" + mm(c.size) + " data', '' index " +
            std::to_string(2 * block + 1) + " using 1:2 with lines lw 2 lc " +
            std::to_string(block + 1) + " title 'model'";
    ++block;
  }
  return {
      "strength_cdf", data,
      "set title 'Fracture energy distribution per size class: data and fitted model' noenhanced\n"
      "set xlabel 'specific fracture energy (J/kg)'\nset ylabel 'cumulative fraction broken'\n"
      "set logscale x\nset grid\nset yrange [0:1]\nset key outside right\n" +
          plot + "\n"};
}

// E50 against size: the sample medians and the fitted size law, a little beyond the sizes tested.
Figure strength_e50_figure(const StrengthFit &fit) {
  std::string e50 = "# size_mm median_J_per_kg (data)\n";
  for (const SizeClassFit &c : fit.classes) e50 += g(c.size * 1e3) + " " + g(c.median_data) + "\n";
  e50 += "\n\n# size_mm E50_model_J_per_kg\n";
  const double d_lo = fit.classes.front().size * 0.7, d_hi = fit.classes.back().size * 1.4;
  for (int i = 0; i <= kLawPoints; ++i) {
    const double d = d_lo * std::pow(d_hi / d_lo, static_cast<double>(i) / kLawPoints);
    e50 += g(d * 1e3) + " " + g(crush::tavares::e50_of_size(fit.parameters, d)) + "\n";
  }
  return {
      "strength_e50", e50,
      "set title 'Median fracture energy against size: E50(d) = Einf [1 + (d0/d)^phi]' noenhanced\n"
      "set xlabel 'size (mm)'\nset ylabel 'E50 (J/kg)'\nset logscale x\nset grid\nset key top "
      "right\n"
      "plot 'strength_e50.dat' index 0 using 1:2 with points pt 7 ps 1.3 title 'sample medians', "
      "'' index 1 using 1:2 with lines lw 2 title 'fitted size law'\n"};
}

// The strength fit's report, JSON and figures; returns the fitted parameters.
Parameters strength_section(const LabOptions &o, const std::vector<StrengthRecord> &data,
                            const StrengthFitOptions &fit_options, LabOutput &out) {
  StrengthFit fit;
  try {
    fit = fit_strength(data, fit_options);
  } catch (const std::invalid_argument &e) {
    throw InputError(o.strength + ": " + e.what());
  }
  const nlohmann::json classes = strength_report(fit, o.strength, out.report);
  nlohmann::json params;
  for (int i = 0; i < kStrengthParameters; ++i)
    params[strength_parameter_names()[i]] = estimate_json(fit.estimates[i]);
  const nlohmann::json boot_json = strength_bootstrap(fit, data, fit_options, o, out.report);
  out.json["strength"] = {
      {"parameters", params},
      {"log_likelihood", fit.log_likelihood},
      {"aic", fit.aic},
      {"n", fit.n},
      {"free_parameters", fit.free_parameters},
      {"classes", classes},
      {"ks_pooled", {{"n", fit.pooled.n}, {"D", fit.pooled.statistic}, {"p", fit.pooled.p_value}}},
      {"bootstrap", boot_json},
      {"notes", fit.notes}};
  out.figures.push_back(strength_cdf_figure(fit));
  out.figures.push_back(strength_e50_figure(fit));
  return fit.parameters;
}

// ---- t10
// -----------------------------------------------------------------------------------------

// t10 against e for one normalisation: the data, the model at the data, and one model curve per
// size where the model is a curve in e (from 0.8 of the lowest to 1.25 of the highest energy).
Figure t10_figure(const T10Fit &fit, const std::vector<T10Record> &t10_data,
                  const Parameters &strength) {
  const T10Normalisation norm = fit.norm;
  std::string data = "# e_J_per_kg t10_percent (data)\n";
  for (const T10Record &r : t10_data) data += g(r.energy) + " " + g(r.t10) + "\n";
  data += "\n\n# e_J_per_kg t10_percent (model at the data)\n";
  for (std::size_t i = 0; i < t10_data.size(); ++i)
    data += g(t10_data[i].energy) + " " + g(fit.predicted[i]) + "\n";
  data += "\n\n";
  std::string plot = "plot 't10_" + crush::tavares::to_string(norm) +
                     ".dat' index 0 using 1:2 with points pt 7 ps 0.8 title 'data', "
                     "'' index 1 using 1:2 with points pt 2 ps 1.0 title 'model at the data'";
  std::set<double> size_set;
  for (const T10Record &r : t10_data)
    if (r.fracture_energy <= 0.0)
      size_set.insert(norm == T10Normalisation::dimensional ? 0.0 : r.size);
  double e_lo = t10_data[0].energy, e_hi = e_lo;
  for (const T10Record &r : t10_data)
    e_lo = std::min(e_lo, r.energy), e_hi = std::max(e_hi, r.energy);
  int block = 2;
  for (double size : size_set) {
    data += "# model curve " + (size > 0.0 ? mm(size) : std::string("(no size)")) + "\n";
    for (int i = 0; i <= kLawPoints; ++i) {
      const double e =
          0.8 * e_lo * std::pow(1.25 * e_hi / (0.8 * e_lo), static_cast<double>(i) / kLawPoints);
      data += g(e) + " " +
              g(t10_model(t10_terms(norm, strength, {e, 0.0, size, 0.0, 0}), fit.A.value,
                          fit.b_prime.value)) +
              "\n";
    }
    data += "\n\n";
    plot += ", '' index " + std::to_string(block++) + " using 1:2 with lines lw 2 title 'model" +
            (size > 0.0 ? " " + mm(size) : std::string()) + "'";
  }
  return {"t10_" + crush::tavares::to_string(norm), data,
          "set title 't10 against specific impact energy, t10_norm " +
              crush::tavares::to_string(norm) + ": A = " + g4(fit.A.value) + " %, b'' = " +
              g4(fit.b_prime.value) + t10_unit(norm) + ", R^2 = " + format("%.4f", fit.r2) +
              "' noenhanced\n"
              "set xlabel 'specific impact energy e (J/kg)'\nset ylabel 't10 (%)'\nset logscale "
              "x\nset grid\n"
              "set yrange [0:*]\nset key top left\n" +
              plot + "\n"};
}

nlohmann::json t10_json(const T10Fit &fit) {
  return {{"t10_norm", crush::tavares::to_string(fit.norm)},
          {"A_percent", estimate_json(fit.A)},
          {"b_prime", estimate_json(fit.b_prime)},
          {"b_prime_unit", fit.norm == T10Normalisation::dimensional ? "kg/J" : "1"},
          {"rss", fit.rss},
          {"r2", fit.r2},
          {"rmse_percent", fit.rmse},
          {"aic", fit.aic},
          {"n", fit.n},
          {"notes", fit.notes}};
}

// The normalisation that fits best (lowest AIC), and the runner-up "NAME (dAIC x)" when it is
// within 2 of the best (no clear difference).
struct T10Choice {
  std::optional<T10Fit> best;
  std::string runner_up;
};

T10Choice choose_t10(std::vector<T10Fit> all, std::ostream &report) {
  T10Choice choice;
  if (all.empty()) return choice;
  std::sort(all.begin(), all.end(), [](const T10Fit &a, const T10Fit &b) { return a.aic < b.aic; });
  choice.best = all[0];
  report << "  best: " << crush::tavares::to_string(all[0].norm) << " (lowest AIC";
  if (all.size() > 1) {
    const double delta = all[1].aic - all[0].aic;
    report << ", " << g(delta) << " below " << crush::tavares::to_string(all[1].norm)
           << (delta < 2.0 ? ": not a clear difference, |dAIC| < 2" : "");
    if (delta < 2.0)
      choice.runner_up = crush::tavares::to_string(all[1].norm) + " (dAIC " + g4(delta) + ")";
  }
  report << ")\n";
  return choice;
}

T10Choice t10_section(const LabOptions &o, const std::vector<T10Record> &t10_data,
                      const Parameters &strength, const std::string &strength_source,
                      LabOutput &out) {
  bool sizes = true, all_sizes = true;
  for (const T10Record &r : t10_data) sizes = sizes && (r.size > 0.0 || r.fracture_energy > 0.0);
  for (const T10Record &r : t10_data) all_sizes = all_sizes && r.size > 0.0;
  out.report << "\nt10 = A [1 - exp(-b' e / E^)] (" << o.t10 << ": " << t10_data.size()
             << " pairs), least squares;"
             << " strength: " << strength_source << ":\n";
  out.report << "  t10_norm     A (%)                                b'                            "
                "                 R^2     RMSE (%)  AIC\n";
  nlohmann::json fits = nlohmann::json::array();
  std::vector<T10Fit> all;
  for (const T10Normalisation norm :
       {T10Normalisation::e50b, T10Normalisation::fracture, T10Normalisation::dimensional}) {
    // e50b needs every row's size; fracture a size or a measured fracture energy on every row.
    if (norm != T10Normalisation::dimensional &&
        (norm == T10Normalisation::e50b ? !all_sizes : !sizes)) {
      out.report << "  " << crush::tavares::to_string(norm)
                 << ": not fitted, it needs size_m on every row (or --t10-size)\n";
      continue;
    }
    T10Fit fit;
    try {
      fit = fit_t10(t10_data, norm, strength);
    } catch (const std::invalid_argument &e) {
      throw InputError(o.t10 + ": " + e.what());
    }
    char line[400];
    std::snprintf(line, sizeof line, "  %-12s %-36s %-46s %.4f  %-8.3g  %.4g\n",
                  crush::tavares::to_string(norm).c_str(), estimate_text(fit.A).c_str(),
                  estimate_text(fit.b_prime, t10_unit(norm)).c_str(), fit.r2, fit.rmse, fit.aic);
    out.report << line;
    for (const std::string &n : fit.notes) out.report << "    note: " << n << "\n";
    fits.push_back(t10_json(fit));
    all.push_back(fit);
    out.figures.push_back(t10_figure(fit, t10_data, strength));
  }
  T10Choice choice = choose_t10(all, out.report);
  if (choice.best)
    out.json["t10"] = {{"fits", fits},
                       {"best", crush::tavares::to_string(choice.best->norm)},
                       {"strength_source", strength_source}};
  return choice;
}

// ---- damage
// --------------------------------------------------------------------------------------

nlohmann::json gamma_bootstrap(const RepeatedFit &fit, const std::vector<RepeatedRecord> &data,
                               const Parameters &strength,
                               const std::vector<StrengthRecord> &strength_data,
                               const StrengthFitOptions &fit_options, const LabOptions &o,
                               std::ostream &report) {
  if (o.bootstrap <= 0) return nullptr;
  const bool joint = !strength_data.empty();
  const Estimate b = bootstrap_gamma(fit, data, strength, joint ? &strength_data : nullptr,
                                     fit_options, o.bootstrap, o.seed);
  report << "  gamma       parametric bootstrap, " << o.bootstrap << " replicates (seed " << o.seed
         << "): 95 % [" << g(b.low) << ", " << g(b.high) << "]"
         << (joint ? ", the strength refitted in every replicate\n" : ", the strength held\n");
  return {{"replicates", o.bootstrap},
          {"seed", o.seed},
          {"ci95", {b.low, b.high}},
          {"strength_refitted", joint}};
}

// The groups' table in the report, their JSON, and the figure of the fraction broken by impact k.
nlohmann::json damage_groups(const RepeatedFit &fit, std::ostream &report, Figure &figure) {
  report << "    size        e (J/kg)   n     whole  mean impacts: data  model\n";
  nlohmann::json groups = nlohmann::json::array();
  std::string data, plot = "plot ";
  int block = 0;
  for (const RepeatedGroup &gr : fit.groups) {
    char line[200];
    std::snprintf(
        line, sizeof line, "    %-10s %9.4g  %4d  %5d  %18s  %6.3f%s\n", mm(gr.size).c_str(),
        gr.energy, gr.n, gr.survived,
        std::isfinite(gr.mean_observed) ? format("%.3f", gr.mean_observed).c_str() : "-",
        gr.mean_model,
        gr.censored_at ? ("   (of min(k, " + std::to_string(gr.censored_at) + "))").c_str() : "");
    report << line;
    groups.push_back(
        {{"size_m", gr.size},
         {"energy_J_per_kg", gr.energy},
         {"n", gr.n},
         {"whole_at_end", gr.survived},
         {"censored_at", gr.censored_at},
         {"mean_impacts_data",
          std::isfinite(gr.mean_observed) ? nlohmann::json(gr.mean_observed) : nullptr},
         {"mean_impacts_model", gr.mean_model}});
    data += "# " + mm(gr.size) + " e " + g(gr.energy) +
            " J/kg: impact fraction_broken_data fraction_broken_model\n";
    for (std::size_t k = 0; k < gr.observed_cumulative.size(); ++k)
      data += std::to_string(k + 1) + " " + g(gr.observed_cumulative[k]) + " " +
              g(gr.model_cumulative[k]) + "\n";
    data += "\n\n";
    const std::string label = mm(gr.size) + ", " + g4(gr.energy) + " J/kg";
    plot += std::string(block ? ", " : "") + "'damage_impacts.dat' index " + std::to_string(block) +
            " using 1:2 with points pt 7 lc " + std::to_string(block + 1) + " title '" + label +
            " data', '' index " + std::to_string(block) + " using 1:3 with steps lw 2 lc " +
            std::to_string(block + 1) + " title 'model'";
    ++block;
  }
  figure = {"damage_impacts", data,
            "set title 'Fraction broken by impact k at a fixed energy: data and model, gamma = " +
                g4(fit.gamma.value) +
                "' noenhanced\nset xlabel 'impact number k'\nset ylabel 'cumulative fraction "
                "broken'\nset grid\n"
                "set yrange [0:1.02]\nset key outside right\n" +
                plot + "\n"};
  return groups;
}

RepeatedFit damage_section(const LabOptions &o, const std::vector<RepeatedRecord> &data,
                           const Parameters &strength, const std::string &strength_source,
                           const std::vector<StrengthRecord> &strength_data,
                           const StrengthFitOptions &fit_options, LabOutput &out) {
  RepeatedFit fit;
  try {
    fit = fit_gamma(data, strength);
  } catch (const std::invalid_argument &e) {
    throw InputError(o.repeated + ": " + e.what());
  }
  std::ostream &report = out.report;
  report << "\nDamage exponent from impacts to breakage (" << o.repeated << ": " << fit.n
         << " particles), maximum likelihood;"
         << " strength: " << strength_source << ":\n";
  report << "  gamma       " << estimate_text(fit.gamma) << " (profile likelihood)\n";
  const nlohmann::json gamma_boot =
      gamma_bootstrap(fit, data, strength, strength_data, fit_options, o, report);
  report << "  log-likelihood " << g(fit.log_likelihood) << ", AIC " << g(fit.aic) << "; ";
  if (fit.chi2_dof > 0)
    report << "Pearson chi2 " << g(fit.chi2) << " on " << fit.chi2_dof << " dof, p "
           << g(fit.chi2_p)
           << (fit.chi2_p < 0.01 ? "  -> the model does NOT describe these data (p < 0.01)" : "")
           << "\n";
  else
    report << "no Pearson chi2: too few cells with an expected count >= 5 (test more particles)\n";
  Figure figure;
  const nlohmann::json groups = damage_groups(fit, report, figure);
  for (const std::string &n : fit.notes) report << "  note: " << n << "\n";
  out.figures.push_back(figure);
  out.json["damage"] = {
      {"gamma", estimate_json(fit.gamma)},
      {"log_likelihood", fit.log_likelihood},
      {"aic", fit.aic},
      {"n", fit.n},
      {"chi2", fit.chi2},
      {"chi2_dof", fit.chi2_dof},
      {"chi2_p", std::isfinite(fit.chi2_p) ? nlohmann::json(fit.chi2_p) : nullptr},
      {"groups", groups},
      {"strength_source", strength_source},
      {"bootstrap", gamma_boot},
      {"notes", fit.notes}};
  return fit;
}

// ---- breakage.in
// ---------------------------------------------------------------------------------

// The decks' variables (input/common/breakage.in), defaults where nothing was fitted.
std::string breakage_in(const LabOptions &o, const Parameters &strength, bool fitted_strength,
                        const T10Choice &t10, const std::optional<RepeatedFit> &damage) {
  const Parameters defaults;
  const auto origin = [&](bool fitted) {
    return fitted ? "" : "   # not fitted: limestone default";
  };
  std::string in =
      "# Breakage parameters written by crush-calibrate lab (docs/calibration.md) from\n";
  for (const std::string &f : {o.strength, o.t10, o.repeated})
    if (!f.empty()) in += "#   " + f + "\n";
  in +=
      "# For any deck: -var breakage_file THIS_FILE (read after input/common/breakage.in; "
      "docs/calibrating.md).\n";
  const auto var = [](const std::string &name, double value) {
    char line[120];
    std::snprintf(line, sizeof line, "variable %-15s equal %.8g", name.c_str(), value);
    return std::string(line);
  };
  const std::optional<T10Fit> &best = t10.best;
  in += var("tav_sigma2", strength.sigma2) + (fitted_strength ? "" : origin(false)) + "\n";
  in += var("tav_Emax_ratio", strength.emax_ratio) + (fitted_strength ? "" : origin(false)) + "\n";
  in += var("tav_E_inf", strength.e_inf) + (fitted_strength ? "   # J/kg" : origin(false)) + "\n";
  in += var("tav_d0", strength.d0) + (fitted_strength ? "   # m" : origin(false)) + "\n";
  in += var("tav_phi", strength.phi) + (fitted_strength ? "" : origin(false)) + "\n";
  in += var("tav_gamma", damage ? damage->gamma.value : defaults.gamma) +
        origin(damage.has_value()) + "\n";
  in += var("tav_A", best ? best->A.value : defaults.A) + (best ? "   # %" : origin(false)) + "\n";
  in += var("tav_b_prime", best ? best->b_prime.value : defaults.b_prime) +
        (best ? (best->norm == T10Normalisation::dimensional ? "   # kg/J" : "") : origin(false)) +
        "\n";
  if (best)
    in += "variable t10_norm        index " + crush::tavares::to_string(best->norm) +
          "   # the normalisation that fitted best (lowest AIC)\n" +
          (t10.runner_up.empty() ? std::string()
                                 : "# note: " + t10.runner_up +
                                       " fits about as well: the data do not tell them apart\n");
  return in;
}

void write_lab_outputs(const LabOptions &o, const LabOutput &out, const std::string &breakage) {
  if (o.out.empty()) return;
  std::filesystem::create_directories(o.out);
  write_text_atomically(o.out + "/fit.json", out.json.dump(2) + "\n");
  write_text_atomically(o.out + "/breakage.in", breakage);
  std::cout << "\n" << o.out << "/fit.json\n" << o.out << "/breakage.in\n";
  if (o.no_plots) return;
  for (const Figure &f : out.figures) {
    draw(o.out, f, o.formats);
    for (const std::string &fmt : o.formats)
      std::cout << o.out << "/" << f.name << "." << fmt << "\n";
  }
}

void run_lab(const LabOptions &o) {
  if (o.strength.empty() && o.t10.empty() && o.repeated.empty())
    throw InputError("lab: give at least one of --strength, --t10, --repeated");
  StrengthFitOptions fit_options;
  const Parameters given = parse_set(o.set, fit_options);
  // Read every input first: a bad file stops before any fit or output.
  std::vector<StrengthRecord> strength_data;
  std::vector<T10Record> t10_data;
  std::vector<RepeatedRecord> repeated_data;
  if (!o.strength.empty()) strength_data = read_strength(o.strength);
  if (!o.t10.empty()) t10_data = read_t10(o.t10, o.t10_size);
  if (!o.repeated.empty()) repeated_data = read_repeated(o.repeated);

  LabOutput out;
  const auto path_or_null = [](const std::string &path) {
    return path.empty() ? nullptr : nlohmann::json(path);
  };
  out.json["tool"] = std::string("crush-calibrate ") + crush::version() + " lab";
  out.json["inputs"] = {{"strength", path_or_null(o.strength)},
                        {"t10", path_or_null(o.t10)},
                        {"repeated", path_or_null(o.repeated)}};
  Parameters strength = given;
  std::string strength_source =
      o.set.empty() ? "limestone values of docs/model.md §5.2 (no --strength)"
                    : "--set values, the rest limestone values of docs/model.md §5.2";
  if (!strength_data.empty()) {
    strength = strength_section(o, strength_data, fit_options, out);
    strength_source = "fitted to " + o.strength;
  }
  out.json["strength_used"] = {{"source", strength_source}, {"e_inf", strength.e_inf},
                               {"d0", strength.d0},         {"phi", strength.phi},
                               {"sigma2", strength.sigma2}, {"emax_ratio", strength.emax_ratio}};
  T10Choice t10;
  if (!t10_data.empty()) t10 = t10_section(o, t10_data, strength, strength_source, out);
  std::optional<RepeatedFit> damage;
  if (!repeated_data.empty())
    damage = damage_section(o, repeated_data, strength, strength_source, strength_data, fit_options,
                            out);
  std::cout << out.report.str();
  write_lab_outputs(o, out, breakage_in(o, strength, !strength_data.empty(), t10, damage));
}

}  // namespace

void setup_lab(CLI::App &app) {
  auto lab = std::make_shared<LabOptions>();
  CLI::App *cmd = app.add_subcommand(
      "lab", "fit strength, t10 and damage parameters to single-particle laboratory tests");
  cmd->add_option("--strength", lab->strength,
                  "CSV size_m,fracture_energy_J_per_kg: one row per particle tested");
  cmd->add_option("--t10", lab->t10,
                  "CSV e_J_per_kg,t10_percent[,size_m][,fracture_energy_J_per_kg]");
  cmd->add_option("--repeated", lab->repeated,
                  "CSV size_m,impact_energy_J_per_kg,impacts_to_breakage[,broken]: one row per "
                  "particle (broken 0: still whole "
                  "after that many impacts)");
  cmd->add_option("--set", lab->set,
                  "KEY=VALUE: hold a strength parameter (e_inf, d0, phi, sigma2, emax_ratio) fixed "
                  "in the strength fit, "
                  "and use it for the t10 and gamma fits without --strength; repeatable");
  cmd->add_option("--t10-size", lab->t10_size, "size (m) of t10 rows without size_m")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--bootstrap", lab->bootstrap,
                  "also a parametric bootstrap with N replicates: strength (percentile intervals, "
                  "KS p) and gamma (with "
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
}

}  // namespace crush::calibrate
