// Command crush/check: a deck's variable checked before the deck uses it, with an error (exit
// status 1) naming the deck, the variable, its value and what is allowed. LIGGGHTS's own `if` cannot
// tell a number from text ("if ${speed} > 0" with speed abc is a syntax error) and `quit` ends with
// exit status 0, so the decks check their variables with this command instead.
//
//   crush/check WHO NAME RULE ...
//     WHO   the deck or include file asking (starts the message)
//     NAME  the variable (index, string or equal style; its value now)
//     RULE  real [min X | above X] [max X | below X] [unit U]   a number, ends closed or open
//           integer [min A] [max B]                           a decimal integer
//           choice WORD...                                    one of the words
//           restart                                           none, or a restart file written by
//                                                             liggghts-crush, intact (its seal,
//                                                             src/model/restart_seal.h);
//                                                             defines NAME_given = 0 or 1
//           folder                                            a folder this process can write into
//           file                                              none, or a file this process can read;
//                                                             defines NAME_given
//           breakage_file                                     none, or a file of breakage variables
//                                                             (src/model/breakage_file.h) that the
//                                                             deck then includes; defines NAME_given
//           output                                            the run's output folder: created with
//                                                             its vtk/, written by this run only
//                                                             (OUT/run.lock), an earlier run's
//                                                             ledger.csv removed (docs/runs.md)
//
//   crush/check impact_plate speed real above 0 max 200 unit m/s
//   -> ERROR: impact_plate: variable speed: -25.2 is not allowed; allowed is in (0, 200] m/s
//
//   crush/error MESSAGE...
//     ends the run with "ERROR: MESSAGE" and exit status 1, for conditions `if` can test (numbers in
//     it are shortened to 6 significant digits; no quotes around it, or ${...} stays as it is):
//     if "${a} > ${b}" then "crush/error deck: variable a: ${a} is not allowed; allowed is <= ${b}"
#include "liggghts/command_crush_check.h"

#include <dlfcn.h>
#include <mpi.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "comm.h"
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"
#include "write_restart.h"

#include "liggghts/interruption.h"
#include "model/arguments.h"
#include "model/breakage_file.h"
#include "model/restart_seal.h"
#include "model/text.h"

namespace crush::glue {

namespace {

using crush::args::KeywordArgs;
using crush::args::Range;

const char *const kUsage =
    "use crush/check WHO NAME real [min X|above X] [max X|below X] [unit U] | integer [min A] [max B] | "
    "choice WORD... | restart | folder | file | breakage_file | output";

void check_real(const std::string &name, const std::string &value, const std::vector<std::string> &words) {
  Range range = Range::any();
  std::string unit;
  for (KeywordArgs a(words); !a.done(); a.next(1)) {
    const std::string &key = a.keyword();
    if (key == "unit") {
      unit = a.value();
      continue;
    }
    const double x = args::real(key, a.value(), Range::any());
    if (key == "min" || key == "above") range.lo = x, range.lo_open = key == "above";
    else if (key == "max" || key == "below") range.hi = x, range.hi_open = key == "below";
    else throw std::logic_error(args::unknown_keyword(key, {"min", "above", "max", "below", "unit"}));
  }
  args::real(name, value, range, unit);
}

void check_integer(const std::string &name, const std::string &value, const std::vector<std::string> &words) {
  long long lo = LLONG_MIN, hi = LLONG_MAX;
  for (KeywordArgs a(words); !a.done(); a.next(1)) {
    const std::string &key = a.keyword();
    if (key == "min") lo = args::integer(key, a.value(), LLONG_MIN);
    else if (key == "max") hi = args::integer(key, a.value(), LLONG_MIN);
    else throw std::logic_error(args::unknown_keyword(key, {"min", "max"}));
  }
  args::integer(name, value, lo, hi);
}

std::string g_restart_deck;

// NAME_given = 0 or 1, as the restart, file and breakage_file rules define it.
void define_given(LAMMPS_NS::LAMMPS *lmp, const std::string &name, bool given) {
  std::string words[3] = {name + "_given", "equal", given ? "1" : "0"};
  char *set[3] = {words[0].data(), words[1].data(), words[2].data()};
  lmp->input->variable->set(3, set);
}

// none, or an intact restart file of liggghts-crush written by the deck `who`; NAME_given says which.
void check_restart(LAMMPS_NS::LAMMPS *lmp, const std::string &who, const std::string &name, const std::string &value) {
  const bool given = value != "none";
  if (given) {
    std::string identity;
    try {
      identity = crush::check_restart_seal(value);
    } catch (const std::invalid_argument &e) {
      throw std::invalid_argument("keyword " + name + ": " + e.what() +
                                  "; allowed is none or a restart file written by a run (e.g. an interrupted "
                                  "run's OUT/restart.interrupted)");
    }
    const std::string deck = crush::identity_value(identity, "deck");
    if (deck != who)
      throw std::invalid_argument("keyword " + name + ": '" + value + "' was written by deck " +
                                  (deck.empty() ? std::string("(none named)") : deck) + ", not " + who +
                                  "; allowed is none or a restart file of this deck");
  }
  define_given(lmp, name, given);
}

// none, or a file that can be read; NAME_given says which.
void check_file(LAMMPS_NS::LAMMPS *lmp, const std::string &name, const std::string &value) {
  const bool given = value != "none";
  if (given && !std::ifstream(value))
    throw std::invalid_argument("keyword " + name + ": cannot read '" + value + "'; allowed is none or a file that can be read");
  define_given(lmp, name, given);
}

// none, or a file of breakage variables (checked line by line); NAME_given says which.
void check_breakage_file(LAMMPS_NS::LAMMPS *lmp, const std::string &name, const std::string &value) {
  const bool given = value != "none";
  if (given) {
    try {
      crush::check_breakage_file(value);
    } catch (const std::invalid_argument &e) {
      throw std::invalid_argument("keyword " + name + ": " + e.what());
    }
  }
  define_given(lmp, name, given);
}

// A folder that exists and can be written into (the decks create `out` first).
void check_folder(const std::string &name, const std::string &value) {
  struct stat info {};
  if (stat(value.c_str(), &info) != 0 || !S_ISDIR(info.st_mode) || access(value.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument("keyword " + name + ": cannot write into '" + value +
                                "'; allowed is a folder that can be created and written");
}

// The run's output folder (rank 0 creates and locks it; every rank learns the outcome). The ledger
// OUT/ledger.csv is this run's: an earlier run's is removed now, so that a run that ends before its
// first write leaves none, and the one this run writes becomes status=complete at its end.
void check_output(LAMMPS_NS::LAMMPS *lmp, const std::string &name, const std::string &value) {
  const auto say = [lmp](const std::string &line) {
    if (lmp->screen) std::fprintf(lmp->screen, "liggghts-crush: %s\n", line.c_str());
    if (lmp->logfile) std::fprintf(lmp->logfile, "liggghts-crush: %s\n", line.c_str());
  };
  if (value.find_first_of(" \t") != std::string::npos)
    throw std::invalid_argument("keyword " + name + ": '" + value + "' has a space: LIGGGHTS splits a deck's lines into "
                                "words at spaces, so the deck's files would go elsewhere; allowed is a path without "
                                "spaces (liggghts-crush gives a -var value with spaces to the deck as a link without: docs/runs.md)");
  std::string message;
  if (lmp->comm->me == 0) {
    try {
      std::error_code error;
      std::filesystem::create_directories(std::filesystem::path(value) / "vtk", error);
      check_folder(name, value);
      const std::string note = lock_output_folder(value);
      if (!note.empty()) say(note);
      const std::string ledger = value + "/ledger.csv";
      if (std::filesystem::remove(ledger, error))
        say("removed the ledger " + ledger + " of an earlier run (this run writes its own)");
      add_run_ledger(ledger);
    } catch (const std::exception &e) {
      message = e.what();
      if (message.rfind("keyword ", 0) != 0) message = "keyword " + name + ": " + message;
    }
  }
  int failed = !message.empty();
  MPI_Bcast(&failed, 1, MPI_INT, 0, lmp->world);
  if (failed) throw std::invalid_argument(message);
}

void check(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  if (narg < 3) throw std::logic_error(kUsage);
  const std::string who = arg[0], name = arg[1], rule = arg[2];
  const std::vector<std::string> words(arg + 3, arg + narg);
  const char *text = lmp->input->variable->retrieve(arg[1]);
  if (!text) throw std::logic_error("no variable " + name);
  const std::string value = text;
  try {
    if (rule == "real") check_real(name, value, words);
    else if (rule == "integer") check_integer(name, value, words);
    else if (rule == "choice") args::choice(name, value, words);
    else if (rule == "restart") check_restart(lmp, who, name, value);
    else if (rule == "folder") check_folder(name, value);
    else if (rule == "breakage_file") check_breakage_file(lmp, name, value);
    else if (rule == "file") check_file(lmp, name, value);
    else if (rule == "output") check_output(lmp, name, value);
    else throw std::logic_error("unknown rule " + rule + "; " + kUsage);
  } catch (const std::invalid_argument &e) {
    // The refusal names "keyword NAME"; here NAME is a deck variable (-var NAME VALUE).
    std::string message = e.what();
    if (message.rfind("keyword ", 0) == 0) message.replace(0, 8, "variable ");
    throw std::invalid_argument(who + ": " + message);
  }
}

}  // namespace

void set_restart_deck(const std::string &deck) { g_restart_deck = deck; }

void crush_check_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  try {
    check(lmp, narg, arg);
  } catch (const std::invalid_argument &e) {
    lmp->error->all(FLERR, e.what());
  } catch (const std::exception &e) {
    lmp->error->all(FLERR, (std::string("crush/check: ") + e.what()).c_str());
  }
}

namespace {
// A word that is a number with more than 6 significant digits (as LIGGGHTS prints variables, %.15g),
// shortened to 6; punctuation around it stays.
std::string readable_word(const std::string &word) {
  const auto begin = word.find_first_of("+-.0123456789");
  if (begin == std::string::npos) return word;
  const char *start = word.c_str() + begin;
  char *end = nullptr;
  const double value = std::strtod(start, &end);
  const std::string number(start, static_cast<std::size_t>(end - start));
  if (end == start || number.find_first_of("0123456789") == std::string::npos || number.size() <= 8) return word;
  return word.substr(0, begin) + number_text(value, 6) + std::string(end);
}
}  // namespace

void crush_error_command(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) {
  std::string message;
  for (int i = 0; i < narg; ++i) message += (i ? " " : "") + readable_word(arg[i]);
  lmp->error->all(FLERR, message.empty() ? "crush/error" : message.c_str());
}

}  // namespace crush::glue

// Interposes on the library's WriteRestart::write (which write_restart and the interrupted run's
// restart go through; this executable exports its symbols, see src/liggghts/style_registry.cpp): the
// file written, rank 0 seals it (src/model/restart_seal.h) for the restart rule above. Files of one
// per process ('%' in the name) are left as they are.
void LAMMPS_NS::WriteRestart::write(char *file) {
  using Write = void (*)(WriteRestart *, char *);
  static const auto library_write = reinterpret_cast<Write>(dlsym(RTLD_NEXT, "_ZN9LAMMPS_NS12WriteRestart5writeEPc"));
  library_write(this, file);
  if (me != 0 || std::strchr(file, '%')) return;
  try {
    crush::seal_restart_file(file, "deck=" + crush::glue::g_restart_deck + "\n");
  } catch (const std::exception &e) {
    error->one(FLERR, e.what());
  }
}
