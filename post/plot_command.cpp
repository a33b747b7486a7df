// crush-post plot: PNG and SVG figures drawn by gnuplot (pngcairo and svg terminals) from data
// files written beside them. A ledger gives the cumulative passing curve as the step function it is
// (through every piece and so through every sieve point), the mass and number distributions in √2
// size classes on a log axis, and the η bins; a batch gives eta and t10 against rpm / V / C with 95 %
// intervals clipped to the physical range; --energy the energy budget over time (series_command.cpp).
#include "post/figure.h"
#include "post/post.h"
#include "post/run_ledger.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

namespace crush::post {

std::vector<double> root2_edges(double smallest_mm, double largest_mm) {
  std::vector<double> edges = standard_sieves_mm();
  while (edges.front() >= smallest_mm * (1.0 - 1e-9) && edges.front() > 1e-3)
    edges.insert(edges.begin(), edges.front() / std::sqrt(2.0));
  while (edges.back() < largest_mm * (1.0 - 1e-9)) edges.push_back(edges.back() * std::sqrt(2.0));
  return edges;
}

namespace {

std::string number(double v) { return format("%.9g", v); }

// "rotary impact, 1000 rpm, shape 7, seed 1: t10 = 2.31 %, η = 0.205" from the ledger's header keys.
std::string product_title(const LedgerHeader &h, const Product &p) {
  return scene_title(h) + format(": t10 = %.3g %%, η = %.3g", p.t10_percent, p.eta);
}

// Upper size of the unresolved fines (mm) and whether it is the run's min_size (ledger v2 header)
// or, for a v1 ledger, the largest fines row; 0 without fines.
struct FinesLimit {
  double mm = 0.0;
  bool min_size = false;
};
FinesLimit fines_limit(const Ledger &ledger) {
  if (ledger.header.min_size) return {1e3 * *ledger.header.min_size, true};
  double limit = 0.0;
  for (const LedgerRow &r : ledger.rows)
    if (r.kind == LedgerKind::fines) limit = std::max(limit, 1e3 * r.d_eq);
  return {limit, false};
}

// A shaded band over the fines sizes (up to the limit) with its label, drawn behind the data.
std::string fines_band(const FinesLimit &limit) {
  if (!(limit.mm > 0.0)) return "";
  const std::string x = number(limit.mm);
  return "set object 1 rect from graph 0, graph 0 to first " + x +
         ", graph 1 behind fc rgb '#e8e8e8' fs solid 1.0 noborder\n" + "set label 1 " +
         gnuplot_string(format(limit.min_size ? "fines: ≤ min_size %.3g mm\n(not simulated)" : "fines ≤ %.3g mm\n(not simulated)",
                               limit.mm)) +
         " at first " + x + ", graph 0.97 right offset -0.5,0 font ',9' tc rgb '#606060' noenhanced\n";
}

struct Extent {
  double low = 0.0, high = 0.0;
};

// x range of the log-size figures: all pieces, the sieves and the feed size, with a margin.
Extent size_extent(const Ledger &ledger, const Product &p, SizeDefinition size) {
  double low = p.feed_size_mm, high = p.feed_size_mm;
  for (const Piece &piece : ledger_pieces(ledger, size)) {
    low = std::min(low, piece.size_mm);
    high = std::max(high, piece.size_mm);
  }
  for (const SievePassing &s : p.passing) {
    low = std::min(low, s.sieve_mm);
    high = std::max(high, s.sieve_mm);
  }
  return {low / 1.5, high * 1.5};
}

Figure cumulative_figure(const Ledger &ledger, const Product &p, const std::string &title) {
  const Extent x = size_extent(ledger, p, p.size);
  // The staircase P(x) = % passing x: 0 below the smallest piece, a rise at every piece size x_i to
  // the passing at x_i, flat until the next piece (a sieve between x_i and x_(i+1) passes P(x_i)).
  std::string data = "# sieve_mm passing_percent (the product's sieve table)\n";
  for (const SievePassing &s : p.passing) data += number(s.sieve_mm) + " " + number(s.percent) + "\n";
  data += "\n\n# size_mm passing_percent: vertices of the step function P(x) through every piece\n";
  double level = 0.0;
  data += number(x.low) + " 0\n";
  for (const SievePassing &c : p.curve) {
    data += number(c.sieve_mm) + " " + number(level) + "\n" + number(c.sieve_mm) + " " + number(c.percent) + "\n";
    level = c.percent;
  }
  data += number(x.high) + " " + number(level) + "\n";
  // t10 = P(feed/10) interpolated in log size between the neighbouring piece sizes (docs/model.md §7.3)
  data += "\n\n# t10: size_mm percent, then the chord of the log-size interpolation that defines it\n";
  data += number(p.t10_size_mm) + " " + number(p.t10_percent) + "\n";
  const auto hi = std::find_if(p.curve.begin(), p.curve.end(),
                               [&](const SievePassing &c) { return c.sieve_mm > p.t10_size_mm; });
  data += "\n\n";
  if (hi != p.curve.begin() && hi != p.curve.end()) {
    const auto lo = hi - 1;
    data += number(lo->sieve_mm) + " " + number(lo->percent) + "\n" + number(hi->sieve_mm) + " " +
            number(hi->percent) + "\n";
  } else {
    data += "# (t10 size outside the pieces: no chord)\n";
  }
  const std::string size = to_string(p.size);
  std::string commands = "set title " + gnuplot_string(title) + " noenhanced\nset xlabel " +
                         gnuplot_string("size " + size + " (mm)") + " noenhanced\n" +
                         "set ylabel 'cumulative mass passing (%)'\nset logscale x\nset grid\n" +
                         "set xrange [" + number(x.low) + ":" + number(x.high) + "]\nset yrange [0:100]\n" +
                         "set key below font ',10'\n" + fines_band(fines_limit(ledger));
  commands += "plot 'cumulative_passing.dat' index 1 using 1:2 with lines lw 2 lc rgb '#1f5fa8' title " +
              gnuplot_string(format("passing (every piece: %d fragments + fines)", p.count)) +
              ", '' index 0 using 1:2 with points pt 7 ps 1.3 lc rgb '#c0392b' title 'sieves'";
  if (hi != p.curve.begin() && hi != p.curve.end())
    commands += ", '' index 3 using 1:2 with lines dt 2 lc rgb '#27ae60' notitle";
  commands += ", '' index 2 using 1:2 with points pt 5 ps 1.5 lc rgb '#27ae60' title " +
              gnuplot_string(format("t10 = %.3g %% at feed size / 10 (log-size interpolation)", p.t10_percent)) + "\n";
  return {"cumulative_passing", data, commands};
}

// Mass % (bodies and fines stacked) and number of fragments per √2 class on a log size axis.
std::vector<Figure> class_figures(const Ledger &ledger, const Product &p, const std::string &title) {
  const std::vector<Piece> pieces = ledger_pieces(ledger, p.size);
  double smallest = p.feed_size_mm, largest = 0.0, total = 0.0;
  for (const Piece &piece : pieces) {
    smallest = std::min(smallest, piece.size_mm);
    largest = std::max(largest, piece.size_mm);
    total += piece.mass_kg;
  }
  const std::vector<double> edges = root2_edges(smallest, largest);
  struct Class {
    double body_percent = 0.0, fines_percent = 0.0;
    int count = 0;
  };
  std::vector<Class> classes(edges.size());  // class k holds sizes in (edges[k-1], edges[k]]
  for (const Piece &piece : pieces) {
    const auto at = std::lower_bound(edges.begin(), edges.end(), piece.size_mm * (1.0 - 1e-9));
    Class &c = classes[static_cast<std::size_t>(at - edges.begin())];
    (piece.fines ? c.fines_percent : c.body_percent) += 100.0 * piece.mass_kg / total;
    if (!piece.fines) ++c.count;
  }
  std::string data = "# lower_mm upper_mm centre_mm body_mass_percent fines_mass_percent fragments (√2 classes (lower, upper])\n";
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const double lower = k ? edges[k - 1] : edges[0] / std::sqrt(2.0);
    data += number(lower) + " " + number(edges[k]) + " " + number(std::sqrt(lower * edges[k])) + " " +
            number(classes[k].body_percent) + " " + number(classes[k].fines_percent) + " " +
            std::to_string(classes[k].count) + "\n";
  }
  const std::string xrange = "set xrange [" + number(edges.front() / std::sqrt(2.0)) + ":" + number(edges.back()) + "]\n";
  const std::string common = "set title " + gnuplot_string(title) + " noenhanced\nset xlabel " +
                             gnuplot_string("size " + to_string(p.size) + " (mm), √2 classes") + " noenhanced\n" +
                             "set logscale x\nset grid\n" + xrange + "set style fill solid 0.7 border -1\n";
  std::vector<Figure> figures;
  figures.push_back({"mass_distribution", data,
                     common + fines_band(fines_limit(ledger)) +
                         "set ylabel 'mass (% of the product) per class'\nset yrange [0:*]\nset key below\n"
                         "plot 'mass_distribution.dat' using 3:4:1:2:(0):4 with boxxyerror lc rgb '#1f5fa8' title 'fragments', "
                         "'' using 3:($4+$5):1:2:4:($4+$5) with boxxyerror lc rgb '#aaaaaa' title 'fines (unresolved)'\n"});
  std::string note;
  if (p.count == 0) {
    note = "no resolved fragments: the product is all fines";
  } else if (p.count < 10) {
    std::vector<double> sizes;
    for (const Piece &piece : pieces)
      if (!piece.fines) sizes.push_back(piece.size_mm);
    std::sort(sizes.rbegin(), sizes.rend());
    note = format("%d fragment%s: ", p.count, p.count == 1 ? "" : "s");
    for (std::size_t i = 0; i < sizes.size(); ++i) note += (i ? ", " : "") + format("%.3g", sizes[i]);
    note += " mm";
  } else {
    note = format("%d fragments, mean %.3g mm, largest %.3g mm", p.count, p.mean_mm, p.largest_mm);
  }
  if (p.fines_mass_kg > 0.0) note += format("; fines %.3g %% of the mass", 100.0 * p.fines_mass_kg / total);
  // the note below the plot, where no bar can be
  figures.push_back({"number_histogram", data,
                     common + "set ylabel 'number of fragments per class'\nset yrange [0:*]\nset offsets 0, 0, 1, 0\n"
                         "set key off\nset bmargin 5\nset label 2 " + gnuplot_string(note) +
                         " at screen 0.5, screen 0.03 center front noenhanced\n"
                         "plot 'number_histogram.dat' using 3:6:1:2:(0):6 with boxxyerror lc rgb '#1f5fa8', "
                         "'' using 3:($6 > 0 ? $6 : 1/0):(sprintf('%d', $6)) with labels offset 0,0.7\n"});
  return figures;
}

// The bins of η (docs/model.md §7.4): mass % per --bin bin, the maximum continuous interval marked.
Figure eta_figure(const Product &p, const std::string &title) {
  std::string data = "# lower_mm upper_mm centre_mm mass_percent in_eta_run\n";
  for (std::size_t k = 0; k < p.bins.size(); ++k) {
    const SizeBin &b = p.bins[k];
    const bool in_run = k >= p.eta_run.first && k < p.eta_run.first + p.eta_run.length;
    data += number(b.lower_mm) + " " + number(b.upper_mm) + " " + number(0.5 * (b.lower_mm + b.upper_mm)) + " " +
            number(b.mass_percent) + " " + (in_run ? "1" : "0") + "\n";
  }
  const double from = p.eta_run.first * p.bin_mm, to = (p.eta_run.first + p.eta_run.length) * p.bin_mm;
  return {"eta_bins", data,
          "set title " + gnuplot_string(title) + " noenhanced\nset xlabel " +
              gnuplot_string("size " + to_string(p.size) + " (mm), bins of " + number(p.bin_mm) + " mm") +
              " noenhanced\nset ylabel 'mass (% of the product) per bin'\nset grid\nset xrange [0:*]\n"
              "set yrange [0:*]\nset style fill solid 0.7 border -1\nset boxwidth " + number(p.bin_mm) +
              " absolute\nset key below\n"
              "plot 'eta_bins.dat' using 3:($5 == 1 ? $4 : 1/0) with boxes lc rgb '#27ae60' title " +
              gnuplot_string(format("maximum continuous interval %.3g-%.3g mm: η = %.3g", from, to, p.eta)) +
              ", '' using 3:($5 == 0 ? $4 : 1/0) with boxes lc rgb '#aaaaaa' title 'other bins'\n"};
}

std::vector<Figure> product_figures(const Ledger &ledger, const Product &p) {
  const std::string title = product_title(ledger.header, p);
  std::vector<Figure> figures = {cumulative_figure(ledger, p, title)};
  for (Figure &f : class_figures(ledger, p, title)) figures.push_back(std::move(f));
  figures.push_back(eta_figure(p, title));
  return figures;
}

// The trends of one measure in a figure's title: "increases in 6 of 7 series, p ≤ 0.004 (Jonckheere-Terpstra)".
std::string trend_line(const nlohmann::json &trends, const std::string &measure) {
  int up = 0, down = 0, total = 0;
  double worst = 0.0;
  std::string test;
  for (const nlohmann::json &t : trends) {
    if (t["measure"] != measure) continue;
    ++total;
    const std::string d = t["direction"];
    up += d == "increases";
    down += d == "decreases";
    if (d != "not resolved") worst = std::max(worst, t["p"].get<double>());
    test = t["test"];
  }
  if (total == 0 || test.empty()) return "";
  std::string text = "trend (" + test + ", α 0.05): ";
  if (up + down == 0) return text + format("none resolved in %d series", total);
  if (up) text += format("increases in %d", up);
  if (down) text += std::string(up ? ", " : "") + format("decreases in %d", down);
  return text + format(" of %d series (p ≤ ", total) + p_text(worst) + ")";
}

std::vector<Figure> batch_figures(const std::vector<BatchGroup> &groups, const std::vector<std::string> &axes) {
  struct Measure {
    std::string key, stem, label;
    double low, high;  // physical range
  };
  double feed_mm = 0.0;
  for (const BatchGroup &g : groups)
    for (const Product &p : g.products) feed_mm = std::max(feed_mm, p.feed_size_mm);
  if (feed_mm == 0.0) feed_mm = std::numeric_limits<double>::infinity();  // cases from a table: no feed size
  const double unbounded = std::numeric_limits<double>::infinity();
  // The first impact's measures (docs/model.md §7.7) where every case has them (events.csv v3).
  const std::vector<Measure> measures = {{"eta", "eta", "η", 0.0, 1.0},
                                         {"t10_percent", "t10", "t10 (%)", 0.0, 100.0},
                                         {"largest_mm", "largest", "largest fragment (mm)", 0.0, feed_mm},
                                         {"impact_speed_m_s", "impact_speed", "first impact speed (m/s)", 0.0, unbounded},
                                         {"impact_angle_deg", "impact_angle", "first impact angle to the normal (deg)", 0.0, 180.0},
                                         {"cycles_before_breakage", "cycles", "loading cycles before the first breakage", 0.0, unbounded}};
  std::vector<std::string> keys_drawn;
  for (const Measure &m : measures) keys_drawn.push_back(m.key);
  std::vector<Figure> figures;
  for (const std::string &axis : axes) {
    const std::vector<const BatchGroup *> rows = sorted_in_series(groups, axis);
    if (rows.empty()) continue;
    const std::vector<std::string> keys = series_keys(rows, axis);
    const nlohmann::json trends = axis_trends(groups, axis, keys_drawn).json;
    for (const Measure &m : measures) {
      if (!std::all_of(rows.begin(), rows.end(), [&](const BatchGroup *g) { return g->measures.count(m.key) > 0; }))
        continue;
      std::vector<std::string> series_names;
      std::vector<std::string> blocks;
      for (const BatchGroup *g : rows) {
        const std::string name = series_name(*g, keys);
        const auto at = std::find(series_names.begin(), series_names.end(), name);
        const std::size_t index = static_cast<std::size_t>(at - series_names.begin());
        if (at == series_names.end()) {
          series_names.push_back(name);
          blocks.emplace_back();
        }
        const Statistic &s = g->measures.at(m.key);
        const double half = s.ci95.value_or(0.0);
        blocks[index] += *g->parameter(axis) +
                         format(" %.9g %.9g %.9g %.9g %d\n", s.mean, std::max(m.low, s.mean - half),
                                std::min(m.high, s.mean + half), half, s.n);
      }
      const std::string name = m.stem + "_vs_" + axis;
      std::string data = "# " + axis + " mean low high ci95 runs; low/high: mean ± ci95 clipped to [" +
                         number(m.low) + ", " + number(m.high) + "]; one block per series\n";
      std::string plot = "plot ";
      for (std::size_t i = 0; i < blocks.size(); ++i) {
        data += "# series: " + (series_names[i].empty() ? "all" : series_names[i]) + "\n" + blocks[i] + "\n\n";
        const std::string index = "'" + name + ".dat' index " + std::to_string(i);
        const std::string line = "lt " + std::to_string(i + 1);
        plot += (i ? ", " : "") + index + " using 1:3:4 with filledcurves fc " + line +
                " fs transparent solid 0.15 noborder notitle, " + index + " using 1:2 with linespoints " + line +
                " lw 2 pt 7 title " + gnuplot_string(series_names[i].empty() ? "mean ± 95 % CI" : series_names[i]) +
                " noenhanced";
      }
      const std::string trend = trend_line(trends, m.key);
      figures.push_back({name, data,
                         "set title " + gnuplot_string(m.label + " against " + axis + " (mean, 95 % CI band over seeds)" +
                                                       (trend.empty() ? "" : "\n" + trend)) +
                             " noenhanced\nset xlabel " + gnuplot_string(axis) + " noenhanced\nset ylabel " +
                             gnuplot_string(m.label) + " noenhanced\nset grid\nset key below reverse Left font ',10'\n" +
                             "set offsets graph 0.05, graph 0.05, 0, 0\nset yrange [" + number(m.low) + ":*]\n" +
                             plot + "\n"});
    }
  }
  return figures;
}

// Number and mass distributions per √2 size class, mean ± 95 % CI over the runs of each parameter
// set: one figure pair per shape (all sets when no run has a shape key), one series per set.
std::vector<Figure> batch_class_figures(const std::vector<BatchGroup> &groups) {
  const std::vector<double> edges = batch_class_edges(groups);
  std::map<std::string, std::vector<const BatchGroup *>> by_shape;
  for (const BatchGroup *g : sorted_by(groups, "rpm")) by_shape[g->parameter("shape").value_or("")].push_back(g);
  for (const BatchGroup &g : groups)
    if (!g.parameter("rpm")) by_shape[g.parameter("shape").value_or("")].push_back(&g);
  std::vector<Figure> figures;
  for (const auto &[shape, rows] : by_shape) {
    std::vector<std::string> keys;
    for (const std::string &k : series_keys(rows, "shape"))
      if (k != "V" && k != "C") keys.push_back(k);
    const std::string suffix = shape.empty() ? "" : "_shape" + shape;
    struct Kind {
      std::string stem, label;
      bool mass;
    };
    for (const Kind &kind : {Kind{"mass_classes", "mass (% of the product) per class", true},
                             Kind{"number_classes", "fragments per class", false}}) {
      const std::string name = kind.stem + suffix;
      std::string data = "# centre_mm lower_mm upper_mm mean low high ci95 runs (√2 classes (lower, upper]; " +
                         std::string(kind.mass ? "mass % of fragments and fines" : "number of fragments") +
                         "; low/high: mean ± ci95 clipped to the physical range); one block per parameter set\n";
      std::string plot = "plot ";
      for (std::size_t i = 0; i < rows.size(); ++i) {
        std::string label = series_name(*rows[i], keys);
        if (label.empty()) label = "mean ± 95 % CI";
        data += "# set: " + label + format(" (%zu runs)\n", rows[i]->products.size());
        const double shift = std::pow(1.04, static_cast<double>(i) - 0.5 * static_cast<double>(rows.size() - 1));
        for (const ClassStatistic &c : class_statistics(*rows[i], edges)) {
          const Statistic &st = kind.mass ? c.mass_percent : c.count;
          const double half = st.ci95.value_or(0.0);
          const double high = kind.mass ? std::min(100.0, st.mean + half) : st.mean + half;
          data += format("%.9g %.9g %.9g %.9g %.9g %.9g %.9g %d\n", std::sqrt(c.lower_mm * c.upper_mm) * shift,
                         c.lower_mm, c.upper_mm, st.mean, std::max(0.0, st.mean - half), high, half, st.n);
        }
        data += "\n\n";
        plot += (i ? ", " : "") + std::string("'") + name + ".dat' index " + std::to_string(i) +
                " using 1:4:5:6 with yerrorlines pt 7 ps 0.8 title " + gnuplot_string(label) + " noenhanced";
      }
      const std::string title = std::string(kind.mass ? "mass" : "number") + " distribution" +
                                (shape.empty() ? "" : ", shape " + shape) + " (mean ± 95 % CI over seeds)";
      figures.push_back({name, data,
                         "set title " + gnuplot_string(title) + " noenhanced\nset xlabel 'size (mm), √2 classes'\n" +
                             "set ylabel " + gnuplot_string(kind.label) + "\nset logscale x\nset grid\n" +
                             format("set xrange [%.9g:%.9g]\n", edges.front() / std::sqrt(2.0), edges.back() * 1.1) +
                             "set yrange [0:*]\nset key below font ',10'\n" + plot + "\n"});
    }
  }
  return figures;
}

}  // namespace

void setup_plot(CLI::App &app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string table;
    bool batch = false;
    std::string energy;
    MeasureOptions measure;
    std::string out;
    std::vector<std::string> formats = {"png", "svg"};
    std::vector<std::string> axes = {"rpm", "V", "C"};
    bool classes = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand("plot", "PNG and SVG figures (gnuplot) of a ledger or, with --batch, of run folders");
  cmd->add_option("INPUT", o->inputs, "ledger.csv, or run folders with --batch");
  cmd->add_flag("--batch", o->batch, "INPUT are run folders: plot eta, t10 and the largest fragment against rpm, V and C");
  cmd->add_option("--table", o->table,
                  "with --batch, instead of run folders: the cases of a batch CSV written earlier (batch.csv)");
  cmd->add_option("--axes", o->axes, "with --batch: header keys to plot against (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"rpm", "V", "C"}))
      ->capture_default_str();
  cmd->add_flag("--classes", o->classes,
                "with --batch: also the number and mass distributions per √2 size class of each parameter set, one pair per shape");
  cmd->add_option("--energy", o->energy,
                  "a run's timeseries.txt: plot its energy budget over time (energy_budget.png/svg)");
  add_measure_options(*cmd, o->measure);
  cmd->add_option("--out", o->out, "folder for the figures, their data and gnuplot scripts")->required();
  cmd->add_option("--format", o->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  cmd->callback([o] {
    const ProductOptions options = o->measure.product_options();
    std::vector<Figure> figures;
    if (!o->energy.empty()) figures.push_back(energy_budget_figure(read_named_table(o->energy),
                                                                 run_scene_title(std::filesystem::path(o->energy).parent_path().string())));
    if (!o->table.empty() && !o->batch) throw std::runtime_error("plot: --table goes with --batch");
    if (o->batch && !o->table.empty()) {
      const std::vector<BatchGroup> groups = batch_input(o->inputs, o->table, options, {});
      std::vector<Figure> batch = batch_figures(groups, o->axes);
      if (batch.empty()) throw std::runtime_error("plot --batch: no case has an rpm, V or C column");
      if (o->classes) throw std::runtime_error("plot --batch --table: --classes needs the run folders");
      figures.insert(figures.end(), batch.begin(), batch.end());
    } else if (o->inputs.empty() && !o->energy.empty()) {
      // the energy budget alone
    } else if (o->inputs.empty()) {
      throw std::runtime_error("plot: give a ledger, run folders with --batch, or --energy TIMESERIES");
    } else if (o->batch) {
      const std::vector<BatchGroup> groups = collect_batch(o->inputs, options, {});
      std::vector<Figure> batch = batch_figures(groups, o->axes);
      if (batch.empty()) throw std::runtime_error("plot --batch: no run has an rpm, V or C header key");
      if (o->classes)
        for (Figure &f : batch_class_figures(groups)) batch.push_back(std::move(f));
      figures.insert(figures.end(), batch.begin(), batch.end());
    } else {
      if (o->inputs.size() != 1)
        throw std::runtime_error("plot: give one ledger (or run folders with --batch), given " +
                                 std::to_string(o->inputs.size()));
      const Ledger ledger = read_run_ledger(o->inputs[0]);
      std::vector<Figure> product = product_figures(ledger, compute_product(ledger, options));
      figures.insert(figures.end(), product.begin(), product.end());
    }
    draw_all(o->out, figures, o->formats);
  });
}

}  // namespace crush::post
