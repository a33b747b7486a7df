// Every parameter of the Tavares breakage model (docs/model.md §3), with the limestone values of
// docs/model.md §5.2 as defaults, and the one place where they are checked. Keyword names are those
// of the LIGGGHTS fix.
#ifndef CRUSH_MODEL_TAVARES_PARAMETERS_H
#define CRUSH_MODEL_TAVARES_PARAMETERS_H

#include <string>
#include <vector>

namespace crush::tavares {

// Which energy normalises the breakage energy in t10 = A [1 - exp(-b' e_cb / Ê)]
// (docs/model.md §3.4).
enum class T10Normalisation {
  e50b,  // Ê = E50b(e_cb) = P⁻¹(P(e_cb)/2), the median strength of the bodies that break at e_cb
  fracture,  // Ê = E_{n-1}, the body's own current fracture energy
  dimensional,  // no Ê: t10 = A [1 - exp(-b' e_cb)] with b' in kg/J
};

// Which contact energy counts for a fragment that is created inside its parent's contact
// (docs/model.md §3.1): `discount` counts only what the contact adds after the fragment exists
// (the parent's stored energy was spent on the parent's breakage); `count` counts it all.
enum class InheritedEnergy { discount, count };

// Family of the progeny cumulative passing curve P(x) built from t10 (docs/model.md §3.5).
enum class ProgenyFamily { linear, gaudin_schumann, beta };

// One row of the t_n table of the `beta` family: t_n = 100 I_{t10/100}(alpha, beta), the mass %
// finer than L/n.
struct BetaRow {
  double n;
  double alpha;
  double beta;
};

struct Parameters {
  double e_inf = 150.0;     // E∞ of E50(d) = E∞ [1 + (d0/d)^φ], J/kg
  double d0 = 0.79e-3;      // d0, m
  double phi = 1.3;         // φ
  double sigma2 = 0.09;     // σ², variance of ln E* (docs/model.md §5.2: σ₂ read as σ²)
  double emax_ratio = 4.0;  // Emax / E50
  double gamma = 5.0;       // γ of the damage law
  double A = 63.4;          // A of t10, in %
  double b_prime = 0.033;   // b′ of t10, dimensionless
  T10Normalisation t10_norm = T10Normalisation::e50b;
  ProgenyFamily progeny = ProgenyFamily::linear;  // the study's own form
  std::vector<BetaRow> beta_table;                // needed when progeny == beta
  double e_min = 0.1;        // loading cycles below this specific energy do nothing, J/kg
  double min_size = 1.0e-3;  // fragments smaller than this become unresolved fines, m
  InheritedEnergy inherited = InheritedEnergy::discount;

  // Throws std::invalid_argument naming the keyword, the value and the allowed range for the first
  // parameter out of range (σ² ≤ 0, Emax/E50 ≤ 1, E∞ ≤ 0, d0 < 0, φ < 0, γ ≤ 0, A ∉ (0,100],
  // b′ ≤ 0, e_min < 0, min_size ≤ 0, a malformed beta table, any non-finite value).
  void validate() const;
};

// Checks a t_n table: at least one row, every n > 1, α > 0, β > 0, no n twice. Throws
// std::invalid_argument naming the keyword `beta` and the offending row.
void validate_beta_table(const std::vector<BetaRow> &table);

// Parses a t_n table from text: rows of three numbers "n alpha beta", separated by newlines or ';',
// '#' starts a comment. `source` names the text in errors (a file name or the keyword).
std::vector<BetaRow> parse_beta_table(const std::string &text, const std::string &source);

// Keyword values <-> enums; the parsers throw std::invalid_argument listing the allowed words.
T10Normalisation parse_t10_normalisation(const std::string &word);
ProgenyFamily parse_progeny_family(const std::string &word);
InheritedEnergy parse_inherited_energy(const std::string &word);
std::string to_string(T10Normalisation normalisation);
std::string to_string(ProgenyFamily family);

}  // namespace crush::tavares

#endif
