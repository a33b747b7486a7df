// What a crusher engineer reads from a stream run (docs/model.md §6.3, §7.6): feed and discharge
// rates, hold-up, residence time, rotor power and specific energy, fraction broken per pass, over
// windows of time with the steady state marked, from the files fix crush/stream writes (stream.csv,
// feed.csv) with the run's ledger and event log.
#ifndef CRUSH_MODEL_STREAM_MEASURES_H
#define CRUSH_MODEL_STREAM_MEASURES_H

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/ledger.h"

namespace crush::stream {

constexpr int kStreamVersion = 1;
constexpr int kFeedVersion = 1;

// stream.csv v1: "# crush-stream v1 key=value ...", then
// time,fed,fed_mass,holdup_mass,discharged_mass,simulated_bodies,breakage_events,wall_work
struct SeriesRow {
  double time = 0.0, fed = 0.0, fed_mass = 0.0, holdup = 0.0, discharged = 0.0, bodies = 0.0,
         breakage_events = 0.0, wall_work = 0.0;
};
struct StreamSeries {
  std::map<std::string, std::string> header;
  std::vector<SeriesRow> rows;
};
// feed.csv v1: "# crush-feed v1 key=value ...", then k,id,time,shape,size_mm,mass,x,y,z
struct FedRecord {
  long long k = 0, id = 0;
  double time = 0.0;
  int shape = 0;
  double size_mm = 0.0, mass = 0.0;
};
// Read and validate (version, columns, numbers, time ascending); errors name path:line.
StreamSeries read_stream_series(const std::string &path);
std::vector<FedRecord> read_feed(const std::string &path);

// The discharged product: the ledger rows that left the tester (retired, lost, fines), with
// feed_mass their mass (so that the product measures of §7 are of the discharge alone).
Ledger discharged_ledger(const Ledger &run);

struct StreamOptions {
  double window = 0.02;      // s
  double tolerance = 0.2;    // steady: discharge rate within this fraction of the feed rate
  double omega = 0.0;        // rad/s of the rotor (torque = power / omega); 0: no torque
  double feed_end = -1.0;    // s, end of the feed (< 0: the series' last time)
};

struct StreamWindow {
  double t0 = 0.0, t1 = 0.0;
  double feed_rate = 0.0;       // kg/s fed in the window
  double discharge_rate = 0.0;  // kg/s that left
  double holdup = 0.0;          // kg in the tester, mean of the window's rows
  double power = 0.0;           // W, work of the walls (the rotor) per time
  double torque = 0.0;          // N·m, power / omega
  double specific_energy = 0.0; // kWh/t of the mass fed in the window
  std::optional<double> broken_fraction;  // mass fraction broken of the particles fed in the window whose pass is over
  bool steady = false;
};

struct StreamSummary {
  double mass_fed = 0.0, discharged = 0.0, holdup = 0.0, wall_work = 0.0, duration = 0.0;
  int particles_fed = 0, particles_broken = 0, particles_passed = 0;
  double specific_energy = 0.0;          // kWh/t over the whole run
  double broken_fraction = 0.0;          // by mass, of the particles whose pass is over
  std::optional<double> steady_from;     // s; none: no steady state within the feed
  // Means over the steady windows (none without a steady state).
  std::optional<double> throughput, feed_rate, holdup_mean, power, torque, steady_specific_energy,
      residence_time, steady_broken_fraction;
  std::vector<double> first_breakage_delay;  // s from feed to the first breakage, per broken particle
  std::vector<StreamWindow> windows;
};

// A fed particle's pass is over when it broke (an event of its id) or left the tester unbroken
// (a retired or lost ledger row of its id). Steady state: the first window from which every
// window up to the end of the feed has its discharge rate within tolerance of its feed rate.
// Residence time: mean hold-up / throughput (Little's law) over the steady windows.
StreamSummary analyse_stream(const StreamSeries &series, const std::vector<FedRecord> &feeds,
                             const std::vector<BreakageEvent> &events, const Ledger &ledger,
                             const StreamOptions &options);

}  // namespace crush::stream

#endif
