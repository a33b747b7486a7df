// crush-post plot: PNG and SVG figures drawn by gnuplot (pngcairo and svg terminals) from data
// files written beside them: number histogram, mass distribution, cumulative passing (log size) of a
// ledger; eta and t10 against rpm / V / C with 95 % error bars for a batch.
#include "post/post.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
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

}  // namespace

void setup_plot(CLI::App &app) {
  struct Options {
    std::vector<std::string> inputs;
    bool batch = false;
    MeasureOptions measure;
    std::string out;
    std::vector<std::string> formats = {"png", "svg"};
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand("plot", "PNG and SVG figures (gnuplot) of a ledger or, with --batch, of run folders");
  cmd->add_option("INPUT", o->inputs, "ledger.csv, or run folders with --batch")->required();
  cmd->add_flag("--batch", o->batch, "INPUT are run folders: plot eta and t10 against rpm, V and C");
  add_measure_options(*cmd, o->measure);
  cmd->add_option("--out", o->out, "folder for the figures, their data and gnuplot scripts")->required();
  cmd->add_option("--format", o->formats, "png, svg or both (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  cmd->callback([o] {
    const ProductOptions options = o->measure.product_options();
    std::vector<Figure> figures;
    if (o->batch) {
      figures = batch_figures(collect_batch(o->inputs, options, {}));
      if (figures.empty()) throw std::runtime_error("plot --batch: no run has an rpm, V or C header key");
    } else {
      if (o->inputs.size() != 1)
        throw std::runtime_error("plot: give one ledger (or run folders with --batch), given " +
                                 std::to_string(o->inputs.size()));
      const Product p = compute_product(read_ledger(o->inputs[0]), options);
      figures = product_figures(p, o->inputs[0]);
    }
    std::filesystem::create_directories(o->out);
    for (const Figure &f : figures) {
      draw(o->out, f, o->formats);
      for (const std::string &fmt : o->formats) std::cout << o->out << "/" << f.name << "." << fmt << "\n";
    }
  });
}

}  // namespace crush::post
