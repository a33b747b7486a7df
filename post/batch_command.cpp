// crush-post batch DIR...: runs grouped by parameter set, mean and 95 % confidence interval of each
// measure, tables against rotor speed (rpm), aspect ratio (V) and face count (C).
#include "post/post.h"
#include "post/run_ledger.h"

#include "model/arguments.h"
#include "model/csv.h"
#include "model/statistics.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>

namespace crush::post {
namespace {

namespace fs = std::filesystem;

// Every ledger.csv in the given folders: DIR/ledger.csv itself, or all below DIR.
std::vector<std::string> find_ledgers(const std::vector<std::string> &dirs) {
  std::vector<std::string> ledgers;
  for (const std::string &dir : dirs) {
    if (!fs::is_directory(dir)) throw std::runtime_error("batch: DIR " + dir + " is not a folder");
    if (fs::is_regular_file(fs::path(dir) / "ledger.csv")) {
      ledgers.push_back((fs::path(dir) / "ledger.csv").string());
      continue;
    }
    std::vector<std::string> found;
    for (const auto &entry : fs::recursive_directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().filename() == "ledger.csv") found.push_back(entry.path().string());
    if (found.empty()) throw std::runtime_error("batch: no ledger.csv in or below " + dir);
    std::sort(found.begin(), found.end());
    ledgers.insert(ledgers.end(), found.begin(), found.end());
  }
  return ledgers;
}

// −1, 0, 1: numbers by value, other texts alphabetically.
int compare_values(const std::string &a, const std::string &b) {
  const auto na = args::parse_real(a), nb = args::parse_real(b);
  if (na && nb) return *na < *nb ? -1 : *na > *nb ? 1 : 0;
  return a < b ? -1 : a > b ? 1 : 0;
}

std::string passing_name(double sieve_mm) { return format("passing_%g", sieve_mm); }

std::string parameters_text(const BatchGroup &g, const std::string &skip = "") {
  std::string text;
  for (const auto &[k, v] : g.parameters)
    if (k != skip) text += (text.empty() ? "" : " ") + k + "=" + v;
  return text.empty() ? "-" : text;
}

std::string ci_text(const Statistic &s) {
  return s.ci95 ? format("%.4g ± %.3g", s.mean, *s.ci95) : format("%.4g", s.mean);
}

nlohmann::json statistic_json(const Statistic &s) {
  return {{"n", s.n}, {"mean", s.mean}, {"sd", s.sd},
          {"ci95", s.ci95 ? nlohmann::json(*s.ci95) : nlohmann::json()}};
}

}  // namespace

Statistic statistic(const std::vector<double> &values) {
  const stats::Summary summary = stats::summarize(values);
  return {summary.n, summary.mean, summary.sd, stats::ci95_half_width(summary)};
}

std::optional<std::string> BatchGroup::parameter(const std::string &key) const {
  for (const auto &[k, v] : parameters)
    if (k == key) return v;
  return std::nullopt;
}

std::vector<std::string> batch_measure_names(const std::vector<double> &sieves_mm) {
  std::vector<std::string> names = {"eta", "t10_percent", "largest_mm", "mean_mm", "count",
                                    "fines_mass_kg", "e_dissipated_J_per_kg", "impact_speed_m_s",
                                    "impact_angle_deg", "cycles_before_breakage"};
  std::vector<double> sieves = sieves_mm;
  std::sort(sieves.begin(), sieves.end());
  for (double s : sieves) names.push_back(passing_name(s));
  return names;
}

std::string events_beside(const std::string &ledger_path) {
  return (std::filesystem::path(ledger_path).parent_path() / "events.csv").string();
}

double first_impact_radius(const Ledger &ledger, const std::string &ledger_path, std::optional<double> given) {
  if (given) return *given;
  const auto r = ledger.header.find("impact_radius");
  if (!r) return 0.0;
  const std::optional<double> value = args::parse_real(*r);
  if (!value || *value < 0.0)
    throw std::runtime_error(ledger_path + ": impact_radius = '" + *r + "' must be a length >= 0 m");
  return *value;
}

std::vector<BatchGroup> collect_batch(const std::vector<std::string> &dirs, const ProductOptions &options,
                                      const std::vector<std::string> &ignored_keys) {
  std::set<std::string> ignored(ignored_keys.begin(), ignored_keys.end());
  ignored.insert("e_dissipated");
  ignored.insert("interrupted");  // incomplete runs (--allow-incomplete) join their parameter set
  ignored.insert("tend");
  ignored.insert("failed");
  ignored.insert("retired");  // counts of bodies taken out (retire_below/retire_rest): results, not parameters
  ignored.insert("lost");
  ignored.insert("impact_radius");  // where the first impact is looked for: a measure's setting
  std::map<std::vector<std::pair<std::string, std::string>>, BatchGroup> groups;
  for (const std::string &path : find_ledgers(dirs)) {
    const Ledger ledger = read_run_ledger(path);
    std::vector<std::pair<std::string, std::string>> key;
    for (const auto &kv : ledger.header.extra)
      if (!ignored.count(kv.first)) key.push_back(kv);
    std::sort(key.begin(), key.end());
    BatchGroup &g = groups[key];
    g.parameters = key;
    g.ledgers.push_back(path);
    g.seeds.push_back(ledger.header.seed);
    g.products.push_back(compute_product(ledger, options));
    g.pieces.push_back(ledger_pieces(ledger, options.size));
    const std::string events = events_beside(path);
    g.impacts.push_back(std::filesystem::exists(events)
                            ? first_impact(read_events(events), first_impact_radius(ledger, path, options.impact_radius))
                            : FirstImpact{});
  }
  std::vector<BatchGroup> out;
  for (auto &[key, g] : groups) {
    std::map<std::string, std::vector<double>> values;
    bool all_energy = true;
    for (const Product &p : g.products) {
      values["eta"].push_back(p.eta);
      values["t10_percent"].push_back(p.t10_percent);
      values["largest_mm"].push_back(p.largest_mm);
      values["mean_mm"].push_back(p.mean_mm);
      values["count"].push_back(p.count);
      values["fines_mass_kg"].push_back(p.fines_mass_kg);
      if (p.e_dissipated) values["e_dissipated_J_per_kg"].push_back(*p.e_dissipated);
      else all_energy = false;
      for (const SievePassing &s : p.passing) values[passing_name(s.sieve_mm)].push_back(s.percent);
    }
    for (const FirstImpact &f : g.impacts) {  // the runs whose log has them
      if (f.speed) values["impact_speed_m_s"].push_back(*f.speed);
      if (f.angle_deg) values["impact_angle_deg"].push_back(*f.angle_deg);
      if (f.cycles_before_breakage) values["cycles_before_breakage"].push_back(*f.cycles_before_breakage);
    }
    if (!all_energy) values.erase("e_dissipated_J_per_kg");
    for (const auto &[name, v] : values) g.measures[name] = statistic(v);
    g.values = std::move(values);
    g.runs = static_cast<int>(g.products.size());
    std::vector<long long> seeds = g.seeds;
    std::sort(seeds.begin(), seeds.end());
    if (std::adjacent_find(seeds.begin(), seeds.end()) != seeds.end())
      std::cerr << "crush-post: warning: runs with the same seed in parameter set " << parameters_text(g)
                << " (the same run twice?)\n";
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<BatchGroup> read_batch_table(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("batch --table: cannot read " + path);
  std::vector<std::string> columns;
  std::vector<BatchGroup> groups;
  for (const csv::Record &record : csv::read_records(in)) {
    const std::vector<std::string> &fields = record.fields;
    const std::string where = csv::where(path, record.line);
    if (columns.empty()) {
      columns = fields;
      if (std::find(columns.begin(), columns.end(), "runs") == columns.end())
        throw std::runtime_error(where + "no column 'runs': not a table of crush-post batch");
      continue;
    }
    if (fields.size() != columns.size())
      throw std::runtime_error(where + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(columns.size()));
    BatchGroup g;
    const auto runs_at = std::find(columns.begin(), columns.end(), "runs") - columns.begin();
    for (std::ptrdiff_t i = 0; i < runs_at; ++i)
      if (!fields[i].empty()) g.parameters.emplace_back(columns[i], fields[i]);
    std::sort(g.parameters.begin(), g.parameters.end());
    const auto runs = args::parse_real(fields[runs_at]);
    if (!runs || *runs < 1) throw std::runtime_error(where + "runs = '" + fields[runs_at] + "'; allowed: a count >= 1");
    g.runs = static_cast<int>(*runs);
    for (std::size_t i = runs_at + 1; i + 1 < columns.size(); ++i) {
      const std::string &c = columns[i];
      if (c.size() < 5 || c.compare(c.size() - 5, 5, "_mean") != 0 || columns[i + 1] != c.substr(0, c.size() - 5) + "_ci95")
        continue;
      if (fields[i].empty()) continue;
      const auto mean = args::parse_real(fields[i]);
      const auto half = fields[i + 1].empty() ? std::optional<double>() : args::parse_real(fields[i + 1]);
      if (!mean || (!fields[i + 1].empty() && !half))
        throw std::runtime_error(where + c + " or its ci95 is not a number");
      const stats::Summary s = half ? stats::summary_from_ci95(g.runs, *mean, *half) : stats::Summary{g.runs, *mean, 0.0};
      g.measures[c.substr(0, c.size() - 5)] = {s.n, s.mean, s.sd, half};
    }
    groups.push_back(std::move(g));
  }
  if (groups.empty()) throw std::runtime_error("batch --table: no cases in " + path);
  return groups;
}

std::vector<double> batch_class_edges(const std::vector<BatchGroup> &groups) {
  double smallest = 0.0, largest = 0.0;
  bool any = false;
  for (const BatchGroup &g : groups)
    for (const std::vector<Piece> &run : g.pieces)
      for (const Piece &p : run) {
        smallest = any ? std::min(smallest, p.size_mm) : p.size_mm;
        largest = any ? std::max(largest, p.size_mm) : p.size_mm;
        any = true;
      }
  return any ? root2_edges(smallest, largest) : standard_sieves_mm();
}

std::vector<ClassStatistic> class_statistics(const BatchGroup &group, const std::vector<double> &edges) {
  std::vector<std::vector<double>> counts(edges.size()), masses(edges.size());
  for (const std::vector<Piece> &run : group.pieces) {
    double total = 0.0;
    for (const Piece &p : run) total += p.mass_kg;
    std::vector<double> count(edges.size(), 0.0), mass(edges.size(), 0.0);
    for (const Piece &p : run) {
      const auto at = std::lower_bound(edges.begin(), edges.end(), p.size_mm * (1.0 - 1e-9));
      const std::size_t k = std::min(static_cast<std::size_t>(at - edges.begin()), edges.size() - 1);
      if (!p.fines) count[k] += 1.0;
      if (total > 0.0) mass[k] += 100.0 * p.mass_kg / total;
    }
    for (std::size_t k = 0; k < edges.size(); ++k) {
      counts[k].push_back(count[k]);
      masses[k].push_back(mass[k]);
    }
  }
  std::vector<ClassStatistic> out(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    out[k].lower_mm = k ? edges[k - 1] : edges[0] / std::sqrt(2.0);
    out[k].upper_mm = edges[k];
    out[k].count = statistic(counts[k]);
    out[k].mass_percent = statistic(masses[k]);
  }
  return out;
}

std::vector<const BatchGroup *> sorted_by(const std::vector<BatchGroup> &groups, const std::string &key) {
  std::vector<const BatchGroup *> out;
  for (const BatchGroup &g : groups)
    if (g.parameter(key)) out.push_back(&g);
  std::stable_sort(out.begin(), out.end(), [&](const BatchGroup *a, const BatchGroup *b) {
    if (const int c = compare_values(*a->parameter(key), *b->parameter(key))) return c < 0;
    return parameters_text(*a, key) < parameters_text(*b, key);
  });
  return out;
}

std::vector<const BatchGroup *> sorted_in_series(const std::vector<BatchGroup> &groups, const std::string &axis) {
  std::vector<const BatchGroup *> rows = sorted_by(groups, axis);
  const std::vector<std::string> keys = series_keys(rows, axis);
  std::stable_sort(rows.begin(), rows.end(), [&](const BatchGroup *a, const BatchGroup *b) {
    for (const std::string &k : keys)
      if (const int c = compare_values(a->parameter(k).value_or(""), b->parameter(k).value_or(""))) return c < 0;
    return false;
  });
  return rows;
}

std::vector<std::string> series_keys(const std::vector<const BatchGroup *> &rows, const std::string &axis) {
  std::map<std::string, std::set<std::string>> values;
  for (const BatchGroup *g : rows)
    for (const auto &[k, v] : g->parameters) values[k].insert(v);
  const bool shape_axis = axis == "V" || axis == "C";
  std::vector<std::string> keys;
  for (const auto &[k, v] : values) {
    if (k == axis || k == "H" || v.size() < 2) continue;
    if (shape_axis && k == "shape") continue;
    if (!shape_axis && (k == "V" || k == "C") && values.count("shape")) continue;
    keys.push_back(k);
  }
  return keys;
}

std::string series_name(const BatchGroup &group, const std::vector<std::string> &keys) {
  std::string name;
  for (const std::string &k : keys) name += (name.empty() ? "" : " ") + k + "=" + group.parameter(k).value_or("-");
  return name;
}

namespace {

std::set<std::string> parameter_keys(const std::vector<BatchGroup> &groups) {
  std::set<std::string> keys;
  for (const BatchGroup &g : groups)
    for (const auto &kv : g.parameters) keys.insert(kv.first);
  return keys;
}

// One row per parameter set: its parameters, the number of runs, mean and ci95 of every measure.
std::string batch_csv(const std::vector<const BatchGroup *> &rows, const std::set<std::string> &keys,
                      const std::vector<std::string> &names) {
  std::string text;
  for (const std::string &k : keys) text += k + ",";
  text += "runs";
  for (const std::string &n : names) text += "," + n + "_mean," + n + "_ci95";
  text += "\n";
  for (const BatchGroup *g : rows) {
    for (const std::string &k : keys) text += g->parameter(k).value_or("") + ",";
    text += std::to_string(g->runs);
    for (const std::string &n : names) {
      const auto it = g->measures.find(n);
      if (it == g->measures.end()) text += ",,";
      else text += format(",%.9g,", it->second.mean) + (it->second.ci95 ? format("%.9g", *it->second.ci95) : "");
    }
    text += "\n";
  }
  return text;
}

// What a batch table was computed from (its JSON beside it).
nlohmann::json batch_table_metadata(const ProductOptions &options, const std::string &input, bool classes) {
  nlohmann::json j = {{"input", input},
                      {"size_definition", to_string(options.size)},
                      {"units", "mm"},
                      {"eta_bin_mm", options.bin_mm},
                      {"ci95", "95 % Student-t half-width over the runs of a parameter set: mean ± ci95"}};
  if (classes) {
    j["classes"] = "sqrt(2) classes (lower_mm, upper_mm]";
    j["mass_percent"] = "fragments and fines, % of the product";
  }
  return j;
}

// The groups with their parameters, runs, seeds, ledgers and statistics.
nlohmann::json batch_json(const std::vector<BatchGroup> &groups, const ProductOptions &options) {
  nlohmann::json j;
  j["size_definition"] = to_string(options.size);
  j["units"] = "mm";
  j["eta_bin_mm"] = options.bin_mm;
  j["confidence"] = "95 % Student-t interval: mean ± ci95";
  j["groups"] = nlohmann::json::array();
  for (const BatchGroup &g : groups) {
    nlohmann::json jg;
    for (const auto &[k, v] : g.parameters) jg["parameters"][k] = v;
    if (g.parameters.empty()) jg["parameters"] = nlohmann::json::object();
    jg["runs"] = g.runs;
    jg["seeds"] = g.seeds;
    jg["ledgers"] = g.ledgers;
    for (const auto &[n, s] : g.measures) jg["measures"][n] = statistic_json(s);
    j["groups"].push_back(jg);
  }
  return j;
}

// Per parameter set and √2 size class: fragments (number) and mass % with their 95 % intervals.
std::string classes_csv(const std::vector<BatchGroup> &groups, const std::set<std::string> &keys) {
  const std::vector<double> edges = batch_class_edges(groups);
  std::string text;
  for (const std::string &k : keys) text += k + ",";
  text += "runs,lower_mm,upper_mm,count_mean,count_ci95,mass_percent_mean,mass_percent_ci95\n";
  auto ci = [](const Statistic &s) { return s.ci95 ? format("%.9g", *s.ci95) : std::string(); };
  for (const BatchGroup &g : groups)
    for (const ClassStatistic &c : class_statistics(g, edges)) {
      for (const std::string &k : keys) text += g.parameter(k).value_or("") + ",";
      text += std::to_string(g.products.size()) + format(",%.9g,%.9g,%.9g,", c.lower_mm, c.upper_mm, c.count.mean) +
              ci(c.count) + format(",%.9g,", c.mass_percent.mean) + ci(c.mass_percent) + "\n";
    }
  return text;
}

size_t run_count(const std::vector<BatchGroup> &groups) {
  size_t n = 0;
  for (const BatchGroup &g : groups) n += static_cast<size_t>(g.runs);
  return n;
}

// The screen table of the groups against one axis, in its order.
std::string axis_table(const std::string &axis, const std::vector<const BatchGroup *> &rows) {
  std::string table = "\nagainst " + axis + ":\n" +
                      format("%10s  %-28s %4s  %-20s %-20s %-20s %-16s\n", axis.c_str(), "other parameters",
                             "runs", "eta", "t10_%", "largest_mm", "count");
  for (const BatchGroup *g : rows)
    table += format("%10s  %-28s %4d  %-20s %-20s %-20s %-16s\n", g->parameter(axis)->c_str(),
                    parameters_text(*g, axis).c_str(), g->runs,
                    ci_text(g->measures.at("eta")).c_str(), ci_text(g->measures.at("t10_percent")).c_str(),
                    ci_text(g->measures.at("largest_mm")).c_str(), ci_text(g->measures.at("count")).c_str());
  return table;
}

// The screen table of all groups, when no axis applies.
std::string plain_table(const std::vector<BatchGroup> &groups) {
  std::string table =
      "\n" + format("%-40s %4s  %-20s %-20s %-20s\n", "parameters", "runs", "eta", "t10_%", "largest_mm");
  for (const BatchGroup &g : groups)
    table += format("%-40s %4d  %-20s %-20s %-20s\n", parameters_text(g).c_str(), g.runs,
                    ci_text(g.measures.at("eta")).c_str(), ci_text(g.measures.at("t10_percent")).c_str(),
                    ci_text(g.measures.at("largest_mm")).c_str());
  return table;
}

}  // namespace

std::vector<BatchGroup> batch_input(const std::vector<std::string> &dirs, const std::string &table,
                                    const ProductOptions &options, const std::vector<std::string> &ignored_keys) {
  // Usage errors (exit status 2, as the command line's own).
  if (!table.empty() && !dirs.empty())
    throw CLI::ValidationError("give run folders or --table " + table + ", not both");
  if (table.empty() && dirs.empty())
    throw CLI::ValidationError("DIR is required: give run folders, or --table FILE (a batch CSV)");
  return table.empty() ? collect_batch(dirs, options, ignored_keys) : read_batch_table(table);
}

void setup_batch(CLI::App &app) {
  struct Options {
    std::vector<std::string> dirs;
    std::string table;
    MeasureOptions measure;
    std::vector<std::string> ignore, axes = {"rpm", "V", "C"};
    std::string json, csv, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand(
      "batch", "mean and 95 % confidence interval of the measures per parameter set, and their trends against each axis");
  cmd->add_option("DIR", o->dirs, "run folder with ledger.csv, or a folder with run folders below it");
  cmd->add_option("--table", o->table,
                  "instead of run folders, the cases of a batch CSV written earlier (batch.csv): trends over the "
                  "case means only (no Jonckheere-Terpstra, no size classes)");
  add_measure_options(*cmd, o->measure);
  cmd->add_option("--ignore", o->ignore, "header keys that do not define a parameter set (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--axes", o->axes, "header keys to tabulate against (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--json", o->json, "write groups, statistics and trends as JSON to FILE");
  cmd->add_option("--csv", o->csv, "write one row per parameter set (mean and ci95 of every measure) to FILE");
  cmd->add_option("--out", o->out,
                  "write batch.json, batch.csv, batch_<axis>.csv, batch_classes.csv, trends_<axis>.csv and "
                  "differences_<axis>.csv (each with its <stem>.json of metadata) and trends.md into folder DIR");
  cmd->callback([o] {
    const ProductOptions options = o->measure.product_options();
    const std::vector<BatchGroup> groups = batch_input(o->dirs, o->table, options, o->ignore);
    const std::vector<std::string> names = batch_measure_names(options.sieves_mm);
    const std::set<std::string> keys = parameter_keys(groups);
    std::vector<const BatchGroup *> all;
    for (const BatchGroup &g : groups) all.push_back(&g);

    nlohmann::json j = batch_json(groups, options);
    if (!o->table.empty()) j["from_table"] = o->table;
    std::string table = format("%zu runs in %zu parameter sets; size %s, mm; mean ± 95 %% CI\n",
                               run_count(groups), groups.size(), to_string(options.size).c_str());
    std::string sentences;
    std::vector<OutputFile> outputs;
    const std::string input = o->table.empty() ? "run folders" : "table " + o->table;
    const nlohmann::json about = {{"written_by", "crush-post batch"},
                                  {"input", input},
                                  {"size_definition", to_string(options.size)}};
    for (const std::string &axis : o->axes) {
      const auto rows = sorted_by(groups, axis);
      if (rows.empty()) continue;
      table += axis_table(axis, rows);
      nlohmann::json ja = nlohmann::json::array();
      for (const BatchGroup *g : rows) ja.push_back(static_cast<int>(g - groups.data()));
      j["against"][axis] = ja;
      const AxisTrends trends = axis_trends(groups, axis, names);
      j["trends"][axis] = trends.json;
      if (!trends.markdown.empty()) sentences += "\n" + trends.markdown;
      if (o->out.empty()) continue;
      for (OutputFile &f : csv_table(o->out + "/batch_" + axis + ".csv", batch_csv(rows, keys, names),
                                     batch_table_metadata(options, input, false)))
        outputs.push_back(std::move(f));
      for (const auto &[stem, text] : {std::pair<std::string, std::string>{"trends_" + axis, trends.csv_trends},
                                       std::pair<std::string, std::string>{"differences_" + axis, trends.csv_differences}}) {
        outputs.push_back({o->out + "/" + stem + ".csv", text});
        outputs.push_back({o->out + "/" + stem + ".json", trends_metadata(stem + ".csv", about).dump(2) + "\n"});
      }
    }
    if (!j.contains("against")) table += plain_table(groups);
    const std::string json = j.dump(2) + "\n";
    if (!o->json.empty()) outputs.push_back({o->json, json});
    // batch.csv's metadata is batch.json, which holds all of it; other tables get their own JSON
    if (!o->csv.empty())
      for (OutputFile &f : csv_table(o->csv, batch_csv(all, keys, names), batch_table_metadata(options, input, false)))
        if (f.path == o->csv || f.path != o->json) outputs.push_back(std::move(f));
    if (!o->out.empty()) {
      std::filesystem::create_directories(o->out);
      outputs.push_back({o->out + "/batch.json", json});
      outputs.push_back({o->out + "/batch.csv", batch_csv(all, keys, names)});
      if (o->table.empty())
        for (OutputFile &f : csv_table(o->out + "/batch_classes.csv", classes_csv(groups, keys),
                                       batch_table_metadata(options, input, true)))
          outputs.push_back(std::move(f));
      outputs.push_back({o->out + "/trends.md", sentences.empty() ? std::string("No axis has two or more cases.\n")
                                                                  : sentences.substr(1)});
    }
    write_outputs(outputs);
    std::cout << table << sentences;
  });
}

}  // namespace crush::post
