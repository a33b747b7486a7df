#include "liggghts/interruption.h"

#include <mpi.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "comm.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "signal_handling.h"
#include "universe.h"
#include "update.h"

#include "model/ledger.h"
#include "model/run_lock.h"
#include "model/text.h"

namespace crush::glue {

namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_synchronised = 0;

struct WatchedLedger {
  std::string path;
  int rank = -1;
  bool finished = false;
};
WatchedLedger g_watched;

// The output folders this process locked, and the ledgers of its run (rank 0).
std::vector<std::string> g_locked_folders;
std::set<std::string> g_run_ledgers;

// Adds key=value to the ledger's header if the file is there and readable; what happened, in words.
std::string mark_header(const std::string &path, const std::vector<std::pair<std::string, std::string>> &keys) {
  if (FILE *f = std::fopen(path.c_str(), "r")) std::fclose(f);
  else return "no ledger " + path + " yet";
  try {
    crush::Ledger ledger = crush::read_ledger(path);
    for (const auto &[key, value] : keys) ledger.header.set(key, value);
    crush::write_ledger(path, ledger);
    return "ledger " + path + " marked " + keys.front().first;
  } catch (const std::exception &e) {
    return std::string("could not mark the ledger: ") + e.what();
  }
}

// In a process that ends before main() said finished() (error->all: MPI_Finalize and exit;
// error->one: MPI_Abort): the watched ledger marked failed.
void mark_failed() {
  release_locks();
  if (g_watched.finished || g_watched.path.empty() || g_watched.rank != 0 || g_signal) return;
  g_watched.finished = true;
  const std::string what = mark_header(g_watched.path, {{"failed", "error"}});
  std::fprintf(stderr, "liggghts-crush: the run ended before its input did: %s\n", what.c_str());
}

void write_text(int fd, const char *text) {
  const ssize_t ignored = write(fd, text, std::strlen(text));
  (void)ignored;
}

// The stop signals: their names, and the line the handler prints in one write(2) (so that ranks
// sharing mpirun's output never interleave within it).
struct StopSignal {
  int number;
  const char *name;
  const char *stopping;
};
constexpr StopSignal kStopSignals[] = {
    {SIGINT, "SIGINT", "\nliggghts-crush: SIGINT: stopping at the end of this step\n"},
    {SIGTERM, "SIGTERM", "\nliggghts-crush: SIGTERM: stopping at the end of this step\n"},
    {SIGUSR2, "SIGUSR2", "\nliggghts-crush: SIGUSR2: stopping at the end of this step\n"},
    {SIGHUP, "SIGHUP", "\nliggghts-crush: SIGHUP: stopping at the end of this step\n"},
    {SIGQUIT, "SIGQUIT", "\nliggghts-crush: SIGQUIT: stopping at the end of this step\n"},
    {SIGUSR1, "SIGUSR1", "\nliggghts-crush: SIGUSR1: stopping at the end of this step\n"},
};
const StopSignal *stop_signal(int number) {
  for (const StopSignal &s : kStopSignals)
    if (s.number == number) return &s;
  return nullptr;
}
const char *signal_name(int signal) {
  const StopSignal *s = stop_signal(signal);
  return s ? s->name : "signal";
}

// Async-signal-safe: flags and write(2) of string literals only.
void stop_handler(int signum) {
  if (g_signal != 0) {
    write_text(STDERR_FILENO, "\nliggghts-crush: second signal: quitting now, nothing more written\n");
    _exit(128 + signum);
  }
  g_signal = signum;
  if (!g_synchronised) LAMMPS_NS::SignalHandler::request_quit = true;
  if (const StopSignal *s = stop_signal(signum)) write_text(STDOUT_FILENO, s->stopping);
}

void say(LAMMPS_NS::LAMMPS *lmp, const std::string &line) {
  if (lmp->comm->me != 0) return;
  if (lmp->screen) fprintf(lmp->screen, "%s\n", line.c_str());
  if (lmp->logfile) fprintf(lmp->logfile, "%s\n", line.c_str());
}

// Adds interrupted=SIGNAL (and tend) to the ledger's header; the rows stay as the fix wrote them.
std::string mark_ledger(const Checkpoint &fix, int signal) {
  if (fix.ledger_file().empty()) return "";
  std::vector<std::pair<std::string, std::string>> keys = {{"interrupted", signal_name(signal)}};
  if (!fix.tend().empty()) keys.emplace_back("tend", fix.tend());
  return mark_header(fix.ledger_file(), keys);
}

}  // namespace

void install_signal_handlers() {
  struct sigaction stop = {};
  stop.sa_handler = stop_handler;
  // SIGINT, SIGTERM, SIGUSR2, SIGHUP, SIGQUIT and SIGUSR1 (kStopSignals) all stop the run the same
  // way. mpirun (Open MPI) answers SIGTERM and SIGINT by ending the job itself: it stops forwarding
  // the ranks' output at once and kills them a second later. It forwards SIGUSR2 to every rank as
  // it is: under mpirun, SIGUSR2 is the stop request (scripts/mpirun turns SIGTERM and SIGINT into
  // it). SIGUSR1 is not LIGGGHTS's forced restart (a file in the working folder): the stop's
  // restart file goes under out.
  for (const StopSignal &s : kStopSignals) sigaction(s.number, &stop, nullptr);
  // A screen that went away must not kill the run before it wrote its files: under mpirun, SIGTERM
  // ends the forwarding of the ranks' output, and the next line a rank prints would raise SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
}

int interruption_signal() { return g_signal; }

void set_synchronised_stop(bool on) { g_synchronised = on; }

bool agree_on_stop(LAMMPS_NS::LAMMPS *lmp) {
  int signal = g_signal;
  MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_INT, MPI_MAX, lmp->world);
  if (!signal) return false;
  g_signal = signal;
  LAMMPS_NS::SignalHandler::request_quit = true;
  return true;
}

void finish_interrupted(LAMMPS_NS::LAMMPS *lmp, int signal) {
  LAMMPS_NS::Update *update = lmp->update;
  const bool ran = update && update->first_update;
  std::string where = ran ? "at step " + std::to_string(static_cast<long long>(update->ntimestep)) +
                                ", time " + number_text(update->get_cur_time(), 6) + " s"
                          : "during set-up (before the first run)";
  say(lmp, std::string("liggghts-crush: interrupted by ") + signal_name(signal) + " " + where);
  for (int i = 0; i < lmp->modify->nfix; ++i) {
    const auto *fix = dynamic_cast<const Checkpoint *>(lmp->modify->fix[i]);
    if (!fix) continue;
    std::string done;
    if (ran) {
      const std::string command = "write_restart " + fix->restart_file();
      lmp->input->one(command.c_str());
      done = "restart written to " + fix->restart_file() + " (resume: -var restart " + fix->restart_file() + ")";
    } else {
      done = "no restart written (nothing ran yet)";
    }
    if (lmp->comm->me == 0) {
      const std::string marked = mark_ledger(*fix, signal);
      if (!marked.empty()) done += "; " + marked;
    }
    if (!fix->tend().empty()) done += "; tend " + fix->tend() + " s";
    say(lmp, "liggghts-crush: fix " + fix->checkpoint_id() + ": " + done);
  }
}

void watch_ledger(const std::string &path, int rank) {
  g_watched.path = path;
  g_watched.rank = rank;
}

void finished() { g_watched.finished = true; }

void add_run_ledger(const std::string &path) {
  g_run_ledgers.insert(std::filesystem::path(path).lexically_normal().string());
}

std::string lock_output_folder(const std::string &folder) {
  const std::string note = crush::take_run_lock(folder);
  g_locked_folders.push_back(folder);
  return note;
}

void release_locks() {
  for (const std::string &folder : g_locked_folders) crush::release_run_lock(folder);
  g_locked_folders.clear();
}

bool complete_run(LAMMPS_NS::LAMMPS *lmp) {
  bool ok = true;
  for (const std::string &path : g_run_ledgers) {
    if (!std::filesystem::exists(path)) continue;
    try {
      crush::Ledger ledger = crush::read_ledger(path);
      ledger.header.status = "complete";
      crush::write_ledger(path, ledger);
    } catch (const std::exception &e) {
      say(lmp, std::string("ERROR: liggghts-crush: the run's input ended, but its ledger could not be marked "
                           "complete (it stays status=running): ") + e.what());
      ok = false;
    }
  }
  g_run_ledgers.clear();
  return ok;
}

void unwatch_ledger(const std::string &path) {
  if (g_watched.path == path) g_watched = WatchedLedger{};
}

void silence_special_messages(LAMMPS_NS::LAMMPS *lmp) {
  char *version = lmp->universe->version;
  if (char *at = std::strstr(version, "PUBLIC")) std::memcpy(at, "Public", 6);
}

}  // namespace crush::glue

// See interruption.h: a ledger that looks complete after an error is marked failed (error->all
// calls MPI_Finalize and exit(1); main() calls finished() before its own MPI_Finalize).
extern "C" int MPI_Finalize() {
  crush::glue::mark_failed();
  return PMPI_Finalize();
}

// See interruption.h: error->one's message reaches the screen and the log before the abort.
extern "C" int MPI_Abort(MPI_Comm comm, int errorcode) {
  std::fflush(nullptr);
  // The aborting rank marks the ledger (the others are killed with it).
  if (crush::glue::g_watched.rank >= 0) crush::glue::g_watched.rank = 0;
  crush::glue::mark_failed();
  std::fflush(nullptr);
  return PMPI_Abort(comm, errorcode);
}
