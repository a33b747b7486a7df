// Trend, peak, difference and power statistics of ordered cases (statistics.h).
#include "model/statistics.h"

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace crush::stats {
namespace {

double t_quantile(double df, double p) { return boost::math::quantile(boost::math::students_t(df), p); }

// P(T > t) for Student's t with df degrees of freedom; df infinite (no variance) is the normal.
double t_upper(double df, double t) {
  if (std::isinf(t)) return t > 0.0 ? 0.0 : 1.0;
  return boost::math::cdf(boost::math::complement(boost::math::students_t(df), t));
}

// Satterthwaite's degrees of freedom of Σ w_i with w_i = c_i² s_i²/n_i.
double satterthwaite(const std::vector<double> &w, const std::vector<int> &n) {
  double sum = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] == 0.0) continue;
    sum += w[i];
    squares += w[i] * w[i] / (n[i] - 1);
  }
  return squares > 0.0 ? sum * sum / squares : std::numeric_limits<double>::infinity();
}

// Null distribution of the Mann–Whitney count of pairs (x earlier, y later) with y > x for a
// earlier and b later runs without ties: P_ab(u) = b/(a+b)·P_a,b−1(u − a) + a/(a+b)·P_a−1,b(u)
// (the largest run is a later one, above all a earlier ones, or an earlier one, above none).
std::vector<double> mann_whitney_distribution(int a, int b) {
  std::vector<std::vector<double>> row(a + 1, std::vector<double>{1.0});  // b = 0: u = 0
  for (int bb = 1; bb <= b; ++bb) {
    std::vector<std::vector<double>> next(a + 1);
    next[0] = {1.0};
    for (int aa = 1; aa <= a; ++aa) {
      std::vector<double> &p = next[aa];
      p.assign(static_cast<std::size_t>(aa) * bb + 1, 0.0);
      const double later = static_cast<double>(bb) / (aa + bb), earlier = 1.0 - later;
      for (std::size_t u = 0; u < row[aa].size(); ++u) p[u + aa] += later * row[aa][u];
      for (std::size_t u = 0; u < next[aa - 1].size(); ++u) p[u] += earlier * next[aa - 1][u];
    }
    row = std::move(next);
  }
  return row[a];
}

std::vector<double> convolve(const std::vector<double> &x, const std::vector<double> &y) {
  std::vector<double> z(x.size() + y.size() - 1, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < y.size(); ++j) z[i + j] += x[i] * y[j];
  return z;
}

constexpr int kExactRuns = 200;  // exact JT distribution up to this many runs (without ties)

}  // namespace

Summary summarize(const std::vector<double> &values) {
  Summary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  return s;
}

Summary summary_from_ci95(int n, double mean, double ci95) {
  Summary s{n, mean, 0.0};
  if (n >= 2) s.sd = ci95 * std::sqrt(static_cast<double>(n)) / t_quantile(n - 1, 0.975);
  return s;
}

std::optional<double> ci95_half_width(const Summary &s) {
  if (s.n < 2) return std::nullopt;
  return t_quantile(s.n - 1, 0.975) * s.sd / std::sqrt(static_cast<double>(s.n));
}

Contrast welch_contrast(const std::vector<Summary> &cases, const std::vector<double> &weights) {
  if (cases.size() != weights.size())
    throw std::invalid_argument("welch_contrast: " + std::to_string(cases.size()) + " cases but " +
                                std::to_string(weights.size()) + " weights");
  Contrast c;
  std::vector<double> w(cases.size());
  std::vector<int> n(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (weights[i] == 0.0) continue;
    if (cases[i].n < 2)
      throw std::invalid_argument("welch_contrast: case " + std::to_string(i) + " has " +
                                  std::to_string(cases[i].n) + " run(s); a variance needs 2 or more");
    c.estimate += weights[i] * cases[i].mean;
    w[i] = weights[i] * weights[i] * cases[i].sd * cases[i].sd / cases[i].n;
    n[i] = cases[i].n;
    c.se += w[i];
  }
  c.se = std::sqrt(c.se);
  c.df = satterthwaite(w, n);
  if (c.se == 0.0) {  // no scatter: any non-zero contrast is exact
    c.t = c.estimate == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), c.estimate);
    c.p = c.estimate == 0.0 ? 1.0 : 0.0;
    return c;
  }
  c.t = c.estimate / c.se;
  c.p = std::min(1.0, 2.0 * t_upper(c.df, std::abs(c.t)));
  c.ci95 = t_quantile(c.df, 0.975) * c.se;
  return c;
}

Contrast welch_difference(const Summary &a, const Summary &b) { return welch_contrast({a, b}, {-1.0, 1.0}); }

std::vector<double> linear_trend_weights(const std::vector<double> &x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> c;
  for (double v : x) c.push_back(v - mean);
  return c;
}

double contrast_power(const std::vector<double> &sd, const std::vector<double> &weights, double effect, int n,
                      double alpha) {
  double sum = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < sd.size(); ++i) {
    const double w = weights[i] * weights[i] * sd[i] * sd[i];
    sum += w;
    squares += w * w;
  }
  if (sum == 0.0) return effect == 0.0 ? alpha : 1.0;
  const double df = (n - 1) * sum * sum / squares;
  const double delta = std::abs(effect) / std::sqrt(sum / n);
  const double critical = t_quantile(df, 1.0 - 0.5 * alpha);
  const boost::math::non_central_t t(df, delta);
  return boost::math::cdf(boost::math::complement(t, critical)) + boost::math::cdf(t, -critical);
}

std::optional<int> seeds_for_power(const std::vector<Summary> &cases, const std::vector<double> &weights,
                                   double power, double alpha, int max_seeds) {
  double effect = 0.0, sum = 0.0;
  std::vector<double> sd;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    effect += weights[i] * cases[i].mean;
    sum += weights[i] * weights[i] * cases[i].sd * cases[i].sd;
    sd.push_back(cases[i].sd);
  }
  if (effect == 0.0) return std::nullopt;
  if (sum == 0.0) return 2;
  // Start from the normal approximation n = (z_(1−α/2) + z_power)² Σc²s²/L², then walk to the
  // smallest n whose t-test power reaches the target (the power rises with n).
  const boost::math::normal z;
  const double guess = std::pow(boost::math::quantile(z, 1.0 - 0.5 * alpha) + boost::math::quantile(z, power), 2) *
                       sum / (effect * effect);
  if (guess > max_seeds) return std::nullopt;
  int n = std::max(2, static_cast<int>(std::ceil(guess)));
  while (n > 2 && contrast_power(sd, weights, effect, n - 1, alpha) >= power) --n;
  while (contrast_power(sd, weights, effect, n, alpha) < power)
    if (++n > max_seeds) return std::nullopt;
  return n;
}

RankTrend jonckheere_terpstra(const std::vector<std::vector<double>> &cases) {
  RankTrend r;
  std::vector<double> all;
  double sum_n2 = 0.0, sum_n_ties = 0.0, sum_n3 = 0.0, sum_n2b = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const double n = static_cast<double>(cases[i].size());
    sum_n2 += n * n;
    sum_n_ties += n * (n - 1) * (2 * n + 5);
    sum_n3 += n * (n - 1) * (n - 2);
    sum_n2b += n * (n - 1);
    for (std::size_t j = i + 1; j < cases.size(); ++j)
      for (double x : cases[i])
        for (double y : cases[j]) r.statistic += y > x ? 1.0 : (y == x ? 0.5 : 0.0);
    all.insert(all.end(), cases[i].begin(), cases[i].end());
  }
  const double big_n = static_cast<double>(all.size());
  r.mean = 0.25 * (big_n * big_n - sum_n2);
  std::sort(all.begin(), all.end());
  double t_ties = 0.0, t3 = 0.0, t2 = 0.0;  // Σ t(t−1)(2t+5), Σ t(t−1)(t−2), Σ t(t−1) over tie groups
  bool ties = false;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    const double t = static_cast<double>(j - i);
    ties = ties || t > 1;
    t_ties += t * (t - 1) * (2 * t + 5);
    t3 += t * (t - 1) * (t - 2);
    t2 += t * (t - 1);
    i = j;
  }
  double variance = (big_n * (big_n - 1) * (2 * big_n + 5) - sum_n_ties - t_ties) / 72.0;
  if (big_n > 2) variance += sum_n3 * t3 / (36.0 * big_n * (big_n - 1) * (big_n - 2));
  if (big_n > 1) variance += sum_n2b * t2 / (8.0 * big_n * (big_n - 1));
  r.sd = std::sqrt(std::max(0.0, variance));
  if (r.sd == 0.0) return r;  // a single case, or all runs equal
  if (!ties && all.size() <= kExactRuns) {
    std::vector<double> p{1.0};
    int earlier = 0;
    for (const std::vector<double> &c : cases) {
      const int later = static_cast<int>(c.size());
      if (earlier > 0 && later > 0) p = convolve(p, mann_whitney_distribution(earlier, later));
      earlier += later;
    }
    const auto j = static_cast<std::size_t>(std::llround(r.statistic));
    r.p_increase = r.p_decrease = 0.0;
    for (std::size_t u = 0; u < p.size(); ++u) {
      if (u >= j) r.p_increase += p[u];
      if (u <= j) r.p_decrease += p[u];
    }
    r.p_increase = std::min(1.0, r.p_increase);
    r.p_decrease = std::min(1.0, r.p_decrease);
    r.exact = true;
  } else {
    const boost::math::normal z;
    const double score = (r.statistic - r.mean) / r.sd;
    r.p_increase = boost::math::cdf(boost::math::complement(z, score));
    r.p_decrease = boost::math::cdf(z, score);
  }
  r.p = std::min(1.0, 2.0 * std::min(r.p_increase, r.p_decrease));
  return r;
}

Peak welch_peak(const std::vector<Summary> &cases, bool trough) {
  if (cases.size() < 3)
    throw std::invalid_argument("welch_peak: " + std::to_string(cases.size()) +
                                " cases; a peak inside the range needs 3 or more");
  const double sign = trough ? -1.0 : 1.0;
  // One-sided p of "case k lies above case e" (below, for a trough).
  auto above = [&](std::size_t k, std::size_t e) {
    const Contrast d = welch_difference(cases[e], cases[k]);
    if (d.se == 0.0) return sign * d.estimate > 0.0 ? 0.0 : 1.0;
    return t_upper(d.df, sign * d.t);
  };
  Peak peak;
  const std::size_t last = cases.size() - 1;
  double best = 2.0;
  for (std::size_t k = 1; k < last; ++k) {
    const double p = std::max(above(k, 0), above(k, last));
    if (p < best) {
      best = p;
      peak.at = k;
    }
  }
  peak.p = std::min(1.0, best * static_cast<double>(last - 1));
  return peak;
}

}  // namespace crush::stats
