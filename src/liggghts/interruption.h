// SIGTERM and SIGINT end a liggghts-crush run cleanly and visibly: the run stops at the end of the
// current step (LIGGGHTS's own stop request, SignalHandler::request_quit, which every run loop and
// the input reader obey), the fixes write their files as at the end of any run, and then
// finish_interrupted() writes the restart file and marks the ledger of each fix crush/checkpoint
// (src/liggghts/fix_crush_checkpoint.h). The process exits with 128 + the signal number, also when
// the signal came during set-up. A second signal quits at once.
#ifndef CRUSH_LIGGGHTS_INTERRUPTION_H
#define CRUSH_LIGGGHTS_INTERRUPTION_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace crush::glue {

// SIGINT, SIGTERM, SIGUSR2 (what mpirun forwards), SIGHUP, SIGQUIT, SIGUSR1: the stop request
// (above), each the same way (exit 128 + N).
void install_signal_handlers();

// The signal that asked the run to stop, 0 if none.
int interruption_signal();

// Under MPI the ranks get the signal at different steps, and a rank that stops alone leaves the
// others waiting. While a fix crush/checkpoint exists the handler only records the signal, and the
// fix calls agree_on_stop() every few steps: the same step on every rank, it raises LIGGGHTS's
// stop request everywhere if any rank got a signal. Returns whether it did.
void set_synchronised_stop(bool on);
bool agree_on_stop(LAMMPS_NS::LAMMPS *lmp);

// What a fix crush/checkpoint (src/liggghts/fix_crush_checkpoint.h) gives finish_interrupted: the
// fix derives from it, and finish_interrupted finds it among the instance's fixes.
class Checkpoint {
 public:
  virtual ~Checkpoint() = default;
  virtual std::string checkpoint_id() const = 0;  // the fix ID, for the message
  virtual const std::string &restart_file() const = 0;
  virtual const std::string &ledger_file() const = 0;  // empty: none
  virtual const std::string &tend() const = 0;          // as the deck gave it; empty: not given
};

// Called on every rank after the input has stopped because of a signal: restart files, ledger
// marks (for every Checkpoint among the fixes), one line saying what was written.
void finish_interrupted(LAMMPS_NS::LAMMPS *lmp, int signal);

// LIGGGHTS 3.8.0 sometimes prints a line of freed memory after an error message (its "special
// messages" return a pointer into a destroyed string, error_special.h); they are made only for a
// version text with "PUBLIC" in it, so this makes the instance's version text say "Public".
void silence_special_messages(LAMMPS_NS::LAMMPS *lmp);

// A run that ends with an error must not leave a ledger that looks complete either: fix
// crush/checkpoint names its ledger here, and unless main() calls finished() first, the ledger is
// marked failed=error when the process ends (LIGGGHTS's error->all finalizes MPI and exits,
// error->one aborts; also a deck's `quit`, which ends it before its planned end). interruption.cpp
// defines MPI_Finalize and MPI_Abort over Open MPI's (the MPI profiling interface) for this.
void watch_ledger(const std::string &path, int rank);
void finished();
// The fix that named the ledger is gone (`clear`, `unfix`): a later error is not that run's.
void unwatch_ledger(const std::string &path);

// The run's ledgers (rank 0 names them: fix breakage/tavares its OUT/ledger.csv, crush/check's
// output rule OUT/ledger.csv). Every write of a ledger says status=running; when the input ended
// as planned, main() calls complete_run(), which rewrites each one that exists with
// status=complete (the final write, atomic). Any other ending leaves status=running. Returns false,
// after an ERROR line, when a ledger could not be rewritten.
void add_run_ledger(const std::string &path);
bool complete_run(LAMMPS_NS::LAMMPS *lmp);

// One run per output folder (src/model/run_lock.h): takes folder's lock (throws when another live
// run holds it); returns "" or a note about a stale lock taken over. The locks are released when
// the process ends (main(), and the MPI_Finalize/MPI_Abort of an error), not after SIGKILL: that
// lock is stale and the next run takes it over.
std::string lock_output_folder(const std::string &folder);
void release_locks();

// (Its MPI_Abort also flushes every stdio stream first, so the message of LIGGGHTS's error->one,
// still in the buffer of a piped stdout or of the log file, is not lost when the process ends.)

}  // namespace crush::glue

#endif
