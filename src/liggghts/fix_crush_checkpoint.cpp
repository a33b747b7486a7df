#include "liggghts/fix_crush_checkpoint.h"

#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "comm.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "liggghts/command_crush_check.h"
#include "liggghts/interruption.h"

#include "model/arguments.h"
#include "model/text.h"

namespace LAMMPS_NS {

namespace {
[[noreturn]] void bad_argument(Error *error, const std::string &message) {
  error->all(FLERR, ("fix crush/checkpoint: " + message).c_str());
  std::abort();
}
}  // namespace

FixCrushCheckpoint::FixCrushCheckpoint(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  using namespace crush::args;
  try {
    for (KeywordArgs a(std::vector<std::string>(arg + 3, arg + narg), {"keep", "fixed"}); !a.done(); a.next(1)) {
      const std::string &key = a.keyword();
      if (key == "restart") restart_file_ = a.value();
      else if (key == "ledger") ledger_file_ = a.value();
      else if (key == "tend") real(key, tend_ = a.value(), Range::above(0.0), "s");
      else if (key == "keep") kept_.push_back(a.value());
      else if (key == "deck") deck_ = a.value();
      else if (key == "fixed") fixed_.push_back(a.value());
      else if (key == "clock_offset") clock_offset_ = real(key, a.value(), Range::any(), "s");
      else if (key == "progress_wall") progress_wall_ = real(key, a.value(), Range::above(0.0), "s");
      else if (key == "resume") resume_ = choice(key, a.value(), {"yes", "no", "1", "0"}) == "yes" || a.value() == "1";
      else throw std::invalid_argument(unknown_keyword(key, {"restart", "ledger", "tend", "keep", "deck", "fixed", "resume", "clock_offset", "progress_wall"}));
    }
    if (restart_file_.empty()) throw std::invalid_argument("keyword restart is required");
  } catch (const std::invalid_argument &e) {
    bad_argument(error, e.what());
  }
  restart_global = 1;
  if (!deck_.empty()) crush::glue::set_restart_deck(deck_);
  crush::glue::set_synchronised_stop(true);
  if (!ledger_file_.empty()) crush::glue::watch_ledger(ledger_file_, comm->me);
}

FixCrushCheckpoint::~FixCrushCheckpoint() {
  bool another = false;
  for (int i = 0; i < modify->nfix; ++i)
    if (modify->fix[i] != this && dynamic_cast<FixCrushCheckpoint *>(modify->fix[i])) another = true;
  if (!another) crush::glue::set_synchronised_stop(false);
  if (!ledger_file_.empty()) crush::glue::unwatch_ledger(ledger_file_);
}

int FixCrushCheckpoint::setmask() { return FixConst::END_OF_STEP; }

// Serially every step; under MPI every 20 steps, the same step on every rank.
// A resume must have found this fix's record in the restart file (restart() below checked it).
void FixCrushCheckpoint::init() {
  if (resume_ && !restored_)
    bad_argument(error, "the restart file holds no record of fix " + std::string(id) +
                            " crush/checkpoint: it was not written by a deck with this fix (another deck, or "
                            "a plain write_restart); allowed is a restart file of the same deck");
}

// The value of a deck variable as text, "(none)" when the deck has no such variable.
std::string FixCrushCheckpoint::variable_text(const std::string &name) const {
  const char *value = input->variable->retrieve(const_cast<char *>(name.c_str()));
  return value ? value : "(none)";
}

namespace {
std::string wall_text(double seconds) {
  if (seconds >= 7200.0) return crush::number_text(seconds / 3600.0, 3) + " h";
  if (seconds >= 120.0) return crush::number_text(seconds / 60.0, 3) + " min";
  return crush::number_text(seconds, 3) + " s";
}
}  // namespace

// What the run will cost (rank 0): at its first step the steps to tend at the timestep then (a
// warning above 1e8), after 5 s of wall time the measured rate and the wall time it means, and a
// progress line at least every progress_wall seconds of wall time, whatever the deck's progress_dt.
void FixCrushCheckpoint::report_cost() {
  if (comm->me != 0 || tend_.empty() || update->dt <= 0.0) return;
  const double now = MPI_Wtime();
  const double t = update->atime + (update->ntimestep - update->atimestep) * update->dt + clock_offset_;
  const double tend = std::strtod(tend_.c_str(), nullptr);
  const double steps_left = std::max(0.0, (tend - t) / update->dt);
  const auto say = [this](const std::string &line) {
    if (screen) fprintf(screen, "liggghts-crush: %s\n", line.c_str());
    if (logfile) fprintf(logfile, "liggghts-crush: %s\n", line.c_str());
  };
  if (wall_start_ < 0.0) {
    wall_start_ = last_report_ = now;
    step_start_ = update->ntimestep;
    say("cost: about " + crush::number_text(steps_left, 3) + " steps to tend " + tend_ + " s at the timestep " +
        crush::number_text(update->dt, 3) + " s (it changes as fragments appear)");
    if (steps_left > 1e8)
      error->warning(FLERR, ("liggghts-crush: about " + crush::number_text(steps_left, 3) +
                             " steps to tend, more than 1e8: hours of wall time; a larger dt_fraction or a shorter tend "
                             "costs less").c_str());
    return;
  }
  const double rate = (update->ntimestep - step_start_) / std::max(now - wall_start_, 1e-9);
  if (!rate_reported_ && now - wall_start_ >= 5.0 && rate > 0.0) {
    rate_reported_ = true;
    say("cost: " + crush::number_text(rate, 3) + " steps/s measured over " + wall_text(now - wall_start_) +
        ": about " + wall_text(steps_left / rate) + " of wall time to tend");
  }
  if (now - last_report_ >= progress_wall_) {
    last_report_ = now;
    say("progress (wall clock): t = " + crush::number_text(t, 6) + " s of tend " + tend_ + " s (" +
        crush::number_text(100.0 * t / tend, 3) + " %), step " + std::to_string(static_cast<long long>(update->ntimestep)) +
        ", " + crush::number_text(rate, 3) + " steps/s, about " + wall_text(rate > 0.0 ? steps_left / rate : 0.0) + " left");
  }
}

void FixCrushCheckpoint::end_of_step() {
  report_cost();
  if (comm->nprocs > 1 && update->ntimestep % 20 != 0) return;
  crush::glue::agree_on_stop(lmp);
}

// The record: "time=T\ndt=DT\nNAME=VALUE\n..." (shortest round-trip numbers), NUL-terminated; the
// variables are evaluated on every rank (they may reduce over atoms).
void FixCrushCheckpoint::write_restart(FILE *fp) {
  std::string text = "time=" + crush::number_text(update->get_cur_time()) + "\n" +
                     "dt=" + crush::number_text(update->dt) + "\n";
  // The run's identity (lines starting with '@'): deck, tend and the variables that cannot change.
  if (!deck_.empty()) text += "@deck=" + deck_ + "\n";
  if (!tend_.empty()) text += "@tend=" + tend_ + "\n";
  for (const std::string &name : fixed_) text += "@fixed " + name + "=" + variable_text(name) + "\n";
  for (const std::string &name : kept_) {
    const int ivar = input->variable->find(const_cast<char *>(name.c_str()));
    if (ivar < 0) bad_argument(error, "keep " + name + ": no such variable");
    text += name + "=" + crush::number_text(input->variable->compute_equal(ivar)) + "\n";
  }
  if (comm->me != 0) return;  // called on every rank, the file open on rank 0
  const int size = static_cast<int>(text.size() + 1);
  fwrite(&size, sizeof size, 1, fp);
  fwrite(text.c_str(), 1, size, fp);
}

// The record's identity against this run's: every difference listed, or nothing done.
void FixCrushCheckpoint::check_identity(const std::string &record) const {
  std::string deck = "(none)", tend, time;
  std::vector<std::pair<std::string, std::string>> fixed;
  std::istringstream lines(record);
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string name = line.substr(0, eq), value = line.substr(eq + 1);
    if (name == "@deck") deck = value;
    else if (name == "@tend") tend = value;
    else if (name == "time") time = value;
    else if (name.rfind("@fixed ", 0) == 0) fixed.emplace_back(name.substr(7), value);
  }
  std::vector<std::string> differences;
  if (!deck_.empty() && deck != deck_) differences.push_back("deck " + deck + " (restart) vs " + deck_ + " (this run)");
  for (const std::string &name : fixed_) {
    std::string was = "(not recorded)";
    for (const auto &[n, v] : fixed)
      if (n == name) was = v;
    const std::string now = variable_text(name);
    if (was != now) differences.push_back(name + " " + was + " (restart) vs " + now + " (this run)");
  }
  if (!tend_.empty() && !time.empty() && !(std::strtod(tend_.c_str(), nullptr) > std::strtod(time.c_str(), nullptr)))
    differences.push_back("tend " + tend_ + " s is not after the restart's time " + time + " s");
  if (differences.empty()) return;
  std::string message = "the restart file does not belong to this run: ";
  for (std::size_t i = 0; i < differences.size(); ++i) message += (i ? "; " : "") + differences[i];
  bad_argument(error, message + "; allowed is a resume of the same deck with the same variables (only out, tend and "
                                "the output intervals may change)");
}

void FixCrushCheckpoint::restart(char *buf) {
  check_identity(buf);
  restored_ = true;
  std::istringstream record(buf);
  for (std::string line; std::getline(record, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || line[0] == '@') continue;
    const std::string name = line.substr(0, eq), value = line.substr(eq + 1);
    if (name == "time") {
      update->atime = std::strtod(value.c_str(), nullptr);
      update->atimestep = update->ntimestep;
      continue;
    }
    if (name == "dt") {
      update->dt = std::strtod(value.c_str(), nullptr);
      continue;
    }
    std::string words[3] = {name, "equal", value};
    char *args[3] = {words[0].data(), words[1].data(), words[2].data()};
    input->variable->set(3, args);
  }
  if (comm->me == 0) {
    const std::string line = "crush/checkpoint: clock set to the restart's time " +
                             crush::number_text(update->atime, 9) + " s at step " +
                             std::to_string(static_cast<long long>(update->ntimestep)) + ", timestep " +
                             crush::number_text(update->dt, 9) + " s\n";
    if (screen) fputs(line.c_str(), screen);
    if (logfile) fputs(line.c_str(), logfile);
  }
}

}  // namespace LAMMPS_NS
