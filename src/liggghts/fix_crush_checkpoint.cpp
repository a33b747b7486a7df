#include "liggghts/fix_crush_checkpoint.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "comm.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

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
    for (KeywordArgs a(std::vector<std::string>(arg + 3, arg + narg)); !a.done(); a.next(1)) {
      const std::string &key = a.keyword();
      if (key == "restart") restart_file_ = a.value();
      else if (key == "ledger") ledger_file_ = a.value();
      else if (key == "tend") real(key, tend_ = a.value(), Range::above(0.0), "s");
      else if (key == "keep") kept_.push_back(a.value());
      else throw std::invalid_argument(unknown_keyword(key, {"restart", "ledger", "tend", "keep"}));
    }
    if (restart_file_.empty()) throw std::invalid_argument("keyword restart is required");
  } catch (const std::invalid_argument &e) {
    bad_argument(error, e.what());
  }
  restart_global = 1;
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
void FixCrushCheckpoint::end_of_step() {
  if (comm->nprocs > 1 && update->ntimestep % 20 != 0) return;
  crush::glue::agree_on_stop(lmp);
}

// The record: "time=T\ndt=DT\nNAME=VALUE\n..." (shortest round-trip numbers), NUL-terminated; the
// variables are evaluated on every rank (they may reduce over atoms).
void FixCrushCheckpoint::write_restart(FILE *fp) {
  std::string text = "time=" + crush::number_text(update->get_cur_time()) + "\n" +
                     "dt=" + crush::number_text(update->dt) + "\n";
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

void FixCrushCheckpoint::restart(char *buf) {
  std::istringstream record(buf);
  for (std::string line; std::getline(record, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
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
