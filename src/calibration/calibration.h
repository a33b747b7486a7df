// Laboratory calibration of the Tavares breakage model (docs/calibration.md), no DEM:
//  - strength: E∞, d0, φ, σ², Emax/E50 by maximum likelihood from single-particle fracture energies
//    (the upper-truncated lognormal of docs/model.md §3.2 with the size law E50(d));
//  - t10: A and b′ by least squares from (specific impact energy, t10) pairs, for every t10
//    normalisation of docs/model.md §3.4;
//  - damage: γ by maximum likelihood from the number of impacts to breakage at a fixed energy
//    (docs/model.md §3.3).
// Optimisation by NLopt (derivative-free, bounded); confidence intervals from the observed
// information (strength), s²(JᵀJ)⁻¹ (t10) and the profile likelihood (γ).
#ifndef CRUSH_CALIBRATION_CALIBRATION_H
#define CRUSH_CALIBRATION_CALIBRATION_H

#include "model/strength.h"
#include "model/tavares_parameters.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace crush::calibration {

// A fitted value with its 95 % confidence interval; low/high are NaN when the interval could not
// be computed (singular information), `fixed` when the user held the value.
struct Estimate {
  std::string name;
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
  bool fixed = false;
  bool at_bound = false;  // the optimum lies on a search bound (the interval is then unreliable)
};

// Kolmogorov–Smirnov statistic D = sup|F_n − F| of sorted probabilities F(x_i) (each in [0, 1])
// against the uniform, and its asymptotic p-value (Stephens's correction). With fitted parameters
// the p-value is conservative (too large): a small one is a clear rejection.
struct KsResult {
  int n = 0;
  double statistic = 0.0;
  double p_value = 1.0;
};
KsResult ks_uniform(std::vector<double> probabilities);
// Q_KS(λ) = 2 Σ (−1)^(k−1) exp(−2k²λ²), the Kolmogorov survival function.
double kolmogorov_survival(double lambda);

// ---- strength distribution -------------------------------------------------------------------

struct StrengthRecord {
  double size;    // m
  double energy;  // specific fracture energy, J/kg
  int line = 0;   // line in the input file (0 when not from a file)
};

enum StrengthIndex { kEInf = 0, kD0 = 1, kPhi = 2, kSigma2 = 3, kEmaxRatio = 4 };
inline constexpr int kStrengthParameters = 5;
// e_inf, d0, phi, sigma2, emax_ratio: the keywords of docs/model.md §5.2.
const std::array<std::string, kStrengthParameters> &strength_parameter_names();

struct StrengthFitOptions {
  // Values held fixed (not fitted), by StrengthIndex. d0 = 0 needs φ fixed too (it then does
  // nothing); it is fixed automatically.
  std::array<std::optional<double>, kStrengthParameters> fixed;
  // Start the search from these values only, instead of the 9 starting points (the bootstrap
  // starts each replicate from the original fit).
  std::optional<tavares::Parameters> start;
};

struct SizeClassFit {
  double size = 0.0;          // m
  int n = 0;
  double median_data = 0.0;   // sample median of the energies, J/kg
  double e50_model = 0.0;     // fitted E50(d), J/kg
  double emax_model = 0.0;    // fitted Emax(d), J/kg
  KsResult ks;                // fitted P(E; d) against the class's energies
  std::vector<double> energies;  // sorted
};

struct StrengthFit {
  tavares::Parameters parameters;  // limestone defaults with the five fitted (or fixed) values
  std::array<Estimate, kStrengthParameters> estimates;
  double log_likelihood = 0.0;
  double aic = 0.0;  // 2k − 2 ln L, k the number of free parameters
  int n = 0;
  int free_parameters = 0;
  std::vector<SizeClassFit> classes;  // by increasing size
  KsResult pooled;                    // all probability integral transforms P(E_i; d_i) together
  int evaluations = 0;
  std::vector<std::string> notes;     // e.g. an optimum on a bound
};

// Σ ln pdf(E_i; d_i) for the given parameters; −∞ when some E_i ≥ Emax(d_i).
double strength_log_likelihood(const tavares::Parameters &parameters,
                               const std::vector<StrengthRecord> &data);

// Maximum likelihood fit. Throws std::invalid_argument when the data cannot determine the free
// parameters (fewer distinct sizes than free size-law parameters, too few particles, energies or
// sizes ≤ 0).
StrengthFit fit_strength(const std::vector<StrengthRecord> &data,
                         const StrengthFitOptions &options = {});

// Parametric bootstrap of a strength fit: `replicates` data sets of the same design (the same size
// of every particle) drawn from the fitted parameters (seed fixed), each fitted again with the same
// options; the 2.5 and 97.5 % percentiles of each free parameter. Also the fraction of replicates
// whose pooled KS statistic reaches the observed one: a goodness-of-fit p-value that accounts for
// the fitted parameters (unlike the asymptotic one).
struct StrengthBootstrap {
  int replicates = 0;
  std::array<Estimate, kStrengthParameters> estimates;  // value: the original fit; low/high: percentiles
  double ks_p = 1.0;
};
StrengthBootstrap bootstrap_strength(const StrengthFit &fit, const std::vector<StrengthRecord> &data,
                                     const StrengthFitOptions &options, int replicates,
                                     std::uint64_t seed);

// ---- t10 ---------------------------------------------------------------------------------------

struct T10Record {
  double energy;                 // specific impact energy e, J/kg
  double t10;                    // %
  double size = 0.0;             // m; 0 when not given
  double fracture_energy = 0.0;  // the particle's own fracture energy, J/kg; 0 when not measured
  int line = 0;
};

// The t10 model for one record: A·Σ_j w_j [1 − exp(−b′ x_j)] with Σ w_j = 1 and x_j = e/Ê_j:
//  - dimensional: one term, x = e (b′ in kg/J);
//  - e50b: one term, x = e / E50b(e) of the strength distribution of the record's size;
//  - fracture: x = e / E_f with the measured fracture energy when the record has one, otherwise
//    the expectation over the bodies of that size that break at e, E_f ~ P(E | E ≤ e)
//    (Gauss–Legendre over the quantile).
// Throws std::invalid_argument (naming the line) when e50b/fracture need a size the record lacks.
struct T10Terms {
  std::vector<double> weights, x;
};
T10Terms t10_terms(tavares::T10Normalisation norm, const tavares::Parameters &strength,
                   const T10Record &record);
double t10_model(const T10Terms &terms, double A, double b_prime);

struct T10Fit {
  tavares::T10Normalisation norm;
  Estimate A, b_prime;  // A in %, b′ dimensionless (kg/J for dimensional)
  double rss = 0.0;     // residual sum of squares, %²
  double r2 = 0.0;      // 1 − RSS/TSS
  double aic = 0.0;     // n ln(RSS/n) + 2·2
  double rmse = 0.0;    // √(RSS/n), %
  int n = 0;
  std::vector<double> predicted;  // per record
  std::vector<std::string> notes;
};

// Least squares fit of A and b′ for one normalisation (strength parameters held).
T10Fit fit_t10(const std::vector<T10Record> &data, tavares::T10Normalisation norm,
               const tavares::Parameters &strength);

// ---- damage: impacts to breakage ------------------------------------------------------------

struct RepeatedRecord {
  double size;    // m
  double energy;  // specific energy of each impact, J/kg
  int impacts;    // the impact at which the particle broke, ≥ 1; or, when !broken, the number of
                  // impacts it survived before the test stopped (a censored row)
  int line = 0;
  bool broken = true;
};

// Thresholds T_1 = e < T_2 < ... of the initial fracture energy: a body of initial strength E0
// loaded repeatedly at e breaks at or before impact k exactly when E0 < T_k. T_k = g⁻¹(T_{k−1})
// with g(E) = E(1 − D*(e/E)) the damage step of docs/model.md §3.3; the list stops after k_max
// values or at the first one ≥ stop (e.g. Emax, above which every body has broken).
std::vector<double> breakage_thresholds(double energy, double gamma, int k_max, double stop);

// P(break at impact k) = P(T_k) − P(T_{k−1}) (T_0 = 0) for bodies of the given distribution; a
// censored particle, whole after N impacts, has likelihood 1 − P(T_N).
double impacts_probability(const tavares::StrengthDistribution &strength, double energy,
                           double gamma, int k);

// The impact at which a body of initial fracture energy E0 breaks when loaded at e again and again
// (the damage law of src/model/damage.h applied impact by impact); k_max + 1 if it has not.
int simulate_impacts(double e0, double energy, double gamma, int k_max = 100000);

struct RepeatedGroup {
  double size = 0.0, energy = 0.0;
  int n = 0;
  int survived = 0;    // censored rows: particles still whole when the test stopped
  int censored_at = 0;  // their number of impacts when they all share one, else 0
  // Mean impacts to breakage; with censored rows at one N, the mean of min(k, N) of both.
  double mean_observed = 0.0, mean_model = 0.0;
  std::vector<double> observed_cumulative;  // fraction broken by impact k = 1..k_max of the group
  std::vector<double> model_cumulative;
};

struct RepeatedFit {
  Estimate gamma;  // CI from the profile likelihood, 2(ℓmax − ℓ) = χ²₁(0.95)
  double log_likelihood = 0.0;
  double aic = 0.0;
  int n = 0;
  std::vector<RepeatedGroup> groups;
  // Pearson χ² of observed against expected counts of impacts to breakage, per group, over cells
  // merged to an expected count ≥ 5; degrees of freedom cells − groups − 1.
  double chi2 = 0.0;
  int chi2_dof = 0;
  double chi2_p = 1.0;
  std::vector<std::string> notes;
};

// Parametric bootstrap of γ: `replicates` repeated-impact data sets of the same design (each
// particle's size and energy, the same stop after N impacts for a group censored at one N) drawn
// from the strength parameters and γ̂, each fitted again. With strength_data, every replicate also
// draws a strength data set of that design from the strength parameters and refits them first (with
// strength_options), so the interval includes the uncertainty of the strength fit; without it the
// strength is held. Returns γ̂ with the 2.5–97.5 % percentiles.
Estimate bootstrap_gamma(const RepeatedFit &fit, const std::vector<RepeatedRecord> &data,
                         const tavares::Parameters &strength,
                         const std::vector<StrengthRecord> *strength_data,
                         const StrengthFitOptions &strength_options, int replicates,
                         std::uint64_t seed);

double repeated_log_likelihood(double gamma, const tavares::Parameters &strength,
                               const std::vector<RepeatedRecord> &data);
RepeatedFit fit_gamma(const std::vector<RepeatedRecord> &data, const tavares::Parameters &strength);

// ---- synthetic laboratory data (tests, examples) ---------------------------------------------
// Every random number from crush::BodyRng(seed, row, 0, stream), so a data set is a pure function of
// its arguments. Normal noise by Box–Muller from two uniforms.

// `per_class` fracture energies per size: E = P⁻¹(u; d), u the body quantile of (seed, row).
std::vector<StrengthRecord> synthetic_strength(const tavares::Parameters &parameters,
                                               const std::vector<double> &sizes, int per_class,
                                               std::uint64_t seed);
// `per_cell` particles per (size, energy): t10 of the normalisation `norm` (A, b′) plus normal noise
// of standard deviation `noise` (%), clamped to [0, 100]. With `fracture` each particle's own E_f
// is drawn from P(E | E ≤ e) (the bodies that break at e), and written to the record's
// fracture_energy when record_fracture_energy (as an impact load cell measures it); sizes may be
// empty for dimensional.
std::vector<T10Record> synthetic_t10(const tavares::Parameters &strength,
                                     tavares::T10Normalisation norm, double A, double b_prime,
                                     const std::vector<double> &sizes,
                                     const std::vector<double> &energies, int per_cell, double noise,
                                     std::uint64_t seed, bool record_fracture_energy = false);
// `per_group` particles per (size, energy/E50(size)) pair: E0 = P⁻¹(u; d), then impacts at e until
// breakage by the damage law (simulate_impacts). energy_factors multiply E50(d). With
// max_impacts > 0 the test stops there: a particle still whole is a censored row (broken false,
// impacts = max_impacts).
std::vector<RepeatedRecord> synthetic_repeated(const tavares::Parameters &strength, double gamma,
                                               const std::vector<double> &sizes,
                                               const std::vector<double> &energy_factors,
                                               int per_group, std::uint64_t seed,
                                               int max_impacts = 0);

}  // namespace crush::calibration

#endif
