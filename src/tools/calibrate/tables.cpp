// The laboratory tables of crush-calibrate lab: strength, t10 and repeated-impact files, read
// by the one CSV reader of src/model/csv.h.
#include "tools/calibrate/calibrate.h"

#include "model/csv.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>

namespace crush::calibrate {
namespace {

using namespace crush::calibration;

// One column of an input table: its name(s), whether required, and what values are allowed.
struct Column {
  std::vector<std::string> names;  // first is the canonical one
  bool required;
  std::string allowed;  // for messages
  std::function<bool(double)> accepts;
  bool integer = false;
};

// Rows of numbers by canonical column name (NaN where an optional column is absent), with lines.
struct Table {
  std::vector<std::map<std::string, double>> rows;
  std::vector<int> lines;
};

std::string columns_text(const std::vector<Column> &columns) {
  std::string text;
  for (const Column &c : columns)
    text += (text.empty() ? "" : ",") + c.names[0] + (c.required ? "" : " (optional)");
  return text;
}

std::map<std::string, double> read_row(const csv::Record &record,
                                       const std::vector<Column> &columns,
                                       const std::vector<int> &index_of, const std::string &path) {
  const std::string at = csv::where(path, record.line);
  if (record.fields.size() != index_of.size())
    throw InputError(at + std::to_string(record.fields.size()) + " fields, the header has " +
                     std::to_string(index_of.size()));
  std::map<std::string, double> row;
  for (const Column &c : columns) row[c.names[0]] = std::nan("");
  for (std::size_t f = 0; f < record.fields.size(); ++f) {
    const Column &c = columns[index_of[f]];
    const auto accepts = [&c](double v) {
      return c.accepts(v) && (!c.integer || v == std::floor(v));
    };
    row[c.names[0]] = csv::number_field(at, c.names[0], record.fields[f], c.allowed, accepts);
  }
  return row;
}

Table read_table(const std::string &path, const std::vector<Column> &columns,
                 const std::string &what) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file");
  csv::Columns known{what, columns_text(columns), {}, {}};
  for (const Column &c : columns) {
    known.names.push_back(c.names);
    known.required.push_back(c.required);
  }
  const std::vector<csv::Record> records = csv::read_records(in);
  if (records.empty())
    throw InputError(path + ": no header line; " + what + " files have the columns " +
                     known.listing);
  const std::vector<int> index_of = csv::header_index(
      known, records.front(), path, " (a header line, then one row per particle)");
  Table table;
  for (std::size_t i = 1; i < records.size(); ++i) {
    table.rows.push_back(read_row(records[i], columns, index_of, path));
    table.lines.push_back(records[i].line);
  }
  if (table.rows.empty()) throw InputError(path + ": no data rows after the header");
  return table;
}

const auto positive = [](double v) { return v > 0.0; };
const auto size_range = [](double v) { return v > 0.0 && v <= 1.0; };
const std::string size_allowed = "a size in metres in (0, 1] (e.g. 0.004 for 4 mm)";
// Impacts to breakage: a count a laboratory can reach (below 10^7).
constexpr double kMostImpacts = 1e7;

}  // namespace

std::vector<StrengthRecord> read_strength(const std::string &path) {
  const Table t =
      read_table(path,
                 {{{"size_m"}, true, size_allowed, size_range},
                  {{"fracture_energy_J_per_kg"}, true, "a specific energy > 0 (J/kg)", positive}},
                 "strength");
  std::vector<StrengthRecord> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    data.push_back({t.rows[i].at("size_m"), t.rows[i].at("fracture_energy_J_per_kg"), t.lines[i]});
  return data;
}

std::vector<T10Record> read_t10(const std::string &path, double default_size) {
  const Table t = read_table(path,
                             {{{"e_J_per_kg", "impact_energy_J_per_kg"},
                               true,
                               "a specific impact energy > 0 (J/kg)",
                               positive},
                              {{"t10_percent"},
                               true,
                               "a percentage in [0, 100]",
                               [](double v) { return v >= 0.0 && v <= 100.0; }},
                              {{"size_m"}, false, size_allowed, size_range},
                              {{"fracture_energy_J_per_kg"},
                               false,
                               "the particle's measured fracture energy > 0 (J/kg)",
                               positive}},
                             "t10");
  std::vector<T10Record> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto &r = t.rows[i];
    const double size = std::isnan(r.at("size_m")) ? default_size : r.at("size_m");
    const double ef =
        std::isnan(r.at("fracture_energy_J_per_kg")) ? 0.0 : r.at("fracture_energy_J_per_kg");
    data.push_back({r.at("e_J_per_kg"), r.at("t10_percent"), size, ef, t.lines[i]});
  }
  return data;
}

std::vector<RepeatedRecord> read_repeated(const std::string &path) {
  const Table t = read_table(
      path,
      {{{"size_m"}, true, size_allowed, size_range},
       {{"impact_energy_J_per_kg"}, true, "a specific energy > 0 (J/kg) of every impact", positive},
       {{"impacts_to_breakage"},
        true,
        "a whole number >= 1 (the impact at which it broke; with broken 0 the impacts it survived)",
        [](double v) { return v >= 1.0 && v < kMostImpacts; },
        true},
       {{"broken"},
        false,
        "1 (broke at impacts_to_breakage) or 0 (still whole when the test stopped)",
        [](double v) { return v == 0.0 || v == 1.0; },
        true}},
      "repeated-impact");
  std::vector<RepeatedRecord> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    data.push_back({t.rows[i].at("size_m"), t.rows[i].at("impact_energy_J_per_kg"),
                    static_cast<int>(t.rows[i].at("impacts_to_breakage")), t.lines[i],
                    t.rows[i].at("broken") != 0.0});
  return data;
}

}  // namespace crush::calibrate
