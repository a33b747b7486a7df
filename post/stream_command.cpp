// crush-post stream RUN --out DIR: the measures of a stream run (input/stream) a crusher engineer
// reads: product size distribution per unit mass fed, throughput, hold-up and residence time, rotor
// power, torque and specific energy (kWh/t), fraction broken per pass, over windows of time with the
// steady state marked (src/model/stream_measures.h).
#include "post/figure.h"
#include "post/post.h"
#include "post/run_ledger.h"

#include "model/arguments.h"
#include "model/stream_measures.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace crush::post {
namespace {

nlohmann::json optional_json(const std::optional<double> &v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json summary_json(const stream::StreamSummary &s, const Product &discharge, const std::string &run) {
  nlohmann::json j;
  j["run"] = run;
  j["mass_fed_kg"] = s.mass_fed;
  j["particles_fed"] = s.particles_fed;
  j["discharged_kg"] = s.discharged;
  j["holdup_kg_at_end"] = s.holdup;
  j["time_s"] = s.duration;
  j["wall_work_J"] = s.wall_work;
  j["specific_energy_kWh_per_t"] = s.specific_energy;
  j["particles_broken"] = s.particles_broken;
  j["particles_passed"] = s.particles_passed;
  j["broken_fraction_per_pass"] = s.broken_fraction;
  j["steady_from_s"] = optional_json(s.steady_from);
  j["steady"] = {{"feed_rate_kg_per_s", optional_json(s.feed_rate)},
                 {"throughput_kg_per_s", optional_json(s.throughput)},
                 {"throughput_t_per_h", s.throughput ? nlohmann::json(*s.throughput * 3.6) : nlohmann::json()},
                 {"holdup_kg", optional_json(s.holdup_mean)},
                 {"residence_time_s", optional_json(s.residence_time)},
                 {"rotor_power_W", optional_json(s.power)},
                 {"rotor_torque_Nm", optional_json(s.torque)},
                 {"specific_energy_kWh_per_t", optional_json(s.steady_specific_energy)},
                 {"broken_fraction_per_pass", optional_json(s.steady_broken_fraction)}};
  double mean_delay = 0.0;
  for (double d : s.first_breakage_delay) mean_delay += d / static_cast<double>(s.first_breakage_delay.size());
  j["feed_to_first_breakage_s"] = s.first_breakage_delay.empty() ? nlohmann::json() : nlohmann::json(mean_delay);
  j["discharge_product"] = product_json(discharge, run + "/ledger.csv (retired, lost and fines rows)");
  return j;
}

std::string windows_csv(const stream::StreamSummary &s) {
  std::string text = "t0_s,t1_s,feed_rate_kg_per_s,discharge_rate_kg_per_s,holdup_kg,power_W,torque_Nm,"
                     "specific_energy_kWh_per_t,broken_fraction,steady\n";
  for (const stream::StreamWindow &w : s.windows)
    text += format("%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", w.t0, w.t1, w.feed_rate, w.discharge_rate, w.holdup,
                   w.power, w.torque, w.specific_energy) +
            (w.broken_fraction ? format("%.9g", *w.broken_fraction) : std::string("")) + "," + (w.steady ? "1" : "0") + "\n";
  return text;
}

// Mass per size bin of the discharge per kg fed.
std::string product_per_feed_csv(const Product &p, double mass_fed) {
  std::string text = "lower_mm,upper_mm,count,kg_per_kg_fed,mass_percent_of_discharge,passing_percent\n";
  for (const SizeBin &b : p.bins)
    text += format("%.9g,%.9g,%d,%.9g,%.9g,%.9g\n", b.lower_mm, b.upper_mm, b.count, mass_fed > 0 ? b.mass_kg / mass_fed : 0.0,
                   b.mass_percent, b.passing_percent);
  return text;
}

Figure series_figure(const stream::StreamSummary &s, const std::string &run) {
  // One row per window at its start, and the last window's values again at its end (gnuplot's
  // steps hold each value to the next row).
  std::string data = "# t0_ms feed_rate(kg/s) discharge_rate(kg/s) holdup(kg) power(W) broken_fraction steady\n";
  const auto row = [&](double t, const stream::StreamWindow &w) {
    data += format("%.9g %.9g %.9g %.9g %.9g %s %d\n", 1e3 * t, w.feed_rate, w.discharge_rate, w.holdup, w.power,
                   w.broken_fraction ? format("%.6g", *w.broken_fraction).c_str() : "NaN", w.steady ? 1 : 0);
  };
  for (const stream::StreamWindow &w : s.windows) row(w.t0, w);
  if (!s.windows.empty()) row(s.windows.back().t1, s.windows.back());
  double steady_end = 0.0;
  for (const stream::StreamWindow &w : s.windows)
    if (w.steady) steady_end = w.t1;
  const std::string steady = s.steady_from ? format("set object 1 rect from %.9g, graph 0 to %.9g, graph 1 fc rgb '#e0f0e0' behind\n",
                                                   1e3 * *s.steady_from, 1e3 * steady_end)
                                           : std::string();
  std::string scene = run_scene_title(run);
  if (scene.empty()) scene = "stream";
  const std::string title = scene + (s.steady_from ? " (steady state shaded)" : " (no steady state reached)");
  return {"stream_series", data,
          "set multiplot layout 3,1 title " + gnuplot_string(title) + " noenhanced\nset grid\nset lmargin 10\nset rmargin 10\nset xrange [0:*]\nset autoscale xfixmax\n" + steady +
              "set ylabel 'kg/s'\nset format x ''\nplot 'stream_series.dat' using 1:2 with steps lw 2 title 'fed', '' using 1:3 with steps lw 2 title 'discharged'\n"
              "set ylabel 'hold-up (kg)'\nset y2label 'power (W)'\nset y2tics\nplot 'stream_series.dat' using 1:4 with steps lw 2 title 'hold-up', '' using 1:5 axes x1y2 with steps lw 2 title 'rotor power'\n"
              "unset y2tics\nunset y2label\nset format x '%g'\nset xlabel 'time (ms)'\nset ylabel 'broken per pass'\nset yrange [0:1]\n"
              "plot 'stream_series.dat' using 1:6 with points pt 7 title 'mass fraction broken (by feed time)'\nunset multiplot\n"};
}

std::string readable(const stream::StreamSummary &s, const Product &p) {
  std::string t = format("fed %d particles, %.6g kg in %.4g s; discharged %.6g kg, hold-up at the end %.6g kg\n", s.particles_fed,
                         s.mass_fed, s.duration, s.discharged, s.holdup);
  t += format("rotor work %.6g J: %.4g kWh/t of feed; broken per pass %.3g (%d of %d particles whose pass is over)\n", s.wall_work,
              s.specific_energy, s.broken_fraction, s.particles_broken, s.particles_passed);
  if (s.steady_from)
    t += format("steady from %.4g s: feed %.4g kg/s, throughput %.4g kg/s (%.4g t/h), hold-up %.4g kg, residence time %.4g s, "
                "rotor power %.4g W%s, %.4g kWh/t, broken per pass %s\n",
                *s.steady_from, *s.feed_rate, *s.throughput, *s.throughput * 3.6, *s.holdup_mean,
                s.residence_time ? *s.residence_time : NAN, *s.power,
                s.torque ? format(" (torque %.4g N m)", *s.torque).c_str() : "",
                s.steady_specific_energy ? *s.steady_specific_energy : NAN,
                s.steady_broken_fraction ? format("%.3g", *s.steady_broken_fraction).c_str() : "n/a");
  else
    t += "no steady state within the feed: every window's discharge rate must come within the tolerance of its feed rate "
         "(a longer feed, or a larger --tolerance)\n";
  t += format("discharged product (%s): %d bodies, largest %.4g mm, t10 %.4g %%, eta %.4g\n", to_string(p.size).c_str(), p.count,
              p.largest_mm, p.t10_percent, p.eta);
  return t;
}

// A run of another deck (its ledger has no rate_kg_s key, which the stream deck writes): say so,
// rather than that stream.csv is missing.
void require_stream_run(const std::string &run, const Ledger &ledger) {
  if (ledger.header.find("rate_kg_s")) return;
  std::string scene = ledger.header.find("deck").value_or(ledger.header.find("rpm") ? "rotary_impact" : "");
  scene = scene.empty() ? "a single-particle deck" : "deck " + scene;
  throw std::runtime_error("stream: " + run + " is not a stream run: its ledger.csv is of " + scene +
                           " (no rate_kg_s key). crush-post stream reads what the stream deck "
                           "input/stream/in.stream writes (stream.csv, feed.csv); for this run use crush-post "
                           "product, plot or series");
}

}  // namespace

void setup_stream(CLI::App &app) {
  struct Options {
    std::string run, out;
    MeasureOptions measures;
    stream::StreamOptions stream;
    std::vector<std::string> formats = {"png"};
    bool plot = true;
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand(
      "stream", "a stream run (input/stream): product per kg fed, throughput, residence time, rotor power and kWh/t, "
                "fraction broken per pass, windows over time with the steady state marked");
  cmd->add_option("RUN", o->run, "run folder: ledger.csv, events.csv, feed.csv and stream.csv of the stream deck")->required();
  cmd->add_option("--out", o->out, "folder for stream.json, stream_windows.csv, stream_product.csv and the figure")->required();
  cmd->add_option("--window", o->stream.window, "window of the time series in s")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--tolerance", o->stream.tolerance, "steady: discharge rate within this fraction of the feed rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("!--no-plot", o->plot, "no figure (tables only)");
  add_measure_options(*cmd, o->measures);
  cmd->callback([o] {
    const Ledger ledger = read_run_ledger(o->run + "/ledger.csv");
    require_stream_run(o->run, ledger);
    const stream::StreamSeries series = stream::read_stream_series(o->run + "/stream.csv");
    const std::vector<stream::FedRecord> feeds = stream::read_feed(o->run + "/feed.csv");
    const std::vector<BreakageEvent> events = read_events(o->run + "/events.csv");
    if (const auto rpm = ledger.header.number("rpm")) o->stream.omega = *rpm * 2.0 * M_PI / 60.0;
    if (const auto it = series.header.find("duration"); it != series.header.end()) {
      const std::optional<double> duration = args::parse_real(it->second);
      if (!duration) throw std::runtime_error(o->run + "/stream.csv: header key duration = '" + it->second + "' is not a number");
      if (*duration > 0.0) o->stream.feed_end = *duration;
    }
    const stream::StreamSummary summary = stream::analyse_stream(series, feeds, events, ledger, o->stream);
    const Ledger discharge = stream::discharged_ledger(ledger);
    if (discharge.rows.empty())
      throw std::runtime_error("stream: " + o->run + "/ledger.csv: nothing was discharged yet (no retired, lost or fines rows): run longer");
    const Product product = compute_product(discharge, o->measures.product_options());
    std::filesystem::create_directories(o->out);
    std::vector<OutputFile> outputs = {{o->out + "/stream.json", summary_json(summary, product, o->run).dump(2) + "\n"}};
    for (auto files : {csv_table(o->out + "/stream_windows.csv", windows_csv(summary),
                                 {{"run", o->run}, {"window_s", o->stream.window}, {"tolerance", o->stream.tolerance}}),
                       csv_table(o->out + "/stream_product.csv", product_per_feed_csv(product, summary.mass_fed),
                                 {{"run", o->run}, {"size_definition", to_string(product.size)}, {"units", "mm"},
                                  {"mass_fed_kg", summary.mass_fed},
                                  {"kg_per_kg_fed", "kg of discharged product per kg fed, per size bin"}})})
      outputs.insert(outputs.end(), files.begin(), files.end());
    write_outputs(outputs);
    std::cout << readable(summary, product);
    if (o->plot) draw_all(o->out, {series_figure(summary, o->run)}, o->formats);
  });
}

}  // namespace crush::post
