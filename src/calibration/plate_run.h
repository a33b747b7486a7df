// Runs of the testers' decks (input/impact_plate/in.impact_plate, input/rotary_impact/in.rotary_impact)
// for the DEM calibration (docs/calibration.md, "DEM fit"): one run per (candidate parameters,
// variant, experiment, seed), the experiment's scene choosing the deck. Each run has its own
// folder under the cache, named by a hash of everything that decides it (deck text, breakage
// include, preset, -var options, particle file). The folder holds
//   in.deck       the deck (a copy; with feed.in's replacement below)
//   breakage.in   the candidate's parameters (calibration_dem.h: breakage_include), read by the
//                 deck as -var breakage_file (input/common/breakage.in)
//   feed.in       only for a progeny other than linear while input/common/feed.in does not pass
//                 `progeny ${progeny}` to the breakage fix: a copy of it with `progeny FAMILY` on
//                 the fix line, which in.deck includes instead
//   key.txt       the text that was hashed
//   ledger.csv, events.csv, ..., log.liggghts, screen.txt   what the deck writes
//   done          written after the deck ended with status 0: a finished run, read again instead
//                 of being run again (so an interrupted calibration resumes)
// The product is read with the ledger reader of src/model (read_ledger, run_result).
#ifndef CRUSH_CALIBRATION_PLATE_RUN_H
#define CRUSH_CALIBRATION_PLATE_RUN_H

#include "calibration/calibration_dem.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crush::calibration::dem {

// A further -var of the decks: for every scene, or (SCENE:NAME=VALUE) for one.
struct DeckVar {
  std::optional<Scene> scene;
  std::string name, value;
};

struct TesterDecks {
  std::string liggghts;  // the liggghts-crush executable
  std::string plate = "input/impact_plate/in.impact_plate";
  std::string rotary = "input/rotary_impact/in.rotary_impact";
  std::string root = ".";  // folder the deck's includes are relative to (the repository root)
  std::string preset = "recommended";  // -var preset (input/common/preset.in)
  std::vector<DeckVar> vars;  // further -var NAME VALUE
  SizeDefinition size = SizeDefinition::d_sieve;
  const std::string &deck(Scene scene) const { return scene == Scene::rotary ? rotary : plate; }
};

// "NAME=VALUE" -> {NAME, VALUE}; refuses the variables the runner sets itself (speed, rpm, shape,
// shape_file, particle_stl, seed, out, t10_norm, inherited, progeny, preset, breakage_file) and
// the breakage parameters (which go through breakage.in).
std::pair<std::string, std::string> parse_deck_var(const std::string &text);
// "[plate:|rotary:]NAME=VALUE": the same, for one scene's deck when prefixed.
DeckVar parse_scene_deck_var(const std::string &text);

// feed.in's text with `progeny FAMILY` after `t10_norm ${t10_norm}` on the breakage fix line;
// throws std::invalid_argument when that text is not there.
std::string feed_with_progeny(const std::string &feed_text, const std::string &family);

// The -var options of one experiment's particle: shape N, and `stl_var` FILE (the deck's
// variable for a particle file: particle_stl, or shape_file in older decks) when the particle
// is an STL or has a mass other than its shape's (then the shape's STL, or the user's, scaled
// about its origin to that mass at 2700 kg/m³, is written to `folder`). For an STL the shape is
// the particle of docs/model.md §4 closest in mass (the deck's first timestep comes from it;
// fix crush/contact adapts it to the body).
std::vector<std::pair<std::string, std::string>> particle_vars(const Experiment &experiment, const std::string &root,
                                                               const std::string &folder,
                                                               const std::string &stl_var = "particle_stl");

class TesterRunner {
 public:
  // Checks the executable and the decks of the experiments' scenes, writes the particle files
  // under cache/particles.
  TesterRunner(TesterDecks decks, std::vector<Experiment> experiments, std::string cache);

  // Runs (or reads back when finished before) one request; safe to call from several threads at
  // once for different requests. Throws std::runtime_error naming the folder and the log when the
  // deck fails. `cached` (optional) tells whether it was read back.
  RunResult run(const RunRequest &request, bool *cached = nullptr) const;

  // The folder of a request's run.
  std::string folder(const RunRequest &request) const;

 private:
  std::string key(const RunRequest &request) const;
  std::vector<std::pair<std::string, std::string>> deck_vars(const Experiment &experiment) const;
  TesterDecks decks_;
  std::map<Scene, std::string> deck_text_;
  std::string feed_text_;
  bool feed_passes_progeny_ = false;
  std::vector<Experiment> experiments_;
  std::vector<std::vector<std::pair<std::string, std::string>>> particle_vars_;
  std::string cache_;
};

// 64-bit FNV-1a of the text, 16 hex digits (stable across builds, for folder names).
std::string text_hash(const std::string &text);

}  // namespace crush::calibration::dem

#endif
