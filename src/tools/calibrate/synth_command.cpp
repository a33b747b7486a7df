// crush-calibrate synth: synthetic laboratory data drawn from the limestone parameters
// (examples/calibration, tests): strength.csv, t10.csv and repeated.csv.
#include "tools/calibrate/calibrate.h"

#include "model/ledger.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace crush::calibrate {
namespace {

using namespace crush::calibration;
using crush::tavares::Parameters;
using crush::tavares::T10Normalisation;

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
  const std::string head =
      "# synthetic data drawn by crush-calibrate synth from the limestone parameters of "
      "docs/model.md §5.2"
      " (e_inf 150 J/kg, d0 0.79e-3 m, phi 1.3, sigma2 0.09, emax_ratio 4), seed " +
      std::to_string(o.seed) + "\n";
  std::string s = head + "size_m,fracture_energy_J_per_kg\n";
  for (const StrengthRecord &r :
       synthetic_strength(p, {1e-3, 2e-3, 4e-3, 8e-3, 16e-3, 32e-3}, o.per_class, o.seed))
    s += g(r.size) + "," + g(r.energy) + "\n";
  write_text_atomically(o.out + "/strength.csv", s);
  std::string t = head + "# t10_norm " + o.t10_norm + ", A " + g(o.A) + " %, b' " + g(o.b_prime) +
                  ", normal noise sd " + g(o.noise) + " %\n" + "e_J_per_kg,t10_percent,size_m\n";
  for (const T10Record &r :
       synthetic_t10(p, norm, o.A, o.b_prime, {2e-3, 4e-3, 8e-3, 16e-3},
                     {300, 600, 1200, 2500, 5000, 10000}, o.per_cell, o.noise, o.seed + 1))
    t += g(r.energy) + "," + format("%.4g", r.t10) + "," + g(r.size) + "\n";
  write_text_atomically(o.out + "/t10.csv", t);
  std::string r = head + "# gamma " + g(o.gamma) + ", impacts at 0.5 and 0.7 E50(d)" +
                  (o.max_impacts > 0 ? ", tests stopped after " + std::to_string(o.max_impacts) +
                                           " impacts (broken 0: still whole)"
                                     : "") +
                  "\nsize_m,impact_energy_J_per_kg,impacts_to_breakage" +
                  (o.max_impacts > 0 ? ",broken" : "") + "\n";
  for (const RepeatedRecord &x : synthetic_repeated(p, o.gamma, {4e-3, 16e-3}, {0.5, 0.7},
                                                    o.per_group, o.seed + 2, o.max_impacts))
    r += g(x.size) + "," + g(x.energy) + "," + std::to_string(x.impacts) +
         (o.max_impacts > 0 ? (x.broken ? ",1" : ",0") : "") + "\n";
  write_text_atomically(o.out + "/repeated.csv", r);
  std::cout << o.out << "/strength.csv\n" << o.out << "/t10.csv\n" << o.out << "/repeated.csv\n";
}

}  // namespace

void setup_synth(CLI::App &app) {
  auto synth = std::make_shared<SynthOptions>();
  CLI::App *sc = app.add_subcommand("synth",
                                    "write synthetic laboratory data drawn from the limestone "
                                    "parameters (strength.csv, t10.csv, repeated.csv)");
  sc->add_option("--out", synth->out, "folder for the CSV files")->required();
  sc->add_option("--seed", synth->seed, "seed of the draws")->capture_default_str();
  sc->add_option("--t10-norm", synth->t10_norm, "normalisation of the t10 data")
      ->check(CLI::IsMember({"e50b", "fracture", "dimensional"}))
      ->capture_default_str();
  sc->add_option("--A", synth->A, "A of the t10 data (%)")->capture_default_str();
  sc->add_option("--b-prime", synth->b_prime, "b' of the t10 data")->capture_default_str();
  sc->add_option("--gamma", synth->gamma, "damage exponent of the repeated-impact data")
      ->capture_default_str();
  sc->add_option("--noise", synth->noise, "standard deviation of the t10 noise (%)")
      ->capture_default_str();
  sc->add_option("--per-class", synth->per_class, "particles per size class (strength)")
      ->capture_default_str();
  sc->add_option("--per-cell", synth->per_cell, "particles per size and energy (t10)")
      ->capture_default_str();
  sc->add_option("--per-group", synth->per_group, "particles per size and energy (repeated)")
      ->capture_default_str();
  sc->add_option("--max-impacts", synth->max_impacts,
                 "stop the repeated tests after this many impacts (0: never)")
      ->capture_default_str();
  sc->callback([synth] { run_synth(*synth); });
}

}  // namespace crush::calibrate
