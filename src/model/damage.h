// Cumulative damage of a body by sub-critical loading cycles (docs/model.md §3.3):
//   D* = [ (2γ / (2γ − 5D* + 5)) · (e_c / E_{n−1}) ]^(2γ/5),   E_n = E_{n−1} (1 − D*).
#ifndef CRUSH_MODEL_DAMAGE_H
#define CRUSH_MODEL_DAMAGE_H

namespace crush::tavares {

// Right-hand side of the damage equation, [2γ r / (2γ − 5D + 5)]^(2γ/5); its fixed point is D*.
double damage_rhs(double damage, double ratio, double gamma);

// D* for ratio = e_c / E_{n−1} ∈ [0, 1), found by bracketing (TOMS 748 on [0, 1], where
// D − rhs(D) changes sign exactly once) to machine precision; 0 at ratio 0. Throws
// std::invalid_argument for ratio ≥ 1 (that is breakage, not damage), ratio < 0 or γ ≤ 0.
double solve_damage(double ratio, double gamma);

// E_n after a loading cycle of peak specific energy e_c on a body of fracture energy E_{n−1}
// (J/kg): E_{n−1}(1 − D*) for e_min ≤ e_c < E_{n−1}, unchanged for e_c < e_min. Throws
// std::invalid_argument for e_c ≥ E_{n−1} (breakage) or E_{n−1} ≤ 0.
double next_fracture_energy(double fracture_energy, double e_c, double gamma, double e_min = 0.0);

}  // namespace crush::tavares

#endif
