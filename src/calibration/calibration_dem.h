// DEM calibration of the Tavares breakage model (docs/calibration.md, "DEM fit"): the breakage
// parameters that make the simulated testers (impact plate, rotary impact tester) reproduce a
// user's own tests.
//  - the experiments file: one row per sieve of an experiment (scene, particle shape, mass, impact
//    speed or rotor speed, cumulative % passing; optionally the largest fragment, the mass % above
//    a size, η, the fraction broken, and the experiment's weight);
//  - the free parameters with their bounds, and the discrete model choices (variants);
//  - the objective: the weighted mean of squared differences between simulated (mean over seeds)
//    and measured % passing at every sieve, plus optional terms for the largest fragment and the
//    fraction broken, all in percentage points;
//  - the fit: a space-filling design of candidates evaluated side by side, then an NLopt local
//    derivative-free minimisation from the best of them, in unit coordinates; a caller-given batch
//    runner simulates the runs of the candidates (in parallel, cached), or a stand-in in tests.
// No LIGGGHTS and no processes here: src/calibration/plate_run.h runs the deck.
#ifndef CRUSH_CALIBRATION_CALIBRATION_DEM_H
#define CRUSH_CALIBRATION_CALIBRATION_DEM_H

#include "model/ledger.h"
#include "model/product.h"
#include "model/tavares_parameters.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace crush::calibration::dem {

// ---- experiments -------------------------------------------------------------------------------

constexpr double kLimestoneDensity = 2700.0;  // kg/m³, docs/model.md §5.1

struct Sieve {
  double size_mm = 0.0;
  double passing = 0.0;  // cumulative mass % passing
  double weight = 1.0;   // weight of its squared residual in the objective
  int line = 0;
};

// The tester an experiment was made on: the impact plate (input/impact_plate) or the rotary
// impact tester (input/rotary_impact).
enum class Scene { plate, rotary };
std::string to_string(Scene scene);

struct Experiment {
  std::string name;
  Scene scene = Scene::plate;
  int shape = 0;          // particle 1..7 of docs/model.md §4, or 0 for an STL file
  std::string stl;        // the STL file when shape == 0
  double mass_kg = 0.0;   // the particle's mass; 0: the shape's own mass of docs/model.md §4
  double speed = 0.0;     // plate: impact speed, m/s
  double rpm = 0.0;       // rotary: rotor speed, rev/min
  std::vector<Sieve> sieves;  // by increasing size
  std::optional<double> largest_mm;       // largest fragment (sieve size), mm
  std::optional<double> fraction_broken;  // fraction of the particles tested that broke, 0..1
  std::optional<double> above_mm, above_percent;  // mass % of the product above a size
  std::optional<double> eta;              // maximum continuous crushing degree η (docs/model.md §7.4), 0..1
  double weight = 1.0;    // of all its terms in the objective (> 0)
  int line = 0;           // its first row
};

// Mass (kg) of particle 1..7 of docs/model.md §4.
double shape_mass(int shape);

// The columns of an experiments file, in words (for messages and --help).
const std::string &experiment_columns();

// Reads an experiments file (CSV, header line, '#' comments; docs/calibration.md). Rows of one
// experiment share its name and must agree on scene, shape, mass/size, speed or rpm, and the
// per-experiment measures; a row without scene (or a file without the column) is a plate row;
// plate rows give speed_m_per_s, rotary rows rpm; its sieves come in increasing (or decreasing)
// order and % passing must not fall as the sieve grows. Throws std::invalid_argument
// "PATH:LINE: field NAME: ...; allowed is ..." on the first bad row, naming the line and field.
std::vector<Experiment> read_experiments(const std::string &path);

// ---- what is fitted -----------------------------------------------------------------------------

// The continuous parameters a DEM fit can vary: the keywords of the breakage fix.
const std::vector<std::string> &parameter_names();  // e_inf d0 phi sigma2 emax_ratio gamma A b_prime
double parameter_value(const tavares::Parameters &p, const std::string &name);
void set_parameter(tavares::Parameters &p, const std::string &name, double value);

// A free parameter and its search interval; the optimiser moves in u ∈ [0, 1], linear in the
// value or (log_scale, for a positive interval spanning a factor ≥ 4) in its logarithm.
struct FreeParameter {
  std::string name;
  double low = 0.0, high = 0.0;
  std::optional<double> start;  // else the base value if inside, else the interval's middle
  bool log_scale = false;
  double to_value(double u) const;
  double to_unit(double value) const;
};

// "NAME=LOW:HIGH" or "NAME=LOW:HIGH:START"; throws std::invalid_argument naming the text, the
// name and what is allowed (a known name, LOW < HIGH inside the parameter's range, START inside).
// NAME is one of parameter_names() or the progeny's shape: beta_alpha_N, beta_beta_N, α or β of
// the row n = N of the base's beta table (docs/model.md §3.5), whose ends must also keep t_n from
// increasing with n over t10 from 0.5 to 100 %. Without a base: the limestone values.
FreeParameter parse_free_parameter(const std::string &text);
FreeParameter parse_free_parameter(const std::string &text, const tavares::Parameters &base);

// A beta table as the fix reads it (rows "n alpha beta").
std::string beta_table_text(const std::vector<tavares::BetaRow> &table);

// One combination of the discrete model choices the breakage fix offers.
struct Variant {
  tavares::T10Normalisation t10_norm = tavares::T10Normalisation::e50b;
  tavares::ProgenyFamily progeny = tavares::ProgenyFamily::linear;
  tavares::InheritedEnergy inherited = tavares::InheritedEnergy::discount;
  std::string label() const;  // "t10_norm e50b, progeny linear, inherited discount"
  std::string tag() const;    // "e50b-linear-discount" (file names)
};
std::string to_string(tavares::InheritedEnergy inherited);

// Every combination of the given keyword values (each list non-empty; words as the fix takes them).
std::vector<Variant> variants(const std::vector<std::string> &t10_norms,
                              const std::vector<std::string> &progenies,
                              const std::vector<std::string> &inherited);

// The lines of an input/common/breakage.in-style file for these parameters and this variant:
// the tav_* equal-style variables and the t10_norm, progeny and inherited index variables (which
// count only when defined before input/common/feed.in; a feed.in without `progeny ${progeny}` on
// its fix line ignores progeny, see plate_run.h). `header` lines are written first as comments.
// With progeny beta, `beta_table` is the file of p's beta table (beta_table_text), named by the
// beta_table index variable.
std::string breakage_include(const tavares::Parameters &p, const Variant &variant,
                             const std::vector<std::string> &header = {}, const std::string &beta_table = "");

// ---- runs and the objective -----------------------------------------------------------------

// What one simulated test gives: % passing at the experiment's sieves, the largest body (sieve
// size, mm, 0 when all is fines), whether the particle broke, the mass % above the experiment's
// above_mm (0 when it gives none) and η (1 mm bins of the same sizes).
struct RunResult {
  std::vector<double> passing;
  double largest_mm = 0.0;
  bool broken = false;
  double above_percent = 0.0;
  double eta = 0.0;
};

// The measures of a run's ledger at these sieves (sizes by `size`, default sieve size as a
// laboratory sieve measures). Broken: more than one row, or a fines row.
RunResult run_result(const Ledger &ledger, const std::vector<Sieve> &sieves,
                     SizeDefinition size = SizeDefinition::d_sieve);
// The same with the experiment's other measures (above_mm).
RunResult run_result(const Ledger &ledger, const Experiment &experiment, SizeDefinition size = SizeDefinition::d_sieve);

// The mean over seeds of one experiment's runs, with the standard deviation of % passing.
struct Simulated {
  std::vector<double> passing, passing_sd;
  double largest_mm = 0.0;
  double fraction_broken = 0.0;
  double above_percent = 0.0;
  double eta = 0.0;
  int runs = 0;
};
Simulated mean_of_runs(const std::vector<RunResult> &runs);

struct ObjectiveWeights {
  // weight of (100 (L_sim − L)/L)², when the experiment gives L: one body, so its mean over a few
  // seeds jumps by tens of % when a seed's largest piece breaks or not
  double largest = 0.1;
  double broken = 1.0;   // weight of (100 (f_sim − f))², when the experiment gives f
  double above = 1.0;    // weight of (A_sim − A)² (% points), when the experiment gives A above a size
  double eta = 1.0;      // weight of (100 (η_sim − η))², when the experiment gives η
};

// Residuals in percentage points: per sieve P_sim − P (%), per experiment the largest fragment
// 100 (L_sim − L)/L, the fraction broken 100 (f_sim − f), the mass % above a size A_sim − A and
// η 100 (η_sim − η) (NaN where not measured), and the objective J = Σ W w r² / Σ W w over all of
// them (W the experiment's weight, w the sieve weights, then the ObjectiveWeights): plate and
// rotary experiments fitted jointly.
struct Residuals {
  double objective = 0.0;
  std::vector<std::vector<double>> sieve;
  std::vector<double> largest, broken, above, eta;
};
Residuals residuals(const std::vector<Experiment> &experiments, const std::vector<Simulated> &simulated,
                    const ObjectiveWeights &weights);

// ---- the fit ------------------------------------------------------------------------------------

// One run asked of the batch runner: experiment index, seed, and the candidate's parameters.
struct RunRequest {
  std::size_t experiment = 0;
  int seed = 1;
  tavares::Parameters parameters;
  Variant variant;
};
// Gives the results of all requests, in order (it may run them in parallel and reuse cached ones).
using BatchRunner = std::function<std::vector<RunResult>(const std::vector<RunRequest> &)>;

struct Evaluation {
  int number = 0;              // 1, 2, ... within its fit
  std::vector<double> values;  // of the free parameters
  double objective = 0.0;
  bool best = false;           // the best so far when it was made
};

struct FitOptions {
  tavares::Parameters base;        // fixed values; the free ones start from here
  std::vector<FreeParameter> free;  // may be empty: the base is evaluated once
  int seeds = 3;                    // seeds first_seed.. first_seed + seeds − 1 per experiment and candidate
  int first_seed = 1;
  int budget = 30;                  // most candidates evaluated, the design's included
  // Stage 1: the start plus `design` points of a Halton sequence over the search box, all asked
  // of the runner in one batch (-1: 4 per free parameter); stage 2: the local optimiser from the
  // best of them, with steps of about half the design's spacing; stage 3 (one candidate): the
  // minimum of a quadratic least-squares fit to the best candidates (J is rough: the cascade
  // changes with every parameter), the fit when its J is the lowest.
  int design = -1;
  double xtol = 0.01;               // stop when a step moves every u less than this
  std::string algorithm = "LN_SBPLX";  // any NLopt LN_* name
  ObjectiveWeights weights;
  std::function<void(const Variant &, const Evaluation &)> progress;  // after every candidate
};

struct Fit {
  Variant variant;
  tavares::Parameters parameters;  // the best candidate
  std::vector<double> values;      // of the free parameters there
  double objective = 0.0;          // its J (%²)
  Residuals residuals;
  std::vector<Simulated> simulated;
  std::vector<Evaluation> history;
  // The seeds' scatter in J: 2·mean over sieves of sd²/seeds at the best candidate (what J of two
  // independent sets of seeds at the same parameters would be), and the range of each free
  // parameter over the candidates with J ≤ objective + noise: values the data do not tell apart.
  double noise = 0.0;
  // The minimum of the quadratic fitted to the best candidates (stage 3), when there was one, its
  // J, and whether it is the fit (its J below every other candidate's).
  std::vector<double> quadratic;
  double quadratic_objective = 0.0;
  bool from_quadratic = false;
  std::vector<std::pair<double, double>> near_best;
  std::string stop;                // why the optimiser stopped
  std::vector<std::string> notes;  // e.g. a value on its search bound
};

// Minimises J over the free parameters for one variant. Throws std::invalid_argument for an
// unknown algorithm or parameters that the model refuses, and passes on the runner's errors.
Fit fit(const std::vector<Experiment> &experiments, const Variant &variant, const FitOptions &options,
        const BatchRunner &runner);

}  // namespace crush::calibration::dem

#endif
