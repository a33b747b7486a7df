// crush-post product LEDGER...: size distributions, sieve passing, t10, eta of one run.
#include "post/post.h"
#include "post/run_ledger.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace crush::post {
namespace {

std::string size_words(SizeDefinition size) {
  return size == SizeDefinition::d_eq ? "d_eq (volume-equivalent diameter)"
                                      : "d_sieve (smallest square aperture passed)";
}

}  // namespace

nlohmann::json product_json(const Product &p, const std::string &ledger_path) {
  nlohmann::json j;
  j["ledger"] = ledger_path;
  j["size_definition"] = to_string(p.size);
  j["units"] = "mm";
  j["feed_mass_kg"] = p.feed_mass_kg;
  j["feed_size_mm"] = p.feed_size_mm;
  j["count"] = p.count;
  j["largest_mm"] = p.largest_mm;
  j["mean_mm"] = p.mean_mm;
  j["t10_percent"] = p.t10_percent;
  j["t10_size_mm"] = p.t10_size_mm;
  j["t10_interpolation"] = "linear in log size between the distinct fragment sizes";
  j["eta"] = p.eta;
  j["eta_bin_mm"] = p.bin_mm;
  j["eta_run_mm"] = {p.eta_run.first * p.bin_mm, (p.eta_run.first + p.eta_run.length) * p.bin_mm};
  j["fines_mass_kg"] = p.fines_mass_kg;
  j["e_dissipated_J_per_kg"] = p.e_dissipated ? nlohmann::json(*p.e_dissipated) : nlohmann::json();
  j["passing"] = nlohmann::json::array();
  for (const SievePassing &s : p.passing) j["passing"].push_back({{"sieve_mm", s.sieve_mm}, {"percent", s.percent}});
  j["bins"] = nlohmann::json::array();
  for (const SizeBin &b : p.bins)
    j["bins"].push_back({{"lower_mm", b.lower_mm}, {"upper_mm", b.upper_mm}, {"count", b.count},
                         {"mass_kg", b.mass_kg}, {"fines_mass_kg", b.fines_mass_kg},
                         {"mass_percent", b.mass_percent}, {"passing_percent", b.passing_percent}});
  return j;
}

std::string product_bins_csv(const Product &p) {
  std::string text = "lower_mm,upper_mm,count,mass_kg,fines_mass_kg,mass_percent,passing_percent\n";
  for (const SizeBin &b : p.bins)
    text += format("%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g\n", b.lower_mm, b.upper_mm, b.count, b.mass_kg,
                   b.fines_mass_kg, b.mass_percent, b.passing_percent);
  return text;
}

std::string product_sieves_csv(const Product &p) {
  std::string text = "sieve_mm,passing_percent\n";
  for (const SievePassing &s : p.passing) text += format("%.9g,%.9g\n", s.sieve_mm, s.percent);
  return text;
}

// What the bin and sieve tables were computed from (their JSON beside them).
nlohmann::json product_table_metadata(const Product &p, const std::string &ledger_path, bool bins) {
  nlohmann::json j = {{"ledger", ledger_path}, {"size_definition", to_string(p.size)}, {"units", "mm; masses kg, % of the product"}};
  if (bins) {
    j["bin_mm"] = p.bin_mm;
    j["bins"] = "[lower_mm, upper_mm) from 0; fines rows in (lower_mm, upper_mm] (docs/model.md §7.2)";
  }
  return j;
}

std::string product_table(const Product &p, const std::string &ledger_path) {
  std::string t = "ledger " + ledger_path + "\n";
  t += "size: " + size_words(p.size) + ", mm\n";
  t += format("feed: %.6g g, %.4g mm\n", 1e3 * p.feed_mass_kg, p.feed_size_mm);
  t += format("fragments: %d, mean size %.4g mm, largest %.4g mm; unresolved fines %.6g g (%.3f %%)\n",
              p.count, p.mean_mm, p.largest_mm, 1e3 * p.fines_mass_kg,
              100.0 * p.fines_mass_kg / p.feed_mass_kg);
  t += format("t10: %.3f %% passing %.4g mm (feed size / 10, log-size interpolation)\n", p.t10_percent,
              p.t10_size_mm);
  t += format("eta: %.4f (continuous run %.4g-%.4g mm, bin width %.4g mm)\n", p.eta,
              p.eta_run.first * p.bin_mm, (p.eta_run.first + p.eta_run.length) * p.bin_mm, p.bin_mm);
  t += p.e_dissipated ? format("specific energy dissipated: %.6g J/kg\n", *p.e_dissipated)
                      : std::string("specific energy dissipated: not recorded by the run\n");
  t += "\n  sieve_mm  passing_%\n";
  for (const SievePassing &s : p.passing) t += format("%10.3f %10.3f\n", s.sieve_mm, s.percent);
  t += "\n  bin_mm (" + to_string(p.size) + ")      count    mass_%  passing_%\n";
  for (const SizeBin &b : p.bins)
    t += format("  [%7.3f, %7.3f) %7d %9.3f %10.3f\n", b.lower_mm, b.upper_mm, b.count, b.mass_percent,
                b.passing_percent);
  return t;
}

void setup_product(CLI::App &app) {
  struct Options {
    std::vector<std::string> ledgers;
    MeasureOptions measure;
    std::string json, csv, sieve_csv, out;
    double jump_factor = kJumpFactor;
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand("product", "product measures of one or more ledgers (tables on stdout)");
  cmd->add_option("LEDGER", o->ledgers, "ledger.csv of a run")->required()->check(CLI::ExistingFile);
  add_measure_options(*cmd, o->measure);
  cmd->add_option("--json", o->json, "write the measures as a JSON object to FILE");
  cmd->add_option("--csv", o->csv, "write the bin table (count, mass %, passing % per bin) to FILE");
  cmd->add_option("--sieve-csv", o->sieve_csv, "write the sieve table (passing % per sieve) to FILE");
  cmd->add_option("--out", o->out, "write product.json, bins.csv and sieves.csv into folder DIR");
  cmd->add_option("--jump-factor", o->jump_factor,
                  "with events.csv beside the ledger: count the events whose e_c rose by more than "
                  "K x the fracture energy in one step (default 2)")
      ->check(CLI::PositiveNumber);
  cmd->callback([o] {
    const bool files = !o->json.empty() || !o->csv.empty() || !o->sieve_csv.empty() || !o->out.empty();
    if (files && o->ledgers.size() != 1)
      throw std::runtime_error("--json, --csv, --sieve-csv and --out take one LEDGER, given " +
                               std::to_string(o->ledgers.size()));
    const ProductOptions options = o->measure.product_options();
    std::vector<OutputFile> outputs;
    std::string table;
    for (const std::string &path : o->ledgers) {
      const Ledger ledger = read_run_ledger(path);
      const Product p = compute_product(ledger, options);
      table += (table.empty() ? "" : "\n") + product_table(p, path);
      nlohmann::json product = product_json(p, path);
      if (const std::string path_of_events = events_beside(path); std::filesystem::exists(path_of_events)) {
        const std::vector<BreakageEvent> events = read_events(path_of_events);
        const Provenance from = provenance(events, o->jump_factor);
        table += provenance_text(from, o->jump_factor);
        product["breakage_events"] = from.breakage;
        product["jump_events"] = from.jumps;
        product["jump_factor"] = o->jump_factor;
        const FirstImpact first = first_impact(events, first_impact_radius(ledger, path, options.impact_radius));
        if (first.cycles_before_breakage || first.speed) table += first_impact_text(first);
        if (first.speed) {
          product["impact_speed_m_s"] = *first.speed;
          product["impact_angle_deg"] = *first.angle_deg;
        }
        if (first.cycles_before_breakage) product["cycles_before_breakage"] = *first.cycles_before_breakage;
      }
      const std::string json = product.dump(2) + "\n";
      if (!o->json.empty()) outputs.push_back({o->json, json});
      auto add = [&](std::vector<OutputFile> files) { outputs.insert(outputs.end(), files.begin(), files.end()); };
      if (!o->csv.empty()) add(csv_table(o->csv, product_bins_csv(p), product_table_metadata(p, path, true)));
      if (!o->sieve_csv.empty()) add(csv_table(o->sieve_csv, product_sieves_csv(p), product_table_metadata(p, path, false)));
      if (!o->out.empty()) {
        std::filesystem::create_directories(o->out);
        outputs.push_back({o->out + "/product.json", json});
        add(csv_table(o->out + "/bins.csv", product_bins_csv(p), product_table_metadata(p, path, true)));
        add(csv_table(o->out + "/sieves.csv", product_sieves_csv(p), product_table_metadata(p, path, false)));
      }
    }
    write_outputs(outputs);
    std::cout << table;
  });
}

}  // namespace crush::post
