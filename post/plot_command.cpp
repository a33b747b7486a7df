// crush-post plot: PNG and SVG figures drawn by gnuplot (pngcairo and svg terminals) from data
// files written beside them: number histogram, mass distribution, cumulative passing (log size) of a
// ledger; eta and t10 against rpm / V / C with 95 % error bars for a batch; the energy budget of a
// run over time from its timeseries.txt (docs/model.md §8).
#include "post/post.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace crush::post {
namespace {

struct Figure {
  std::string name;     // file stem in the output folder
  std::string data;     // contents of <name>.dat
  std::string commands; // gnuplot commands after terminal/output, reading '<name>.dat'
};

std::string quoted(const std::string &text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// Writes data and script, runs gnuplot once per format into temporary files, then renames them.
void draw(const std::string &dir, const Figure &f, const std::vector<std::string> &formats) {
  std::vector<OutputFile> files = {{dir + "/" + f.name + ".dat", f.data}};
  std::string script = "# gnuplot script written by crush-post; run in this folder: gnuplot " + f.name + ".gp\n";
  for (const std::string &fmt : formats) {
    script += fmt == "png" ? "set terminal pngcairo size 900,600 font 'sans,11'\n"
                           : "set terminal svg size 900,600 font 'sans,11'\n";
    script += "set output '" + f.name + "." + fmt + ".tmp'\n" + f.commands + "unset output\n";
  }
  files.push_back({dir + "/" + f.name + ".gp", script});
  write_outputs(files);
  if (run_program({"gnuplot", f.name + ".gp"}, dir) != 0)
    throw std::runtime_error("gnuplot failed on " + dir + "/" + f.name + ".gp");
  for (const std::string &fmt : formats) {
    const std::string done = dir + "/" + f.name + "." + fmt;
    if (std::rename((done + ".tmp").c_str(), done.c_str()) != 0)
      throw std::runtime_error("gnuplot wrote no " + done);
  }
  // The script writes to .tmp names; leave one that redraws the final files.
  std::string redraw = script;
  for (const std::string &fmt : formats) {
    const std::string from = "." + fmt + ".tmp'", to = "." + fmt + "'";
    for (size_t at; (at = redraw.find(from)) != std::string::npos;) redraw.replace(at, from.size(), to);
  }
  write_outputs({{dir + "/" + f.name + ".gp", redraw}});
}

std::vector<Figure> product_figures(const Product &p, const std::string &title) {
  const std::string size = to_string(p.size);
  std::string bins = "# lower_mm upper_mm centre_mm count mass_percent\n";
  for (const SizeBin &b : p.bins)
    bins += format("%.9g %.9g %.9g %d %.9g\n", b.lower_mm, b.upper_mm, 0.5 * (b.lower_mm + b.upper_mm), b.count,
                   b.mass_percent);
  const std::string common = "set title " + quoted(title) + " noenhanced\nset xlabel " +
                             quoted("size " + size + " (mm)") + " noenhanced\nset grid\nset key off\n" +
                             "set style fill solid 0.6 border -1\nset boxwidth " + format("%.9g", p.bin_mm) +
                             " absolute\nset xrange [0:*]\nset yrange [0:*]\n";
  std::vector<Figure> figures;
  figures.push_back({"number_histogram", bins,
                     common + "set ylabel 'number of fragments'\nplot 'number_histogram.dat' using 3:4 with boxes\n"});
  figures.push_back({"mass_distribution", bins,
                     common + "set ylabel 'mass (% of feed)'\nplot 'mass_distribution.dat' using 3:5 with boxes\n"});
  std::string curve = "# sieve_mm passing_percent\n";
  for (const SievePassing &s : p.passing) curve += format("%.9g %.9g\n", s.sieve_mm, s.percent);
  curve += "\n\n# size_mm passing_percent (points of the log-interpolated curve at the fragment sizes)\n";
  for (const SievePassing &c : p.curve) curve += format("%.9g %.9g\n", c.sieve_mm, c.percent);
  curve += format("\n\n# t10: size_mm percent\n%.9g %.9g\n", p.t10_size_mm, p.t10_percent);
  figures.push_back({"cumulative_passing", curve,
                     "set title " + quoted(title) + " noenhanced\nset xlabel " + quoted("size " + size + " (mm)") +
                         " noenhanced\nset ylabel 'cumulative mass passing (%)'\nset logscale x\nset grid\n"
                         "set yrange [0:100]\nset key left top\n"
                         "plot 'cumulative_passing.dat' index 1 using 1:2 with lines lw 2 title 'curve (log-size interpolation)', "
                         "'' index 0 using 1:2 with points pt 7 ps 1.3 title 'sieves', "
                         "'' index 2 using 1:2 with points pt 5 ps 1.5 title 't10 at feed size / 10'\n"});
  return figures;
}

std::vector<Figure> batch_figures(const std::vector<BatchGroup> &groups) {
  std::vector<Figure> figures;
  for (const std::string axis : {"rpm", "V", "C"}) {
    const std::vector<const BatchGroup *> rows = sorted_by(groups, axis);
    if (rows.empty()) continue;
    for (const auto &[measure, label] : {std::pair<std::string, std::string>{"eta", "eta"},
                                         {"t10_percent", "t10 (%)"}}) {
      // One series per combination of the other parameters.
      std::vector<std::string> series_names;
      std::vector<std::string> blocks;
      for (const BatchGroup *g : rows) {
        std::string others;
        for (const auto &[k, v] : g->parameters)
          if (k != axis) others += (others.empty() ? "" : " ") + k + "=" + v;
        const auto at = std::find(series_names.begin(), series_names.end(), others);
        size_t index = at - series_names.begin();
        if (at == series_names.end()) {
          series_names.push_back(others);
          blocks.emplace_back();
        }
        const Statistic &s = g->measures.at(measure);
        blocks[index] += *g->parameter(axis) + format(" %.9g %.9g %d\n", s.mean, s.ci95.value_or(0.0), s.n);
      }
      const std::string name = (measure == "eta" ? "eta" : "t10") + std::string("_vs_") + axis;
      std::string data = "# " + axis + " mean ci95 runs; one block per series\n";
      std::string plot = "plot ";
      for (size_t i = 0; i < blocks.size(); ++i) {
        data += "# series: " + (series_names[i].empty() ? "all" : series_names[i]) + "\n" + blocks[i] + "\n\n";
        plot += (i ? ", " : "") + std::string("'") + name + ".dat' index " + std::to_string(i) +
                " using 1:2:3 with yerrorlines pt 7 title " + quoted(series_names[i].empty() ? "mean ± 95 % CI" : series_names[i]) +
                " noenhanced";
      }
      figures.push_back({name, data,
                         "set title " + quoted(label + " against " + axis + " (mean ± 95 % CI)") +
                             " noenhanced\nset xlabel " + quoted(axis) + " noenhanced\nset ylabel " + quoted(label) +
                             " noenhanced\nset grid\nset key outside right\nset offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n" +
                             plot + "\n"});
    }
  }
  return figures;
}

// The energy budget of a run (docs/model.md §8) from the time series the decks write: a header row
// "# name(unit) name ..." and rows of numbers; columns are found by name. Top: the terms (J/kg of
// feed) against time; bottom: energy_residual. At most about 4000 rows are plotted (evenly thinned).
Figure energy_figure(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("plot --energy: cannot read " + path);
  std::map<std::string, size_t> column;
  std::vector<std::vector<double>> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    if (!line.empty() && line[0] == '#') {
      if (!column.empty()) continue;
      std::string word;
      words >> word;  // '#'
      for (size_t i = 0; words >> word; ++i) column[word.substr(0, word.find('('))] = i;
      continue;
    }
    std::vector<double> values;
    for (std::string word; words >> word;) {
      char *end = nullptr;
      values.push_back(std::strtod(word.c_str(), &end));
      if (*end != '\0') throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number: " + word);
    }
    if (!values.empty()) rows.push_back(std::move(values));
  }
  const std::vector<std::pair<std::string, std::string>> terms = {
      {"e_input", "input"},           {"e_kinetic", "kinetic"},   {"e_potential", "potential"},
      {"e_elastic", "elastic stored"}, {"e_hysteresis", "normal hysteresis"}, {"e_friction", "friction"},
      {"e_fracture", "fracture (lost - created)"}, {"e_fines", "fines"}, {"e_walls", "work of the walls"}};
  std::vector<size_t> at;
  for (const std::string &name : {std::string("time"), std::string("energy_residual")}) {
    if (!column.count(name)) throw std::runtime_error(path + ": no column " + name + " (a deck's timeseries.txt)");
    at.push_back(column.at(name));
  }
  for (const auto &[name, label] : terms) {
    if (!column.count(name)) throw std::runtime_error(path + ": no column " + name + " (a deck's timeseries.txt)");
    at.push_back(column.at(name));
  }
  if (rows.empty()) throw std::runtime_error(path + ": no rows");
  std::string data = "# time_ms energy_residual";
  for (const auto &[name, label] : terms) data += " " + name + "(J/kg)";
  data += "\n";
  const size_t stride = std::max<size_t>(1, rows.size() / 4000);
  for (size_t r = 0; r < rows.size(); ++r) {
    if (r % stride != 0 && r + 1 != rows.size()) continue;
    for (size_t k = 0; k < at.size(); ++k) {
      if (at[k] >= rows[r].size())
        throw std::runtime_error(path + ": row " + std::to_string(r + 1) + " has too few columns");
      const double v = rows[r][at[k]];
      data += format(k ? " %.9g" : "%.9g", k == 0 ? 1e3 * v : v);
    }
    data += "\n";
  }
  std::string plot = "plot ";
  for (size_t k = 0; k < terms.size(); ++k)
    plot += (k ? ", " : "") + std::string("'energy_budget.dat' using 1:") + std::to_string(k + 3) +
            " with lines lw " + (k == 0 ? "3 dt 2" : "2") + " title " + quoted(terms[k].second);
  const std::string commands =
      "set multiplot layout 2,1 title " + quoted("energy budget: " + path) + " noenhanced\n"
      "set lmargin at screen 0.1\nset rmargin at screen 0.7\nset autoscale xfix\n"
      "set size 1,0.68\nset origin 0,0.32\nset grid\nset key at screen 0.99, screen 0.9 right top\n"
      "set ylabel 'J/kg of feed'\n"
      "set format x ''\n" + plot + "\n"
      "set size 1,0.32\nset origin 0,0\nset format x '%g'\nset xlabel 'time (ms)'\n"
      "set ylabel 'residual'\nset logscale y\nset format y '10^{%L}'\nset key off\n"
      "plot 'energy_budget.dat' using 1:($2 > 0 ? $2 : 1e-16) with lines lw 2 title 'energy residual'\n"
      "unset logscale y\nunset multiplot\n";
  return {"energy_budget", data, commands};
}

}  // namespace

void setup_plot(CLI::App &app) {
  struct Options {
    std::vector<std::string> inputs;
    bool batch = false;
    std::string energy;
    MeasureOptions measure;
    std::string out;
    std::vector<std::string> formats = {"png", "svg"};
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand("plot", "PNG and SVG figures (gnuplot) of a ledger or, with --batch, of run folders");
  cmd->add_option("INPUT", o->inputs, "ledger.csv, or run folders with --batch");
  cmd->add_flag("--batch", o->batch, "INPUT are run folders: plot eta and t10 against rpm, V and C");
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
    if (!o->energy.empty()) figures.push_back(energy_figure(o->energy));
    if (o->inputs.empty() && !o->energy.empty()) {
      // the energy budget alone
    } else if (o->inputs.empty()) {
      throw std::runtime_error("plot: give a ledger, run folders with --batch, or --energy TIMESERIES");
    } else if (o->batch) {
      std::vector<Figure> batch = batch_figures(collect_batch(o->inputs, options, {}));
      if (batch.empty()) throw std::runtime_error("plot --batch: no run has an rpm, V or C header key");
      figures.insert(figures.end(), batch.begin(), batch.end());
    } else {
      if (o->inputs.size() != 1)
        throw std::runtime_error("plot: give one ledger (or run folders with --batch), given " +
                                 std::to_string(o->inputs.size()));
      const Product p = compute_product(read_ledger(o->inputs[0]), options);
      std::vector<Figure> product = product_figures(p, o->inputs[0]);
      figures.insert(figures.end(), product.begin(), product.end());
    }
    std::filesystem::create_directories(o->out);
    for (const Figure &f : figures) {
      draw(o->out, f, o->formats);
      for (const std::string &fmt : o->formats) std::cout << o->out << "/" << f.name << "." << fmt << "\n";
    }
  });
}

}  // namespace crush::post
