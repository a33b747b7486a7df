// crush-post: shared pieces of the sub-commands (product, batch, plot, events, shapes).
#ifndef CRUSH_POST_POST_H
#define CRUSH_POST_POST_H

#include "model/first_impact.h"
#include "model/product.h"
#include "calibration/process.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crush::post {

// Options shared by product, batch and plot: size definition, bin width, sieves.
struct MeasureOptions {
  std::string size = "d_eq";
  double bin_mm = 1.0;
  std::vector<double> sieves_mm = standard_sieves_mm();
  double impact_radius = -1.0;  // < 0: each ledger header's
  ProductOptions product_options() const;
};
void add_measure_options(CLI::App &command, MeasureOptions &options);
// An option's check: a number > 0 in the given unit, refused with a readable message.
CLI::Validator positive_number(const std::string &unit);

// One file to write; all outputs of a command are prepared first and written at the end, each
// atomically, so a bad input leaves nothing behind.
struct OutputFile {
  std::string path, text;
};
void write_outputs(const std::vector<OutputFile> &files);

// A CSV table whose first line is its column row, and beside it (FILE.csv -> FILE.json) what it was
// computed from: `about` plus "table" (the CSV's file name) and "columns" (its column names, in order).
std::vector<OutputFile> csv_table(const std::string &path, const std::string &text, nlohmann::json about);

std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

// The program's own command line (for re-running itself under xvfb-run).
void set_command_line(int argc, char **argv);
const std::vector<std::string> &command_line();


// Thrown to end crush-post with a given exit status (e.g. that of a re-run under xvfb-run, which
// printed its own messages).
struct ExitStatus {
  int code;
};

// product: the JSON object of the fixed interface (plus extras), the bin and sieve CSV tables, and
// the readable table.
nlohmann::json product_json(const Product &p, const std::string &ledger_path);
std::string product_bins_csv(const Product &p);
std::string product_sieves_csv(const Product &p);
std::string product_table(const Product &p, const std::string &ledger_path);

// events: where the breakage events' energy came from. Events (damage and breakage) whose e_c
// jumped by more than the factor times the fracture energy in one step (crush::jumped), and the
// partners of the breakage events' contacts.
struct Provenance {
  int breakage = 0, jumps = 0, breakage_jumps = 0;
  int walls_only = 0, bodies_only = 0, both = 0, none = 0;
  double loaded_over_e_c = 0.0;   // mean over breakage events of e_loaded / e_c
  double inherited_mean = 0.0;    // mean e_inherited of breakage events, J/kg
};
Provenance provenance(const std::vector<BreakageEvent> &events, double jump_factor);
std::string provenance_text(const Provenance &p, double jump_factor);
// The events.csv a run wrote beside its ledger.
std::string events_beside(const std::string &ledger_path);
// Where a run's first impact is looked for (crush::first_impact): `given` (m), else the radius
// its header names (impact_radius; 0 without one).
double first_impact_radius(const Ledger &ledger, const std::string &ledger_path, std::optional<double> given);
std::string first_impact_text(const FirstImpact &f);

// batch: runs grouped by parameter set (all header keys but seed, time, feed_mass, feed_size,
// e_dissipated and ignored ones), each measure as mean and 95 % confidence interval.
struct Statistic {
  int n = 0;
  double mean = 0.0, sd = 0.0;
  std::optional<double> ci95;  // half-width, Student t; none for n < 2
};
Statistic statistic(const std::vector<double> &values);

struct BatchGroup {
  std::vector<std::pair<std::string, std::string>> parameters;  // sorted by key
  std::vector<std::string> ledgers;
  std::vector<long long> seeds;
  std::vector<Product> products;
  std::vector<std::vector<Piece>> pieces;     // per run: fragments and fines rows, sizes in mm
  std::vector<FirstImpact> impacts;           // per run, from its events.csv (empty without one)
  std::map<std::string, std::vector<double>> values;  // per measure, one value per run
  std::map<std::string, Statistic> measures;  // eta, t10_percent, largest_mm, ... passing_<s>
  int runs = 0;
  std::optional<std::string> parameter(const std::string &key) const;
};
// The measures in table order, the passing ones last.
std::vector<std::string> batch_measure_names(const std::vector<double> &sieves_mm);
std::vector<BatchGroup> collect_batch(const std::vector<std::string> &dirs, const ProductOptions &options,
                                      const std::vector<std::string> &ignored_keys);
// The cases of a batch CSV written earlier (batch.csv, batch_<axis>.csv: the parameters, runs, and
// mean and ci95 of every measure) when the run folders are gone: measures only, no runs' values.
std::vector<BatchGroup> read_batch_table(const std::string &path);
// The cases from run folders (collect_batch) or from a batch CSV (read_batch_table): exactly one of them.
std::vector<BatchGroup> batch_input(const std::vector<std::string> &dirs, const std::string &table,
                                    const ProductOptions &options, const std::vector<std::string> &ignored_keys);
// Groups having the key, sorted by its value (numerically where it is a number).
std::vector<const BatchGroup *> sorted_by(const std::vector<BatchGroup> &groups, const std::string &key);
// Keys that a series of cases against `axis` is told apart by: the other parameters that vary among
// the groups, less those that follow from the shape (H, V, C) or make the axis (the shape, against V
// or C).
std::vector<std::string> series_keys(const std::vector<const BatchGroup *> &rows, const std::string &axis);
// The groups having the axis key, series after series (in the order of their keys' values), each
// in axis order.
std::vector<const BatchGroup *> sorted_in_series(const std::vector<BatchGroup> &groups, const std::string &axis);
// "shape=1" of a group's series keys ("" for none).
std::string series_name(const BatchGroup &group, const std::vector<std::string> &keys);

// Trend statistics against one axis (trends.cpp, src/model/statistics.h): per series and measure,
// the monotone trend (Jonckheere–Terpstra over the runs; the Welch straight-line contrast over the
// case means), a peak or dip inside the range, the Welch differences of neighbouring cases with 95 %
// intervals, and the seeds per case that would resolve each at 80 % power.
struct AxisTrends {
  std::string axis;
  std::string csv_trends, csv_differences;  // trends_<axis>.csv, differences_<axis>.csv
  nlohmann::json json;                      // the same, with the tests named
  std::string markdown;                     // sentences and the η table for a README
};
AxisTrends axis_trends(const std::vector<BatchGroup> &groups, const std::string &axis,
                       const std::vector<std::string> &measures);
// A p-value in two digits, three near 0.05 (so that a resolved p never reads "0.05").
std::string p_text(double p);
// The metadata of a CSV table (its columns and what they mean), written beside it as <stem>.json.
nlohmann::json trends_metadata(const std::string &table, const nlohmann::json &about);

// Edges of the √2 size classes (mm): the standard sieves 0.85 .. 19 mm continued by factors of √2
// both ways until they hold sizes smallest_mm .. largest_mm; class k is (edges[k-1], edges[k]].
std::vector<double> root2_edges(double smallest_mm, double largest_mm);

// The size distributions of a parameter set over its runs, per √2 class: the number of fragments
// and the mass % of the product (fragments and fines), each as mean and 95 % interval over runs.
struct ClassStatistic {
  double lower_mm = 0.0, upper_mm = 0.0;
  Statistic count, mass_percent;
};
// The classes of all groups on common edges (those of every piece of every run).
std::vector<double> batch_class_edges(const std::vector<BatchGroup> &groups);
std::vector<ClassStatistic> class_statistics(const BatchGroup &group, const std::vector<double> &edges);

void setup_product(CLI::App &app);
void setup_batch(CLI::App &app);
void setup_plot(CLI::App &app);
void setup_events(CLI::App &app);
void setup_shapes(CLI::App &app);
void setup_series(CLI::App &app);
void setup_stream(CLI::App &app);

}  // namespace crush::post

#endif
