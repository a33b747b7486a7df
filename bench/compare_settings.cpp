// compare_settings SAMPLES.csv REFERENCE OUT_PREFIX: speed against error of every setting of one
// scene, from one row per run (bench/speed_error.sh writes them).
//
// SAMPLES.csv: a header row `setting,seed,<time>,steps,<measure>...,passing_<mm>...` (time: the
// cost of a run in s, e.g. cpu_s; empty for a run without it), then one row per run. For each
// setting: the runs, the mean time and its speed-up over REFERENCE (ratio of the means), and per measure the mean ± 95 % CI over the seeds, the difference from REFERENCE
// ± 95 % CI (Welch) and the two-sided p of Welch's t-test; the passing curve's largest difference
// from REFERENCE's mean curve over the sieves (% points, at which sieve). Student t from
// Boost.Math, as crush-post batch. Writes OUT_PREFIX.csv (one row per setting) and OUT_PREFIX.md.
#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Sample {
  double mean = 0.0, variance = 0.0;  // variance of one value (n − 1)
  int n = 0;
};

Sample sample_of(const std::vector<double> &values) {
  Sample s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) {
    s.mean = s.variance = NAN;
    return s;
  }
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  for (double v : values) s.variance += (v - s.mean) * (v - s.mean);
  if (s.n > 1) s.variance /= (s.n - 1);
  return s;
}

double t975(double df) {
  return boost::math::quantile(boost::math::students_t(df), 0.975);
}

// Half width of the 95 % interval of the mean (none for one value).
double ci95(const Sample &s) {
  return s.n > 1 ? t975(s.n - 1) * std::sqrt(s.variance / s.n) : NAN;
}

// Welch: the difference a − b, its 95 % half width and the two-sided p.
struct Difference {
  double value = NAN, ci = NAN, p = NAN;
};

Difference welch(const Sample &a, const Sample &b) {
  Difference d;
  d.value = a.mean - b.mean;
  if (a.n < 2 || b.n < 2) return d;
  const double va = a.variance / a.n, vb = b.variance / b.n, se2 = va + vb;
  if (se2 <= 0.0) {
    d.ci = 0.0;
    d.p = d.value == 0.0 ? 1.0 : 0.0;
    return d;
  }
  const double df = se2 * se2 / (va * va / (a.n - 1) + vb * vb / (b.n - 1));
  d.ci = t975(df) * std::sqrt(se2);
  const double t = std::abs(d.value) / std::sqrt(se2);
  d.p = 2.0 * boost::math::cdf(boost::math::complement(boost::math::students_t(df), t));
  return d;
}

std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

std::string number(double x, const char *format = "%.4g") {
  if (std::isnan(x)) return "";
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

}  // namespace

int main(int argc, char **argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: compare_settings SAMPLES.csv REFERENCE OUT_PREFIX\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw std::runtime_error(std::string("cannot read ") + argv[1]);
    const std::string reference = argv[2], prefix = argv[3];
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> columns = split(line);
    if (columns.size() < 4 || columns[0] != "setting" || columns[3] != "steps")
      throw std::runtime_error("SAMPLES.csv needs the header setting,seed,TIME,steps,...");
    const std::string time = columns[2];
    std::vector<std::string> order;  // settings in file order
    std::map<std::string, std::vector<std::vector<double>>> values;  // setting -> column -> runs
    for (int row = 2; std::getline(in, line); ++row) {
      if (line.empty()) continue;
      const std::vector<std::string> f = split(line);
      if (f.size() != columns.size())
        throw std::runtime_error(std::string(argv[1]) + ":" + std::to_string(row) + ": " +
                                 std::to_string(f.size()) + " fields, the header has " +
                                 std::to_string(columns.size()));
      auto &cols = values[f[0]];
      if (cols.empty()) {
        cols.resize(columns.size());
        order.push_back(f[0]);
      }
      for (size_t c = 2; c < f.size(); ++c) {
        if (f[c].empty()) continue;  // a measure a run does not have
        size_t used = 0;
        const double v = std::stod(f[c], &used);
        if (used != f[c].size())
          throw std::runtime_error(std::string(argv[1]) + ":" + std::to_string(row) + ": " +
                                   columns[c] + " = '" + f[c] + "' is not a number");
        cols[c].push_back(v);
      }
    }
    if (!values.count(reference))
      throw std::runtime_error("no runs of the reference setting '" + reference + "'");
    const auto &ref = values.at(reference);

    std::vector<size_t> measures, sieves;
    for (size_t c = 4; c < columns.size(); ++c)
      (columns[c].rfind("passing_", 0) == 0 ? sieves : measures).push_back(c);

    std::ofstream csv(prefix + ".csv"), md(prefix + ".md");
    csv << "setting,runs," << time << "_mean," << time << "_ci95,speedup,steps_mean";
    md << "| setting | runs | " << time << " | speed-up | steps |";
    for (size_t c : measures) {
      const std::string &m = columns[c];
      csv << ',' << m << "_mean," << m << "_ci95," << m << "_diff," << m << "_diff_ci95," << m
          << "_p";
      md << ' ' << m << " | Δ " << m << " (p) |";
    }
    csv << ",passing_max_diff_points,passing_max_diff_at\n";
    md << " largest Δ passing (% points) |\n|";
    for (size_t k = 0; k < 5 + 2 * measures.size() + 1; ++k) md << "---|";
    md << '\n';
    const Sample ref_wall = sample_of(ref[2]);
    for (const std::string &name : order) {
      const auto &cols = values.at(name);
      const Sample wall = sample_of(cols[2]), steps = sample_of(cols[3]);
      const int runs = static_cast<int>(cols[4].size());
      const double speedup = ref_wall.mean / wall.mean;
      csv << name << ',' << runs << ',' << number(wall.mean) << ',' << number(ci95(wall)) << ','
          << number(speedup) << ',' << number(steps.mean, "%.0f");
      md << "| " << name << " | " << runs << " | " << number(wall.mean, "%.1f") << " ± "
         << number(ci95(wall), "%.2g") << " (" << wall.n << ") | " << number(speedup, "%.2f")
         << " | " << number(steps.mean, "%.3g") << " |";
      for (size_t c : measures) {
        const Sample s = sample_of(cols[c]), r = sample_of(ref[c]);
        const Difference d = welch(s, r);
        csv << ',' << number(s.mean) << ',' << number(ci95(s)) << ',' << number(d.value) << ','
            << number(d.ci) << ',' << number(d.p);
        md << ' ' << number(s.mean) << " ± " << number(ci95(s), "%.2g") << " | "
           << number(d.value, "%+.3g") << " ± " << number(d.ci, "%.2g") << " ("
           << number(d.p, "%.2f") << ") |";
      }
      double largest = 0.0;
      std::string at;
      for (size_t c : sieves) {
        const double diff = sample_of(cols[c]).mean - sample_of(ref[c]).mean;
        if (std::abs(diff) >= std::abs(largest)) {
          largest = diff;
          at = columns[c].substr(8);
        }
      }
      csv << ',' << number(largest) << ',' << at << '\n';
      md << ' ' << number(largest, "%+.2f") << " at " << at << " mm |\n";
    }
    if (!csv || !md) throw std::runtime_error("cannot write " + prefix + ".csv / .md");
  } catch (const std::exception &e) {
    std::fprintf(stderr, "compare_settings: %s\n", e.what());
    return 1;
  }
  return 0;
}
