// Cost of one breakage event (docs/model.md §3.4–3.7) outside LIGGGHTS: tavares::break_body (t10,
// fragment sample, Voronoi split of the parent polyhedron, a clump per cell inside the parent's
// clump) for the plate deck's particle, set up as fix breakage/tavares sets it up (principal frame,
// its own 8-sphere clump, strength from the body's quantile, impact at its lowest point in the
// STL frame). Averaged over seeds; each seed's event is timed `--repeat` times (best and mean).
// The very first call of the process is printed apart: it allocates split_detailed's pool of
// voro++ cells (page faults), which a run pays once, at its first large breakage.
// Prints the fragments per event (simulated bodies, unconfined pieces, fines) and ms per event.
// Run by hand from the repository root:
//   build-*/bench/breakage_event [--seeds 20] [--repeat 5] [--energy 1000] [--min-size 2e-3] ...
// The defaults (e_c,b = 1000 J/kg, about a 45 m/s impact on a rigid plate, min_size 2 mm, linear
// progeny, 8 spheres) give about 50 fragments per event.
// --energy 0 breaks the body at its own strength (e_c,b = E_{n-1}), as in a run, where a body
// breaks at the first step its contact energy exceeds its strength.
#include "model/breakage.h"
#include "model/body_random.h"
#include "model/clump.h"
#include "model/stl.h"
#include "model/strength.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

namespace {

using crush::tavares::BreakageOutcome;
using crush::tavares::BreakingBody;

// The fed particle as fix breakage/tavares holds it: shape and clump in its principal frame.
BreakingBody fed_particle(const std::string &stl, double density, int spheres) {
  std::vector<Eigen::Vector3d> points;
  for (const crush::Triangle &t : crush::read_stl(stl))
    for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) points.push_back(*v);
  const crush::ConvexPolyhedron stl_shape = crush::ConvexPolyhedron::from_points(points);
  const crush::MassProperties mp = stl_shape.mass_properties(density);
  Eigen::Matrix3d axes = mp.principal_axes;
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  BreakingBody body;
  body.id = 1;
  body.shape = stl_shape.transformed(axes.transpose(), -axes.transpose() * mp.centroid);
  body.mass = mp.mass;
  body.clump = crush::fill_within(body.shape, spheres, nullptr);
  // The plate is below the particle (-z of the STL frame): the contact is its lowest vertex.
  const Eigen::Vector3d down = axes.transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
  body.impact = *std::max_element(
      body.shape.vertices().begin(), body.shape.vertices().end(),
      [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b) { return a.dot(down) < b.dot(down); });
  return body;
}

int run(int argc, char **argv) {
  CLI::App app{"Time of one breakage event (crush::tavares::break_body) of the plate particle"};
  std::string stl = "input/shapes/particle5.stl";
  double density = 2700.0, energy = 1000.0, min_size = 2.0e-3;
  int seeds = 20, repeat = 5;
  std::string progeny = "linear", t10_norm = "e50b";
  crush::tavares::FragmentOptions options;
  crush::tavares::Parameters parameters;
  app.add_option("--shape", stl, "parent shape (STL, metres)")->check(CLI::ExistingFile);
  app.add_option("--density", density, "kg/m^3")->check(CLI::PositiveNumber);
  app.add_option("--energy", energy,
                 "breakage energy e_c,b (J/kg); 0: the body's own strength E_{n-1}")
      ->check(CLI::Range(0.0, 1.0e7));
  app.add_option("--min-size", min_size, "fragments below this are fines (m)")
      ->check(CLI::PositiveNumber);
  app.add_option("--b-prime", parameters.b_prime, "b' of t10 (default 0.033)")->check(CLI::PositiveNumber);
  app.add_option("--progeny", progeny, "linear | gaudin-schumann");
  app.add_option("--t10-norm", t10_norm, "e50b | fracture");
  app.add_option("--spheres", options.spheres, "spheres per fragment clump")->check(CLI::Range(1, 64));
  app.add_option("--seeds", seeds, "events averaged (seeds 1..N)")->check(CLI::Range(1, 100000));
  app.add_option("--repeat", repeat, "timings per event (mean kept)")->check(CLI::Range(1, 1000));
  bool verbose = false;
  app.add_flag("--verbose", verbose, "one line per seed");
  CLI11_PARSE(app, argc, argv);

  parameters.min_size = min_size;
  parameters.progeny = crush::tavares::parse_progeny_family(progeny);
  parameters.t10_norm = crush::tavares::parse_t10_normalisation(t10_norm);
  parameters.validate();

  BreakingBody body = fed_particle(stl, density, options.spheres);
  const double size = crush::tavares::volume_equivalent_size(body.shape.volume());
  const crush::tavares::StrengthDistribution strength(parameters, size);
  char energy_text[64] = "= own strength";
  if (energy > 0.0) std::snprintf(energy_text, sizeof energy_text, "%g J/kg", energy);
  std::printf("breakage_event: %s, %.4g g, d_eq %.3f mm, E50 %.1f J/kg; e_c,b %s; min_size %g mm, "
              "progeny %s, t10_norm %s, %d spheres; %d seeds x %d timings\n",
              stl.c_str(), 1e3 * body.mass, 1e3 * size, strength.e50(),
              energy_text,
              1e3 * min_size, progeny.c_str(), t10_norm.c_str(), options.spheres, seeds, repeat);

  double fragments = 0.0, unsimulated = 0.0, fines = 0.0, t10 = 0.0, spheres = 0.0;
  double mean_time = 0.0, best_time = 0.0, cold = -1.0;
  int fewest = 1 << 30, most = 0;
  std::clock_t cpu0 = std::clock();
  for (int seed = 1; seed <= seeds; ++seed) {
    body.fracture_energy = strength.sample(crush::body_quantile(seed, body.id, body.generation));
    body.breakage_energy = energy > 0.0 ? energy : body.fracture_energy;
    BreakageOutcome outcome;
    double total = 0.0, best = 1e300;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      outcome = crush::tavares::break_body(parameters, options, body, seed);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (cold < 0.0) {  // the first call of the process fills split_detailed's pool of cells
        cold = seconds;
        cpu0 = std::clock();
        if (repeat > 1) continue;
      }
      total += seconds;
      best = std::min(best, seconds);
    }
    const int timed = seed == 1 && repeat > 1 ? repeat - 1 : repeat;
    const int n = static_cast<int>(outcome.fragments.size());
    double unresolved = outcome.fines.mass;
    for (const auto &f : outcome.unsimulated) unresolved += f.mass;
    int n_spheres = 0;
    for (const auto &f : outcome.fragments) n_spheres += static_cast<int>(f.spheres.size());
    if (verbose)
      std::printf("  seed %3d: E %.1f J/kg, t10 %.2f %%, %d fragments (%d spheres), %zu unconfined, "
                  "best %.3f ms, mean %.3f ms\n",
                  seed, body.fracture_energy, outcome.t10, n, n_spheres, outcome.unsimulated.size(),
                  1e3 * best, 1e3 * total / timed);
    fragments += n;
    spheres += n_spheres;
    unsimulated += outcome.unsimulated.size();
    fines += unresolved / body.mass;
    t10 += outcome.t10;
    mean_time += total / timed;
    best_time += best;
    fewest = std::min(fewest, n);
    most = std::max(most, n);
  }
  const double calls = double(seeds) * repeat - (repeat > 1 ? 1.0 : 0.0);
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC / std::max(calls, 1.0);
  std::printf("fragments per event: mean %.1f (min %d, max %d), %.0f spheres; + %.1f unconfined "
              "pieces to the fines; unresolved mass %.2f %%; t10 mean %.2f %%\n",
              fragments / seeds, fewest, most, spheres / seeds, unsimulated / seeds,
              100.0 * fines / seeds, t10 / seeds);
  std::printf("time per event (mean over seeds): best of %d %.3f ms, mean %.3f ms, CPU %.3f ms; "
              "best %.3f ms per simulated fragment\n",
              repeat, 1e3 * best_time / seeds, 1e3 * mean_time / seeds, 1e3 * cpu,
              fragments > 0.0 ? 1e3 * best_time / fragments : 0.0);
  std::printf("first event of the process (cold: voro++ cells allocated): %.3f ms%s\n", 1e3 * cold,
              repeat > 1 ? ", not in the means" : "");
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "breakage_event: %s\n", e.what());
    return 1;
  }
}
