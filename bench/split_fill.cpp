// Time to split a parent (particle 5 shape size, 20 mm) into 50 fragments and fill each with 8
// spheres, on one core. Run by hand: build-*/bench/split_fill [repetitions [relaxation_steps
// [volume_tolerance]]] (defaults: 50 and SplitOptions' defaults). Prints the mean and
// the best time per split+fill, the realised volume error and the mean clump quality.
#include "model/clump.h"
#include "model/voronoi_split.h"

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

int main(int argc, char **argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 50;
  crush::SplitOptions options;
  if (argc > 2) options.relaxation_steps = std::atoi(argv[2]);
  if (argc > 3) options.volume_tolerance = std::atof(argv[3]);
  std::mt19937_64 rng(1);
  const auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 40; ++i) {
    Eigen::Vector3d d(u() - 0.5, u() - 0.5, u() - 0.5);
    points.push_back(Eigen::Vector3d(0.012, 0.011, 0.0128).cwiseProduct(d.normalized()));
  }
  const crush::ConvexPolyhedron parent = crush::ConvexPolyhedron::from_points(points);
  // Fragment volumes spread over two decades, as a t10-based progeny gives.
  std::vector<double> volumes;
  for (int i = 0; i < 50; ++i) volumes.push_back(std::exp(-4.6 * u()));

  double total = 0.0, best = 1e30, worst_error = 0.0, coverage = 0.0, gap = 0.0, split_time = 0.0;
  int diagrams = 0;
  const std::clock_t cpu0 = std::clock();
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const crush::SplitResult split =
        crush::split_detailed(parent, volumes, points[0], static_cast<std::uint64_t>(r), options);
    split_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<std::vector<crush::Sphere>> clumps;
    for (const crush::ConvexPolyhedron &cell : split.cells) clumps.push_back(crush::fill(cell, 8));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total += seconds;
    best = std::min(best, seconds);
    worst_error = std::max(worst_error, split.max_relative_volume_error);
    diagrams += split.diagrams;
    if (r == 0)
      for (size_t i = 0; i < split.cells.size(); ++i) {
        const crush::ClumpQuality q = crush::clump_quality(split.cells[i], clumps[i], 4000);
        coverage += q.coverage / split.cells.size();
        gap += q.largest_surface_gap / split.cells[i].equivalent_diameter() / split.cells.size();
      }
  }
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf("CPU time per split+fill (less sensitive to a loaded machine): %.3f ms\n",
              1e3 * cpu / repetitions);
  std::printf("split into 50 + fill 8 spheres: mean %.3f ms, best %.3f ms over %d runs\n",
              1e3 * total / repetitions, 1e3 * best, repetitions);
  std::printf("of which split %.3f ms, fill %.3f ms\n", 1e3 * split_time / repetitions,
              1e3 * (total - split_time) / repetitions);
  std::printf("power diagrams per split %.1f, worst relative cell-volume error %.2e\n",
              double(diagrams) / repetitions, worst_error);
  std::printf("clump quality (run 0): mean coverage %.3f, mean largest surface gap %.3f d_eq\n",
              coverage, gap);
}
