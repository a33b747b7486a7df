#include "model/stream_measures.h"

#include "model/arguments.h"
#include "model/csv.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace crush::stream {

namespace {

[[noreturn]] void fail(const std::string &path, int line, const std::string &what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

double number(const std::string &text, const std::string &path, int line, const std::string &column) {
  const std::optional<double> v = args::parse_real(text);
  if (!v) fail(path, line, "column " + column + ": '" + text + "' is not a number");
  return *v;
}

// The header "# crush-<format> v<N> key=value ..." and the rows of a CSV with these columns.
std::vector<std::vector<double>> read_table(const std::string &path, const std::string &format, int version,
                                            const std::vector<std::string> &columns,
                                            std::map<std::string, std::string> *header) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  if (!std::getline(in, line)) fail(path, 1, "empty file");
  std::istringstream words(line);
  std::string hash, name, tag;
  words >> hash >> name >> tag;
  if (hash != "#" || name != "crush-" + format) fail(path, 1, "first line must start with '# crush-" + format + " v" + std::to_string(version) + "'");
  if (tag != "v" + std::to_string(version)) fail(path, 1, "unknown " + format + " format version '" + tag + "' (this build reads v" + std::to_string(version) + ")");
  for (std::string w; words >> w;)
    if (const std::size_t eq = w.find('='); header && eq != std::string::npos) (*header)[w.substr(0, eq)] = w.substr(eq + 1);
  std::string joined;
  for (const std::string &c : columns) joined += (joined.empty() ? "" : ",") + c;
  if (!std::getline(in, line) || line != joined) fail(path, 2, "column row must be '" + joined + "'");
  std::vector<std::vector<double>> rows;
  for (int n = 3; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = csv::split(line);
    if (fields.size() != columns.size()) fail(path, n, std::to_string(fields.size()) + " fields, expected " + std::to_string(columns.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < columns.size(); ++c) row.push_back(number(fields[c], path, n, columns[c]));
    if (!rows.empty() && row[columns[0] == "time" ? 0 : 2] < rows.back()[columns[0] == "time" ? 0 : 2])
      fail(path, n, "time goes backwards");
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

StreamSeries read_stream_series(const std::string &path) {
  StreamSeries s;
  for (const auto &r : read_table(path, "stream", kStreamVersion,
                                  {"time", "fed", "fed_mass", "holdup_mass", "discharged_mass", "simulated_bodies",
                                   "breakage_events", "wall_work"},
                                  &s.header))
    s.rows.push_back({r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7]});
  if (s.rows.empty()) throw std::runtime_error(path + ": no rows");
  return s;
}

std::vector<FedRecord> read_feed(const std::string &path) {
  std::vector<FedRecord> feeds;
  for (const auto &r : read_table(path, "feed", kFeedVersion, {"k", "id", "time", "shape", "size_mm", "mass", "x", "y", "z"}, nullptr))
    feeds.push_back({std::llround(r[0]), std::llround(r[1]), r[2], static_cast<int>(std::lround(r[3])), r[4], r[5]});
  return feeds;
}

Ledger discharged_ledger(const Ledger &run) {
  Ledger out;
  out.header = run.header;
  out.header.feed_mass = 0.0;
  for (const LedgerRow &row : run.rows)
    if (row.kind != LedgerKind::body) {
      out.rows.push_back(row);
      out.header.feed_mass += row.mass;
    }
  return out;
}

StreamSummary analyse_stream(const StreamSeries &series, const std::vector<FedRecord> &feeds,
                             const std::vector<BreakageEvent> &events, const Ledger &ledger,
                             const StreamOptions &options) {
  if (!(options.window > 0.0)) throw std::invalid_argument("the window must be > 0 s");
  StreamSummary s;
  const SeriesRow &last = series.rows.back();
  s.mass_fed = last.fed_mass;
  s.discharged = last.discharged;
  s.holdup = last.holdup;
  s.wall_work = last.wall_work;
  s.duration = last.time;
  s.particles_fed = static_cast<int>(feeds.size());
  s.specific_energy = s.mass_fed > 0.0 ? s.wall_work / s.mass_fed / 3600.0 : 0.0;  // J/kg -> kWh/t

  // Each fed particle's pass: broken (first breakage time) or left unbroken.
  std::map<long long, double> first_break;
  for (const BreakageEvent &e : events)
    if (e.kind == EventKind::breakage && e.generation == 0 && !first_break.count(e.id)) first_break[e.id] = e.time;
  std::set<long long> left_whole;
  for (const LedgerRow &row : ledger.rows)
    if ((row.kind == LedgerKind::retired || row.kind == LedgerKind::lost) && row.generation == 0) left_whole.insert(row.id);
  double broken_mass = 0.0, passed_mass = 0.0;
  for (const FedRecord &f : feeds) {
    const auto broke = first_break.find(f.id);
    if (broke != first_break.end()) {
      ++s.particles_broken;
      broken_mass += f.mass;
      s.first_breakage_delay.push_back(broke->second - f.time);
    }
    if (broke != first_break.end() || left_whole.count(f.id)) ++s.particles_passed, passed_mass += f.mass;
  }
  s.broken_fraction = passed_mass > 0.0 ? broken_mass / passed_mass : 0.0;

  // Windows [t0, t1) on the series rows: rates from the rows nearest the edges.
  const double feed_end = options.feed_end >= 0.0 ? options.feed_end : last.time;
  const auto row_at = [&](double t) {
    const auto it = std::lower_bound(series.rows.begin(), series.rows.end(), t,
                                     [](const SeriesRow &r, double x) { return r.time < x; });
    return it == series.rows.end() ? series.rows.back() : *it;
  };
  for (double t0 = 0.0; t0 + options.window <= last.time * (1.0 + 1e-12); t0 += options.window) {
    StreamWindow w;
    w.t0 = t0;
    w.t1 = t0 + options.window;
    const SeriesRow a = t0 <= series.rows.front().time ? SeriesRow{} : row_at(t0), b = row_at(w.t1);
    const double span = b.time - a.time;
    if (!(span > 0.0)) continue;
    w.feed_rate = (b.fed_mass - a.fed_mass) / span;
    w.discharge_rate = (b.discharged - a.discharged) / span;
    w.power = (b.wall_work - a.wall_work) / span;
    w.torque = options.omega > 0.0 ? w.power / options.omega : 0.0;
    w.specific_energy = b.fed_mass > a.fed_mass ? (b.wall_work - a.wall_work) / (b.fed_mass - a.fed_mass) / 3600.0 : 0.0;
    int n = 0;
    for (const SeriesRow &r : series.rows)
      if (r.time >= t0 && r.time < w.t1) w.holdup += r.holdup, ++n;
    w.holdup = n ? w.holdup / n : b.holdup;
    double fed_passed = 0.0, fed_broken = 0.0;
    for (const FedRecord &f : feeds) {
      if (f.time < t0 || f.time >= w.t1) continue;
      const bool broke = first_break.count(f.id) > 0;
      if (broke || left_whole.count(f.id)) fed_passed += f.mass;
      if (broke) fed_broken += f.mass;
    }
    if (fed_passed > 0.0) w.broken_fraction = fed_broken / fed_passed;
    s.windows.push_back(w);
  }
  // Steady: from the first window after which every window within the feed is in balance.
  std::optional<std::size_t> first;
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    const StreamWindow &w = s.windows[i];
    if (w.t1 > feed_end * (1.0 + 1e-9)) break;
    const bool balanced = w.feed_rate > 0.0 && std::abs(w.discharge_rate - w.feed_rate) <= options.tolerance * w.feed_rate;
    if (!balanced) first.reset();
    else if (!first) first = i;
  }
  if (!first) return s;
  s.steady_from = s.windows[*first].t0;
  double fed = 0.0, out = 0.0, hold = 0.0, work = 0.0, time = 0.0, passed = 0.0, broken = 0.0;
  for (std::size_t i = *first; i < s.windows.size() && s.windows[i].t1 <= feed_end * (1.0 + 1e-9); ++i) {
    StreamWindow &w = s.windows[i];
    w.steady = true;
    const double span = w.t1 - w.t0;
    time += span, fed += w.feed_rate * span, out += w.discharge_rate * span, hold += w.holdup * span, work += w.power * span;
    for (const FedRecord &f : feeds)
      if (f.time >= w.t0 && f.time < w.t1) {
        const bool broke = first_break.count(f.id) > 0;
        if (broke || left_whole.count(f.id)) passed += f.mass;
        if (broke) broken += f.mass;
      }
  }
  s.feed_rate = fed / time;
  s.throughput = out / time;
  s.holdup_mean = hold / time;
  s.power = work / time;
  if (options.omega > 0.0) s.torque = *s.power / options.omega;
  if (fed > 0.0) s.steady_specific_energy = work / fed / 3600.0;
  if (*s.throughput > 0.0) s.residence_time = *s.holdup_mean / *s.throughput;
  if (passed > 0.0) s.steady_broken_fraction = broken / passed;
  return s;
}

}  // namespace crush::stream
