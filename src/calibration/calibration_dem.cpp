#include "calibration/calibration_dem.h"

#include "model/arguments.h"
#include "model/csv.h"
#include "model/progeny.h"
#include "model/text.h"

#include <Eigen/Dense>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace crush::calibration::dem {
namespace {

using tavares::Parameters;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEtaBinMm = 1.0;  // the bins of η, as crush-post product's default (docs/model.md §7.4)

std::string number(double value) { return number_text(value, 6); }

// A numeric column: how its values are checked and described.
struct NumberColumn {
  std::string name;
  std::string allowed;
  bool (*accepts)(double);
};

const std::vector<NumberColumn> &number_columns() {
  static const std::vector<NumberColumn> columns = {
      {"mass_kg", "a mass in kg in (0, 100] (e.g. 0.009 for 9 g)", [](double v) { return v > 0.0 && v <= 100.0; }},
      {"size_m", "a volume-equivalent diameter in metres in (0, 1] (e.g. 0.0185 for 18.5 mm)",
       [](double v) { return v > 0.0 && v <= 1.0; }},
      {"speed_m_per_s", "an impact speed in m/s in (0, 300]", [](double v) { return v > 0.0 && v <= 300.0; }},
      {"rpm", "a rotor speed in rev/min in (0, 5000]", [](double v) { return v > 0.0 && v <= 5000.0; }},
      {"sieve_mm", "a sieve aperture in mm in (0, 1000]", [](double v) { return v > 0.0 && v <= 1000.0; }},
      {"passing_percent", "a cumulative mass % passing in [0, 100]", [](double v) { return v >= 0.0 && v <= 100.0; }},
      {"weight", "a weight >= 0 of the sieve's squared residual", [](double v) { return v >= 0.0 && v < 1e12; }},
      {"largest_mm", "the largest fragment's sieve size in mm, > 0", [](double v) { return v > 0.0 && v <= 1000.0; }},
      {"fraction_broken", "the fraction of particles that broke, in [0, 1]", [](double v) { return v >= 0.0 && v <= 1.0; }},
      {"above_mm", "a size in mm in (0, 1000] above which above_percent of the mass lies",
       [](double v) { return v > 0.0 && v <= 1000.0; }},
      {"above_percent", "the mass % of the product above above_mm, in [0, 100]", [](double v) { return v >= 0.0 && v <= 100.0; }},
      {"eta", "the maximum continuous crushing degree, in [0, 1]", [](double v) { return v >= 0.0 && v <= 1.0; }},
      {"experiment_weight", "a weight > 0 of all the experiment's terms", [](double v) { return v > 0.0 && v < 1e12; }},
  };
  return columns;
}

const std::vector<std::string> &required_columns() {
  static const std::vector<std::string> names = {"experiment", "shape", "sieve_mm", "passing_percent"};
  return names;
}

// The fields that belong to an experiment, not to one of its sieves: the same on all its rows.
const std::vector<std::string> &experiment_fields() {
  static const std::vector<std::string> names = {"scene", "shape", "speed_m_per_s", "rpm", "mass_kg", "size_m", "largest_mm",
                                                 "fraction_broken", "above_mm", "above_percent", "eta", "experiment_weight"};
  return names;
}

struct RowReader {
  const std::string &path;
  int line;
  std::string where() const { return csv::where(path, line); }
  [[noreturn]] void fail(const std::string &field, const std::string &message) const {
    throw std::invalid_argument(where() + "field " + field + ": " + message);
  }
  double number(const NumberColumn &c, const std::string &text) const {
    return csv::number_field(where(), c.name, text, c.allowed, c.accepts);
  }
};

// Shape field: "1".."7" or a file ending in .stl that can be opened.
void read_shape(const RowReader &r, const std::string &text, Experiment &e) {
  const std::string allowed = "allowed is a particle 1..7 of docs/model.md §4 or an STL file (*.stl)";
  if (text.size() == 1 && text[0] >= '1' && text[0] <= '7') {
    e.shape = text[0] - '0';
    return;
  }
  const bool stl = text.size() > 4 && (text.substr(text.size() - 4) == ".stl" || text.substr(text.size() - 4) == ".STL");
  if (!stl) r.fail("shape", "'" + text + "' is not allowed; " + allowed);
  if (!std::ifstream(text)) r.fail("shape", "cannot read the STL file '" + text + "'");
  e.shape = 0;
  e.stl = text;
}

// Numbers that fit their columns' ranges but not the test: the likely unit slip named.
void check_plausible(const std::string &path, const Experiment &e) {
  const std::string at = path + ":" + std::to_string(e.line) + ": experiment " + e.name + ": ";
  const double mass = e.mass_kg > 0.0 ? e.mass_kg : e.shape > 0 ? shape_mass(e.shape) : 0.0;
  const double size_mm = 1e3 * std::cbrt(6.0 * mass / (M_PI * kLimestoneDensity));
  if (size_mm > 100.0)
    throw std::invalid_argument(at + "field mass_kg: " + number(mass) + " kg is a limestone particle of " + number(size_mm) +
                                " mm (volume-equivalent), too large for the " + (e.scene == Scene::rotary ? std::string("rotary impact") : std::string("impact plate")) + " deck; likely a mass in g given "
                                "as kg; allowed is the particle's mass in kg (e.g. 0.009 for 9 g)");
  double largest_sieve = 0.0;
  for (const Sieve &s : e.sieves) largest_sieve = std::max(largest_sieve, s.size_mm);
  if (largest_sieve < 0.1)
    throw std::invalid_argument(at + "field sieve_mm: every sieve is below 0.1 mm (the largest " + number(largest_sieve) +
                                " mm) for a particle of " + number(size_mm) + " mm; likely sieves in metres; allowed is "
                                "the apertures in mm (e.g. 0.85, 2.36, 4.75)");
  if (e.largest_mm && *e.largest_mm > 1.5 * size_mm)
    throw std::invalid_argument(at + "field largest_mm: " + number(*e.largest_mm) + " mm is above the particle's own size " +
                                number(size_mm) + " mm (volume-equivalent); the largest fragment cannot outgrow its "
                                "particle, so it is likely in another unit");
}

}  // namespace

double shape_mass(int shape) {
  static const double masses[] = {0.0088, 0.0069, 0.0055, 0.0162, 0.0090, 0.0077, 0.0076};
  if (shape < 1 || shape > 7) throw std::invalid_argument("shape " + std::to_string(shape) + ": allowed is 1..7");
  return masses[shape - 1];
}

std::string to_string(Scene scene) { return scene == Scene::rotary ? "rotary" : "plate"; }

const std::string &experiment_columns() {
  static const std::string text =
      "experiment,shape,sieve_mm,passing_percent (required), scene (plate or rotary, default plate), speed_m_per_s "
      "(plate rows) or rpm (rotary rows), mass_kg or size_m, weight, largest_mm, fraction_broken, above_mm and "
      "above_percent, eta, experiment_weight (optional)";
  return text;
}

namespace {

// The known columns of an experiments file: the required ones, then the further number columns.
const csv::Columns &experiment_file_columns() {
  static const csv::Columns columns = [] {
    csv::Columns c{"experiments", experiment_columns(), {}, {}};
    for (const std::string &name : required_columns()) {
      c.names.push_back({name});
      c.required.push_back(true);
    }
    c.names.push_back({"scene"});
    c.required.push_back(false);
    for (const NumberColumn &n : number_columns())
      if (std::find(required_columns().begin(), required_columns().end(), n.name) == required_columns().end()) {
        c.names.push_back({n.name});
        c.required.push_back(false);
      }
    return c;
  }();
  return columns;
}

const NumberColumn &number_column(const std::string &name) {
  return *std::find_if(number_columns().begin(), number_columns().end(), [&](const NumberColumn &c) { return c.name == name; });
}

// Reads an experiments file row by row into experiments grouped by name.
class ExperimentsReader {
 public:
  explicit ExperimentsReader(const std::string &path) : path_(path) {}

  void header(const csv::Record &record) {
    const std::vector<int> index = csv::header_index(experiment_file_columns(), record, path_);
    for (const int c : index) header_.push_back(experiment_file_columns().names[c][0]);
    if (std::find(header_.begin(), header_.end(), "mass_kg") != header_.end() &&
        std::find(header_.begin(), header_.end(), "size_m") != header_.end())
      throw std::invalid_argument(csv::where(path_, record.line) + "give mass_kg or size_m, not both");
  }

  void row(const csv::Record &record) {
    const RowReader r{path_, record.line};
    if (record.fields.size() != header_.size())
      throw std::invalid_argument(r.where() + std::to_string(record.fields.size()) + " fields, the header has " +
                                  std::to_string(header_.size()));
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < record.fields.size(); ++i) row[header_[i]] = record.fields[i];
    const std::string &name = row["experiment"];
    if (name.empty()) r.fail("experiment", "empty; allowed is a name for the experiment (its rows share it)");
    auto [it, added] = index_.try_emplace(name, experiments_.size());
    if (added) {
      Experiment e;
      e.name = name;
      e.line = record.line;
      experiments_.push_back(e);
    }
    check_same_per_experiment(r, it->second, row);
    Experiment &e = experiments_[it->second];
    if (added) {
      read_scene(r, row, e);
      read_shape(r, row["shape"], e);
    }
    read_numbers(r, row, e);
  }

  std::vector<Experiment> finish() {
    if (experiments_.empty()) throw std::invalid_argument(path_ + ": no data rows after the header");
    for (Experiment &e : experiments_) check_experiment(e);
    return std::move(experiments_);
  }

 private:
  // Fields of the experiment: the same text on every row of it (optional ones may be left empty on
  // all but one row; an experiment whose first row has no scene is a plate experiment).
  void check_same_per_experiment(const RowReader &r, std::size_t experiment, const std::map<std::string, std::string> &row) {
    for (const std::string &key : experiment_fields()) {
      if (!row.count(key)) continue;
      const auto seen = first_.find({experiment, key});
      const bool first_scene = key == "scene" && seen == first_.end() && row.at(key).empty();
      const std::string &text = first_scene ? plate_word() : row.at(key);
      if (seen == first_.end()) {
        if (!text.empty() || key == "shape") first_[{experiment, key}] = {text, r.line};
      } else if (!text.empty() && text != seen->second.first) {
        r.fail(key, "'" + text + "' differs from '" + seen->second.first + "' on line " + std::to_string(seen->second.second) +
                        " of experiment " + row.at("experiment") + "; allowed is one value per experiment");
      }
    }
  }

  static const std::string &plate_word() {
    static const std::string word = "plate";
    return word;
  }

  // The scene (empty: plate) and its speed: speed_m_per_s for the plate, rpm for the rotary tester.
  static void read_scene(const RowReader &r, std::map<std::string, std::string> &row, Experiment &e) {
    const std::string scene = row.count("scene") ? row["scene"] : "";
    if (scene == "rotary") e.scene = Scene::rotary;
    else if (scene.empty() || scene == "plate") e.scene = Scene::plate;
    else r.fail("scene", "'" + scene + "' is not allowed; allowed are plate (the impact plate, the default) and rotary (the rotary impact tester)");
    const std::string own = e.scene == Scene::plate ? "speed_m_per_s" : "rpm";
    const std::string other = e.scene == Scene::plate ? "rpm" : "speed_m_per_s";
    const auto given = [&](const std::string &key) { return row.count(key) && !row[key].empty(); };
    if (given(other))
      r.fail(other, "'" + row[other] + "' given for a " + to_string(e.scene) + " experiment; allowed is " + own + " for " +
                        to_string(e.scene) + " rows and " + other + " for " +
                        (e.scene == Scene::plate ? "rotary" : "plate") + " rows (leave it empty)");
    if (!given(own))
      r.fail(own, "missing for the " + to_string(e.scene) + " experiment " + e.name + "; allowed is " +
                      number_column(own).allowed + " on its first row");
    if (e.scene == Scene::plate) e.speed = r.number(number_column(own), row[own]);
    else e.rpm = r.number(number_column(own), row[own]);
  }

  void read_numbers(const RowReader &r, std::map<std::string, std::string> &row, Experiment &e) const {
    const auto given = [&](const std::string &key) { return row.count(key) && !row[key].empty(); };
    const auto number = [&](const std::string &key) { return r.number(number_column(key), row[key]); };
    if (given("mass_kg")) e.mass_kg = number("mass_kg");
    if (given("size_m")) {
      const double d = number("size_m");
      e.mass_kg = kLimestoneDensity * M_PI * d * d * d / 6.0;
    }
    if (given("largest_mm")) e.largest_mm = number("largest_mm");
    if (given("fraction_broken")) e.fraction_broken = number("fraction_broken");
    if (given("above_mm")) e.above_mm = number("above_mm");
    if (given("above_percent")) e.above_percent = number("above_percent");
    if (given("eta")) e.eta = number("eta");
    if (given("experiment_weight")) e.weight = number("experiment_weight");
    Sieve s;
    s.size_mm = number("sieve_mm");
    s.passing = number("passing_percent");
    if (given("weight")) s.weight = number("weight");
    s.line = r.line;
    for (const Sieve &other : e.sieves)
      if (other.size_mm == s.size_mm)
        r.fail("sieve_mm", row["sieve_mm"] + " mm is given twice for experiment " + e.name + " (also line " +
                               std::to_string(other.line) + "); allowed is one row per sieve");
    e.sieves.push_back(s);
  }

  void check_experiment(Experiment &e) const {
    check_sieve_order(e);
    if (e.above_mm.has_value() != e.above_percent.has_value())
      throw std::invalid_argument(csv::where(path_, e.line) + "field " + (e.above_mm ? "above_percent" : "above_mm") +
                                  ": missing for experiment " + e.name + ", which gives " +
                                  (e.above_mm ? "above_mm" : "above_percent") +
                                  "; allowed is both (the mass % above a size) or neither");
    std::sort(e.sieves.begin(), e.sieves.end(), [](const Sieve &a, const Sieve &b) { return a.size_mm < b.size_mm; });
    for (std::size_t i = 1; i < e.sieves.size(); ++i)
      if (e.sieves[i].passing < e.sieves[i - 1].passing)
        throw std::invalid_argument(csv::where(path_, e.sieves[i].line) + "field passing_percent: " + number(e.sieves[i].passing) +
                                    " at sieve " + number(e.sieves[i].size_mm) + " mm is below " + number(e.sieves[i - 1].passing) +
                                    " at sieve " + number(e.sieves[i - 1].size_mm) + " mm (line " +
                                    std::to_string(e.sieves[i - 1].line) +
                                    "); allowed is a cumulative % passing that does not fall as the sieve grows");
    if (e.shape == 0 && e.mass_kg == 0.0)
      throw std::invalid_argument(csv::where(path_, e.line) + "field mass_kg: missing for the STL particle of experiment " + e.name +
                                  "; allowed is a mass_kg or size_m column with a value on one of its rows");
    check_plausible(path_, e);
  }

  // The sieves in the file's order: all increasing or all decreasing (a sieve table read from
  // either end); a row out of that order is named.
  void check_sieve_order(const Experiment &e) const {
    if (e.sieves.size() < 3) return;
    const bool up = e.sieves[1].size_mm > e.sieves[0].size_mm;
    for (std::size_t i = 2; i < e.sieves.size(); ++i)
      if ((e.sieves[i].size_mm > e.sieves[i - 1].size_mm) != up)
        throw std::invalid_argument(csv::where(path_, e.sieves[i].line) + "field sieve_mm: " + number(e.sieves[i].size_mm) +
                                    " mm after " + number(e.sieves[i - 1].size_mm) + " mm (line " +
                                    std::to_string(e.sieves[i - 1].line) + ") breaks the " +
                                    (up ? "increasing" : "decreasing") + " order of experiment " + e.name +
                                    "'s sieves; allowed is its sieves sorted, increasing or decreasing");
  }

  const std::string &path_;
  std::vector<std::string> header_;
  std::vector<Experiment> experiments_;
  std::map<std::string, std::size_t> index_;
  // Per experiment and per-experiment field: the text first given, and its line.
  std::map<std::pair<std::size_t, std::string>, std::pair<std::string, int>> first_;
};

}  // namespace

std::vector<Experiment> read_experiments(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the experiments file");
  const std::vector<csv::Record> records = csv::read_records(in);
  if (records.empty()) throw std::invalid_argument(path + ": no header line; experiments files have the columns " + experiment_columns());
  ExperimentsReader reader(path);
  reader.header(records.front());
  for (std::size_t i = 1; i < records.size(); ++i) reader.row(records[i]);
  return reader.finish();
}

// ---- parameters ------------------------------------------------------------------------------------

const std::vector<std::string> &parameter_names() {
  static const std::vector<std::string> names = {"e_inf", "d0", "phi", "sigma2", "emax_ratio", "gamma", "A", "b_prime"};
  return names;
}

namespace {

// beta_alpha_N / beta_beta_N: α or β of the row n = N of the beta table (nullptr for other names).
double *beta_field(Parameters &p, const std::string &name) {
  static const std::regex pattern("beta_(alpha|beta)_([0-9.eE+]+)");
  std::smatch m;
  if (!std::regex_match(name, m, pattern)) return nullptr;
  const std::optional<double> n = args::parse_real(m.str(2));
  std::string rows;
  for (tavares::BetaRow &row : p.beta_table) {
    if (n && row.n == *n) return m.str(1) == "alpha" ? &row.alpha : &row.beta;
    rows += (rows.empty() ? "" : ", ") + number(row.n);
  }
  throw std::invalid_argument("parameter '" + name + "': " +
                              (rows.empty() ? std::string("no beta table; give --beta-table FILE (rows 'n alpha beta', docs/model.md §3.5)")
                                            : "the beta table has no row n = " + m.str(2) + "; allowed are its rows n = " + rows));
}

double *parameter_field(Parameters &p, const std::string &name) {
  if (double *beta = beta_field(p, name)) return beta;
  if (name == "e_inf") return &p.e_inf;
  if (name == "d0") return &p.d0;
  if (name == "phi") return &p.phi;
  if (name == "sigma2") return &p.sigma2;
  if (name == "emax_ratio") return &p.emax_ratio;
  if (name == "gamma") return &p.gamma;
  if (name == "A") return &p.A;
  if (name == "b_prime") return &p.b_prime;
  std::string allowed;
  for (const std::string &n : parameter_names()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown parameter '" + name + "'; allowed are " + allowed +
                              ", beta_alpha_N, beta_beta_N (alpha, beta of the row n = N of --beta-table)");
}
}  // namespace

double parameter_value(const Parameters &p, const std::string &name) {
  Parameters copy = p;
  return *parameter_field(copy, name);
}

void set_parameter(Parameters &p, const std::string &name, double value) { *parameter_field(p, name) = value; }

double FreeParameter::to_value(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  return log_scale ? std::exp(std::log(low) + u * (std::log(high) - std::log(low))) : low + u * (high - low);
}

double FreeParameter::to_unit(double value) const {
  const double u = log_scale ? (std::log(value) - std::log(low)) / (std::log(high) - std::log(low)) : (value - low) / (high - low);
  return std::clamp(u, 0.0, 1.0);
}

namespace {

// t10 values at which a beta table's curve must hold (t_n not increasing with n): the range the
// breakage events give, from a chip to a shattered body.
constexpr double kBetaCheckT10[] = {0.5, 1, 2, 5, 10, 20, 30, 50, 70, 90, 100};

// Throws std::invalid_argument from the progeny curve when the beta table gives t_n increasing
// with n at one of those t10.
void check_beta_curves(const std::vector<tavares::BetaRow> &table) {
  for (const double t10 : kBetaCheckT10) static_cast<void>(tavares::ProgenyCurve(tavares::ProgenyFamily::beta, t10, table));
}

}  // namespace

FreeParameter parse_free_parameter(const std::string &text) { return parse_free_parameter(text, Parameters{}); }

FreeParameter parse_free_parameter(const std::string &text, const Parameters &base) {
  const std::string allowed = "allowed is NAME=LOW:HIGH or NAME=LOW:HIGH:START with LOW < HIGH";
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--fit " + text + ": " + allowed);
  FreeParameter f;
  f.name = text.substr(0, eq);
  Parameters probe = base;
  try {
    parameter_value(probe, f.name);
  } catch (const std::invalid_argument &e) {
    throw std::invalid_argument("--fit " + text + ": " + e.what());
  }
  std::vector<double> values;
  std::stringstream in(text.substr(eq + 1));
  std::string part;
  while (std::getline(in, part, ':')) {
    const std::optional<double> v = args::parse_real(part);
    if (!v) throw std::invalid_argument("--fit " + text + ": '" + part + "' is not a number; " + allowed);
    values.push_back(*v);
  }
  if (values.size() < 2 || values.size() > 3 || !(values[0] < values[1])) throw std::invalid_argument("--fit " + text + ": " + allowed);
  f.low = values[0];
  f.high = values[1];
  // Both ends must be values the model accepts (a beta table's: α, β > 0 and, at every t10 of
  // kBetaCheckT10, t_n not increasing with n).
  const bool beta = f.name.rfind("beta_", 0) == 0;
  for (const double v : {f.low, f.high}) {
    Parameters p = base;
    set_parameter(p, f.name, v);
    try {
      p.validate();
      if (beta) {
        tavares::validate_beta_table(p.beta_table);
        check_beta_curves(p.beta_table);
      }
    } catch (const std::invalid_argument &e) {
      throw std::invalid_argument("--fit " + text + ": the interval's end " + number(v) + " is refused: " + e.what());
    }
  }
  if (values.size() == 3) {
    if (values[2] < f.low || values[2] > f.high)
      throw std::invalid_argument("--fit " + text + ": START " + number(values[2]) + " is not allowed; allowed is LOW <= START <= HIGH");
    f.start = values[2];
  }
  f.log_scale = f.low > 0.0 && f.high / f.low >= 4.0;
  return f;
}

std::string beta_table_text(const std::vector<tavares::BetaRow> &table) {
  std::string text = "# n alpha beta: t_n = 100 I_{t10/100}(alpha, beta) (docs/model.md §3.5)\n";
  for (const tavares::BetaRow &row : table) {
    char line[120];
    std::snprintf(line, sizeof line, "%.10g %.10g %.10g\n", row.n, row.alpha, row.beta);
    text += line;
  }
  return text;
}

std::string to_string(tavares::InheritedEnergy inherited) {
  return inherited == tavares::InheritedEnergy::count ? "count" : "discount";
}

std::string Variant::label() const {
  return "t10_norm " + tavares::to_string(t10_norm) + ", progeny " + tavares::to_string(progeny) + ", inherited " +
         dem::to_string(inherited);
}

std::string Variant::tag() const {
  return tavares::to_string(t10_norm) + "-" + tavares::to_string(progeny) + "-" + dem::to_string(inherited);
}

std::vector<Variant> variants(const std::vector<std::string> &t10_norms, const std::vector<std::string> &progenies,
                              const std::vector<std::string> &inherited) {
  if (t10_norms.empty() || progenies.empty() || inherited.empty())
    throw std::invalid_argument("variants: every discrete choice needs at least one value");
  std::vector<Variant> all;
  for (const std::string &n : t10_norms)
    for (const std::string &p : progenies)
      for (const std::string &i : inherited) {
        Variant v;
        v.t10_norm = tavares::parse_t10_normalisation(n);
        v.progeny = tavares::parse_progeny_family(p);
        v.inherited = tavares::parse_inherited_energy(i);
        if (std::none_of(all.begin(), all.end(), [&](const Variant &o) { return o.tag() == v.tag(); })) all.push_back(v);
      }
  return all;
}

std::string breakage_include(const Parameters &p, const Variant &variant, const std::vector<std::string> &header,
                             const std::string &beta_table) {
  std::string text;
  for (const std::string &h : header) text += "# " + h + "\n";
  const auto var = [](const std::string &name, double value, const std::string &comment) {
    char line[160];
    std::snprintf(line, sizeof line, "variable %-15s equal %.10g%s\n", name.c_str(), value, comment.c_str());
    return std::string(line);
  };
  text += var("tav_sigma2", p.sigma2, "");
  text += var("tav_Emax_ratio", p.emax_ratio, "");
  text += var("tav_E_inf", p.e_inf, "   # J/kg");
  text += var("tav_d0", p.d0, "   # m");
  text += var("tav_phi", p.phi, "");
  text += var("tav_gamma", p.gamma, "");
  text += var("tav_A", p.A, "   # %");
  text += var("tav_b_prime", p.b_prime, variant.t10_norm == tavares::T10Normalisation::dimensional ? "   # kg/J" : "");
  text += "variable t10_norm        index " + tavares::to_string(variant.t10_norm) + "\n";
  text += "variable progeny         index " + tavares::to_string(variant.progeny) + "\n";
  text += "variable inherited       index " + dem::to_string(variant.inherited) + "\n";
  if (variant.progeny == tavares::ProgenyFamily::beta) {
    if (beta_table.empty()) throw std::logic_error("breakage_include: progeny beta needs the beta table's file");
    text += "variable beta_table      index " + beta_table + "\n";
  }
  return text;
}

// ---- runs and the objective -------------------------------------------------------------------------

RunResult run_result(const Ledger &ledger, const std::vector<Sieve> &sieves, SizeDefinition size) {
  const std::vector<Piece> pieces = ledger_pieces(ledger, size);
  double total = 0.0;
  for (const Piece &p : pieces) total += p.mass_kg;
  RunResult r;
  for (const Sieve &s : sieves) r.passing.push_back(percent_passing(pieces, s.size_mm, total));
  for (const Piece &p : pieces)
    if (!p.fines) r.largest_mm = std::max(r.largest_mm, p.size_mm);
  r.broken = ledger.rows.size() > 1 ||
             std::any_of(ledger.rows.begin(), ledger.rows.end(), [](const LedgerRow &row) { return row.kind == LedgerKind::fines; });
  std::vector<double> bin_mass;
  for (const SizeBin &b : size_bins(pieces, kEtaBinMm, total)) bin_mass.push_back(b.mass_kg);
  r.eta = total > 0.0 ? max_continuous_run(bin_mass).mass_kg / total : 0.0;
  return r;
}

RunResult run_result(const Ledger &ledger, const Experiment &experiment, SizeDefinition size) {
  RunResult r = run_result(ledger, experiment.sieves, size);
  if (experiment.above_mm) {
    const std::vector<Piece> pieces = ledger_pieces(ledger, size);
    double total = 0.0;
    for (const Piece &p : pieces) total += p.mass_kg;
    r.above_percent = std::max(0.0, 100.0 - percent_passing(pieces, *experiment.above_mm, total));
  }
  return r;
}

Simulated mean_of_runs(const std::vector<RunResult> &runs) {
  Simulated s;
  s.runs = static_cast<int>(runs.size());
  if (runs.empty()) return s;
  const std::size_t n = runs[0].passing.size();
  s.passing.assign(n, 0.0);
  s.passing_sd.assign(n, 0.0);
  for (const RunResult &r : runs) {
    for (std::size_t i = 0; i < n; ++i) s.passing[i] += r.passing.at(i) / runs.size();
    s.largest_mm += r.largest_mm / runs.size();
    s.fraction_broken += (r.broken ? 1.0 : 0.0) / runs.size();
    s.above_percent += r.above_percent / runs.size();
    s.eta += r.eta / runs.size();
  }
  if (runs.size() > 1)
    for (const RunResult &r : runs)
      for (std::size_t i = 0; i < n; ++i) s.passing_sd[i] += std::pow(r.passing[i] - s.passing[i], 2) / (runs.size() - 1);
  for (double &v : s.passing_sd) v = std::sqrt(v);
  return s;
}

Residuals residuals(const std::vector<Experiment> &experiments, const std::vector<Simulated> &simulated,
                    const ObjectiveWeights &weights) {
  Residuals r;
  double sum = 0.0, weight = 0.0;
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const Experiment &x = experiments[e];
    const Simulated &s = simulated.at(e);
    // One term: residual d with weight w, times the experiment's weight.
    const auto term = [&](double d, double w) {
      sum += x.weight * w * d * d;
      weight += x.weight * w;
      return d;
    };
    std::vector<double> per_sieve;
    for (std::size_t i = 0; i < x.sieves.size(); ++i) per_sieve.push_back(term(s.passing.at(i) - x.sieves[i].passing, x.sieves[i].weight));
    r.sieve.push_back(per_sieve);
    r.largest.push_back(kNaN);
    r.broken.push_back(kNaN);
    r.above.push_back(kNaN);
    r.eta.push_back(kNaN);
    if (x.largest_mm && weights.largest > 0.0)
      r.largest.back() = term(100.0 * (s.largest_mm - *x.largest_mm) / *x.largest_mm, weights.largest);
    if (x.fraction_broken && weights.broken > 0.0)
      r.broken.back() = term(100.0 * (s.fraction_broken - *x.fraction_broken), weights.broken);
    if (x.above_percent && weights.above > 0.0) r.above.back() = term(s.above_percent - *x.above_percent, weights.above);
    if (x.eta && weights.eta > 0.0) r.eta.back() = term(100.0 * (s.eta - *x.eta), weights.eta);
  }
  if (!(weight > 0.0)) throw std::invalid_argument("objective: every weight is 0; give at least one sieve a weight > 0");
  r.objective = sum / weight;
  return r;
}

// ---- the fit ---------------------------------------------------------------------------------------------

namespace {

// Point n ≥ 1 of the Halton sequence in [0, 1]^k (bases 2, 3, 5, ...).
std::vector<double> halton_point(int n, std::size_t k) {
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
  if (k > sizeof primes / sizeof primes[0]) throw std::invalid_argument("dem fit: at most 12 free parameters");
  std::vector<double> x;
  for (std::size_t d = 0; d < k; ++d) {
    double f = 1.0, r = 0.0;
    for (int i = n; i > 0; i /= primes[d]) {
      f /= primes[d];
      r += f * (i % primes[d]);
    }
    x.push_back(r);
  }
  return x;
}

// 2·mean over sieves of sd²/seeds: J between two independent sets of seeds at the same parameters.
double seed_scatter(const std::vector<Simulated> &simulated, int seeds) {
  double sum = 0.0;
  int n = 0;
  for (const Simulated &s : simulated)
    for (const double sd : s.passing_sd) {
      sum += sd * sd;
      ++n;
    }
  return n > 0 ? 2.0 * sum / n / seeds : 0.0;
}

// Least squares J ≈ c + gᵀu + ½uᵀHu over the best 2m candidates (m coefficients); the minimiser,
// kept inside the box of those candidates, when H is positive definite and the fit has full rank.
std::optional<std::vector<double>> quadratic_minimum(std::vector<std::pair<std::vector<double>, double>> points, std::size_t k) {
  const std::size_t m = 1 + k + k * (k + 1) / 2;
  if (k == 0 || points.size() < m + 1) return std::nullopt;
  std::sort(points.begin(), points.end(), [](const auto &a, const auto &b) { return a.second < b.second; });
  points.resize(std::min(points.size(), std::max(2 * m, m + 3)));
  Eigen::MatrixXd X(points.size(), m);
  Eigen::VectorXd y(points.size());
  for (std::size_t r = 0; r < points.size(); ++r) {
    const std::vector<double> &u = points[r].first;
    std::size_t col = 0;
    X(r, col++) = 1.0;
    for (std::size_t i = 0; i < k; ++i) X(r, col++) = u[i];
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = i; j < k; ++j) X(r, col++) = u[i] * u[j];
    y(r) = points[r].second;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < static_cast<Eigen::Index>(m)) return std::nullopt;
  const Eigen::VectorXd c = qr.solve(y);
  Eigen::VectorXd g(k);
  Eigen::MatrixXd H(k, k);
  std::size_t col = 1 + k;
  for (std::size_t i = 0; i < k; ++i) g(i) = c(1 + i);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i; j < k; ++j) {
      H(i, j) = H(j, i) = (i == j ? 2.0 : 1.0) * c(col);
      ++col;
    }
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Eigen::VectorXd u_min = llt.solve(-g);
  std::vector<double> u(k);
  for (std::size_t i = 0; i < k; ++i) {
    double lo = 1.0, hi = 0.0;
    for (const auto &p : points) lo = std::min(lo, p.first[i]), hi = std::max(hi, p.first[i]);
    u[i] = std::clamp(u_min(i), lo, hi);
  }
  return u;
}

// The local stage's first step in unit coordinates: half the spacing of the design's points
// (design^(-1/k)), or a quarter of the box without a design.
constexpr double kStepOfSpacing = 0.5, kStepWithoutDesign = 0.25;
// NLopt's own limit of evaluations: points met again cost nothing, and the budget counts the new
// ones, so this only stops a stuck optimiser.
constexpr int kEvaluationsPerCandidate = 10;

// A free parameter ends on its search bound when it lies within this fraction of the interval
// from an end.
constexpr double kNearBound = 0.01;

// The noise level of J, the near-best ranges, and notes on values that ended on their search bound.
Fit finish(Fit fit, const std::vector<FreeParameter> &free, int seeds) {
  fit.noise = seed_scatter(fit.simulated, seeds);
  fit.near_best.assign(free.size(), {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
  for (const Evaluation &ev : fit.history)
    if (ev.objective <= fit.objective + fit.noise)
      for (std::size_t i = 0; i < free.size(); ++i)
        fit.near_best[i] = {std::min(fit.near_best[i].first, ev.values[i]), std::max(fit.near_best[i].second, ev.values[i])};
  for (std::size_t i = 0; i < free.size(); ++i) {
    const double span = free[i].log_scale ? std::log(free[i].high / free[i].low) : free[i].high - free[i].low;
    const double from_low = free[i].log_scale ? std::log(fit.values[i] / free[i].low) : fit.values[i] - free[i].low;
    if (from_low < kNearBound * span || from_low > (1.0 - kNearBound) * span)
      fit.notes.push_back(free[i].name + " = " + number(fit.values[i]) + " lies on its search bound [" + number(free[i].low) + ", " +
                          number(free[i].high) + "]: widen the interval");
  }
  return fit;
}

}  // namespace

namespace {

// The NLopt local derivative-free algorithm of that name (LN_*), or std::invalid_argument.
nlopt::algorithm local_algorithm(const std::string &name) {
  nlopt::algorithm algorithm;
  try {
    algorithm = static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(name.c_str()));
  } catch (...) {
    throw std::invalid_argument("--algorithm " + name + ": unknown");
  }
  if (static_cast<int>(algorithm) < 0 || name.rfind("LN_", 0) != 0)
    throw std::invalid_argument("--algorithm " + name +
                                ": allowed is an NLopt local derivative-free algorithm (LN_SBPLX, LN_NELDERMEAD, LN_BOBYQA, "
                                "LN_COBYLA, ...)");
  return algorithm;
}

std::string stop_text(nlopt::result result, const FitOptions &options) {
  switch (result) {
    case nlopt::FORCED_STOP:
    case nlopt::MAXEVAL_REACHED: return "budget of " + std::to_string(options.budget) + " candidates used";
    case nlopt::XTOL_REACHED: return "converged: steps below " + number(options.xtol) + " of every search interval";
    case nlopt::FTOL_REACHED: return "converged: the objective stopped changing";
    case nlopt::ROUNDOFF_LIMITED: return "stopped by rounding";
    default: return "NLopt result " + std::to_string(static_cast<int>(result));
  }
}

// One variant's fit: the candidates evaluated in batches by the runner, in unit coordinates u of
// the free parameters' search box.
class VariantFit {
 public:
  VariantFit(const std::vector<Experiment> &experiments, const Variant &variant, const FitOptions &options,
             const BatchRunner &runner)
      : experiments_(experiments), variant_(variant), options_(options), free_(options.free), runner_(runner),
        limit_(options.budget) {
    best_.variant = variant;
    best_.objective = std::numeric_limits<double>::infinity();
  }

  Fit run() {
    std::vector<double> u = start();
    if (free_.empty()) {
      evaluate(u);
      best_.stop = "no free parameters: the base parameters evaluated once";
    } else {
      const nlopt::algorithm algorithm = local_algorithm(options_.algorithm);
      const int design = run_design(u);
      u = best_unit_;
      // One candidate is kept for the minimum of the quadratic fit (stage 3) when the budget allows.
      const int quadratic_points = 1 + static_cast<int>(free_.size()) + static_cast<int>(free_.size() * (free_.size() + 1) / 2);
      limit_ = options_.budget - (options_.budget - design >= 2 && design + 1 >= quadratic_points ? 1 : 0);
      if (limit_ - design <= 0) {
        best_.stop = "budget of " + std::to_string(options_.budget) + " candidates used by the design";
        best_.history = std::move(history_);
        return finish(best_, free_, options_.seeds);
      }
      best_.stop = stop_text(run_local(algorithm, design, u), options_);
      run_quadratic();
    }
    best_.history = std::move(history_);
    return finish(best_, free_, options_.seeds);
  }

 private:
  // Every candidate evaluated, by its values: for the quadratic fit and the final choice.
  struct Candidate {
    std::vector<double> unit;
    Parameters parameters;
    std::vector<double> values;
    Residuals residuals;
    std::vector<Simulated> simulated;
  };

  Parameters parameters_at(const std::vector<double> &u) const {
    Parameters p = options_.base;
    p.t10_norm = variant_.t10_norm;
    p.progeny = variant_.progeny;
    p.inherited = variant_.inherited;
    for (std::size_t i = 0; i < free_.size(); ++i) set_parameter(p, free_[i].name, free_[i].to_value(u[i]));
    return p;
  }

  // Points are the same candidate when their values agree to the 10 digits of breakage.in (NLopt
  // proposes points 1e-12 apart).
  std::vector<double> key_of(const std::vector<double> &u) const {
    std::vector<double> key;
    for (std::size_t i = 0; i < free_.size(); ++i) key.push_back(*args::parse_real(number_text(free_[i].to_value(u[i]), 10)));
    return key;
  }

  // The start: each parameter's START, else its base value when inside the interval, else the middle.
  std::vector<double> start() const {
    std::vector<double> u;
    for (const FreeParameter &f : free_) {
      const double base = parameter_value(options_.base, f.name);
      u.push_back(f.to_unit(f.start ? *f.start : (base >= f.low && base <= f.high ? base : f.to_value(0.5))));
    }
    return u;
  }

  // All runs of a batch of candidates go to the runner at once (so it can run them side by side).
  std::vector<double> evaluate_batch(const std::vector<std::vector<double>> &points) {
    std::vector<Parameters> candidates;
    std::vector<RunRequest> requests;
    for (const std::vector<double> &u : points) {
      candidates.push_back(parameters_at(u));
      for (std::size_t e = 0; e < experiments_.size(); ++e)
        for (int seed = options_.first_seed; seed < options_.first_seed + options_.seeds; ++seed)
          requests.push_back({e, seed, candidates.back(), variant_});
    }
    const std::vector<RunResult> results = runner_(requests);
    if (results.size() != requests.size()) throw std::runtime_error("dem fit: the runner returned a wrong number of results");
    std::vector<double> objectives;
    auto next = results.begin();
    for (std::size_t c = 0; c < points.size(); ++c) {
      std::vector<Simulated> simulated;
      for (std::size_t e = 0; e < experiments_.size(); ++e, next += options_.seeds)
        simulated.push_back(mean_of_runs(std::vector<RunResult>(next, next + options_.seeds)));
      objectives.push_back(record(points[c], candidates[c], residuals(experiments_, simulated, options_.weights), simulated));
    }
    return objectives;
  }

  // Books one evaluated candidate (history, best so far, progress); returns its J.
  double record(const std::vector<double> &u, const Parameters &candidate, Residuals r, std::vector<Simulated> &simulated) {
    Evaluation ev;
    ev.number = static_cast<int>(history_.size()) + 1;
    for (std::size_t i = 0; i < free_.size(); ++i) ev.values.push_back(free_[i].to_value(u[i]));
    ev.objective = r.objective;
    ev.best = r.objective < best_.objective;
    evaluated_[key_of(u)] = {u, candidate, ev.values, r, simulated};
    if (ev.best) {
      best_.parameters = candidate;
      best_.values = ev.values;
      best_.objective = r.objective;
      best_.residuals = std::move(r);
      best_.simulated = std::move(simulated);
      best_unit_ = u;
    }
    history_.push_back(ev);
    if (options_.progress) options_.progress(variant_, ev);
    return ev.objective;
  }

  // A point met again (NLopt starts at the best design point) is not run or counted again. The
  // local stage stops (forced) when `limit_` candidates have been evaluated.
  double evaluate(const std::vector<double> &u) {
    const auto it = seen_.find(key_of(u));
    if (it != seen_.end()) return it->second;
    if (static_cast<int>(history_.size()) >= limit_) throw nlopt::forced_stop();
    return seen_[key_of(u)] = evaluate_batch({u})[0];
  }

  // Stage 1: the start and a Halton design over the search box, evaluated as one batch; returns
  // the number of its candidates.
  int run_design(const std::vector<double> &u) {
    const int design =
        std::min(options_.budget, options_.design >= 0 ? options_.design + 1 : 4 * static_cast<int>(free_.size()) + 1);
    std::vector<std::vector<double>> points = {u};
    for (int n = 1; n < design; ++n) points.push_back(halton_point(n, free_.size()));
    const std::vector<double> design_objectives = evaluate_batch(points);
    for (std::size_t i = 0; i < points.size(); ++i) seen_[key_of(points[i])] = design_objectives[i];
    return design;
  }

  // Stage 2: the local optimiser from the best design point, with steps of about half the design's
  // spacing.
  nlopt::result run_local(nlopt::algorithm algorithm, int design, std::vector<double> &u) {
    const std::size_t k = free_.size();
    nlopt::opt opt(algorithm, static_cast<unsigned>(k));
    opt.set_lower_bounds(std::vector<double>(k, 0.0));
    opt.set_upper_bounds(std::vector<double>(k, 1.0));
    using Evaluate = std::function<double(const std::vector<double> &)>;
    Evaluate objective = [this](const std::vector<double> &x) { return evaluate(x); };
    opt.set_min_objective(
        [](unsigned n, const double *x, double *, void *data) { return (*static_cast<Evaluate *>(data))(std::vector<double>(x, x + n)); },
        &objective);
    opt.set_maxeval(kEvaluationsPerCandidate * options_.budget);
    opt.set_xtol_abs(options_.xtol);
    opt.set_initial_step(std::vector<double>(k, design > 1 ? kStepOfSpacing / std::pow(design, 1.0 / k) : kStepWithoutDesign));
    double value = 0.0;
    try {
      return opt.optimize(u, value);
    } catch (const nlopt::roundoff_limited &) {
      return nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop &) {
      return nlopt::FORCED_STOP;
    }
  }

  // Stage 3: J is rough (the cascade changes with every parameter), so a quadratic fitted to the
  // best candidates points at the middle of the low valley. Its minimum is run as one more
  // candidate, the fit when its J is lower than the best so far.
  void run_quadratic() {
    std::vector<std::pair<std::vector<double>, double>> points_j;
    for (const auto &entry : evaluated_) points_j.emplace_back(entry.second.unit, entry.second.residuals.objective);
    const std::optional<std::vector<double>> q = quadratic_minimum(points_j, free_.size());
    if (!q || static_cast<int>(history_.size()) >= options_.budget) return;
    limit_ = options_.budget;
    const double jq = evaluate(*q);
    const Candidate &c = evaluated_.at(key_of(*q));
    best_.quadratic = c.values;
    best_.quadratic_objective = jq;
    if (jq < best_.objective) {
      best_.parameters = c.parameters;
      best_.values = c.values;
      best_.objective = jq;
      best_.residuals = c.residuals;
      best_.simulated = c.simulated;
      best_.from_quadratic = true;
    }
  }

  const std::vector<Experiment> &experiments_;
  const Variant &variant_;
  const FitOptions &options_;
  const std::vector<FreeParameter> &free_;
  const BatchRunner &runner_;
  int limit_;
  Fit best_;
  std::vector<double> best_unit_;
  std::map<std::vector<double>, Candidate> evaluated_;
  std::vector<Evaluation> history_;
  std::map<std::vector<double>, double> seen_;
};

}  // namespace

Fit fit(const std::vector<Experiment> &experiments, const Variant &variant, const FitOptions &options, const BatchRunner &runner) {
  if (experiments.empty()) throw std::invalid_argument("dem fit: no experiments");
  if (options.seeds < 1) throw std::invalid_argument("dem fit: seeds must be >= 1");
  if (options.budget < 1) throw std::invalid_argument("dem fit: budget must be >= 1");
  options.base.validate();
  return VariantFit(experiments, variant, options, runner).run();
}

}  // namespace crush::calibration::dem
