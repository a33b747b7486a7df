#include "model/damage.h"
#include "model/text.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace crush::tavares {
namespace {

std::string number(double value) { return number_text(value, 17); }

}  // namespace

double damage_rhs(double damage, double ratio, double gamma) {
  return std::pow(2.0 * gamma * ratio / (2.0 * gamma - 5.0 * damage + 5.0), 0.4 * gamma);
}

double solve_damage(double ratio, double gamma) {
  if (!(gamma > 0.0) || !std::isfinite(gamma))
    throw std::invalid_argument("tavares: gamma = " + number(gamma) +
                                " is not allowed; gamma must be finite and > 0");
  if (!(ratio >= 0.0 && ratio < 1.0))
    throw std::invalid_argument("tavares: damage ratio e_c/E = " + number(ratio) +
                                " is not allowed; it must be in [0, 1) (a ratio >= 1 is breakage)");
  if (ratio == 0.0) return 0.0;
  // f(D) = D − rhs(D) is concave on [0, 1] with f(0) < 0 < f(1) = 1 − ratio^(2γ/5): one root.
  const auto f = [ratio, gamma](double d) { return d - damage_rhs(d, ratio, gamma); };
  const double f0 = f(0.0);
  const double f1 = 1.0 - std::pow(ratio, 0.4 * gamma);
  if (f0 == 0.0) return 0.0;  // rhs(0) underflows for tiny ratios: D* is below the smallest double
  std::uintmax_t iterations = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      f, 0.0, 1.0, f0, f1, boost::math::tools::eps_tolerance<double>(), iterations);
  // Of the two ends of the final bracket, take the one with the smaller residual.
  return std::abs(f(bracket.first)) <= std::abs(f(bracket.second)) ? bracket.first : bracket.second;
}

double next_fracture_energy(double fracture_energy, double e_c, double gamma, double e_min) {
  if (!(fracture_energy > 0.0) || !std::isfinite(fracture_energy))
    throw std::invalid_argument("tavares: fracture energy " + number(fracture_energy) +
                                " J/kg is not allowed; it must be finite and > 0");
  if (!(e_c < e_min) && !(e_c < fracture_energy))
    throw std::invalid_argument("tavares: loading energy e_c = " + number(e_c) +
                                " J/kg reaches the fracture energy " + number(fracture_energy) +
                                " J/kg: that is breakage, not damage");
  if (!(e_c >= e_min)) return fracture_energy;
  return fracture_energy * (1.0 - solve_damage(e_c / fracture_energy, gamma));
}

}  // namespace crush::tavares
