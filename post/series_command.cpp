// crush-post series: a run over time from its timeseries.txt (columns found by their header names)
// and events.csv: contact forces, the energy budget (docs/model.md §8), bodies and breakage events,
// the power the rotor (the moving walls) puts in, and the spectrum of the loading cycles' specific
// energies (the peak e_c of every damage and breakage event).
#include "post/figure.h"
#include "post/post.h"
#include "post/run_ledger.h"

#include "model/ledger.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace crush::post {
namespace {

constexpr std::size_t kMaxPlottedRows = 4000;

std::string number(double v) { return format("%.9g", v); }

const char *kWhy = "a deck's timeseries.txt";

// Rows in buckets of `stride`: per bucket the last row, with the columns in `peaks` replaced by
// their largest value within the bucket (so thinning keeps every impact's peak force).
std::vector<std::vector<double>> thinned(const NamedTable &t, const std::vector<std::size_t> &peaks) {
  const std::size_t stride = std::max<std::size_t>(1, (t.rows.size() + kMaxPlottedRows - 1) / kMaxPlottedRows);
  std::vector<std::vector<double>> out;
  for (std::size_t first = 0; first < t.rows.size(); first += stride) {
    const std::size_t last = std::min(t.rows.size(), first + stride) - 1;
    std::vector<double> row = t.rows[last];
    for (std::size_t c : peaks)
      for (std::size_t r = first; r <= last; ++r) row[c] = std::max(row[c], t.rows[r][c]);
    out.push_back(std::move(row));
  }
  return out;
}

// "what: scene" with the scene of the run's ledger (run_scene_title), or just "what" without one.
std::string title_of(const std::string &scene, const std::string &what) {
  return scene.empty() ? what : what + ": " + scene;
}

// The peak normal force since the previous row, the largest normal force and the summed contact
// force of the sampled step, in colours told apart; on a log axis when the positive forces span more
// than two decades (zeros, no contact, are left out there).
Figure force_figure(const NamedTable &t, const std::string &scene) {
  const std::size_t time = t.column("time", kWhy);
  struct Shown {
    std::string name, label, colour;
  };
  std::vector<Shown> shown;
  if (t.has("peak_normal_force"))
    shown.push_back({"peak_normal_force", "largest normal contact force since the last row", "#c0392b"});
  if (t.has("largest_normal_force"))
    shown.push_back({"largest_normal_force", "largest normal contact force at the sampled step", "#1f5fa8"});
  shown.push_back({"contact_force", "contact force summed over the spheres at the sampled step", "#27ae60"});
  std::vector<std::size_t> at;
  for (const Shown &s : shown) at.push_back(t.column(s.name, kWhy));
  std::string data = "# time_ms";
  for (const Shown &s : shown) data += " " + s.name + "(N)";
  data += "\n";
  double low = 0.0, high = 0.0;
  for (const std::vector<double> &row : thinned(t, at)) {
    data += number(1e3 * row[time]);
    for (std::size_t c : at) {
      data += " " + number(row[c]);
      if (row[c] > 0.0) {
        low = low > 0.0 ? std::min(low, row[c]) : row[c];
        high = std::max(high, row[c]);
      }
    }
    data += "\n";
  }
  const bool log_axis = low > 0.0 && high > 100.0 * low;
  // drawn from the last (the sum, thin) to the first (the peak), so that the peaks stay visible
  std::string plot = "plot ";
  for (std::size_t k = shown.size(); k-- > 0;)
    plot += (k + 1 < shown.size() ? ", " : "") + std::string("'contact_force.dat' using 1:") +
            (log_axis ? "($" + std::to_string(k + 2) + " > 0 ? $" + std::to_string(k + 2) + " : 1/0)"
                      : std::to_string(k + 2)) +
            " with lines lw " + (k == 0 ? "2" : k + 1 == shown.size() ? "1" : "1.5") + " lc rgb '" + shown[k].colour + "' title " +
            gnuplot_string(shown[k].label);
  return {"contact_force", data,
          "set title " + gnuplot_string(title_of(scene, "contact forces")) + " noenhanced\nset xlabel 'time (ms)'\n"
          "set ylabel 'force (N)'\nset grid\nset key below font ',10'\n" +
              (log_axis ? "set logscale y\nset format y '10^{%L}'\n" : "set yrange [0:*]\n") + plot + "\n"};
}

// Bodies against time: those simulated (alive) and those taken out of the simulation (retired or
// lost, when the time series has the columns; otherwise the bodies column alone), and below, on
// their own axes, the cumulative breakage and damage events (from events.csv when given: every
// event at its time; otherwise the time series' breakage_events).
Figure bodies_figure(const NamedTable &t, const std::vector<BreakageEvent> *events, const std::string &scene) {
  const std::size_t time = t.column("time", kWhy), bodies = t.column("bodies", kWhy);
  const bool split = t.has("bodies_simulated") && t.has("bodies_retired");
  const std::size_t alive = split ? t.column("bodies_simulated", kWhy) : bodies;
  const std::size_t retired = split ? t.column("bodies_retired", kWhy) : bodies;
  const std::size_t breakages = t.has("breakage_events") ? t.column("breakage_events", kWhy) : bodies;
  std::string data = "# time_ms bodies_simulated bodies_retired breakage_events (time series)\n";
  for (const std::vector<double> &row : thinned(t, {})) {
    data += number(1e3 * row[time]) + " " + number(row[alive]) + " " + (split ? number(row[retired]) : "NaN") + " " +
            (t.has("breakage_events") ? number(row[breakages]) : std::string("NaN")) + "\n";
  }
  data += "\n\n# time_ms cumulative_breakage_events cumulative_damage_events (events.csv)\n";
  // a staircase from 0 at the first row through every event to the count at the last row
  int broken = 0, damaged = 0;
  data += number(1e3 * t.rows.front()[time]) + " 0 0\n";
  if (events)
    for (const BreakageEvent &e : *events) {
      (e.kind == EventKind::breakage ? broken : damaged) += 1;
      data += number(1e3 * e.time) + " " + std::to_string(broken) + " " + std::to_string(damaged) + "\n";
    }
  data += number(1e3 * std::max(t.rows.back()[time], events && !events->empty() ? events->back().time : 0.0)) + " " +
          std::to_string(broken) + " " + std::to_string(damaged) + "\n";
  const std::vector<double> &last = t.rows.back();
  std::string top = "plot 'bodies.dat' index 0 using 1:2 with steps lw 2 lc rgb '#1f5fa8' title " +
                    gnuplot_string(format(split ? "simulated: %.0f at the end" : "bodies: %.0f at the end", last[alive]));
  if (split)
    top += ", '' index 0 using 1:3 with steps lw 2 dt 2 lc rgb '#8e44ad' title " +
           gnuplot_string(format("retired or lost: %.0f at the end", last[retired]));
  std::string bottom;
  if (events)
    bottom = "plot 'bodies.dat' index 1 using 1:2 with steps lw 2 lc rgb '#c0392b' title " +
             gnuplot_string(format("breakage events: %d (left axis)", broken)) +
             ", '' index 1 using 1:3 axes x1y2 with steps lw 1.5 dt 2 lc rgb '#27ae60' title " +
             gnuplot_string(format("damage events: %d (right axis)", damaged));
  else if (t.has("breakage_events"))
    bottom = "plot 'bodies.dat' index 0 using 1:4 with steps lw 2 lc rgb '#c0392b' title 'breakage events (time series)'";
  // two panels with fixed margins (nothing overlaps), each key right of its panel, off the data
  std::string commands = "set multiplot title " + gnuplot_string(title_of(scene, "bodies and breakage")) +
                         " noenhanced\nset lmargin at screen 0.09\nset rmargin at screen 0.62\nset grid\n"
                         "set tmargin at screen 0.9\nset bmargin at screen 0.56\nset format x ''\n"
                         "set ylabel 'bodies'\nset yrange [0:*]\nset offsets 0, 0, graph 0.1, 0\n"
                         "set key at screen 0.99, screen 0.9 right top font ',10' spacing 1.2\n" + top + "\n";
  if (!bottom.empty())
    commands += "set tmargin at screen 0.5\nset bmargin at screen 0.12\nset format x '%g'\nset xlabel 'time (ms)'\n"
                "set key at screen 0.99, screen 0.5 right top\n"
                "set ylabel 'breakage events'\nset y2label 'damage events'\nset ytics nomirror\nset y2tics\n"
                "set yrange [0:" + number(1.25 * std::max(broken, 1)) + "]\nset y2range [0:" +
                number(1.25 * std::max(damaged, 1)) + "]\n" + bottom + "\n";
  return {"bodies", data, commands + "unset multiplot\n"};
}

// Power of the walls per kg of feed, P = d(e_walls)/dt averaged over windows of `window_s`, and
// their work in kWh/t (1 kWh/t = 3600 J/kg). Only moving walls do work: in the rotary scene the rotor.
Figure power_figure(const NamedTable &t, double window_s, const std::string &scene) {
  const std::size_t time = t.column("time", kWhy), walls = t.column("e_walls", kWhy);
  const double span = t.rows.back()[time] - t.rows.front()[time];
  const double w = window_s > 0.0 ? window_s : span / 200.0;
  std::string data = "# start_ms end_ms power_W_per_kg (mean from start to end) work_kWh_per_t (at end); window " +
                     number(1e3 * w) + " ms\n";
  data += number(1e3 * t.rows.front()[time]) + " " + number(1e3 * t.rows.front()[time]) + " NaN " +
          number(t.rows.front()[walls] / 3600.0) + "\n";
  double peak = 0.0;
  for (std::size_t first = 0; first + 1 < t.rows.size();) {
    std::size_t last = first + 1;
    while (last + 1 < t.rows.size() && t.rows[last][time] - t.rows[first][time] < w) ++last;
    const double dt = t.rows[last][time] - t.rows[first][time];
    if (dt > 0.0) {
      const double power = (t.rows[last][walls] - t.rows[first][walls]) / dt;
      peak = std::max(peak, power);
      data += number(1e3 * t.rows[first][time]) + " " + number(1e3 * t.rows[last][time]) + " " + number(power) +
              " " + number(t.rows[last][walls] / 3600.0) + "\n";
    }
    first = last;
  }
  const double total = t.rows.back()[walls];
  return {"rotor_power", data,
          "set title " + gnuplot_string(title_of(scene, format("power of the moving walls: work %.4g J/kg = %.3g kWh/t, peak %.4g W/kg",
                                                       total, total / 3600.0, peak))) +
              " noenhanced\nset xlabel 'time (ms)'\nset ylabel 'power (W per kg of feed)'\n"
              "set y2label 'work (kWh per t of feed)'\nset ytics nomirror\nset y2tics\nset grid\n"
              "set key below font ',10'\n"
              "set yrange [0:*]\nset y2range [0:*]\n"
              "plot 'rotor_power.dat' using 1:3:1:2:(0):3 with boxxyerror fs solid 0.5 noborder lc rgb '#8e44ad' title " +
              gnuplot_string("power, mean over " + format("%.3g", 1e3 * w) + " ms") +
              ", '' using 2:4 axes x1y2 with lines lw 2 dt 2 lc rgb '#27ae60' title 'work, cumulative'\n"};
}

// Histogram of the peak specific energies e_c of the loading cycles that damaged or broke a body
// (events.csv), 5 logarithmic classes per decade.
Figure cycle_energy_figure(const std::vector<BreakageEvent> &events, const std::string &scene) {
  double low = 0.0, high = 0.0;
  for (const BreakageEvent &e : events)
    if (e.e_c > 0.0) {
      low = low > 0.0 ? std::min(low, e.e_c) : e.e_c;
      high = std::max(high, e.e_c);
    }
  constexpr int kPerDecade = 5;
  std::string data = "# lower_J_per_kg upper_J_per_kg centre_J_per_kg damage_cycles breakage_cycles (5 classes per decade)\n";
  int damaged = 0, broken = 0;
  if (high > 0.0) {
    const int first = static_cast<int>(std::floor(kPerDecade * std::log10(low)));
    const int last = static_cast<int>(std::floor(kPerDecade * std::log10(high)));
    std::vector<int> damage(last - first + 1), breakage(last - first + 1);
    for (const BreakageEvent &e : events) {
      if (!(e.e_c > 0.0)) continue;
      const int k = std::clamp(static_cast<int>(std::floor(kPerDecade * std::log10(e.e_c))) - first, 0, last - first);
      (e.kind == EventKind::breakage ? breakage : damage)[k] += 1;
      (e.kind == EventKind::breakage ? broken : damaged) += 1;
    }
    for (int k = 0; k <= last - first; ++k) {
      const double lower = std::pow(10.0, double(first + k) / kPerDecade), upper = std::pow(10.0, double(first + k + 1) / kPerDecade);
      data += number(lower) + " " + number(upper) + " " + number(std::sqrt(lower * upper)) + " " +
              std::to_string(damage[k]) + " " + std::to_string(breakage[k]) + "\n";
    }
  } else {
    data += "NaN NaN NaN 0 0\n";
  }
  std::string commands = "set title " +
                         gnuplot_string(title_of(scene, format("specific energies of the loading cycles: %d damage, %d breakage",
                                                               damaged, broken))) +
                         " noenhanced\nset xlabel 'peak specific contact energy e_c of the cycle (J/kg)'\n"
                         "set ylabel 'cycles per class'\nset logscale x\nset grid\nset yrange [0:*]\n"
                         "set style fill solid 0.7 border -1\nset key below\n";
  if (high > 0.0)
    commands += "plot 'cycle_energy.dat' using 3:4:1:2:(0):4 with boxxyerror lc rgb '#1f5fa8' title 'damage', "
                "'' using 3:($4+$5):1:2:4:($4+$5) with boxxyerror lc rgb '#c0392b' title 'breakage'\n";
  else
    commands += "unset logscale x\nset xrange [0:1]\nset yrange [0:1]\nset label 1 'no loading cycle above e_min' at graph 0.5, graph 0.5 center\n"
                "plot -1 notitle\n";
  return {"cycle_energy", data, commands};
}

}  // namespace

Figure energy_budget_figure(const NamedTable &t, const std::string &scene) {
  const std::vector<std::pair<std::string, std::string>> terms = {
      {"e_input", "input"},           {"e_kinetic", "kinetic"},   {"e_potential", "potential"},
      {"e_elastic", "elastic stored"}, {"e_hysteresis", "normal hysteresis"}, {"e_friction", "friction"},
      {"e_fracture", "fracture (lost - created)"}, {"e_fines", "fines"}, {"e_walls", "work of the walls"}};
  std::vector<std::size_t> at = {t.column("time", kWhy), t.column("energy_residual", kWhy)};
  for (const auto &[name, label] : terms) at.push_back(t.column(name, kWhy));
  std::string data = "# time_ms energy_residual";
  for (const auto &[name, label] : terms) data += " " + name + "(J/kg)";
  data += "\n";
  const std::size_t stride = std::max<std::size_t>(1, t.rows.size() / kMaxPlottedRows);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (r % stride != 0 && r + 1 != t.rows.size()) continue;
    for (std::size_t k = 0; k < at.size(); ++k) {
      const double v = t.rows[r][at[k]];
      data += format(k ? " %.9g" : "%.9g", k == 0 ? 1e3 * v : v);
    }
    data += "\n";
  }
  std::string plot = "plot ";
  for (std::size_t k = 0; k < terms.size(); ++k)
    plot += (k ? ", " : "") + std::string("'energy_budget.dat' using 1:") + std::to_string(k + 3) +
            " with lines lw " + (k == 0 ? "3 dt 2" : "2") + " title " + gnuplot_string(terms[k].second);
  const std::string commands =
      // fixed margins: the title above both panels, the key right of them, nothing on the curves
      "set multiplot title " + gnuplot_string(title_of(scene, "energy budget")) + " noenhanced\n"
      "set lmargin at screen 0.1\nset rmargin at screen 0.7\nset autoscale xfix\n"
      "set tmargin at screen 0.9\nset bmargin at screen 0.4\nset grid\nset key at screen 0.99, screen 0.9 right top\n"
      "set ylabel 'J/kg of feed'\n"
      "set format x ''\n" + plot + "\n"
      "set tmargin at screen 0.34\nset bmargin at screen 0.1\nset format x '%g'\nset xlabel 'time (ms)'\n"
      "set ylabel 'residual'\nset logscale y\nset format y '10^{%L}'\nset key off\n"
      "plot 'energy_budget.dat' using 1:($2 > 0 ? $2 : 1e-16) with lines lw 2 title 'energy residual'\n"
      "unset logscale y\nunset multiplot\n";
  return {"energy_budget", data, commands};
}

void setup_series(CLI::App &app) {
  struct Options {
    std::string run, timeseries, events, out;
    double window_ms = 0.0;
    std::vector<std::string> formats = {"png", "svg"};
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand(
      "series", "a run over time (PNG/SVG): contact forces, energy budget, bodies and events, rotor power, "
                "and the spectrum of the loading cycles' energies");
  cmd->add_option("RUN", o->run, "run folder: its timeseries.txt and, when there, events.csv");
  cmd->add_option("--timeseries", o->timeseries, "the time series (default RUN/timeseries.txt)");
  cmd->add_option("--events", o->events, "the event log (default RUN/events.csv when it exists)");
  cmd->add_option("--window", o->window_ms, "averaging window of the rotor power in ms (default: 1/200 of the run)")
      ->check(positive_number("ms"));
  cmd->add_option("--out", o->out, "folder for the figures, their data and gnuplot scripts")->required();
  cmd->add_option("--format", o->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  cmd->callback([o] {
    if (o->run.empty() && o->timeseries.empty())
      throw std::runtime_error("series: give a run folder or --timeseries FILE");
    // A run folder's ledger says whether its run finished (post/run_ledger.h): no figures of half a run.
    if (!o->run.empty() && std::filesystem::exists(o->run + "/ledger.csv")) read_run_ledger(o->run + "/ledger.csv");
    const std::string series_path = !o->timeseries.empty() ? o->timeseries : o->run + "/timeseries.txt";
    std::string events_path = o->events;
    if (events_path.empty() && !o->run.empty() && std::filesystem::exists(o->run + "/events.csv"))
      events_path = o->run + "/events.csv";
    const NamedTable table = read_named_table(series_path);
    std::vector<BreakageEvent> events;
    if (!events_path.empty()) events = read_events(events_path);
    const std::string scene = run_scene_title(!o->run.empty() ? o->run : std::filesystem::path(series_path).parent_path().string());
    std::vector<Figure> figures = {force_figure(table, scene), energy_budget_figure(table, scene),
                                   bodies_figure(table, events_path.empty() ? nullptr : &events, scene),
                                   power_figure(table, 1e-3 * o->window_ms, scene)};
    if (!events_path.empty()) figures.push_back(cycle_energy_figure(events, scene));
    else std::cerr << "series: no events.csv given or found: no cycle_energy figure\n";
    draw_all(o->out, figures, o->formats);
  });
}

}  // namespace crush::post
