// crush-post events EVENTS: damage and breakage events per generation, energy at breakage, t10.
#include "post/post.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace crush::post {
namespace {

struct GenerationSummary {
  int damage = 0, breakage = 0, fragments = 0, jumps = 0;
  double fines_mass_kg = 0.0;
  std::vector<double> e_c_breakage, t10, damage_values;
};

nlohmann::json range_json(const std::vector<double> &v) {
  if (v.empty()) return nullptr;
  const Statistic s = statistic(v);
  return {{"mean", s.mean},
          {"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())},
          {"ci95", s.ci95 ? nlohmann::json(*s.ci95) : nlohmann::json()}};
}

std::string mean_text(const std::vector<double> &v) {
  return v.empty() ? "-" : format("%.4g", statistic(v).mean);
}

}  // namespace

Provenance provenance(const std::vector<BreakageEvent> &events, double jump_factor) {
  Provenance p;
  for (const BreakageEvent &e : events) {
    const bool jump = jumped(e, jump_factor);
    p.jumps += jump;
    if (e.kind != EventKind::breakage) continue;
    ++p.breakage;
    p.breakage_jumps += jump;
    if (e.wall_contacts > 0 && e.body_contacts > 0) ++p.both;
    else if (e.wall_contacts > 0) ++p.walls_only;
    else if (e.body_contacts > 0) ++p.bodies_only;
    else ++p.none;
    if (e.e_c > 0.0) p.loaded_over_e_c += e.e_loaded / e.e_c;
    p.inherited_mean += e.e_inherited;
  }
  if (p.breakage > 0) {
    p.loaded_over_e_c /= p.breakage;
    p.inherited_mean /= p.breakage;
  }
  return p;
}

std::string provenance_text(const Provenance &p, double jump_factor) {
  return format("events with a one-step jump of e_c above %g x the fracture energy: %d (%d breakage)\n"
                "breakage events: %d; partners walls only %d, bodies only %d, both %d, none %d; "
                "loaded/e_c %.3g, inherited %.4g J/kg (means)\n",
                jump_factor, p.jumps, p.breakage_jumps, p.breakage, p.walls_only, p.bodies_only, p.both,
                p.none, p.loaded_over_e_c, p.inherited_mean);
}

std::string first_impact_text(const FirstImpact &f) {
  std::string text = f.speed ? format("first wall impact beyond impact_radius: %.4g m/s at %.3g deg to the normal "
                                      "(t %.4g s, generation %d)\n", *f.speed, *f.angle_deg, *f.time, *f.generation)
                             : std::string("first wall impact beyond impact_radius: none in the event log\n");
  if (f.cycles_before_breakage)
    text += format("loading cycles of the first broken body before the one that broke it: %d\n", *f.cycles_before_breakage);
  return text;
}

void setup_events(CLI::App &app) {
  struct Options {
    std::string events, json, csv;
    double jump_factor = kJumpFactor;
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand("events", "summary of the damage and breakage events of a run");
  cmd->add_option("EVENTS", o->events, "events.csv of a run")->required()->check(CLI::ExistingFile);
  cmd->add_option("--json", o->json, "write the summary as JSON to FILE");
  cmd->add_option("--csv", o->csv, "write one row per generation to FILE");
  cmd->add_option("--jump-factor", o->jump_factor,
                  "count the events whose e_c rose by more than K x the fracture energy in one step "
                  "(default 2)")
      ->check(CLI::PositiveNumber);
  cmd->callback([o] {
    const std::vector<BreakageEvent> events = read_events(o->events);
    std::map<int, GenerationSummary> by_generation;
    for (const BreakageEvent &e : events) {
      GenerationSummary &g = by_generation[e.generation];
      g.jumps += jumped(e, o->jump_factor);
      if (e.kind == EventKind::damage) {
        ++g.damage;
        g.damage_values.push_back(e.damage);
      } else {
        ++g.breakage;
        g.fragments += e.fragments;
        g.fines_mass_kg += e.fines_mass;
        g.e_c_breakage.push_back(e.e_c);
        g.t10.push_back(e.t10);
      }
    }
    nlohmann::json j;
    j["events"] = o->events;
    j["count"] = events.size();
    j["generations"] = nlohmann::json::array();
    j["jump_factor"] = o->jump_factor;
    const Provenance from = provenance(events, o->jump_factor);
    j["jump_events"] = from.jumps;
    j["breakage_partners"] = {{"walls_only", from.walls_only}, {"bodies_only", from.bodies_only},
                              {"walls_and_bodies", from.both}, {"none", from.none}};
    std::string csv = "generation,damage_events,breakage_events,fragments,fines_mass_kg,e_c_breakage_mean_J_per_kg,"
                      "t10_mean_percent,damage_mean,jump_events\n";
    std::string table = format("%zu events in %s\n", events.size(), o->events.c_str()) +
                        provenance_text(from, o->jump_factor) +
                        format("\n%10s %7s %9s %9s %12s %14s %9s %9s %6s\n", "generation", "damage",
                               "breakage", "fragments", "fines_g", "e_c,b_J/kg", "t10_%", "D*", "jumps");
    for (const auto &[gen, g] : by_generation) {
      j["generations"].push_back({{"generation", gen},
                                  {"damage_events", g.damage},
                                  {"breakage_events", g.breakage},
                                  {"fragments", g.fragments},
                                  {"fines_mass_kg", g.fines_mass_kg},
                                  {"e_c_breakage_J_per_kg", range_json(g.e_c_breakage)},
                                  {"t10_percent", range_json(g.t10)},
                                  {"damage", range_json(g.damage_values)},
                                  {"jump_events", g.jumps}});
      auto field = [](const std::vector<double> &v) { return v.empty() ? std::string() : format("%.9g", statistic(v).mean); };
      csv += format("%d,%d,%d,%d,%.9g,", gen, g.damage, g.breakage, g.fragments, g.fines_mass_kg) +
             field(g.e_c_breakage) + "," + field(g.t10) + "," + field(g.damage_values) + "," +
             std::to_string(g.jumps) + "\n";
      table += format("%10d %7d %9d %9d %12.4g %14s %9s %9s %6d\n", gen, g.damage, g.breakage, g.fragments,
                      1e3 * g.fines_mass_kg, mean_text(g.e_c_breakage).c_str(), mean_text(g.t10).c_str(),
                      mean_text(g.damage_values).c_str(), g.jumps);
    }
    std::vector<OutputFile> outputs;
    if (!o->json.empty()) outputs.push_back({o->json, j.dump(2) + "\n"});
    if (!o->csv.empty()) outputs.push_back({o->csv, csv});
    write_outputs(outputs);
    std::cout << table;
  });
}

}  // namespace crush::post
