#include "calibration/validation.h"

#include "model/arguments.h"
#include "model/breakage_file.h"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crush::calibration::dem {

std::pair<tavares::Parameters, Variant> read_breakage_include(const std::string &path) {
  check_breakage_file(path);  // every line a breakage variable, or a refusal naming it
  std::pair<tavares::Parameters, Variant> result;
  tavares::Parameters &p = result.first;
  Variant &v = result.second;
  std::ifstream in(path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line.substr(0, line.find('#')));
    std::string command, name, style, value;
    if (!(words >> command >> name >> style >> value)) continue;
    try {
      if (name == "tav_sigma2") p.sigma2 = *args::parse_real(value);
      else if (name == "tav_Emax_ratio") p.emax_ratio = *args::parse_real(value);
      else if (name == "tav_E_inf") p.e_inf = *args::parse_real(value);
      else if (name == "tav_d0") p.d0 = *args::parse_real(value);
      else if (name == "tav_phi") p.phi = *args::parse_real(value);
      else if (name == "tav_gamma") p.gamma = *args::parse_real(value);
      else if (name == "tav_A") p.A = *args::parse_real(value);
      else if (name == "tav_b_prime") p.b_prime = *args::parse_real(value);
      else if (name == "t10_norm") v.t10_norm = tavares::parse_t10_normalisation(value);
      else if (name == "progeny") v.progeny = tavares::parse_progeny_family(value);
      else if (name == "inherited") v.inherited = tavares::parse_inherited_energy(value);
      else if (name == "beta_table") {
        std::ifstream table(value);
        std::stringstream text;
        text << table.rdbuf();
        p.beta_table = tavares::parse_beta_table(text.str(), value);
      }
    } catch (const std::invalid_argument &e) {
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  p.t10_norm = v.t10_norm;
  p.progeny = v.progeny;
  p.inherited = v.inherited;
  try {
    p.validate();
  } catch (const std::invalid_argument &e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return result;
}

namespace {

// One point from the runs' values of it.
PointCheck point(const std::string &experiment, const std::string &measure, double size_mm, const std::string &unit,
                 double measured, const std::vector<double> &values, double tolerance, double tolerance_abs) {
  PointCheck c;
  c.experiment = experiment;
  c.measure = measure;
  c.size_mm = size_mm;
  c.unit = unit;
  c.measured = measured;
  c.runs = static_cast<int>(values.size());
  for (const double x : values) c.predicted += x;
  c.predicted /= std::max<std::size_t>(values.size(), 1);  // summed first: equal runs give their value exactly
  // Values within rounding of each other (a sieve every piece passes gives 100 − 1e-14) are equal:
  // they tie with the measured value and do not scatter.
  const auto equal = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  double below = 0.0;
  for (const double x : values) {
    if (values.size() > 1 && !equal(x, c.predicted)) c.sd += (x - c.predicted) * (x - c.predicted) / (values.size() - 1);
    below += equal(x, measured) ? 0.5 : x < measured ? 1.0 : 0.0;
  }
  c.sd = std::sqrt(c.sd);
  c.error = equal(c.predicted, measured) ? 0.0 : c.predicted - measured;
  if (values.size() > 1) {
    const boost::math::students_t t(static_cast<double>(values.size() - 1));
    c.half_width = boost::math::quantile(t, 0.975) * c.sd / std::sqrt(static_cast<double>(values.size()));
  }
  c.percentile = values.empty() ? 0.0 : 100.0 * below / values.size();
  c.allowed = std::max(tolerance * std::abs(measured), unit == "%" ? tolerance_abs : 0.0);
  c.within = std::abs(c.error) <= c.allowed;
  return c;
}

}  // namespace

std::vector<PointCheck> check_points(const std::vector<Experiment> &experiments, const std::vector<std::vector<RunResult>> &runs,
                                     double tolerance, double tolerance_abs) {
  if (!(tolerance >= 0.0) || !(tolerance_abs >= 0.0)) throw std::invalid_argument("validation: tolerances must be >= 0");
  std::vector<PointCheck> points;
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const Experiment &x = experiments[e];
    const std::vector<RunResult> &r = runs.at(e);
    if (r.empty()) throw std::invalid_argument("validation: no runs of experiment " + x.name);
    const auto values = [&](auto of) {
      std::vector<double> v;
      for (const RunResult &run : r) v.push_back(of(run));
      return v;
    };
    const auto add = [&](const std::string &measure, double size, const std::string &unit, double measured, std::vector<double> v) {
      points.push_back(point(x.name, measure, size, unit, measured, v, tolerance, tolerance_abs));
    };
    for (std::size_t k = 0; k < x.sieves.size(); ++k)
      add("passing", x.sieves[k].size_mm, "%", x.sieves[k].passing, values([k](const RunResult &run) { return run.passing.at(k); }));
    if (x.above_percent)
      add("above", *x.above_mm, "%", *x.above_percent, values([](const RunResult &run) { return run.above_percent; }));
    if (x.eta) add("eta", 0.0, "%", 100.0 * *x.eta, values([](const RunResult &run) { return 100.0 * run.eta; }));
    if (x.fraction_broken)
      add("fraction_broken", 0.0, "%", 100.0 * *x.fraction_broken, values([](const RunResult &run) { return run.broken ? 100.0 : 0.0; }));
    if (x.largest_mm) add("largest", 0.0, "mm", *x.largest_mm, values([](const RunResult &run) { return run.largest_mm; }));
  }
  return points;
}

}  // namespace crush::calibration::dem
