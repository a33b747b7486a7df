// How closely fragments follow the progeny curve P(x) (docs/model.md §3.6). For each family, t10,
// jitter and fines cut-off it samples one 20 mm parent with many seeds and prints, in cumulative %:
//   mean_dev, max_dev  mean and worst sup |F − P| over [min_size, L)
//   dev<L/4            mean sup |F − P| over [min_size, L/4), where fragments are small
//   mean_wmax          mean largest fragment, % of the parent mass (sup|F − P| ≥ w_max/2 always)
//   F-P@x              mean realised passing minus P at L/2, L/4, L/10 (the bias of the sampler)
// plus the mean number of fragments and the time per sample.
// Run by hand: build-*/bench/progeny_accuracy [seeds, default 1000]
#include "model/progeny.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace crush;
using namespace crush::tavares;

int main(int argc, char **argv) {
  const int seeds = argc > 1 ? std::stoi(argv[1]) : 1000;
  const double density = 2700.0, size = 0.020;
  const double mass = density * M_PI / 6.0 * size * size * size;
  const std::vector<BetaRow> table = {
      {2, 1.0, 6.0}, {4, 1.0, 2.5}, {25, 1.0, 0.4}, {50, 1.0, 0.2}, {75, 1.0, 0.13}};
  // The default jitter 0.5 at three fines cut-offs, then the midpoint rule and the full jitter.
  const std::vector<std::pair<double, double>> configurations = {
      {0.5, 2e-3}, {0.5, 1e-3}, {0.5, 0.5e-3}, {0.0, 1e-3}, {1.0, 1e-3}};
  std::printf(
      "# parent d = %.0f mm, rho = %.0f kg/m3, %d seeds each; deviations in cumulative %%\n",
      size * 1e3, density, seeds);
  std::printf("%-16s %5s %6s %6s %9s %9s %9s %9s %9s %9s %9s %10s %9s\n", "family", "t10", "jitter",
              "min_mm", "mean_dev", "max_dev", "dev<L/4", "mean_wmax", "F-P@L/2", "F-P@L/4",
              "F-P@L/10", "fragments", "us/sample");
  for (const ProgenyFamily family :
       {ProgenyFamily::linear, ProgenyFamily::gaudin_schumann, ProgenyFamily::beta}) {
    for (const double t10 : {5.0, 10.0, 20.0, 40.0}) {
      for (const auto &[jitter, min_size] : configurations) {
        const ProgenyCurve curve(family, t10, table);
        double sum_dev = 0.0, sum_dev_fine = 0.0, max_dev = 0.0, sum_wmax = 0.0, fragments = 0.0;
        double bias[3] = {0, 0, 0};
        const double sieves[3] = {size / 2, size / 4, size / 10};
        const auto start = std::chrono::steady_clock::now();
        for (int seed = 0; seed < seeds; ++seed) {
          BodyRng rng(seed, 1, 0, RandomStream::fragments);
          const FragmentSample s =
              sample_fragments(mass, size, density, curve, min_size, rng, jitter);
          const double dev = realised_curve_deviation(s, curve, mass, size, min_size);
          sum_dev += dev;
          sum_dev_fine += realised_curve_deviation(s, curve, mass, size, min_size, size / 4);
          max_dev = std::max(max_dev, dev);
          double wmax = 0.0;
          for (const Fragment &f : s.fragments) wmax = std::max(wmax, f.mass / mass);
          sum_wmax += 100.0 * wmax;
          fragments += s.fragments.size();
          for (int j = 0; j < 3; ++j) {
            double finer = s.fines.mass;
            for (const Fragment &f : s.fragments)
              if (f.size <= sieves[j]) finer += f.mass;
            bias[j] += 100.0 * finer / mass - curve.passing(sieves[j], size);
          }
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf(
            "%-16s %5.0f %6.1f %6.1f %9.2f %9.2f %9.2f %9.2f %9.3f %9.3f %9.3f %10.1f %9.1f\n",
            to_string(family).c_str(), t10, jitter, min_size * 1e3, sum_dev / seeds, max_dev,
            sum_dev_fine / seeds, sum_wmax / seeds, bias[0] / seeds, bias[1] / seeds,
            bias[2] / seeds, fragments / seeds, 1e6 * seconds / seeds);
      }
    }
  }
  return 0;
}
