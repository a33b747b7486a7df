// crush-post: options, output files and process helpers shared by the sub-commands.
#include "post/post.h"
#include "post/run_ledger.h"

#include "model/arguments.h"
#include "model/ledger.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace crush::post {
namespace {
std::vector<std::string> g_command_line;
bool g_allow_incomplete = false;
}

ProductOptions MeasureOptions::product_options() const {
  ProductOptions o;
  try {
    o.size = parse_size_definition(size);
  } catch (const std::runtime_error &e) {
    throw std::runtime_error(std::string("--size: ") + e.what());
  }
  o.bin_mm = bin_mm;
  o.sieves_mm = sieves_mm;
  if (impact_radius >= 0.0) o.impact_radius = impact_radius;
  return o;
}

// CLI::PositiveNumber would print its range with 309 digits.
CLI::Validator positive_number(const std::string &unit) {
  return CLI::Validator(
      [unit](std::string &text) -> std::string {
        try {
          args::real("", text, args::Range::above(0.0), unit);
          return "";
        } catch (const std::invalid_argument &) {
          return "'" + text + "' is not allowed; allowed is a number > 0 (" + unit + ")";
        }
      },
      "> 0 " + unit);
}

void add_measure_options(CLI::App &command, MeasureOptions &options) {
  command.add_option("--size", options.size, "size of a fragment: d_eq (volume-equivalent diameter) or d_sieve")
      ->check(CLI::IsMember({"d_eq", "d_sieve"}))
      ->capture_default_str();
  command.add_option("--bin", options.bin_mm, "width in mm of the distribution and eta bins (from 0)")
      ->check(positive_number("mm"))
      ->capture_default_str();
  command.add_option("--sieves", options.sieves_mm, "sieve apertures in mm, comma-separated")
      ->delimiter(',')
      ->check(positive_number("mm"));
  command.add_option("--impact-radius", options.impact_radius,
                     "with events.csv v3 beside a ledger: the first impact is the first wall contact beyond this "
                     "distance from the z axis, m (default: the ledger header's impact_radius, else 0)")
      ->check(CLI::NonNegativeNumber);
}

void write_outputs(const std::vector<OutputFile> &files) {
  for (const OutputFile &f : files) write_text_atomically(f.path, f.text);
}

std::vector<OutputFile> csv_table(const std::string &path, const std::string &text, nlohmann::json about) {
  namespace fs = std::filesystem;
  fs::path sidecar(path);
  sidecar.replace_extension(".json");
  about["table"] = fs::path(path).filename().string();
  nlohmann::json columns = nlohmann::json::array();
  std::istringstream names(text.substr(0, text.find('\n')));
  for (std::string name; std::getline(names, name, ',');) columns.push_back(name);
  about["columns"] = columns;
  return {{path, text}, {sidecar.string(), about.dump(2) + "\n"}};
}

std::string format(const char *fmt, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

void set_command_line(int argc, char **argv) { g_command_line.assign(argv, argv + argc); }
const std::vector<std::string> &command_line() { return g_command_line; }

void set_allow_incomplete(bool allow) { g_allow_incomplete = allow; }
bool allow_incomplete() { return g_allow_incomplete; }

std::optional<std::string> incomplete_reason(const std::string &path, const LedgerHeader &header) {
  if (const auto signal = header.find("interrupted")) {
    std::string reason = "the run was interrupted by " + *signal + " at time " + format("%.6g", header.time) + " s";
    if (const auto tend = header.number("tend")) reason += format(" of tend %.6g s", *tend);
    return reason + " (resume it from its restart.interrupted, docs/running.md: interrupted runs)";
  }
  if (const auto failed = header.find("failed"))
    return "the run failed (failed=" + *failed + " in its header: it ended with an error at time " +
           format("%.6g", header.time) + " s; see its log)";
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (std::filesystem::exists(folder / "FAILED"))
    return "the run failed: its folder has the mark " + (folder / "FAILED").string() + " of scripts/sweep (see the run's log)";
  if (header.status == "running")
    return "the run has not finished (status=running in its header at time " + format("%.6g", header.time) +
           " s: it is still running, or it was killed or ended before its final write; see its log)";
  if (std::filesystem::exists(folder / "RUNNING"))
    return "the run has not finished: its folder has the mark " + (folder / "RUNNING").string() + " of scripts/sweep";
  return std::nullopt;
}

namespace {
// Numbers a ledger reader accepts but a run cannot have written: sizes against the feed size, masses
// against volumes (the likely unit slip named). A fragment larger than its feed is an error; an
// implausible density a warning.
void check_plausible(const std::string &path, const Ledger &ledger) {
  const LedgerHeader &h = ledger.header;
  const LedgerRow *largest = nullptr;
  for (const LedgerRow &r : ledger.rows)
    if (!largest || r.d_eq > largest->d_eq) largest = &r;
  if (largest && largest->d_eq > 1.5 * h.feed_size)
    throw std::runtime_error(path + ": body " + std::to_string(largest->id) + " has d_eq " + format("%.6g", 1e3 * largest->d_eq) +
                             " mm, " + format("%.3g", largest->d_eq / h.feed_size) + " times the feed size " +
                             format("%.6g", 1e3 * h.feed_size) + " mm: no fragment outgrows its feed, so the sizes are "
                             "likely in mm where metres belong; allowed is a ledger whose sizes are in metres");
  const auto implausible = [](double density) { return !(density >= 500.0 && density <= 20000.0); };
  const double feed_density = h.feed_mass / (M_PI / 6.0 * h.feed_size * h.feed_size * h.feed_size);
  if (implausible(feed_density))
    std::cerr << "crush-post: warning: " << path << ": feed_mass " << format("%.6g", h.feed_mass) << " kg and feed_size "
              << format("%.6g", h.feed_size) << " m make a density of " << format("%.3g", feed_density)
              << " kg/m^3 (limestone 2700): likely a mass in g or a size in mm\n";
  for (const LedgerRow &r : ledger.rows)
    if (r.kind != LedgerKind::fines && r.volume > 0.0 && implausible(r.mass / r.volume)) {
      std::cerr << "crush-post: warning: " << path << ": body " << r.id << ": mass " << format("%.6g", r.mass)
                << " kg and volume " << format("%.6g", r.volume) << " m^3 make a density of "
                << format("%.3g", r.mass / r.volume) << " kg/m^3 (limestone 2700): likely a unit slip\n";
      break;
    }
}
}  // namespace

Ledger read_run_ledger(const std::string &path) {
  Ledger ledger = read_ledger(path);
  check_plausible(path, ledger);
  if (const auto reason = incomplete_reason(path, ledger.header)) {
    if (!allow_incomplete()) throw std::runtime_error(path + ": " + *reason + "; --allow-incomplete reads it anyway");
    std::cerr << "crush-post: warning: " << path << ": " << *reason << "; read anyway (--allow-incomplete)\n";
  }
  return ledger;
}

std::string scene_title(const LedgerHeader &h) {
  std::string scene = h.find("deck").value_or(h.find("rate_kg_s") ? "stream" : h.find("rpm") ? "rotary_impact" : "run");
  std::replace(scene.begin(), scene.end(), '_', ' ');
  std::string title = scene;
  if (auto rpm = h.find("rpm")) title += ", " + *rpm + " rpm";
  if (auto ramp = h.find("ramp"); ramp && *ramp != "0") title += " (ramp " + *ramp + " s)";
  if (auto rate = h.number("rate_kg_s")) title += format(", %.3g kg/s", *rate);
  if (auto speed = h.find("speed")) title += ", " + *speed + " m/s";
  if (auto shape = h.find("shape"); shape && !h.find("rate_kg_s")) title += ", shape " + *shape;
  if (auto particle = h.find("particle"); particle && *particle != "polyhedron") title += " (" + *particle + ")";
  return title + ", seed " + std::to_string(h.seed);
}

std::string run_scene_title(const std::string &run_dir) {
  const std::string path = run_dir + "/ledger.csv";
  if (run_dir.empty() || !std::filesystem::exists(path)) return "";
  try {
    return scene_title(read_ledger(path).header);
  } catch (const std::exception &) {
    return "";
  }
}

}  // namespace crush::post
