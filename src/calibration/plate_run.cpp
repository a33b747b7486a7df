#include "calibration/plate_run.h"

#include "calibration/process.h"
#include "model/stl.h"
#include "model/text.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace crush::calibration::dem {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double mesh_volume(const TriangleMesh &mesh) {
  double v = 0.0;
  for (const Triangle &t : mesh) v += t.a.dot(t.b.cross(t.c)) / 6.0;
  return std::abs(v);
}

std::string file_name(const std::string &name) {
  std::string s;
  for (const char c : name) s += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return s;
}

// The last line of a log that names an error, for the message of a failed run.
std::string error_line(const std::string &log) {
  std::ifstream in(log);
  std::string line, found;
  while (std::getline(in, line))
    if (line.find("ERROR") != std::string::npos && line.find("if \"") == std::string::npos) found = line;
  return found;
}

}  // namespace

std::string text_hash(const std::string &text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::pair<std::string, std::string> parse_deck_var(const std::string &text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("--deck-var " + text + ": allowed is NAME=VALUE (a -var of the plate deck, e.g. min_size=3e-3)");
  const std::string name = text.substr(0, eq);
  for (const std::string reserved : {"speed", "rpm", "shape", "shape_file", "particle_stl", "seed", "out", "t10_norm", "inherited",
                                     "progeny", "preset", "breakage_file", "beta_table"})
    if (name == reserved)
      throw std::invalid_argument("--deck-var " + text + ": " + name +
                                  " is set by crush-calibrate itself (from the experiments file, the seeds, the variants, "
                                  "--preset and the candidates)");
  if (name.rfind("tav_", 0) == 0)
    throw std::invalid_argument("--deck-var " + text + ": the breakage parameters are given by --set and --fit, not as deck variables");
  return {name, text.substr(eq + 1)};
}

DeckVar parse_scene_deck_var(const std::string &text) {
  DeckVar v;
  std::string rest = text;
  const auto colon = text.find(':');
  if (colon != std::string::npos && colon < text.find('=')) {
    const std::string scene = text.substr(0, colon);
    if (scene == "plate") v.scene = Scene::plate;
    else if (scene == "rotary") v.scene = Scene::rotary;
    else
      throw std::invalid_argument("--deck-var " + text + ": '" + scene + "' is no scene; allowed is NAME=VALUE (every deck) or " +
                                  "plate:NAME=VALUE, rotary:NAME=VALUE (one deck)");
    rest = text.substr(colon + 1);
  }
  std::tie(v.name, v.value) = parse_deck_var(rest);
  return v;
}

std::string feed_with_progeny(const std::string &feed_text, const std::string &family) {
  const std::string anchor = "t10_norm ${t10_norm}";
  const auto at = feed_text.find(anchor);
  if (at == std::string::npos)
    throw std::invalid_argument("input/common/feed.in: no 't10_norm ${t10_norm}' on the breakage fix line, so the progeny family "
                                "cannot be set; allowed here is --progeny linear");
  return feed_text.substr(0, at + anchor.size()) + " progeny " + family + feed_text.substr(at + anchor.size());
}

std::vector<std::pair<std::string, std::string>> particle_vars(const Experiment &e, const std::string &root,
                                                               const std::string &folder, const std::string &stl_var) {
  int shape = e.shape;
  if (shape == 0) {  // the §4 particle closest in mass
    shape = 1;
    for (int s = 2; s <= 7; ++s)
      if (std::abs(shape_mass(s) - e.mass_kg) < std::abs(shape_mass(shape) - e.mass_kg)) shape = s;
  }
  std::vector<std::pair<std::string, std::string>> vars = {{"shape", std::to_string(shape)}};
  const bool own_mass = e.shape != 0 && (e.mass_kg == 0.0 || std::abs(e.mass_kg / shape_mass(e.shape) - 1.0) < 1e-9);
  if (own_mass) return vars;
  const std::string source = e.shape == 0 ? e.stl : root + "/input/shapes/particle" + std::to_string(e.shape) + ".stl";
  TriangleMesh mesh = read_stl(source);
  const double volume = mesh_volume(mesh);
  if (!(volume > 0.0)) throw std::invalid_argument(source + ": the STL encloses no volume");
  const double scale = std::cbrt(e.mass_kg / (kLimestoneDensity * volume));
  for (Triangle &t : mesh) {
    t.a *= scale;
    t.b *= scale;
    t.c *= scale;
  }
  fs::create_directories(folder);
  const std::string path = fs::absolute(folder + "/" + file_name(e.name) + ".stl").string();
  write_stl(path, mesh, "particle of experiment " + e.name + ", " + number_text(e.mass_kg, 6) + " kg at 2700 kg/m3");
  vars.emplace_back(stl_var, path);
  return vars;
}

TesterRunner::TesterRunner(TesterDecks decks, std::vector<Experiment> experiments, std::string cache)
    : decks_(std::move(decks)), experiments_(std::move(experiments)), cache_(fs::absolute(cache).string()) {
  if (decks_.liggghts.empty() || !fs::exists(decks_.liggghts))
    throw std::invalid_argument("--liggghts " + decks_.liggghts + ": no such executable (build liggghts-crush first)");
  decks_.liggghts = fs::absolute(decks_.liggghts).string();
  decks_.root = fs::absolute(decks_.root).string();
  for (const Experiment &e : experiments_) {
    if (deck_text_.count(e.scene)) continue;
    const std::string &deck = decks_.deck(e.scene);
    const std::string deck_path = fs::path(deck).is_absolute() ? deck : decks_.root + "/" + deck;
    if (!fs::exists(deck_path))
      throw std::invalid_argument("--" + std::string(e.scene == Scene::rotary ? "rotary-deck " : "deck ") + deck +
                                  ": not found under --root " + decks_.root + " (give --root: the folder that holds input/)");
    deck_text_[e.scene] = read_text(deck_path);
  }
  feed_text_ = read_text(decks_.root + "/input/common/feed.in");
  feed_passes_progeny_ = feed_text_.find("${progeny}") != std::string::npos;
  // The decks take a particle file as particle_stl (input/common/particle.in) or, before that
  // variable, as shape_file.
  const std::string particle_in = read_text(decks_.root + "/input/common/particle.in");
  const std::string stl_var = particle_in.find("${particle_stl}") != std::string::npos ? "particle_stl" : "shape_file";
  for (const Experiment &e : experiments_) particle_vars_.push_back(particle_vars(e, decks_.root, cache_ + "/particles", stl_var));
}

// The -var options of the experiment's deck besides the particle's, seed and out.
std::vector<std::pair<std::string, std::string>> TesterRunner::deck_vars(const Experiment &e) const {
  std::vector<std::pair<std::string, std::string>> vars;
  if (e.scene == Scene::plate) vars.emplace_back("speed", number_text(e.speed));
  else vars.emplace_back("rpm", number_text(e.rpm));
  for (const DeckVar &v : decks_.vars)
    if (!v.scene || *v.scene == e.scene) vars.emplace_back(v.name, v.value);
  vars.emplace_back("preset", decks_.preset);
  return vars;
}

std::string TesterRunner::key(const RunRequest &r) const {
  const Experiment &e = experiments_.at(r.experiment);
  std::string k = "liggghts " + decks_.liggghts + "\ndeck " + decks_.deck(e.scene) + " " + text_hash(deck_text_.at(e.scene)) + "\n";
  k += "seed " + std::to_string(r.seed) + "\nmass " + number_text(e.mass_kg) + "\n";
  for (const auto &[n, v] : particle_vars_.at(r.experiment)) k += "var " + n + " " + (n == "shape_file" || n == "particle_stl" ? text_hash(read_text(v)) : v) + "\n";
  for (const auto &[n, v] : deck_vars(e)) k += "var " + n + " " + v + "\n";
  const bool beta = r.variant.progeny == tavares::ProgenyFamily::beta;
  k += breakage_include(r.parameters, r.variant, {}, beta ? "beta_table.txt" : "");
  if (beta) k += beta_table_text(r.parameters.beta_table);
  if (r.variant.progeny != tavares::ProgenyFamily::linear && !feed_passes_progeny_) k += "feed " + text_hash(feed_text_) + "\n";
  return k;
}

std::string TesterRunner::folder(const RunRequest &r) const {
  return cache_ + "/runs/" + r.variant.tag() + "/" + file_name(experiments_.at(r.experiment).name) + "-seed" +
         std::to_string(r.seed) + "-" + text_hash(key(r));
}

RunResult TesterRunner::run(const RunRequest &r, bool *cached) const {
  const Experiment &e = experiments_.at(r.experiment);
  const std::string k = key(r);
  const std::string dir = folder(r);
  const bool done = fs::exists(dir + "/done") && read_text(dir + "/done") == k;
  if (cached) *cached = done;
  if (!done) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_text_atomically(dir + "/key.txt", k);
    const bool beta = r.variant.progeny == tavares::ProgenyFamily::beta;
    if (beta) write_text_atomically(dir + "/beta_table.txt", beta_table_text(r.parameters.beta_table));
    write_text_atomically(dir + "/breakage.in",
                          breakage_include(r.parameters, r.variant,
                                           {"Breakage parameters of one candidate of crush-calibrate dem (docs/calibration.md)",
                                            r.variant.label()},
                                           beta ? dir + "/beta_table.txt" : ""));
    std::string deck_text = deck_text_.at(e.scene);
    if (r.variant.progeny != tavares::ProgenyFamily::linear && !feed_passes_progeny_) {
      static const std::regex feed_include(R"((^|\n)([ \t]*include[ \t]+)(\$\{crush_root\}/)?input/common/feed\.in)");
      if (!std::regex_search(deck_text, feed_include))
        throw std::invalid_argument(decks_.deck(e.scene) + ": no line 'include input/common/feed.in', so the progeny family cannot be set");
      write_text_atomically(dir + "/feed.in", feed_with_progeny(feed_text_, tavares::to_string(r.variant.progeny)));
      deck_text = std::regex_replace(deck_text, feed_include, "$1$2" + dir + "/feed.in");
    }
    write_text_atomically(dir + "/in.deck", deck_text);
    std::vector<std::string> argv = {decks_.liggghts, "-in", dir + "/in.deck", "-log", dir + "/log.liggghts",
                                     "-screen", dir + "/screen.txt", "-var", "seed", std::to_string(r.seed),
                                     "-var", "out", dir, "-var", "breakage_file", dir + "/breakage.in"};
    for (const auto &[n, v] : particle_vars_.at(r.experiment)) argv.insert(argv.end(), {"-var", n, v});
    for (const auto &[n, v] : deck_vars(e)) argv.insert(argv.end(), {"-var", n, v});
    const int status = run_program(argv, decks_.root);
    if (status != 0 || !fs::exists(dir + "/ledger.csv")) {
      const std::string error = error_line(dir + "/log.liggghts");
 throw std::runtime_error("the " + to_string(e.scene) + " run in " + dir + " failed (exit status " + std::to_string(status) + "; see " + dir +
                               "/log.liggghts" + (error.empty() ? "" : ": " + error) + ")");
    }
    write_text_atomically(dir + "/done", k);
  }
  const Ledger ledger = read_ledger(dir + "/ledger.csv");
  if (ledger.header.status == "running" || ledger.header.find("interrupted") || ledger.header.find("failed"))
    throw std::runtime_error("the " + to_string(e.scene) + " run in " + dir + " did not finish: its ledger " + dir +
                             "/ledger.csv says status=running (see " + dir + "/log.liggghts); remove the folder to run it again");
  return run_result(ledger, e, decks_.size);
}

}  // namespace crush::calibration::dem
