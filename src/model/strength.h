// Strength of a body: the upper-truncated lognormal distribution of the specific fracture energy
// E (J/kg) of docs/model.md §3.2, with its size dependence E50(d) = E∞ [1 + (d0/d)^φ].
#ifndef CRUSH_MODEL_STRENGTH_H
#define CRUSH_MODEL_STRENGTH_H

#include "model/tavares_parameters.h"

namespace crush::tavares {

// E50(d) = E∞ [1 + (d0/d)^φ], the median fracture energy of bodies of size d (m), in J/kg.
// Throws std::invalid_argument for d ≤ 0.
double e50_of_size(const Parameters &parameters, double size);

// P(E) = ½[1 + erf((ln E* − ln E*50) / √(2σ²))], E* = E·Emax/(Emax − E), on 0 < E < Emax.
class StrengthDistribution {
 public:
  // Throws std::invalid_argument naming e50, emax_ratio or sigma2 when out of range.
  StrengthDistribution(double e50, double emax_ratio, double sigma2);
  // The distribution of bodies of the given size (m): E50 = e50_of_size(parameters, size).
  StrengthDistribution(const Parameters &parameters, double size);

  double e50() const { return e50_; }
  double emax() const { return emax_; }
  double sigma2() const { return sigma_ * sigma_; }

  double cdf(double e) const;       // P(E); 0 for E ≤ 0, 1 for E ≥ Emax
  double pdf(double e) const;       // dP/dE, 1/(J/kg); 0 outside (0, Emax)
  double quantile(double u) const;  // P⁻¹(u) in closed form, u ∈ (0, 1); throws otherwise
  // E50b(e) = P⁻¹(P(e)/2): median strength of the bodies that break at specific energy e
  // (docs/model.md §3.4).
  double e50b(double e) const;
  // Initial fracture energy of a body with strength quantile u (body_quantile()).
  double sample(double u) const { return quantile(u); }

 private:
  double standard_score(double e) const;  // z = (ln E* − ln E*50)/σ, for 0 < E < Emax

  double e50_;
  double emax_;
  double sigma_;  // √σ²
  double ln_e50_star_;
};

}  // namespace crush::tavares

#endif
