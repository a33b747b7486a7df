// Statistics of a batch of runs against an ordered parameter (rotor speed, aspect ratio V, face
// count C; docs/model.md §7): whether a measure rises or falls along the cases, whether it peaks
// inside the range, the differences of neighbouring cases, and how many seeds per case would
// resolve an observed difference. Distributions from Boost.Math.
//
// - A case is summarised by its number of runs n, mean and standard deviation (divisor n − 1).
// - A contrast L = Σ c_i·mean_i of independent cases is tested with Welch's t: standard error
//   √(Σ c_i² s_i²/n_i), degrees of freedom by Satterthwaite. The difference of two cases is the
//   contrast (−1, +1); the linear trend the contrast with c_i = x_i − mean(x).
// - The monotone trend over the runs is Jonckheere–Terpstra's test: J counts the pairs of runs in
//   cases i < j whose value rises (ties count ½); exact null distribution without ties, normal
//   approximation with the tie-corrected variance otherwise.
// - A peak inside the range (intersection–union test): an inside case k is above both end cases,
//   each by a one-sided Welch t; p_k is the larger of the two, and the test's p is the smallest p_k
//   times the number of inside cases (Bonferroni).
// - Seeds per case for power: the smallest equal n per case at which the two-sided Welch t-test of
//   the contrast at level α rejects with the given power when the true contrast and the standard
//   deviations are the observed ones (noncentral t).
#ifndef CRUSH_MODEL_STATISTICS_H
#define CRUSH_MODEL_STATISTICS_H

#include <cstddef>
#include <optional>
#include <vector>

namespace crush::stats {

struct Summary {
  int n = 0;
  double mean = 0.0, sd = 0.0;
};
Summary summarize(const std::vector<double> &values);
// The case given as mean ± the half-width of its 95 % Student-t interval over n runs.
Summary summary_from_ci95(int n, double mean, double ci95);
// Half-width of the 95 % Student-t interval of the mean; none for n < 2.
std::optional<double> ci95_half_width(const Summary &s);

struct Contrast {
  double estimate = 0.0, se = 0.0, df = 0.0;
  double t = 0.0, p = 1.0;  // two-sided
  double ci95 = 0.0;        // half-width of the 95 % interval of the estimate
};
// Needs n ≥ 2 in every case with a non-zero weight (throws std::invalid_argument otherwise).
Contrast welch_contrast(const std::vector<Summary> &cases, const std::vector<double> &weights);
// b − a.
Contrast welch_difference(const Summary &a, const Summary &b);
// c_i = x_i − mean(x): the contrast of a straight line through the cases.
std::vector<double> linear_trend_weights(const std::vector<double> &x);

// Power of the two-sided level-α Welch test of a contrast with true value `effect`, standard
// deviations sd_i and n runs in every case.
double contrast_power(const std::vector<double> &sd, const std::vector<double> &weights, double effect, int n,
                      double alpha = 0.05);
// Seeds per case for the observed contrast of `cases` to be resolved with `power`; none when the
// contrast is 0 or more than max_seeds are needed.
std::optional<int> seeds_for_power(const std::vector<Summary> &cases, const std::vector<double> &weights,
                                   double power = 0.8, double alpha = 0.05, int max_seeds = 100000);

struct RankTrend {
  double statistic = 0.0, mean = 0.0, sd = 0.0;  // J, its null mean and standard deviation
  double p_increase = 1.0, p_decrease = 1.0;     // one-sided
  double p = 1.0;                                // two-sided: 2·min(one-sided), at most 1
  bool exact = false;                            // exact null distribution (no ties)
};
// Jonckheere–Terpstra over the runs of cases ordered along the axis.
RankTrend jonckheere_terpstra(const std::vector<std::vector<double>> &cases);

struct Peak {
  std::size_t at = 0;  // the inside case tested (smallest p_k)
  double p = 1.0;
};
// A peak (or, with trough, a dip) inside the range; needs 3 or more cases.
Peak welch_peak(const std::vector<Summary> &cases, bool trough = false);

}  // namespace crush::stats

#endif
