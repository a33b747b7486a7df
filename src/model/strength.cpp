#include "model/strength.h"
#include "model/text.h"

#include <boost/math/special_functions/erf.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace crush::tavares {
namespace {

std::string number(double value) { return number_text(value, 17); }

}  // namespace

double e50_of_size(const Parameters &parameters, double size) {
  if (!(size > 0.0) || !std::isfinite(size))
    throw std::invalid_argument("tavares: body size " + number(size) +
                                " m is not allowed for E50(d); the size must be finite and > 0");
  return parameters.e_inf * (1.0 + std::pow(parameters.d0 / size, parameters.phi));
}

StrengthDistribution::StrengthDistribution(double e50, double emax_ratio, double sigma2)
    : e50_(e50), emax_(emax_ratio * e50), sigma_(std::sqrt(sigma2)) {
  if (!(e50 > 0.0) || !std::isfinite(e50))
    throw std::invalid_argument("tavares: e50 = " + number(e50) +
                                " J/kg is not allowed; E50 must be finite and > 0");
  if (!(emax_ratio > 1.0) || !std::isfinite(emax_ratio))
    throw std::invalid_argument("tavares: emax_ratio = " + number(emax_ratio) +
                                " is not allowed; emax_ratio must be finite and > 1");
  if (!(sigma2 > 0.0) || !std::isfinite(sigma2))
    throw std::invalid_argument("tavares: sigma2 = " + number(sigma2) +
                                " is not allowed; sigma2 must be finite and > 0");
  // E*50 = E50·Emax/(Emax − E50) = E50·r/(r − 1)
  ln_e50_star_ = std::log(e50) + std::log(emax_ratio / (emax_ratio - 1.0));
}

StrengthDistribution::StrengthDistribution(const Parameters &parameters, double size)
    : StrengthDistribution(e50_of_size(parameters, size), parameters.emax_ratio,
                           parameters.sigma2) {}

double StrengthDistribution::standard_score(double e) const {
  // (ln E* − ln E*50)/σ written as ln(E/E50) + ln((Emax − E50)/(Emax − E)): exactly 0 at E50
  return (std::log(e / e50_) + std::log((emax_ - e50_) / (emax_ - e))) / sigma_;
}

double StrengthDistribution::cdf(double e) const {
  if (!(e > 0.0)) return 0.0;
  if (e >= emax_) return 1.0;
  const double z = standard_score(e);
  return 0.5 * boost::math::erfc(-z / std::sqrt(2.0));  // erfc keeps the lower tail exact
}

double StrengthDistribution::pdf(double e) const {
  if (!(e > 0.0) || e >= emax_) return 0.0;
  const double z = standard_score(e);
  constexpr double inv_sqrt_2pi = 0.398942280401432677939946059934;
  // dP/dE = φ(z)/σ · d ln E*/dE with d ln E*/dE = Emax / (E (Emax − E))
  return inv_sqrt_2pi * std::exp(-0.5 * z * z) / sigma_ * emax_ / (e * (emax_ - e));
}

double StrengthDistribution::quantile(double u) const {
  if (!(u > 0.0 && u < 1.0))
    throw std::invalid_argument("tavares: strength quantile u = " + number(u) +
                                " is not allowed; u must be in (0, 1)");
  // Standard normal quantile through the inverse complementary error function, taken on the
  // nearer tail so that neither 2u − 1 nor 1 − u loses digits.
  const double z = u < 0.5 ? -std::sqrt(2.0) * boost::math::erfc_inv(2.0 * u)
                           : std::sqrt(2.0) * boost::math::erfc_inv(2.0 * (1.0 - u));
  const double e_star = std::exp(ln_e50_star_ + sigma_ * z);
  return emax_ / (1.0 + emax_ / e_star);  // E = E*·Emax/(Emax + E*)
}

double StrengthDistribution::e50b(double e) const {
  if (!(e > 0.0) || !std::isfinite(e))
    throw std::invalid_argument("tavares: breakage energy " + number(e) +
                                " J/kg is not allowed for E50b; it must be finite and > 0");
  const double p = cdf(e);
  return p > 0.0 ? quantile(0.5 * p) : e;  // P(e) underflows only far below E50: e bounds E50b
}

}  // namespace crush::tavares
