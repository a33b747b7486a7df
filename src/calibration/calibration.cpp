#include "calibration/calibration.h"

#include "model/body_random.h"
#include "model/damage.h"
#include "model/text.h"

#include <Eigen/Dense>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace crush::calibration {
namespace {

using tavares::Parameters;
using tavares::StrengthDistribution;
using tavares::T10Normalisation;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// χ²₁(0.95) / 2, the drop of the log-likelihood at the ends of a 95 % profile-likelihood interval
// (Boost's quantile gives the next double up; this literal keeps the intervals as they were).
constexpr double kChi2Half = 1.920729410347062;

// The standard normal 97.5 % quantile (1.95996...), for 95 % intervals.
double normal_quantile_975() {
  static const double z = boost::math::quantile(boost::math::normal(), 0.975);
  return z;
}

std::string number(double value) { return number_text(value, 6); }

using Objective = std::function<double(const std::vector<double> &)>;

// The local optimisers' stops: relative step in x, absolute change of the objective (a log-
// likelihood: far below what an interval can see). Their first step is a tenth of the search
// interval, at most 0.3 (a factor 1.35 in the log coordinates) and at least 1e-6.
constexpr double kXtolRel = 1e-10, kFtolAbs = 1e-11;
constexpr double kStepFraction = 0.1, kStepMost = 0.3, kStepLeast = 1e-6;
// What the optimiser sees where the objective is not finite: worse than any finite value.
constexpr double kNotFinite = 1e300;
// The strength objective at an energy at or above Emax, where the density is 0: a large penalty
// that still grows with E/Emax, so that the optimiser can walk back.
constexpr double kAboveEmaxPenalty = 1e6;
// ln of a density that underflows to 0 (the smallest double is about e^-744.4).
constexpr double kLogZeroDensity = -745.0;

// Bounded derivative-free minimisation (NLopt); x is the start and becomes the best point.
double minimise(nlopt::algorithm algorithm, const Objective &f, std::vector<double> &x,
                const std::vector<double> &lower, const std::vector<double> &upper, int &evaluations,
                int max_evaluations = 20000) {
  const unsigned n = static_cast<unsigned>(x.size());
  struct Context {
    const Objective *f;
    int *evaluations;
    unsigned n;
  } context{&f, &evaluations, n};
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(
      [](unsigned dim, const double *point, double *, void *data) {
        auto *c = static_cast<Context *>(data);
        ++*c->evaluations;
        const double value = (*c->f)(std::vector<double>(point, point + dim));
        return std::isfinite(value) ? value : kNotFinite;
      },
      &context);
  opt.set_xtol_rel(kXtolRel);
  opt.set_ftol_abs(kFtolAbs);
  opt.set_maxeval(max_evaluations);
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i)
    step[i] = std::max(kStepLeast, std::min(kStepFraction * (upper[i] - lower[i]), kStepMost));
  opt.set_initial_step(step);
  for (unsigned i = 0; i < n; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  double best = f(x);
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited &) {
    // x holds the best point found; precision is limited by rounding, not a failure.
  }
  return f(x);
}

// ---- strength: transformed coordinates θ (free of the positivity constraints) ----

double to_theta(int index, double value) {
  switch (index) {
    case kEInf: return std::log(value);
    case kD0: return std::log(value);
    case kPhi: return value;
    case kSigma2: return std::log(value);
    default: return std::log(value - 1.0);
  }
}

double from_theta(int index, double theta) {
  switch (index) {
    case kEInf: return std::exp(theta);
    case kD0: return std::exp(theta);
    case kPhi: return theta;
    case kSigma2: return std::exp(theta);
    default: return 1.0 + std::exp(theta);
  }
}

void set_strength(Parameters &p, int index, double value) {
  switch (index) {
    case kEInf: p.e_inf = value; break;
    case kD0: p.d0 = value; break;
    case kPhi: p.phi = value; break;
    case kSigma2: p.sigma2 = value; break;
    default: p.emax_ratio = value; break;
  }
}

double get_strength(const Parameters &p, int index) {
  switch (index) {
    case kEInf: return p.e_inf;
    case kD0: return p.d0;
    case kPhi: return p.phi;
    case kSigma2: return p.sigma2;
    default: return p.emax_ratio;
  }
}

// −ℓ with a finite penalty for energies at or above Emax (so that the optimiser can walk back).
double strength_objective(const Parameters &p, const std::vector<StrengthRecord> &data) {
  double sum = 0.0;
  for (const StrengthRecord &r : data) {
    const double e50 = tavares::e50_of_size(p, r.size);
    const double emax = p.emax_ratio * e50;
    if (r.energy >= emax) {
      sum += kAboveEmaxPenalty * (1.0 + r.energy / emax);
      continue;
    }
    const StrengthDistribution s(e50, p.emax_ratio, p.sigma2);
    const double density = s.pdf(r.energy);
    sum -= density > 0.0 ? std::log(density) : kLogZeroDensity;
  }
  return sum;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double student_t975(int dof) {
  if (dof < 1) return kNaN;
  return boost::math::quantile(boost::math::students_t(dof), 0.975);
}

}  // namespace

double kolmogorov_survival(double lambda) {
  if (lambda <= 0.0) return 1.0;
  if (lambda < 0.2) return 1.0;
  double sum = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += (k % 2 ? 2.0 : -2.0) * term;
    if (term < 1e-16) break;
  }
  return std::clamp(sum, 0.0, 1.0);
}

KsResult ks_uniform(std::vector<double> probabilities) {
  KsResult r;
  r.n = static_cast<int>(probabilities.size());
  if (r.n == 0) return r;
  std::sort(probabilities.begin(), probabilities.end());
  double d = 0.0;
  for (int i = 0; i < r.n; ++i) {
    const double f = probabilities[i];
    d = std::max({d, (i + 1.0) / r.n - f, f - static_cast<double>(i) / r.n});
  }
  r.statistic = d;
  const double sn = std::sqrt(static_cast<double>(r.n));
  r.p_value = kolmogorov_survival((sn + 0.12 + 0.11 / sn) * d);
  return r;
}

const std::array<std::string, kStrengthParameters> &strength_parameter_names() {
  static const std::array<std::string, kStrengthParameters> names = {"e_inf", "d0", "phi", "sigma2",
                                                                     "emax_ratio"};
  return names;
}

double strength_log_likelihood(const Parameters &parameters, const std::vector<StrengthRecord> &data) {
  double sum = 0.0;
  for (const StrengthRecord &r : data) {
    const StrengthDistribution s(parameters, r.size);
    const double density = s.pdf(r.energy);
    if (!(density > 0.0)) return -std::numeric_limits<double>::infinity();
    sum += std::log(density);
  }
  return sum;
}

namespace {

// The search box of the strength fit in θ (docs/calibration.md): wide enough that an optimum on
// it means the data do not determine the parameter, not a limit of the search.
constexpr double kLogEInfBelow = 8.0;   // E∞ from e^-8 of the weakest particle's energy ...
constexpr double kLogEInfAbove = 3.0;   // ... to e^3 of the strongest's
constexpr double kD0Below = 1e-4;       // d0 from 1e-4 of the smallest size ...
constexpr double kD0Above = 100.0;      // ... to 100 times the largest
constexpr double kPhiLow = 0.05, kPhiHigh = 8.0;
constexpr double kSigma2Low = 1e-5, kSigma2High = 20.0;
constexpr double kEmaxExcessLow = 1e-3, kEmaxExcessHigh = 1e4;  // Emax/E50 − 1
// The starting σ² from the spread of ln E*, kept in a range the optimiser leaves easily.
constexpr double kSigma2StartLow = 1e-4, kSigma2StartHigh = 10.0;
// The starting Emax/E50: 1.3 times the largest observed E/E50 (every particle below Emax), at least 3.
constexpr double kEmaxStartAbove = 1.3, kEmaxStartLeast = 3.0;
// Step of the central-difference Hessian in θ (log coordinates: 0.1 % of a value).
constexpr double kHessianStep = 1e-3;
// An optimum closer than this fraction of the search interval to an end is on the bound.
constexpr double kAtBound = 1e-6;

void check_strength_data(const std::vector<StrengthRecord> &data) {
  for (const StrengthRecord &r : data)
    if (!(r.size > 0.0) || !(r.energy > 0.0) || !std::isfinite(r.size) || !std::isfinite(r.energy))
      throw std::invalid_argument("strength fit: size and fracture energy must be finite and > 0 (size " +
                                  number(r.size) + " m, energy " + number(r.energy) + " J/kg" +
                                  (r.line ? ", line " + std::to_string(r.line) : std::string()) + ")");
}

// The held values, checked; d0 = 0 holds φ too (it does nothing then).
std::array<std::optional<double>, kStrengthParameters> checked_fixed(const StrengthFitOptions &options) {
  std::array<std::optional<double>, kStrengthParameters> fixed = options.fixed;
  for (int i = 0; i < kStrengthParameters; ++i) {
    if (!fixed[i]) continue;
    const double v = *fixed[i];
    const bool ok = i == kD0 || i == kPhi ? v >= 0.0 : (i == kEmaxRatio ? v > 1.0 : v > 0.0);
    if (!ok || !std::isfinite(v))
      throw std::invalid_argument("strength fit: fixed " + strength_parameter_names()[i] + " = " + number(v) +
                                  " is not allowed (e_inf, sigma2 > 0; d0, phi >= 0; emax_ratio > 1)");
  }
  if (fixed[kD0] && *fixed[kD0] == 0.0 && !fixed[kPhi]) fixed[kPhi] = 1.0;
  return fixed;
}

// The strength fit as a minimisation over the free parameters in θ.
struct StrengthProblem {
  const std::vector<StrengthRecord> &data;
  std::array<std::optional<double>, kStrengthParameters> fixed;
  std::map<double, std::vector<double>> by_size;  // size classes: records of exactly the same size
  std::vector<int> free;                          // StrengthIndex of each free parameter
  std::vector<double> lb, ub;                     // their search box in θ
  Parameters held;                                // limestone defaults with the fixed values

  int k() const { return static_cast<int>(free.size()); }
  Parameters full(const std::vector<double> &theta) const {
    Parameters q = held;
    for (int j = 0; j < k(); ++j) set_strength(q, free[j], from_theta(free[j], theta[j]));
    return q;
  }
  double objective(const std::vector<double> &theta) const { return strength_objective(full(theta), data); }
};

StrengthProblem strength_problem(const std::vector<StrengthRecord> &data, const StrengthFitOptions &options) {
  check_strength_data(data);
  StrengthProblem problem{data, checked_fixed(options), {}, {}, {}, {}, {}};
  const auto &fixed = problem.fixed;
  for (const StrengthRecord &r : data) problem.by_size[r.size].push_back(r.energy);
  const int size_law_free = !fixed[kEInf] + !fixed[kD0] + !fixed[kPhi];
  for (int i = 0; i < kStrengthParameters; ++i)
    if (!fixed[i]) problem.free.push_back(i);
  const int k = problem.k();
  if (static_cast<int>(problem.by_size.size()) < size_law_free)
    throw std::invalid_argument(
        "strength fit: " + std::to_string(problem.by_size.size()) + " size class(es) cannot determine " +
        std::to_string(size_law_free) +
        " free parameters of E50(d) = E∞[1 + (d0/d)^φ]; test at least that many sizes or fix some "
        "of e_inf, d0, phi");
  if (static_cast<int>(data.size()) < 2 * k + 2)
    throw std::invalid_argument("strength fit: " + std::to_string(data.size()) +
                                " particles are too few for " + std::to_string(k) +
                                " free parameters (at least " + std::to_string(2 * k + 2) + ")");
  double e_lo = data[0].energy, e_hi = data[0].energy;
  for (const StrengthRecord &r : data) e_lo = std::min(e_lo, r.energy), e_hi = std::max(e_hi, r.energy);
  const double d_min = problem.by_size.begin()->first, d_max = problem.by_size.rbegin()->first;
  std::vector<double> lower(kStrengthParameters), upper(kStrengthParameters);
  lower[kEInf] = std::log(e_lo) - kLogEInfBelow, upper[kEInf] = std::log(e_hi) + kLogEInfAbove;
  lower[kD0] = std::log(d_min * kD0Below), upper[kD0] = std::log(d_max * kD0Above);
  lower[kPhi] = kPhiLow, upper[kPhi] = kPhiHigh;
  lower[kSigma2] = std::log(kSigma2Low), upper[kSigma2] = std::log(kSigma2High);
  lower[kEmaxRatio] = std::log(kEmaxExcessLow), upper[kEmaxRatio] = std::log(kEmaxExcessHigh);
  for (int i : problem.free) problem.lb.push_back(lower[i]), problem.ub.push_back(upper[i]);
  for (int i = 0; i < kStrengthParameters; ++i)
    if (fixed[i]) set_strength(problem.held, i, *fixed[i]);
  return problem;
}

// A starting point for one (d0, φ): E∞ through the median of the largest class, Emax/E50 above the
// largest observed E/E50 and σ² from the spread of ln E*.
std::vector<double> strength_start(const StrengthProblem &problem, double d0, double phi) {
  const auto &fixed = problem.fixed;
  const double d_max = problem.by_size.rbegin()->first;
  const double median_largest = median_of(problem.by_size.rbegin()->second);
  Parameters q = problem.held;
  q.d0 = d0, q.phi = phi;
  q.e_inf = fixed[kEInf] ? *fixed[kEInf] : median_largest / (1.0 + std::pow(d0 / d_max, phi));
  double ratio_max = 1.0;
  for (const StrengthRecord &r : problem.data) ratio_max = std::max(ratio_max, r.energy / tavares::e50_of_size(q, r.size));
  q.emax_ratio = fixed[kEmaxRatio] ? *fixed[kEmaxRatio] : std::max(kEmaxStartLeast, kEmaxStartAbove * ratio_max);
  if (!fixed[kSigma2]) {
    double ss = 0.0;
    for (const StrengthRecord &r : problem.data) {
      const double e50 = tavares::e50_of_size(q, r.size), emax = q.emax_ratio * e50;
      const double z = std::log(r.energy / e50) + std::log((emax - e50) / (emax - r.energy));
      ss += z * z;
    }
    q.sigma2 = std::clamp(ss / problem.data.size(), kSigma2StartLow, kSigma2StartHigh);
  }
  std::vector<double> theta;
  for (int i : problem.free) theta.push_back(to_theta(i, get_strength(q, i)));
  return theta;
}

// The best θ: from options.start alone when given, else from a grid of 3 × 3 (d0, φ) starts
// (BOBYQA, then Nelder–Mead from where it stopped), polished by BOBYQA.
std::vector<double> strength_optimum(const StrengthProblem &problem, const StrengthFitOptions &options, int &evaluations) {
  const int k = problem.k();
  const double d_min = problem.by_size.begin()->first, d_max = problem.by_size.rbegin()->first;
  const Objective objective = [&](const std::vector<double> &theta) { return problem.objective(theta); };
  const auto &lb = problem.lb, &ub = problem.ub;
  std::vector<double> d0_starts = {0.1 * d_min, d_min, std::sqrt(d_min * d_max)};
  std::vector<double> phi_starts = {0.7, 1.5, 3.0};
  if (problem.fixed[kD0]) d0_starts = {*problem.fixed[kD0]};
  if (problem.fixed[kPhi]) phi_starts = {*problem.fixed[kPhi]};
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_theta;
  if (k == 0) d0_starts.clear();  // nothing to fit: the fixed values are evaluated as they are
  if (options.start && k > 0) {
    for (int i : problem.free) best_theta.push_back(to_theta(i, get_strength(*options.start, i)));
    for (int j = 0; j < k; ++j) best_theta[j] = std::clamp(best_theta[j], lb[j], ub[j]);
    minimise(nlopt::LN_BOBYQA, objective, best_theta, lb, ub, evaluations);
    best = minimise(nlopt::LN_NELDERMEAD, objective, best_theta, lb, ub, evaluations);
    d0_starts.clear();  // no other starts
  }
  for (double d0 : d0_starts)
    for (double phi : phi_starts) {
      std::vector<double> theta = strength_start(problem, d0, phi);
      double value = minimise(nlopt::LN_BOBYQA, objective, theta, lb, ub, evaluations);
      value = minimise(nlopt::LN_NELDERMEAD, objective, theta, lb, ub, evaluations);
      if (value < best) best = value, best_theta = theta;
    }
  if (k > 0) minimise(nlopt::LN_BOBYQA, objective, best_theta, lb, ub, evaluations);
  return best_theta;
}

// Observed information: the central-difference Hessian of −ℓ in θ at the optimum; the covariance
// is its inverse when it is positive definite (empty otherwise).
Eigen::MatrixXd strength_covariance(const StrengthProblem &problem, const std::vector<double> &best_theta) {
  const int k = problem.k();
  Eigen::MatrixXd hessian(k, k);
  const double h = kHessianStep;
  const double f0 = problem.objective(best_theta);
  for (int a = 0; a < k; ++a)
    for (int b = a; b < k; ++b) {
      auto at = [&](double da, double db) {
        std::vector<double> t = best_theta;
        t[a] += da, t[b] += db;
        return problem.objective(t);
      };
      const double value = a == b ? (at(h, 0) - 2.0 * f0 + at(-h, 0)) / (h * h)
                                  : (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4.0 * h * h);
      hessian(a, b) = hessian(b, a) = value;
    }
  const bool definite =
      k > 0 && Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hessian).eigenvalues().minCoeff() > 0.0;
  return definite ? Eigen::MatrixXd(hessian.inverse()) : Eigen::MatrixXd();
}

// Values, 95 % intervals (normal in θ, mapped back) and bound notes of every parameter.
void strength_estimates(const StrengthProblem &problem, const std::vector<double> &best_theta, StrengthFit &fit) {
  const auto &names = strength_parameter_names();
  const int k = problem.k();
  const Eigen::MatrixXd covariance = strength_covariance(problem, best_theta);
  const bool definite = covariance.size() > 0;
  if (k > 0 && !definite)
    fit.notes.push_back("the observed information is not positive definite: no confidence intervals "
                        "(the data do not determine every free parameter; fix some)");
  for (int i = 0; i < kStrengthParameters; ++i) {
    Estimate &e = fit.estimates[i];
    e.name = names[i];
    e.value = get_strength(fit.parameters, i);
    e.fixed = static_cast<bool>(problem.fixed[i]);
    e.low = e.high = e.value;
  }
  const double z = normal_quantile_975();
  for (int j = 0; j < k; ++j) {
    const int i = problem.free[j];
    const double lb = problem.lb[j], ub = problem.ub[j];
    Estimate &e = fit.estimates[i];
    const double span = kAtBound * (ub - lb);
    e.at_bound = best_theta[j] - lb < span || ub - best_theta[j] < span;
    if (e.at_bound)
      fit.notes.push_back(names[i] + " is at the bound of its search range (" +
                          number(from_theta(i, best_theta[j] - lb < span ? lb : ub)) + "): its interval is unreliable" +
                          (i == kEmaxRatio ? std::string("; the data do not show the upper truncation, "
                                                         "consider fixing emax_ratio")
                                           : std::string()));
    if (!definite) {
      e.low = e.high = kNaN;
      continue;
    }
    const double se = std::sqrt(covariance(j, j));
    e.low = from_theta(i, best_theta[j] - z * se);
    e.high = from_theta(i, best_theta[j] + z * se);
  }
}

// Goodness of fit: the fitted P(E; d) against each class, and all transforms pooled.
void strength_classes(const std::map<double, std::vector<double>> &by_size, StrengthFit &fit) {
  std::vector<double> pooled;
  for (auto &[size, energies] : by_size) {
    SizeClassFit c;
    c.size = size;
    c.n = static_cast<int>(energies.size());
    c.energies = energies;
    std::sort(c.energies.begin(), c.energies.end());
    c.median_data = median_of(energies);
    const StrengthDistribution s(fit.parameters, size);
    c.e50_model = s.e50();
    c.emax_model = s.emax();
    std::vector<double> u;
    for (double e : energies) u.push_back(s.cdf(e));
    pooled.insert(pooled.end(), u.begin(), u.end());
    c.ks = ks_uniform(u);
    fit.classes.push_back(std::move(c));
  }
  fit.pooled = ks_uniform(pooled);
}

}  // namespace

StrengthFit fit_strength(const std::vector<StrengthRecord> &data, const StrengthFitOptions &options) {
  const StrengthProblem problem = strength_problem(data, options);
  StrengthFit fit;
  const std::vector<double> best_theta = strength_optimum(problem, options, fit.evaluations);
  fit.parameters = problem.full(best_theta);
  fit.n = static_cast<int>(data.size());
  fit.free_parameters = problem.k();
  fit.log_likelihood = strength_log_likelihood(fit.parameters, data);
  fit.aic = 2.0 * problem.k() - 2.0 * fit.log_likelihood;
  strength_estimates(problem, best_theta, fit);
  strength_classes(problem.by_size, fit);
  return fit;
}

StrengthBootstrap bootstrap_strength(const StrengthFit &fit, const std::vector<StrengthRecord> &data,
                                     const StrengthFitOptions &options, int replicates,
                                     std::uint64_t seed) {
  if (replicates < 10) throw std::invalid_argument("strength bootstrap: at least 10 replicates are needed");
  StrengthBootstrap out;
  out.replicates = replicates;
  StrengthFitOptions replicate_options = options;
  replicate_options.start = fit.parameters;
  std::array<std::vector<double>, kStrengthParameters> values;
  int ks_reached = 0;
  for (int b = 0; b < replicates; ++b) {
    std::vector<StrengthRecord> sample = data;
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const StrengthDistribution s(fit.parameters, sample[i].size);
      sample[i].energy = s.quantile(body_quantile(seed, static_cast<std::uint64_t>(b) * data.size() + i, 1));
    }
    const StrengthFit f = fit_strength(sample, replicate_options);
    for (int i = 0; i < kStrengthParameters; ++i) values[i].push_back(f.estimates[i].value);
    ks_reached += f.pooled.statistic >= fit.pooled.statistic;
  }
  out.ks_p = (ks_reached + 1.0) / (replicates + 1.0);
  for (int i = 0; i < kStrengthParameters; ++i) {
    Estimate e = fit.estimates[i];
    if (!e.fixed) {
      std::vector<double> &v = values[i];
      std::sort(v.begin(), v.end());
      const auto percentile = [&](double q) {
        const double at = q * (v.size() - 1);
        const std::size_t lo = static_cast<std::size_t>(std::floor(at));
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (at - lo) * (v[hi] - v[lo]);
      };
      e.low = percentile(0.025), e.high = percentile(0.975);
    }
    out.estimates[i] = e;
  }
  return out;
}

// ---- t10 ---------------------------------------------------------------------------------------

T10Terms t10_terms(T10Normalisation norm, const Parameters &strength, const T10Record &record) {
  T10Terms terms;
  if (norm == T10Normalisation::dimensional) {
    terms.weights = {1.0};
    terms.x = {record.energy};
    return terms;
  }
  if (norm == T10Normalisation::fracture && record.fracture_energy > 0.0) {
    terms.weights = {1.0};
    terms.x = {record.energy / record.fracture_energy};
    return terms;
  }
  if (!(record.size > 0.0))
    throw std::invalid_argument("t10 normalisation " + tavares::to_string(norm) +
                                " needs the particle size (column size_m)" +
                                (record.line ? " on line " + std::to_string(record.line) : std::string()));
  const StrengthDistribution s(strength, record.size);
  if (norm == T10Normalisation::e50b) {
    terms.weights = {1.0};
    terms.x = {record.energy / s.e50b(record.energy)};
    return terms;
  }
  // fracture, no measured fracture energy: E_f ~ P(E | E ≤ e), E_f = P⁻¹(u P(e)), u ~ U(0, 1).
  const double p = s.cdf(record.energy);
  if (!(p > 0.0)) {
    terms.weights = {1.0};
    terms.x = {1.0};
    return terms;
  }
  using Rule = boost::math::quadrature::gauss<double, 20>;
  const auto &nodes = Rule::abscissa();
  const auto &weights = Rule::weights();
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (double sign : {-1.0, 1.0}) {
      const double u = 0.5 * (1.0 + sign * nodes[i]);
      terms.weights.push_back(0.5 * weights[i]);
      terms.x.push_back(record.energy / s.quantile(u * p));
    }
  return terms;
}

double t10_model(const T10Terms &terms, double A, double b_prime) {
  double sum = 0.0;
  for (std::size_t j = 0; j < terms.x.size(); ++j)
    sum += terms.weights[j] * -std::expm1(-b_prime * terms.x[j]);
  return A * sum;
}

namespace {

// The t10 search: A in [kAMin, 100] %, b′ such that b′ times the median x is in
// [kBxLow, kBxHigh] (from no curvature over the data to saturation at the weakest impact).
constexpr double kAMin = 1e-9, kAMax = 100.0;
constexpr double kBxLow = 1e-5, kBxHigh = 1e3;
constexpr int kProfileGrid = 400;  // points of ln b′ on which A is profiled out for the start

struct T10Problem {
  const std::vector<T10Record> &data;
  std::vector<T10Terms> terms;
  double lnb_lo = 0.0, lnb_hi = 0.0;
  int n() const { return static_cast<int>(data.size()); }
  double rss(double A, double b) const {
    double sum = 0.0;
    for (int i = 0; i < n(); ++i) {
      const double r = data[i].t10 - t10_model(terms[i], A, b);
      sum += r * r;
    }
    return sum;
  }
};

T10Problem t10_problem(const std::vector<T10Record> &data, T10Normalisation norm, const Parameters &strength) {
  if (data.size() < 3)
    throw std::invalid_argument("t10 fit: " + std::to_string(data.size()) +
                                " (energy, t10) pairs are too few for A and b' (at least 3)");
  T10Problem problem{data, {}};
  std::vector<double> xs;
  for (const T10Record &r : data) {
    if (!(r.energy > 0.0) || !(r.t10 >= 0.0 && r.t10 <= 100.0))
      throw std::invalid_argument("t10 fit: energy must be > 0 and t10 in [0, 100] %" +
                                  (r.line ? std::string(" (line ") + std::to_string(r.line) + ")" : ""));
    problem.terms.push_back(t10_terms(norm, strength, r));
    for (double x : problem.terms.back().x) xs.push_back(x);
  }
  const double x_median = median_of(xs);
  problem.lnb_lo = std::log(kBxLow / x_median), problem.lnb_hi = std::log(kBxHigh / x_median);
  return problem;
}

// The start {A, ln b′}: on a grid of ln b′, A by linear least squares (the model is linear in A).
std::vector<double> t10_start(const T10Problem &problem) {
  const auto profile = [&](double b, double &A) {
    double sy = 0.0, ff = 0.0;
    for (int i = 0; i < problem.n(); ++i) {
      const double f = t10_model(problem.terms[i], 1.0, b);
      sy += f * problem.data[i].t10, ff += f * f;
    }
    A = std::clamp(ff > 0.0 ? sy / ff : 1.0, kAMin, kAMax);
    return problem.rss(A, b);
  };
  double best = std::numeric_limits<double>::infinity(), best_lnb = 0.0, best_A = 1.0;
  for (int g = 0; g <= kProfileGrid; ++g) {
    const double lnb = problem.lnb_lo + (problem.lnb_hi - problem.lnb_lo) * g / static_cast<double>(kProfileGrid);
    double A;
    const double rss = profile(std::exp(lnb), A);
    if (rss < best) best = rss, best_lnb = lnb, best_A = A;
  }
  return {best_A, best_lnb};
}

// 95 % intervals from the covariance s²(JᵀJ)⁻¹, J = ∂t10/∂(A, b′), Student t with n − 2 dof;
// the predictions at the data.
void t10_intervals(const T10Problem &problem, T10Fit &fit) {
  const double A = fit.A.value, b = fit.b_prime.value;
  Eigen::MatrixXd J(fit.n, 2);
  for (int i = 0; i < fit.n; ++i) {
    const T10Terms &terms = problem.terms[i];
    double dA = 0.0, db = 0.0;
    for (std::size_t j = 0; j < terms.x.size(); ++j) {
      const double x = terms.x[j], w = terms.weights[j];
      dA += w * -std::expm1(-b * x);
      db += w * A * x * std::exp(-b * x);
    }
    J(i, 0) = dA, J(i, 1) = db;
    fit.predicted.push_back(t10_model(terms, A, b));
  }
  const double s2 = fit.rss / (fit.n - 2);
  const Eigen::Matrix2d jtj = J.transpose() * J;
  const double t = student_t975(fit.n - 2);
  if (std::abs(jtj.determinant()) > 1e-300 * std::max(1.0, jtj.norm())) {
    const Eigen::Matrix2d cov = s2 * jtj.inverse();
    if (cov(0, 0) >= 0.0 && cov(1, 1) >= 0.0) {
      fit.A.low = A - t * std::sqrt(cov(0, 0)), fit.A.high = A + t * std::sqrt(cov(0, 0));
      fit.b_prime.low = b - t * std::sqrt(cov(1, 1)), fit.b_prime.high = b + t * std::sqrt(cov(1, 1));
    }
  }
}

}  // namespace

T10Fit fit_t10(const std::vector<T10Record> &data, T10Normalisation norm, const Parameters &strength) {
  const T10Problem problem = t10_problem(data, norm, strength);
  T10Fit fit;
  fit.norm = norm;
  fit.n = problem.n();
  const Objective objective = [&](const std::vector<double> &v) { return problem.rss(v[0], std::exp(v[1])); };
  std::vector<double> v = t10_start(problem);
  int evaluations = 0;
  fit.rss = minimise(nlopt::LN_BOBYQA, objective, v, {kAMin, problem.lnb_lo}, {kAMax, problem.lnb_hi}, evaluations);
  const double A = v[0], b = std::exp(v[1]);
  double mean = 0.0;
  for (const T10Record &r : data) mean += r.t10 / fit.n;
  double tss = 0.0;
  for (const T10Record &r : data) tss += (r.t10 - mean) * (r.t10 - mean);
  fit.r2 = tss > 0.0 ? 1.0 - fit.rss / tss : kNaN;
  fit.rmse = std::sqrt(fit.rss / fit.n);
  fit.aic = fit.n * std::log(std::max(fit.rss, 1e-300) / fit.n) + 4.0;  // 2 parameters
  // On a bound: within rounding of the ends of the search.
  fit.A = {"A", A, kNaN, kNaN, false, A >= kAMax - 1e-9 || A <= 1e-8};
  fit.b_prime = {"b_prime", b, kNaN, kNaN, false, v[1] <= problem.lnb_lo + 1e-9 || v[1] >= problem.lnb_hi - 1e-9};
  t10_intervals(problem, fit);
  // One normalised energy: the data fix one point of the curve, not A and b' apart.
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const T10Terms &t : problem.terms)
    for (double x : t.x) x_min = std::min(x_min, x), x_max = std::max(x_max, x);
  if (x_max - x_min <= 1e-9 * x_max) {
    fit.A.low = fit.A.high = fit.b_prime.low = fit.b_prime.high = kNaN;
    fit.notes.push_back("A and b' are not determined by the data: every record has the same normalised energy (" +
                        number(x_min) + "), so every (A, b') whose curve passes through its t10 fits as well; "
                        "measure at two or more energies");
  }
  if (fit.A.at_bound)
    fit.notes.push_back("A is at its bound (" + number(A) + " %); A is limited to (0, 100]");
  if (fit.b_prime.at_bound)
    fit.notes.push_back("b' is at the bound of its search range: the energies do not reach the curve's knee");
  return fit;
}

// ---- damage --------------------------------------------------------------------------------------

std::vector<double> breakage_thresholds(double energy, double gamma, int k_max, double stop) {
  if (!(energy > 0.0) || !(gamma > 0.0))
    throw std::invalid_argument("breakage thresholds: energy and gamma must be > 0");
  std::vector<double> t;
  if (k_max < 1) return t;
  t.push_back(energy);
  const double a = 2.0 * gamma;
  const double ln_e = std::log(energy);
  while (static_cast<int>(t.size()) < k_max && t.back() < stop) {
    // A damage step at e from E gives D with e/E = r(D) = D^(5/2γ)(2γ + 5 − 5D)/(2γ) and
    // g(E) = E(1 − D) = e(1 − D)/r(D). Solve g(E) = T_prev for s = ln D, then E = e/r(D).
    const double ln_target = std::log(t.back());
    const auto ln_r = [&](double s) {
      const double d = std::exp(s);
      return 5.0 / a * s + std::log((a + 5.0 - 5.0 * d) / a);
    };
    const auto f = [&](double s) { return ln_e + std::log1p(-std::exp(s)) - ln_r(s) - ln_target; };
    double lo = a / 5.0 * (ln_e - ln_target - 1.0) - 1.0;
    while (f(lo) <= 0.0) lo *= 2.0;
    const double hi = std::log1p(-1e-15);
    std::uintmax_t iterations = 200;
    const auto bracket = boost::math::tools::toms748_solve(
        f, lo, hi, f(lo), f(hi), boost::math::tools::eps_tolerance<double>(), iterations);
    const double s = 0.5 * (bracket.first + bracket.second);
    t.push_back(energy * std::exp(-ln_r(s)));
  }
  return t;
}

double impacts_probability(const StrengthDistribution &strength, double energy, double gamma, int k) {
  if (k < 1) return 0.0;
  const std::vector<double> t = breakage_thresholds(energy, gamma, k, strength.emax());
  if (static_cast<int>(t.size()) < k) return 0.0;  // every body broke before impact k
  const double upper = strength.cdf(t[k - 1]);
  const double lower = k >= 2 ? strength.cdf(t[k - 2]) : 0.0;
  return std::max(0.0, upper - lower);
}

int simulate_impacts(double e0, double energy, double gamma, int k_max) {
  double e = e0;
  for (int k = 1; k <= k_max; ++k) {
    if (e <= energy) return k;
    e = tavares::next_fracture_energy(e, energy, gamma);
  }
  return k_max + 1;
}

namespace {

struct Group {
  double size, energy;
  std::map<int, int> counts;    // impacts to breakage → particles
  std::map<int, int> survived;  // impacts survived (censored rows) → particles
  int n = 0;
  int k_max() const {
    return std::max(counts.empty() ? 0 : counts.rbegin()->first,
                    survived.empty() ? 0 : survived.rbegin()->first);
  }
};

std::vector<Group> group_repeated(const std::vector<RepeatedRecord> &data) {
  std::map<std::pair<double, double>, Group> groups;
  for (const RepeatedRecord &r : data) {
    if (!(r.size > 0.0) || !(r.energy > 0.0) || r.impacts < 1)
      throw std::invalid_argument("gamma fit: size and energy must be > 0 and impacts >= 1" +
                                  (r.line ? std::string(" (line ") + std::to_string(r.line) + ")" : ""));
    Group &g = groups[{r.size, r.energy}];
    g.size = r.size, g.energy = r.energy;
    ++(r.broken ? g.counts : g.survived)[r.impacts];
    ++g.n;
  }
  std::vector<Group> out;
  for (auto &[key, g] : groups) out.push_back(g);
  return out;
}

// Probabilities of breakage at impact 1..k_max, and the tail beyond.
std::vector<double> impact_distribution(const StrengthDistribution &s, double energy, double gamma,
                                        int k_max) {
  const std::vector<double> t = breakage_thresholds(energy, gamma, k_max, s.emax());
  std::vector<double> p(k_max, 0.0);
  double previous = 0.0;
  for (int k = 0; k < k_max; ++k) {
    const double c = k < static_cast<int>(t.size()) ? s.cdf(t[k]) : 1.0;
    p[k] = std::max(0.0, c - previous);
    previous = std::max(previous, c);
  }
  return p;
}

double group_log_likelihood(const Group &g, const Parameters &strength, double gamma) {
  const StrengthDistribution s(strength, g.size);
  const std::vector<double> p = impact_distribution(s, g.energy, gamma, g.k_max());
  double sum = 0.0;
  for (const auto &[k, count] : g.counts) sum += count * std::log(std::max(p[k - 1], 1e-300));
  if (!g.survived.empty()) {
    double cumulative = 0.0;
    int k = 0;
    for (const auto &[n, count] : g.survived) {
      while (k < n) cumulative += p[k++];
      sum += count * std::log(std::max(1.0 - cumulative, 1e-300));
    }
  }
  return sum;
}

}  // namespace

double repeated_log_likelihood(double gamma, const Parameters &strength,
                               const std::vector<RepeatedRecord> &data) {
  double sum = 0.0;
  for (const Group &g : group_repeated(data)) sum += group_log_likelihood(g, strength, gamma);
  return sum;
}

namespace {

// γ is searched in [kGammaLow, kGammaHigh] (a very weak to a practically absent damage law), on a
// grid of kGammaGrid + 1 points of ln γ first.
constexpr double kGammaLow = 0.05, kGammaHigh = 200.0;
constexpr int kGammaGrid = 60;
// The model distribution of impacts to breakage is followed to at most this many impacts.
constexpr int kMostModelImpacts = 10000;
// Pearson χ² cells are merged until their expected count reaches this (the usual rule).
constexpr double kLeastExpected = 5.0;

// The maximum of ℓ(γ) and its 95 % profile-likelihood interval (notes where it reaches a bound).
void gamma_maximum(const std::vector<Group> &groups, const Parameters &strength, RepeatedFit &fit) {
  const auto loglik = [&](double ln_gamma) {
    double sum = 0.0;
    for (const Group &g : groups) sum += group_log_likelihood(g, strength, std::exp(ln_gamma));
    return sum;
  };
  const double lo = std::log(kGammaLow), hi = std::log(kGammaHigh);
  double best = -std::numeric_limits<double>::infinity(), best_x = 0.0;
  for (int i = 0; i <= kGammaGrid; ++i) {
    const double x = lo + (hi - lo) * i / static_cast<double>(kGammaGrid);
    const double l = loglik(x);
    if (l > best) best = l, best_x = x;
  }
  std::vector<double> x = {best_x};
  int evaluations = 0;
  const Objective objective = [&](const std::vector<double> &v) { return -loglik(v[0]); };
  best = -minimise(nlopt::LN_BOBYQA, objective, x, {lo}, {hi}, evaluations, 2000);
  const double ln_g = x[0];
  fit.log_likelihood = best;
  fit.aic = 2.0 - 2.0 * best;
  fit.gamma = {"gamma", std::exp(ln_g), kNaN, kNaN, false, ln_g <= lo + 1e-9 || ln_g >= hi - 1e-9};
  const double target = best - kChi2Half;
  const auto side = [&](double end) {
    const auto f = [&](double v) { return loglik(v) - target; };
    const double f_end = f(end);
    if (f_end > 0.0) {
      fit.notes.push_back("the 95 % interval of gamma reaches the search bound " + number(std::exp(end)));
      return std::exp(end);
    }
    std::uintmax_t iterations = 100;
    const auto r = boost::math::tools::toms748_solve(f, std::min(ln_g, end), std::max(ln_g, end),
                                                     end < ln_g ? f_end : f(ln_g), end < ln_g ? f(ln_g) : f_end,
                                                     boost::math::tools::eps_tolerance<double>(40), iterations);
    return std::exp(0.5 * (r.first + r.second));
  };
  fit.gamma.low = side(lo);
  fit.gamma.high = side(hi);
}

// The model's P(break at impact k), k = 1, 2, ..., up to where it is complete, and its mean.
std::vector<double> impacts_distribution(const Group &g, const StrengthDistribution &s, double gamma, double &mean) {
  const std::vector<double> t = breakage_thresholds(g.energy, gamma, kMostModelImpacts, s.emax());
  std::vector<double> p;
  double previous = 0.0;
  mean = 0.0;
  for (std::size_t k = 0; k < t.size() || previous < 1.0; ++k) {
    const double c = k < t.size() ? s.cdf(t[k]) : 1.0;
    p.push_back(std::max(0.0, c - previous));
    mean += (k + 1.0) * p.back();
    previous = std::max(previous, c);
    if (k >= t.size()) break;
  }
  return p;
}

// Expected and observed counts merged from the left to an expected count ≥ kLeastExpected.
void merge_cells(const std::vector<double> &expected, const std::vector<double> &observed, std::vector<double> &me,
                 std::vector<double> &mo) {
  double ae = 0.0, ao = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ae += expected[i], ao += observed[i];
    if (ae >= kLeastExpected) me.push_back(ae), mo.push_back(ao), ae = ao = 0.0;
  }
  if (ae > 0.0 || ao > 0.0) {
    if (me.empty()) me.push_back(ae), mo.push_back(ao);
    else me.back() += ae, mo.back() += ao;
  }
}

// The sums of the Pearson χ² over the groups that have cells.
struct Chi2Sum {
  double chi2 = 0.0;
  int cells = 0, groups = 0;
};

// Cells k = 1..k_obs and the tail k > k_obs (whole after N when censored at N), added to the sum.
void add_chi2_cells(const Group &g, const std::vector<double> &p, int k_obs, double survived_whole, Chi2Sum &sum) {
  std::vector<double> expected, observed;
  double tail = 1.0;
  for (int k = 1; k <= k_obs; ++k) {
    const double pk = k <= static_cast<int>(p.size()) ? p[k - 1] : 0.0;
    tail -= pk;
    expected.push_back(g.n * pk);
    const auto it = g.counts.find(k);
    observed.push_back(it == g.counts.end() ? 0.0 : it->second);
  }
  expected.push_back(g.n * std::max(0.0, tail));
  observed.push_back(survived_whole);
  std::vector<double> me, mo;
  merge_cells(expected, observed, me, mo);
  for (std::size_t i = 0; i < me.size(); ++i)
    if (me[i] > 0.0) sum.chi2 += (mo[i] - me[i]) * (mo[i] - me[i]) / me[i];
  sum.cells += static_cast<int>(me.size());
  ++sum.groups;
}

// One group's goodness of fit: observed vs model distribution of the impacts to breakage.
RepeatedGroup group_fit(const Group &g, const Parameters &strength, double gamma, std::vector<std::string> &notes,
                        Chi2Sum &chi2) {
  const StrengthDistribution s(strength, g.size);
  const int k_broken = g.counts.empty() ? 0 : g.counts.rbegin()->first;
  RepeatedGroup out;
  out.size = g.size, out.energy = g.energy, out.n = g.n;
  for (const auto &[n, count] : g.survived) out.survived += count;
  // Censored at one N with every breakage at or before it: the cells are k = 1..N and "whole
  // after N". Censored otherwise: no χ² cells for this group.
  const bool one_censoring = g.survived.size() == 1 && k_broken <= g.survived.begin()->first;
  if (one_censoring) out.censored_at = g.survived.begin()->first;
  const bool chi2_cells = g.survived.empty() || one_censoring;
  if (!chi2_cells)
    notes.push_back("group " + number(g.size) + " m, " + number(g.energy) +
                    " J/kg: censored at several impact counts, left out of the chi2 test");
  const int k_obs = one_censoring ? out.censored_at : std::max(k_broken, 1);
  double mean = 0.0;
  const std::vector<double> p = impacts_distribution(g, s, gamma, mean);
  double sum = 0.0;
  for (const auto &[k, count] : g.counts) sum += static_cast<double>(k) * count;
  if (one_censoring) {
    // Means of min(k, N).
    mean = 0.0;
    double cumulative = 0.0;
    for (int k = 1; k <= out.censored_at && k <= static_cast<int>(p.size()); ++k) mean += k * p[k - 1], cumulative += p[k - 1];
    mean += out.censored_at * std::max(0.0, 1.0 - cumulative);
    sum += static_cast<double>(out.censored_at) * out.survived;
  }
  out.mean_model = mean;
  out.mean_observed = g.survived.empty() || one_censoring ? sum / g.n : kNaN;
  const int k_plot = !g.survived.empty() ? g.survived.begin()->first
                                         : std::max(k_obs, std::min<int>(static_cast<int>(p.size()), 2 * k_obs));
  double cum_o = 0.0, cum_m = 0.0;
  for (int k = 1; k <= k_plot; ++k) {
    const auto it = g.counts.find(k);
    cum_o += it == g.counts.end() ? 0.0 : static_cast<double>(it->second) / g.n;
    cum_m += k <= static_cast<int>(p.size()) ? p[k - 1] : 0.0;
    out.observed_cumulative.push_back(cum_o);
    out.model_cumulative.push_back(std::min(1.0, cum_m));
  }
  if (chi2_cells) add_chi2_cells(g, p, k_obs, one_censoring ? out.survived : 0.0, chi2);
  return out;
}

}  // namespace

RepeatedFit fit_gamma(const std::vector<RepeatedRecord> &data, const Parameters &strength) {
  RepeatedFit fit;
  const std::vector<Group> groups = group_repeated(data);
  fit.n = static_cast<int>(data.size());
  if (fit.n < 3) throw std::invalid_argument("gamma fit: at least 3 particles are needed");
  bool any_repeated = false;
  for (const Group &g : groups) any_repeated = any_repeated || g.k_max() > 1 || !g.survived.empty();
  if (!any_repeated)
    throw std::invalid_argument("gamma fit: every particle broke at its first impact, so the data say "
                                "nothing about damage; test at a lower impact energy");
  gamma_maximum(groups, strength, fit);
  Chi2Sum chi2;
  for (const Group &g : groups) fit.groups.push_back(group_fit(g, strength, fit.gamma.value, fit.notes, chi2));
  fit.chi2 = chi2.chi2;
  fit.chi2_dof = chi2.cells - chi2.groups - 1;
  fit.chi2_p = fit.chi2_dof > 0 ? boost::math::cdf(boost::math::complement(boost::math::chi_squared(fit.chi2_dof), chi2.chi2))
                                : kNaN;
  if (fit.gamma.at_bound) fit.notes.push_back("gamma is at the bound of its search range [0.05, 200]");
  fit.notes.push_back("the gamma interval holds the strength parameters fixed at their values");
  return fit;
}

Estimate bootstrap_gamma(const RepeatedFit &fit, const std::vector<RepeatedRecord> &data,
                         const Parameters &strength, const std::vector<StrengthRecord> *strength_data,
                         const StrengthFitOptions &strength_options, int replicates, std::uint64_t seed) {
  if (replicates < 10) throw std::invalid_argument("gamma bootstrap: at least 10 replicates are needed");
  // The stop of each (size, energy) group: its one censoring count, else none.
  std::map<std::pair<double, double>, int> stop;
  for (const RepeatedGroup &g : fit.groups) stop[{g.size, g.energy}] = g.censored_at;
  StrengthFitOptions options = strength_options;
  options.start = strength;
  std::vector<double> values;
  for (int b = 0; b < replicates; ++b) {
    Parameters strength_b = strength;
    if (strength_data) {
      std::vector<StrengthRecord> sample = *strength_data;
      for (std::size_t i = 0; i < sample.size(); ++i)
        sample[i].energy = StrengthDistribution(strength, sample[i].size)
                               .quantile(body_quantile(seed, static_cast<std::uint64_t>(b) * sample.size() + i, 2));
      strength_b = fit_strength(sample, options).parameters;
    }
    std::vector<RepeatedRecord> sample = data;
    for (std::size_t i = 0; i < sample.size(); ++i) {
      RepeatedRecord &r = sample[i];
      const double e0 = StrengthDistribution(strength, r.size)
                            .quantile(body_quantile(seed, static_cast<std::uint64_t>(b) * sample.size() + i, 3));
      const int k = simulate_impacts(e0, r.energy, fit.gamma.value);
      const int n_stop = stop[{r.size, r.energy}];
      r.broken = !(n_stop > 0 && k > n_stop);
      r.impacts = r.broken ? k : n_stop;
    }
    try {
      values.push_back(fit_gamma(sample, strength_b).gamma.value);
    } catch (const std::invalid_argument &) {
      // a replicate in which every particle broke at once says nothing about γ: left out
    }
  }
  if (values.size() < 10) throw std::invalid_argument("gamma bootstrap: too few replicates could be fitted");
  std::sort(values.begin(), values.end());
  const auto percentile = [&](double q) {
    const double at = q * (values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (at - lo) * (values[hi] - values[lo]);
  };
  Estimate e = fit.gamma;
  e.low = percentile(0.025), e.high = percentile(0.975);
  return e;
}

// ---- synthetic data ----------------------------------------------------------------------------

namespace {

double normal_draw(BodyRng &rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

std::vector<StrengthRecord> synthetic_strength(const Parameters &parameters,
                                               const std::vector<double> &sizes, int per_class,
                                               std::uint64_t seed) {
  std::vector<StrengthRecord> data;
  std::uint64_t row = 0;
  for (double size : sizes) {
    const StrengthDistribution s(parameters, size);
    for (int i = 0; i < per_class; ++i, ++row)
      data.push_back({size, s.quantile(body_quantile(seed, row, 0)), 0});
  }
  return data;
}

std::vector<T10Record> synthetic_t10(const Parameters &strength, T10Normalisation norm, double A,
                                     double b_prime, const std::vector<double> &sizes,
                                     const std::vector<double> &energies, int per_cell, double noise,
                                     std::uint64_t seed, bool record_fracture_energy) {
  std::vector<T10Record> data;
  const std::vector<double> size_list = sizes.empty() ? std::vector<double>{0.0} : sizes;
  std::uint64_t row = 0;
  for (double size : size_list)
    for (double e : energies)
      for (int i = 0; i < per_cell; ++i, ++row) {
        BodyRng rng(seed, row, 0, RandomStream::fragments);
        double x = e, fracture_energy = 0.0;
        if (norm != T10Normalisation::dimensional) {
          const StrengthDistribution s(strength, size);
          if (norm == T10Normalisation::e50b) {
            x = e / s.e50b(e);
          } else {
            const double p = s.cdf(e);
            fracture_energy = p > 0.0 ? s.quantile(rng.uniform() * p) : e;
            x = e / fracture_energy;
          }
        }
        const double t = A * -std::expm1(-b_prime * x) + noise * normal_draw(rng);
        data.push_back({e, std::clamp(t, 0.0, 100.0), size, record_fracture_energy ? fracture_energy : 0.0, 0});
      }
  return data;
}

std::vector<RepeatedRecord> synthetic_repeated(const Parameters &strength, double gamma,
                                               const std::vector<double> &sizes,
                                               const std::vector<double> &energy_factors,
                                               int per_group, std::uint64_t seed, int max_impacts) {
  std::vector<RepeatedRecord> data;
  std::uint64_t row = 0;
  for (double size : sizes) {
    const StrengthDistribution s(strength, size);
    for (double factor : energy_factors) {
      const double e = factor * s.e50();
      for (int i = 0; i < per_group; ++i, ++row) {
        const double e0 = s.quantile(body_quantile(seed, row, 0));
        const int k = simulate_impacts(e0, e, gamma);
        if (max_impacts > 0 && k > max_impacts)
          data.push_back({size, e, max_impacts, 0, false});
        else
          data.push_back({size, e, k, 0, true});
      }
    }
  }
  return data;
}

}  // namespace crush::calibration
