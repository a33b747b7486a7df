// fix crush/stream: a continuous feed of breakable polyhedra (docs/model.md §6.3) at a mass flow
// rate, drawn from a mix of shapes and sizes, handed to fix breakage/tavares during the run.
// Full syntax: docs/styles/fix_crush_stream.md.
//
//   fix ID group crush/stream BREAKAGE_ID rate R rate_unit kg/s|t/h mix SHAPES sizes SIZES
//       shapes PATTERN density RHO zone X Y Z RADIUS HEIGHT velocity V0 keyword value ...
//     mix      "5:0.5,7:0.5": docs/model.md §4 shapes 1..7 with their mass fractions
//     sizes    "20:0.7,25:0.3": nominal sizes (mm; 20 = the shape files' §4 masses), mass fractions
//     shapes   the shape files, % standing for the shape number (input/shapes/particle%.stl)
//     zone     the feed tube: axis at (X, Y), insertion between Z and Z+HEIGHT, inner radius RADIUS;
//              centres are drawn where every orientation clears the tube
//     velocity speed downwards at insertion (m/s, >= 0)
//     optional: duration T (s of feed, default: for ever), seed N (1), spheres N (20 per clump),
//               type T (1), gravity G (9.8 m/s², for the feed rate check), series_dt DT (s, 1e-3),
//               out DIR (.)
//
// The k-th particle is due when the mass fed so far is at most rate × time; its class, start point
// and orientation are pure functions of (seed, k, attempt) (crush::stream::FeedMix). A start that
// overlaps a body, a wall or the box is drawn again (attempt + 1), up to 8 times per step, then
// again after a short wait; the feed then lags (f_ID[5]). At most what the feed tube admits may be
// asked (one particle per fall through its own reach): a higher rate is an error.
// Outputs under out, written atomically at the end of every run: feed.csv (one row per fed
// particle: number, body id, time, shape, size, mass, start point) and stream.csv (every series_dt:
// time, particles and mass fed, hold-up, mass discharged (retired, lost and fines), simulated
// bodies, breakage events, work of the walls on the particles f_crush_contact[5]).
// Global vector: 1 particles fed, 2 mass fed (kg), 3 hold-up (kg, simulated bodies), 4 discharged
// (kg), 5 feed lag now (s: how late the next particle is), 6 largest lag so far (s), 7 mechanical
// energy the fed particles brought in, Σ m (v0²/2 + g z) at their start (J), 8 the feed rate
// (kg/s).
// The whole state travels in restart files: define the fix again with the same ID after
// read_restart and the feed goes on, on any number of ranks.
#ifndef CRUSH_LIGGGHTS_FIX_CRUSH_STREAM_H
#define CRUSH_LIGGGHTS_FIX_CRUSH_STREAM_H

#include <string>
#include <vector>

#include "fix.h"

#include "model/polyhedron.h"
#include "model/stream_feed.h"

namespace LAMMPS_NS {

class FixBreakageTavares;

class FixCrushStream : public Fix {
 public:
  FixCrushStream(LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int n) override;
  void write_restart(FILE *fp) override;
  void restart(char *buf) override;

 private:
  struct FedParticle {
    double k, id, time, shape, size_mm, mass, x, y, z;
  };
  struct SeriesRow {
    double time, fed, fed_mass, holdup, discharged, bodies, breakage_events, work;
  };

  void parse(int narg, char **arg);
  void feed_due();
  SeriesRow row_now();
  void write_outputs();
  [[noreturn]] void fail(const std::string &message);

  std::string breakage_id_;
  FixBreakageTavares *breakage_ = nullptr;
  Fix *contact_ = nullptr;
  double rate_ = 0.0;  // kg/s
  std::string rate_text_, mix_text_, sizes_text_;
  crush::stream::FeedMix mix_;
  std::vector<crush::ConvexPolyhedron> class_shapes_;  // per class, centroid at the origin
  double density_ = 0.0, v0_ = 0.0, gravity_ = 9.8;
  double zone_[5] = {0, 0, 0, 0, 0};  // X Y Z RADIUS HEIGHT
  double draw_radius_ = 0.0;          // where centres are drawn, m from the axis
  double retry_wait_ = 0.0;           // s after 8 failed starts
  double duration_ = -1.0;            // s; < 0: for ever
  long long seed_ = 1;
  int spheres_ = 20, type_ = 1;
  double series_dt_ = 1e-3;
  std::string out_dir_ = ".";

  // State (restart record).
  double clock_ = 0.0, mass_fed_ = 0.0, energy_fed_ = 0.0, next_try_ = 0.0, next_row_ = 0.0, largest_lag_ = 0.0;
  long long fed_ = 0;
  int attempt_ = 0;
  std::vector<FedParticle> feeds_;
  std::vector<SeriesRow> rows_;
};

}  // namespace LAMMPS_NS

#endif
