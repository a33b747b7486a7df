// What a breaking body turns into (docs/model.md §3.4–3.7): t10 from the breakage energy, the
// progeny cumulative passing curve P(x) built from t10, and a sample of fragment masses and sizes
// that follows P(x) and adds up exactly to the parent mass, with the fragments below min_size
// gathered into one fines record.
//
// A fragment's size is its sphere-equivalent diameter d = (6 m / (π ρ))^(1/3).
#ifndef CRUSH_MODEL_PROGENY_H
#define CRUSH_MODEL_PROGENY_H

#include "model/body_random.h"
#include "model/strength.h"
#include "model/tavares_parameters.h"

#include <vector>

namespace crush::tavares {

// t10 = A [1 − exp(−b′ e_cb / Ê)] in %, e_cb the specific energy at breakage, Ê the normalising
// energy (J/kg), A in %, b′ dimensionless.
double t10(double e_cb, double e_hat, double A, double b_prime);

// t10 of a body of fracture energy E_{n−1} that breaks at e_cb, with Ê chosen by
// parameters.t10_norm: E50b(e_cb) of the body's strength distribution, or E_{n−1} itself.
double breakage_t10(const Parameters &parameters, const StrengthDistribution &strength, double e_cb,
                    double fracture_energy);

// Cumulative mass % passing size x of the progeny of a parent of size L (docs/model.md §3.5), as a
// function of y = x / L. Every family gives 100 % at y ≥ 1: no fragment is larger than its parent.
//   linear:          P = min(100, 10 t10 y)                 (jumps to 100 at y = 1 when t10 < 10)
//   gaudin-schumann: P = 100 y^m, m = log10(100 / t10)
//   beta:            t_n = 100 I_{t10/100}(α_n, β_n) at y = 1/n, plus (1, 100) and, when the table
//                    has no n = 10, (1/10, t10); linear in ln y between the points, below the
//                    finest point the power law through the two finest points.
class ProgenyCurve {
 public:
  // Throws std::invalid_argument for t10 ∉ (0, 100], a malformed beta table, or a table whose t_n
  // at this t10 are not monotone in n (the curve must not decrease with size).
  ProgenyCurve(ProgenyFamily family, double t10, const std::vector<BetaRow> &beta_table = {});
  ProgenyCurve(const Parameters &parameters, double t10);

  double passing(double x, double parent_size) const { return passing_relative(x / parent_size); }
  double passing_relative(double y) const;
  // lim P(y) for y → 1⁻: 100 except for `linear` with t10 < 10. The rest, 100 − top_passing(), is
  // the mass of the unbroken residue: no fragment can be coarser than the parent.
  double top_passing() const;
  double t10() const { return t10_; }
  ProgenyFamily family() const { return family_; }

 private:
  struct Point {
    double ln_y;
    double passing;
  };
  ProgenyFamily family_;
  double t10_;
  double exponent_ = 0.0;      // m of gaudin-schumann; slope of the fine tail of beta
  std::vector<Point> points_;  // beta only, ln y increasing, last (0, 100)
};

struct Fragment {
  double mass;  // kg
  double size;  // sphere-equivalent diameter, m
};

// The fragments below min_size, not simulated (docs/model.md §3.7): their total mass and their size
// distribution as a cumulative curve on bins of equal width min_size / bins.
struct FinesRecord {
  double mass = 0.0;            // kg
  std::vector<double> sizes;    // upper edges of the bins, increasing, the last is min_size (m)
  std::vector<double> passing;  // cumulative % of the fines mass finer than sizes[j]; the last 100
  std::vector<double> bin_masses() const;  // mass in each bin (kg); sums to mass
};

struct FragmentSample {
  std::vector<Fragment> fragments;  // each ≥ min_size, largest first
  FinesRecord fines;
};

// d = (6 m / (π ρ))^(1/3)
double sphere_equivalent_size(double mass, double density);

// Cuts a parent of mass M (kg), size L (m) and density ρ (kg/m³) into fragments following P(x).
// Walks down the cumulative mass axis from the top: the next fragment takes the mass interval
// [c − w, c], w = ρπs³/(6M) its mass fraction, its size s solving P(s)/100 = c − θ w(s) with
// θ = 0.5 + jitter (u − 0.5), u uniform from rng. So every size lies in its own quantile interval
// and the realised curve F(x) leaves P(x) by at most max(θ, 1 − θ) of the mass fraction of the one
// fragment straddling P(x); since F jumps by w_max at the largest fragment and P is continuous,
// sup|F − P| ≥ w_max/2 for any sample, and the midpoint rule (jitter 0) reaches that optimum.
// The default jitter 0.5 keeps the product random at E[max(θ, 1 − θ)] = 0.625 w_max (bench/
// progeny_accuracy measures both); jitter 1 lets a small θ at the top make one giant fragment.
// The mass not passing L⁻ (linear with t10 < 10) becomes one residue fragment; the mass passing
// min_size, and whatever is cut smaller than min_size, goes to the fines. The fines mass is M minus
// the compensated sum of the fragment masses, so fragments and fines add up to M to rounding.
// Throws std::invalid_argument for non-positive M, L or ρ, min_size ∉ (0, L), jitter ∉ [0, 1] or
// fines_bins < 1.
FragmentSample sample_fragments(double parent_mass, double parent_size, double density,
                                const ProgenyCurve &curve, double min_size, BodyRng &rng,
                                double jitter = 0.5, int fines_bins = 10);

// sup over x ∈ [min_size, max_size) of |F(x) − P(x)| in %, F the realised cumulative mass %
// passing x (fines included), P the curve; max_size ≤ 0 means the parent size L. The supremum of
// a step function against a monotone curve is reached at the steps, so it is evaluated exactly
// there.
double realised_curve_deviation(const FragmentSample &sample, const ProgenyCurve &curve,
                                double parent_mass, double parent_size, double min_size,
                                double max_size = 0.0);

}  // namespace crush::tavares

#endif
