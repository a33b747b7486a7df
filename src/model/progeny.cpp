#include "model/progeny.h"
#include "model/text.h"

#include <boost/math/special_functions/beta.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace crush::tavares {
namespace {

std::string number(double value) { return number_text(value, 12); }

void require_positive(const std::string &what, double value, const std::string &unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument("tavares: " + what + " = " + number(value) + unit +
                                " is not allowed; it must be finite and > 0");
}

// Neumaier's compensated sum: exact to about one rounding of the total.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

}  // namespace

double t10(double e_cb, double e_hat, double A, double b_prime) {
  if (!(e_cb >= 0.0) || !std::isfinite(e_cb))
    throw std::invalid_argument("tavares: breakage energy e_cb = " + number(e_cb) +
                                " J/kg is not allowed; it must be finite and >= 0");
  require_positive("normalising energy of t10", e_hat, " J/kg");
  return A * -std::expm1(-b_prime * e_cb / e_hat);
}

double breakage_t10(const Parameters &parameters, const StrengthDistribution &strength, double e_cb,
                    double fracture_energy) {
  switch (parameters.t10_norm) {
    case T10Normalisation::e50b: return t10(e_cb, strength.e50b(e_cb), parameters.A, parameters.b_prime);
    case T10Normalisation::fracture: return t10(e_cb, fracture_energy, parameters.A, parameters.b_prime);
    default: return t10(e_cb, 1.0, parameters.A, parameters.b_prime);  // b' in kg/J
  }
}

ProgenyCurve::ProgenyCurve(ProgenyFamily family, double t10, const std::vector<BetaRow> &beta_table)
    : family_(family), t10_(t10) {
  if (!(t10 > 0.0 && t10 <= 100.0))
    throw std::invalid_argument("tavares: t10 = " + number(t10) +
                                " % is not allowed for a progeny curve; t10 must be in (0, 100]");
  if (family == ProgenyFamily::gaudin_schumann) exponent_ = std::log10(100.0 / t10);
  if (family != ProgenyFamily::beta) return;

  validate_beta_table(beta_table);
  bool has_t10 = false;
  for (const BetaRow &row : beta_table) {
    points_.push_back(
        {-std::log(row.n), 100.0 * boost::math::ibeta(row.alpha, row.beta, t10 / 100.0)});
    has_t10 = has_t10 || row.n == 10.0;
  }
  if (!has_t10) points_.push_back({-std::log(10.0), t10});
  points_.push_back({0.0, 100.0});
  std::sort(points_.begin(), points_.end(),
            [](const Point &a, const Point &b) { return a.ln_y < b.ln_y; });
  for (size_t i = 0; i + 1 < points_.size(); ++i)
    if (points_[i].passing > points_[i + 1].passing)
      throw std::invalid_argument("tavares: beta table gives t_n = " + number(points_[i].passing) +
                                  " % at n = " + number(std::exp(-points_[i].ln_y)) +
                                  " above t_n = " + number(points_[i + 1].passing) +
                                  " % at n = " + number(std::exp(-points_[i + 1].ln_y)) +
                                  " for t10 = " + number(t10) + " %; t_n must not increase with n");
  const Point &finest = points_[0], &next = points_[1];
  exponent_ = finest.passing > 0.0 && next.passing > finest.passing
                  ? std::log(next.passing / finest.passing) / (next.ln_y - finest.ln_y)
                  : 1.0;
}

ProgenyCurve::ProgenyCurve(const Parameters &parameters, double t10)
    : ProgenyCurve(parameters.progeny, t10, parameters.beta_table) {}

double ProgenyCurve::passing_relative(double y) const {
  if (!(y > 0.0)) return 0.0;
  if (y >= 1.0) return 100.0;
  switch (family_) {
    case ProgenyFamily::linear:
      return std::min(100.0, 10.0 * t10_ * y);
    case ProgenyFamily::gaudin_schumann:
      return 100.0 * std::pow(y, exponent_);
    case ProgenyFamily::beta:
      break;
  }
  const double ln_y = std::log(y);
  if (ln_y <= points_.front().ln_y)
    return points_.front().passing * std::exp(exponent_ * (ln_y - points_.front().ln_y));
  const auto upper = std::upper_bound(points_.begin(), points_.end(), ln_y,
                                      [](double v, const Point &p) { return v < p.ln_y; });
  const Point &b = *upper, &a = *(upper - 1);
  return a.passing + (b.passing - a.passing) * (ln_y - a.ln_y) / (b.ln_y - a.ln_y);
}

double ProgenyCurve::top_passing() const {
  return family_ == ProgenyFamily::linear ? std::min(100.0, 10.0 * t10_) : 100.0;
}

std::vector<double> FinesRecord::bin_masses() const {
  std::vector<double> masses(passing.size());
  for (size_t j = 0; j < passing.size(); ++j)
    masses[j] = mass * (passing[j] - (j > 0 ? passing[j - 1] : 0.0)) / 100.0;
  return masses;
}

double sphere_equivalent_size(double mass, double density) {
  return std::cbrt(6.0 * mass / (M_PI * density));
}

FragmentSample sample_fragments(double parent_mass, double parent_size, double density,
                                const ProgenyCurve &curve, double min_size, BodyRng &rng,
                                double jitter, int fines_bins) {
  require_positive("parent mass", parent_mass, " kg");
  require_positive("parent size", parent_size, " m");
  require_positive("density", density, " kg/m^3");
  if (!(min_size > 0.0 && min_size < parent_size))
    throw std::invalid_argument("tavares: min_size = " + number(min_size) +
                                " m is not allowed for a parent of size " + number(parent_size) +
                                " m; min_size must be in (0, parent size)");
  if (!(jitter >= 0.0 && jitter <= 1.0))
    throw std::invalid_argument("tavares: fragment size jitter = " + number(jitter) +
                                " is not allowed; it must be in [0, 1]");
  if (fines_bins < 1)
    throw std::invalid_argument("tavares: fines bins = " + std::to_string(fines_bins) +
                                " is not allowed; it must be >= 1");

  const double k = density * M_PI / (6.0 * parent_mass);  // mass fraction w(s) = k s³
  const auto fraction_passing = [&](double s) { return curve.passing(s, parent_size) / 100.0; };
  const double c_fines = fraction_passing(min_size);

  FragmentSample sample;
  std::vector<Fragment> fine_pieces;  // cut below min_size: they join the fines
  const auto keep = [&](double mass) {
    const Fragment piece{mass, sphere_equivalent_size(mass, density)};
    (piece.size >= min_size ? sample.fragments : fine_pieces).push_back(piece);
  };

  double c = std::max(c_fines, curve.top_passing() / 100.0);
  if (c < 1.0) keep((1.0 - c) * parent_mass);  // the residue: the mass that passes no size below L

  boost::math::tools::eps_tolerance<double> tolerance;
  while (c > c_fines) {
    const double remaining = c - c_fines;
    const double theta = 0.5 + jitter * (rng.uniform() - 0.5);
    const auto g = [&](double s) { return fraction_passing(s) + theta * k * s * s * s - c; };
    const double g_min = g(min_size);
    if (g_min >= 0.0) {  // less than a min_size fragment is left
      fine_pieces.push_back(
          {remaining * parent_mass, sphere_equivalent_size(remaining * parent_mass, density)});
      break;
    }
    std::uintmax_t iterations = 100;
    const auto bracket = boost::math::tools::toms748_solve(g, min_size, parent_size, g_min,
                                                           g(parent_size), tolerance, iterations);
    const double s = 0.5 * (bracket.first + bracket.second);
    const double w = k * s * s * s;
    if (w >= remaining) {  // the last fragment takes what is left
      keep(remaining * parent_mass);
      break;
    }
    sample.fragments.push_back({w * parent_mass, s});
    c -= w;
  }

  std::sort(sample.fragments.begin(), sample.fragments.end(),
            [](const Fragment &a, const Fragment &b) { return a.size > b.size; });
  CompensatedSum resolved;
  for (const Fragment &f : sample.fragments) resolved.add(f.mass);
  double fines_mass = parent_mass - resolved.value();
  if (fines_mass < 0.0) {  // rounding only: take it from the smallest fragment
    sample.fragments.back().mass += fines_mass;
    fines_mass = 0.0;
  }

  FinesRecord &fines = sample.fines;
  fines.mass = fines_mass;
  for (int j = 1; j <= fines_bins; ++j) {
    const double edge = j == fines_bins ? min_size : min_size * j / fines_bins;
    double finer = parent_mass * fraction_passing(edge);
    for (const Fragment &piece : fine_pieces)
      if (piece.size <= edge) finer += piece.mass;
    fines.sizes.push_back(edge);
    fines.passing.push_back(
        j == fines_bins || fines_mass <= 0.0 ? 100.0 : std::min(100.0, 100.0 * finer / fines_mass));
  }
  return sample;
}

double realised_curve_deviation(const FragmentSample &sample, const ProgenyCurve &curve,
                                double parent_mass, double parent_size, double min_size,
                                double max_size) {
  const bool whole = !(max_size > 0.0) || max_size >= parent_size;
  // F just below and at each step, ascending in size; fines count below every x ≥ min_size.
  double finer = sample.fines.mass;
  double deviation = std::abs(100.0 * finer / parent_mass - curve.passing(min_size, parent_size));
  for (auto f = sample.fragments.rbegin(); f != sample.fragments.rend(); ++f) {
    if (!whole && f->size >= max_size) break;
    const double p = curve.passing(f->size, parent_size);
    deviation = std::max(deviation, std::abs(100.0 * finer / parent_mass - p));
    finer += f->mass;
    deviation = std::max(deviation, std::abs(100.0 * finer / parent_mass - p));
  }
  const double p_end = whole ? curve.top_passing() : curve.passing(max_size, parent_size);
  return std::max(deviation, std::abs(100.0 * finer / parent_mass - p_end));
}

}  // namespace crush::tavares
